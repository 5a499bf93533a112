//! Test–analysis correlation: the model driven by the measured table input (the control PSD, on
//! the test's own frequency lines), each measured channel against the same output of the
//! analysis — peak frequency and amplification of the transmissibility, Grms, PSD per line and
//! per 1/3-octave band inside the measurement's dynamic range, FRAC — against [`Tolerances`].

pub mod bands;
mod fe;
pub mod pairing;
pub mod plan;
mod plots;
pub mod report;
pub mod tolerances;

use crate::compare::psd::{band_mean_squares, third_octave_bands_within};
use crate::compare::{Check, Verdict};
use crate::error::{Error, Result};
use crate::model::{Asd, AsdUnit, Excitation, Extrapolation, Model, RmsRule};
use crate::solve::random::solve_random_grid;
use crate::solve::random::trapezoid;
use crate::solve::{Modes, Output, outputs};
use crate::testdata::{Curve, units};
use bands::{frac, in_dynamic_range, noise_floor, peak, power_db};
pub use fe::FeColumn;
use pairing::{ModePairing, PairedMode, pair_modes};
use plan::{Channel, Kind, LoadedPlan, TestFile};
use serde::Serialize;
pub use tolerances::Tolerances;

/// The measured input of one excitation.
#[derive(Debug, Clone, Serialize)]
pub struct ControlSummary {
    pub excitation: String,
    pub file: String,
    pub record: usize,
    /// Lines with a positive level, and their span.
    pub lines: usize,
    pub start_hz: f64,
    pub stop_hz: f64,
    /// RMS of the measured input by the trapezoid rule over its lines, in g.
    pub grms: f64,
    #[serde(skip)]
    pub asd: Asd,
}

/// One 1/3-octave band of a PSD channel.
#[derive(Debug, Clone, Serialize)]
pub struct BandResult {
    pub centre_hz: f64,
    /// ∫S df over the band, in the channel's units².
    pub test: f64,
    pub analysis: f64,
    pub db: f64,
}

/// The curves of one channel on the test's lines, for plots and tables.
#[derive(Debug, Clone, Default)]
pub struct ChannelCurves {
    pub frequencies: Vec<f64>,
    /// PSD (kind psd) or |T|² (transmissibility, FRF), in the result's `curve_units`.
    pub test: Vec<f64>,
    pub analysis: Vec<f64>,
    /// The FE column (NaN outside the FE grid), empty without one.
    pub fe: Vec<f64>,
    pub in_range: Vec<bool>,
}

#[derive(Debug, Clone, Serialize)]
pub struct ChannelResult {
    pub name: String,
    pub point: String,
    pub component: String,
    pub quantity: String,
    pub kind: Kind,
    pub excitation: String,
    pub file: String,
    pub record: usize,
    /// Units of the RMS figures ("g" for acceleration) and of the PSD (its square per Hz).
    pub units: String,
    pub peak_hz_test: f64,
    pub peak_hz_analysis: f64,
    pub peak_pct: f64,
    /// Peak transmissibility (Q): of the channel over the control for a PSD channel.
    pub q_test: f64,
    pub q_analysis: f64,
    pub amplification_db: f64,
    pub grms_test: Option<f64>,
    pub grms_analysis: Option<f64>,
    pub grms_db: Option<f64>,
    pub grms_pct: Option<f64>,
    pub frac: f64,
    /// Units of the curves and the noise floor: "g^2/Hz" for an acceleration PSD, "|T|^2".
    pub curve_units: String,
    /// The measurement's noise floor, in `curve_units`, and how many of its
    /// lines lie inside the compared dynamic range.
    pub noise_floor: f64,
    pub lines_compared: usize,
    pub lines: usize,
    /// Largest |10·log10(analysis/test)| over the compared lines.
    pub max_line_db: f64,
    pub bands: Vec<BandResult>,
    /// The FE model under the measured input, when the plan names FE results.
    pub fe: Option<FeColumn>,
    pub checks: Vec<Check>,
    #[serde(skip)]
    pub curves: ChannelCurves,
}

#[derive(Debug, Clone, Serialize)]
pub struct Correlation {
    pub verdict: Verdict,
    pub plan: String,
    pub title: Option<String>,
    pub tolerances: Tolerances,
    pub controls: Vec<ControlSummary>,
    pub channels: Vec<ChannelResult>,
    /// Test modes from complex FRFs, each paired with the analysis mode of highest MAC
    /// (all excitations; absent without complex FRF channels at two or more DOF).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub modes: Vec<PairedMode>,
    /// Per excitation: the measured DOF, the MAC matrix, unobservable modes, close peaks.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub mode_pairing: Vec<ModePairing>,
    /// What the correlation could not do with the plan's channels (no error).
    pub notes: Vec<String>,
    pub files: Vec<TestFile>,
    /// FE result files of the third column: path and sha256.
    pub fe_files: Vec<[String; 2]>,
    pub warnings: Vec<String>,
}

/// The model output a channel measures.
fn output_of<'a>(all: &'a [Output], ch: &Channel) -> Option<&'a Output> {
    all.iter().find(|o| {
        o.point == ch.point && o.quantity.name() == ch.quantity && o.component == ch.component
    })
}

/// The measured control as an ASD table in the model's (length/time²)²/Hz, on its positive lines.
fn control_asd(model: &Model, curve: &Curve, key: &str, plan: &LoadedPlan) -> Result<Asd> {
    let err = |m: String| Error::model(&plan.path, key, m);
    let scale = units::scale(&curve.ordinate_unit, &model.units)
        .filter(|s| s.spectral_density && s.quantity == Some(crate::solve::Quantity::Acceleration))
        .ok_or_else(|| {
            err(format!(
                "the control record `{}` has units `{}`: expected an acceleration PSD (g²/Hz, (m/s^2)^2/Hz …)",
                curve.name, curve.ordinate_unit
            ))
        })?;
    if !curve.is_psd() {
        return Err(err(format!(
            "the control record `{}` is a {}, expected a PSD",
            curve.name,
            curve.function()
        )));
    }
    let factor = scale.value_factor();
    let points: Vec<[f64; 2]> = curve
        .abscissa
        .iter()
        .zip(curve.values.real_parts())
        .filter(|(f, s)| **f > 0.0 && *s > 0.0 && f.is_finite() && s.is_finite())
        .map(|(f, s)| [*f, s * factor])
        .collect();
    if points.len() < 2 || points.windows(2).any(|w| w[1][0] <= w[0][0]) {
        return Err(err(format!(
            "the control record `{}` needs at least two lines of positive level at increasing frequencies",
            curve.name
        )));
    }
    Ok(Asd {
        unit: AsdUnit::ModelUnits,
        points,
        extrapolate: Extrapolation::Error,
        to_model: 1.0,
    })
}

/// Correlates every channel of the plan with the model.
pub fn correlate(
    model: &Model,
    modes: &Modes,
    plan: &LoadedPlan,
    tolerances: &Tolerances,
) -> Result<Correlation> {
    let mut controls = Vec::new();
    for (i, c) in plan.plan.control.iter().enumerate() {
        let key = format!("control[{}]", i + 1);
        if !model.excitations.iter().any(|e| e.name == c.excitation) {
            return Err(Error::model(
                &plan.path,
                format!("{key}.excitation"),
                format!("the model has no excitation `{}`", c.excitation),
            ));
        }
        let curve = plan.curve(&c.select, &key)?;
        let asd = control_asd(model, curve, &key, plan)?;
        let f: Vec<f64> = asd.points.iter().map(|p| p[0]).collect();
        let s: Vec<f64> = asd.points.iter().map(|p| p[1]).collect();
        controls.push(ControlSummary {
            excitation: c.excitation.clone(),
            file: c.select.file.clone(),
            record: curve.record,
            lines: f.len(),
            start_hz: f[0],
            stop_hz: f[f.len() - 1],
            grms: trapezoid(&f, &s).sqrt() / model.units.gravity,
            asd,
        });
    }
    let mut channels = Vec::new();
    for (i, ch) in plan.plan.channel.iter().enumerate() {
        let key = format!("channel[{}]", i + 1);
        let control = controls
            .iter()
            .find(|c| c.excitation == ch.excitation)
            .ok_or_else(|| {
                Error::model(
                    &plan.path,
                    format!("{key}.excitation"),
                    format!("no [[control]] for excitation `{}`", ch.excitation),
                )
            })?;
        let curve = plan.curve(&ch.select, &key)?;
        channels.push(channel(
            model, modes, plan, &key, ch, curve, control, tolerances,
        )?);
    }
    let (mode_pairing, notes) = pair_modes(modes, plan, &controls, &outputs(model), tolerances);
    let pass = channels
        .iter()
        .flat_map(|c| &c.checks)
        .chain(
            mode_pairing
                .iter()
                .flat_map(|p| &p.pairs)
                .flat_map(|p| &p.checks),
        )
        .all(|k| k.pass);
    let warnings = plan
        .files
        .values()
        .flat_map(|f| f.warnings.iter().map(move |w| format!("{}: {w}", f.file)))
        .collect();
    Ok(Correlation {
        verdict: if pass { Verdict::Pass } else { Verdict::Fail },
        plan: plan.path.display().to_string(),
        title: plan.plan.title.clone(),
        tolerances: tolerances.clone(),
        controls,
        channels,
        modes: mode_pairing
            .iter()
            .flat_map(|p| p.pairs.iter().cloned())
            .collect(),
        mode_pairing,
        notes,
        files: plan.files.values().cloned().collect(),
        fe_files: plan
            .fe
            .iter()
            .map(|f| [f.path.display().to_string(), f.sha256.clone()])
            .collect(),
        warnings,
    })
}

#[allow(clippy::too_many_arguments)]
fn channel(
    model: &Model,
    modes: &Modes,
    plan: &LoadedPlan,
    key: &str,
    ch: &Channel,
    curve: &Curve,
    control: &ControlSummary,
    t: &Tolerances,
) -> Result<ChannelResult> {
    let err = |k: &str, m: String| Error::model(&plan.path, format!("{key}{k}"), m);
    let all = outputs(model);
    let output = output_of(&all, ch).ok_or_else(|| {
        err(
            "",
            format!(
                "the model has no output {} {} {} (points: {})",
                ch.point,
                ch.quantity,
                ch.component,
                model.response_point_names().join(", ")
            ),
        )
    })?;
    let scale = units::scale(&curve.ordinate_unit, &model.units);
    let (factor, expect) = match ch.kind {
        Kind::Psd => (
            scale
                .filter(|s| s.spectral_density && s.quantity == Some(output.quantity))
                .map(|s| s.value_factor()),
            format!("a {} PSD", ch.quantity),
        ),
        Kind::Transmissibility | Kind::Frf => (
            scale
                .filter(|s| !s.spectral_density && s.quantity.is_none())
                .map(|_| 1.0),
            "a ratio (g/g, NONE)".to_string(),
        ),
    };
    let factor = factor.ok_or_else(|| {
        err(
            ".kind",
            format!(
                "record `{}` has units `{}`: expected {expect}",
                curve.name, curve.ordinate_unit
            ),
        )
    })?;
    if ch.kind != Kind::Psd && output.quantity != crate::solve::Quantity::Acceleration {
        return Err(err(
            ".quantity",
            "a transmissibility is of acceleration".into(),
        ));
    }
    let measured: Vec<f64> = match ch.kind {
        Kind::Psd => curve.values.real_parts(),
        Kind::Transmissibility | Kind::Frf => {
            curve.values.magnitudes().iter().map(|m| m * m).collect()
        }
    };
    // The test's own lines inside the measured input's span.
    let (lo, hi) = (control.start_hz, control.stop_hz);
    let (frequencies, test): (Vec<f64>, Vec<f64>) = curve
        .abscissa
        .iter()
        .zip(&measured)
        .filter(|(f, v)| **f >= lo && **f <= hi && v.is_finite())
        .map(|(f, v)| (*f, v * factor))
        .unzip();
    if frequencies.len() < 3 || frequencies.windows(2).any(|w| w[1] <= w[0]) {
        return Err(err(
            "",
            format!(
                "record `{}` has fewer than three increasing lines inside the control's {lo}–{hi} Hz",
                curve.name
            ),
        ));
    }
    let model_excitation = model
        .excitations
        .iter()
        .find(|e| e.name == ch.excitation)
        .ok_or_else(|| {
            err(
                ".excitation",
                format!("the model has no excitation `{}`", ch.excitation),
            )
        })?;
    let excitation = Excitation {
        name: model_excitation.name.clone(),
        direction: model_excitation.direction,
        asd: control.asd.clone(),
        duration_s: None,
    };
    let grid = solve_random_grid(
        model,
        modes,
        &excitation,
        &frequencies,
        RmsRule::Trapezoid,
        std::slice::from_ref(output),
    )?;
    let psd = grid.into_iter().next().map(|g| g.psd).unwrap_or_default();
    let input: Vec<f64> = frequencies
        .iter()
        .map(|f| control.asd.level_model_units(*f).unwrap_or(f64::NAN))
        .collect();
    let analysis: Vec<f64> = match ch.kind {
        Kind::Psd => psd,
        Kind::Transmissibility | Kind::Frf => psd.iter().zip(&input).map(|(s, c)| s / c).collect(),
    };
    let floor = noise_floor(&test).unwrap_or(0.0);
    let in_range = in_dynamic_range(&test, floor, t.floor_margin_db, t.dynamic_range_db);
    // Transmissibility over the compared lines: the channel itself, or a PSD over the input.
    let transmissibility = |p: &[f64]| -> Vec<f64> {
        p.iter()
            .zip(&input)
            .zip(&in_range)
            .map(|((s, c), k)| {
                let t2 = if ch.kind == Kind::Psd { s / c } else { *s };
                if *k && t2.is_finite() { t2.sqrt() } else { 0.0 }
            })
            .collect()
    };
    let (peak_hz_test, q_test) =
        peak(&frequencies, &transmissibility(&test)).unwrap_or((f64::NAN, f64::NAN));
    let (peak_hz_analysis, q_analysis) =
        peak(&frequencies, &transmissibility(&analysis)).unwrap_or((f64::NAN, f64::NAN));
    let peak_pct = (peak_hz_analysis - peak_hz_test) / peak_hz_test * 100.0;
    let amplification_db = 20.0 * (q_analysis / q_test).log10();
    let subject = format!("{} {} {}", ch.point, ch.quantity, ch.component);
    let mut checks = vec![
        Check::at_most(
            "peak-frequency",
            subject.clone(),
            peak_pct,
            t.frequency_pct,
            "%",
            None,
        ),
        Check::at_most(
            "amplification",
            subject.clone(),
            amplification_db,
            t.amplification_db,
            "dB",
            None,
        ),
    ];
    let frac_value = frac(&test, &analysis, &in_range);
    let fe = fe::fe_gain(
        model,
        &plan.fe,
        model_excitation,
        &ch.point,
        output.quantity,
        &ch.component,
        &frequencies,
    );
    let fe_curve: Vec<f64> = fe
        .as_ref()
        .map_or_else(Vec::new, |(_, _, gain)| match ch.kind {
            Kind::Psd => gain.iter().zip(&input).map(|(g, c)| g * c).collect(),
            Kind::Transmissibility | Kind::Frf => gain.clone(),
        });
    let max_line_db = test
        .iter()
        .zip(&analysis)
        .zip(&in_range)
        .filter(|(_, k)| **k)
        .map(|((t, a), _)| power_db(*a, *t).abs())
        .fold(0.0, f64::max);
    let is_acceleration = output.quantity == crate::solve::Quantity::Acceleration;
    let rms_scale = if is_acceleration {
        model.units.gravity
    } else {
        1.0
    };
    // PSDs are shown in g²/Hz for acceleration, in the model's units²/Hz otherwise.
    let (square, curve_units) = match ch.kind {
        Kind::Psd if is_acceleration => (rms_scale * rms_scale, "g^2/Hz".to_string()),
        Kind::Psd => (1.0, format!("({})^2/Hz", output.units)),
        Kind::Transmissibility | Kind::Frf => (1.0, "|T|^2".to_string()),
    };
    let mut bands = Vec::new();
    let (mut grms_test, mut grms_analysis, mut grms_db, mut grms_pct) = (None, None, None, None);
    if ch.kind == Kind::Psd {
        let (gt, ga) = (
            trapezoid(&frequencies, &test).sqrt(),
            trapezoid(&frequencies, &analysis).sqrt(),
        );
        grms_test = Some(gt / rms_scale);
        grms_analysis = Some(ga / rms_scale);
        let db = 20.0 * (ga / gt).log10();
        grms_db = Some(db);
        grms_pct = Some((ga - gt) / gt * 100.0);
        checks.push(Check::at_most(
            "grms",
            subject.clone(),
            db,
            t.grms_db,
            "dB",
            None,
        ));
        let within = third_octave_bands_within(frequencies[0], frequencies[frequencies.len() - 1]);
        let test_ms = band_mean_squares(&frequencies, &test, &within);
        let analysis_ms = band_mean_squares(&frequencies, &analysis, &within);
        for ((b, pt), pa) in within.iter().zip(test_ms).zip(analysis_ms) {
            let inside: Vec<bool> = frequencies
                .iter()
                .map(|f| *f >= b.lower_hz && *f <= b.upper_hz)
                .collect();
            let lines = inside.iter().filter(|i| **i).count();
            let compared = inside
                .iter()
                .zip(&in_range)
                .filter(|(i, k)| **i && **k)
                .count();
            // A band counts when most of its lines are above the floor.
            if lines == 0 || 2 * compared < lines {
                continue;
            }
            bands.push(BandResult {
                centre_hz: b.centre_hz,
                test: pt / square,
                analysis: pa / square,
                db: power_db(pa, pt),
            });
        }
        let worst = bands
            .iter()
            .map(|b| b.db)
            .max_by(|a, b| a.abs().total_cmp(&b.abs()));
        if let Some(w) = worst {
            checks.push(Check::at_most(
                "band-psd",
                subject.clone(),
                w,
                t.band_psd_db,
                "dB",
                None,
            ));
        }
    }
    checks.push(Check::at_least(
        "frac",
        subject.clone(),
        frac_value,
        t.frac_min,
        "",
    ));
    let fe_column = fe.map(|(file, grid, _)| {
        let (peak_hz, q) =
            peak(&frequencies, &transmissibility(&fe_curve)).unwrap_or((f64::NAN, f64::NAN));
        let covered = fe_curve.iter().all(|v| v.is_finite());
        let keep: Vec<bool> = in_range
            .iter()
            .zip(&fe_curve)
            .map(|(k, v)| *k && v.is_finite())
            .collect();
        FeColumn {
            file: file.path.display().to_string(),
            grid,
            peak_hz,
            q,
            grms: (ch.kind == Kind::Psd && covered)
                .then(|| trapezoid(&frequencies, &fe_curve).sqrt() / rms_scale),
            frac: frac(&test, &fe_curve, &keep),
        }
    });
    Ok(ChannelResult {
        name: ch.name.clone().unwrap_or_else(|| curve.name.clone()),
        point: ch.point.clone(),
        component: ch.component.clone(),
        quantity: ch.quantity.clone(),
        kind: ch.kind,
        excitation: ch.excitation.clone(),
        file: ch.select.file.clone(),
        record: curve.record,
        units: if is_acceleration {
            "g".into()
        } else {
            output.units.clone()
        },
        peak_hz_test,
        peak_hz_analysis,
        peak_pct,
        q_test,
        q_analysis,
        amplification_db,
        grms_test,
        grms_analysis,
        grms_db,
        grms_pct,
        frac: frac_value,
        curve_units,
        noise_floor: floor / square,
        lines_compared: in_range.iter().filter(|k| **k).count(),
        lines: frequencies.len(),
        max_line_db,
        bands,
        fe: fe_column,
        checks,
        curves: ChannelCurves {
            frequencies,
            test: test.iter().map(|v| v / square).collect(),
            analysis: analysis.iter().map(|v| v / square).collect(),
            fe: fe_curve.iter().map(|v| v / square).collect(),
            in_range,
        },
    })
}
