//! A measured curve's units label ("g²/Hz", "m/s^2", "(mm/s^2)^2/Hz", "g/g") turned into a factor
//! to the model's units. The label is what real files get right (SPEC §14); the unit exponents
//! of records 8–11 are often zero.

use crate::model::Units;
use crate::solve::Quantity;

/// What a label measures and the factor from the label's amplitude unit to the model's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    /// None for a ratio (transmissibility g/g, dimensionless).
    pub quantity: Option<Quantity>,
    /// units²/Hz rather than units.
    pub spectral_density: bool,
    /// Multiplies an amplitude (a PSD takes its square).
    pub amplitude_factor: f64,
}

impl Scale {
    /// The factor for the curve's values: the amplitude factor, squared for a PSD.
    pub fn value_factor(&self) -> f64 {
        if self.spectral_density {
            self.amplitude_factor * self.amplitude_factor
        } else {
            self.amplitude_factor
        }
    }
}

/// The label's amplitude unit, lower case without spaces, and whether it is per Hz (squared).
fn amplitude_of(label: &str) -> Option<(String, bool)> {
    let l: String = label
        .replace('²', "^2")
        .replace("**", "^")
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect::<String>()
        .to_ascii_lowercase();
    let (amplitude, spectral_density) = match l.strip_suffix("/hz") {
        Some(a) => (squared_base(a)?, true),
        None => (l.as_str(), false),
    };
    let amplitude = amplitude.trim_start_matches('(').trim_end_matches(')');
    Some((amplitude.to_string(), spectral_density))
}

/// A ratio: "g/g", "(m/s^2)/(m/s^2)", "none", "" — a transmissibility's units.
fn is_ratio_amplitude(amplitude: &str) -> bool {
    matches!(amplitude, "" | "none" | "-" | "1" | "ratio")
        || amplitude
            .split_once('/')
            .is_some_and(|(num, den)| num.trim_end_matches(')') == den.trim_start_matches('('))
}

/// True when `label` names a ratio (a transmissibility), per Hz or not.
pub fn is_ratio(label: &str) -> bool {
    amplitude_of(label).is_some_and(|(a, _)| is_ratio_amplitude(&a))
}

/// Reads `label` against the model's `units`; None when it names no unit this harness knows.
pub fn scale(label: &str, units: &Units) -> Option<Scale> {
    let (amplitude, spectral_density) = amplitude_of(label)?;
    let amplitude = amplitude.as_str();
    if is_ratio_amplitude(amplitude) {
        return Some(Scale {
            quantity: None,
            spectral_density,
            amplitude_factor: 1.0,
        });
    }
    if units.time != "s" {
        return None;
    }
    let model_metres = units.length.metres();
    let (quantity, si) = match amplitude {
        // The model's own g, the one its g²/Hz tables are converted with.
        "g" => (Quantity::Acceleration, units.gravity * model_metres),
        "n" => (Quantity::Force, 1.0),
        "lbf" => (Quantity::Force, POUND_FORCE_N),
        _ => {
            let (length, per) = match amplitude.split_once('/') {
                Some((l, t)) => (l, t),
                None => (amplitude, ""),
            };
            let metres = match length {
                "m" => 1.0,
                "cm" => 0.01,
                "mm" => 1e-3,
                "um" | "µm" | "micron" => 1e-6,
                "in" => 0.0254,
                "ft" => 0.3048,
                _ => return None,
            };
            let quantity = match per {
                "" => Quantity::Displacement,
                "s" => Quantity::Velocity,
                "s^2" | "s2" => Quantity::Acceleration,
                _ => return None,
            };
            (quantity, metres)
        }
    };
    let to_model = match quantity {
        // Force in the model's unit: N for mm–Mg–s and m–kg–s, lbf for in–lbf·s²/in–s.
        Quantity::Force => match units.force_symbol().as_str() {
            "N" => si,
            "lbf" => si / POUND_FORCE_N,
            _ => return None,
        },
        _ => si / model_metres,
    };
    Some(Scale {
        quantity: Some(quantity),
        spectral_density,
        amplitude_factor: to_model,
    })
}

/// 1 lbf in N (exact by definition: 0.45359237 kg × 9.80665 m/s²).
const POUND_FORCE_N: f64 = 4.448_221_615_260_5;

/// "g^2" → "g", "(m/s^2)^2" → "m/s^2", "g2" → "g".
fn squared_base(s: &str) -> Option<&str> {
    let base = s.strip_suffix("^2").or_else(|| s.strip_suffix('2'))?;
    Some(
        base.strip_prefix('(')
            .and_then(|b| b.strip_suffix(')'))
            .unwrap_or(base),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Length, Mass};

    fn mm() -> Units {
        Units {
            length: Length::Millimetre,
            mass: Mass::Tonne,
            time: "s".into(),
            gravity: 9806.65,
        }
    }

    #[test]
    fn labels_to_model_units() {
        let u = mm();
        let g2 = scale("g²/Hz", &u).unwrap();
        assert!(g2.spectral_density);
        assert_eq!(g2.quantity, Some(Quantity::Acceleration));
        assert!((g2.value_factor() - 9806.65f64.powi(2)).abs() < 1e-6);
        assert!((scale("m/s^2", &u).unwrap().amplitude_factor - 1000.0).abs() < 1e-9);
        assert!(
            (scale("(in/s^2)^2/Hz", &u).unwrap().value_factor() - 25.4f64.powi(2)).abs() < 1e-9
        );
        assert!((scale("(mm/s^2)^2/Hz", &u).unwrap().value_factor() - 1.0).abs() < 1e-15);
        assert_eq!(scale("g/g", &u).unwrap().quantity, None);
        assert_eq!(scale("Pa", &u), None);
    }
}
