//! Shock pulses against a modal transient FE run (NASTRAN-95 rigid format 12, MSC SOL 112): the
//! SORT2 histories of the CG and the named points (displacement and velocity relative to the
//! base grid's own printed motion, acceleration absolute, as the native solution gives them)
//! and of the base itself, against the native solution evaluated at the FE's output times.
//!
//! Per response: the peak |value| (%), its time (% of the pulse's duration; judged only where
//! the next-highest peak of the native history is lower by more than the peak's floor, since
//! otherwise a tiny difference may pick the other peak), the largest difference over the
//! history relative to the peak, and for absolute translational accelerations and the base
//! input the maximax SRS (dB) over the model's band. Floors: half a unit in the last printed
//! digit of the FE's absolute values (a relative motion is a difference of two prints), plus
//! the FE's own step error: sampling a mode of ω_max between steps loses up to (ω_max·Δt)²/8 of
//! a peak and NASTRAN-95's three-step load average (P_{n−1} + P_n + P_{n+1})/3 another
//! (ω_max·Δt)²/3; the Newmark scheme's period error (ω·Δt)²/8 (β = 1/3) shifts a mode's phase
//! by that fraction of ω·t by time t (ω taken as the mean of the modes'); a change of the
//! pulse's slope is smeared over the average's three steps and a jump over one. On the
//! asymmetric case at Δt = 0.25 ms the differences stayed below these floors (peaks ≤ 0.51 %,
//! histories ≤ 1.5 % relative to the peak, SRS ≤ 0.18 dB).

mod history;

use super::modes::print_floor;
use super::{FeFile, file_label};
use crate::error::Result;
use crate::model::{Model, Shock};
use crate::nastran::deck::{BASE_MASTER_GRID, pulse_knots, response_grid};
use crate::nastran::results::TransientTable;
use crate::shock::{ShockResponse, ShockSolution, solve_shock, srs};
use crate::solve::{Modes, Quantity};
use history::{argmax_abs, next_peak, resample};
use serde::Serialize;
use std::collections::BTreeMap;
use std::collections::btree_map::Entry;

/// Where the base input is named in the deltas.
pub const BASE_INPUT: &str = "base";

/// One history, the model's and the FE's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShockDelta {
    pub shock: String,
    /// "cg", a point's name, or [`BASE_INPUT`] (the base acceleration along the pulse).
    pub point: String,
    pub quantity: &'static str,
    /// T1..R3, or "drive" for the base input.
    pub component: String,
    pub unit: String,
    /// "absolute" or "relative" (to the base).
    pub frame: &'static str,
    pub native_peak: f64,
    pub fe_peak: f64,
    /// 100·(fe_peak − native_peak)/native_peak.
    pub peak_pct: f64,
    pub peak_floor_pct: f64,
    pub native_time_s: f64,
    pub fe_time_s: f64,
    /// 100·(fe_time − native_time)/pulse duration.
    pub time_pct: f64,
    pub time_floor_pct: f64,
    /// False where the native history's next-highest peak is within the peak's floor of the
    /// highest: which of them the FE finds highest is then not a property of the model.
    pub time_judged: bool,
    /// 100·max|fe − native|/native_peak over the FE's output times.
    pub history_pct: f64,
    pub history_floor_pct: f64,
    pub history_worst_at_s: f64,
    pub fe_file: String,
    /// (time s, native, FE) at the FE's output times, for the report's plots; not in the JSON.
    #[serde(skip)]
    pub history: Vec<[f64; 3]>,
}

/// One maximax SRS, the model's and the FE's history's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SrsDelta {
    pub shock: String,
    pub point: String,
    pub component: String,
    /// max |20·log10(fe/native)| over the band.
    pub max_db: f64,
    pub at_hz: f64,
    pub floor_db: f64,
    pub fe_file: String,
    /// (natural frequency Hz, native, FE), for the report's plots; not in the JSON.
    #[serde(skip)]
    pub curve: Vec<[f64; 3]>,
}

/// Whether a file holds transient histories.
pub fn is_transient(file: &FeFile) -> bool {
    !file.results.transient.is_empty()
}

/// Everything the shock comparison found.
#[derive(Debug, Default)]
pub struct ShockComparison {
    pub deltas: Vec<ShockDelta>,
    pub srs: Vec<SrsDelta>,
    /// What the model asks that a file does not print.
    pub missing: Vec<String>,
}

/// The deltas of every transient file: each file's pulse is its manifest's (`FeFile::shock`),
/// else the one its name ends with as `deck` names it, else the model's only one; a file tied
/// to none in a model with several is compared with the first, with a warning.
pub fn compare_shock(
    model: &Model,
    modes: &Modes,
    files: &[FeFile],
    warnings: &mut Vec<String>,
) -> Result<ShockComparison> {
    let mut out = ShockComparison::default();
    let mut solved: BTreeMap<&str, ShockSolution> = BTreeMap::new();
    for file in files.iter().filter(|f| is_transient(f)) {
        let label = file_label(&file.path.display().to_string());
        let shock = match &file.shock {
            Some(name) => model.shocks.iter().find(|s| &s.name == name),
            None if let Some(named) = named_by_file(model, file) => Some(named),
            None => {
                if model.shocks.len() > 1 {
                    warnings.push(format!(
                        "{label}: the model has {} shocks; a transient run not tied to one is compared with the first, \"{}\"",
                        model.shocks.len(),
                        model.shocks[0].name
                    ));
                }
                model.shocks.first()
            }
        };
        let Some(shock) = shock else {
            out.missing.push(format!(
                "{label}: transient histories, but the model has no [[shock]] {}",
                file.shock.as_deref().unwrap_or("")
            ));
            continue;
        };
        // Solved once per pulse, however many FE runs of it are compared.
        let native = match solved.entry(shock.name.as_str()) {
            Entry::Occupied(e) => e.into_mut(),
            Entry::Vacant(e) => e.insert(solve_shock(model, modes, shock)?),
        };
        compare_file(model, modes, shock, native, file, &mut out);
    }
    Ok(out)
}

/// The pulse a file's name ends with as `deck` names its runs (`…_shock_NAME`), if one does.
fn named_by_file<'m>(model: &'m Model, file: &FeFile) -> Option<&'m Shock> {
    let stem = file.path.file_stem()?.to_str()?;
    model
        .shocks
        .iter()
        .find(|s| stem.ends_with(&format!("_shock_{}", s.name)))
}

/// The FE's step error at time t, as a fraction of a peak (see the module comment).
struct StepError {
    sampling: f64,
    /// The period error (ω̄·Δt)²/8 of the mean mode.
    period: f64,
    per_second: f64,
    step_s: f64,
    /// What the FE's smearing of the pulse adds to the base input's own history: NASTRAN-95
    /// averages the load over three steps, so a change of slope Δs moves the applied
    /// acceleration by Δs·Δt/3 there, and a jump is spread over a step.
    input_smear: f64,
    /// The same at the pulse's peak, where that is a corner or a jump.
    input_peak_smear: f64,
}

impl StepError {
    fn new(modes: &Modes, shock: &Shock, step_s: f64) -> StepError {
        let omega_max = modes
            .modes
            .iter()
            .map(|m| m.angular_frequency)
            .fold(0.0, f64::max);
        let mean = modes.modes.iter().map(|m| m.angular_frequency).sum::<f64>()
            / modes.modes.len().max(1) as f64;
        let knots = pulse_knots(shock);
        let (times, values): (Vec<f64>, Vec<f64>) = knots.into_iter().unzip();
        let slope = |i: usize| {
            let h = times[i + 1] - times[i];
            if h > 0.0 {
                (values[i + 1] - values[i]) / h
            } else {
                0.0
            }
        };
        // The smear at each inner knot: a jump whole, a change of slope Δs·Δt/3.
        let smear_at = |i: usize| {
            if times[i + 1] == times[i] {
                (values[i + 1] - values[i]).abs()
            } else if times[i - 1] == times[i] {
                (values[i] - values[i - 1]).abs()
            } else {
                (slope(i) - slope(i - 1)).abs() * step_s / 3.0
            }
        };
        let inner = 1..times.len().saturating_sub(1);
        let smear = inner.clone().map(smear_at).fold(0.0, f64::max);
        // The pulse's peak is smeared only where it is a corner, not on a plateau.
        let peak = shock.pulse.peak;
        let peak_smear = inner
            .filter(|&i| values[i].abs() == peak)
            .filter(|&i| values[i - 1].abs() < peak && values[i + 1].abs() < peak)
            .map(smear_at)
            .fold(0.0, f64::max);
        StepError {
            sampling: (omega_max * step_s).powi(2) * (1.0 / 8.0 + 1.0 / 3.0),
            period: (mean * step_s).powi(2) / 8.0,
            per_second: mean * (mean * step_s).powi(2) / 8.0,
            step_s,
            input_smear: smear / peak,
            input_peak_smear: peak_smear / peak,
        }
    }

    fn at(&self, t: f64) -> f64 {
        self.sampling + self.per_second * t
    }
}

/// One FE history beside the native one at the FE's times.
struct Pair {
    times: Vec<f64>,
    fe: Vec<f64>,
    native: Vec<f64>,
    /// Half a unit in the last printed digit of what `fe` was taken from, at each time.
    print: Vec<f64>,
}

fn compare_file(
    model: &Model,
    modes: &Modes,
    shock: &Shock,
    native: &ShockSolution,
    file: &FeFile,
    out: &mut ShockComparison,
) {
    let label = file_label(&file.path.display().to_string());
    let fe_file = file.path.display().to_string();
    let tables = &file.results.transient;
    let table = |quantity: &str| tables.iter().find(|t| t.quantity == quantity);
    let Some(step) = table("ACCELERATION").or(tables.first()).and_then(fe_step) else {
        out.missing.push(format!(
            "{label}: {}: the transient tables hold fewer than two output times",
            shock.name
        ));
        return;
    };
    let error = StepError::new(modes, shock, step);
    let judge = Judge {
        shock,
        error: &error,
        fe_file: &fe_file,
    };
    let d = shock.direction;
    let pairs_of = |r: &ShockResponse, missing: &mut Vec<String>| -> Option<Pair> {
        let grid = response_grid(model, &r.point)? as u32;
        let name = fe_quantity(r.quantity)?;
        let c = component_index(&r.component)?;
        let Some(t) = table(name) else {
            missing.push(format!(
                "{label}: {}: no {name} history in the FE file",
                shock.name
            ));
            return None;
        };
        // A point whose rows were all off the table's times has an empty history: missing.
        let Some(values) = t
            .point(grid)
            .and_then(|p| p.values.get(c))
            .filter(|v| !v.is_empty())
        else {
            missing.push(format!(
                "{label}: {}: no {name} history of grid {grid} ({}) {}",
                shock.name, r.point, r.component
            ));
            return None;
        };
        let base = if r.quantity != Quantity::Acceleration && c < 3 && d[c] != 0.0 {
            let Some(b) = t
                .point(BASE_MASTER_GRID as u32)
                .and_then(|p| p.values.first())
                .filter(|v| !v.is_empty())
            else {
                missing.push(format!(
                    "{label}: {}: no {name} history of the base grid {BASE_MASTER_GRID}: relative motion cannot be taken",
                    shock.name
                ));
                return None;
            };
            Some(b)
        } else {
            None
        };
        let mut pair = Pair {
            times: Vec::new(),
            fe: Vec::new(),
            native: Vec::new(),
            print: Vec::new(),
        };
        let end = native.times_s[native.times_s.len() - 1];
        for (k, &time) in t.times.iter().enumerate().filter(|(_, t)| **t <= end) {
            // A history shorter than the table's times (an OP2 point missing at the last
            // times) ends the pair where it ends.
            let base_k = base.map_or(Some(0.0), |b| b.get(k).map(|b| b * d[c]));
            let (Some(&abs), Some(b)) = (values.get(k), base_k) else {
                break;
            };
            pair.times.push(time);
            pair.fe.push(abs - b);
            pair.native.push(resample(&native.times_s, &r.values, time));
            pair.print
                .push(print_floor(abs) * abs.abs() + print_floor(b) * b.abs());
        }
        if pair.times.is_empty() {
            missing.push(format!(
                "{label}: {}: no {name} output of grid {grid} ({}) inside the native window",
                shock.name, r.point
            ));
            return None;
        }
        Some(pair)
    };
    for r in &native.responses {
        if !matches!(
            r.quantity,
            Quantity::Displacement | Quantity::Velocity | Quantity::Acceleration
        ) || r.point.starts_with("isolator:")
        {
            continue;
        }
        // A component the pulse leaves at round-off is no ratio to judge.
        let largest = native
            .responses
            .iter()
            .filter(|o| o.quantity == r.quantity && o.component[..1] == r.component[..1])
            .map(|o| o.peak)
            .fold(0.0, f64::max);
        if r.peak <= 1e-9 * largest {
            continue;
        }
        let Some(pair) = pairs_of(r, &mut out.missing) else {
            continue;
        };
        let subject = (r.point.as_str(), r.component.as_str());
        out.deltas.push(judge.delta(
            subject,
            r.quantity,
            &r.unit,
            (r.peak, r.time_of_peak_s),
            &pair,
            (0.0, 0.0),
        ));
        if let Some(curve) = native
            .srs
            .responses
            .iter()
            .find(|s| s.point == r.point && s.component == r.component)
            && r.quantity == Quantity::Acceleration
        {
            out.srs
                .push(judge.srs_delta(subject, &curve.maximax, &pair, 0.0));
        }
    }
    // The base input: what the FE applied, against the pulse.
    let Some(base) = table("ACCELERATION")
        .and_then(|t| Some((t, t.point(BASE_MASTER_GRID as u32)?.values.first()?)))
        .filter(|(t, values)| !values.is_empty() && !t.times.is_empty())
    else {
        out.missing.push(format!(
            "{label}: {}: no acceleration history of the base grid {BASE_MASTER_GRID}",
            shock.name
        ));
        return;
    };
    let (t, values) = base;
    // The history may stop short of the table's times (an OP2 point missing at the last
    // times): the pair ends with the shorter.
    let n = values.len().min(t.times.len());
    let (times, values) = (t.times[..n].to_vec(), &values[..n]);
    let pair = Pair {
        native: times.iter().map(|&x| shock.pulse.at(x)).collect(),
        times,
        fe: values.to_vec(),
        print: values.iter().map(|v| print_floor(*v) * v.abs()).collect(),
    };
    let subject = (BASE_INPUT, "drive");
    out.deltas.push(judge.delta(
        subject,
        Quantity::Acceleration,
        &native.pulse.unit,
        (native.pulse.peak, peak_time(shock)),
        &pair,
        (error.input_peak_smear, error.input_smear),
    ));
    out.srs
        .push(judge.srs_delta(subject, &native.srs.input, &pair, error.input_smear));
}

/// The time of the pulse's largest |a| (the first, on a plateau).
fn peak_time(shock: &Shock) -> f64 {
    let mut best = (0.0, 0.0f64);
    for (t, a) in pulse_knots(shock) {
        if a.abs() > best.1.abs() {
            best = (t, a);
        }
    }
    best.0
}

/// The FE's output step: the largest interval between its times.
fn fe_step(table: &TransientTable) -> Option<f64> {
    let step = table
        .times
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(0.0, f64::max);
    (table.times.len() >= 2).then_some(step)
}

fn fe_quantity(q: Quantity) -> Option<&'static str> {
    match q {
        Quantity::Displacement => Some("DISPLACEMENT"),
        Quantity::Velocity => Some("VELOCITY"),
        Quantity::Acceleration => Some("ACCELERATION"),
        _ => None,
    }
}

fn component_index(name: &str) -> Option<usize> {
    ["T1", "T2", "T3", "R1", "R2", "R3"]
        .iter()
        .position(|c| *c == name)
}

/// What every delta of one FE file and one pulse shares.
struct Judge<'a> {
    shock: &'a Shock,
    error: &'a StepError,
    fe_file: &'a str,
}

impl Judge<'_> {
    /// The deltas of one history of `subject` (point, component): `native` is its peak and the
    /// time of that peak, `(peak_smear, smear)` the pulse's smear at the peak and over the history.
    fn delta(
        &self,
        (point, component): (&str, &str),
        quantity: Quantity,
        unit: &str,
        (native_peak, native_time_s): (f64, f64),
        pair: &Pair,
        (peak_smear, smear): (f64, f64),
    ) -> ShockDelta {
        let Judge {
            shock,
            error,
            fe_file,
        } = *self;
        // Accelerations are absolute, as the native solution gives them; the rest relative to the
        // base grid's print.
        let frame = match quantity {
            Quantity::Acceleration => "absolute",
            _ => "relative",
        };
        let (k, fe_peak) = argmax_abs(&pair.fe);
        let fe_time_s = pair.times[k];
        // A peak is lost between samples and to the load average; the phase error moves it in
        // time (the time floor), and the smear of the pulse's corners moves the history there.
        let peak_floor = pair.print[k] / native_peak + error.sampling + peak_smear;
        let (mut worst, mut worst_at, mut worst_k) = (0.0f64, 0.0, 0);
        for (i, (&f, &n)) in pair.fe.iter().zip(&pair.native).enumerate() {
            if (f - n).abs() > worst {
                (worst, worst_at, worst_k) = ((f - n).abs(), pair.times[i], i);
            }
        }
        let duration = shock.pulse.duration_s;
        let judged = next_peak(&pair.native)
            .is_none_or(|second| (native_peak - second) / native_peak > peak_floor);
        ShockDelta {
            shock: shock.name.clone(),
            point: point.to_string(),
            quantity: quantity.name(),
            component: component.to_string(),
            unit: unit.to_string(),
            frame,
            native_peak,
            fe_peak,
            peak_pct: 100.0 * (fe_peak - native_peak) / native_peak,
            peak_floor_pct: 100.0 * peak_floor,
            native_time_s,
            fe_time_s,
            time_pct: 100.0 * (fe_time_s - native_time_s) / duration,
            time_floor_pct: 100.0 * (error.step_s / 2.0 + native_time_s * error.period) / duration,
            time_judged: judged,
            history_pct: 100.0 * worst / native_peak,
            history_floor_pct: 100.0
                * (pair.print[worst_k] / native_peak + error.at(worst_at) + smear),
            history_worst_at_s: worst_at,
            fe_file: fe_file.to_string(),
            history: pair
                .times
                .iter()
                .zip(pair.native.iter().zip(&pair.fe))
                .map(|(&t, (&n, &f))| [t, n, f])
                .collect(),
        }
    }

    /// The SRS delta of `subject` (point, component) against the `native` curve.
    fn srs_delta(
        &self,
        (point, component): (&str, &str),
        native: &[[f64; 2]],
        pair: &Pair,
        smear: f64,
    ) -> SrsDelta {
        let Judge {
            shock,
            error,
            fe_file,
        } = *self;
        let frequencies: Vec<f64> = native.iter().map(|p| p[0]).collect();
        let fe = srs::maximax(&pair.times, &pair.fe, &frequencies, shock.srs.q);
        let (mut max_db, mut at_hz) = (0.0f64, 0.0);
        for (n, f) in native.iter().zip(&fe) {
            let db = 20.0 * (f[1] / n[1]).log10();
            if db.abs() > max_db.abs() || db.is_nan() {
                (max_db, at_hz) = (db, n[0]);
            }
        }
        SrsDelta {
            shock: shock.name.clone(),
            point: point.to_string(),
            component: component.to_string(),
            max_db,
            at_hz,
            floor_db: 20.0 * (1.0 + error.sampling + smear).log10(),
            fe_file: fe_file.to_string(),
            curve: native
                .iter()
                .zip(&fe)
                .map(|(n, f)| [n[0], n[1], f[1]])
                .collect(),
        }
    }
}
