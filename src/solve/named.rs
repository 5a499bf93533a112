//! Scalar results of the native solution by name, as the uncertainty and optimisation sections of
//! a model name them:
//!
//! - `frequency.mode.N` — natural frequency of mode N (1-based, ascending), Hz;
//! - `rms.EXCITATION.POINT.QUANTITY.COMPONENT` — RMS of one random output, with the names
//!   `random --json` prints (`rms.jet-z.cg.acceleration.T3`, `rms.jet-z.isolator:I0.deflection.p`);
//! - `deflection.ISOLATOR.COMPONENT` — 3σ deflection across an isolator along p, q or r, the
//!   largest over the model's excitations (the sway space the isolator must allow).

use crate::model::Model;
use crate::solve::random::{Output, Quantity, outputs};

/// Where a named result is found in the native solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NamedResult {
    /// Mode number, 1-based.
    Frequency { mode: usize },
    /// Index into `model.excitations` and into [`outputs`]`(model)`.
    Rms { excitation: usize, output: usize },
    /// Index into `model.isolators` and the axis 0, 1, 2 = p, q, r.
    Deflection { isolator: usize, axis: usize },
}

const AXES: [&str; 3] = ["p", "q", "r"];

impl NamedResult {
    /// Resolves a name against a model; the error says what was expected.
    pub fn resolve(model: &Model, name: &str) -> Result<NamedResult, String> {
        let (kind, rest) = name.split_once('.').unwrap_or((name, ""));
        match kind {
            "frequency" => {
                let mode = rest
                    .strip_prefix("mode.")
                    .and_then(|n| n.parse::<usize>().ok())
                    .filter(|n| (1..=6).contains(n))
                    .ok_or_else(|| format!("`{name}`: expected frequency.mode.N with N in 1..6"))?;
                Ok(NamedResult::Frequency { mode })
            }
            "rms" => resolve_rms(model, name, rest),
            "deflection" => {
                let (isolator, axis) = rest.rsplit_once('.').ok_or_else(|| {
                    format!("`{name}`: expected deflection.ISOLATOR.COMPONENT (p, q or r)")
                })?;
                let isolator = model
                    .isolators
                    .iter()
                    .position(|i| i.name == isolator)
                    .ok_or_else(|| {
                        format!(
                            "`{name}`: no isolator named `{isolator}` (the model has {})",
                            list(model.isolators.iter().map(|i| i.name.as_str()))
                        )
                    })?;
                let axis = AXES
                    .iter()
                    .position(|a| *a == axis)
                    .ok_or_else(|| format!("`{name}`: component `{axis}` is not one of p, q, r"))?;
                Ok(NamedResult::Deflection { isolator, axis })
            }
            _ => Err(format!(
                "`{name}`: expected a name starting frequency., rms. or deflection."
            )),
        }
    }

    /// The result's name, the inverse of [`NamedResult::resolve`].
    pub fn name(&self, model: &Model, outputs: &[Output]) -> String {
        match *self {
            NamedResult::Frequency { mode } => format!("frequency.mode.{mode}"),
            NamedResult::Rms { excitation, output } => {
                let o = &outputs[output];
                format!(
                    "rms.{}.{}.{}.{}",
                    model.excitations[excitation].name,
                    o.point,
                    o.quantity.name(),
                    o.component
                )
            }
            NamedResult::Deflection { isolator, axis } => {
                format!(
                    "deflection.{}.{}",
                    model.isolators[isolator].name, AXES[axis]
                )
            }
        }
    }

    /// Every named result of the model: the six frequencies, every RMS of every excitation (in
    /// the order of [`outputs`]), then every isolator's three deflections.
    pub fn all(model: &Model) -> Vec<NamedResult> {
        let frequencies = (1..=6).map(|mode| NamedResult::Frequency { mode });
        let count = outputs(model).len();
        let rms = (0..model.excitations.len())
            .flat_map(move |excitation| {
                (0..count).map(move |output| NamedResult::Rms { excitation, output })
            })
            .collect::<Vec<_>>();
        let deflections = (0..model.isolators.len()).flat_map(|isolator| {
            (0..3).map(move |axis| NamedResult::Deflection { isolator, axis })
        });
        frequencies.chain(rms).chain(deflections).collect()
    }
}

fn resolve_rms(model: &Model, name: &str, rest: &str) -> Result<NamedResult, String> {
    let expected = "expected rms.EXCITATION.POINT.QUANTITY.COMPONENT";
    let (excitation, tail) = model
        .excitations
        .iter()
        .enumerate()
        .find_map(|(i, e)| {
            rest.strip_prefix(e.name.as_str())
                .and_then(|t| t.strip_prefix('.'))
                .map(|t| (i, t))
        })
        .ok_or_else(|| {
            format!(
                "`{name}`: {expected}; no excitation of that name (the model has {})",
                list(model.excitations.iter().map(|e| e.name.as_str()))
            )
        })?;
    // Point names may hold dots; quantity and component never do.
    let mut parts = tail.rsplitn(3, '.');
    let (Some(component), Some(quantity), Some(point)) = (parts.next(), parts.next(), parts.next())
    else {
        return Err(format!("`{name}`: {expected}"));
    };
    let all = outputs(model);
    all.iter()
        .position(|o| o.point == point && o.quantity.name() == quantity && o.component == component)
        .map(|output| NamedResult::Rms { excitation, output })
        .ok_or_else(|| {
            // outputs() lists each point's outputs together, so dedup leaves one name a point.
            let mut points: Vec<&str> = all.iter().map(|o| o.point.as_str()).collect();
            points.dedup();
            format!(
                "`{name}`: no output {point}.{quantity}.{component}; points are {}, quantities {}, \
                 components T1..T3, R1..R3 (cg) or p, q, r (isolators)",
                list(points.into_iter()),
                list(
                    [
                        Quantity::Displacement,
                        Quantity::Velocity,
                        Quantity::Acceleration,
                        Quantity::Deflection,
                        Quantity::Force
                    ]
                    .iter()
                    .map(|q| q.name())
                )
            )
        })
}

fn list<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let names: Vec<&str> = names.collect();
    if names.is_empty() {
        "none".into()
    } else {
        names.join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn vane() -> Model {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/vane1958/model.toml");
        Model::load(&path).unwrap()
    }

    #[test]
    fn every_name_resolves_back_to_itself() {
        let model = vane();
        let outs = outputs(&model);
        let all = NamedResult::all(&model);
        assert_eq!(
            all.len(),
            6 + model.excitations.len() * outs.len() + 3 * model.isolators.len()
        );
        for r in all {
            let name = r.name(&model, &outs);
            assert_eq!(NamedResult::resolve(&model, &name), Ok(r), "{name}");
        }
    }

    #[test]
    fn refusals_say_what_was_expected() {
        let model = vane();
        for (name, says) in [
            ("frequency.mode.7", "N in 1..6"),
            ("rms.nope.cg.acceleration.T3", "no excitation"),
            ("deflection.ZZ.p", "no isolator"),
            ("stress.x", "frequency., rms. or deflection."),
        ] {
            let e = NamedResult::resolve(&model, name).unwrap_err();
            assert!(e.contains(says), "{name}: {e}");
        }
        let e = NamedResult::resolve(
            &model,
            &format!("rms.{}.cg.jerk.T3", model.excitations[0].name),
        )
        .unwrap_err();
        assert!(e.contains("no output cg.jerk.T3"), "{e}");
    }
}
