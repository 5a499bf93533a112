//! Design variables applied to a copy of the model, in the order declared, each acting on the
//! result of the ones before. The search sees one coordinate per variable: the natural log of a
//! stiffness scale (so halving and doubling are equally far), a tilt in degrees, a position
//! offset in model units, a catalogue index.

use super::problem::{Variable, VariableKind};
use crate::error::{Error, Result};
use crate::model::Model;
use nalgebra::{Rotation3, Unit};
use serde::Deserialize;
use std::path::Path;

/// A catalogue mount.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    pub name: String,
    /// kp, kq, kr.
    pub stiffness: [f64; 3],
    /// The load the part may carry, model force units.
    pub rated_load: f64,
    /// The deflection the part allows (its sway space), model length units.
    pub allowed_deflection: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PartRow {
    name: String,
    kp: f64,
    kq: f64,
    kr: f64,
    rated_load: f64,
    allowed_deflection: f64,
}

/// Reads a catalogue CSV: `name,kp,kq,kr,rated_load,allowed_deflection`, one part a line.
pub fn read_catalogue(path: &Path) -> Result<Vec<Part>> {
    let err = |line: u64, m: String| Error::model(path, format!("line {line}"), m);
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_path(path)
        .map_err(|e| Error::model(path, "(file)", format!("cannot read the catalogue: {e}")))?;
    let headers = reader.headers().map_err(|e| err(1, e.to_string()))?.clone();
    let mut parts = Vec::new();
    for record in reader.records() {
        let record =
            record.map_err(|e| err(e.position().map_or(0, |p| p.line()), e.to_string()))?;
        let line = record.position().map_or(0, |p| p.line());
        let row: PartRow = record.deserialize(Some(&headers)).map_err(|e| {
            err(
                line,
                format!("{e}; expected columns name,kp,kq,kr,rated_load,allowed_deflection"),
            )
        })?;
        for (col, v) in [
            ("kp", row.kp),
            ("kq", row.kq),
            ("kr", row.kr),
            ("rated_load", row.rated_load),
            ("allowed_deflection", row.allowed_deflection),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(err(
                    line,
                    format!("column {col}: expected a number > 0, found {v}"),
                ));
            }
        }
        if parts.iter().any(|p: &Part| p.name == row.name) {
            return Err(err(line, format!("duplicate part name \"{}\"", row.name)));
        }
        parts.push(Part {
            name: row.name,
            stiffness: [row.kp, row.kq, row.kr],
            rated_load: row.rated_load,
            allowed_deflection: row.allowed_deflection,
        });
    }
    if parts.is_empty() {
        return Err(err(1, "expected at least one part".into()));
    }
    Ok(parts)
}

/// A candidate design: the modified model and the catalogue part chosen for each isolator.
#[derive(Debug, Clone)]
pub struct Design {
    pub model: Model,
    pub parts: Vec<Option<Part>>,
}

impl Variable {
    /// Bounds of the search coordinate.
    pub fn bounds(&self) -> [f64; 2] {
        match &self.kind {
            VariableKind::Stiffness { range, .. } => [range[0].ln(), range[1].ln()],
            VariableKind::Tilt { range_deg, .. } => *range_deg,
            VariableKind::Position { range, .. } => *range,
            VariableKind::Catalogue { parts, .. } => [0.0, parts.len() as f64],
        }
    }

    /// A discrete choice: fixed during the local polish.
    pub fn is_discrete(&self) -> bool {
        matches!(self.kind, VariableKind::Catalogue { .. })
    }

    /// The search coordinate of the model as given (no scale, tilt or offset), inside the
    /// bounds; the first catalogue part for a catalogue.
    pub fn baseline(&self) -> f64 {
        let [lo, hi] = self.bounds();
        match self.kind {
            VariableKind::Catalogue { .. } => 0.5,
            _ => 0.0_f64.clamp(lo, hi),
        }
    }

    /// The number people read: the scale, degrees, the offset, the part's index.
    pub fn value(&self, u: f64) -> f64 {
        match &self.kind {
            VariableKind::Stiffness { .. } => u.exp(),
            VariableKind::Catalogue { parts, .. } => part_index(parts, u) as f64,
            _ => u,
        }
    }

    /// The catalogue part a coordinate selects.
    pub fn part(&self, u: f64) -> Option<&Part> {
        match &self.kind {
            VariableKind::Catalogue { parts, .. } => Some(&parts[part_index(parts, u)]),
            _ => None,
        }
    }

    /// The coordinate of a catalogue index (the middle of its cell); others unchanged.
    pub fn snap(&self, u: f64) -> f64 {
        match &self.kind {
            VariableKind::Catalogue { parts, .. } => part_index(parts, u) as f64 + 0.5,
            _ => u,
        }
    }

    fn apply(&self, u: f64, design: &mut Design) {
        let isolators = &mut design.model.isolators;
        match &self.kind {
            VariableKind::Stiffness {
                isolators: list,
                axes,
                ..
            } => {
                for &i in list {
                    isolators[i].scale_stiffness(*axes, u.exp());
                }
            }
            VariableKind::Tilt {
                isolators: list,
                mirror,
                axis,
                ..
            } => {
                let axis = Unit::new_unchecked(*axis);
                for (group, sign) in [(list, 1.0), (mirror, -1.0)] {
                    let r = Rotation3::from_axis_angle(&axis, sign * u.to_radians());
                    for &i in group {
                        isolators[i].axes = r * isolators[i].axes;
                    }
                }
            }
            VariableKind::Position {
                isolators: list,
                mirror,
                coordinate,
                ..
            } => {
                for (group, sign) in [(list, 1.0), (mirror, -1.0)] {
                    for &i in group {
                        isolators[i].position[*coordinate] += sign * u;
                    }
                }
            }
            VariableKind::Catalogue {
                isolators: list,
                parts,
            } => {
                let part = &parts[part_index(parts, u)];
                for &i in list {
                    isolators[i].stiffness = part.stiffness;
                    design.parts[i] = Some(part.clone());
                }
            }
        }
    }
}

fn part_index(parts: &[Part], u: f64) -> usize {
    // Truncation toward zero is the cell [i, i + 1); clamped so the upper bound is the last part.
    (u.max(0.0) as usize).min(parts.len() - 1)
}

/// The design at search coordinates `u`: the variables applied in declared order.
pub fn apply_all(variables: &[Variable], u: &[f64], base: &Model) -> Design {
    let mut design = Design {
        model: base.clone(),
        parts: vec![None; base.isolators.len()],
    };
    for (v, &x) in variables.iter().zip(u) {
        v.apply(x, &mut design);
    }
    design
}
