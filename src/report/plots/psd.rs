//! PSD curves, native against FE on log-log axes, with their dB difference below.

use super::*;

/// Native and FE PSD on log-log axes (with the input ASD on acceleration plots, and the level
/// below which the curve is not compared dB by dB), and below it the dB difference along
/// frequency: blue where compared, grey (clipped to the scale) below the dynamic range.
pub(super) fn psd(model: &Model, p: &PsdDelta, limit_db: f64) -> Result<Vec<u8>> {
    // In the user's units: g²/Hz for an acceleration when the ASD is in g²/Hz.
    let shown = crate::report::shown::psd(model, &p.excitation, p.quantity, &p.units);
    let points: Vec<[f64; 3]> = p
        .curve
        .iter()
        .map(|q| [q[0], q[1] * shown.scale, q[2] * shown.scale])
        .filter(|q| q[0] > 0.0 && q[1] > 0.0 && q[2] > 0.0)
        .collect();
    let asd: Vec<(f64, f64)> = match (
        p.quantity,
        model.excitations.iter().find(|e| e.name == p.excitation),
    ) {
        (crate::solve::random::Quantity::Acceleration, Some(e)) => points
            .iter()
            .filter_map(|q| {
                e.asd
                    .level_model_units(q[0])
                    .map(|a| (q[0], a * shown.scale))
            })
            .collect(),
        _ => Vec::new(),
    };
    let native: Vec<f64> = points.iter().map(|q| q[1]).collect();
    let fe: Vec<f64> = points.iter().map(|q| q[2]).collect();
    let native_floor = range_floor(&native, p.dynamic_range_db);
    let fe_floor = range_floor(&fe, p.dynamic_range_db);
    png(|root| {
        let (top, bottom) = root.split_vertically(HEIGHT * 3 / 5);
        let f0 = points.first().map_or(1.0, |q| q[0]);
        let f1 = points.last().map_or(10.0, |q| q[0]).max(f0 * 1.0001);
        let values = points
            .iter()
            .flat_map(|q| [q[1], q[2]])
            .chain(asd.iter().map(|a| a.1));
        let (lo, hi) = values.fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        let (lo, hi) = if lo.is_finite() && hi > 0.0 {
            (lo / 2.0, hi * 2.0)
        } else {
            (1e-12, 1.0)
        };
        let mut chart = ChartBuilder::on(&top)
            .caption(
                format!(
                    "{} {} {} — {}",
                    p.point,
                    p.quantity.name(),
                    p.component,
                    p.excitation
                ),
                (FONT, 20),
            )
            .margin(12)
            .x_label_area_size(30)
            .y_label_area_size(90)
            // The PSD axis is drawn as log10 on a linear scale: plotters' own log axis drops
            // the labels and lines of the lowest decades of a 16-decade span.
            .build_cartesian_2d((f0..f1).log_scale(), lo.log10()..hi.log10())
            .map_err(render_error)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .y_desc(format!(
                "PSD [{}]",
                crate::report::number::pretty_unit(&shown.unit)
            ))
            .label_style((FONT, 13))
            .x_labels(ticks::decades(f0, f1) * 9)
            .x_label_formatter(&|v| frequency_label(*v))
            .y_labels(ticks::decades(lo, hi) + 1)
            .y_label_formatter(&|v| ticks::decade(10f64.powf(*v)))
            .draw()
            .map_err(render_error)?;
        let horizontals: Vec<(f64, bool)> = ticks::log_grid(lo, hi)
            .into_iter()
            .map(|(v, major)| (v.log10(), major))
            .collect();
        let x_grid = ticks::log_grid(f0, f1);
        grid_lines(
            &mut chart,
            &x_grid,
            &horizontals,
            (f0, f1),
            (lo.log10(), hi.log10()),
        )?;
        let asd_colour = RGBColor(0, 140, 60);
        if !asd.is_empty() {
            chart
                .draw_series(LineSeries::new(
                    asd.iter().map(|&(f, a)| (f, a.log10())),
                    asd_colour.stroke_width(2),
                ))
                .map_err(render_error)?
                .label("input ASD")
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 24, y)], asd_colour.stroke_width(2))
                });
        }
        let fe_colour = RGBColor(220, 90, 0);
        chart
            .draw_series(LineSeries::new(
                points.iter().map(|q| (q[0], q[1].log10())),
                BLUE.stroke_width(2),
            ))
            .map_err(render_error)?
            .label("native (solid)")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 24, y)], BLUE.stroke_width(2)));
        // FE dashed over the native line, so the two stay apart where they agree.
        chart
            .draw_series(DashedLineSeries::new(
                points.iter().map(|q| (q[0], q[2].log10())),
                7,
                5,
                fe_colour.stroke_width(2),
            ))
            .map_err(render_error)?
            .label("FE (dashed)")
            .legend(move |(x, y)| {
                EmptyElement::at((x, y))
                    + PathElement::new([(0, 0), (9, 0)], fe_colour.stroke_width(2))
                    + PathElement::new([(15, 0), (24, 0)], fe_colour.stroke_width(2))
            });
        if native_floor > lo {
            let grey = RGBColor(120, 120, 120);
            chart
                .draw_series(DashedLineSeries::new(
                    [(f0, native_floor.log10()), (f1, native_floor.log10())],
                    2,
                    4,
                    grey.stroke_width(2),
                ))
                .map_err(render_error)?
                .label(format!(
                    "peak − {} dB: compared dB by dB above (dotted)",
                    p.dynamic_range_db
                ))
                .legend(move |(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new([(0, 0), (3, 0)], grey.stroke_width(2))
                        + PathElement::new([(8, 0), (11, 0)], grey.stroke_width(2))
                        + PathElement::new([(16, 0), (19, 0)], grey.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .label_font((FONT, 14))
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()
            .map_err(render_error)?;

        // (frequency, dB, compared)
        let db: Vec<(f64, f64, bool)> = points
            .iter()
            .map(|q| {
                let compared = q[1] >= native_floor || q[2] >= fe_floor;
                (q[0], 10.0 * (q[2] / q[1]).log10(), compared)
            })
            .collect();
        let span = db
            .iter()
            .filter(|d| d.2)
            .map(|d| d.1.abs())
            .fold(p.floor_db, f64::max)
            .max(1e-9)
            * 1.2;
        difference_panel(&bottom, &db, (f0, f1), span, limit_db, "FE − native [dB]")
    })
}

/// The difference panel under an overlay: the tolerance band ±`limit` always drawn — shaded,
/// and when it reaches past the scale, filling the panel with arrows at both edges saying how
/// far — the compared points (blue) over the ones below the range (grey, clipped).
pub(crate) fn difference_panel(
    area: &DrawingArea<BitMapBackend, plotters::coord::Shift>,
    db: &[(f64, f64, bool)],
    (f0, f1): (f64, f64),
    span: f64,
    limit: f64,
    label: &str,
) -> Result<()> {
    let off_scale = limit >= span;
    let mut chart = ChartBuilder::on(area)
        .caption(
            if off_scale {
                format!(
                    "{label}: blue compared, grey below the range; tolerance ±{limit} dB reaches {}× past the scale",
                    crate::report::number::sig(limit / span)
                )
            } else {
                format!("{label}: blue compared, grey below the range; tolerance ±{limit} dB shaded")
            },
            (FONT, 15),
        )
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(90)
        .build_cartesian_2d((f0..f1).log_scale(), -span..span)
        .map_err(render_error)?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .light_line_style(TRANSPARENT)
        .bold_line_style(BLACK.mix(0.2))
        .x_desc("frequency [Hz]")
        .y_desc(label)
        .label_style((FONT, 13))
        .x_labels(ticks::decades(f0, f1) * 9)
        .x_label_formatter(&|v| frequency_label(*v))
        .y_labels(5)
        .y_label_formatter(&|v| ticks::linear(*v, 2.0 * span))
        .draw()
        .map_err(render_error)?;
    let band = limit.min(span);
    let green = RGBColor(0, 150, 70);
    chart
        .draw_series([Rectangle::new(
            [(f0, -band), (f1, band)],
            green.mix(0.12).filled(),
        )])
        .map_err(render_error)?;
    grid_lines(
        &mut chart,
        &ticks::log_grid(f0, f1),
        &[],
        (f0, f1),
        (-span, span),
    )?;
    if off_scale {
        // Arrows at the top and bottom edges: the band goes on beyond them.
        let at = f0 * (f1 / f0).powf(0.015);
        for sign in [1.0, -1.0] {
            // Text hangs below its anchor.
            let y = if sign > 0.0 {
                span * 0.95
            } else {
                -span * 0.72
            };
            let label = format!(
                "{} ±{limit} dB off scale",
                if sign > 0.0 { "▲" } else { "▼" }
            );
            chart
                .draw_series([Text::new(
                    label,
                    (at, y),
                    (FONT, 13).into_font().color(&green),
                )])
                .map_err(render_error)?;
        }
    } else {
        for sign in [-1.0, 1.0] {
            chart
                .draw_series(LineSeries::new(
                    [(f0, sign * limit), (f1, sign * limit)],
                    green.stroke_width(2),
                ))
                .map_err(render_error)?;
        }
    }
    chart
        .draw_series(
            db.iter()
                .filter(|d| !d.2)
                .map(|d| Circle::new((d.0, d.1.clamp(-span, span)), 1, BLACK.mix(0.3))),
        )
        .map_err(render_error)?;
    chart
        .draw_series(
            db.iter()
                .filter(|d| d.2)
                .map(|d| Circle::new((d.0, d.1.clamp(-span, span)), 2, BLUE.filled())),
        )
        .map_err(render_error)?;
    Ok(())
}

/// Frequencies at the decades: 10, 100, 1000 Hz.
pub(crate) fn frequency_label(hz: f64) -> String {
    let label = ticks::decade(hz);
    if label.is_empty() || hz < 1.0 {
        label
    } else {
        format!("{}", hz.round())
    }
}
