//! Shock pulses against a transient FE run: per pulse and FE file, the base input's history and
//! the CG's largest response, native solid and FE dashed, with the difference against the
//! `shock_history_pct` band below; and their maximax SRS, log-log, with the dB difference
//! against the `shock_srs_db` band.

use super::*;
use crate::compare::{BASE_INPUT, ShockDelta, SrsDelta, Tolerances};
use crate::report::number::pretty_unit;

/// The base input's native curve and the FE's; the CG's take [`NATIVE_AND_FE`].
const INPUT: (RGBColor, RGBColor) = (RGBColor(120, 50, 170), RGBColor(220, 60, 140));

/// The deltas of one pulse against one FE file, in the comparison's order.
pub(crate) struct ShockRun<'a> {
    pub shock: &'a str,
    pub fe_file: &'a str,
    pub deltas: Vec<&'a ShockDelta>,
    pub srs: Vec<&'a SrsDelta>,
}

impl<'a> ShockRun<'a> {
    /// The base input's history.
    pub(crate) fn input(&self) -> Option<&'a ShockDelta> {
        self.deltas.iter().copied().find(|d| d.point == BASE_INPUT)
    }

    /// The CG's largest absolute translational acceleration: the response the pulse drives most,
    /// in the input's unit.
    pub(crate) fn cg_largest(&self) -> Option<&'a ShockDelta> {
        self.deltas
            .iter()
            .copied()
            .filter(|d| d.point == "cg" && d.quantity == "acceleration")
            .filter(|d| d.component.starts_with('T'))
            .max_by(|a, b| a.native_peak.total_cmp(&b.native_peak))
    }

    /// The SRS delta of a history's point and component.
    fn srs_of(&self, d: &ShockDelta) -> Option<&'a SrsDelta> {
        self.srs
            .iter()
            .copied()
            .find(|s| s.point == d.point && s.component == d.component)
    }

    /// The stem of this run's plot files.
    fn stem(&self) -> String {
        let file = file_label(self.fe_file);
        slug(&[self.shock, file.rsplit_once('.').map_or(&file, |(s, _)| s)])
    }

    pub(crate) fn time_file_name(&self) -> String {
        format!("shock_time_{}.png", self.stem())
    }

    pub(crate) fn srs_file_name(&self) -> String {
        format!("shock_srs_{}.png", self.stem())
    }
}

/// The comparison's shock deltas grouped by pulse and FE file, in their first order.
pub(crate) fn shock_runs(c: &Comparison) -> Vec<ShockRun<'_>> {
    grouped(&c.shock, |d| (d.shock.as_str(), d.fe_file.as_str()))
        .into_iter()
        .map(|((shock, fe_file), deltas)| ShockRun {
            shock,
            fe_file,
            deltas,
            srs: c
                .shock_srs
                .iter()
                .filter(|s| s.shock == shock && s.fe_file == fe_file)
                .collect(),
        })
        .collect()
}

/// `items` grouped by `key`, the groups in the order their keys first appear.
pub(crate) fn grouped<'a, T, K: PartialEq>(
    items: &'a [T],
    key: impl Fn(&'a T) -> K,
) -> Vec<(K, Vec<&'a T>)> {
    let mut groups: Vec<(K, Vec<&'a T>)> = Vec::new();
    for item in items {
        let k = key(item);
        match groups.iter_mut().find(|g| g.0 == k) {
            Some(g) => g.1.push(item),
            None => groups.push((k, vec![item])),
        }
    }
    groups
}

/// Per run with a base input and a CG response: the time-history and the SRS figure.
pub(super) fn shock_plots(c: &Comparison) -> Result<Vec<Plot>> {
    let mut out = Vec::new();
    for run in shock_runs(c) {
        let (Some(input), Some(cg)) = (run.input(), run.cg_largest()) else {
            continue;
        };
        let file = file_label(run.fe_file);
        let what = format!("the CG's absolute acceleration {}", cg.component);
        out.push(Plot {
            file_name: run.time_file_name(),
            title: format!(
                "Shock {}, {file}: the base input and the CG's largest response, {what}, native and FE, with the difference against the history tolerance",
                run.shock
            ),
            png: history_overlay(&run, input, cg, &c.tolerances)?,
        });
        if let (Some(input_srs), Some(cg_srs)) = (run.srs_of(input), run.srs_of(cg)) {
            out.push(Plot {
                file_name: run.srs_file_name(),
                title: format!(
                    "Shock {}, {file}: maximax SRS of the base input and of {what}, native and FE, with the difference against the SRS tolerance",
                    run.shock
                ),
                png: srs_overlay(&run, (input_srs, cg_srs), &input.unit, &c.tolerances)?,
            });
        }
    }
    Ok(out)
}

/// The legend of a difference panel of the input and the CG.
fn dots_legend(cg: &str) -> String {
    format!("purple base input, blue cg {cg} over it")
}

/// The base input and the CG's response against time, and below each one's FE − native in %
/// of its native peak.
fn history_overlay(
    run: &ShockRun,
    input: &ShockDelta,
    cg: &ShockDelta,
    tolerances: &Tolerances,
) -> Result<Vec<u8>> {
    let histories = [input, cg];
    let values = histories
        .iter()
        .flat_map(|d| d.history.iter().flat_map(|h| [h[1], h[2]]));
    let (lo, hi) = values.fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let pad = 0.08 * (hi - lo).max(f64::MIN_POSITIVE);
    let times = histories
        .iter()
        .flat_map(|d| d.history.iter().map(|h| h[0]));
    let end = times.fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    // (time, 100·(FE − native)/native peak) of each history.
    let differences: Vec<Vec<(f64, f64)>> = histories
        .iter()
        .map(|d| {
            d.history
                .iter()
                .map(|h| (h[0], 100.0 * (h[2] - h[1]) / d.native_peak))
                .collect()
        })
        .collect();
    let span = panel_span(&differences, histories.iter().map(|d| d.history_floor_pct));
    png(|root| {
        let (top, bottom) = root.split_vertically(HEIGHT * 3 / 5);
        let mut chart = ChartBuilder::on(&top)
            .caption(
                format!(
                    "{}: base input and cg {} acceleration — {}",
                    run.shock,
                    cg.component,
                    file_label(run.fe_file)
                ),
                (FONT, 20),
            )
            .margin(12)
            .x_label_area_size(30)
            .y_label_area_size(90)
            .build_cartesian_2d(0.0..end, (lo - pad)..(hi + pad))
            .map_err(render_error)?;
        chart
            .configure_mesh()
            .light_line_style(BLACK.mix(0.05))
            .bold_line_style(BLACK.mix(0.2))
            .y_desc(format!("acceleration [{}]", pretty_unit(&input.unit)))
            .label_style((FONT, 13))
            .x_label_formatter(&|v| ticks::linear(*v, end))
            .y_label_formatter(&|v| ticks::linear(*v, hi - lo))
            .draw()
            .map_err(render_error)?;
        for (d, name, colours) in [
            (input, "base input".to_string(), INPUT),
            (cg, format!("cg {}", cg.component), NATIVE_AND_FE),
        ] {
            native_and_fe(
                &mut chart,
                &format!("{name}: "),
                d.history.iter().map(|h| (h[0], h[1])),
                d.history.iter().map(|h| (h[0], h[2])),
                colours,
            )?;
        }
        // The histories decay after the pulse: the upper right stays empty.
        legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        difference_panel(
            &bottom,
            Abscissa::Time(0.0, end),
            &dots(differences),
            &Difference {
                label: "FE − native [% of peak]",
                legend: &dots_legend(&cg.component),
                unit: "%",
                span,
                limit: tolerances.shock_history_pct,
            },
        )
    })
}

/// The maximax SRS of the input and of the CG's response, log-log, and below each one's
/// 20·log10(FE/native).
fn srs_overlay(
    run: &ShockRun,
    (input, cg): (&SrsDelta, &SrsDelta),
    unit: &str,
    tolerances: &Tolerances,
) -> Result<Vec<u8>> {
    let curves = [input, cg];
    let points = curves.iter().flat_map(|s| s.curve.iter());
    let (f0, f1, lo, hi) = points.fold(
        (f64::INFINITY, 0.0f64, f64::INFINITY, 0.0f64),
        |(f0, f1, lo, hi), p| {
            (
                f0.min(p[0]),
                f1.max(p[0]),
                lo.min(p[1].min(p[2])),
                hi.max(p[1].max(p[2])),
            )
        },
    );
    let (lo, hi) = if lo > 0.0 && hi > lo {
        (lo / 2.0, hi * 2.0)
    } else {
        (1e-12, 1.0)
    };
    let f1 = f1.max(f0 * 1.0001);
    let differences: Vec<Vec<(f64, f64)>> = curves
        .iter()
        .map(|s| {
            s.curve
                .iter()
                .map(|p| (p[0], 20.0 * (p[2] / p[1]).log10()))
                .collect()
        })
        .collect();
    let span = panel_span(&differences, curves.iter().map(|s| s.floor_db));
    png(|root| {
        let (top, bottom) = root.split_vertically(HEIGHT * 3 / 5);
        let mut chart = log_log_chart(
            &top,
            &format!(
                "{}: maximax SRS of the base input and cg {} — {}",
                run.shock,
                cg.component,
                file_label(run.fe_file)
            ),
            (f0, f1),
            (lo, hi),
            &format!("maximax SRS [{}]", pretty_unit(unit)),
        )?;
        for (s, name, colours) in [
            (input, "base input".to_string(), INPUT),
            (cg, format!("cg {}", cg.component), NATIVE_AND_FE),
        ] {
            let log = |i: usize| s.curve.iter().map(move |p| (p[0], p[i].log10()));
            native_and_fe(&mut chart, &format!("{name}: "), log(1), log(2), colours)?;
        }
        // The SRS rise from the low end: the lower right stays empty.
        legend(&mut chart, SeriesLabelPosition::LowerRight)?;
        difference_panel(
            &bottom,
            Abscissa::Frequency(f0, f1),
            &dots(differences),
            &Difference {
                label: "FE − native [dB]",
                legend: &dots_legend(&cg.component),
                unit: "dB",
                span,
                limit: tolerances.shock_srs_db,
            },
        )
    })
}

/// The input's differences (purple, larger) and the CG's (blue) over them: the input departs
/// only near the pulse's corners, and would hide the CG's along zero otherwise.
fn dots(differences: Vec<Vec<(f64, f64)>>) -> Vec<Dots> {
    differences
        .into_iter()
        .zip([(INPUT.0, 3), (NATIVE_AND_FE.0, 2)])
        .map(|(points, (colour, radius))| Dots {
            points,
            radius,
            style: colour.filled(),
        })
        .collect()
}

/// The legend at `position`: where the curves leave room.
fn legend<'a, 'b: 'a, X, Y>(
    chart: &mut ChartContext<'a, BitMapBackend<'b>, Cartesian2d<X, Y>>,
    position: SeriesLabelPosition,
) -> Result<()>
where
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>,
{
    chart
        .configure_series_labels()
        .position(position)
        .label_font((FONT, 13))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .map_err(render_error)
}

/// The difference panel's half-height: the largest difference or floor, with a fifth more room.
fn panel_span(differences: &[Vec<(f64, f64)>], floors: impl Iterator<Item = f64>) -> f64 {
    differences
        .iter()
        .flatten()
        .map(|p| p.1.abs())
        .chain(floors)
        .fold(0.0, f64::max)
        .max(1e-9)
        * 1.2
}
