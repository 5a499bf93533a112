//! The shock command's output for people: the console text, and the report (report.md,
//! report.html, PNGs through the optimisation report's writer) with the peaks, the sustained
//! loads, the margins, and per shock a time-history plot and an SRS plot.

use super::optimise::{OptimiseReport, Table};
use super::plots::{FONT, Plot, png, render_error};
use super::ticks;
use super::title_block::TitleBlock;
use crate::error::Result;
use crate::model::Model;
use crate::shock::{Margin, ShockSolution, SustainedSolution};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::fmt::Write as _;

/// What the shock command solved, for the report and the console.
pub struct ShockReportInput<'a> {
    pub model: &'a Model,
    pub notes: &'a [String],
    pub shocks: &'a [ShockSolution],
    pub sustained: &'a [SustainedSolution],
}

/// Every table: per shock its peaks, per sustained load its isolators, then all margins.
fn tables(r: &ShockReportInput) -> Vec<Table> {
    let mut tables = Vec::new();
    for s in r.shocks {
        tables.push(Table {
            title: format!("Shock {}: peaks", s.name),
            note: format!(
                "{} pulse, peak {:.6e} {} over {} s along ({:.6}, {:.6}, {:.6}), velocity change {:.6e}; window {:.4} s, {} path. Acceleration is absolute, the rest relative to the base.",
                s.pulse.shape.name(),
                s.pulse.peak,
                s.pulse.unit,
                s.pulse.duration_s,
                s.direction[0],
                s.direction[1],
                s.direction[2],
                s.pulse.velocity_change,
                s.window_s,
                s.path
            ),
            header: ["point", "quantity", "comp", "peak", "max", "min", "t of peak [s]", "unit"]
                .map(String::from)
                .to_vec(),
            rows: s
                .responses
                .iter()
                .map(|p| {
                    vec![
                        p.point.clone(),
                        p.quantity.name().into(),
                        p.component.clone(),
                        format!("{:.6e}", p.peak),
                        format!("{:.6e}", p.max),
                        format!("{:.6e}", p.min),
                        format!("{:.6}", p.time_of_peak_s),
                        p.unit.clone(),
                    ]
                })
                .collect(),
        });
    }
    let units = &r.model.units;
    for s in r.sustained {
        let a = s.acceleration;
        tables.push(Table {
            title: format!("Sustained {}: isolators", s.name),
            note: format!(
                "Load factor ({:.4}, {:.4}, {:.4}) g on the body; deflection in {}, force in {}, along each isolator's p, q, r.",
                a[0] / units.gravity,
                a[1] / units.gravity,
                a[2] / units.gravity,
                units.length_symbol(),
                units.force_symbol()
            ),
            header: ["isolator", "δp", "δq", "δr", "Fp", "Fq", "Fr"]
                .map(String::from)
                .to_vec(),
            rows: s
                .isolators
                .iter()
                .map(|i| {
                    [
                        i.name.clone(),
                        format!("{:.6e}", i.deflection.p),
                        format!("{:.6e}", i.deflection.q),
                        format!("{:.6e}", i.deflection.r),
                        format!("{:.6e}", i.force.p),
                        format!("{:.6e}", i.force.q),
                        format!("{:.6e}", i.force.r),
                    ]
                    .to_vec()
                })
                .collect(),
        });
    }
    let margins: Vec<&Margin> = r
        .shocks
        .iter()
        .flat_map(|s| &s.margins)
        .chain(r.sustained.iter().flat_map(|s| &s.margins))
        .collect();
    if !margins.is_empty() {
        tables.push(Table {
            title: "Margins".into(),
            note: "allowable/|actual| − 1 per isolator axis: deflection against allowed_deflection, force against rated_load; a negative margin fails (exit code 1).".into(),
            header: ["case", "isolator", "quantity", "axis", "allowable", "actual", "margin", ""]
                .map(String::from)
                .to_vec(),
            rows: margins
                .iter()
                .map(|m| {
                    vec![
                        m.case.clone(),
                        m.isolator.clone(),
                        m.quantity.name().into(),
                        m.axis.into(),
                        format!("{:.6e}", m.allowable),
                        format!("{:.6e}", m.actual),
                        m.margin.map_or("—".into(), |v| format!("{v:.4}")),
                        if m.is_negative() { "FAIL" } else { "ok" }.into(),
                    ]
                })
                .collect(),
        });
    }
    tables
}

/// The console text: the notes, then every table in columns.
pub fn shock_text(r: &ShockReportInput) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{}", r.model.title);
    for n in r.notes {
        let _ = writeln!(s, "note: {n}");
    }
    for t in tables(r) {
        let _ = writeln!(s, "\n{}\n{}", t.title, t.note);
        let widths: Vec<usize> = (0..t.header.len())
            .map(|c| {
                t.rows
                    .iter()
                    .map(|row| row[c].chars().count())
                    .chain([t.header[c].chars().count()])
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        for row in std::iter::once(&t.header).chain(&t.rows) {
            let cells: Vec<String> = row
                .iter()
                .zip(&widths)
                .map(|(c, w)| format!("{c:<w$}"))
                .collect();
            let _ = writeln!(s, "{}", cells.join("  ").trim_end());
        }
    }
    s
}

/// The report: the tables above and, per shock, its time histories and SRS.
pub fn shock_report(r: &ShockReportInput, command: &str) -> Result<OptimiseReport> {
    let mut plots = Vec::new();
    for (i, s) in r.shocks.iter().enumerate() {
        plots.push(time_history(&format!("shock-{}-time.png", i + 1), s)?);
        plots.push(srs_plot(&format!("shock-{}-srs.png", i + 1), s)?);
    }
    let summary = r.notes.to_vec();
    Ok(OptimiseReport {
        kind: "Shock",
        title: r.model.title.clone(),
        command: command.into(),
        model_file: r.model.source.path.display().to_string(),
        model_sha256: r.model.source.sha256.clone(),
        summary,
        tables: tables(r),
        plots,
        title_block: TitleBlock::beside(&r.model.source.path, None)?,
    })
}

const COLOURS: [RGBColor; 4] = [
    RGBColor(30, 90, 200),
    RGBColor(200, 60, 30),
    RGBColor(40, 150, 60),
    RGBColor(150, 60, 170),
];

/// The base input and the CG's absolute acceleration T1..T3 against time.
fn time_history(file_name: &str, s: &ShockSolution) -> Result<Plot> {
    let title = format!("Shock {}: base input and CG absolute acceleration", s.name);
    let mut curves: Vec<(String, &[f64])> = vec![("base input".into(), &s.input[..])];
    for r in s
        .responses
        .iter()
        .filter(|r| r.point == "cg" && r.quantity.name() == "acceleration")
        .filter(|r| r.component.starts_with('T'))
    {
        curves.push((format!("cg {}", r.component), &r.values[..]));
    }
    let (lo, hi) = curves
        .iter()
        .flat_map(|(_, v)| v.iter())
        .fold((0.0f64, 0.0f64), |(lo, hi), &v| (lo.min(v), hi.max(v)));
    let pad = 0.05 * (hi - lo).max(f64::MIN_POSITIVE);
    let end = s.times_s.last().copied().unwrap_or(1.0);
    let unit = s.pulse.unit.clone();
    let png = png(|root| {
        let mut chart = ChartBuilder::on(root)
            .caption(&title, (FONT, 20))
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(90)
            .build_cartesian_2d(0.0..end, (lo - pad)..(hi + pad))
            .map_err(render_error)?;
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc(format!(
                "acceleration [{}]",
                crate::report::number::pretty_unit(&unit)
            ))
            .x_label_formatter(&|t| ticks::linear(*t, end))
            .y_label_formatter(&|v| ticks::linear(*v, hi - lo))
            .max_light_lines(4)
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 15))
            .draw()
            .map_err(render_error)?;
        let series = curves.iter().map(|(name, values)| {
            let points = s.times_s.iter().copied().zip(values.iter().copied());
            (name, vec![points.collect()])
        });
        // The pulse and the largest peaks come first: the upper right stays clear.
        draw_curves(&mut chart, series, SeriesLabelPosition::UpperRight)
    })?;
    Ok(Plot {
        file_name: file_name.into(),
        title,
        png,
    })
}

/// The maximax SRS of the input and of the CG's translational accelerations, log-log (drawn as
/// log10 on linear axes, as the PSD plots are).
fn srs_plot(file_name: &str, s: &ShockSolution) -> Result<Plot> {
    let title = format!("Shock {}: maximax SRS, Q = {}", s.name, s.srs.q);
    let mut curves: Vec<(String, &[[f64; 2]])> = vec![("base input".into(), &s.srs.input[..])];
    for c in s.srs.responses.iter().filter(|c| c.point == "cg") {
        curves.push((format!("cg {}", c.component), &c.maximax[..]));
    }
    let log = |v: f64| v.max(f64::MIN_POSITIVE).log10();
    let points = curves.iter().flat_map(|(_, c)| c.iter());
    let (f0, f1, top) = points.fold((f64::INFINITY, 0.0f64, 0.0f64), |(a, b, t), p| {
        (a.min(p[0]), b.max(p[0]), t.max(p[1]))
    });
    let (x0, x1) = (log(f0), log(f1).max(log(f0) + 1e-6));
    let (y1, y0) = (log(top) + 0.2, log(top) - 4.0);
    let unit = s.srs.unit.clone();
    let png = png(|root| {
        let mut chart = ChartBuilder::on(root)
            .caption(&title, (FONT, 20))
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(90)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(render_error)?;
        // Labels at the decades only; the grid is decades with log minor lines.
        let decade = |v: f64| {
            let d = 10f64.powf(v);
            if (v - v.round()).abs() < 1e-6 {
                axis_number(d)
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("natural frequency [Hz]")
            .y_desc(format!(
                "maximax acceleration [{}]",
                crate::report::number::pretty_unit(&unit)
            ))
            .x_labels(((x1 - x0).ceil() as usize + 1) * 9)
            .y_labels(((y1 - y0).ceil() as usize + 1) * 9)
            .x_label_formatter(&|x| decade(*x))
            .y_label_formatter(&|y| decade(*y))
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 15))
            .draw()
            .map_err(render_error)?;
        let in_log = |lines: Vec<(f64, bool)>| -> Vec<(f64, bool)> {
            lines.into_iter().map(|(v, m)| (v.log10(), m)).collect()
        };
        crate::report::plots::grid_lines(
            &mut chart,
            &in_log(crate::report::plots::log_grid(
                10f64.powf(x0),
                10f64.powf(x1),
            )),
            &in_log(crate::report::plots::log_grid(
                10f64.powf(y0),
                10f64.powf(y1),
            )),
            (x0, x1),
            (y0, y1),
        )?;
        // A curve below the axis is not drawn along its edge, where it would read as data.
        let series = curves.iter().map(|(name, curve)| {
            let points = curve.iter().map(|p| (log(p[0]), log(p[1])));
            (name, runs_above(points, y0))
        });
        draw_curves(&mut chart, series, SeriesLabelPosition::LowerRight)
    })?;
    Ok(Plot {
        file_name: file_name.into(),
        title,
        png,
    })
}

/// The runs of consecutive points at or above `floor`.
fn runs_above(points: impl Iterator<Item = (f64, f64)>, floor: f64) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for p in points {
        match runs.last_mut() {
            Some(run) if p.1 >= floor => run.push(p),
            Some(run) if !run.is_empty() => runs.push(Vec::new()),
            _ => {}
        }
    }
    runs.retain(|r| !r.is_empty());
    runs
}

/// Each named curve (its runs of points) in the next colour, then the legend at `position`.
fn draw_curves<'a, 'c, 'b: 'c>(
    chart: &mut ChartContext<'c, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    curves: impl Iterator<Item = (&'a String, Vec<Vec<(f64, f64)>>)>,
    position: SeriesLabelPosition,
) -> Result<()> {
    for (i, (name, runs)) in curves.enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        for (k, run) in runs.into_iter().enumerate() {
            let drawn = chart
                .draw_series(LineSeries::new(run, colour.stroke_width(2)))
                .map_err(render_error)?;
            if k == 0 {
                drawn
                    .label(name.as_str())
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour));
            }
        }
    }
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font((FONT, 14))
        .draw()
        .map_err(render_error)
}

/// A decade's label on a log axis drawn linearly: 100000, 10, 1, 0.1, 0.01 (the decade is
/// 10^round(log10 v), since 10^1 computed as a power may arrive as 9.999…).
fn axis_number(v: f64) -> String {
    let exponent = v.log10().round() as i32;
    if exponent >= 0 {
        format!("{:.0}", 10f64.powi(exponent))
    } else {
        format!(
            "{:.*}",
            exponent.unsigned_abs() as usize,
            10f64.powi(exponent)
        )
    }
}
