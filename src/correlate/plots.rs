//! One overlay per channel: the measured and the analysis curve with the band the tolerance
//! allows around the analysis and the measurement's noise floor, and below it the dB
//! difference per line against its limits. Drawn on the embedded font like `report::plots`.

use super::{ChannelResult, Correlation, Kind};
use crate::error::Result;
use crate::report::number::pretty_unit;
use crate::report::plots::{
    Abscissa, COMPARED_AND_BELOW, Difference, Dots, FONT, HEIGHT, Plot, blue, difference_panel,
    frequency_label, grid_lines, heat_map, log_grid, png, render_error,
};
use plotters::prelude::*;

/// A file-name-safe slug of the channel.
fn slug(c: &ChannelResult, index: usize) -> String {
    let s: String = format!("{}-{}-{}", c.point, c.quantity, c.component)
        .chars()
        .map(|ch| {
            if ch.is_ascii_alphanumeric() {
                ch.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect();
    format!("correlate-{:02}-{s}.png", index + 1)
}

/// One overlay per channel, in channel order, then one MAC matrix per paired excitation.
pub fn plots(c: &Correlation) -> Result<Vec<Plot>> {
    let mut out = c
        .channels
        .iter()
        .enumerate()
        .map(|(i, ch)| {
            Ok(Plot {
                file_name: slug(ch, i),
                title: format!(
                    "{} — {} {} {}",
                    ch.name, ch.point, ch.quantity, ch.component
                ),
                png: overlay(ch, c.tolerances.band_psd_db)?,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    for (i, set) in c.mode_pairing.iter().enumerate() {
        let rows: Vec<String> = set
            .pairs
            .iter()
            .map(|p| format!("test {:.2} Hz", p.test_hz))
            .collect();
        let columns: Vec<String> = set
            .analysis_modes_in_matrix
            .iter()
            .map(|m| format!("analysis {m}"))
            .collect();
        out.push(Plot {
            file_name: format!("correlate-mac-{:02}.png", i + 1),
            title: format!(
                "MAC of the test shapes ({}) and the analysis modes",
                set.excitation
            ),
            png: heat_map(
                &format!(
                    "MAC: test shapes (rows) vs analysis modes, {}",
                    set.excitation
                ),
                &set.mac_matrix,
                &rows,
                &columns,
                blue,
            )?,
        });
    }
    Ok(out)
}

fn overlay(ch: &ChannelResult, band_db: f64) -> Result<Vec<u8>> {
    let k = &ch.curves;
    let positive = |v: f64| v > 0.0 && v.is_finite();
    let test: Vec<(f64, f64)> = k
        .frequencies
        .iter()
        .zip(&k.test)
        .filter(|(_, v)| positive(**v))
        .map(|(f, v)| (*f, *v))
        .collect();
    let analysis: Vec<(f64, f64)> = k
        .frequencies
        .iter()
        .zip(&k.analysis)
        .filter(|(_, v)| positive(**v))
        .map(|(f, v)| (*f, *v))
        .collect();
    let width = 10f64.powf(band_db / 10.0);
    let (f0, f1) = (
        k.frequencies[0].max(1e-3),
        k.frequencies[k.frequencies.len() - 1],
    );
    let f1 = f1.max(f0 * 1.001);
    let (lo, hi) = test
        .iter()
        .chain(&analysis)
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
            (lo.min(p.1), hi.max(p.1))
        });
    let (lo, hi) = if lo.is_finite() && hi > 0.0 {
        (lo / 2.0, hi * 2.0 * width)
    } else {
        (1e-12, 1.0)
    };
    png(|root| {
        let (top, bottom) = root.split_vertically(HEIGHT * 3 / 5);
        let mut chart = ChartBuilder::on(&top)
            .caption(
                format!(
                    "{} — {} {} {} ({})",
                    ch.name, ch.point, ch.quantity, ch.component, ch.excitation
                ),
                (FONT, 20),
            )
            .margin(12)
            .x_label_area_size(30)
            .y_label_area_size(90)
            .build_cartesian_2d((f0..f1).log_scale(), (lo..hi).log_scale())
            .map_err(render_error)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .y_desc(pretty_unit(&ch.curve_units))
            .label_style((FONT, 13))
            .x_labels(crate::report::ticks::decades(f0, f1) * 9)
            .x_label_formatter(&|v| frequency_label(*v))
            .y_labels(crate::report::ticks::decades(lo, hi) * 9)
            .y_label_formatter(&|v| crate::report::ticks::decade(*v))
            .draw()
            .map_err(render_error)?;
        grid_lines(
            &mut chart,
            &log_grid(f0, f1),
            &log_grid(lo, hi),
            (f0, f1),
            (lo, hi),
        )?;
        // The tolerance band: the analysis × 10^(±limit/10), drawn as its two edges.
        for (i, factor) in [width, 1.0 / width].into_iter().enumerate() {
            let edge = chart
                .draw_series(LineSeries::new(
                    analysis.iter().map(|(f, v)| (*f, v * factor)),
                    GREEN.stroke_width(1),
                ))
                .map_err(render_error)?;
            if i == 0 {
                edge.label(format!("analysis ±{band_db} dB"))
                    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], GREEN));
            }
        }
        chart
            .draw_series(LineSeries::new(test.iter().copied(), RED.stroke_width(2)))
            .map_err(render_error)?
            .label("test")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED.stroke_width(2)));
        chart
            .draw_series(LineSeries::new(
                analysis.iter().copied(),
                BLUE.stroke_width(2),
            ))
            .map_err(render_error)?
            .label("analysis (measured input)")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLUE.stroke_width(2)));
        let fe: Vec<(f64, f64)> = k
            .frequencies
            .iter()
            .zip(&k.fe)
            .filter(|(_, v)| positive(**v))
            .map(|(f, v)| (*f, *v))
            .collect();
        if !fe.is_empty() {
            // Dashed over the analysis, so the two stay apart where they agree.
            chart
                .draw_series(DashedLineSeries::new(fe, 7, 5, MAGENTA.stroke_width(2)))
                .map_err(render_error)?
                .label("FE (measured input, dashed)")
                .legend(|(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new([(0, 0), (9, 0)], MAGENTA.stroke_width(2))
                        + PathElement::new([(15, 0), (24, 0)], MAGENTA.stroke_width(2))
                });
        }
        if ch.kind == Kind::Psd {
            let floor = ch.noise_floor;
            if floor > lo {
                chart
                    .draw_series(LineSeries::new([(f0, floor), (f1, floor)], BLACK.mix(0.6)))
                    .map_err(render_error)?
                    .label("test noise floor")
                    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK.mix(0.6)));
            }
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerLeft)
            .label_font((FONT, 14))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(render_error)?;

        let db: Vec<(f64, f64, bool)> = k
            .frequencies
            .iter()
            .zip(k.test.iter().zip(&k.analysis))
            .zip(&k.in_range)
            .filter(|(_, inside)| **inside)
            .map(|((f, (t, a)), _)| (*f, 10.0 * (a / t).log10(), true))
            .filter(|p| p.1.is_finite())
            .collect();
        let span = db.iter().map(|d| d.1.abs()).fold(band_db, f64::max) * 1.2;
        difference_panel(
            &bottom,
            Abscissa::Frequency(f0, f1),
            &Dots::compared_and_below(&db, &[]),
            &Difference {
                label: "analysis − test [dB]",
                legend: COMPARED_AND_BELOW,
                unit: "dB",
                span,
                limit: band_db,
            },
        )?;
        Ok(())
    })
}
