//! Margins of the isolators, allowable/actual − 1 per axis: negative means the isolator is
//! overloaded (or bottoms out).

use super::ShockResponse;
use crate::model::{Isolator, Model};
use crate::solve::Quantity;
use serde::Serialize;

pub const AXES: [&str; 3] = ["p", "q", "r"];

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Margin {
    /// The shock or sustained load case.
    pub case: String,
    pub isolator: String,
    /// "deflection" against `allowed_deflection`, "force" against `rated_load`.
    pub quantity: Quantity,
    pub axis: &'static str,
    pub allowable: f64,
    pub actual: f64,
    /// allowable/|actual| − 1 (None when the actual value is zero).
    pub margin: Option<f64>,
}

impl Margin {
    pub fn is_negative(&self) -> bool {
        self.margin.is_some_and(|m| m < 0.0)
    }
}

/// The margin of one value against an allowable, when the isolator has one.
pub fn margin(
    case: &str,
    isolator: &Isolator,
    quantity: Quantity,
    axis: usize,
    actual: f64,
) -> Option<Margin> {
    let limits = match quantity {
        Quantity::Deflection => isolator.allowed_deflection,
        Quantity::Force => isolator.rated_load,
        _ => None,
    }?;
    let allowable = limits[axis];
    Some(Margin {
        case: case.to_string(),
        isolator: isolator.name.clone(),
        quantity,
        axis: AXES[axis],
        allowable,
        actual,
        margin: (actual != 0.0).then(|| allowable / actual.abs() - 1.0),
    })
}

/// A shock's peak deflection of an isolator against its allowed deflection.
pub fn deflection_margin(model: &Model, case: &str, r: &ShockResponse) -> Option<Margin> {
    let name = r.point.strip_prefix("isolator:")?;
    let isolator = model.isolators.iter().find(|i| i.name == name)?;
    let axis = AXES.iter().position(|a| *a == r.component)?;
    margin(case, isolator, Quantity::Deflection, axis, r.peak)
}
