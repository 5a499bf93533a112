//! Random response: RMS of each FE curve against the native RMS on the model's own grid with
//! its integration rule — the FE lines are judged against that grid (`lines`), so lines too
//! coarse for the resonances cannot agree by missing the peaks on both sides — and its PSD
//! against the native PSD on the curve's own frequencies: that comparison is point by point.

use super::Tolerances;
use super::fe::FeFile;
use super::lines::{LineCoverage, file_coverage};
use super::modes::print_floor;
use super::psd::{band_differences, db_difference};
use crate::error::{Error, Result};
use crate::model::{Excitation, Model, frequency_grid};
use crate::nastran::deck::{CG_GRID, point_grid};
use crate::nastran::results::{Curve, Solver};
use crate::solve::Modes;
use crate::solve::random::transfer::modal_damping;
use crate::solve::random::{
    Quantity, Response, half_power_warnings, solve_random_on, trapezoid_segment,
};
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
    /// By the model's rule on the model's own grid.
    pub native: f64,
    /// The native PSD integrated to convergence between the grid's ends (`rms_exact`): what
    /// `native` tends to when the grid is too coarse for a half-power band.
    pub native_exact: f64,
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
    /// Largest |10·log10(PSD_FE / PSD_native)| where either curve is within the dynamic range
    /// of its peak.
    pub max_db: f64,
    /// Frequency of `max_db`.
    pub max_at_hz: f64,
    /// RMS of the dB difference over the same frequencies.
    pub rms_db: f64,
    /// The dynamic range the dB difference was taken over.
    pub dynamic_range_db: f64,
    /// Share of the printed frequencies left out as below the range, in per cent.
    pub excluded_pct: f64,
    /// The 1/3-octave band of the largest |dB| difference of mean square, among the bands
    /// holding at least the tolerance's share of the native mean square.
    pub band_db: f64,
    pub band_hz: f64,
    /// That band's share of the native mean square, in per cent.
    pub band_share_pct: f64,
    /// Bands compared.
    pub bands: usize,
    /// The whole curve lies below the dynamic range of the largest component at the point (a
    /// component the drive leaves at round-off): judged by its RMS against that component, not
    /// dB by dB.
    pub round_off: bool,
    /// Frequency response assurance criterion of the two curves.
    pub frac: f64,
    /// dB equivalent of the floor.
    pub floor_db: f64,
    /// Frequencies compared dB by dB.
    pub points: usize,
    pub fe_file: String,
    /// Frequencies, native PSD and FE PSD, for plots.
    #[serde(skip)]
    pub curve: Vec<[f64; 3]>,
}

/// The response quantity an FE curve's printed name stands for.
pub(crate) fn quantity_of(name: &str) -> Option<Quantity> {
    match name {
        "DISPLACEMENT" | "DISP" => Some(Quantity::Displacement),
        "VELOCITY" | "VELO" => Some(Quantity::Velocity),
        "ACCELERATION" | "ACCE" => Some(Quantity::Acceleration),
        _ => None,
    }
}

/// The response point an FE curve's grid stands for: an imported deck's own point grids first,
/// then the harness's numbering (which decks regenerated from the model use).
fn point_of(model: &Model, grid: u32) -> Option<String> {
    let imported = model.numbering.as_ref().and_then(|n| {
        n.points
            .iter()
            .find(|p| p.grid == grid)
            .map(|p| p.name.clone())
    });
    if imported.is_some() {
        return imported;
    }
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

/// The component name (T1..T3, R1..R3) of a Nastran component number.
pub(crate) fn component_of(c: u32) -> Option<String> {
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
    tolerances: &Tolerances,
    warnings: &mut Vec<String>,
) -> Result<Curves> {
    let mut rms = Vec::new();
    let mut psd = Vec::new();
    // The excitations with FE curves, and the response grids each has a curve of.
    let mut printed: Vec<(String, Vec<u32>)> = Vec::new();
    // Native responses per excitation and distinct frequency grid: the FE's lines, for the
    // PSDs, and the model's grid, for the RMS (one solution when the FE printed that grid).
    let mut cache = NativeCache::default();
    let mut lines: Vec<LineCoverage> = Vec::new();
    let random_run = files
        .iter()
        .any(|f| f.results.curves.iter().any(|c| c.kind == "PSDF"));
    let grid = if random_run {
        model_grid(model, native, warnings)
    } else {
        None
    };
    let extent = body_extent(model);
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
                Error::Mismatch(format!(
                    "{}: PSD curves but the model has no [[excitation]]",
                    file.path.display()
                ))
            })?;
        let excitation: &Excitation = model
            .excitations
            .iter()
            .find(|e| e.name == name)
            .ok_or_else(|| {
                Error::Mismatch(format!("the model has no excitation named \"{name}\""))
            })?;
        let at = match printed.iter().position(|(e, _)| e == name) {
            Some(i) => i,
            None => {
                printed.push((name.to_string(), Vec::new()));
                printed.len() - 1
            }
        };
        printed[at].1.extend(
            curves
                .iter()
                .filter(|c| c.points.len() >= 2)
                .map(|c| c.grid),
        );
        let on_grid = match &grid {
            Some(grid) => {
                lines.extend(file_coverage(file, name, excitation, grid, &curves));
                Some(cache.solve(model, native, name, excitation, grid)?)
            }
            None => None,
        };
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
            let on_lines = cache.solve(model, native, name, excitation, &frequencies)?;
            let same = |r: &&Response| {
                r.point == point && r.quantity == quantity && r.component == component
            };
            let Some(n) = cache.responses(on_lines).iter().find(same) else {
                continue;
            };
            // Without a model grid (an imported modes deck's model) the FE's lines stand in.
            let on_grid = on_grid
                .and_then(|i| cache.responses(i).iter().find(same))
                .unwrap_or(n);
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
                native: on_grid.rms,
                native_exact: on_grid.rms_exact,
                fe: fe_rms,
                // Set against the largest component below, for responses the drive leaves at zero.
                delta_pct: 0.0,
                floor_pct: floor * 100.0,
                fe_file: file.path.display().to_string(),
                grid: curve.grid,
            });
            let largest_peak = largest_at_point(cache.responses(on_lines), n, extent);
            let delta = psd_delta(
                curve,
                n,
                (point, component),
                floor,
                largest_peak,
                tolerances,
                file.path.display().to_string(),
            );
            // A response the drive leaves at zero has no PSD to compare in dB.
            if delta.points > 0 || delta.round_off {
                psd.push(delta);
            }
        }
    }
    set_rms_deltas(&mut rms);
    let missing = printed
        .iter()
        .flat_map(|(excitation, grids)| {
            response_points(model)
                .into_iter()
                .filter(|(_, grid)| !grids.contains(grid))
                .map(move |(point, grid)| format!("{excitation}: {point} (grid {grid})"))
        })
        .collect();
    Ok(Curves {
        rms,
        psd,
        missing,
        lines,
    })
}

/// Native random responses, solved once per excitation and frequency grid.
#[derive(Default)]
struct NativeCache(Vec<(String, Vec<f64>, Vec<Response>)>);

impl NativeCache {
    /// The index of the responses to `excitation` on `frequencies`, solving them the first time.
    fn solve(
        &mut self,
        model: &Model,
        native: &Modes,
        name: &str,
        excitation: &Excitation,
        frequencies: &[f64],
    ) -> Result<usize> {
        if let Some(i) = self
            .0
            .iter()
            .position(|(e, f, _)| e == name && f == frequencies)
        {
            return Ok(i);
        }
        let r = solve_random_on(model, native, excitation, frequencies, model.rms_rule)?;
        self.0.push((name.to_string(), frequencies.to_vec(), r));
        Ok(self.0.len() - 1)
    }

    fn responses(&self, at: usize) -> &[Response] {
        &self.0[at].2
    }
}

/// What the FE random files gave: RMS and PSD deltas, the model's response points they hold
/// no curve of (`excitation: point (grid n)`), and how each file's lines cover the model's grid.
pub struct Curves {
    pub rms: Vec<RmsDelta>,
    pub psd: Vec<PsdDelta>,
    pub missing: Vec<String>,
    pub lines: Vec<LineCoverage>,
}

/// The model's own analysis grid, with its too-few-lines-per-half-power-band warnings; None,
/// said in a warning, when the model has no `[frequencies]`.
fn model_grid(model: &Model, native: &Modes, warnings: &mut Vec<String>) -> Option<Vec<f64>> {
    if model.frequencies.is_empty() {
        warnings.push(
            "the model has no [frequencies]: the native RMS is taken on the FE's own lines, \
             which therefore cannot be judged"
                .into(),
        );
        return None;
    }
    let grid = frequency_grid(&model.frequencies, &native.frequencies_hz());
    warnings.extend(
        half_power_warnings(native, &modal_damping(model, native), &grid)
            .into_iter()
            .map(|w| format!("the model's grid, on which the native RMS is taken: {w}")),
    );
    Some(grid)
}

/// The response points every random deck of the model asks for, with their grids: an imported
/// deck's own point grids, else the harness's CG grid and point grids.
fn response_points(model: &Model) -> Vec<(String, u32)> {
    match &model.numbering {
        Some(n) => n.points.iter().map(|p| (p.name.clone(), p.grid)).collect(),
        None => std::iter::once(("cg".to_string(), CG_GRID as u32))
            .chain(
                model
                    .points
                    .iter()
                    .enumerate()
                    .map(|(j, p)| (p.name.clone(), point_grid(j) as u32)),
            )
            .collect(),
    }
}

/// The largest distance from the CG to an isolator or a response point: a rotation θ moves the
/// body there by θ·L, which puts a rotation's PSD on the scale of a translation's.
fn body_extent(model: &Model) -> f64 {
    model
        .isolators
        .iter()
        .map(|i| i.position)
        .chain(model.points.iter().map(|p| p.position))
        .map(|p| (p - model.body.cg).norm())
        .fold(0.0, f64::max)
}

/// The largest PSD of `n`'s quantity at its point, to tell a component the drive leaves at
/// round-off, in `n`'s units: a rotation θ weighs as the motion θ·L it gives at the body's
/// extent L, so that 1e-18 rad beside 1 mm is round-off, not a response to compare dB by dB.
fn largest_at_point(responses: &[Response], n: &Response, extent: f64) -> f64 {
    let weight = |r: &Response| {
        if r.component.starts_with('R') {
            extent * extent
        } else {
            1.0
        }
    };
    responses
        .iter()
        .filter(|r| r.point == n.point && r.quantity == n.quantity)
        .flat_map(|r| r.psd.iter().map(move |p| p * weight(r)))
        .fold(0.0, f64::max)
        / weight(n)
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
        .iter()
        .zip(curve.points.iter().skip(1))
        .map(|(a, b)| trapezoid_segment(a[0], b[0], a[1], b[1]))
        .sum::<f64>()
        .sqrt()
}

fn psd_delta(
    curve: &Curve,
    native: &Response,
    (point, component): (String, String),
    floor: f64,
    largest_peak: f64,
    tolerances: &Tolerances,
    fe_file: String,
) -> PsdDelta {
    let range = tolerances.psd_dynamic_range_db;
    let n = curve.points.len().min(native.psd.len());
    let frequencies: Vec<f64> = curve.points.iter().take(n).map(|p| p[0]).collect();
    let fe: Vec<f64> = curve.points.iter().take(n).map(|p| p[1]).collect();
    let reference = &native.psd[..n];
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    for (&f, &r) in fe.iter().zip(reference) {
        ab += f * r;
        aa += f * f;
        bb += r * r;
    }
    let own_peak = reference.iter().chain(&fe).copied().fold(0.0, f64::max);
    let round_off = own_peak < largest_peak * 10f64.powf(-range / 10.0);
    let db = db_difference(&frequencies, reference, &fe, range);
    let bands = if round_off {
        Vec::new()
    } else {
        band_differences(&frequencies, reference, &fe, tolerances.psd_band_share)
    };
    let worst_band = bands
        .iter()
        .max_by(|a, b| a.db.abs().total_cmp(&b.db.abs()));
    // The curve's printed digits bound each PSD value, on top of the RMS floor (in power: ×2).
    let point_floor = fe.iter().map(|&v| print_floor(v)).fold(0.0, f64::max);
    PsdDelta {
        excitation: native.excitation.clone(),
        point,
        quantity: native.quantity,
        component,
        units: format!("({})^2/Hz", native.units),
        max_db: db.max_db,
        max_at_hz: db.max_at_hz,
        rms_db: db.rms_db,
        dynamic_range_db: range,
        excluded_pct: db.excluded_share * 100.0,
        band_db: worst_band.map_or(0.0, |b| b.db),
        band_hz: worst_band.map_or(0.0, |b| b.band.centre_hz),
        band_share_pct: worst_band.map_or(0.0, |b| b.share * 100.0),
        bands: bands.len(),
        round_off,
        frac: if aa > 0.0 && bb > 0.0 {
            ab * ab / (aa * bb)
        } else {
            0.0
        },
        floor_db: 10.0 * (1.0 + 2.0 * floor + point_floor).log10(),
        points: db.compared,
        fe_file,
        curve: frequencies
            .iter()
            .zip(reference.iter().zip(&fe))
            .map(|(&f, (&r, &e))| [f, r, e])
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn response(component: &str, units: &str, psd: Vec<f64>) -> Response {
        Response {
            excitation: "z".into(),
            point: "cg".into(),
            quantity: Quantity::Displacement,
            component: component.into(),
            units: units.into(),
            rms: 0.0,
            rms_exact: 0.0,
            n0_hz: 0.0,
            three_sigma: 0.0,
            expected_peak: None,
            psd,
        }
    }

    /// Whether another solver's PSD `fe` (at 10 Hz) of the rotation beside a T3 of 2 mm²/Hz is
    /// judged by its RMS alone, and the dB difference otherwise.
    fn judged(native: f64, fe: f64) -> (bool, f64) {
        let responses = [
            response("T3", "mm", vec![1.0, 2.0]),
            response("R1", "rad", vec![native, 0.0]),
        ];
        let curve = Curve {
            kind: "PSDF".into(),
            quantity: "DISPLACEMENT".into(),
            grid: 1,
            component: 4,
            rms: None,
            zero_crossings_hz: None,
            points: vec![[10.0, fe], [20.0, 0.0]].into(),
        };
        let largest = largest_at_point(&responses, &responses[1], 500.0);
        // In rad²/Hz: 2 / 500² = 8e-6.
        assert!((largest - 8e-6).abs() < 1e-20);
        let point = ("cg".to_string(), "R1".to_string());
        let tolerances = Tolerances::identical_model();
        let d = psd_delta(
            &curve,
            &responses[1],
            point,
            0.0,
            largest,
            &tolerances,
            "f.pch".into(),
        );
        (d.round_off, d.max_db)
    }

    #[test]
    fn a_rotation_weighs_the_motion_it_gives_at_the_body_extent() {
        // 1e-36 rad²/Hz is 99 dB below the translation at 500 mm: round-off, and a quarter of it
        // (another solver's round-off) is no failure.
        let (round_off, db) = judged(1e-36, 0.25e-36);
        assert!(round_off && (db - 6.0206).abs() < 1e-4, "{db}");
        // 1e-6 rad²/Hz (0.25 mm²/Hz at 500 mm) is a real turn of the body: compared dB by dB.
        assert_eq!(judged(1e-6, 1e-6), (false, 0.0));
        let translation = response("T3", "mm", vec![2.0]);
        assert_eq!(
            largest_at_point(std::slice::from_ref(&translation), &translation, 500.0),
            2.0
        );
    }
}
