//! Random response to base excitation (SPEC §4): base translation along a unit direction d with
//! acceleration ASD S_a(f), influence vector T = [d; 0], relative coordinates Y = X − T·x_b, so
//! M Ÿ + C Ẏ + K(1 + iG) Y = −M T ẍ_b. Every output is |H(f)|²·S_a(f) on the analysis grid, with
//! its RMS by the model's rule, a converged RMS beside it, N0, 3σ and the expected peak.
//!
//! - Absolute acceleration at the CG (T1–T3, R1–R3) and at each named point (T1–T3) is
//!   r·T − ω² r·Y; absolute velocity and displacement PSDs are the acceleration PSD over ω², ω⁴.
//! - An isolator's deflection is its p, q, r rows of λᵀB_i applied to Y, and its force is
//!   (k(1 + iG) + iωc)·δ per axis — from the complex response, never by differencing PSDs. Only
//!   the isolator's own springs and dampers carry force; modal-ratio and Rayleigh damping are not
//!   elements and add none.
//! - Proportional damping (modal ratio, Rayleigh, structural) takes the modal sum with
//!   mass-normalised shapes; isolator dampers make C non-proportional and the complex 6×6 system
//!   is solved at each frequency, with modal-ratio and Rayleigh damping added into C.

pub mod repeated;
mod statistics;
pub(crate) mod transfer;

pub use statistics::{expected_peak, trapezoid, trapezoid_segment};

use crate::error::{Error, Result};
use crate::model::{Excitation, Model, RmsRule, frequency_grid};
use crate::solve::Modes;
use crate::solve::matrices::{mass_matrix, rigid_transfer};
use nalgebra::Vector6;
use serde::Serialize;
use std::f64::consts::PI;
use transfer::{BLOCK, Transfer};

/// Fewer analysis frequencies than this inside a mode's half-power band draws a warning.
pub const MIN_POINTS_PER_HALF_POWER_BAND: usize = 5;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    Displacement,
    Velocity,
    Acceleration,
    /// Relative displacement across an isolator.
    Deflection,
    /// Force through an isolator.
    Force,
}

impl Quantity {
    /// The name as it serializes: "displacement", "velocity", …
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Displacement => "displacement",
            Quantity::Velocity => "velocity",
            Quantity::Acceleration => "acceleration",
            Quantity::Deflection => "deflection",
            Quantity::Force => "force",
        }
    }
}

/// One output: a response quantity at a point along one component.
#[derive(Debug, Clone, PartialEq)]
pub struct Output {
    /// "cg", a point name or "isolator:NAME".
    pub point: String,
    pub quantity: Quantity,
    /// "T1".."T3", "R1".."R3" or "p", "q", "r".
    pub component: String,
    /// Units of the amplitude (the PSD is in units²/Hz).
    pub units: String,
    /// r: the output's relative displacement is r·Y.
    row: [f64; 6],
    /// Spring rate and damper coefficient along the component (forces only).
    spring: [f64; 2],
}

impl Output {
    pub fn kinematics(&self) -> Kinematics {
        Kinematics {
            quantity: self.quantity,
            row: self.row,
            spring: self.spring,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Response {
    pub excitation: String,
    pub point: String,
    pub quantity: Quantity,
    pub component: String,
    pub units: String,
    /// RMS by the model's rule over the analysis grid.
    pub rms: f64,
    /// RMS of the PSD integrated to convergence between the first and last analysis frequency.
    pub rms_exact: f64,
    /// Rate of positive zero crossings, sqrt(∫f²S df / ∫S df), by the grid's rule.
    pub n0_hz: f64,
    pub three_sigma: f64,
    /// Davenport's expected largest peak over the excitation's `duration_s`.
    pub expected_peak: Option<f64>,
    /// PSD on the analysis grid, in units²/Hz.
    #[serde(skip)]
    pub psd: Vec<f64>,
}

/// Miles' single-degree-of-freedom estimate for the mode that moves most mass along the drive.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MilesEstimate {
    pub excitation: String,
    /// 1-based mode number.
    pub mode: usize,
    pub frequency_hz: f64,
    /// Q = 1/(2ζ).
    pub q: f64,
    /// S_a(f_n) in g²/Hz.
    pub asd_g2_per_hz: f64,
    /// sqrt(π/2 · f_n · Q · S_a(f_n)).
    pub grms: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RandomSolution {
    pub frequencies_hz: Vec<f64>,
    pub rms_rule: RmsRule,
    /// Equivalent viscous damping ratio of each mode.
    pub modal_damping_ratio: Vec<f64>,
    pub responses: Vec<Response>,
    pub miles: Vec<MilesEstimate>,
    pub warnings: Vec<String>,
}

/// What the transfer functions need of an output: its quantity, r (the output's relative
/// displacement is r·Y) and, for forces, the spring rate and damper coefficient along it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    pub quantity: Quantity,
    pub row: [f64; 6],
    pub spring: [f64; 2],
}

/// Where an output sits: the CG, a named point or an isolator (indices into the model).
#[derive(Debug, Clone, Copy)]
enum Site {
    Cg,
    Point(usize),
    Isolator(usize),
}

const ABSOLUTE: [Quantity; 3] = [
    Quantity::Displacement,
    Quantity::Velocity,
    Quantity::Acceleration,
];
const CG_COMPONENTS: [&str; 6] = ["T1", "T2", "T3", "R1", "R2", "R3"];
const ISOLATOR_COMPONENTS: [&str; 3] = ["p", "q", "r"];

/// The fixed order of the outputs: the CG, then each named point (displacement, velocity,
/// acceleration), then each isolator (deflection, then force); `emit` gets each output's site,
/// component index and kinematics. One layout serves the named outputs and the bare numbers.
fn layout(model: &Model, mut emit: impl FnMut(Site, usize, Kinematics)) {
    let cg = &model.body.cg;
    for quantity in ABSOLUTE {
        for i in 0..6 {
            let row = std::array::from_fn(|j| if i == j { 1.0 } else { 0.0 });
            let spring = [0.0; 2];
            emit(
                Site::Cg,
                i,
                Kinematics {
                    quantity,
                    row,
                    spring,
                },
            );
        }
    }
    for (p, point) in model.points.iter().enumerate() {
        let b = rigid_transfer(&point.position, cg);
        for quantity in ABSOLUTE {
            for i in 0..3 {
                let row = std::array::from_fn(|j| b[(i, j)]);
                let spring = [0.0; 2];
                emit(
                    Site::Point(p),
                    i,
                    Kinematics {
                        quantity,
                        row,
                        spring,
                    },
                );
            }
        }
    }
    for (n, iso) in model.isolators.iter().enumerate() {
        let local = iso.axes.transpose() * rigid_transfer(&iso.position, cg);
        let dampers = iso.damping.unwrap_or([0.0; 3]);
        for quantity in [Quantity::Deflection, Quantity::Force] {
            for i in 0..3 {
                let row = std::array::from_fn(|j| local[(i, j)]);
                let spring = [iso.stiffness[i], dampers[i]];
                emit(
                    Site::Isolator(n),
                    i,
                    Kinematics {
                        quantity,
                        row,
                        spring,
                    },
                );
            }
        }
    }
}

/// Every output's kinematics in the order of [`outputs`], into a reused buffer: what a perturbed
/// copy of a model needs, without the names.
pub fn kinematics_into(model: &Model, all: &mut Vec<Kinematics>) {
    all.clear();
    layout(model, |_, _, k| all.push(k));
}

/// Every output of the model, in a fixed order: the CG, then each named point (displacement,
/// velocity, acceleration), then each isolator (deflection, then force).
pub fn outputs(model: &Model) -> Vec<Output> {
    let u = &model.units;
    let units = |quantity: Quantity, rotation: bool| match (quantity, rotation) {
        (Quantity::Displacement, false) | (Quantity::Deflection, _) => {
            u.length_symbol().to_string()
        }
        (Quantity::Displacement, true) => u.angle_symbol().to_string(),
        (Quantity::Velocity, false) => u.velocity_symbol(),
        (Quantity::Velocity, true) => format!("{}/{}", u.angle_symbol(), u.time),
        (Quantity::Acceleration, false) => u.acceleration_symbol(),
        (Quantity::Acceleration, true) => format!("{}/{}^2", u.angle_symbol(), u.time),
        (Quantity::Force, _) => u.force_symbol(),
    };
    let mut out = Vec::new();
    layout(model, |site, i, k| {
        let (point, component) = match site {
            Site::Cg => ("cg".to_string(), CG_COMPONENTS[i]),
            Site::Point(p) => (model.points[p].name.clone(), CG_COMPONENTS[i]),
            Site::Isolator(n) => (
                format!("isolator:{}", model.isolators[n].name),
                ISOLATOR_COMPONENTS[i],
            ),
        };
        out.push(Output {
            point,
            quantity: k.quantity,
            component: component.to_string(),
            units: units(k.quantity, matches!(site, Site::Cg) && i >= 3),
            row: k.row,
            spring: k.spring,
        });
    });
    out
}

/// Every excitation of the model on the model's own grid, with warnings and Miles' estimates.
pub fn solve_random(model: &Model, modes: &Modes) -> Result<RandomSolution> {
    let file = &model.source.path;
    if model.excitations.is_empty() {
        return Err(Error::model(
            file,
            "excitation",
            "missing: the random response needs at least one [[excitation]]",
        ));
    }
    if model.frequencies.is_empty() {
        return Err(Error::model(
            file,
            "frequencies",
            "missing: the random response needs an analysis grid",
        ));
    }
    let grid = frequency_grid(&model.frequencies, &modes.frequencies_hz());
    if grid.len() < 2 {
        return Err(Error::model(
            file,
            "frequencies",
            format!(
                "expected at least two analysis frequencies, found {}",
                grid.len()
            ),
        ));
    }
    let all = outputs(model);
    let zeta = transfer::modal_damping(model, modes);
    let mut responses = Vec::new();
    let mut warnings = Vec::new();
    let mut miles = Vec::new();
    for excitation in &model.excitations {
        let (r, w) =
            solve_excitation(model, modes, &zeta, excitation, &grid, model.rms_rule, &all)?;
        responses.extend(r);
        warnings.extend(w);
        match miles_estimate(model, modes, &zeta, excitation) {
            Some(m) => miles.push(m),
            None => warnings.push(format!(
                "excitation {}: no Miles' estimate, the dominant mode lies outside the ASD table",
                excitation.name
            )),
        }
    }
    warnings.extend(half_power_warnings(modes, &zeta, &grid));
    Ok(RandomSolution {
        frequencies_hz: grid,
        rms_rule: model.rms_rule,
        modal_damping_ratio: zeta.to_vec(),
        responses,
        miles,
        warnings,
    })
}

/// One excitation on a given grid (an FE solver's own frequencies, say), every output.
pub fn solve_random_on(
    model: &Model,
    modes: &Modes,
    excitation: &Excitation,
    frequencies_hz: &[f64],
    rule: RmsRule,
) -> Result<Vec<Response>> {
    solve_random_for(
        model,
        modes,
        excitation,
        frequencies_hz,
        rule,
        &outputs(model),
    )
}

/// One excitation on a given grid for chosen outputs (from [`outputs`]).
pub fn solve_random_for(
    model: &Model,
    modes: &Modes,
    excitation: &Excitation,
    frequencies_hz: &[f64],
    rule: RmsRule,
    outputs: &[Output],
) -> Result<Vec<Response>> {
    let zeta = transfer::modal_damping(model, modes);
    solve_excitation(
        model,
        modes,
        &zeta,
        excitation,
        frequencies_hz,
        rule,
        outputs,
    )
    .map(|(r, _)| r)
}

/// The grid part of one output's response: what follows from the PSD on the analysis grid alone.
#[derive(Debug, Clone, PartialEq)]
pub struct GridResponse {
    /// PSD on the analysis grid, in units²/Hz.
    pub psd: Vec<f64>,
    /// RMS by the rule over the analysis grid.
    pub rms: f64,
    /// Rate of positive zero crossings by the grid's rule.
    pub n0_hz: f64,
}

/// One excitation on a given grid for chosen outputs, the grid part only: the ASD on the grid,
/// the PSDs, the grid-rule RMS and N0 — everything of [`solve_random_for`] but `rms_exact` (the
/// converged integral, which needs the transfer functions between the grid points).
pub fn solve_random_grid(
    model: &Model,
    modes: &Modes,
    excitation: &Excitation,
    frequencies_hz: &[f64],
    rule: RmsRule,
    outputs: &[Output],
) -> Result<Vec<GridResponse>> {
    let zeta = transfer::modal_damping(model, modes);
    solve_grid(
        model,
        modes,
        &zeta,
        excitation,
        frequencies_hz,
        rule,
        outputs,
    )
    .map(|(g, _)| g)
}

/// The error for a frequency outside the excitation's ASD table, naming its key.
fn outside_error(model: &Model, excitation: &Excitation, f: f64) -> Error {
    Error::model(
        &model.source.path,
        format!("excitation.{}.asd", excitation.name),
        statistics::outside(&excitation.asd, f).to_string(),
    )
}

/// The grid part of one excitation, and the transfer functions it used.
fn solve_grid(
    model: &Model,
    modes: &Modes,
    zeta: &[f64; 6],
    excitation: &Excitation,
    frequencies_hz: &[f64],
    rule: RmsRule,
    outputs: &[Output],
) -> Result<(Vec<GridResponse>, Transfer)> {
    // Folded without short-circuits, so the checks vectorise; NaN fails both.
    let increasing = frequencies_hz
        .windows(2)
        .fold(true, |ok, w| ok & (w[1] > w[0]));
    let positive = frequencies_hz
        .iter()
        .fold(true, |ok, f| ok & f.is_finite() & (*f > 0.0));
    if frequencies_hz.len() < 2 || !increasing || !positive {
        return Err(Error::Numerics(
            "the random response needs at least two positive, strictly increasing frequencies"
                .into(),
        ));
    }
    let asd = &excitation.asd;
    let outside = |f: f64| outside_error(model, excitation, f);
    // The grid ascends, so only its ends can fall outside the table.
    for f in [frequencies_hz[0], frequencies_hz[frequencies_hz.len() - 1]] {
        asd.level(f).ok_or_else(|| outside(f))?;
    }
    let transfer = Transfer::new(
        model,
        modes,
        *zeta,
        &excitation.direction,
        outputs.iter().map(Output::kinematics),
    );
    refuse_undamped(model, modes, &transfer.modal_damping)?;

    let mut psd: Vec<Vec<f64>> = outputs
        .iter()
        .map(|_| Vec::with_capacity(frequencies_hz.len()))
        .collect();
    let mut gains = vec![[0.0; BLOCK]; outputs.len()];
    let mut levels = [0.0; BLOCK];
    for frequencies in frequencies_hz.chunks(BLOCK) {
        let levels = &mut levels[..frequencies.len()];
        asd.levels_model_units(frequencies, levels)
            .ok_or_else(|| outside(frequencies[0]))?;
        transfer.gains(frequencies, &mut gains);
        for (curve, gains) in psd.iter_mut().zip(&gains) {
            curve.extend(gains.iter().zip(levels.iter()).map(|(g, s)| g * s));
        }
    }
    let grid = psd
        .into_iter()
        .map(|psd| {
            let (m0, m2) = statistics::moments(frequencies_hz, &psd, rule);
            let rms = m0.sqrt();
            let n0_hz = if m0 > 0.0 { (m2 / m0).sqrt() } else { 0.0 };
            GridResponse { psd, rms, n0_hz }
        })
        .collect();
    Ok((grid, transfer))
}

/// The responses and the warnings (an exact integral that did not converge): the grid part,
/// then the converged integral beside it.
fn solve_excitation(
    model: &Model,
    modes: &Modes,
    zeta: &[f64; 6],
    excitation: &Excitation,
    frequencies_hz: &[f64],
    rule: RmsRule,
    outputs: &[Output],
) -> Result<(Vec<Response>, Vec<String>)> {
    let (grid, transfer) = solve_grid(
        model,
        modes,
        zeta,
        excitation,
        frequencies_hz,
        rule,
        outputs,
    )?;
    let band = (frequencies_hz[0], frequencies_hz[frequencies_hz.len() - 1]);
    // Round-off floor per output: 1e-12 of the largest mean square among the outputs of the same
    // point, quantity and unit (T1–T3 of the CG acceleration, say).
    let floors: Vec<f64> = outputs
        .iter()
        .map(|o| {
            let same =
                |p: &Output| p.point == o.point && p.quantity == o.quantity && p.units == o.units;
            outputs
                .iter()
                .zip(&grid)
                .filter(|(p, _)| same(p))
                .map(|(_, g)| g.rms * g.rms)
                .fold(0.0, f64::max)
                * 1e-12
        })
        .collect();
    let (exact, converged) = statistics::exact_integrals(
        &transfer,
        &excitation.asd,
        band,
        &modes.frequencies_hz(),
        &floors,
    )
    .map_err(|e| {
        Error::model(
            &model.source.path,
            format!("excitation.{}.asd", excitation.name),
            e.to_string(),
        )
    })?;
    let mut warnings = Vec::new();
    if !converged {
        warnings.push(format!(
            "excitation {}: the exact integral did not converge to 1e-9; rms_exact is the finest level's value",
            excitation.name
        ));
    }
    let responses = outputs
        .iter()
        .zip(grid)
        .zip(exact)
        .map(|((o, GridResponse { psd, rms, n0_hz }), exact)| Response {
            excitation: excitation.name.clone(),
            point: o.point.clone(),
            quantity: o.quantity,
            component: o.component.clone(),
            units: o.units.clone(),
            rms,
            rms_exact: exact.sqrt(),
            n0_hz,
            three_sigma: 3.0 * rms,
            expected_peak: excitation
                .duration_s
                .and_then(|t| expected_peak(rms, n0_hz, t)),
            psd,
        })
        .collect();
    Ok((responses, warnings))
}

/// An undamped mode has an unbounded resonance; no grid integrates it.
fn refuse_undamped(model: &Model, modes: &Modes, zeta: &[f64; 6]) -> Result<()> {
    for (mode, z) in modes.modes.iter().zip(zeta) {
        if mode.frequency_hz > 0.0 && *z <= 0.0 {
            return Err(Error::model(
                &model.source.path,
                "damping",
                format!(
                    "mode {} ({:.6} Hz) has no damping, so its resonance is unbounded: give [damping] \
                     modal_ratio, rayleigh or structural, or isolator dampers",
                    mode.number, mode.frequency_hz
                ),
            ));
        }
    }
    Ok(())
}

/// One warning per mode inside the grid whose half-power band f_r(1 ± ζ_r) holds fewer than
/// [`MIN_POINTS_PER_HALF_POWER_BAND`] analysis frequencies.
pub fn half_power_warnings(modes: &Modes, zeta: &[f64; 6], grid: &[f64]) -> Vec<String> {
    let (lo, hi) = (grid[0], grid[grid.len() - 1]);
    modes
        .modes
        .iter()
        .zip(zeta)
        .filter(|(m, _)| m.frequency_hz >= lo && m.frequency_hz <= hi)
        .filter_map(|(m, z)| {
            let (a, b) = (m.frequency_hz * (1.0 - z), m.frequency_hz * (1.0 + z));
            let inside = grid.iter().filter(|&&f| f >= a && f <= b).count();
            (inside < MIN_POINTS_PER_HALF_POWER_BAND).then(|| {
                format!(
                    "mode {} ({:.4} Hz): only {inside} analysis {} inside its half-power band \
                     2ζf = {:.4} Hz (want ≥ {MIN_POINTS_PER_HALF_POWER_BAND}); the grid-rule RMS cannot be \
                     trusted there, compare rms_exact",
                    m.number,
                    m.frequency_hz,
                    if inside == 1 { "frequency" } else { "frequencies" },
                    b - a
                )
            })
        })
        .collect()
}

/// Miles' estimate sqrt(π/2 · f_n · Q · S_a(f_n)) for the mode with the largest effective mass
/// Γ_r² along the drive, with S_a in g²/Hz; None when f_n is outside the ASD table.
fn miles_estimate(
    model: &Model,
    modes: &Modes,
    zeta: &[f64; 6],
    excitation: &Excitation,
) -> Option<MilesEstimate> {
    let d = &excitation.direction;
    let mt = mass_matrix(model) * Vector6::new(d.x, d.y, d.z, 0.0, 0.0, 0.0);
    let (index, mode) = modes
        .modes
        .iter()
        .enumerate()
        .filter(|(_, m)| m.frequency_hz > 0.0)
        .max_by(|(_, a), (_, b)| {
            let gamma = |m: &crate::solve::Mode| Vector6::from(m.shape).dot(&mt).powi(2);
            gamma(a).total_cmp(&gamma(b))
        })?;
    let g = model.units.gravity;
    let asd_g2_per_hz = excitation.asd.level_model_units(mode.frequency_hz)? / (g * g);
    let q = 1.0 / (2.0 * zeta[index]);
    Some(MilesEstimate {
        excitation: excitation.name.clone(),
        mode: mode.number,
        frequency_hz: mode.frequency_hz,
        q,
        asd_g2_per_hz,
        grms: (PI / 2.0 * mode.frequency_hz * q * asd_g2_per_hz).sqrt(),
    })
}
