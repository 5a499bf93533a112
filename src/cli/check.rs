//! `isoverify check CASE_DIR [-o DIR]`: re-solves the case's model natively and compares it with
//! the FE results stored in the case, after checking the manifest's sha256. This is the
//! regression check a CI pipeline runs.

use super::Outcome;
use super::compare::Compared;
use crate::compare::case::{MODEL, Manifest, TOLERANCES};
use crate::compare::{Request, Tolerances, compare};
use crate::error::Result;
use crate::model::Model;
use crate::solve::solve_modes;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Case directory: model.toml, stored FE results, manifest.toml, optional tolerances.toml
    pub case_dir: PathBuf,
    /// Also write the report into this directory
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let case = &args.case_dir;
    let manifest = Manifest::load(case)?;
    let files = manifest.verified_files(case)?;
    let model = Model::load(&case.join(MODEL))?;
    let native = solve_modes(&model)?;
    let tolerance_file = case.join(TOLERANCES);
    let tolerances = if tolerance_file.exists() {
        Tolerances::load(&tolerance_file)?
    } else {
        Tolerances::identical_model()
    };
    let comparison = compare(&model, &native, Request::case(&files, tolerances))?;
    let command = format!("isoverify check {}", case.display());
    Compared {
        model,
        native,
        comparison,
    }
    .outcome(args.output.as_deref(), &command)
}
