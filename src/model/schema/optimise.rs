//! The `[optimise]` section as written by the user. Every table refuses unknown keys, so a
//! misspelt key is an error naming it; which keys a `kind` takes is checked by
//! the optimisation study (`optimise/problem.rs`, `goal_rules.rs`).

use serde::Deserialize;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimiseFile {
    #[serde(default)]
    pub max_evaluations: Option<usize>,
    #[serde(default)]
    pub seed: Option<u64>,
    /// Differential-evolution population (default 10 per variable, at least 20).
    #[serde(default)]
    pub population: Option<usize>,
    /// Return the non-dominated set of the objectives instead of one weighted-sum design.
    #[serde(default)]
    pub pareto: bool,
    /// Weightings searched for the Pareto set (default 7).
    #[serde(default)]
    pub pareto_points: Option<usize>,
    #[serde(default)]
    pub variable: Vec<VariableFile>,
    #[serde(default)]
    pub objective: Vec<GoalFile>,
    #[serde(default)]
    pub constraint: Vec<GoalFile>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariableFile {
    pub name: String,
    pub kind: String,
    #[serde(default)]
    pub isolators: Vec<String>,
    #[serde(default)]
    pub mirror: Vec<String>,
    /// Tilt: the rotation axis (right-hand rule).
    #[serde(default)]
    pub axis: Option<[f64; 3]>,
    #[serde(default)]
    pub range_deg: Option<[f64; 2]>,
    /// Stiffness: the scale's bounds; position: the offset's bounds in model length units.
    #[serde(default)]
    pub range: Option<[f64; 2]>,
    /// Stiffness: which of p, q, r to scale (default all three).
    #[serde(default)]
    pub axes: Option<Vec<String>>,
    /// Position: "x", "y" or "z".
    #[serde(default)]
    pub coordinate: Option<String>,
    /// Catalogue: CSV of mounts (name, kp, kq, kr, rated_load, allowed_deflection), relative to
    /// the model file.
    #[serde(default)]
    pub catalogue: Option<String>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum ModesFile {
    Named(String),
    List(Vec<usize>),
}

#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum ClearanceFile {
    All(f64),
    Axes([f64; 3]),
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalFile {
    pub kind: String,
    #[serde(default)]
    pub mode: Option<usize>,
    #[serde(default)]
    pub modes: Option<ModesFile>,
    #[serde(default)]
    pub target_hz: Option<f64>,
    #[serde(default)]
    pub at_least_hz: Option<f64>,
    #[serde(default)]
    pub at_most_hz: Option<f64>,
    /// Band: a forbidden band [low, high] no mode may fall inside.
    #[serde(default)]
    pub outside_hz: Option<[f64; 2]>,
    /// Separation: the least ratio of adjacent frequencies.
    #[serde(default)]
    pub ratio: Option<f64>,
    /// Decoupling: x, y, z, rx, ry, rz or "all".
    #[serde(default)]
    pub dof: Option<String>,
    /// Rms: a named result, `rms.EXCITATION.POINT.QUANTITY.COMPONENT`.
    #[serde(default)]
    pub output: Option<String>,
    #[serde(default)]
    pub at_least: Option<f64>,
    #[serde(default)]
    pub at_most: Option<f64>,
    /// Objectives: "minimize" or "maximize" (each kind has a default).
    #[serde(default)]
    pub sense: Option<String>,
    #[serde(default)]
    pub weight: Option<f64>,
    /// "mean", "p95" or "p99" over the `[uncertainty]` samples.
    #[serde(default)]
    pub statistic: Option<String>,
    /// Sway and static_load: the isolators checked (default all).
    #[serde(default)]
    pub isolators: Option<Vec<String>>,
    /// Sway: clearance per isolator, one number or [p, q, r], model length units.
    #[serde(default)]
    pub clearance: Option<ClearanceFile>,
    /// Sway and static_load: the direction of gravity (default [0, 0, -1]).
    #[serde(default)]
    pub gravity: Option<[f64; 3]>,
    /// Static_load: the rated load of every checked mount, model force units.
    #[serde(default)]
    pub rated_load: Option<f64>,
}

impl GoalFile {
    /// The optional keys present, by name, for the per-kind check.
    pub fn given(&self) -> Vec<&'static str> {
        let keys = [
            ("mode", self.mode.is_some()),
            ("modes", self.modes.is_some()),
            ("target_hz", self.target_hz.is_some()),
            ("at_least_hz", self.at_least_hz.is_some()),
            ("at_most_hz", self.at_most_hz.is_some()),
            ("outside_hz", self.outside_hz.is_some()),
            ("ratio", self.ratio.is_some()),
            ("dof", self.dof.is_some()),
            ("output", self.output.is_some()),
            ("at_least", self.at_least.is_some()),
            ("at_most", self.at_most.is_some()),
            ("sense", self.sense.is_some()),
            ("weight", self.weight.is_some()),
            ("statistic", self.statistic.is_some()),
            ("isolators", self.isolators.is_some()),
            ("clearance", self.clearance.is_some()),
            ("gravity", self.gravity.is_some()),
            ("rated_load", self.rated_load.is_some()),
        ];
        keys.iter().filter(|(_, g)| *g).map(|(k, _)| *k).collect()
    }
}

impl VariableFile {
    /// The optional keys present, by name, for the per-kind check.
    pub fn given(&self) -> Vec<&'static str> {
        let keys = [
            ("isolators", !self.isolators.is_empty()),
            ("mirror", !self.mirror.is_empty()),
            ("axis", self.axis.is_some()),
            ("range_deg", self.range_deg.is_some()),
            ("range", self.range.is_some()),
            ("axes", self.axes.is_some()),
            ("coordinate", self.coordinate.is_some()),
            ("catalogue", self.catalogue.is_some()),
        ];
        keys.iter().filter(|(_, g)| *g).map(|(k, _)| *k).collect()
    }
}
