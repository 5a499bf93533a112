//! Histograms of the key outputs (nominal, p05 and p95 marked) and tornado charts of the total
//! Sobol indices, drawn with plotters on the report's embedded font (same pixels everywhere).

use crate::error::Result;
use crate::report::plots::{FONT, Plot, png_sized, render_error};
use crate::report::shown::Shown;
use crate::uncertainty::{Results, Study};
use plotters::prelude::*;

const WIDTH: u32 = 960;
const HEIGHT: u32 = 540;
const BINS: usize = 40;

/// Draws on this report's buffer size and encodes it as PNG (`report::plots` does the work).
fn png(
    draw: impl FnOnce(&DrawingArea<BitMapBackend, plotters::coord::Shift>) -> Result<()>,
) -> Result<Vec<u8>> {
    png_sized(WIDTH, HEIGHT, draw)
}

/// A file name from an output name: letters, digits and dashes.
fn slug(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

pub(super) fn plots(
    study: &Study,
    r: &Results,
    keys: &[usize],
    units: &[Shown],
) -> Result<Vec<Plot>> {
    let mut plots = Vec::new();
    let outputs = r.outputs.len();
    for &o in keys {
        let u = &units[o];
        let values: Vec<f64> = r
            .values
            .chunks(outputs)
            .map(|row| row[o] * u.scale)
            .collect();
        let name = &r.outputs[o].name;
        let limits: Vec<(f64, &str)> = study
            .limits
            .iter()
            .filter(|l| &l.output == name)
            .flat_map(|l| {
                [
                    l.below.map(|b| (b * u.scale, "lower limit")),
                    l.above.map(|a| (a * u.scale, "upper limit")),
                ]
            })
            .flatten()
            .collect();
        let m = &r.summaries[o];
        let marks = Marks {
            nominal: r.outputs[o].nominal * u.scale,
            p05: m.p05 * u.scale,
            p95: m.p95 * u.scale,
            min: m.min * u.scale,
            max: m.max * u.scale,
            limits,
        };
        plots.push(Plot {
            file_name: format!("histogram_{}.png", slug(name)),
            title: format!("Histogram of {name} with its nominal, p05, p95 and limits"),
            png: histogram(name, &u.unit, &values, &marks)?,
        });
    }
    if !r.sensitivity.is_empty() {
        for &o in keys.iter().take(4) {
            let name = &r.outputs[o].name;
            plots.push(Plot {
                file_name: format!("tornado_{}.png", slug(name)),
                title: format!("Total Sobol indices of {name}"),
                png: tornado(name, study, &r.sensitivity[o])?,
            });
        }
    }
    Ok(plots)
}

/// What a histogram marks: the nominal, the 5 % and 95 % points, the range, and the study's
/// limits on the output (in the shown unit).
struct Marks<'a> {
    nominal: f64,
    p05: f64,
    p95: f64,
    min: f64,
    max: f64,
    limits: Vec<(f64, &'a str)>,
}

fn histogram(name: &str, unit: &str, values: &[f64], m: &Marks) -> Result<Vec<u8>> {
    use crate::report::number::{figures, pretty_unit};
    // The limits are drawn, so the axis reaches them.
    let (lo, hi) = m.limits.iter().fold(
        (m.min.min(m.nominal), m.max.max(m.nominal)),
        |(lo, hi), l| (lo.min(l.0), hi.max(l.0)),
    );
    let width = if hi > lo {
        (hi - lo) / BINS as f64
    } else {
        1.0
    };
    let mut counts = [0usize; BINS];
    for v in values {
        let b = (((v - lo) / width) as usize).min(BINS - 1);
        counts[b] += 1;
    }
    // The marks stop just above the tallest bar; the legend sits in the headroom above them.
    let tallest = counts.iter().copied().max().unwrap_or(1) as f64;
    let (mark_top, top) = (tallest * 1.05, tallest * 1.5);
    let axis = if unit.is_empty() {
        name.to_string()
    } else {
        format!("{name} [{}]", pretty_unit(unit))
    };
    let shown = |v: f64| crate::report::number::with_unit(&figures(v, 5), unit);
    png(|root| {
        let mut chart = ChartBuilder::on(root)
            .caption(name, (FONT, 22))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d(lo..lo + width * BINS as f64, 0.0..top)
            .map_err(render_error)?;
        chart
            .configure_mesh()
            .x_desc(axis)
            .y_desc("samples")
            .label_style((FONT, 15))
            .y_label_formatter(&|v| crate::report::ticks::integer(*v))
            .draw()
            .map_err(render_error)?;
        chart
            .draw_series(counts.iter().enumerate().map(|(i, &c)| {
                let x0 = lo + i as f64 * width;
                Rectangle::new([(x0, 0.0), (x0 + width, c as f64)], BLUE.mix(0.5).filled())
            }))
            .map_err(render_error)?;
        for (x, label, colour) in [
            (m.nominal, "nominal", BLACK),
            (m.p05, "p05", RED),
            (m.p95, "p95", RED),
        ] {
            chart
                .draw_series(LineSeries::new(
                    [(x, 0.0), (x, mark_top)],
                    colour.stroke_width(2),
                ))
                .map_err(render_error)?
                .label(format!("{label} {}", shown(x)))
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour));
        }
        let amber = RGBColor(220, 120, 0);
        for &(x, label) in &m.limits {
            chart
                .draw_series(DashedLineSeries::new(
                    [(x, 0.0), (x, mark_top)],
                    8,
                    5,
                    amber.stroke_width(3),
                ))
                .map_err(render_error)?
                .label(format!("{label} {}", shown(x)))
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], amber.stroke_width(3))
                });
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FONT, 15))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(render_error)?;
        Ok(())
    })
}

/// Horizontal bars of the total index per variable, largest on top, with the bootstrap
/// interval as a whisker.
fn tornado(
    name: &str,
    study: &Study,
    indices: &[crate::uncertainty::sobol::Index],
) -> Result<Vec<u8>> {
    let mut order: Vec<usize> = (0..indices.len()).collect();
    order.sort_by(|&a, &b| indices[b].total.total_cmp(&indices[a].total));
    let n = order.len();
    let right = indices
        .iter()
        .map(|i| i.total_ci[1].max(i.total))
        .fold(0.0, f64::max)
        .max(0.05)
        * 1.1;
    // Room on the right for the names, written after each bar's whisker.
    let right = right * 1.6;
    png(|root| {
        let mut chart = ChartBuilder::on(root)
            .caption(format!("Total Sobol indices: {name}"), (FONT, 22))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(12)
            .build_cartesian_2d(0.0..right, 0.0..n as f64)
            .map_err(render_error)?;
        chart
            .configure_mesh()
            .x_desc("total index S_T (bar) with its 95 % bootstrap interval")
            .disable_y_mesh()
            .y_labels(0)
            .label_style((FONT, 15))
            .draw()
            .map_err(render_error)?;
        // Largest on top: row n − 1 is the first of `order`.
        for (rank, &i) in order.iter().enumerate() {
            let index = &indices[i];
            let y = (n - 1 - rank) as f64;
            chart
                .draw_series([Rectangle::new(
                    [(0.0, y + 0.2), (index.total.max(0.0), y + 0.8)],
                    BLUE.mix(0.6).filled(),
                )])
                .map_err(render_error)?;
            chart
                .draw_series(LineSeries::new(
                    [
                        (index.total_ci[0].max(0.0), y + 0.5),
                        (index.total_ci[1], y + 0.5),
                    ],
                    BLACK.stroke_width(2),
                ))
                .map_err(render_error)?;
            let label = format!("{}  {:.3}", study.variables[i].parameter, index.total);
            let at = index.total_ci[1].max(index.total) + right * 0.01;
            chart
                .draw_series([Text::new(label, (at, y + 0.6), (FONT, 15))])
                .map_err(render_error)?;
        }
        Ok(())
    })
}
