//! The optimisation report's PNGs: kinetic-energy matrices, frequencies before and after, the
//! convergence history and the Pareto set, drawn through `plots.rs` on the embedded font.

use super::plots::{FONT, Plot, heat_map, png, render_error};
use crate::error::Result;
use crate::solve::Modes;
use crate::solve::modal::DOF_NAMES;
use plotters::prelude::*;

/// Kinetic-energy fractions KE_jr as a heat map: DOF j down, mode r across, white to red.
pub fn kinetic_energy(file_name: &str, caption: &str, modes: &Modes) -> Result<Plot> {
    let values: Vec<Vec<f64>> = (0..6)
        .map(|j| {
            modes
                .modes
                .iter()
                // Round-off below the printed digits shows as 0, not -0.0000.
                .map(|m| m.kinetic_energy_fraction[j])
                .map(|v| if v.abs() < 5e-5 { 0.0 } else { v })
                .collect()
        })
        .collect();
    let rows: Vec<String> = DOF_NAMES.iter().map(|d| d.to_string()).collect();
    let columns: Vec<String> = modes
        .modes
        .iter()
        .enumerate()
        .map(|(r, m)| format!("mode {} ({:.2} Hz)", r + 1, m.frequency_hz))
        .collect();
    Ok(Plot {
        file_name: file_name.into(),
        title: caption.into(),
        png: heat_map(caption, &values, &rows, &columns, red)?,
    })
}

fn red(t: f64) -> RGBColor {
    RGBColor(
        (255.0 * (1.0 - 0.15 * t)) as u8,
        (255.0 * (1.0 - 0.75 * t)) as u8,
        (255.0 * (1.0 - 0.85 * t)) as u8,
    )
}

/// Natural frequencies before and after, mode by mode.
pub fn frequencies(before: &[f64; 6], after: &[f64; 6]) -> Result<Plot> {
    let top = before.iter().chain(after).copied().fold(1.0, f64::max) * 1.15;
    let png = png(|root| {
        let mut chart = ChartBuilder::on(root)
            .caption("Natural frequencies before and after", (FONT, 20))
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.5f64..6.5, 0.0..top)
            .map_err(render_error)?;
        chart
            .configure_mesh()
            .x_desc("mode")
            .y_desc("frequency, Hz")
            .x_labels(6)
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_label_formatter(&|y| format!("{y:.0}"))
            .disable_x_mesh()
            .max_light_lines(1)
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 15))
            .draw()
            .map_err(render_error)?;
        for (values, colour, name, dx) in [
            (before, RGBColor(150, 150, 150), "before", -0.18),
            (after, RGBColor(200, 60, 30), "after", 0.18),
        ] {
            chart
                .draw_series(values.iter().enumerate().map(|(i, &f)| {
                    let x = i as f64 + 1.0 + dx;
                    Rectangle::new([(x - 0.16, 0.0), (x + 0.16, f)], colour.filled())
                }))
                .map_err(render_error)?
                .label(name)
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 12, y + 5)], colour.filled())
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font((FONT, 14))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(render_error)?;
        Ok(())
    })?;
    Ok(Plot {
        file_name: "frequencies.png".into(),
        title: "Natural frequencies before and after".into(),
        png,
    })
}

/// Cost of every evaluation (grey: infeasible) and the best feasible cost so far.
pub fn convergence(costs: &[(f64, bool)]) -> Result<Plot> {
    let mut best = f64::INFINITY;
    let running: Vec<(f64, f64)> = costs
        .iter()
        .enumerate()
        .filter_map(|(i, &(c, feasible))| {
            if feasible && c < best {
                best = c;
            }
            best.is_finite().then_some((i as f64 + 1.0, best))
        })
        .collect();
    let finite: Vec<f64> = costs
        .iter()
        .map(|c| c.0)
        .filter(|c| c.is_finite())
        .collect();
    let (mut lo, mut hi) = finite
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &c| {
            (a.min(c), b.max(c))
        });
    if !lo.is_finite() {
        (lo, hi) = (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-12);
    let png = png(|root| {
        let mut chart = ChartBuilder::on(root)
            .caption(
                "Convergence: cost of each evaluation and the best feasible so far",
                (FONT, 20),
            )
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..costs.len().max(1) as f64 + 1.0, (lo - pad)..(hi + pad))
            .map_err(render_error)?;
        chart
            .configure_mesh()
            .x_desc("evaluation")
            .y_desc("cost (weighted objectives)")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .max_light_lines(1)
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 15))
            .draw()
            .map_err(render_error)?;
        let (feasible, infeasible) = (RGBColor(90, 130, 200), RGBColor(190, 190, 190));
        for (is_feasible, colour, label) in [
            (
                false,
                infeasible,
                "evaluation, infeasible (a constraint not met)",
            ),
            (true, feasible, "evaluation, feasible"),
        ] {
            chart
                .draw_series(
                    costs
                        .iter()
                        .enumerate()
                        .filter(|(_, c)| c.0.is_finite() && c.1 == is_feasible)
                        .map(|(i, &(c, _))| Circle::new((i as f64 + 1.0, c), 2, colour.filled())),
                )
                .map_err(render_error)?
                .label(label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 3, colour.filled()));
        }
        let best = RGBColor(200, 60, 30);
        chart
            .draw_series(LineSeries::new(
                running.iter().copied(),
                best.stroke_width(2),
            ))
            .map_err(render_error)?
            .label("best feasible so far")
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], best.stroke_width(2)));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .label_font((FONT, 14))
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()
            .map_err(render_error)?;
        Ok(())
    })?;
    Ok(Plot {
        file_name: "convergence.png".into(),
        title: "Convergence".into(),
        png,
    })
}

/// Feasible evaluations in the plane of the first two objectives, the non-dominated set on top.
pub fn pareto(labels: [&str; 2], all: &[(f64, f64)], front: &[(f64, f64)]) -> Result<Plot> {
    let range = |k: usize| {
        let (lo, hi) = all
            .iter()
            .map(|p| if k == 0 { p.0 } else { p.1 })
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        if lo.is_finite() {
            let pad = ((hi - lo) * 0.05).max(1e-9 * lo.abs().max(1.0));
            (lo - pad)..(hi + pad)
        } else {
            0.0..1.0
        }
    };
    let png = png(|root| {
        let mut chart = ChartBuilder::on(root)
            .caption("Pareto set of the first two objectives", (FONT, 20))
            .margin(16)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(range(0), range(1))
            .map_err(render_error)?;
        chart
            .configure_mesh()
            .x_desc(labels[0])
            .y_desc(labels[1])
            .max_light_lines(1)
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 15))
            .draw()
            .map_err(render_error)?;
        chart
            .draw_series(
                all.iter()
                    .map(|&p| Circle::new(p, 2, RGBColor(180, 180, 180).filled())),
            )
            .map_err(render_error)?;
        chart
            .draw_series(LineSeries::new(
                front.iter().copied(),
                RGBColor(200, 60, 30).stroke_width(2),
            ))
            .map_err(render_error)?;
        chart
            .draw_series(
                front
                    .iter()
                    .map(|&p| Circle::new(p, 4, RGBColor(200, 60, 30).filled())),
            )
            .map_err(render_error)?;
        Ok(())
    })?;
    Ok(Plot {
        file_name: "pareto.png".into(),
        title: "Pareto set".into(),
        png,
    })
}
