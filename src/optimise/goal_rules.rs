//! Validation of the objectives and constraints: which keys each kind takes, the limits a
//! constraint needs, names resolved against the model. Every refusal names the key,
//! `optimise.objective[i].KEY` or `optimise.constraint[i].KEY`.

use super::problem::{Goal, Limit, Measure, Sense, Statistic, Validator};
use crate::error::Result;
use crate::model::schema::optimise::{ClearanceFile, GoalFile, ModesFile};
use crate::solve::NamedResult;
use crate::solve::modal::DOF_NAMES;
use nalgebra::Vector3;

impl Validator<'_> {
    fn modes(&self, key: &str, m: &Option<ModesFile>) -> Result<Vec<usize>> {
        match m {
            None => Ok((0..6).collect()),
            Some(ModesFile::Named(n)) if n == "all" => Ok((0..6).collect()),
            Some(ModesFile::Named(n)) => Err(self.err(
                key,
                format!("expected \"all\" or a list of mode numbers, found \"{n}\""),
            )),
            Some(ModesFile::List(list)) => {
                if list.is_empty() || list.iter().any(|n| !(1..=6).contains(n)) {
                    return Err(
                        self.err(key, format!("expected mode numbers 1 to 6, found {list:?}"))
                    );
                }
                let mut modes: Vec<usize> = list.iter().map(|n| n - 1).collect();
                modes.sort_unstable();
                modes.dedup();
                Ok(modes)
            }
        }
    }

    fn positive(&self, key: &str, v: f64) -> Result<f64> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("expected a number > 0, found {v}")))
        }
    }

    fn isolators_or_all(&self, key: &str, names: &Option<Vec<String>>) -> Result<Vec<usize>> {
        match names {
            None => Ok((0..self.model.isolators.len()).collect()),
            Some(n) => self.isolators(key, n),
        }
    }

    fn gravity(&self, key: &str, g: Option<[f64; 3]>) -> Result<Vector3<f64>> {
        let g = Vector3::from(g.unwrap_or([0.0, 0.0, -1.0]));
        if !g.iter().all(|c| c.is_finite()) || g.norm() <= f64::MIN_POSITIVE {
            return Err(self.err(key, "expected a direction, found a zero-length vector"));
        }
        Ok(g.normalize())
    }

    pub(super) fn goal(&self, key: &str, g: &GoalFile, objective: bool) -> Result<Goal> {
        let k = |s: &str| format!("{key}.{s}");
        let common: &[&str] = if objective {
            &["sense", "weight", "statistic"]
        } else {
            &["statistic"]
        };
        let own: &[&str] = match g.kind.as_str() {
            "frequency" if objective => &["mode", "target_hz", "at_least_hz", "at_most_hz"],
            "frequency" => &["mode", "at_least_hz", "at_most_hz"],
            "band" => &["modes", "at_least_hz", "at_most_hz", "outside_hz"],
            "separation" => &["modes", "ratio"],
            "decoupling" => &["dof", "at_least"],
            "rms" => &["output", "at_least", "at_most"],
            "sway" => &["isolators", "clearance", "gravity"],
            "static_load" => &["isolators", "rated_load", "gravity"],
            other => {
                return Err(self.err(
                    k("kind"),
                    format!(
                        "expected frequency, band, separation, decoupling, rms, sway or static_load, found \"{other}\""
                    ),
                ));
            }
        };
        self.allowed(key, &g.kind, &g.given(), &[own, common].concat())?;
        let statistic = match g.statistic.as_deref() {
            None => None,
            Some("mean") => Some(Statistic::Mean),
            Some("p95") => Some(Statistic::Percentile(0.95)),
            Some("p99") => Some(Statistic::Percentile(0.99)),
            Some(other) => {
                return Err(self.err(
                    k("statistic"),
                    format!("expected \"mean\", \"p95\" or \"p99\", found \"{other}\""),
                ));
            }
        };
        if statistic.is_some() && self.model.uncertainty.is_none() {
            return Err(self.err(
                k("statistic"),
                "evaluates the goal on the [uncertainty] samples: give an [uncertainty] section",
            ));
        }
        let hz = |name: &str, v: Option<f64>| v.map(|v| self.positive(&k(name), v)).transpose();
        let (lo, hi) = (
            hz("at_least_hz", g.at_least_hz)?,
            hz("at_most_hz", g.at_most_hz)?,
        );
        let band_limit = match (lo, hi) {
            (Some(l), Some(h)) if l >= h => {
                return Err(self.err(
                    k("at_most_hz"),
                    format!("expected more than at_least_hz = {l}, found {h}"),
                ));
            }
            (Some(l), Some(h)) => Limit::Between(l, h),
            (Some(l), None) => Limit::AtLeast(l),
            (None, Some(h)) => Limit::AtMost(h),
            (None, None) => Limit::None,
        };
        let value_limit = match (g.at_least, g.at_most) {
            (Some(l), Some(h)) => Limit::Between(l, h),
            (Some(l), None) => Limit::AtLeast(l),
            (None, Some(h)) => Limit::AtMost(h),
            (None, None) => Limit::None,
        };
        for (name, v) in [("at_least", g.at_least), ("at_most", g.at_most)] {
            if let Some(v) = v
                && !v.is_finite()
            {
                return Err(self.err(k(name), format!("expected a finite number, found {v}")));
            }
        }
        let (measure, limit, label, default_sense) = match g.kind.as_str() {
            "frequency" => {
                let n = g
                    .mode
                    .ok_or_else(|| self.err(k("mode"), "missing: give the mode number 1 to 6"))?;
                if !(1..=6).contains(&n) {
                    return Err(self.err(
                        k("mode"),
                        format!("expected a mode number 1 to 6, found {n}"),
                    ));
                }
                (
                    Measure::Frequency { mode: n - 1 },
                    band_limit,
                    format!("frequency of mode {n}"),
                    Sense::Minimize,
                )
            }
            "band" => {
                let modes = self.modes(&k("modes"), &g.modes)?;
                let limit = match (g.outside_hz, band_limit) {
                    (Some(_), l) if l != Limit::None => {
                        return Err(self.err(k("outside_hz"), "give either a band to stay inside (at_least_hz, at_most_hz) or one to stay out of (outside_hz), not both"));
                    }
                    (Some([a, b]), _) => {
                        self.positive(&k("outside_hz"), a)?;
                        if b <= a {
                            return Err(self.err(
                                k("outside_hz"),
                                format!("expected [low, high] with low < high, found [{a}, {b}]"),
                            ));
                        }
                        Limit::Outside(a, b)
                    }
                    (None, Limit::None) => {
                        return Err(self.err(
                            key,
                            "missing: give at_least_hz and/or at_most_hz, or outside_hz",
                        ));
                    }
                    (None, l) => l,
                };
                (
                    Measure::Band {
                        modes: modes.clone(),
                    },
                    limit,
                    format!("band, {}", modes_label(&modes)),
                    Sense::Maximize,
                )
            }
            "separation" => {
                let modes = self.modes(&k("modes"), &g.modes)?;
                if modes.len() < 2 {
                    return Err(self.err(k("modes"), "expected at least two modes"));
                }
                let limit = match g.ratio {
                    Some(r) if r.is_finite() && r > 1.0 => Limit::AtLeast(r),
                    Some(r) => {
                        return Err(
                            self.err(k("ratio"), format!("expected a ratio > 1, found {r}"))
                        );
                    }
                    None if objective => Limit::None,
                    None => {
                        return Err(self.err(
                            k("ratio"),
                            "missing: give the least ratio of adjacent frequencies",
                        ));
                    }
                };
                (
                    Measure::Separation {
                        modes: modes.clone(),
                    },
                    limit,
                    format!("separation, {}", modes_label(&modes)),
                    Sense::Maximize,
                )
            }
            "decoupling" => {
                let dof = match g.dof.as_deref() {
                    None | Some("all") => None,
                    Some(d) => Some(DOF_NAMES.iter().position(|n| *n == d).ok_or_else(|| {
                        self.err(
                            k("dof"),
                            format!("expected x, y, z, rx, ry, rz or \"all\", found \"{d}\""),
                        )
                    })?),
                };
                let label = match dof {
                    None => "decoupling of every mode".to_string(),
                    Some(j) => format!("decoupling of {}", DOF_NAMES[j]),
                };
                (
                    Measure::Decoupling { dof },
                    value_limit,
                    label,
                    Sense::Maximize,
                )
            }
            "rms" => {
                let name = g.output.as_deref().ok_or_else(|| {
                    self.err(
                        k("output"),
                        "missing: give a name such as rms.EXCITATION.cg.acceleration.T3",
                    )
                })?;
                let result =
                    NamedResult::resolve(self.model, name).map_err(|m| self.err(k("output"), m))?;
                if !matches!(result, NamedResult::Rms { .. }) {
                    return Err(self.err(k("output"), format!("`{name}`: expected an rms.… name")));
                }
                (
                    Measure::Rms {
                        result,
                        name: name.to_string(),
                    },
                    value_limit,
                    name.to_string(),
                    Sense::Minimize,
                )
            }
            "sway" => {
                if self.model.excitations.is_empty() {
                    return Err(self.err(key, "sway needs the model's [[excitation]]"));
                }
                let clearance = match g.clearance {
                    None => None,
                    Some(ClearanceFile::All(c)) => Some([self.positive(&k("clearance"), c)?; 3]),
                    Some(ClearanceFile::Axes(c)) => {
                        for v in c {
                            self.positive(&k("clearance"), v)?;
                        }
                        Some(c)
                    }
                };
                let isolators = self.isolators_or_all(&k("isolators"), &g.isolators)?;
                (
                    Measure::Sway {
                        isolators,
                        clearance,
                        gravity: self.gravity(&k("gravity"), g.gravity)?,
                    },
                    Limit::None,
                    "sway space (3σ + 1 g sag)".to_string(),
                    Sense::Minimize,
                )
            }
            _ => {
                let rated_load = g
                    .rated_load
                    .map(|r| self.positive(&k("rated_load"), r))
                    .transpose()?;
                let isolators = self.isolators_or_all(&k("isolators"), &g.isolators)?;
                (
                    Measure::StaticLoad {
                        isolators,
                        rated_load,
                        gravity: self.gravity(&k("gravity"), g.gravity)?,
                    },
                    Limit::None,
                    "static load under 1 g".to_string(),
                    Sense::Minimize,
                )
            }
        };
        let needs_limit = matches!(g.kind.as_str(), "frequency" | "decoupling" | "rms");
        if !objective && needs_limit && limit == Limit::None {
            let keys = if g.kind == "frequency" {
                "at_least_hz or at_most_hz"
            } else {
                "at_least or at_most"
            };
            return Err(self.err(
                key,
                format!("missing: a constraint of kind \"{}\" needs {keys}", g.kind),
            ));
        }
        let target = g
            .target_hz
            .map(|t| self.positive(&k("target_hz"), t))
            .transpose()?;
        let sense = match g.sense.as_deref() {
            None => default_sense,
            Some("minimize" | "minimise") => Sense::Minimize,
            Some("maximize" | "maximise") => Sense::Maximize,
            Some(other) => {
                return Err(self.err(
                    k("sense"),
                    format!("expected \"minimize\" or \"maximize\", found \"{other}\""),
                ));
            }
        };
        if target.is_some() && g.sense.is_some() {
            return Err(self.err(
                k("sense"),
                "a target_hz objective is always brought to its target; remove `sense`",
            ));
        }
        let weight = match g.weight {
            None => 1.0,
            Some(w) => self.positive(&k("weight"), w)?,
        };
        Ok(Goal {
            key: key.to_string(),
            label,
            measure,
            limit,
            target,
            sense,
            weight,
            statistic,
        })
    }
}

fn modes_label(modes: &[usize]) -> String {
    if modes.len() == 6 {
        "all modes".into()
    } else {
        let n: Vec<String> = modes.iter().map(|m| (m + 1).to_string()).collect();
        format!("modes {}", n.join(", "))
    }
}
