//! Monte Carlo statistics (and, with `method = "sobol"`, Sobol indices) of the model's
//! frequencies, RMS responses and 3σ isolator deflections over the `[uncertainty]` section's
//! tolerances: `isoverify uncertainty`, the GUI's `/api/uncertainty`. The same seed gives the
//! same bytes on any number of threads.

use crate::error::{Error, Result};
use crate::files::{csv_text, write_atomic};
use crate::model::Model;
use crate::progress::Progress;
use crate::report::json::{ModelSummary, summary};
use crate::uncertainty::distribution::truncation_note;
use crate::uncertainty::statistics::{Probability, Summary};
use crate::uncertainty::targets::Variable;
use crate::uncertainty::{self, Method, OutputKind, Results, Study, sobol};
use serde::{Serialize, Serializer};
use std::path::PathBuf;

/// The model's study with the command line's overrides: `samples` (at least 2), `seed`.
pub fn prepare(model: &Model, samples: Option<usize>, seed: Option<u64>) -> Result<Study> {
    let mut study = Study::of(model)?;
    if let Some(n) = samples {
        if n < 2 {
            return Err(Error::argument(
                "--samples",
                format!("expected at least 2, found {n}"),
            ));
        }
        study.samples = n;
    }
    if let Some(s) = seed {
        study.seed = s;
    }
    Ok(study)
}

/// Where a study runs and what it writes besides its result.
#[derive(Debug, Default, Clone)]
pub struct StudyOptions {
    /// Worker threads (0: one per core); the results do not depend on it.
    pub threads: usize,
    /// The report (report.md, report.html, histograms, tornado), if anywhere.
    pub output: Option<PathBuf>,
    /// Every run's draws and outputs as CSV, if anywhere.
    pub samples_csv: Option<PathBuf>,
}

/// A finished study and the report files written; serialises to what `uncertainty --json`
/// prints.
#[derive(Debug)]
pub struct Studied {
    pub model: Model,
    pub study: Study,
    pub results: Results,
    pub written: Vec<PathBuf>,
}

/// Runs `study` on `model`, counting its runs into `progress` (whose cancel stops it).
pub fn study(
    model: Model,
    study: Study,
    options: &StudyOptions,
    progress: &dyn Progress,
) -> Result<Studied> {
    let results = uncertainty::run(&model, &study, options.threads, progress)?;
    let mut written = Vec::new();
    if let Some(dir) = &options.output {
        written = crate::report::uncertainty::write(dir, &model, &study, &results)?;
    }
    if let Some(file) = &options.samples_csv {
        write_atomic(file, samples_csv(&study, &results)?.as_bytes())?;
        written.push(file.clone());
    }
    Ok(Studied {
        model,
        study,
        results,
        written,
    })
}

impl Serialize for Studied {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        json(&self.model, &self.study, &self.results).serialize(s)
    }
}

#[derive(Serialize)]
struct Json<'a> {
    model: ModelSummary<'a>,
    method: &'static str,
    samples: usize,
    seed: u64,
    /// Model evaluations in all.
    runs: usize,
    truncation: String,
    parameters: &'a [Variable],
    outputs: Vec<OutputJson<'a>>,
    limits: Vec<LimitJson<'a>>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    sensitivity: Vec<SensitivityJson<'a>>,
}

#[derive(Serialize)]
struct OutputJson<'a> {
    name: &'a str,
    #[serde(flatten)]
    kind: &'a OutputKind,
    nominal: f64,
    #[serde(flatten)]
    summary: &'a Summary,
}

#[derive(Serialize)]
struct LimitJson<'a> {
    output: &'a str,
    below: Option<f64>,
    above: Option<f64>,
    #[serde(flatten)]
    probability: &'a Probability,
}

#[derive(Serialize)]
struct SensitivityJson<'a> {
    output: &'a str,
    #[serde(flatten)]
    kind: &'a OutputKind,
    parameter: &'a str,
    #[serde(flatten)]
    index: &'a sobol::Index,
}

fn json<'a>(model: &'a Model, study: &'a Study, r: &'a Results) -> Json<'a> {
    Json {
        model: summary(model),
        method: match study.method {
            Method::MonteCarlo => "monte-carlo",
            Method::Sobol => "sobol",
        },
        samples: study.samples,
        seed: study.seed,
        runs: r.runs,
        truncation: truncation_note(),
        parameters: &study.variables,
        outputs: r
            .outputs
            .iter()
            .zip(&r.summaries)
            .map(|(o, summary)| OutputJson {
                name: &o.name,
                kind: &o.kind,
                nominal: o.nominal,
                summary,
            })
            .collect(),
        limits: study
            .limits
            .iter()
            .zip(&r.limits)
            .map(|(l, probability)| LimitJson {
                output: &l.output,
                below: l.below,
                above: l.above,
                probability,
            })
            .collect(),
        sensitivity: r
            .outputs
            .iter()
            .zip(&r.sensitivity)
            .flat_map(|(o, indices)| {
                study
                    .variables
                    .iter()
                    .zip(indices)
                    .map(move |(v, index)| SensitivityJson {
                        output: &o.name,
                        kind: &o.kind,
                        parameter: &v.parameter,
                        index,
                    })
            })
            .collect(),
    }
}

/// One row per Monte Carlo sample: its index, the draws, then the outputs.
fn samples_csv(study: &Study, r: &Results) -> Result<String> {
    let header: Vec<String> = std::iter::once("sample".to_string())
        .chain(study.variables.iter().map(|v| v.parameter.clone()))
        .chain(r.outputs.iter().map(|o| o.name.clone()))
        .collect();
    let k = study.variables.len();
    let outputs = r.outputs.len();
    let rows = r.draws.chunks(k).zip(r.values.chunks(outputs)).enumerate();
    csv_text(
        &header,
        rows.map(|(i, (x, y))| {
            std::iter::once(i.to_string())
                .chain(x.iter().chain(y).map(|v| format!("{v:e}")))
                .collect()
        }),
    )
}
