//! The correlation as `correlation.md`, `correlation.html` (plots embedded), `correlation.json`
//! and one PNG overlay per channel, with provenance: the command, the model's and every test
//! file's sha256, the tolerances and where they come from.

use super::{Correlation, plots};
use crate::compare::Verdict;
use crate::error::Result;
use crate::model::Model;
use crate::report::document::{Block, Column, Document, Section, Table, figure};
use crate::report::json::{summary, to_json};
use crate::report::junit::{JUnit, Suite};
use crate::report::number::sig;
use crate::report::plots::Plot;
use crate::report::title_block::TitleBlock;
use crate::report::write_files;
use std::path::{Path, PathBuf};

fn opt(v: Option<f64>) -> String {
    v.map_or("-".into(), sig)
}

/// A column of text in `unit`.
fn text_in(name: &str, unit: &str) -> Column {
    Column {
        unit: Some(unit.into()),
        ..Column::text(name)
    }
}

fn pass_word(pass: bool) -> String {
    if pass { "pass" } else { "**FAIL**" }.into()
}

fn measured_input(c: &Correlation) -> Section {
    let table = Table::new(
        vec![
            Column::text("excitation"),
            Column::text("file"),
            Column::number("record"),
            Column::number("lines"),
            text_in("band", "Hz"),
            Column::quantity("Grms", "g"),
        ],
        c.controls
            .iter()
            .map(|k| {
                vec![
                    k.excitation.clone(),
                    format!("`{}`", k.file),
                    k.record.to_string(),
                    k.lines.to_string(),
                    format!("{}–{}", sig(k.start_hz), sig(k.stop_hz)),
                    sig(k.grms),
                ]
            })
            .collect(),
    );
    Section::new("Measured input", vec![Block::Table(table)])
}

fn channels(c: &Correlation, plots: &[Plot]) -> Section {
    let mut columns = vec![
        Column::text("channel"),
        Column::text("point"),
        Column::text("kind"),
    ];
    columns.extend([
        Column::quantity("peak test", "Hz"),
        Column::quantity("peak analysis", "Hz"),
        Column::quantity("Δf", "%"),
        Column::number("Q test"),
        Column::number("Q analysis"),
        Column::quantity("ΔQ", "dB"),
        Column::number("RMS test"),
        Column::number("RMS analysis"),
        Column::quantity("ΔRMS", "dB"),
        Column::number("FRAC"),
        Column::number("lines compared"),
    ]);
    let table = Table::new(
        columns,
        c.channels
            .iter()
            .map(|ch| {
                vec![
                    ch.name.clone(),
                    format!("{} {} {}", ch.point, ch.quantity, ch.component),
                    format!("{:?}", ch.kind),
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
                    format!("{}/{}", ch.lines_compared, ch.lines),
                ]
            })
            .collect(),
    );
    let mut section = Section::new("Channels", vec![Block::Table(table)]);
    if c.channels.iter().any(|ch| ch.fe.is_some()) {
        section.blocks.push(Block::Paragraph(
            "The FE model under the same measured input (its printed PSD over the model's excitation, times the control):".into(),
        ));
        let fe = Table::new(
            vec![
                Column::text("channel"),
                Column::text("FE file"),
                Column::number("grid"),
                Column::quantity("peak FE", "Hz"),
                Column::quantity("Δf vs test", "%"),
                Column::number("Q FE"),
                Column::number("RMS FE"),
                Column::number("FRAC FE–test"),
            ],
            c.channels
                .iter()
                .filter_map(|ch| {
                    let fe = ch.fe.as_ref()?;
                    Some(vec![
                        ch.name.clone(),
                        format!("`{}`", fe.file),
                        fe.grid.to_string(),
                        sig(fe.peak_hz),
                        sig((fe.peak_hz - ch.peak_hz_test) / ch.peak_hz_test * 100.0),
                        sig(fe.q),
                        opt(fe.grms),
                        sig(fe.frac),
                    ])
                })
                .collect(),
        );
        section.blocks.push(Block::Table(fe));
    }
    for (i, ch) in c.channels.iter().enumerate() {
        let mut blocks = vec![Block::Paragraph(format!(
            "`{}` record {}, {} lines; noise floor {} {}; largest line difference {} dB inside the dynamic range; RMS in {}.",
            ch.file,
            ch.record,
            ch.lines,
            sig(ch.noise_floor),
            ch.curve_units,
            sig(ch.max_line_db),
            ch.units
        ))];
        let checks = Table::new(
            vec![
                Column::text("check"),
                Column::number("value"),
                Column::number("limit"),
                Column::text("result"),
            ],
            ch.checks
                .iter()
                .map(|k| {
                    let limit = if k.at_least {
                        format!("≥ {}", sig(k.limit))
                    } else {
                        format!("± {}", sig(k.limit))
                    };
                    vec![k.kind.into(), sig(k.value), limit, pass_word(k.pass)]
                })
                .collect(),
        );
        blocks.push(Block::Table(checks));
        if !ch.bands.is_empty() {
            let bands = Table::new(
                vec![
                    Column::quantity("1/3-octave band", "Hz"),
                    Column::number("test"),
                    Column::number("analysis"),
                    Column::quantity("Δ", "dB"),
                ],
                ch.bands
                    .iter()
                    .map(|b| vec![sig(b.centre_hz), sig(b.test), sig(b.analysis), sig(b.db)])
                    .collect(),
            );
            blocks.push(Block::Table(bands));
        }
        blocks.extend(plots.get(i).map(figure));
        section.subsections.push(Section::new(
            format!(
                "{}. {} — {} {} {}",
                i + 1,
                ch.name,
                ch.point,
                ch.quantity,
                ch.component
            ),
            blocks,
        ));
    }
    section
}

/// The correlation report; `plots` are the channels' overlays, then the MAC matrices.
pub fn document(
    model: &Model,
    c: &Correlation,
    command: &str,
    plots: Vec<Plot>,
    title_block: Option<TitleBlock>,
) -> Document {
    let verdict = match c.verdict {
        Verdict::Pass => "PASS",
        Verdict::Fail => "FAIL",
    };
    let blocks = vec![
        Block::Paragraph(format!(
            "**Verdict: {verdict}** against `{}` tolerances.",
            c.tolerances.name
        )),
        Block::Paragraph("The analysis is driven by the measured control PSD on the test's own frequency lines (trapezoid rule over those lines for every RMS).".into()),
    ];
    let t = &c.tolerances;
    let tolerances = Block::Paragraph(format!(
        "frequency ± {} %, amplification ± {} dB, Grms ± {} dB, band PSD ± {} dB, FRAC ≥ {}, paired-mode MAC ≥ {} and frequency ± {} %; lines compared: {} dB above the noise floor and within {} dB of the peak. Sources: `src/correlate/tolerances.rs`.",
        t.frequency_pct,
        t.amplification_db,
        t.grms_db,
        t.band_psd_db,
        t.frac_min,
        t.pairing_mac,
        t.pairing_frequency_percent,
        t.floor_margin_db,
        t.dynamic_range_db
    ));
    let mut provenance = vec![
        format!("command: `{command}`"),
        format!(
            "model: `{}` sha256 `{}`",
            model.source.path.display(),
            model.source.sha256
        ),
        format!("test plan: `{}`", c.plan),
    ];
    for f in &c.files {
        provenance.push(format!("test file `{}` sha256 `{}`", f.file, f.sha256));
    }
    for [file, sha256] in &c.fe_files {
        provenance.push(format!("FE file `{file}` sha256 `{sha256}`"));
    }
    for w in &c.warnings {
        provenance.push(format!("warning: {w}"));
    }
    let sections = vec![
        measured_input(c),
        channels(c, &plots),
        mode_pairing(c, &plots[c.channels.len().min(plots.len())..]),
        Section::new("Tolerances", vec![tolerances]),
        Section::new("Provenance", vec![Block::List(provenance)]),
    ];
    Document {
        title: format!(
            "Test–analysis correlation: {}",
            c.title.as_deref().unwrap_or(&model.title)
        ),
        title_block,
        blocks,
        sections,
        plots,
    }
}

/// The report as Markdown, without plots or title block: what the command prints.
pub fn markdown(model: &Model, c: &Correlation, command: &str) -> String {
    document(model, c, command, Vec::new(), None).markdown()
}

/// The "Mode pairing" section: per excitation with complex FRFs, the paired modes with their
/// checks, the unobservable modes, close peaks and the MAC matrix PNG (`plots`, one per set).
fn mode_pairing(c: &Correlation, plots: &[Plot]) -> Section {
    let mut section = Section::new("Mode pairing", Vec::new());
    if !c.notes.is_empty() {
        section.blocks.push(Block::List(c.notes.clone()));
    }
    if c.mode_pairing.is_empty() {
        return section;
    }
    section.blocks.push(Block::Paragraph(
        "Test shapes by quadrature picking: at each peak of Σ|H| over the complex FRF channels (and at a single channel's peak that the sum merges with a neighbour), Im H of every channel. Near a lightly damped, well separated resonance the FRF is one mode's term, purely imaginary at its frequency (the real 1 of a base-drive transmissibility drops out), so Im H is that mode's shape. Two peaks closer than their half-power bandwidths mix both modes in each picked shape: such pairs are flagged. Each test shape pairs with the analysis mode of highest MAC over the measured DOF.".into(),
    ));
    for (i, set) in c.mode_pairing.iter().enumerate() {
        let check = |p: &super::PairedMode, kind: &str| {
            p.checks
                .iter()
                .find(|k| k.kind == kind)
                .map_or("-".into(), |k| pass_word(k.pass))
        };
        let table = Table::new(
            vec![
                Column::number("test mode"),
                Column::quantity("test", "Hz"),
                Column::quantity("half-power band", "Hz"),
                Column::number("analysis mode"),
                Column::quantity("analysis", "Hz"),
                Column::quantity("Δf", "%"),
                Column::number("MAC"),
                Column::text("close modes"),
                Column::text("MAC check"),
                Column::text("frequency check"),
            ],
            set.pairs
                .iter()
                .map(|p| {
                    vec![
                        p.test_mode.to_string(),
                        sig(p.test_hz),
                        sig(p.half_power_bandwidth_hz),
                        p.analysis_mode.to_string(),
                        sig(p.analysis_hz),
                        sig(p.frequency_difference_percent),
                        format!("{:.4}", p.mac),
                        if p.close_modes { "**yes**" } else { "no" }.into(),
                        check(p, "pairing-mac"),
                        check(p, "pairing-frequency"),
                    ]
                })
                .collect(),
        );
        let mut blocks = vec![Block::Table(table)];
        if !set.unobservable_modes.is_empty() {
            blocks.push(Block::Paragraph(format!(
                "Not observable on the measured DOF (not paired): analysis mode(s) {}.",
                set.unobservable_modes
                    .iter()
                    .map(|m| m.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
        for [a, b] in &set.close_peaks {
            blocks.push(Block::Paragraph(format!(
                "**Close modes:** the peaks at {} and {} Hz are closer than their half-power bandwidths; quadrature picking mixes their shapes.",
                sig(*a),
                sig(*b)
            )));
        }
        blocks.extend(plots.get(i).map(figure));
        section.subsections.push(Section::new(
            format!("{} — measured DOF: {}", set.excitation, set.dofs.join(", ")),
            blocks,
        ));
    }
    section
}

/// Renders everything in memory, then writes it into `dir`; an error while writing removes what
/// this call wrote.
pub fn write(dir: &Path, model: &Model, c: &Correlation, command: &str) -> Result<Vec<PathBuf>> {
    let plots = plots::plots(c)?;
    let json = to_json(&Json {
        model: summary(model),
        correlation: c,
    });
    let title_block = TitleBlock::beside(&model.source.path, None)?;
    let document = document(model, c, command, plots, Some(title_block));
    write_files(
        dir,
        document.files(
            "correlation",
            vec![("correlation.json".into(), json.into_bytes())],
        ),
    )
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
