//! The correlation as `correlation.md`, `correlation.html` (plots embedded), `correlation.json`
//! and one PNG overlay per channel, with provenance: the command, the model's and every test
//! file's sha256, the tolerances and where they come from.

use super::{Correlation, plots};
use crate::compare::Verdict;
use crate::error::Result;
use crate::model::Model;
use crate::report::html::page;
use crate::report::json::{summary, to_json};
use crate::report::junit::{JUnit, Suite};
use crate::report::plots::Plot;
use crate::report::tables::markdown_table;
use crate::report::write_files;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Shortest form that a reader takes in at a glance: 4 significant digits.
fn sig(v: f64) -> String {
    if !v.is_finite() {
        return "-".into();
    }
    let a = v.abs();
    if a != 0.0 && !(1e-3..1e5).contains(&a) {
        format!("{v:.3e}")
    } else {
        format!("{v:.4}")
    }
}

fn opt(v: Option<f64>) -> String {
    v.map_or("-".into(), sig)
}

pub fn markdown(model: &Model, c: &Correlation, command: &str, plots: &[Plot]) -> String {
    let mut s = String::new();
    let verdict = match c.verdict {
        Verdict::Pass => "PASS",
        Verdict::Fail => "FAIL",
    };
    let _ = writeln!(
        s,
        "# Test–analysis correlation: {}\n",
        c.title.as_deref().unwrap_or(&model.title)
    );
    let _ = writeln!(
        s,
        "**Verdict: {verdict}** against `{}` tolerances.\n",
        c.tolerances.name
    );
    let _ = writeln!(
        s,
        "The analysis is driven by the measured control PSD on the test's own frequency lines (trapezoid rule over those lines for every RMS).\n"
    );
    let _ = writeln!(s, "## Measured input\n");
    s += &markdown_table(
        "| excitation | file | record | lines | band [Hz] | Grms [g] |",
        "|---|---|---:|---:|---|---:|",
        c.controls.iter().map(|k| {
            format!(
                "| {} | `{}` | {} | {} | {}–{} | {} |",
                k.excitation,
                k.file,
                k.record,
                k.lines,
                sig(k.start_hz),
                sig(k.stop_hz),
                sig(k.grms)
            )
        }),
    );
    let _ = writeln!(s, "\n## Channels\n");
    s += &markdown_table(
        "| channel | point | kind | peak test [Hz] | peak analysis [Hz] | Δf [%] | Q test | Q analysis | ΔQ [dB] | RMS test | RMS analysis | ΔRMS [dB] | FRAC | lines compared |",
        "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
        c.channels.iter().map(|ch| {
            format!(
                "| {} | {} {} {} | {:?} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {}/{} |",
                ch.name,
                ch.point,
                ch.quantity,
                ch.component,
                ch.kind,
                sig(ch.peak_hz_test),
                sig(ch.peak_hz_analysis),
                sig(ch.peak_pct),
                sig(ch.q_test),
                sig(ch.q_analysis),
                sig(ch.amplification_db),
                opt(ch.grms_test),
                opt(ch.grms_analysis),
                opt(ch.grms_db),
                sig(ch.frac),
                ch.lines_compared,
                ch.lines
            )
        }),
    );
    if c.channels.iter().any(|ch| ch.fe.is_some()) {
        let _ = writeln!(
            s,
            "\nThe FE model under the same measured input (its printed PSD over the model's excitation, times the control):\n"
        );
        s += &markdown_table(
            "| channel | FE file | grid | peak FE [Hz] | Δf vs test [%] | Q FE | RMS FE | FRAC FE–test |",
            "|---|---|---:|---:|---:|---:|---:|---:|",
            c.channels.iter().filter_map(|ch| {
                let fe = ch.fe.as_ref()?;
                Some(format!(
                    "| {} | `{}` | {} | {} | {} | {} | {} | {} |",
                    ch.name,
                    fe.file,
                    fe.grid,
                    sig(fe.peak_hz),
                    sig((fe.peak_hz - ch.peak_hz_test) / ch.peak_hz_test * 100.0),
                    sig(fe.q),
                    opt(fe.grms),
                    sig(fe.frac)
                ))
            }),
        );
    }
    for (i, ch) in c.channels.iter().enumerate() {
        let _ = writeln!(
            s,
            "\n### {}. {} — {} {} {}\n",
            i + 1,
            ch.name,
            ch.point,
            ch.quantity,
            ch.component
        );
        let _ = writeln!(
            s,
            "`{}` record {}, {} lines; noise floor {} {}; largest line difference {} dB inside the dynamic range; RMS in {}.\n",
            ch.file,
            ch.record,
            ch.lines,
            sig(ch.noise_floor),
            ch.curve_units,
            sig(ch.max_line_db),
            ch.units
        );
        s += &markdown_table(
            "| check | value | limit | result |",
            "|---|---:|---:|---|",
            ch.checks.iter().map(|k| {
                let limit = if k.at_least {
                    format!("≥ {}", sig(k.limit))
                } else {
                    format!("± {}", sig(k.limit))
                };
                format!(
                    "| {} | {} | {limit} | {} |",
                    k.kind,
                    sig(k.value),
                    if k.pass { "pass" } else { "**FAIL**" }
                )
            }),
        );
        if !ch.bands.is_empty() {
            s += "\n";
            s += &markdown_table(
                "| 1/3-octave band [Hz] | test | analysis | Δ [dB] |",
                "|---:|---:|---:|---:|",
                ch.bands.iter().map(|b| {
                    format!(
                        "| {} | {} | {} | {} |",
                        sig(b.centre_hz),
                        sig(b.test),
                        sig(b.analysis),
                        sig(b.db)
                    )
                }),
            );
        }
        if let Some(plot) = plots.get(i) {
            let _ = writeln!(s, "\n![{}]({})", plot.title, plot.file_name);
        }
    }
    mode_pairing(&mut s, c, &plots[c.channels.len().min(plots.len())..]);
    let t = &c.tolerances;
    let _ = writeln!(
        s,
        "\n## Tolerances\n\nfrequency ± {} %, amplification ± {} dB, Grms ± {} dB, band PSD ± {} dB, FRAC ≥ {}, paired-mode MAC ≥ {} and frequency ± {} %; lines compared: {} dB above the noise floor and within {} dB of the peak. Sources: `src/correlate/tolerances.rs`.",
        t.frequency_pct,
        t.amplification_db,
        t.grms_db,
        t.band_psd_db,
        t.frac_min,
        t.pairing_mac,
        t.pairing_frequency_percent,
        t.floor_margin_db,
        t.dynamic_range_db
    );
    let _ = writeln!(
        s,
        "\n## Provenance\n\n- command: `{command}`\n- model: `{}` sha256 `{}`\n- test plan: `{}`",
        model.source.path.display(),
        model.source.sha256,
        c.plan
    );
    for f in &c.files {
        let _ = writeln!(s, "- test file `{}` sha256 `{}`", f.file, f.sha256);
    }
    for [file, sha256] in &c.fe_files {
        let _ = writeln!(s, "- FE file `{file}` sha256 `{sha256}`");
    }
    for w in &c.warnings {
        let _ = writeln!(s, "- warning: {w}");
    }
    s
}

/// The "Mode pairing" section: per excitation with complex FRFs, the paired modes with their
/// checks, the unobservable modes, close peaks and the MAC matrix PNG (`plots`, one per set).
fn mode_pairing(s: &mut String, c: &Correlation, plots: &[Plot]) {
    let _ = writeln!(s, "\n## Mode pairing");
    if !c.notes.is_empty() {
        s.push('\n');
    }
    for n in &c.notes {
        let _ = writeln!(s, "- {n}");
    }
    if c.mode_pairing.is_empty() {
        return;
    }
    let _ = writeln!(
        s,
        "\nTest shapes by quadrature picking: at each peak of Σ|H| over the complex FRF channels (and at a single channel's peak that the sum merges with a neighbour), Im H of every channel. Near a lightly damped, well separated resonance the FRF is one mode's term, purely imaginary at its frequency (the real 1 of a base-drive transmissibility drops out), so Im H is that mode's shape. Two peaks closer than their half-power bandwidths mix both modes in each picked shape: such pairs are flagged. Each test shape pairs with the analysis mode of highest MAC over the measured DOF.\n"
    );
    for (i, set) in c.mode_pairing.iter().enumerate() {
        let _ = writeln!(
            s,
            "### {} — measured DOF: {}\n",
            set.excitation,
            set.dofs.join(", ")
        );
        let check = |p: &super::PairedMode, kind: &str| {
            p.checks
                .iter()
                .find(|k| k.kind == kind)
                .map_or("-", |k| if k.pass { "pass" } else { "**FAIL**" })
        };
        *s += &markdown_table(
            "| test mode | test [Hz] | half-power band [Hz] | analysis mode | analysis [Hz] | Δf [%] | MAC | close modes | MAC check | frequency check |",
            "|---:|---:|---:|---:|---:|---:|---:|---|---|---|",
            set.pairs.iter().map(|p| {
                format!(
                    "| {} | {} | {} | {} | {} | {} | {:.4} | {} | {} | {} |",
                    p.test_mode,
                    sig(p.test_hz),
                    sig(p.half_power_bandwidth_hz),
                    p.analysis_mode,
                    sig(p.analysis_hz),
                    sig(p.frequency_difference_percent),
                    p.mac,
                    if p.close_modes { "**yes**" } else { "no" },
                    check(p, "pairing-mac"),
                    check(p, "pairing-frequency")
                )
            }),
        );
        if !set.unobservable_modes.is_empty() {
            let _ = writeln!(
                s,
                "\nNot observable on the measured DOF (not paired): analysis mode(s) {}.",
                set.unobservable_modes
                    .iter()
                    .map(|m| m.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        for [a, b] in &set.close_peaks {
            let _ = writeln!(
                s,
                "\n**Close modes:** the peaks at {} and {} Hz are closer than their half-power bandwidths; quadrature picking mixes their shapes.",
                sig(*a),
                sig(*b)
            );
        }
        if let Some(plot) = plots.get(i) {
            let _ = writeln!(s, "\n![{}]({})", plot.title, plot.file_name);
        }
    }
}

/// Renders everything in memory, then writes it into `dir`; an error while writing removes what
/// this call wrote.
pub fn write(dir: &Path, model: &Model, c: &Correlation, command: &str) -> Result<Vec<PathBuf>> {
    let plots = plots::plots(c)?;
    let md = markdown(model, c, command, &plots);
    let title = format!("Test–analysis correlation: {}", model.title);
    let json = to_json(&Json {
        model: summary(model),
        correlation: c,
    });
    let mut files: Vec<(String, Vec<u8>)> = vec![
        ("correlation.md".into(), md.clone().into_bytes()),
        ("correlation.html".into(), page(&title, &md, &plots)),
        ("correlation.json".into(), json.into_bytes()),
    ];
    files.extend(plots.into_iter().map(|p| (p.file_name, p.png)));
    write_files(dir, files)
}

/// The JSON the CLI prints and the report stores.
#[derive(serde::Serialize)]
pub struct Json<'a> {
    pub model: crate::report::json::ModelSummary<'a>,
    #[serde(flatten)]
    pub correlation: &'a Correlation,
}

/// The correlation's checks as JUnit: one suite per measured channel, then one per
/// excitation's test modes.
pub fn junit<'a>(name: &str, model: &Model, correlation: &'a Correlation) -> JUnit<'a> {
    let mut junit = JUnit::of_model(name, model);
    for channel in &correlation.channels {
        let checks = channel.checks.iter().collect();
        junit.suites.push(Suite::new(channel.name.clone(), checks));
    }
    for mode in &correlation.modes {
        let name = format!("test modes: {}", mode.excitation);
        match junit.suites.iter_mut().find(|s| s.name == name) {
            Some(suite) => suite.checks.extend(&mode.checks),
            None => junit
                .suites
                .push(Suite::new(name, mode.checks.iter().collect())),
        }
    }
    junit
}
