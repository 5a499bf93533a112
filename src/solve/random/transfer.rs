//! Frequency response of every requested output to a unit base acceleration, by the modal sum when
//! the damping is proportional and by the complex 6×6 solve when isolator dampers make it not.

use super::{Kinematics, Quantity};
use crate::model::Model;
use crate::solve::Modes;
use crate::solve::matrices::{isolator_damping_matrix, mass_matrix, stiffness_matrix};
use crate::solve::modal::rows;
use nalgebra::{Complex, Matrix6, Vector6};

mod weighted;
pub use weighted::WeightedGrid;

/// How |H|² of an output follows from the relative response r·Y at ω.
#[derive(Debug, Clone, Copy)]
enum Gain {
    /// Absolute motion: acceleration t − ω² r·Y with t = r·T; its |·|² divided by ω² for
    /// velocity (`per_omega2` = 1) and by ω⁴ for displacement (2).
    Absolute { base: f64, per_omega2: i32 },
    /// The relative displacement itself (isolator stroke).
    Deflection,
    /// Spring (with structural damping) and damper force: (k(1 + iG) + iωc)·δ.
    Force { k: f64, c: f64 },
}

/// One output prepared for one excitation.
#[derive(Debug, Clone, Copy)]
struct Prepared {
    /// r, so that the output's relative displacement is r·Y.
    row: [f64; 6],
    /// p_r = −(r·φ_r) Γ_r, so that r·Y = Σ p_r h_r (modal path).
    participation: [f64; 6],
    gain: Gain,
}

enum Path {
    /// Proportional damping: h_r = 1 / (ω_r² − ω² + i(ω·viscous_r + hysteretic_r)).
    Modal {
        omega2: [f64; 6],
        viscous: [f64; 6],
        hysteretic: [f64; 6],
    },
    /// (K(1 + iG) − ω²M + iωC) Y = −M T solved at each frequency.
    Direct(Box<Matrices>),
}

struct Matrices {
    m: [[f64; 6]; 6],
    k: [[f64; 6]; 6],
    c: [[f64; 6]; 6],
    /// −M T.
    load: [f64; 6],
}

/// Frequencies per call of [`Transfer::gains`].
pub const BLOCK: usize = 64;

/// The outputs' transfer functions for one excitation direction.
pub struct Transfer {
    path: Path,
    outputs: Vec<Prepared>,
    /// Structural damping G of the springs.
    structural: f64,
    /// Equivalent viscous damping ratio of each mode, φ_rᵀ C φ_r / (2ω_r) + G/2.
    pub modal_damping: [f64; 6],
}

impl Transfer {
    /// `modal_damping` is [`modal_damping`] of the same model and modes, computed once by the
    /// caller.
    pub fn new(
        model: &Model,
        modes: &Modes,
        modal_damping: [f64; 6],
        direction: &nalgebra::Vector3<f64>,
        outputs: impl IntoIterator<Item = Kinematics>,
    ) -> Transfer {
        let m = mass_matrix(model);
        let k = stiffness_matrix(model);
        let g = model.damping.structural.unwrap_or(0.0);
        let t = Vector6::new(direction.x, direction.y, direction.z, 0.0, 0.0, 0.0);
        let mt = m * t;

        let phi: [Vector6<f64>; 6] = std::array::from_fn(|r| Vector6::from(modes.modes[r].shape));
        let omega2: [f64; 6] = std::array::from_fn(|r| modes.modes[r].eigenvalue);
        let gamma: [f64; 6] = std::array::from_fn(|r| phi[r].dot(&mt));
        let proportional = proportional_damping(model, &omega2);

        let outputs = outputs
            .into_iter()
            .map(|o| {
                let row = Vector6::from(o.row);
                let gain = match o.quantity {
                    Quantity::Acceleration => Gain::Absolute {
                        base: row.dot(&t),
                        per_omega2: 0,
                    },
                    Quantity::Velocity => Gain::Absolute {
                        base: row.dot(&t),
                        per_omega2: 1,
                    },
                    Quantity::Displacement => Gain::Absolute {
                        base: row.dot(&t),
                        per_omega2: 2,
                    },
                    Quantity::Deflection => Gain::Deflection,
                    Quantity::Force => Gain::Force {
                        k: o.spring[0],
                        c: o.spring[1],
                    },
                };
                Prepared {
                    row: o.row,
                    participation: std::array::from_fn(|r| -row.dot(&phi[r]) * gamma[r]),
                    gain,
                }
            })
            .collect();

        let has_dampers = model.isolators.iter().any(|i| i.damping.is_some());
        let path = if has_dampers {
            let c = viscous_damping_matrix(model, modes, 0.0);
            Path::Direct(Box::new(Matrices {
                m: rows(&m),
                k: rows(&k),
                c: rows(&c),
                load: (-mt).into(),
            }))
        } else {
            Path::Modal {
                omega2,
                viscous: proportional,
                hysteretic: omega2.map(|w2| w2 * g),
            }
        };
        Transfer {
            path,
            outputs,
            structural: g,
            modal_damping,
        }
    }

    pub fn output_count(&self) -> usize {
        self.outputs.len()
    }

    /// |H_o(f)|² of every output o at up to [`BLOCK`] frequencies into `gains[o][..]`. Working a
    /// block at a time keeps the loops over frequency free of branches, so they vectorise; on a
    /// CPU with AVX2 the same code is compiled for 4-wide vectors. Without FMA contraction
    /// (Rust never fuses a·b + c on its own) both builds give the same bits.
    pub fn gains(&self, frequencies_hz: &[f64], gains: &mut [[f64; BLOCK]]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, checked just above.
            unsafe { self.gains_avx2(frequencies_hz, gains) };
            return;
        }
        self.gains_portable(frequencies_hz, gains);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn gains_avx2(&self, frequencies_hz: &[f64], gains: &mut [[f64; BLOCK]]) {
        self.gains_portable(frequencies_hz, gains);
    }

    #[inline(always)]
    fn gains_portable(&self, frequencies_hz: &[f64], gains: &mut [[f64; BLOCK]]) {
        let n = frequencies_hz.len();
        debug_assert!(n <= BLOCK, "at most BLOCK frequencies per call");
        let mut omega = [0.0; BLOCK];
        for (w, f) in omega.iter_mut().zip(frequencies_hz) {
            *w = 2.0 * std::f64::consts::PI * f;
        }
        let omega = &omega[..n];
        // The output's relative response r·Y at each frequency of the block.
        let mut y_re = [0.0; BLOCK];
        let mut y_im = [0.0; BLOCK];
        match &self.path {
            Path::Modal {
                omega2,
                viscous,
                hysteretic,
            } => {
                // Modal receptances h_r = (a − ib)/(a² + b²), a = ω_r² − ω², b = ω·viscous_r + hysteretic_r.
                let mut h_re = [[0.0; BLOCK]; 6];
                let mut h_im = [[0.0; BLOCK]; 6];
                for r in 0..6 {
                    for ((w, h_re), h_im) in omega.iter().zip(&mut h_re[r]).zip(&mut h_im[r]) {
                        let a = omega2[r] - w * w;
                        let b = w * viscous[r] + hysteretic[r];
                        let d = 1.0 / (a * a + b * b);
                        *h_re = a * d;
                        *h_im = -b * d;
                    }
                }
                for (o, gains) in self.outputs.iter().zip(gains.iter_mut()) {
                    let p = &o.participation;
                    for i in 0..n {
                        let (mut re, mut im) = (0.0, 0.0);
                        for r in 0..6 {
                            re += p[r] * h_re[r][i];
                            im += p[r] * h_im[r][i];
                        }
                        (y_re[i], y_im[i]) = (re, im);
                    }
                    o.gain.squared(
                        omega,
                        &y_re[..n],
                        &y_im[..n],
                        self.structural,
                        &mut gains[..n],
                    );
                }
            }
            Path::Direct(matrices) => {
                let Matrices { m, k, c, load } = matrices.as_ref();
                let g = self.structural;
                let mut y = [[Complex::new(0.0, 0.0); 6]; BLOCK];
                for (y, &w) in y.iter_mut().zip(omega) {
                    let mut d: [[Complex<f64>; 6]; 6] = std::array::from_fn(|i| {
                        std::array::from_fn(|j| {
                            Complex::new(k[i][j] - w * w * m[i][j], w * c[i][j] + g * k[i][j])
                        })
                    });
                    *y = load.map(|v| Complex::new(v, 0.0));
                    // A damped system's dynamic stiffness is regular at every ω > 0 (an undamped
                    // mode is refused before the solve); a singular one would give zeros.
                    if !solve_in_place(&mut d, y) {
                        *y = [Complex::new(0.0, 0.0); 6];
                    }
                }
                for (o, gains) in self.outputs.iter().zip(gains.iter_mut()) {
                    for ((y, re), im) in y[..n].iter().zip(&mut y_re).zip(&mut y_im) {
                        let ry: Complex<f64> = (0..6).map(|j| y[j] * o.row[j]).sum();
                        (*re, *im) = (ry.re, ry.im);
                    }
                    o.gain
                        .squared(omega, &y_re[..n], &y_im[..n], g, &mut gains[..n]);
                }
            }
        }
    }
}

/// Solves D·y = b for a complex 6×6 D in place (b becomes y) by Gaussian elimination with
/// partial pivoting on |re| + |im|, as LAPACK's zgesv does; false if D is singular. Written out
/// on stack arrays because the direct path does this at every frequency.
fn solve_in_place(d: &mut [[Complex<f64>; 6]; 6], b: &mut [Complex<f64>; 6]) -> bool {
    for col in 0..6 {
        let mut pivot = col;
        for row in col + 1..6 {
            if d[row][col].l1_norm() > d[pivot][col].l1_norm() {
                pivot = row;
            }
        }
        if d[pivot][col].l1_norm() == 0.0 {
            return false;
        }
        d.swap(col, pivot);
        b.swap(col, pivot);
        let (pivot_row, inverse) = (d[col], d[col][col].inv());
        for row in col + 1..6 {
            let factor = d[row][col] * inverse;
            for j in col + 1..6 {
                d[row][j] -= factor * pivot_row[j];
            }
            b[row] -= factor * b[col];
        }
    }
    for col in (0..6).rev() {
        let mut sum = b[col];
        for j in col + 1..6 {
            sum -= d[col][j] * b[j];
        }
        b[col] = sum / d[col][col];
    }
    true
}

/// C of the isolator dampers, Rayleigh and modal damping, with modal ratios entering as
/// M Φ diag(2ζ_rω_r) Φᵀ M (so the direct path sees them too); `structural` G adds ζ = G/2 at each
/// mode (the transient's equivalent of K(1 + iG)), 0 where G stays hysteretic.
pub fn viscous_damping_matrix(model: &Model, modes: &Modes, structural: f64) -> Matrix6<f64> {
    let m = mass_matrix(model);
    let k = stiffness_matrix(model);
    let damping = &model.damping;
    let (alpha, beta) = damping.rayleigh.unwrap_or((0.0, 0.0));
    let mut c = isolator_damping_matrix(model) + m * alpha + k * beta;
    for mode in &modes.modes {
        let m_phi = m * Vector6::from(mode.shape);
        let zeta = damping.modal_ratio_of(mode.number - 1) + structural / 2.0;
        c += m_phi * m_phi.transpose() * (2.0 * zeta * mode.eigenvalue.sqrt());
    }
    c
}

/// φ_rᵀ C φ_r of the proportional damping, 2ω_r·ζ(ω_r) (modal ratio and Rayleigh are diagonal
/// in the modes); α alone at a rigid-body mode, where 2ωζ(ω) tends to α.
fn proportional_damping(model: &Model, omega2: &[f64; 6]) -> [f64; 6] {
    let damping = &model.damping;
    std::array::from_fn(|r| {
        let omega = omega2[r].sqrt();
        if omega > 0.0 {
            2.0 * omega * damping.zeta_at(r, omega)
        } else {
            damping.rayleigh.map_or(0.0, |(alpha, _)| alpha)
        }
    })
}

/// Equivalent viscous damping ratio of each mode, ζ(ω_r) + φ_rᵀ C_d φ_r / (2ω_r) + G/2, with C_d
/// the isolator dampers (0 for a zero-frequency mode).
pub fn modal_damping(model: &Model, modes: &Modes) -> [f64; 6] {
    let c_isolators = isolator_damping_matrix(model);
    let g = model.damping.structural.unwrap_or(0.0);
    std::array::from_fn(|r| {
        let omega = modes.modes[r].eigenvalue.sqrt();
        if omega > 0.0 {
            let phi = Vector6::from(modes.modes[r].shape);
            model.damping.zeta_at(r, omega)
                + phi.dot(&(c_isolators * phi)) / (2.0 * omega)
                + g / 2.0
        } else {
            0.0
        }
    })
}

impl Gain {
    /// |H|² at each ω from the relative response r·Y = y_re + i·y_im; `g` is the structural
    /// damping the springs carry.
    #[inline(always)]
    fn squared(self, omega: &[f64], y_re: &[f64], y_im: &[f64], g: f64, out: &mut [f64]) {
        let points = omega.iter().zip(y_re).zip(y_im).zip(out);
        match self {
            Gain::Absolute { base, per_omega2 } => {
                for (((w, re), im), out) in points {
                    let w2 = w * w;
                    let (acc_re, acc_im) = (base - w2 * re, -w2 * im);
                    // Velocity and displacement PSDs are the acceleration PSD over ω², ω⁴.
                    let divisor = match per_omega2 {
                        0 => 1.0,
                        1 => w2,
                        _ => w2 * w2,
                    };
                    *out = (acc_re * acc_re + acc_im * acc_im) / divisor;
                }
            }
            Gain::Deflection => {
                for (((_, re), im), out) in points {
                    *out = re * re + im * im;
                }
            }
            Gain::Force { k, c } => {
                for (((w, re), im), out) in points {
                    let loss = k * g + w * c;
                    *out = (re * re + im * im) * (k * k + loss * loss);
                }
            }
        }
    }
}
