//! What a parameter varies: the target names of `[[uncertainty.parameter]]`, their expansion into
//! independent random variables, and the application of one draw to a copy of the model.
//!
//! - `isolator.NAME|*.stiffness[.p|.q|.r]` — a factor on kp, kq, kr and rp, rq, rr (or one axis);
//! - `isolator.NAME|*.position.x|y|z` — a shift of the elastic centre, model length units;
//! - `isolator.NAME|*.damping` — a factor on the isolator's dampers cp, cq, cr;
//! - `body.mass` — a factor on the mass and, alike, the inertia (a density uncertainty);
//! - `body.cg.x|y|z` — a shift of the CG (the inertia about it kept);
//! - `body.inertia.xx|yy|zz` — a factor; `body.inertia.xy|xz|yz` — a shift;
//! - `damping.modal_ratio` — a factor on every modal damping ratio.
//!
//! `NAME` matches one isolator, `*` every isolator; each matched isolator draws on its own
//! unless the parameter is `shared` (one draw for all: a batch factor).

use super::distribution::Distribution;
use crate::model::Model;
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// The axes p, q, r the factor applies to.
    IsolatorStiffness([bool; 3]),
    IsolatorPosition(usize),
    IsolatorDamping,
    BodyMass,
    BodyCg(usize),
    /// 0..3 = xx, yy, zz (factors), 3..6 = xy, xz, yz (shifts).
    BodyInertia(usize),
    ModalRatio,
}

const XYZ: [&str; 3] = ["x", "y", "z"];
const INERTIA: [&str; 6] = ["xx", "yy", "zz", "xy", "xz", "yz"];

impl Field {
    /// A factor on the nominal (true) or a shift from it (false).
    pub fn is_scale(self) -> bool {
        match self {
            Field::IsolatorPosition(_) | Field::BodyCg(_) => false,
            Field::BodyInertia(c) => c < 3,
            _ => true,
        }
    }
}

/// A parameter's target as written, resolved against the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    pub text: String,
    pub field: Field,
    /// The matched isolators (indices), empty for body and damping targets.
    pub isolators: Vec<usize>,
}

/// One independent random variable of the study.
#[derive(Debug, Clone, Serialize)]
pub struct Variable {
    /// The expanded name, `isolator.M1.stiffness`, or the target itself when shared.
    pub parameter: String,
    /// The target as written.
    pub target: String,
    #[serde(skip)]
    pub field: Field,
    #[serde(skip)]
    pub isolators: Vec<usize>,
    pub distribution: Distribution,
}

const EXPECTED: &str = "expected isolator.NAME|*.stiffness[.p|.q|.r], isolator.NAME|*.position.x|y|z, \
isolator.NAME|*.damping, body.mass, body.cg.x|y|z, body.inertia.xx|yy|zz|xy|xz|yz or damping.modal_ratio";

impl Target {
    pub fn parse(model: &Model, text: &str) -> Result<Target, String> {
        let unknown = || format!("unknown target `{text}`: {EXPECTED}");
        let axis = |s: &str, names: &[&str]| names.iter().position(|n| *n == s);
        let body = |field| {
            Ok(Target {
                text: text.to_string(),
                field,
                isolators: Vec::new(),
            })
        };
        if let Some(rest) = text.strip_prefix("isolator.") {
            let (isolators, property) = if let Some(p) = rest.strip_prefix("*.") {
                ((0..model.isolators.len()).collect::<Vec<_>>(), p)
            } else {
                let (i, iso) = model
                    .isolators
                    .iter()
                    .enumerate()
                    .filter(|(_, iso)| {
                        rest.strip_prefix(iso.name.as_str())
                            .is_some_and(|t| t.starts_with('.'))
                    })
                    .max_by_key(|(_, iso)| iso.name.len())
                    .ok_or_else(|| {
                        let names: Vec<&str> =
                            model.isolators.iter().map(|i| i.name.as_str()).collect();
                        format!(
                            "`{text}`: no isolator of that name (the model has {}; * for all)",
                            names.join(", ")
                        )
                    })?;
                (vec![i], &rest[iso.name.len() + 1..])
            };
            let field = match property.split_once('.') {
                None if property == "stiffness" => Field::IsolatorStiffness([true; 3]),
                None if property == "damping" => Field::IsolatorDamping,
                Some(("stiffness", a)) => {
                    let a = axis(a, &["p", "q", "r"]).ok_or_else(unknown)?;
                    Field::IsolatorStiffness(std::array::from_fn(|i| i == a))
                }
                Some(("position", a)) => {
                    Field::IsolatorPosition(axis(a, &XYZ).ok_or_else(unknown)?)
                }
                _ => return Err(unknown()),
            };
            if field == Field::IsolatorDamping
                && let Some(&i) = isolators
                    .iter()
                    .find(|&&i| model.isolators[i].damping.is_none())
            {
                return Err(format!(
                    "`{text}`: isolator {} has no dampers to vary",
                    model.isolators[i].name
                ));
            }
            if isolators.is_empty() {
                return Err(format!("`{text}`: the model has no isolators"));
            }
            return Ok(Target {
                text: text.to_string(),
                field,
                isolators,
            });
        }
        match text {
            "body.mass" => body(Field::BodyMass),
            "damping.modal_ratio" if model.damping.modal_ratio.is_none() => Err(format!(
                "`{text}`: the model gives no [damping] modal_ratio to vary"
            )),
            "damping.modal_ratio" => body(Field::ModalRatio),
            _ => {
                if let Some(a) = text.strip_prefix("body.cg.").and_then(|a| axis(a, &XYZ)) {
                    body(Field::BodyCg(a))
                } else if let Some(c) = text
                    .strip_prefix("body.inertia.")
                    .and_then(|c| axis(c, &INERTIA))
                {
                    body(Field::BodyInertia(c))
                } else {
                    Err(unknown())
                }
            }
        }
    }
}

/// The variables of one parameter: one per matched isolator, or one for all when shared.
pub fn expand(
    model: &Model,
    target: &Target,
    distribution: &Distribution,
    shared: bool,
) -> Vec<Variable> {
    let variable = |parameter: String, isolators: Vec<usize>| Variable {
        parameter,
        target: target.text.clone(),
        field: target.field,
        isolators,
        distribution: *distribution,
    };
    if shared || target.isolators.len() <= 1 || !target.text.starts_with("isolator.*.") {
        return vec![variable(target.text.clone(), target.isolators.clone())];
    }
    let property = &target.text["isolator.*.".len()..];
    target
        .isolators
        .iter()
        .map(|&i| {
            variable(
                format!("isolator.{}.{property}", model.isolators[i].name),
                vec![i],
            )
        })
        .collect()
}

/// Sets every field a variable can touch back to the nominal model's value, without allocating.
pub fn reset(sample: &mut Model, nominal: &Model) {
    for (s, n) in sample.isolators.iter_mut().zip(&nominal.isolators) {
        s.position = n.position;
        s.stiffness = n.stiffness;
        s.rotational = n.rotational;
        s.damping = n.damping;
    }
    sample.body.mass = nominal.body.mass;
    sample.body.cg = nominal.body.cg;
    sample.body.inertia = nominal.body.inertia;
    sample
        .damping
        .modal_ratio
        .clone_from(&nominal.damping.modal_ratio);
}

/// Applies one draw x of a variable to the sample model (a factor or a shift, by its field).
pub fn apply(sample: &mut Model, variable: &Variable, x: f64) {
    for &i in &variable.isolators {
        let iso = &mut sample.isolators[i];
        match variable.field {
            Field::IsolatorStiffness(axes) => iso.scale_stiffness(axes, x),
            Field::IsolatorPosition(a) => iso.position[a] += x,
            Field::IsolatorDamping => {
                if let Some(c) = &mut iso.damping {
                    c.iter_mut().for_each(|c| *c *= x);
                }
            }
            _ => {}
        }
    }
    let body = &mut sample.body;
    let inertia = &mut body.inertia;
    match variable.field {
        Field::BodyMass => {
            body.mass *= x;
            for v in [
                &mut inertia.xx,
                &mut inertia.yy,
                &mut inertia.zz,
                &mut inertia.xy,
                &mut inertia.xz,
                &mut inertia.yz,
            ] {
                *v *= x;
            }
        }
        Field::BodyCg(a) => body.cg[a] += x,
        Field::BodyInertia(c) => {
            let v = match c {
                0 => &mut inertia.xx,
                1 => &mut inertia.yy,
                2 => &mut inertia.zz,
                3 => &mut inertia.xy,
                4 => &mut inertia.xz,
                _ => &mut inertia.yz,
            };
            if c < 3 {
                *v *= x;
            } else {
                *v += x;
            }
        }
        Field::ModalRatio => {
            if let Some(z) = &mut sample.damping.modal_ratio {
                z.iter_mut().for_each(|z| *z *= x);
            }
        }
        _ => {}
    }
}
