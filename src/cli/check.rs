//! `isoverify check CASE_DIR [-o DIR] [--summary|--full]`: re-solves the case's model natively and compares it with
//! the FE results stored in the case, after checking the manifest's sha256. This is the
//! regression check a CI pipeline runs: on a terminal it prints every table, into a log (stdout
//! not a terminal) the summary.

use super::Outcome;
use super::compare::Compared;
use crate::compare::case::{MODEL, Manifest, TOLERANCES};
use crate::compare::{Request, Tolerances, compare};
use crate::error::Result;
use crate::model::Model;
use crate::report::console::comparison_summary;
use crate::solve::solve_modes;
use std::io::IsTerminal;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Case directory: model.toml, stored FE results, manifest.toml, optional tolerances.toml
    pub case_dir: PathBuf,
    /// Also write the report into this directory
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: Option<PathBuf>,
    /// Print the verdict, the worst value per check kind and the failing checks (the default
    /// when stdout is not a terminal)
    #[arg(long, conflicts_with = "full")]
    pub summary: bool,
    /// Print every table (the default on a terminal)
    #[arg(long)]
    pub full: bool,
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
    let summary = args.summary || (!args.full && !std::io::stdout().is_terminal());
    let compared = Compared {
        model,
        native,
        comparison,
    };
    if summary {
        let text = comparison_summary(&compared.model, &compared.comparison);
        compared.outcome_with(text, args.output.as_deref(), &command)
    } else {
        compared.outcome(args.output.as_deref(), &command)
    }
}
