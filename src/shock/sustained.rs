//! Sustained load factors (SPEC §16): δ_body = K⁻¹·M·[a; 0], the load factor a being the inertia
//! load on the body (9 g forward pushes the body forward); per isolator δ = λᵀ·B·δ_body and
//! F = k·δ along p, q, r, whose sum over the isolators balances m·a.

use super::margins::{Margin, margin};
use crate::error::{Error, Result};
use crate::model::{Model, Sustained};
use crate::solve::Quantity;
use crate::solve::matrices::{mass_matrix, rigid_transfer, stiffness_matrix};
use nalgebra::{Vector3, Vector6};
use serde::Serialize;

/// Values along an isolator's p, q, r axes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pqr {
    pub p: f64,
    pub q: f64,
    pub r: f64,
}

impl From<Vector3<f64>> for Pqr {
    fn from(v: Vector3<f64>) -> Pqr {
        Pqr {
            p: v.x,
            q: v.y,
            r: v.z,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SustainedIsolator {
    pub name: String,
    pub deflection: Pqr,
    pub force: Pqr,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SustainedPoint {
    /// "cg" or a point name.
    pub point: String,
    /// Displacement of the body at the point relative to the base: T1..T3 (and R1..R3 at the
    /// CG, in rad).
    pub displacement: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SustainedSolution {
    pub name: String,
    /// The load factor in the model's acceleration units along x, y, z.
    pub acceleration: [f64; 3],
    pub isolators: Vec<SustainedIsolator>,
    pub points: Vec<SustainedPoint>,
    pub margins: Vec<Margin>,
}

pub fn solve_sustained(model: &Model, load: &Sustained) -> Result<SustainedSolution> {
    let m = mass_matrix(model);
    let k = stiffness_matrix(model);
    let a = &load.acceleration;
    let force = m * Vector6::new(a.x, a.y, a.z, 0.0, 0.0, 0.0);
    let body = k.cholesky().map(|c| c.solve(&force)).ok_or_else(|| {
        Error::Numerics(format!(
            "sustained {}: the stiffness matrix is singular (a mechanism carries no static load)",
            load.name
        ))
    })?;
    let cg = &model.body.cg;
    let mut isolators = Vec::new();
    let mut margins = Vec::new();
    for iso in &model.isolators {
        let deflection = iso.axes.transpose() * rigid_transfer(&iso.position, cg) * body;
        let force = Vector3::from_fn(|i, _| iso.stiffness[i] * deflection[i]);
        for axis in 0..3 {
            margins.extend(margin(
                &load.name,
                iso,
                Quantity::Deflection,
                axis,
                deflection[axis],
            ));
            margins.extend(margin(&load.name, iso, Quantity::Force, axis, force[axis]));
        }
        isolators.push(SustainedIsolator {
            name: iso.name.clone(),
            deflection: deflection.into(),
            force: force.into(),
        });
    }
    let points = std::iter::once(SustainedPoint {
        point: "cg".into(),
        displacement: body.iter().copied().collect(),
    })
    .chain(model.points.iter().map(|p| {
        SustainedPoint {
            point: p.name.clone(),
            displacement: (rigid_transfer(&p.position, cg) * body)
                .iter()
                .copied()
                .collect(),
        }
    }))
    .collect();
    Ok(SustainedSolution {
        name: load.name.clone(),
        acceleration: (*a).into(),
        isolators,
        points,
        margins,
    })
}
