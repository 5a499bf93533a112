//! A measured shaker test against the analysis driven by the measured input: `isoverify
//! correlate`.

use crate::correlate::plan::LoadedPlan;
use crate::correlate::report::{Json, junit, write};
use crate::correlate::{Correlation, Tolerances, correlate as correlate_plan};
use crate::error::Result;
use crate::model::Model;
use crate::report::json::summary;
use crate::solve::solve_modes;
use serde::{Serialize, Serializer};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone)]
pub struct CorrelateOptions {
    pub model: PathBuf,
    /// The test plan: the `[[control]]` input and the measured `[[channel]]`s.
    pub plan: PathBuf,
    /// A tolerance file or the preset test-analysis (None: test-analysis).
    pub tolerances: Option<String>,
    /// Where to write the report (Markdown, HTML, JSON, overlay PNGs), if anywhere.
    pub output: Option<PathBuf>,
    /// The command as the report's provenance names it.
    pub command: String,
}

/// The correlation and the report files written; serialises to `correlation.json` (and
/// `correlate --json`).
#[derive(Debug)]
pub struct Correlated {
    pub model: Model,
    pub correlation: Correlation,
    pub written: Vec<PathBuf>,
}

impl Serialize for Correlated {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        Json {
            model: summary(&self.model),
            correlation: &self.correlation,
        }
        .serialize(s)
    }
}

impl Correlated {
    pub fn exit_code(&self) -> u8 {
        super::exit_code(self.correlation.verdict)
    }

    /// Writes the checks as JUnit XML to `path`, one suite per channel; `command` names the run.
    pub fn write_junit(&mut self, path: &Path, command: &str) -> Result<()> {
        junit(command, &self.model, &self.correlation).write(path)?;
        self.written.push(path.to_path_buf());
        Ok(())
    }
}

pub fn correlate(options: &CorrelateOptions) -> Result<Correlated> {
    let model = Model::load(&options.model)?;
    let mut correlated = correlate_model(model, &options.plan, options.tolerances.as_deref())?;
    if let Some(dir) = &options.output {
        let command = format!("{} -o {}", options.command, dir.display());
        correlated.written = write(dir, &correlated.model, &correlated.correlation, &command)?;
    }
    Ok(correlated)
}

/// The correlation of a model already loaded (the GUI's page model, not a file) with the test
/// plan at `plan` and a tolerance file or preset; writes nothing.
pub fn correlate_model(model: Model, plan: &Path, tolerances: Option<&str>) -> Result<Correlated> {
    let tolerances = Tolerances::resolve(tolerances)?;
    let plan = LoadedPlan::load(plan)?;
    let modes = solve_modes(&model)?;
    let correlation = correlate_plan(&model, &modes, &plan, &tolerances)?;
    Ok(Correlated {
        model,
        correlation,
        written: Vec::new(),
    })
}
