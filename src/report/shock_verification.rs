//! The verification report's shock and sustained-load sections: per pulse and FE file, every
//! response's peak, time of peak and history native against FE with the floor each is judged
//! above, the SRS worst differences, and the two figures of `plots::shock`; per sustained load
//! and FE file, deflections and isolator forces native against FE on the scale they are judged on.

use super::Report;
use super::document::{Block, Column, Section, Table};
use super::number::{figures, pretty_unit, sig, signed};
use super::plots::{ShockRun, grouped, shock_runs};
use crate::compare::{Comparison, StaticDelta, file_label};
use crate::model::Model;

pub const SHOCK: &str = "Shock pulses against FE";
pub const SUSTAINED: &str = "Sustained loads against FE";

/// Whether a plot belongs to the shock section (and so not to the plots at the end).
pub fn is_shock_plot(file_name: &str) -> bool {
    file_name.starts_with("shock_time_") || file_name.starts_with("shock_srs_")
}

/// "Shock pulses against FE", when the comparison has shock deltas.
pub fn shock_section(r: &Report) -> Option<Section> {
    let c = r.comparison;
    if c.shock.is_empty() {
        return None;
    }
    let t = &c.tolerances;
    let intro = Block::Paragraph(format!(
        "Each response of each pulse, native (exact) against the FE's history at the FE's output times: the peak |value| (limit ±{} %), its time in % of the pulse duration (±{} %; not judged where the next peak lies within the peak's floor of it), the largest difference over the history in % of the native peak ({} %), and the maximax SRS of the absolute translational accelerations and of the base input in dB (±{} dB). Each floor is what the FE's print and its integration step can resolve. Accelerations are absolute, displacements and velocities relative to the base.",
        t.shock_peak_pct, t.shock_time_pct, t.shock_history_pct, t.shock_srs_db
    ));
    let subsections = shock_runs(c)
        .into_iter()
        .map(|run| run_section(r, &run))
        .collect();
    Some(Section {
        subsections,
        ..Section::new(SHOCK, vec![intro])
    })
}

/// One pulse against one FE file: its two tables and figures.
fn run_section(r: &Report, run: &ShockRun) -> Section {
    let file = file_label(run.fe_file);
    let duration_ms = r
        .model
        .shocks
        .iter()
        .find(|s| s.name == run.shock)
        .map(|s| 1e3 * s.pulse.duration_s);
    let mut blocks = Vec::new();
    if let Some(ms) = duration_ms {
        blocks.push(Block::Paragraph(format!(
            "Pulse `{}` ({} ms) against `{file}`.",
            run.shock,
            figures(ms, 4)
        )));
    }
    blocks.push(Block::Table(responses_table(run, &file)));
    if !run.srs.is_empty() {
        blocks.push(Block::Table(srs_table(run, &file)));
    }
    for name in [run.time_file_name(), run.srs_file_name()] {
        if let Some(p) = r.plots.iter().find(|p| p.file_name == name) {
            blocks.push(super::document::figure(p));
        }
    }
    Section::new(format!("{}: {file}", run.shock), blocks)
}

fn responses_table(run: &ShockRun, file: &str) -> Table {
    let rows = run
        .deltas
        .iter()
        .map(|d| {
            let time = if d.time_judged {
                signed(d.time_pct, 5)
            } else {
                "not judged".into()
            };
            vec![
                d.point.clone(),
                d.quantity.into(),
                d.component.clone(),
                d.frame.into(),
                pretty_unit(&d.unit),
                figures(d.native_peak, 5),
                figures(d.fe_peak, 5),
                signed(d.peak_pct, 5),
                sig(d.peak_floor_pct),
                figures(d.native_time_s, 4),
                figures(d.fe_time_s, 4),
                time,
                figures(d.history_pct, 5),
                sig(d.history_floor_pct),
            ]
        })
        .collect();
    Table::new(
        vec![
            Column::text("point"),
            Column::text("quantity"),
            Column::text("comp."),
            Column::text("frame"),
            Column::text("unit"),
            Column::number("native peak"),
            Column::number("FE peak"),
            Column::quantity("peak diff.", "%"),
            Column::quantity("floor", "%"),
            Column::quantity("native t of peak", "s"),
            Column::quantity("FE t of peak", "s"),
            Column::quantity("t diff. (of duration)", "%"),
            Column::quantity("history diff. (of peak)", "%"),
            Column::quantity("floor", "%"),
        ],
        rows,
    )
    .captioned(format!(
        "Pulse {} against {file}: peak, time of peak and history of each response, native and FE",
        run.shock
    ))
}

fn srs_table(run: &ShockRun, file: &str) -> Table {
    let rows = run
        .srs
        .iter()
        .map(|s| {
            vec![
                s.point.clone(),
                s.component.clone(),
                signed(s.max_db, 4),
                figures(s.at_hz, 4),
                sig(s.floor_db),
            ]
        })
        .collect();
    Table::new(
        vec![
            Column::text("point"),
            Column::text("comp."),
            Column::quantity("worst", "dB"),
            Column::quantity("at", "Hz"),
            Column::quantity("floor", "dB"),
        ],
        rows,
    )
    .captioned(format!(
        "Pulse {} against {file}: the largest difference of the maximax SRS over the band, 20·log10(FE/native)",
        run.shock
    ))
}

/// "Sustained loads against FE", when the comparison has static deltas.
pub fn sustained_section(model: &Model, c: &Comparison) -> Option<Section> {
    if c.statics.is_empty() {
        return None;
    }
    let intro = Block::Paragraph(format!(
        "Each sustained load against each static FE run: the deflection of the CG (six components) and of each point (three), and each isolator's force along p, q, r. A difference is judged in % of the scale beside it — the largest translation of its point, the largest rotation of the CG, the largest isolator force of the load — so a component the load leaves near zero is no ratio of round-off (limit ±{} %).",
        c.tolerances.static_pct
    ));
    let subsections = grouped(&c.statics, |d| (d.load.as_str(), d.fe_file.as_str()))
        .into_iter()
        .map(|((load, fe_file), deltas)| {
            let file = file_label(fe_file);
            let table = static_table(model, &deltas).captioned(format!(
                "Sustained load {load} against {file}: deflections and isolator forces, native and FE"
            ));
            Section::new(format!("{load}: {file}"), vec![Block::Table(table)])
        })
        .collect();
    Some(Section {
        subsections,
        ..Section::new(SUSTAINED, vec![intro])
    })
}

fn static_table(model: &Model, deltas: &[&StaticDelta]) -> Table {
    let u = &model.units;
    let rows = deltas
        .iter()
        .map(|d| {
            let unit = match (d.quantity, d.component.starts_with('R')) {
                ("force", _) => u.force_symbol().to_string(),
                (_, true) => "rad".into(),
                _ => u.length_symbol().to_string(),
            };
            vec![
                d.at.clone(),
                d.quantity.into(),
                d.component.into(),
                pretty_unit(&unit),
                figures(d.native, 6),
                figures(d.fe, 6),
                figures(d.scale, 6),
                signed(d.delta_pct, 4),
                sig(d.floor_pct),
            ]
        })
        .collect();
    Table::new(
        vec![
            Column::text("at"),
            Column::text("quantity"),
            Column::text("comp."),
            Column::text("unit"),
            Column::number("native"),
            Column::number("FE"),
            Column::number("scale"),
            Column::quantity("diff. (of scale)", "%"),
            Column::quantity("floor", "%"),
        ],
        rows,
    )
}
