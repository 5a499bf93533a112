//! PSD curves, native against FE on log-log axes, with their dB difference below.

use super::*;
use plotters::coord::types::RangedCoordf64;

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
        let mut chart = log_log_chart(
            &top,
            &format!(
                "{} {} {} — {}",
                p.point,
                p.quantity.name(),
                p.component,
                p.excitation
            ),
            (f0, f1),
            (lo, hi),
            &format!("PSD [{}]", crate::report::number::pretty_unit(&shown.unit)),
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
        native_and_fe(
            &mut chart,
            "",
            points.iter().map(|q| (q[0], q[1].log10())),
            points.iter().map(|q| (q[0], q[2].log10())),
            NATIVE_AND_FE,
        )?;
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
        let (compared, below): (Vec<_>, Vec<_>) = db.into_iter().partition(|d| d.2);
        difference_panel(
            &bottom,
            Abscissa::Frequency(f0, f1),
            &Dots::compared_and_below(&compared, &below),
            &Difference {
                label: "FE − native [dB]",
                legend: COMPARED_AND_BELOW,
                unit: "dB",
                span,
                limit: limit_db,
            },
        )
    })
}

/// The colours of a native curve (solid) and the FE's over it (dashed).
pub(crate) const NATIVE_AND_FE: (RGBColor, RGBColor) = (BLUE, RGBColor(220, 90, 0));

/// A log-frequency chart whose values are drawn as log10 on a linear axis: plotters' own log
/// axis drops the labels and lines of the lowest decades of a 16-decade span. Decade labels,
/// the log grid on both axes.
pub(crate) fn log_log_chart<'a, 'b>(
    area: &'a DrawingArea<BitMapBackend<'b>, plotters::coord::Shift>,
    caption: &str,
    (f0, f1): (f64, f64),
    (lo, hi): (f64, f64),
    y_desc: &str,
) -> Result<LogLogChart<'a, 'b>> {
    let mut chart = ChartBuilder::on(area)
        .caption(caption, (FONT, 20))
        .margin(12)
        .x_label_area_size(30)
        .y_label_area_size(90)
        .build_cartesian_2d((f0..f1).log_scale(), lo.log10()..hi.log10())
        .map_err(render_error)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .y_desc(y_desc)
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
    grid_lines(
        &mut chart,
        &ticks::log_grid(f0, f1),
        &horizontals,
        (f0, f1),
        (lo.log10(), hi.log10()),
    )?;
    Ok(chart)
}

/// The chart [`log_log_chart`] draws on.
pub(crate) type LogLogChart<'a, 'b> = ChartContext<
    'a,
    BitMapBackend<'b>,
    Cartesian2d<plotters::coord::combinators::LogCoord<f64>, RangedCoordf64>,
>;

/// A native curve, solid, and the FE's dashed over it, so the two stay apart where they agree;
/// `name` leads their legend entries.
pub(crate) fn native_and_fe<'a, 'b: 'a, X, Y>(
    chart: &mut ChartContext<'a, BitMapBackend<'b>, Cartesian2d<X, Y>>,
    name: &str,
    native: impl IntoIterator<Item = (f64, f64)>,
    fe: impl IntoIterator<Item = (f64, f64), IntoIter: Clone>,
    (native_colour, fe_colour): (RGBColor, RGBColor),
) -> Result<()>
where
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>,
{
    chart
        .draw_series(LineSeries::new(native, native_colour.stroke_width(2)))
        .map_err(render_error)?
        .label(format!("{name}native (solid)"))
        .legend(move |(x, y)| {
            PathElement::new([(x, y), (x + 24, y)], native_colour.stroke_width(2))
        });
    chart
        .draw_series(DashedLineSeries::new(fe, 7, 5, fe_colour.stroke_width(2)))
        .map_err(render_error)?
        .label(format!("{name}FE (dashed)"))
        .legend(move |(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new([(0, 0), (9, 0)], fe_colour.stroke_width(2))
                + PathElement::new([(15, 0), (24, 0)], fe_colour.stroke_width(2))
        });
    Ok(())
}

/// The x axis of a difference panel.
#[derive(Clone, Copy)]
pub(crate) enum Abscissa {
    /// From, to [Hz], on a log scale.
    Frequency(f64, f64),
    /// From, to [s].
    Time(f64, f64),
}

/// Points of a difference panel drawn alike, (x, difference).
pub(crate) struct Dots {
    pub points: Vec<(f64, f64)>,
    pub radius: u32,
    pub style: ShapeStyle,
}

/// What the PSD and correlation panels say of their two kinds of points.
pub(crate) const COMPARED_AND_BELOW: &str = "blue compared, grey below the range";

impl Dots {
    /// The points within the dynamic range (blue) over the ones below it (grey, small).
    pub(crate) fn compared_and_below(
        compared: &[(f64, f64, bool)],
        below: &[(f64, f64, bool)],
    ) -> Vec<Dots> {
        let xy = |d: &[(f64, f64, bool)]| d.iter().map(|d| (d.0, d.1)).collect();
        vec![
            Dots {
                points: xy(below),
                radius: 1,
                style: BLACK.mix(0.3).into(),
            },
            Dots {
                points: xy(compared),
                radius: 2,
                style: BLUE.filled(),
            },
        ]
    }
}

/// How a difference panel reads: its axis `label` (`FE − native [dB]`), what its points are
/// (`legend`), the difference's `unit`, the half-height of its scale and the tolerance.
pub(crate) struct Difference<'a> {
    pub label: &'a str,
    pub legend: &'a str,
    pub unit: &'a str,
    pub span: f64,
    pub limit: f64,
}

/// The difference panel under an overlay: the tolerance band ±`limit` always drawn — shaded,
/// and when it reaches past the scale, filling the panel with arrows at both edges saying how
/// far — and the points over it, each set clipped to the scale.
pub(crate) fn difference_panel(
    area: &DrawingArea<BitMapBackend, plotters::coord::Shift>,
    x: Abscissa,
    dots: &[Dots],
    d: &Difference,
) -> Result<()> {
    let Difference {
        label,
        legend,
        unit,
        span,
        limit,
    } = *d;
    let caption = if limit >= span {
        format!(
            "{label}: {legend}; tolerance ±{limit} {unit} reaches {}× past the scale",
            crate::report::number::sig(limit / span)
        )
    } else {
        format!("{label}: {legend}; tolerance ±{limit} {unit} shaded")
    };
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(caption, (FONT, 15))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(90);
    let y_label = |v: &f64| ticks::linear(*v, 2.0 * span);
    match x {
        Abscissa::Frequency(f0, f1) => {
            let mut chart = builder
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
                .y_label_formatter(&y_label)
                .draw()
                .map_err(render_error)?;
            let edge = f0 * (f1 / f0).powf(0.015);
            band_and_dots(
                &mut chart,
                (f0, f1),
                &ticks::log_grid(f0, f1),
                edge,
                dots,
                d,
            )
        }
        Abscissa::Time(t0, t1) => {
            let mut chart = builder
                .build_cartesian_2d(t0..t1, -span..span)
                .map_err(render_error)?;
            chart
                .configure_mesh()
                .light_line_style(TRANSPARENT)
                .bold_line_style(BLACK.mix(0.2))
                .x_desc("time [s]")
                .y_desc(label)
                .label_style((FONT, 13))
                .x_label_formatter(&|v| ticks::linear(*v, t1 - t0))
                .y_labels(5)
                .y_label_formatter(&y_label)
                .draw()
                .map_err(render_error)?;
            // Histories decay after the pulse: the arrows go to the right, where it is quiet.
            let edge = t0 + 0.86 * (t1 - t0);
            band_and_dots(&mut chart, (t0, t1), &[], edge, dots, d)
        }
    }
}

/// The band, the `verticals` grid, the off-scale arrows at `edge` and the dots of a
/// [`difference_panel`].
fn band_and_dots<'a, 'b, X>(
    chart: &mut ChartContext<'a, BitMapBackend<'b>, Cartesian2d<X, RangedCoordf64>>,
    (x0, x1): (f64, f64),
    verticals: &[(f64, bool)],
    edge: f64,
    dots: &[Dots],
    d: &Difference,
) -> Result<()>
where
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>,
{
    let (span, limit) = (d.span, d.limit);
    let band = limit.min(span);
    let green = RGBColor(0, 150, 70);
    chart
        .draw_series([Rectangle::new(
            [(x0, -band), (x1, band)],
            green.mix(0.12).filled(),
        )])
        .map_err(render_error)?;
    grid_lines(chart, verticals, &[], (x0, x1), (-span, span))?;
    if limit >= span {
        // Arrows at the top and bottom edges: the band goes on beyond them.
        for sign in [1.0, -1.0] {
            // Text hangs below its anchor.
            let y = if sign > 0.0 {
                span * 0.95
            } else {
                -span * 0.72
            };
            let label = format!(
                "{} ±{limit} {} off scale",
                if sign > 0.0 { "▲" } else { "▼" },
                d.unit
            );
            chart
                .draw_series([Text::new(
                    label,
                    (edge, y),
                    (FONT, 13).into_font().color(&green),
                )])
                .map_err(render_error)?;
        }
    } else {
        for sign in [-1.0, 1.0] {
            chart
                .draw_series(LineSeries::new(
                    [(x0, sign * limit), (x1, sign * limit)],
                    green.stroke_width(2),
                ))
                .map_err(render_error)?;
        }
    }
    for set in dots {
        chart
            .draw_series(
                set.points
                    .iter()
                    .map(|&(x, y)| Circle::new((x, y.clamp(-span, span)), set.radius, set.style)),
            )
            .map_err(render_error)?;
    }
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
