//! `isoverify report MODEL FE_FILE... -o DIR`: the comparison as a report (Markdown, HTML,
//! JSON, PNG plots).

use super::Outcome;
use super::compare::{compared, exit_code};
use crate::error::Result;
use crate::report::write_report;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML)
    pub model: PathBuf,
    /// FE result files (f06, punch)
    #[arg(required = true)]
    pub fe_files: Vec<PathBuf>,
    /// Output directory
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: PathBuf,
    /// Tolerance file (TOML) or preset name: identical-model (default) or test-analysis
    #[arg(long, value_name = "FILE")]
    pub tolerances: Option<String>,
    /// FE grid at the CG
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub cg_grid: u32,
    /// The model's excitation the FE PSD curves belong to (default: the first)
    #[arg(long, value_name = "NAME")]
    pub excitation: Option<String>,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let c = compared(
        &args.model,
        &args.fe_files,
        args.tolerances.as_deref(),
        args.cg_grid,
        args.excitation.as_deref(),
    )?;
    let files: Vec<String> = args
        .fe_files
        .iter()
        .map(|p| p.display().to_string())
        .collect();
    let command = format!(
        "isoverify report {} {} -o {}",
        args.model.display(),
        files.join(" "),
        args.output.display()
    );
    let written = write_report(&args.output, &c.model, &c.native, &c.comparison, &command)?;
    let stdout: String = written
        .iter()
        .map(|p| format!("{}\n", p.display()))
        .collect();
    Ok(Outcome {
        stdout,
        warnings: c.comparison.warnings.clone(),
        exit: exit_code(&c.comparison),
    })
}
