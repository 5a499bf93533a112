//! The FE third column: a solver's random-response PSD of the model's own excitation turned
//! back into its transfer function |H|² = S_FE / S_spec, then driven by the measured input on the
//! test's lines — the FE model under the test's real input, beside the native analysis.

use crate::compare::{FeFile, component_of, quantity_of};
use crate::model::{Excitation, Model};
use crate::nastran::deck::response_grid;
use crate::solve::Quantity;
use serde::Serialize;

/// The FE figures of one channel.
#[derive(Debug, Clone, Serialize)]
pub struct FeColumn {
    pub file: String,
    pub grid: u32,
    pub peak_hz: f64,
    /// Peak transmissibility.
    pub q: f64,
    pub grms: Option<f64>,
    pub frac: f64,
}

/// |H|² of the output at each of `lines` from the first FE file that prints its PSD: linear in
/// ln|H|² between the FE frequencies, NaN outside them. Returns the file and grid it came from.
pub fn fe_gain<'a>(
    model: &Model,
    files: &'a [FeFile],
    excitation: &Excitation,
    point: &str,
    quantity: Quantity,
    component: &str,
    lines: &[f64],
) -> Option<(&'a FeFile, u32, Vec<f64>)> {
    let grid = response_grid(model, point)?;
    for file in files {
        let Some(curve) = file.results.curves.iter().find(|c| {
            c.kind == "PSDF"
                && i64::from(c.grid) == grid
                && quantity_of(&c.quantity) == Some(quantity)
                && component_of(c.component).as_deref() == Some(component)
        }) else {
            continue;
        };
        let gain: Vec<(f64, f64)> = curve
            .points
            .iter()
            .filter_map(|[f, s]| {
                let spec = excitation.asd.level_model_units(f)?;
                (s > 0.0 && spec > 0.0).then(|| (f, (s / spec).ln()))
            })
            .collect();
        if gain.len() < 2 {
            continue;
        }
        let at = |f: f64| -> f64 {
            let i = gain.partition_point(|g| g.0 <= f);
            if i == 0 || i == gain.len() && f > gain[gain.len() - 1].0 {
                return f64::NAN;
            }
            let i = i.min(gain.len() - 1);
            let ((f0, l0), (f1, l1)) = (gain[i - 1], gain[i]);
            (l0 + (l1 - l0) * (f - f0) / (f1 - f0)).exp()
        };
        return Some((file, curve.grid, lines.iter().map(|f| at(*f)).collect()));
    }
    None
}
