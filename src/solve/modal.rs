//! Normal modes: K φ = ω² M φ solved through the Cholesky factor of M and the symmetric eigen of
//! L⁻¹ K L⁻ᵀ, mass-normalised (φᵀ M φ = I), ascending, with a deterministic basis inside repeated
//! roots and a deterministic sign.

use crate::error::{Error, Result};
use crate::model::Model;
use crate::solve::matrices::{mass_matrix, stiffness_matrix};
use nalgebra::{Matrix6, SymmetricEigen, Vector6};
use serde::Serialize;
use std::f64::consts::PI;

/// Roots whose eigenvalues differ by less than this (relative to the largest) are one repeated root.
pub const REPEATED_ROOT_TOLERANCE: f64 = 1e-6;
/// A mode whose eigenvalue is below this fraction of the largest is a mechanism (zero frequency).
const MECHANISM_TOLERANCE: f64 = 1e-10;

pub const DOF_NAMES: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// 1-based, ascending frequency.
    pub number: usize,
    pub frequency_hz: f64,
    /// ω² in (rad/s)².
    pub eigenvalue: f64,
    pub angular_frequency: f64,
    /// Mass-normalised shape [x, y, z, rx, ry, rz] at the CG.
    pub shape: [f64; 6],
    /// φᵀ M φ (1 by construction; printed because FE solvers print it).
    pub generalized_mass: f64,
    /// φᵀ K φ = ω².
    pub generalized_stiffness: f64,
    /// Γ²/M_jj per direction j: the share of the body's mass (or inertia about the CG) the mode
    /// moves when the base drives along j. Over all modes each direction sums to 1.
    pub effective_mass_fraction: [f64; 6],
    /// φ_i (M φ)_i: how the mode's kinetic energy splits over the six DOF (sums to 1).
    pub kinetic_energy_fraction: [f64; 6],
    /// Modes sharing this mode's repeated root (1-based numbers), empty for a simple root.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub repeated_with: Vec<usize>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Modes {
    pub modes: Vec<Mode>,
    pub mass_matrix: [[f64; 6]; 6],
    pub stiffness_matrix: [[f64; 6]; 6],
    /// CG displacement under 1 g of body load along x, y and z (None for a mechanism).
    pub static_deflection_1g: Option<[[f64; 6]; 3]>,
    pub warnings: Vec<String>,
}

impl Modes {
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.frequency_hz).collect()
    }

    /// The mode shapes as the columns of a 6×6 matrix Φ.
    pub fn shape_matrix(&self) -> Matrix6<f64> {
        Matrix6::from_columns(
            &self
                .modes
                .iter()
                .map(|m| Vector6::from(m.shape))
                .collect::<Vec<_>>(),
        )
    }
}

pub fn rows(m: &Matrix6<f64>) -> [[f64; 6]; 6] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

pub fn solve_modes(model: &Model) -> Result<Modes> {
    let m = mass_matrix(model);
    let k = stiffness_matrix(model);
    let (omega2, phi) = generalized_eigen(&m, &k)?;
    let lambda_max = omega2.iter().copied().fold(0.0, f64::max);
    let mut warnings = Vec::new();

    let groups = repeated_groups(&omega2, lambda_max);
    let mut shapes = phi;
    for g in &groups {
        if g.len() > 1 {
            let basis = axis_aligned_basis(
                &m,
                &g.iter()
                    .map(|&i| shapes.column(i).into_owned())
                    .collect::<Vec<_>>(),
            );
            for (slot, v) in g.iter().zip(basis) {
                shapes.set_column(*slot, &v);
            }
        }
    }

    let mechanisms = omega2
        .iter()
        .filter(|&&l| l <= MECHANISM_TOLERANCE * lambda_max)
        .count();
    if mechanisms > 0 || lambda_max <= 0.0 {
        warnings.push(format!(
            "the isolators leave {} zero-frequency mode(s): the stiffness matrix is singular (a mechanism)",
            mechanisms.max(1)
        ));
    }

    let modes = (0..6)
        .map(|i| {
            let mut v = shapes.column(i).into_owned();
            orient(&mut v);
            let mv = m * v;
            let lambda = omega2[i].max(0.0);
            let omega = lambda.sqrt();
            let group = groups
                .iter()
                .find(|g| g.contains(&i))
                .filter(|g| g.len() > 1);
            Mode {
                number: i + 1,
                frequency_hz: omega / (2.0 * PI),
                eigenvalue: lambda,
                angular_frequency: omega,
                shape: v.into(),
                generalized_mass: v.dot(&mv),
                generalized_stiffness: v.dot(&(k * v)),
                effective_mass_fraction: std::array::from_fn(|j| mv[j] * mv[j] / m[(j, j)]),
                kinetic_energy_fraction: std::array::from_fn(|j| v[j] * mv[j]),
                repeated_with: group
                    .map(|g| g.iter().filter(|&&o| o != i).map(|o| o + 1).collect())
                    .unwrap_or_default(),
            }
        })
        .collect();

    let static_deflection_1g = k.cholesky().filter(|_| mechanisms == 0).map(|chol| {
        std::array::from_fn(|axis| {
            let mut load = Vector6::zeros();
            load[axis] = model.body.mass * model.units.gravity;
            chol.solve(&load).into()
        })
    });

    Ok(Modes {
        modes,
        mass_matrix: rows(&m),
        stiffness_matrix: rows(&k),
        static_deflection_1g,
        warnings,
    })
}

/// Eigenvalues ascending and mass-normalised eigenvectors (columns) of K φ = λ M φ.
pub fn generalized_eigen(m: &Matrix6<f64>, k: &Matrix6<f64>) -> Result<(Vec<f64>, Matrix6<f64>)> {
    let chol = m
        .cholesky()
        .ok_or_else(|| Error::Numerics("the mass matrix is not positive definite".into()))?;
    let l = chol.l();
    let l_inv = l
        .try_inverse()
        .ok_or_else(|| Error::Numerics("the mass matrix's Cholesky factor is singular".into()))?;
    let a = l_inv * k * l_inv.transpose();
    let a = (a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::new(a);
    let mut order: Vec<usize> = (0..6).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let values = order.iter().map(|&i| eig.eigenvalues[i]).collect();
    let vectors = Matrix6::from_columns(
        &order
            .iter()
            .map(|&i| l_inv.transpose() * eig.eigenvectors.column(i))
            .collect::<Vec<_>>(),
    );
    Ok((values, vectors))
}

/// Consecutive eigenvalues within [`REPEATED_ROOT_TOLERANCE`] of the largest form one group.
fn repeated_groups(omega2: &[f64], lambda_max: f64) -> Vec<Vec<usize>> {
    let tol = REPEATED_ROOT_TOLERANCE * lambda_max.abs().max(f64::MIN_POSITIVE);
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for (i, &l) in omega2.iter().enumerate() {
        match groups.last_mut() {
            Some(g) if (l - omega2[g[g.len() - 1]]).abs() <= tol => g.push(i),
            _ => groups.push(vec![i]),
        }
    }
    groups
}

/// Inside a repeated root any M-orthonormal basis of the subspace is a valid answer. Return the
/// one closest to the coordinate axes: repeatedly take the DOF whose unit vector keeps the most
/// of its M-norm when projected onto what is left of the subspace (pivoted Gram–Schmidt), then
/// order the vectors by that DOF. A subspace that contains coordinate axes gives them exactly,
/// as in the paper's Table 7.
fn axis_aligned_basis(m: &Matrix6<f64>, vectors: &[Vector6<f64>]) -> Vec<Vector6<f64>> {
    let m_dot = |a: &Vector6<f64>, b: &Vector6<f64>| a.dot(&(m * b));
    let project =
        |e: &Vector6<f64>| -> Vector6<f64> { vectors.iter().map(|v| v * m_dot(v, e)).sum() };
    let mut chosen: Vec<(usize, Vector6<f64>)> = Vec::new();
    for _ in 0..vectors.len() {
        let mut best: Option<(usize, f64, Vector6<f64>)> = None;
        for j in (0..6).filter(|j| chosen.iter().all(|(c, _)| c != j)) {
            let mut r = project(&Vector6::ith(j, 1.0));
            for (_, u) in &chosen {
                r -= u * m_dot(u, &r);
            }
            let score = m_dot(&r, &r) / m[(j, j)];
            // Strictly greater (with margin) keeps the lowest DOF on ties, whatever the round-off.
            if best
                .as_ref()
                .is_none_or(|(_, s, _)| score > s * (1.0 + 1e-9))
            {
                best = Some((j, score, r));
            }
        }
        let Some((j, _, r)) = best else { break };
        let n = m_dot(&r, &r).sqrt();
        chosen.push((j, r / n));
    }
    chosen.sort_by_key(|(j, _)| *j);
    chosen.into_iter().map(|(_, v)| v).collect()
}

/// Largest-magnitude component positive (the first of equal ones, within round-off).
fn orient(v: &mut Vector6<f64>) {
    let max = v.amax();
    if let Some(i) = v.iter().position(|c| c.abs() >= max * (1.0 - 1e-9))
        && v[i] < 0.0
    {
        v.neg_mut();
    }
}
