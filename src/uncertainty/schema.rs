//! The `[uncertainty]` section (its schema is the model file's,
//! `model::schema::uncertainty`) validated into a [`Study`]: every refusal names the key
//! (`uncertainty.parameter[2].cov`) and says what was expected.

use super::distribution::{Distribution, Spread};
use super::targets::{Target, Variable, expand};
use crate::error::{Error, Result};
use crate::model::Model;
pub use crate::model::schema::uncertainty::{LimitFile, ParameterFile, UncertaintyFile};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    MonteCarlo,
    Sobol,
}

/// A limit on one output: a sample violates it when its value is below `below` or above `above`.
#[derive(Debug, Clone, PartialEq)]
pub struct Limit {
    pub output: String,
    pub below: Option<f64>,
    pub above: Option<f64>,
}

/// The validated study.
#[derive(Debug, Clone)]
pub struct Study {
    pub samples: usize,
    pub seed: u64,
    pub method: Method,
    /// The parameters as the file wrote them (for the report), in file order.
    pub parameters: Vec<(Target, Distribution)>,
    /// The independent random variables: one per matched item, or one per parameter when shared.
    pub variables: Vec<Variable>,
    pub outputs: Option<Vec<String>>,
    pub limits: Vec<Limit>,
}

pub const DEFAULT_SAMPLES: usize = 2000;
pub const DEFAULT_SEED: u64 = 1;

impl Study {
    /// The model's `[uncertainty]` section, validated.
    pub fn of(model: &Model) -> Result<Study> {
        let file = model.uncertainty.as_ref().ok_or_else(|| {
            Error::model(
                &model.source.path,
                "uncertainty",
                "missing: give an [uncertainty] section with at least one [[uncertainty.parameter]]",
            )
        })?;
        Study::from_file(model, file)
    }

    pub fn from_file(model: &Model, file: &UncertaintyFile) -> Result<Study> {
        let path = &model.source.path;
        let err = |key: &str, message: String| Error::model(path, key, message);
        let method = match file.method.as_deref() {
            None | Some("monte-carlo") => Method::MonteCarlo,
            Some("sobol") => Method::Sobol,
            Some(other) => {
                return Err(err(
                    "uncertainty.method",
                    format!("expected \"monte-carlo\" or \"sobol\", found \"{other}\""),
                ));
            }
        };
        let samples = file.samples.unwrap_or(DEFAULT_SAMPLES);
        if samples < 2 {
            return Err(err(
                "uncertainty.samples",
                format!("expected at least 2 samples, found {samples}"),
            ));
        }
        if file.parameter.is_empty() {
            return Err(err(
                "uncertainty.parameter",
                "missing: give at least one [[uncertainty.parameter]]".into(),
            ));
        }
        let mut parameters = Vec::new();
        let mut variables = Vec::new();
        for (i, p) in file.parameter.iter().enumerate() {
            let key = format!("uncertainty.parameter[{i}]");
            let target =
                Target::parse(model, &p.target).map_err(|m| err(&format!("{key}.target"), m))?;
            let spread = Spread {
                cov: p.cov,
                std: p.std,
                tolerance: p.tolerance,
                bounds: p.bounds,
                truncate: p.truncate,
            };
            let distribution = Distribution::new(&p.distribution, &spread, target.field.is_scale())
                .map_err(|(field, m)| err(&format!("{key}.{field}"), m))?;
            variables.extend(expand(
                model,
                &target,
                &distribution,
                p.shared.unwrap_or(false),
            ));
            parameters.push((target, distribution));
        }
        let limits = file
            .limit
            .iter()
            .enumerate()
            .map(|(i, l)| {
                if l.below.is_none() && l.above.is_none() {
                    return Err(err(
                        &format!("uncertainty.limit[{i}]"),
                        "expected `below` or `above` (or both)".into(),
                    ));
                }
                Ok(Limit {
                    output: l.output.clone(),
                    below: l.below,
                    above: l.above,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Study {
            samples,
            seed: file.seed.unwrap_or(DEFAULT_SEED),
            method,
            parameters,
            variables,
            outputs: file.outputs.clone(),
            limits,
        })
    }
}
