//! `isoverify report MODEL FE_FILE... -o DIR`: the comparison as a report (Markdown, HTML,
//! JSON, PNG plots). Prints the files written; exit codes as `compare`.

use super::Outcome;
use super::compare::{Inputs, compared, exit_code};
use crate::error::Result;
use crate::report::write_report;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub inputs: Inputs,
    /// Output directory
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: PathBuf,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let c = compared(&args.inputs)?;
    let files: Vec<String> = args
        .inputs
        .fe_files
        .iter()
        .map(|p| p.display().to_string())
        .collect();
    let command = format!(
        "isoverify report {} {} -o {}",
        args.inputs.model.display(),
        files.join(" "),
        args.output.display()
    );
    let written = write_report(&args.output, &c.model, &c.native, &c.comparison, &command)?;
    Ok(Outcome {
        stdout: written
            .iter()
            .map(|p| format!("{}\n", p.display()))
            .collect(),
        warnings: c.comparison.warnings.clone(),
        exit: exit_code(&c.comparison),
    })
}
