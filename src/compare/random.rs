//! Random response: RMS and PSD of each FE curve against the native response evaluated on the
//! curve's own frequencies with the model's integration rule.

use super::fe::FeFile;
use super::modes::print_floor;
use crate::error::{Error, Result};
use crate::model::{Excitation, Model};
use crate::nastran::deck::{CG_GRID, point_grid};
use crate::nastran::results::{Curve, Solver};
use crate::solve::Modes;
use crate::solve::random::{Quantity, Response, solve_random_on};
use serde::Serialize;

/// The measured perturbation of a large-mass base drive (10⁶ × the body's mass) on RMS values.
pub const LARGE_MASS_FLOOR: f64 = 4e-5;
/// Bound of the error from densifying a log-log ASD into NASTRAN-95's linearly interpolated
/// TABRND1 (40 points per segment).
pub const DENSIFIED_TABLE_FLOOR: f64 = 4e-8;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RmsDelta {
    pub excitation: String,
    pub point: String,
    pub quantity: Quantity,
    pub component: String,
    pub units: String,
    pub native: f64,
    pub fe: f64,
    pub delta_pct: f64,
    /// What the data can resolve, in per cent: the FE's printed digits, a large-mass drive, a
    /// densified table.
    pub floor_pct: f64,
    pub fe_file: String,
    pub grid: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PsdDelta {
    pub excitation: String,
    pub point: String,
    pub quantity: Quantity,
    pub component: String,
    pub units: String,
    /// Largest |10·log10(PSD_FE / PSD_native)| over the curve.
    pub max_db: f64,
    /// RMS over the curve of the dB difference.
    pub rms_db: f64,
    /// Frequency response assurance criterion of the two curves.
    pub frac: f64,
    /// dB equivalent of the floor.
    pub floor_db: f64,
    pub points: usize,
    /// Frequencies, native PSD and FE PSD, for plots.
    #[serde(skip)]
    pub curve: Vec<[f64; 3]>,
}

fn quantity_of(name: &str) -> Option<Quantity> {
    match name {
        "DISPLACEMENT" | "DISP" => Some(Quantity::Displacement),
        "VELOCITY" | "VELO" => Some(Quantity::Velocity),
        "ACCELERATION" | "ACCE" => Some(Quantity::Acceleration),
        _ => None,
    }
}

fn point_of(model: &Model, grid: u32) -> Option<String> {
    if grid as i64 == CG_GRID {
        return Some("cg".into());
    }
    model
        .points
        .iter()
        .enumerate()
        .find(|(j, _)| point_grid(*j) == grid as i64)
        .map(|(_, p)| p.name.clone())
}

fn component_of(c: u32) -> Option<String> {
    match c {
        1..=3 => Some(format!("T{c}")),
        4..=6 => Some(format!("R{}", c - 3)),
        _ => None,
    }
}

pub fn compare_curves(
    model: &Model,
    native: &Modes,
    default_excitation: Option<&str>,
    files: &[FeFile],
    large_mass: bool,
    warnings: &mut Vec<String>,
) -> Result<(Vec<RmsDelta>, Vec<PsdDelta>)> {
    let mut rms = Vec::new();
    let mut psd = Vec::new();
    // Native responses per excitation and distinct FE frequency grid (usually one each).
    let mut cache: Vec<(String, Vec<f64>, Vec<Response>)> = Vec::new();
    for file in files {
        let large_mass = large_mass || file.solver == Solver::Nastran95;
        let curves: Vec<&Curve> = file
            .results
            .curves
            .iter()
            .filter(|c| c.kind == "PSDF")
            .collect();
        if curves.is_empty() {
            continue;
        }
        let name = file
            .excitation
            .as_deref()
            .or(default_excitation)
            .ok_or_else(|| {
                Error::Unsupported(format!(
                    "{}: PSD curves but the model has no [[excitation]]",
                    file.path.display()
                ))
            })?;
        let excitation: &Excitation = model
            .excitations
            .iter()
            .find(|e| e.name == name)
            .ok_or_else(|| {
                Error::Unsupported(format!("the model has no excitation named \"{name}\""))
            })?;
        for curve in curves {
            let (Some(quantity), Some(point), Some(component)) = (
                quantity_of(&curve.quantity),
                point_of(model, curve.grid),
                component_of(curve.component),
            ) else {
                warnings.push(format!(
                    "{}: curve {} grid {} component {} is not a response of this model: skipped",
                    file.path.display(),
                    curve.quantity,
                    curve.grid,
                    curve.component
                ));
                continue;
            };
            let frequencies: Vec<f64> = curve.points.iter().map(|p| p[0]).collect();
            if frequencies.len() < 2 {
                warnings.push(format!(
                    "{}: curve {} grid {} component {} has no printed points: skipped",
                    file.path.display(),
                    curve.quantity,
                    curve.grid,
                    curve.component
                ));
                continue;
            }
            let cached = cache
                .iter()
                .position(|(e, f, _)| e == name && *f == frequencies);
            let responses = match cached {
                Some(i) => &cache[i].2,
                None => {
                    let r =
                        solve_random_on(model, native, excitation, &frequencies, model.rms_rule)?;
                    cache.push((name.to_string(), frequencies.clone(), r));
                    &cache[cache.len() - 1].2
                }
            };
            let Some(n) = responses
                .iter()
                .find(|r| r.point == point && r.quantity == quantity && r.component == component)
            else {
                continue;
            };
            let fe_rms = curve.rms.unwrap_or_else(|| trapezoid_rms(curve));
            let mut floor = print_floor(fe_rms);
            if large_mass {
                floor += LARGE_MASS_FLOOR;
            }
            if file.solver == Solver::Nastran95 {
                floor += DENSIFIED_TABLE_FLOOR;
            }
            rms.push(RmsDelta {
                excitation: name.to_string(),
                point: point.clone(),
                quantity,
                component: component.clone(),
                units: n.units.clone(),
                native: n.rms,
                fe: fe_rms,
                // Set against the largest component below, for responses the drive leaves at zero.
                delta_pct: 0.0,
                floor_pct: floor * 100.0,
                fe_file: file.path.display().to_string(),
                grid: curve.grid,
            });
            let delta = psd_delta(curve, n, point, component, floor);
            // A response the drive leaves at zero has no PSD to compare in dB.
            if delta.points > 0 {
                psd.push(delta);
            }
        }
    }
    set_rms_deltas(&mut rms);
    Ok((rms, psd))
}

/// Relative RMS differences. A component the drive leaves at (numerical) zero — T1 under a
/// z drive — is measured against the largest RMS of the same quantity at the same point, so that
/// round-off against a printed 0 reads as agreement, not as a 100 % error.
fn set_rms_deltas(rms: &mut [RmsDelta]) {
    let largest: Vec<f64> = rms
        .iter()
        .map(|r| {
            rms.iter()
                .filter(|o| {
                    o.excitation == r.excitation && o.point == r.point && o.quantity == r.quantity
                })
                .map(|o| o.native.abs())
                .fold(0.0, f64::max)
        })
        .collect();
    for (r, big) in rms.iter_mut().zip(largest) {
        let scale = r.native.abs().max(1e-9 * big);
        r.delta_pct = if scale > 0.0 {
            (r.fe - r.native) / scale * 100.0
        } else {
            0.0
        };
    }
}

fn trapezoid_rms(curve: &Curve) -> f64 {
    curve
        .points
        .windows(2)
        .map(|w| 0.5 * (w[0][1] + w[1][1]) * (w[1][0] - w[0][0]))
        .sum::<f64>()
        .sqrt()
}

fn psd_delta(
    curve: &Curve,
    native: &Response,
    point: String,
    component: String,
    floor: f64,
) -> PsdDelta {
    let mut max_db: f64 = 0.0;
    let mut sum_db2 = 0.0;
    let mut counted = 0usize;
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    let mut data = Vec::with_capacity(curve.points.len());
    for (p, &n) in curve.points.iter().zip(&native.psd) {
        let fe = p[1];
        data.push([p[0], n, fe]);
        ab += fe * n;
        aa += fe * fe;
        bb += n * n;
        if fe > 0.0 && n > 0.0 {
            let db = 10.0 * (fe / n).log10();
            max_db = max_db.max(db.abs());
            sum_db2 += db * db;
            counted += 1;
        }
    }
    // The curve's printed digits bound each PSD value, on top of the RMS floor (in power: ×2).
    let point_floor = curve
        .points
        .iter()
        .map(|p| print_floor(p[1]))
        .fold(0.0, f64::max);
    PsdDelta {
        excitation: native.excitation.clone(),
        point,
        quantity: native.quantity,
        component,
        units: format!("({})^2/Hz", native.units),
        max_db,
        rms_db: if counted > 0 {
            (sum_db2 / counted as f64).sqrt()
        } else {
            0.0
        },
        frac: if aa > 0.0 && bb > 0.0 {
            ab * ab / (aa * bb)
        } else {
            0.0
        },
        floor_db: 10.0 * (1.0 + 2.0 * floor + point_floor).log10(),
        points: counted,
        curve: data,
    }
}
