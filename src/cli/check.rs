//! `isoverify check CASE_DIR [-o DIR] [--summary|--full]`: re-solves the case's model natively and compares it with
//! the FE results stored in the case, after checking the manifest's sha256. This is the
//! regression check a CI pipeline runs: on a terminal it prints every table, into a log (stdout
//! not a terminal) the summary.

use super::Outcome;
use super::compare::{outcome, tables};
use crate::app::compare::check;
use crate::error::Result;
use crate::report::console::comparison_summary;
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
    /// Also write the checks as JUnit XML (one suite per FE file), on a pass and on a failure
    #[arg(long, value_name = "FILE")]
    pub junit: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let mut c = check(&args.case_dir)?;
    let summary = args.summary || (!args.full && !std::io::stdout().is_terminal());
    let text = if summary {
        comparison_summary(&c.model, &c.comparison)
    } else {
        tables(&c)
    };
    let command = format!("isoverify check {}", args.case_dir.display());
    if let Some(dir) = &args.output {
        c.write_report(dir, &command)?;
    }
    if let Some(path) = &args.junit {
        c.write_junit(path, &command)?;
    }
    Ok(outcome(&c, text))
}
