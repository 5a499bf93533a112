//! PNG evidence drawn with plotters on an embedded font (DejaVu Sans), so that the same inputs
//! give the same pixels on any machine: no system font is ever looked up.

use super::ticks;
pub(crate) use super::ticks::log_grid;
use crate::compare::psd::range_floor;
use crate::compare::{Comparison, ModeComparison, PsdDelta, file_label};
use crate::error::{Error, Result};
use crate::model::{Model, ShapeKind};
use crate::solve::{Modes, rigid_transfer};
use nalgebra::{Vector3, Vector6};
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::sync::Once;

mod comparison;
mod psd;
mod shapes;
mod shock;

use comparison::*;
pub(crate) use comparison::{blue, heat_map};
use psd::*;
pub(crate) use psd::{
    Abscissa, COMPARED_AND_BELOW, Difference, Dots, difference_panel, frequency_label,
};
use shapes::*;
pub(crate) use shock::{ShockRun, grouped, shock_runs};

pub const FONT: &str = "sans-serif";
pub(crate) const WIDTH: u32 = 960;
pub(crate) const HEIGHT: u32 = 640;

/// One rendered plot: its file name and PNG bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    pub file_name: String,
    pub title: String,
    pub png: Vec<u8>,
}

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The embedded font is valid by construction; a failure would only lose the labels.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
    });
}

pub(crate) fn render_error<E: std::fmt::Debug>(e: E) -> Error {
    Error::Render(format!("{e:?}"))
}

/// Draws on the reports' standard 960 × 640 RGB buffer with `draw` and encodes it as PNG (the
/// comparison, optimisation and correlation plots share it).
pub(crate) fn png(
    draw: impl FnOnce(&DrawingArea<BitMapBackend, plotters::coord::Shift>) -> Result<()>,
) -> Result<Vec<u8>> {
    png_sized(WIDTH, HEIGHT, draw)
}

/// Draws on a `width` × `height` RGB buffer with `draw`, the embedded font registered, and
/// encodes it as PNG: every report's plots go through here.
pub(crate) fn png_sized(
    width: u32,
    height: u32,
    draw: impl FnOnce(&DrawingArea<BitMapBackend, plotters::coord::Shift>) -> Result<()>,
) -> Result<Vec<u8>> {
    register_font();
    let mut buffer = vec![0u8; (width * height * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(render_error)?;
        draw(&root)?;
        root.present().map_err(render_error)?;
    }
    let mut out = Vec::new();
    image::ImageEncoder::write_image(
        image::codecs::png::PngEncoder::new(&mut out),
        &buffer,
        width,
        height,
        image::ExtendedColorType::Rgb8,
    )
    .map_err(render_error)?;
    Ok(out)
}

/// Grid lines in data coordinates over `x` × `y`: `verticals` and `horizontals` as
/// [`ticks::log_grid`] gives them (true a major line, false a minor one).
pub(crate) fn grid_lines<'a, 'b, X, Y>(
    chart: &mut ChartContext<'a, BitMapBackend<'b>, Cartesian2d<X, Y>>,
    verticals: &[(f64, bool)],
    horizontals: &[(f64, bool)],
    x: (f64, f64),
    y: (f64, f64),
) -> Result<()>
where
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>,
{
    let style = |major: bool| {
        if major {
            BLACK.mix(0.35).stroke_width(1)
        } else {
            BLACK.mix(0.09).stroke_width(1)
        }
    };
    for &(v, major) in verticals {
        chart
            .draw_series(LineSeries::new([(v, y.0), (v, y.1)], style(major)))
            .map_err(render_error)?;
    }
    for &(v, major) in horizontals {
        chart
            .draw_series(LineSeries::new([(x.0, v), (x.1, v)], style(major)))
            .map_err(render_error)?;
    }
    Ok(())
}

/// All plots of a comparison, in a fixed order.
pub fn plots(model: &Model, native: &Modes, c: &Comparison) -> Result<Vec<Plot>> {
    // A static-only comparison judges no mode: its report shows no mode shapes.
    let dynamic = !(c.mode_sets.is_empty() && c.rms.is_empty() && c.psd.is_empty());
    let mut out = Vec::new();
    if dynamic {
        out.push(Plot {
            file_name: "mode_shapes.png".into(),
            title: "The box on its isolators and the native mode shapes".into(),
            png: mode_shapes(model, native)?,
        });
    }
    for set in &c.mode_sets {
        let file = file_label(&set.fe_file);
        let stem = slug(&[file.rsplit_once('.').map_or(file.as_str(), |(s, _)| s)]);
        out.push(Plot {
            file_name: format!("frequencies_{stem}.png"),
            title: format!("Natural frequencies, native and {file}, with the difference"),
            png: frequencies(c, set)?,
        });
        if set.pairs.iter().any(|p| p.mac.is_some()) {
            let columns: Vec<String> = set
                .fe_modes_in_matrix
                .iter()
                .map(|m| format!("FE {m}"))
                .collect();
            out.push(Plot {
                file_name: format!("mac_{stem}.png"),
                title: format!("MAC matrix over the CG's six DOF: native and {file}"),
                png: heat_map(
                    &format!("MAC: native (rows) vs {file} (columns)"),
                    &set.mac_matrix,
                    &native_rows(&set.mac_matrix),
                    &columns,
                    blue,
                )?,
            });
        }
        if let Some(x) = &set.cross_orthogonality {
            let abs: Vec<Vec<f64>> = x
                .iter()
                .map(|r| r.iter().map(|v| v.abs()).collect())
                .collect();
            let columns: Vec<String> = set
                .pairs
                .iter()
                .map(|p| format!("FE {}", p.fe_mode))
                .collect();
            out.push(Plot {
                file_name: format!("cross_orthogonality_{stem}.png"),
                title: format!(
                    "Cross-orthogonality |Φ_nativeᵀ M Φ_FE| of the paired modes: {file}"
                ),
                png: heat_map(
                    &format!("|cross-orthogonality|: native (rows) vs {file} (columns)"),
                    &abs,
                    &native_rows(&abs),
                    &columns,
                    blue,
                )?,
            });
        }
    }
    // A round-off curve has no shape to show; its RMS judges it.
    for p in c.psd.iter().filter(|p| !p.round_off) {
        out.push(Plot {
            file_name: psd_file_name(p),
            title: format!(
                "PSD of {} {} {} under {}",
                p.point,
                p.quantity.name(),
                p.component,
                p.excitation
            ),
            png: psd(model, p, c.tolerances.psd_db)?,
        });
    }
    out.extend(shock::shock_plots(c)?);
    Ok(out)
}

/// The PNG of one PSD comparison.
pub fn psd_file_name(p: &PsdDelta) -> String {
    format!(
        "psd_{}.png",
        slug(&[&p.excitation, &p.point, p.quantity.name(), &p.component])
    )
}

/// A file-name-safe join of the parts.
fn slug(parts: &[&str]) -> String {
    parts
        .iter()
        .map(|p| {
            p.chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '-' {
                        c
                    } else {
                        '_'
                    }
                })
                .collect::<String>()
        })
        .collect::<Vec<_>>()
        .join("_")
}
