//! The units a report shows a response in: the user's. An acceleration is in g (its PSD in
//! g²/Hz) when the excitation's ASD was given in g²/Hz, as the correlation report and the GUI
//! show it; anything else in the model's own units.

use crate::model::{AsdUnit, Model};
use crate::solve::NamedResult;
use crate::solve::random::{Quantity, outputs};

/// How a response is shown: multiply the model-unit value by `scale` to get it in `unit`.
pub struct Shown {
    pub scale: f64,
    /// ASCII (`g`, `mm/s^2`), as the JSON writes units.
    pub unit: String,
    /// 1 g in the model's acceleration unit, when `unit` is g: said beside the figures.
    pub gravity: Option<String>,
}

impl Shown {
    /// In `unit` as the model gives it, unconverted.
    pub fn plain(unit: &str) -> Shown {
        Shown {
            scale: 1.0,
            unit: unit.into(),
            gravity: None,
        }
    }
}

/// The amplitude (RMS) of `quantity` under `excitation`, whose model units are `model_unit`.
pub fn amplitude(model: &Model, excitation: &str, quantity: Quantity, model_unit: &str) -> Shown {
    if in_g(model, excitation, quantity, model_unit) {
        Shown {
            scale: 1.0 / model.units.gravity,
            unit: "g".into(),
            gravity: Some(format!(
                "1 g = {} {}",
                super::number::figures(model.units.gravity, 6),
                super::number::pretty_unit(&model.units.acceleration_symbol())
            )),
        }
    } else {
        Shown::plain(model_unit)
    }
}

/// The PSD of `quantity` under `excitation`, whose model units are `model_unit`, written
/// `(amplitude unit)^2/Hz` as the comparison writes them.
pub fn psd(model: &Model, excitation: &str, quantity: Quantity, model_unit: &str) -> Shown {
    let amplitude_unit = model_unit
        .strip_prefix('(')
        .and_then(|u| u.strip_suffix(")^2/Hz"))
        .unwrap_or(model_unit);
    let a = amplitude(model, excitation, quantity, amplitude_unit);
    if a.unit == "g" {
        Shown {
            scale: a.scale * a.scale,
            unit: "g^2/Hz".into(),
            gravity: a.gravity,
        }
    } else {
        Shown::plain(model_unit)
    }
}

/// In g: a linear acceleration (its unit the model's length per time², not rad/s²: g measures
/// linear ones only) under an excitation whose ASD was given in g²/Hz.
fn in_g(model: &Model, excitation: &str, quantity: Quantity, amplitude_unit: &str) -> bool {
    quantity == Quantity::Acceleration
        && amplitude_unit == model.units.acceleration_symbol()
        && model
            .excitations
            .iter()
            .any(|e| e.name == excitation && e.asd.unit == AsdUnit::GSquaredPerHz)
}

/// How a named result is shown: a frequency in Hz, a deflection in the model's length, an RMS
/// as [`amplitude`] shows it.
pub fn named(model: &Model, result: &NamedResult) -> Shown {
    match *result {
        NamedResult::Frequency { .. } => Shown::plain("Hz"),
        NamedResult::Deflection { .. } => Shown::plain(model.units.length_symbol()),
        NamedResult::Rms { excitation, output } => match outputs(model).get(output) {
            Some(o) => amplitude(
                model,
                &model.excitations[excitation].name,
                o.quantity,
                &o.units,
            ),
            None => Shown::plain(""),
        },
    }
}
