//! FE results against the native solution: `isoverify compare`, `report` and `check`, and what
//! `verify` shares with them.

use crate::compare::case::{MODEL, Manifest, TOLERANCES};
use crate::compare::{
    Comparison, FeFile, Request, Tolerances, compare as compare_files, load_files,
};
use crate::error::Result;
use crate::model::Model;
use crate::report::json::ComparisonJson;
use crate::report::junit::JUnit;
use crate::report::write_report;
use crate::solve::{Modes, solve_modes};
use serde::{Serialize, Serializer};
use std::path::{Path, PathBuf};

/// The inputs of a comparison of FE files.
#[derive(Debug, Clone)]
pub struct CompareInputs {
    pub model: PathBuf,
    pub fe_files: Vec<PathBuf>,
    /// A tolerance file or preset name; None: identical-model.
    pub tolerances: Option<String>,
    /// The FE grid at the CG.
    pub cg_grid: u32,
    /// The model's excitation the FE PSD curves belong to; None: the first.
    pub excitation: Option<String>,
}

/// Everything a comparison produces, and the report files written of it; serialises to
/// `comparison.json` (and `compare --json`).
#[derive(Debug)]
pub struct Compared {
    pub model: Model,
    pub native: Modes,
    pub comparison: Comparison,
    /// The report's files, once [`Compared::write_report`] has written them.
    pub written: Vec<PathBuf>,
    /// The report's title block (`--document`); None: `document.toml` in the case folder.
    pub document: Option<PathBuf>,
}

impl Serialize for Compared {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        ComparisonJson {
            model: crate::report::json::summary(&self.model),
            comparison: &self.comparison,
        }
        .serialize(s)
    }
}

impl Compared {
    /// Compares `files` with the model's native solution.
    pub fn of(model: Model, native: Modes, request: Request) -> Result<Compared> {
        let comparison = compare_files(&model, &native, request)?;
        Ok(Compared {
            model,
            native,
            comparison,
            written: Vec::new(),
            document: None,
        })
    }

    /// The verdict as the exit code.
    pub fn exit_code(&self) -> u8 {
        super::exit_code(self.comparison.verdict)
    }

    /// The native solution's warnings, then the comparison's.
    pub fn warnings(&self) -> Vec<String> {
        let mut warnings = self.native.warnings.clone();
        warnings.extend(self.comparison.warnings.iter().cloned());
        warnings
    }

    /// Writes the checks as JUnit XML to `path`, one suite per FE file; `command` names the run.
    pub fn write_junit(&mut self, path: &Path, command: &str) -> Result<()> {
        JUnit::of_comparison(command, &self.model, &self.comparison).write(path)?;
        self.written.push(path.to_path_buf());
        Ok(())
    }

    /// Writes the report (Markdown, HTML, JSON, plots) into `dir`; `command` is its provenance.
    pub fn write_report(&mut self, dir: &Path, command: &str) -> Result<()> {
        let written = write_report(
            dir,
            &self.model,
            &self.native,
            &self.comparison,
            command,
            self.document.as_deref(),
        )?;
        self.written.extend(written);
        Ok(())
    }
}

/// Solves the model, reads the FE files and compares.
pub fn compare(inputs: &CompareInputs) -> Result<Compared> {
    let model = Model::load(&inputs.model)?;
    let native = solve_modes(&model)?;
    let files = load_files(&inputs.fe_files)?;
    let request = Request {
        files: &files,
        tolerances: Tolerances::resolve(inputs.tolerances.as_deref())?,
        cg_grid: inputs.cg_grid,
        excitation: inputs.excitation.as_deref(),
    };
    Compared::of(model, native, request)
}

/// Re-solves a stored case's model natively and compares it with the case's FE results, after
/// checking the manifest's sha256 (the regression check a CI pipeline runs).
pub fn check(case: &Path) -> Result<Compared> {
    let manifest = Manifest::load(case)?;
    let files: Vec<FeFile> = manifest.verified_files(case)?;
    let model = Model::load(&case.join(MODEL))?;
    let native = solve_modes(&model)?;
    let tolerance_file = case.join(TOLERANCES);
    let tolerances = if tolerance_file.exists() {
        Tolerances::load(&tolerance_file)?
    } else {
        Tolerances::identical_model()
    };
    Compared::of(model, native, Request::case(&files, tolerances))
}
