//! The validated optimisation problem: variables, objectives and constraints resolved against
//! the model (isolator names to indices, output names to [`NamedResult`]s). Every refusal names
//! the key, `optimise.variable.NAME.KEY` or `optimise.objective[i].KEY`.

use super::variables::{Part, read_catalogue};
use crate::error::{Error, Result};
use crate::model::Model;
use crate::model::schema::optimise::{OptimiseFile, VariableFile};
use crate::solve::NamedResult;
use nalgebra::Vector3;
use serde::Deserialize;
use std::path::Path;

pub const DEFAULT_MAX_EVALUATIONS: usize = 2000;

#[derive(Debug, Clone)]
pub struct Problem {
    pub max_evaluations: usize,
    pub seed: u64,
    pub population: usize,
    pub pareto: bool,
    pub pareto_points: usize,
    pub variables: Vec<Variable>,
    pub objectives: Vec<Goal>,
    pub constraints: Vec<Goal>,
    /// Present when a goal has a `statistic`.
    pub samples: Option<Samples>,
}

#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub kind: VariableKind,
}

#[derive(Debug, Clone)]
pub enum VariableKind {
    /// One scale on the chosen axes (p, q, r) of the isolators (translational and rotational
    /// rates alike), searched in log space.
    Stiffness {
        isolators: Vec<usize>,
        axes: [bool; 3],
        range: [f64; 2],
    },
    /// Rotation of the isolators' axes about `axis` through their elastic centres: +angle for
    /// `isolators`, −angle for `mirror`.
    Tilt {
        isolators: Vec<usize>,
        mirror: Vec<usize>,
        axis: Vector3<f64>,
        range_deg: [f64; 2],
    },
    /// An offset of one coordinate of the elastic centres: +offset for `isolators`, −offset for
    /// `mirror`.
    Position {
        isolators: Vec<usize>,
        mirror: Vec<usize>,
        coordinate: usize,
        range: [f64; 2],
    },
    /// One part of a catalogue for all the listed isolators.
    Catalogue {
        isolators: Vec<usize>,
        parts: Vec<Part>,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sense {
    Minimize,
    Maximize,
}

/// What a goal measures on a solved design.
#[derive(Debug, Clone)]
pub enum Measure {
    /// Mode index, 0-based.
    Frequency {
        mode: usize,
    },
    Band {
        modes: Vec<usize>,
    },
    Separation {
        modes: Vec<usize>,
    },
    /// The mode most dominated by the DOF; `None`: the least-decoupled of all six modes.
    Decoupling {
        dof: Option<usize>,
    },
    Rms {
        result: NamedResult,
        name: String,
    },
    /// 3σ deflection plus the static sag under 1 g along `gravity`, per isolator axis.
    Sway {
        isolators: Vec<usize>,
        clearance: Option<[f64; 3]>,
        gravity: Vector3<f64>,
    },
    /// The force each mount carries under 1 g along `gravity`, against its rating.
    StaticLoad {
        isolators: Vec<usize>,
        rated_load: Option<f64>,
        gravity: Vector3<f64>,
    },
}

/// A limit on one measured value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Limit {
    None,
    AtLeast(f64),
    AtMost(f64),
    Between(f64, f64),
    /// Not inside the band.
    Outside(f64, f64),
}

#[derive(Debug, Clone)]
pub struct Goal {
    /// `optimise.objective[i]` or `optimise.constraint[i]`.
    pub key: String,
    /// What people read: "decoupling of x", "band, all modes".
    pub label: String,
    pub measure: Measure,
    /// The limit the file put on the value (sway and static load carry their own per item).
    pub limit: Limit,
    pub target: Option<f64>,
    pub sense: Sense,
    pub weight: f64,
    /// Evaluate on the `[uncertainty]` samples and take this statistic of each item.
    pub statistic: Option<Statistic>,
}

/// A statistic of a goal's value over the `[uncertainty]` samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Statistic {
    Mean,
    /// The q-quantile (0.95, 0.99), interpolated as `isoverify uncertainty` does.
    Percentile(f64),
}

impl Statistic {
    pub fn of(self, values: &mut [f64]) -> f64 {
        match self {
            Statistic::Mean => values.iter().sum::<f64>() / values.len() as f64,
            Statistic::Percentile(q) => {
                values.sort_by(f64::total_cmp);
                crate::uncertainty::statistics::percentile(values, q)
            }
        }
    }

    pub fn name(self) -> String {
        match self {
            Statistic::Mean => "mean".into(),
            Statistic::Percentile(q) => format!("p{:.0}", 100.0 * q),
        }
    }
}

/// The `[uncertainty]` draws every statistic goal is evaluated on: the same for every design
/// (common random numbers), so the optimiser sees a smooth function of the variables.
#[derive(Debug, Clone)]
pub struct Samples {
    pub variables: Vec<crate::uncertainty::targets::Variable>,
    /// One row of variable values per sample.
    pub draws: Vec<Vec<f64>>,
}

/// Only the `[optimise]` section of a model file; the rest was validated by [`Model::load`].
#[derive(Deserialize)]
struct Sections {
    #[serde(default)]
    optimise: Option<OptimiseFile>,
}

impl Problem {
    /// Reads the `[optimise]` section of the model file `path` (already loaded as `model`).
    pub fn load(path: &Path, model: &Model) -> Result<Problem> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Problem::from_toml(&text, path, model)
    }

    /// The `[optimise]` section of `text`, the model file `path` (its catalogue CSVs resolve
    /// next to it).
    pub fn from_toml(text: &str, path: &Path, model: &Model) -> Result<Problem> {
        let sections: Sections = toml::from_str(text)
            .map_err(|e| Error::model(path, "optimise", e.message().to_string()))?;
        let file = sections.optimise.ok_or_else(|| {
            Error::model(
                path,
                "optimise",
                "missing: `optimise` needs an [optimise] section with variables and objectives",
            )
        })?;
        Validator { path, model }.problem(&file)
    }
}

pub(super) struct Validator<'a> {
    pub(super) path: &'a Path,
    pub(super) model: &'a Model,
}

impl Validator<'_> {
    pub(super) fn err(&self, key: impl Into<String>, message: impl Into<String>) -> Error {
        Error::model(self.path, key, message)
    }

    fn problem(&self, f: &OptimiseFile) -> Result<Problem> {
        let max_evaluations = f.max_evaluations.unwrap_or(DEFAULT_MAX_EVALUATIONS);
        if max_evaluations < 10 {
            return Err(self.err(
                "optimise.max_evaluations",
                format!("expected at least 10, found {max_evaluations}"),
            ));
        }
        if f.variable.is_empty() {
            return Err(self.err(
                "optimise.variable",
                "expected at least one [[optimise.variable]]",
            ));
        }
        let mut variables = Vec::new();
        for v in &f.variable {
            if variables.iter().any(|o: &Variable| o.name == v.name) {
                return Err(self.err(
                    "optimise.variable.name",
                    format!("duplicate variable name \"{}\"", v.name),
                ));
            }
            variables.push(self.variable(v)?);
        }
        if f.objective.is_empty() {
            return Err(self.err(
                "optimise.objective",
                "expected at least one [[optimise.objective]]",
            ));
        }
        let objectives = f
            .objective
            .iter()
            .enumerate()
            .map(|(i, g)| self.goal(&format!("optimise.objective[{i}]"), g, true))
            .collect::<Result<Vec<_>>>()?;
        let constraints = f
            .constraint
            .iter()
            .enumerate()
            .map(|(i, g)| self.goal(&format!("optimise.constraint[{i}]"), g, false))
            .collect::<Result<Vec<_>>>()?;
        let dimension = variables.len();
        let population = f.population.unwrap_or((10 * dimension).max(20));
        if !(5..=10_000).contains(&population) {
            return Err(self.err(
                "optimise.population",
                format!("expected 5 to 10 000, found {population}"),
            ));
        }
        if f.pareto && objectives.len() < 2 {
            return Err(self.err(
                "optimise.pareto",
                "a Pareto set needs at least two [[optimise.objective]]",
            ));
        }
        let pareto_points = f.pareto_points.unwrap_or(7);
        if !(2..=50).contains(&pareto_points) {
            return Err(self.err(
                "optimise.pareto_points",
                format!("expected 2 to 50, found {pareto_points}"),
            ));
        }
        let statistic = objectives
            .iter()
            .chain(&constraints)
            .any(|g| g.statistic.is_some());
        let samples = if statistic {
            Some(draw_samples(self.model)?)
        } else {
            None
        };
        Ok(Problem {
            samples,
            max_evaluations,
            seed: f.seed.unwrap_or(1),
            population,
            pareto: f.pareto,
            pareto_points,
            variables,
            objectives,
            constraints,
        })
    }

    pub(super) fn isolators(&self, key: &str, names: &[String]) -> Result<Vec<usize>> {
        names
            .iter()
            .map(|n| {
                self.model
                    .isolators
                    .iter()
                    .position(|i| &i.name == n)
                    .ok_or_else(|| {
                        let known: Vec<&str> = self
                            .model
                            .isolators
                            .iter()
                            .map(|i| i.name.as_str())
                            .collect();
                        self.err(
                            key,
                            format!(
                                "no isolator named \"{n}\" (the model has {})",
                                known.join(", ")
                            ),
                        )
                    })
            })
            .collect()
    }

    fn range(&self, key: &str, r: Option<[f64; 2]>, positive: bool) -> Result<[f64; 2]> {
        let [lo, hi] = r.ok_or_else(|| self.err(key, "missing: give [low, high]"))?;
        if !lo.is_finite() || !hi.is_finite() || lo >= hi || (positive && lo <= 0.0) {
            let what = if positive {
                "0 < low < high"
            } else {
                "low < high"
            };
            return Err(self.err(
                key,
                format!("expected [low, high] with {what}, found [{lo}, {hi}]"),
            ));
        }
        Ok([lo, hi])
    }

    pub(super) fn allowed(
        &self,
        key: &str,
        kind: &str,
        given: &[&str],
        allowed: &[&str],
    ) -> Result<()> {
        match given.iter().find(|g| !allowed.contains(g)) {
            Some(g) => Err(self.err(
                format!("{key}.{g}"),
                format!(
                    "not used by kind \"{kind}\" (it takes {})",
                    allowed.join(", ")
                ),
            )),
            None => Ok(()),
        }
    }

    fn variable(&self, v: &VariableFile) -> Result<Variable> {
        let key = |k: &str| format!("optimise.variable.{}.{k}", v.name);
        let given = v.given();
        let allowed: &[&str] = match v.kind.as_str() {
            "stiffness" => &["isolators", "axes", "range"],
            "tilt" => &["isolators", "mirror", "axis", "range_deg"],
            "position" => &["isolators", "mirror", "coordinate", "range"],
            "catalogue" => &["isolators", "catalogue"],
            other => {
                return Err(self.err(
                    key("kind"),
                    format!(
                        "expected \"stiffness\", \"tilt\", \"position\" or \"catalogue\", found \"{other}\""
                    ),
                ));
            }
        };
        self.allowed(
            &format!("optimise.variable.{}", v.name),
            &v.kind,
            &given,
            allowed,
        )?;
        if v.isolators.is_empty() {
            return Err(self.err(key("isolators"), "expected at least one isolator name"));
        }
        let isolators = self.isolators(&key("isolators"), &v.isolators)?;
        let mirror = self.isolators(&key("mirror"), &v.mirror)?;
        let kind = match v.kind.as_str() {
            "stiffness" => {
                let axes = match &v.axes {
                    None => [true; 3],
                    Some(names) => {
                        let mut axes = [false; 3];
                        for n in names {
                            let i =
                                ["p", "q", "r"].iter().position(|a| a == n).ok_or_else(|| {
                                    self.err(
                                        key("axes"),
                                        format!("expected p, q or r, found \"{n}\""),
                                    )
                                })?;
                            axes[i] = true;
                        }
                        if !axes.contains(&true) {
                            return Err(self.err(key("axes"), "expected at least one of p, q, r"));
                        }
                        axes
                    }
                };
                VariableKind::Stiffness {
                    isolators,
                    axes,
                    range: self.range(&key("range"), v.range, true)?,
                }
            }
            "tilt" => {
                let a = v
                    .axis
                    .ok_or_else(|| self.err(key("axis"), "missing: give [x, y, z]"))?;
                let axis = Vector3::from(a);
                if !axis.iter().all(|c| c.is_finite()) || axis.norm() <= f64::MIN_POSITIVE {
                    return Err(self.err(
                        key("axis"),
                        "expected a direction, found a zero-length vector",
                    ));
                }
                let range_deg = self.range(&key("range_deg"), v.range_deg, false)?;
                if range_deg[0] < -90.0 || range_deg[1] > 90.0 {
                    return Err(self.err(key("range_deg"), "expected angles within ±90°"));
                }
                VariableKind::Tilt {
                    isolators,
                    mirror,
                    axis: axis.normalize(),
                    range_deg,
                }
            }
            "position" => {
                let coordinate = match v.coordinate.as_deref() {
                    Some("x") => 0,
                    Some("y") => 1,
                    Some("z") => 2,
                    other => {
                        return Err(self.err(
                            key("coordinate"),
                            format!("expected \"x\", \"y\" or \"z\", found {other:?}"),
                        ));
                    }
                };
                VariableKind::Position {
                    isolators,
                    mirror,
                    coordinate,
                    range: self.range(&key("range"), v.range, false)?,
                }
            }
            _ => {
                let file = v
                    .catalogue
                    .as_deref()
                    .ok_or_else(|| self.err(key("catalogue"), "missing: give the catalogue CSV"))?;
                let path = self.path.parent().unwrap_or(Path::new(".")).join(file);
                VariableKind::Catalogue {
                    isolators,
                    parts: read_catalogue(&path)?,
                }
            }
        };
        Ok(Variable {
            name: v.name.clone(),
            kind,
        })
    }
}

/// Monte Carlo draws of the model's `[uncertainty]` variables: sample i's numbers come from the
/// study's seed and stream i only, as `isoverify uncertainty` draws them, so a statistic here
/// is the one that command reports for the same design (a Sobol study is drawn as Monte Carlo).
fn draw_samples(model: &Model) -> Result<Samples> {
    let study = crate::uncertainty::Study::of(model)?;
    let draws = (0..study.samples)
        .map(|index| {
            let mut x = vec![0.0; study.variables.len()];
            crate::uncertainty::monte_carlo_sample(&study, index, &mut x);
            x
        })
        .collect();
    Ok(Samples {
        variables: study.variables,
        draws,
    })
}
