//! Validation of the raw model file into a [`Model`]: every number checked, every name unique,
//! every key named in the message that refuses it. One file per part of the model: the body,
//! the isolators, the damping, the excitations, the frequency grid and the deck numbering; the
//! checks on single numbers, vectors and names that they all use are in `checks`.

mod body;
mod checks;
mod damping;
mod excitation;
mod frequencies;
mod isolators;
mod numbering;
mod shock;

use super::schema::{ModelFile, UnitsFile};
use super::*;
use crate::error::Result;
use std::path::Path;

pub(super) struct Builder<'a> {
    pub(super) file: &'a Path,
    /// The files the model names, as written, in the order read.
    pub(super) inputs: std::cell::RefCell<Vec<String>>,
}

impl Builder<'_> {
    pub(super) fn build(&self, raw: ModelFile, sha256: String) -> Result<Model> {
        let units = self.units(&raw.units)?;
        let body = self.body(&raw.body)?;
        let damping = self.damping(raw.damping.as_ref())?;
        let mut isolators = Vec::new();
        for iso in &raw.isolator {
            isolators.push(self.isolator(iso, body.shape.as_ref())?);
        }
        if let Some(csv) = &raw.isolators {
            isolators.extend(self.isolators_csv(csv)?);
        }
        if isolators.is_empty() {
            return Err(self.err(
                "isolator",
                "expected at least one [[isolator]] (or `isolators = \"file.csv\"`)",
            ));
        }
        unique_names(isolators.iter().map(|i| i.name.as_str()))
            .map_err(|n| self.err("isolator.name", format!("duplicate isolator name \"{n}\"")))?;
        let mut points = Vec::new();
        for p in &raw.point {
            points.push(Point {
                name: self.name("point.name", &p.name)?,
                position: self.vector(&format!("point.{}.position", p.name), p.position)?,
            });
        }
        unique_names(std::iter::once("cg").chain(points.iter().map(|p| p.name.as_str()))).map_err(
            |n| {
                self.err(
                    "point.name",
                    format!("duplicate point name \"{n}\" (\"cg\" is reserved)"),
                )
            },
        )?;
        let mut excitations = Vec::new();
        for e in &raw.excitation {
            excitations.push(self.excitation(e, &units)?);
        }
        unique_names(excitations.iter().map(|e| e.name.as_str())).map_err(|n| {
            self.err(
                "excitation.name",
                format!("duplicate excitation name \"{n}\""),
            )
        })?;
        let mut shocks = Vec::new();
        for s in &raw.shock {
            shocks.push(self.shock(s, &units)?);
        }
        unique_names(shocks.iter().map(|s| s.name.as_str()))
            .map_err(|n| self.err("shock.name", format!("duplicate shock name \"{n}\"")))?;
        let mut sustained = Vec::new();
        for s in &raw.sustained {
            sustained.push(self.sustained(s, &units)?);
        }
        unique_names(sustained.iter().map(|s| s.name.as_str())).map_err(|n| {
            self.err(
                "sustained.name",
                format!("duplicate sustained name \"{n}\""),
            )
        })?;
        let frequencies = match raw.frequencies {
            None => Vec::new(),
            Some(f) => {
                let pieces = f.into_vec();
                let mut specs = Vec::new();
                for (i, piece) in pieces.iter().enumerate() {
                    let key = if pieces.len() == 1 {
                        "frequencies".to_string()
                    } else {
                        format!("frequencies[{i}]")
                    };
                    specs.push(self.frequencies(&key, piece)?);
                }
                specs
            }
        };
        self.grid_inside_tables(&frequencies, &excitations)?;
        let rms_rule = match raw.random.as_ref().and_then(|r| r.rms_rule.as_deref()) {
            None | Some("trapezoid") => RmsRule::Trapezoid,
            Some("loglog") => RmsRule::Loglog,
            Some(other) => {
                return Err(self.err(
                    "random.rms_rule",
                    format!("expected \"trapezoid\" or \"loglog\", found \"{other}\""),
                ));
            }
        };
        let numbering = raw
            .numbering
            .map(|n| self.numbering(n, &isolators, &points))
            .transpose()?;
        Ok(Model {
            title: raw.title,
            units,
            body,
            damping,
            isolators,
            points,
            excitations,
            shocks,
            sustained,
            frequencies,
            rms_rule,
            uncertainty: raw.uncertainty,
            numbering,
            source: Source {
                path: self.file.to_path_buf(),
                sha256,
                inputs: self.inputs.take(),
            },
        })
    }

    fn units(&self, u: &UnitsFile) -> Result<Units> {
        let length = Length::parse(&u.length).ok_or_else(|| {
            self.err(
                "units.length",
                format!("expected \"mm\", \"m\" or \"in\", found \"{}\"", u.length),
            )
        })?;
        let mass = Mass::parse(&u.mass).ok_or_else(|| {
            self.err(
                "units.mass",
                format!(
                    "expected \"Mg\", \"kg\", \"g\" or \"lbf-s2/in\", found \"{}\"",
                    u.mass
                ),
            )
        })?;
        if u.time != "s" {
            return Err(self.err(
                "units.time",
                format!("expected \"s\", found \"{}\"", u.time),
            ));
        }
        let gravity = match u.gravity {
            Some(g) => self.positive("units.gravity", g)?,
            None => length.standard_gravity(),
        };
        Ok(Units {
            length,
            mass,
            time: u.time.clone(),
            gravity,
        })
    }
}

fn unique_names<'a>(names: impl Iterator<Item = &'a str>) -> std::result::Result<(), String> {
    let mut seen = std::collections::BTreeSet::new();
    for n in names {
        if !seen.insert(n) {
            return Err(n.to_string());
        }
    }
    Ok(())
}
