//! Shock and crash loads on the isolated body (SPEC §16): the transient response to a base
//! acceleration pulse, its shock response spectra, the sustained load factors, and the margins of
//! the isolators against their rated load and allowed deflection.
//!
//! Relative coordinates y = X − T·x_b: M·ÿ + C·ẏ + K·y = −M·T·a_b(t). Without isolator dampers the
//! six modes are uncoupled, q̈ + 2ζωq̇ + ω²q = −Γ·a_b, with ζ from
//! `solve::random::transfer::modal_damping` (structural G as ζ = G/2); with dampers the 6×6
//! system itself is integrated. Either way each step is exact (`integrate.rs`).
//! Outputs, in the order and with the names of `random` (`solve::outputs`): absolute acceleration
//! −S(K·u + D·u̇) (the base term cancels), displacement and velocity relative to the base, an
//! isolator's deflection λᵀ·B·y along p, q, r and its force k·δ + c·δ̇.

mod integrate;
mod margins;
pub mod srs;
mod sustained;

pub use margins::Margin;
pub use sustained::{SustainedIsolator, SustainedPoint, SustainedSolution, solve_sustained};

use crate::error::{Error, Result};
use crate::model::{Model, PulseShape, Shock};
use crate::solve::Modes;
use crate::solve::matrices::{mass_matrix, stiffness_matrix};
use crate::solve::random::transfer::{modal_damping, viscous_damping_matrix};
use crate::solve::random::trapezoid_segment;
use crate::solve::{Quantity, outputs};
use integrate::{Equations, History, State, Substeps};
use nalgebra::{Matrix6, Vector6};
use serde::Serialize;

/// Samples per shortest piece of the pulse and per period of the highest mode.
const SAMPLES_PER_PIECE: f64 = 20.0;
const SAMPLES_PER_PERIOD: f64 = 20.0;
/// Chords per half-sine in the input's SRS (chord error (π/N)²/8 ≈ 8e-6).
const CHORDS_PER_HALF_SINE: usize = 400;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Frame {
    /// Absolute motion (acceleration).
    Absolute,
    /// Relative to the base (displacement, velocity, deflection, force).
    Relative,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShockResponse {
    /// "cg", a point name or "isolator:NAME".
    pub point: String,
    pub quantity: Quantity,
    /// "T1".."R3" or "p", "q", "r".
    pub component: String,
    /// The largest |value|.
    pub peak: f64,
    pub max: f64,
    pub min: f64,
    pub time_of_peak_s: f64,
    pub unit: String,
    pub frame: Frame,
    /// The sampled history, at [`ShockSolution::times_s`].
    #[serde(skip)]
    pub values: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SrsCurve {
    pub point: String,
    pub component: String,
    pub unit: String,
    /// [f_hz, maximax].
    pub maximax: Vec<[f64; 2]>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Srs {
    pub q: f64,
    pub unit: String,
    /// [f_hz, maximax] of the base input.
    pub input: Vec<[f64; 2]>,
    /// Each translational absolute acceleration of the CG and the points.
    pub responses: Vec<SrsCurve>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PulseSummary {
    pub shape: PulseShape,
    pub peak: f64,
    pub unit: String,
    pub duration_s: f64,
    /// The base's velocity change ∫a dt.
    pub velocity_change: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShockSolution {
    pub name: String,
    pub direction: [f64; 3],
    pub pulse: PulseSummary,
    pub window_s: f64,
    /// The longest sample step (the integration is exact; the step sets where peaks are
    /// looked for before they are refined between samples).
    pub max_step_s: f64,
    /// "modal" (uncoupled modes) or "direct" (the 6×6 system, for isolator dampers).
    pub path: &'static str,
    pub responses: Vec<ShockResponse>,
    pub srs: Srs,
    pub margins: Vec<Margin>,
    #[serde(skip)]
    pub times_s: Vec<f64>,
    /// The base acceleration at `times_s`.
    #[serde(skip)]
    pub input: Vec<f64>,
}

/// The transient response of every output to one shock.
pub fn solve_shock(model: &Model, modes: &Modes, shock: &Shock) -> Result<ShockSolution> {
    let m = mass_matrix(model);
    let t = Vector6::new(
        shock.direction.x,
        shock.direction.y,
        shock.direction.z,
        0.0,
        0.0,
        0.0,
    );
    let zeta = modal_damping(model, modes);
    if let Some(mode) = modes.modes.iter().find(|m| m.eigenvalue <= 0.0) {
        return Err(Error::Numerics(format!(
            "mode {} has zero frequency (a mechanism): the body has no shock response",
            mode.number
        )));
    }
    let has_dampers = model.isolators.iter().any(|i| i.damping.is_some());
    // u are modal coordinates (y = Φ·u) or y itself (S = I).
    let (shapes, equations, path) = if has_dampers {
        let m_inv = m
            .try_inverse()
            .ok_or_else(|| Error::Numerics("the mass matrix is singular".into()))?;
        let g = model.damping.structural.unwrap_or(0.0);
        let c = viscous_damping_matrix(model, modes, g);
        let k = stiffness_matrix(model);
        let eq = Equations::new(&(m_inv * k), &(m_inv * c), &(-t))?;
        (Matrix6::identity(), eq, "direct")
    } else {
        let phi = modes.shape_matrix();
        let omega2 = Matrix6::from_diagonal(&Vector6::from_fn(|r, _| modes.modes[r].eigenvalue));
        let damping = Matrix6::from_diagonal(&Vector6::from_fn(|r, _| {
            2.0 * zeta[r] * modes.modes[r].angular_frequency
        }));
        let gamma = phi.transpose() * m * t;
        (phi, Equations::new(&omega2, &damping, &(-gamma))?, "modal")
    };
    let (stiffness_u, damping_u) = equations.blocks();

    let pulse = &shock.pulse;
    let shortest = pulse
        .segments
        .iter()
        .map(|s| s.end() - s.start())
        .fold(f64::INFINITY, f64::min);
    let highest = modes.modes[5].frequency_hz;
    let max_step = (shortest / SAMPLES_PER_PIECE).min(1.0 / (SAMPLES_PER_PERIOD * highest));
    let window = shock
        .window_s
        .unwrap_or(pulse.duration_s + 10.0 / modes.modes[0].frequency_hz);
    let history = equations.integrate(&pulse.segments, window, max_step)?;

    let mut responses = Vec::new();
    let mut margins = Vec::new();
    let mut substeps = Substeps::new();
    for o in outputs(model) {
        let k = o.kinematics();
        let rs = Vector6::from(k.row).transpose() * shapes;
        let (a, b) = match k.quantity {
            Quantity::Displacement | Quantity::Deflection => (rs, rs * 0.0),
            Quantity::Velocity => (rs * 0.0, rs),
            Quantity::Acceleration => (-(rs * stiffness_u), -(rs * damping_u)),
            Quantity::Force => (rs * k.spring[0], rs * k.spring[1]),
        };
        let c = State::from_fn(|i, _| if i < 6 { a[i] } else { b[i - 6] });
        let mut refine = |k, sign| equations.refine(&history, &mut substeps, &c, k, sign);
        let response = peaks(
            &history,
            &c,
            &mut refine,
            o.point,
            k.quantity,
            o.component,
            o.units,
        );
        if k.quantity == Quantity::Deflection {
            margins.extend(margins::deflection_margin(model, &shock.name, &response));
        }
        responses.push(response);
    }

    let srs_frequencies = srs::frequencies(&shock.srs);
    let (knots_t, knots_a) = input_knots(shock);
    let srs_input = srs::maximax(&knots_t, &knots_a, &srs_frequencies, shock.srs.q);
    let srs_responses = responses
        .iter()
        .filter(|r| r.quantity == Quantity::Acceleration && r.component.starts_with('T'))
        .map(|r| SrsCurve {
            point: r.point.clone(),
            component: r.component.clone(),
            unit: r.unit.clone(),
            maximax: srs::maximax(&history.times, &r.values, &srs_frequencies, shock.srs.q),
        })
        .collect();
    let input = history.times.iter().map(|&t| pulse.at(t)).collect();
    let velocity_change = pulse
        .segments
        .iter()
        .map(|s| match *s {
            crate::model::Segment::Linear { t0, t1, a0, a1 } => trapezoid_segment(t0, t1, a0, a1),
            crate::model::Segment::HalfSine { t0, t1, peak } => {
                2.0 * peak * (t1 - t0) / std::f64::consts::PI
            }
        })
        .sum();
    let acceleration_unit = model.units.acceleration_symbol();
    Ok(ShockSolution {
        name: shock.name.clone(),
        direction: shock.direction.into(),
        pulse: PulseSummary {
            shape: pulse.shape,
            peak: pulse.peak,
            unit: acceleration_unit.clone(),
            duration_s: pulse.duration_s,
            velocity_change,
        },
        window_s: window,
        max_step_s: max_step,
        path,
        responses,
        srs: Srs {
            q: shock.srs.q,
            unit: acceleration_unit,
            input: srs_input,
            responses: srs_responses,
        },
        margins,
        times_s: history.times,
        input,
    })
}

/// One output's history, its sampled extremes refined between samples by `refine(k, sign)`.
fn peaks(
    history: &History,
    c: &State,
    refine: &mut impl FnMut(usize, f64) -> (f64, f64),
    point: String,
    quantity: Quantity,
    component: String,
    unit: String,
) -> ShockResponse {
    let values: Vec<f64> = history.states.iter().map(|z| c.dot(z)).collect();
    let arg = |better: fn(f64, f64) -> bool| {
        (0..values.len()).fold(0, |best, i| {
            if better(values[i], values[best]) {
                i
            } else {
                best
            }
        })
    };
    let (t_max, max) = refine(arg(|a, b| a > b), 1.0);
    let (t_min, min) = refine(arg(|a, b| a < b), -1.0);
    let (peak, time_of_peak_s) = if max == 0.0 && min == 0.0 {
        (0.0, 0.0)
    } else if max.abs() >= min.abs() {
        (max.abs(), t_max)
    } else {
        (min.abs(), t_min)
    };
    let frame = match quantity {
        Quantity::Acceleration => Frame::Absolute,
        _ => Frame::Relative,
    };
    ShockResponse {
        point,
        quantity,
        component,
        peak,
        max,
        min,
        time_of_peak_s,
        unit,
        frame,
        values,
    }
}

/// The pulse as knots of a piecewise-linear signal (a half-sine in fine chords, a jump as two
/// knots at one time), ending at zero.
pub fn input_knots(shock: &Shock) -> (Vec<f64>, Vec<f64>) {
    let mut t = vec![0.0];
    let mut a = vec![0.0];
    for s in &shock.pulse.segments {
        let (t0, t1) = (s.start(), s.end());
        let n = match s {
            crate::model::Segment::Linear { .. } => 1,
            crate::model::Segment::HalfSine { .. } => CHORDS_PER_HALF_SINE,
        };
        t.push(t0);
        a.push(s.at(t0));
        for i in 1..=n {
            let ti = if i == n {
                t1
            } else {
                t0 + (t1 - t0) * i as f64 / n as f64
            };
            t.push(ti);
            a.push(s.at(ti));
        }
    }
    let end = t[t.len() - 1];
    t.push(end);
    a.push(0.0);
    (t, a)
}
