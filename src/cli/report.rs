//! `isoverify report MODEL FE_FILE... -o DIR`: the comparison as a report (Markdown, HTML,
//! JSON, PNG plots), its title block from `--document FILE` or `document.toml` beside the
//! model. Prints the files written; exit codes as `compare`.

use super::Outcome;
use super::compare::Inputs;
use crate::app::compare::compare;
use crate::error::Result;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub inputs: Inputs,
    /// Output directory
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: PathBuf,
    /// The title block (id, revision, date, prepared, checked, approved) as TOML; default:
    /// document.toml beside the model, when there is one
    #[arg(long = "document", value_name = "FILE")]
    pub document: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let mut c = compare(&args.inputs.to_app())?;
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
    c.document = args.document.clone();
    c.write_report(&args.output, &command)?;
    Ok(Outcome {
        stdout: c
            .written
            .iter()
            .map(|p| format!("{}\n", p.display()))
            .collect(),
        stream: None,
        warnings: c.comparison.warnings.clone(),
        exit: c.exit_code(),
    })
}
