//! `isoverify compare MODEL FE_FILE... [--tolerances FILE] [--cg-grid N] [--json]`, and what
//! `report`, `verify` and `check` share with it.

use super::{Outcome, to_json};
use crate::app::compare::{CompareInputs, Compared, compare};
use crate::error::Result;
use crate::report::console::wrote_lines;
use crate::report::tables::comparison_text;
use std::path::PathBuf;

/// The inputs of a comparison, shared by `compare` and `report`.
#[derive(Debug, clap::Args)]
pub struct Inputs {
    /// Model file (TOML)
    pub model: PathBuf,
    /// FE result files (f06, punch, OP2)
    #[arg(required = true)]
    pub fe_files: Vec<PathBuf>,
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

impl Inputs {
    pub fn to_app(&self) -> CompareInputs {
        CompareInputs {
            model: self.model.clone(),
            fe_files: self.fe_files.clone(),
            tolerances: self.tolerances.clone(),
            cg_grid: self.cg_grid,
            excitation: self.excitation.clone(),
        }
    }
}

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub inputs: Inputs,
    /// Print JSON instead of tables
    #[arg(long)]
    pub json: bool,
    /// Also write the checks as JUnit XML (one suite per FE file), on a pass and on a failure
    #[arg(long, value_name = "FILE")]
    pub junit: Option<PathBuf>,
}

/// `text` (the comparison's tables or summary), then the report's files; the native solution's
/// and the comparison's warnings; the verdict's exit code.
pub fn outcome(c: &Compared, mut text: String) -> Outcome {
    text.push_str(&wrote_lines(&c.written));
    Outcome {
        stdout: text,
        stream: None,
        warnings: c.warnings(),
        exit: c.exit_code(),
    }
}

/// The comparison's tables for the terminal.
pub fn tables(c: &Compared) -> String {
    comparison_text(&c.model, &c.native, &c.comparison)
}

pub fn run(args: &Args) -> Result<Outcome> {
    let mut c = compare(&args.inputs.to_app())?;
    if let Some(path) = &args.junit {
        let i = &args.inputs;
        let files: Vec<String> = i.fe_files.iter().map(|f| f.display().to_string()).collect();
        let command = format!(
            "isoverify compare {} {}",
            i.model.display(),
            files.join(" ")
        );
        c.write_junit(path, &command)?;
    }
    if !args.json {
        return Ok(outcome(&c, tables(&c)));
    }
    Ok(Outcome {
        stdout: to_json(&c),
        stream: None,
        warnings: c.comparison.warnings.clone(),
        exit: c.exit_code(),
    })
}
