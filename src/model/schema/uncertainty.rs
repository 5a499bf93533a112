//! The `[uncertainty]` section as written in the model file; the uncertainty study validates it
//! into a study.

use serde::Deserialize;

/// `[uncertainty]`; unknown keys are refused when the model loads.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UncertaintyFile {
    #[serde(default)]
    pub samples: Option<usize>,
    #[serde(default)]
    pub seed: Option<u64>,
    /// "monte-carlo" (default) or "sobol".
    #[serde(default)]
    pub method: Option<String>,
    #[serde(default)]
    pub parameter: Vec<ParameterFile>,
    /// Output names to track; default every frequency, RMS and deflection.
    #[serde(default)]
    pub outputs: Option<Vec<String>>,
    #[serde(default)]
    pub limit: Vec<LimitFile>,
}

/// `[[uncertainty.parameter]]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterFile {
    pub target: String,
    pub distribution: String,
    #[serde(default)]
    pub cov: Option<f64>,
    #[serde(default)]
    pub std: Option<f64>,
    #[serde(default)]
    pub tolerance: Option<f64>,
    #[serde(default)]
    pub bounds: Option<[f64; 2]>,
    #[serde(default)]
    pub truncate: Option<[f64; 2]>,
    #[serde(default)]
    pub shared: Option<bool>,
}

/// `[[uncertainty.limit]]`: the output must stay below `above`… or above `below`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitFile {
    pub output: String,
    #[serde(default)]
    pub below: Option<f64>,
    #[serde(default)]
    pub above: Option<f64>,
}
