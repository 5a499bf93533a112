//! The uncertainty report as a [`Document`]: the study, the parameters, the statistics, the
//! exceedance table, the Sobol indices and the plots.

use crate::model::Model;
use crate::report::document::{Block, Column, Document, Section, Table, plots_section};
use crate::report::number::sig;
use crate::report::plots::Plot;
use crate::report::shown::Shown;
use crate::report::title_block::TitleBlock;
use crate::uncertainty::distribution::Shape;
use crate::uncertainty::distribution::truncation_note;
use crate::uncertainty::statistics::Bounds;
use crate::uncertainty::{Method, Results, Study};
use std::collections::BTreeMap;

fn columns(names: &[&str]) -> Vec<Column> {
    names.iter().map(|n| Column::text(n)).collect()
}

fn parameters(study: &Study) -> Section {
    let rows = study.variables.iter().map(|v| {
        let d = &v.distribution;
        let what = if d.scale { "factor" } else { "shift" };
        let shape = match d.shape {
            Shape::Normal { mean, std } => format!("normal {what}, mean {mean}, std {std}"),
            Shape::Lognormal { mu, sigma } => format!("lognormal {what}, μ {mu:.6}, σ {sigma:.6}"),
            Shape::Uniform { low, high } => format!("uniform {what} on [{low}, {high}]"),
            Shape::Triangular { low, mode, high } => {
                format!("triangular {what} on [{low}, {high}], mode {mode}")
            }
        };
        let truncation = d
            .truncation
            .map(|[a, b]| format!("[{}, {}]", sig(a), sig(b)))
            .unwrap_or_else(|| "—".into());
        vec![format!("`{}`", v.parameter), shape, truncation]
    });
    let table = Table::new(
        columns(&["parameter", "distribution", "truncated to"]),
        rows.collect(),
    );
    Section::new("Parameters", vec![Block::Table(table)])
}

/// An output's largest magnitude over the nominal and the samples.
fn largest(nominal: f64, m: &crate::uncertainty::statistics::Summary) -> f64 {
    [nominal, m.min, m.max]
        .into_iter()
        .fold(0.0, |a: f64, v| a.max(v.abs()))
}

/// Per output, the level below which it is round-off: a billionth of the largest value of the
/// outputs that differ from it only in component and share its unit (an isolator's r force
/// beside its p force, a rigid-body frequency beside the elastic ones).
fn round_off_floors(r: &Results, units: &[Shown]) -> Vec<f64> {
    let group = |i: usize| {
        let name = r.outputs[i].name.as_str();
        (
            name.rsplit_once('.').map_or(name, |(g, _)| g),
            units[i].unit.as_str(),
        )
    };
    let mut peaks: BTreeMap<(&str, &str), f64> = BTreeMap::new();
    for (i, (o, m)) in r.outputs.iter().zip(&r.summaries).enumerate() {
        let peak = peaks.entry(group(i)).or_insert(0.0);
        *peak = peak.max(largest(o.nominal, m));
    }
    (0..r.outputs.len())
        .map(|i| 1e-9 * peaks[&group(i)])
        .collect()
}

/// The statistics in two tables, so each fits an A4 page's width without breaking the outputs'
/// names: the central values and range, then the percentiles and Wilks' tolerance bounds.
fn statistics(r: &Results, units: &[Shown]) -> Section {
    let floors = round_off_floors(r, units);
    let rows = |figures: &dyn Fn(&crate::uncertainty::statistics::Summary, f64) -> Vec<f64>| {
        r.outputs
            .iter()
            .zip(&r.summaries)
            .zip(units.iter().zip(&floors))
            .map(|((o, m), (u, &floor))| {
                let mut row = vec![
                    format!("`{}`", o.name),
                    crate::report::number::pretty_unit(&u.unit),
                ];
                let values = figures(m, o.nominal);
                let size = largest(o.nominal, m);
                if size > 0.0 && size < floor {
                    row.push(crate::report::number::round_off(floor * u.scale, ""));
                    row.resize(2 + values.len(), "—".into());
                } else {
                    row.extend(values.iter().map(|&v| {
                        if v.is_nan() {
                            "—".into()
                        } else {
                            sig(v * u.scale)
                        }
                    }));
                }
                row
            })
            .collect::<Vec<_>>()
    };
    let heading = |numbers: &[&str]| {
        let mut c = columns(&["output", "unit"]);
        c.extend(numbers.iter().map(|n| Column::number(n)));
        c
    };
    let central = Table::new(
        heading(&["nominal", "mean", "std", "min", "max"]),
        rows(&|m, nominal| vec![nominal, m.mean, m.std, m.min, m.max]),
    )
    .captioned("Central values and range over the samples".into());
    let upper = |b: Option<Bounds>| b.map_or(f64::NAN, |b| b.upper);
    let percentiles = Table::new(
        heading(&[
            "p01",
            "p05",
            "p50",
            "p95",
            "p99",
            "95/50 upper",
            "99/90 upper",
        ]),
        rows(&|m, _| {
            vec![
                m.p01,
                m.p05,
                m.p50,
                m.p95,
                m.p99,
                upper(m.wilks_95_50),
                upper(m.wilks_99_90),
            ]
        }),
    )
    .captioned(
        "Percentiles, and Wilks' one-sided upper tolerance bounds (95 % of the population at 50 % \
         confidence, 99 % at 90 %)"
            .into(),
    );
    Section::new(
        "Statistics",
        vec![Block::Table(central), Block::Table(percentiles)],
    )
}

fn exceedance(study: &Study, r: &Results, n: usize) -> Section {
    let rows = study.limits.iter().zip(&r.limits).map(|(l, p)| {
        let limit = [
            l.below.map(|b| format!("below {b}")),
            l.above.map(|a| format!("above {a}")),
        ]
        .into_iter()
        .flatten()
        .collect::<Vec<_>>()
        .join(", ");
        vec![
            format!("`{}`", l.output),
            limit,
            format!("{} of {n}", p.count),
            format!("{:.5}", p.probability),
            format!("{:.5} – {:.5}", p.ci95[0], p.ci95[1]),
        ]
    });
    let table = Table::new(
        columns(&[
            "output",
            "limit",
            "samples violating",
            "probability",
            "95 % interval (Wilson)",
        ]),
        rows.collect(),
    );
    Section::new("Exceedance", vec![Block::Table(table)])
}

fn sobol(study: &Study, r: &Results, key_outputs: &[usize]) -> Section {
    let rows = key_outputs.iter().flat_map(|&o| {
        study
            .variables
            .iter()
            .zip(&r.sensitivity[o])
            .map(move |(v, i)| {
                vec![
                    format!("`{}`", r.outputs[o].name),
                    format!("`{}`", v.parameter),
                    format!("{:.4}", i.first_order),
                    format!("{:.4} – {:.4}", i.first_order_ci[0], i.first_order_ci[1]),
                    format!("{:.4}", i.total),
                    format!("{:.4} – {:.4}", i.total_ci[0], i.total_ci[1]),
                ]
            })
    });
    let table = Table::new(
        columns(&[
            "output",
            "parameter",
            "first order",
            "interval",
            "total",
            "interval",
        ]),
        rows.collect(),
    );
    Section::new(
        "Sobol indices",
        vec![
            Block::Paragraph(
                "First order (Saltelli 2010) and total (Jansen 1999), 95 % bootstrap intervals."
                    .into(),
            ),
            Block::Table(table),
        ],
    )
}

pub fn document(
    model: &Model,
    study: &Study,
    r: &Results,
    key_outputs: &[usize],
    units: &[Shown],
    plots: Vec<Plot>,
    title_block: TitleBlock,
) -> Document {
    let n = r.values.len() / r.outputs.len().max(1);
    let method = match study.method {
        Method::MonteCarlo => format!("Monte Carlo: {n} samples"),
        Method::Sobol => format!(
            "Sobol (Saltelli design): N = {} rows, statistics over their {n} A and B samples",
            study.samples
        ),
    };
    let blocks = vec![
        Block::Paragraph(format!(
            "{method}, seed {}, {} model runs. Model `{}` (sha256 `{}`).",
            study.seed,
            r.runs,
            model.source.path.display(),
            model.source.sha256
        )),
        Block::Paragraph(format!("Truncation: {}.", truncation_note())),
    ];
    let mut sections = vec![parameters(study), statistics(r, units)];
    if !study.limits.is_empty() {
        sections.push(exceedance(study, r, n));
    }
    if !r.sensitivity.is_empty() {
        sections.push(sobol(study, r, key_outputs));
    }
    sections.push(plots_section(&plots));
    Document {
        title: format!("Uncertainty: {}", model.title),
        title_block: Some(title_block),
        blocks,
        sections,
        plots,
    }
}
