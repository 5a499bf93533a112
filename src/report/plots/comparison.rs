//! The comparison's charts: natural frequencies native against FE with their differences, and
//! the MAC and cross-orthogonality matrices (also drawn for correlate's mode pairing).

use super::*;

pub(super) fn frequencies(c: &Comparison, set: &ModeComparison) -> Result<Vec<u8>> {
    png(|root| {
        let (top, bottom) = root.split_vertically(HEIGHT * 3 / 5);
        let n = set.pairs.len() as f64;
        let f_max = set
            .pairs
            .iter()
            .map(|p| p.native_hz.max(p.fe_hz))
            .fold(0.0, f64::max)
            * 1.1;
        let f_max = f_max.max(1e-9);
        let mut chart = ChartBuilder::on(&top)
            .caption("Natural frequencies", (FONT, 22))
            .margin(12)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(0.5..n + 0.5, 0.0..f_max)
            .map_err(render_error)?;
        chart
            .configure_mesh()
            .x_desc("pair (native mode order)")
            .y_desc("frequency [Hz]")
            .max_light_lines(1)
            .x_labels(set.pairs.len() + 1)
            .x_label_formatter(&|v| ticks::integer(*v))
            .y_label_formatter(&|v| ticks::linear(*v, f_max))
            .label_style((FONT, 14))
            .draw()
            .map_err(render_error)?;
        let native: Vec<(f64, f64)> = set
            .pairs
            .iter()
            .enumerate()
            .map(|(i, p)| (i as f64 + 1.0, p.native_hz))
            .collect();
        let fe: Vec<(f64, f64)> = set
            .pairs
            .iter()
            .enumerate()
            .map(|(i, p)| (i as f64 + 1.0, p.fe_hz))
            .collect();
        chart
            .draw_series(
                native
                    .iter()
                    .map(|&(x, y)| Circle::new((x, y), 7, BLUE.stroke_width(2))),
            )
            .map_err(render_error)?
            .label("native")
            .legend(|(x, y)| Circle::new((x, y), 5, BLUE.stroke_width(2)));
        chart
            .draw_series(
                fe.iter()
                    .map(|&(x, y)| Cross::new((x, y), 6, RED.stroke_width(2))),
            )
            .map_err(render_error)?
            .label("FE")
            .legend(|(x, y)| Cross::new((x, y), 5, RED.stroke_width(2)));
        chart
            .configure_series_labels()
            .label_font((FONT, 14))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(render_error)?;

        // Scaled to the differences, not to the tolerance, so that they can be seen; the
        // tolerance lines show when they fall inside the scale.
        let limit = c.tolerances.frequency_pct;
        let worst = set
            .pairs
            .iter()
            .map(|p| p.delta_pct.abs().max(p.frequency_floor_pct))
            .fold(0.0, f64::max)
            .max(1e-12)
            * 1.6;
        let mut chart = ChartBuilder::on(&bottom)
            .caption(
                format!(
                    "Difference FE − native [%] (bars), print floor (green), {}",
                    tolerance_note(limit, worst, "%")
                ),
                (FONT, 18),
            )
            .margin(12)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(0.5..n + 0.5, -worst..worst)
            .map_err(render_error)?;
        chart
            .configure_mesh()
            .x_desc("pair")
            .y_desc("difference [%]")
            .max_light_lines(1)
            .x_labels(set.pairs.len() + 1)
            .x_label_formatter(&|v| ticks::integer(*v))
            .y_label_formatter(&|v| ticks::linear(*v, 2.0 * worst))
            .label_style((FONT, 14))
            .draw()
            .map_err(render_error)?;
        // The tolerance band, always drawn: shaded to ±limit, or filling the panel with an
        // arrow at each edge when it reaches past the scale.
        let band = limit.min(worst);
        let amber = RGBColor(230, 150, 0);
        chart
            .draw_series([Rectangle::new(
                [(0.5, -band), (n + 0.5, band)],
                amber.mix(0.12).filled(),
            )])
            .map_err(render_error)?;
        if limit < worst {
            for sign in [-1.0, 1.0] {
                chart
                    .draw_series(LineSeries::new(
                        [(0.5, sign * limit), (n + 0.5, sign * limit)],
                        amber.stroke_width(2),
                    ))
                    .map_err(render_error)?;
            }
        } else {
            // Arrows alone at the panel's corners, clear of the bars' labels: the caption
            // says how far past the scale the band reaches.
            for (arrow, y) in [("▲", worst * 0.97), ("▼", -worst * 0.8)] {
                for x in [0.52, n + 0.38] {
                    chart
                        .draw_series([Text::new(
                            arrow,
                            (x, y),
                            (FONT, 14).into_font().color(&amber),
                        )])
                        .map_err(render_error)?;
                }
            }
        }
        chart
            .draw_series(set.pairs.iter().enumerate().map(|(i, p)| {
                let x = i as f64 + 1.0;
                Rectangle::new(
                    [
                        (x - 0.08, -p.frequency_floor_pct),
                        (x + 0.08, p.frequency_floor_pct),
                    ],
                    GREEN.mix(0.4).filled(),
                )
            }))
            .map_err(render_error)?;
        chart
            .draw_series(set.pairs.iter().enumerate().map(|(i, p)| {
                let x = i as f64 + 1.0;
                Rectangle::new([(x - 0.25, 0.0), (x + 0.25, p.delta_pct)], BLUE.filled())
            }))
            .map_err(render_error)?;
        chart
            .draw_series(set.pairs.iter().enumerate().map(|(i, p)| {
                Text::new(
                    format!("{:+.2e} %", p.delta_pct),
                    (i as f64 + 0.7, worst * 0.8),
                    (FONT, 13),
                )
            }))
            .map_err(render_error)?;
        Ok(())
    })
}

/// The caption's word on a ± tolerance: drawn (red lines) when inside the scale, else said to be
/// off it, so a reader never looks for a line that is not there.
pub(super) fn tolerance_note(limit: f64, scale: f64, unit: &str) -> String {
    if limit < scale {
        format!("tolerance ±{limit} {unit} (shaded)")
    } else {
        format!(
            "tolerance ±{limit} {unit} shaded, {}× past the scale",
            crate::report::number::sig(limit / scale)
        )
    }
}

/// The row names of a matrix whose rows are the native modes 1, 2, …
pub(super) fn native_rows(values: &[Vec<f64>]) -> Vec<String> {
    (1..=values.len()).map(|n| format!("native {n}")).collect()
}

/// White to blue: the MAC and cross-orthogonality matrices.
pub(crate) fn blue(t: f64) -> RGBColor {
    RGBColor(
        (255.0 * (1.0 - 0.85 * t)) as u8,
        (255.0 * (1.0 - 0.6 * t)) as u8,
        255,
    )
}

/// A matrix of values in [0, 1] as cells coloured by `shade` (of the value clamped to [0, 1])
/// with the value written in each, row 0 on top: the MAC matrices of compare and of correlate's
/// mode pairing, and the optimisation's kinetic-energy fractions.
pub(crate) fn heat_map(
    caption: &str,
    values: &[Vec<f64>],
    row_names: &[String],
    columns: &[String],
    shade: fn(f64) -> RGBColor,
) -> Result<Vec<u8>> {
    png(|root| {
        let rows = values.len() as i32;
        let cols = values.first().map_or(0, Vec::len) as i32;
        let mut chart = ChartBuilder::on(root)
            .caption(caption, (FONT, 20))
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(90)
            .build_cartesian_2d(
                (0..(cols - 1).max(0)).into_segmented(),
                (0..(rows - 1).max(0)).into_segmented(),
            )
            .map_err(render_error)?;
        // Row 0 on top.
        let label = |v: &SegmentValue<i32>, names: &dyn Fn(usize) -> String| match v {
            SegmentValue::CenterOf(i) => names(*i as usize),
            _ => String::new(),
        };
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(cols.max(1) as usize)
            .y_labels(rows.max(1) as usize)
            .x_label_formatter(&|v| label(v, &|i| columns.get(i).cloned().unwrap_or_default()))
            .y_label_formatter(&|v| {
                label(v, &|i| {
                    row_names
                        .get(rows as usize - 1 - i)
                        .cloned()
                        .unwrap_or_default()
                })
            })
            .label_style((FONT, 14))
            .draw()
            .map_err(render_error)?;
        for (r, row) in values.iter().enumerate() {
            let y = rows - 1 - r as i32;
            for (col, &v) in row.iter().enumerate() {
                let x = col as i32;
                let t = v.clamp(0.0, 1.0);
                let cell = [
                    (SegmentValue::Exact(x), SegmentValue::Exact(y)),
                    (SegmentValue::Exact(x + 1), SegmentValue::Exact(y + 1)),
                ];
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        cell.clone(),
                        shade(t).filled(),
                    )))
                    .map_err(render_error)?;
                chart
                    .draw_series(std::iter::once(Rectangle::new(cell, BLACK.mix(0.3))))
                    .map_err(render_error)?;
                let text_colour = if t > 0.6 { WHITE } else { BLACK };
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{v:.4}"),
                        (SegmentValue::CenterOf(x), SegmentValue::CenterOf(y)),
                        (FONT, 14).into_font().color(&text_colour).pos(
                            plotters::style::text_anchor::Pos::new(
                                plotters::style::text_anchor::HPos::Center,
                                plotters::style::text_anchor::VPos::Center,
                            ),
                        ),
                    )))
                    .map_err(render_error)?;
            }
        }
        Ok(())
    })
}
