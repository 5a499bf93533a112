//! `isoverify compare MODEL FE_FILE... [--tolerances FILE] [--cg-grid N] [--json]`, and what
//! `report`, `verify` and `check` share with it.

use super::{EXIT_OK, EXIT_OUT_OF_TOLERANCE, Outcome, summary, to_json};
use crate::compare::{Comparison, Request, Tolerances, Verdict, compare, load_files};
use crate::error::Result;
use crate::model::Model;
use crate::report::json::ComparisonJson;
use crate::report::tables::comparison_text;
use crate::report::write_report;
use crate::solve::{Modes, solve_modes};
use std::path::{Path, PathBuf};

/// The inputs of a comparison, shared by `compare` and `report`.
#[derive(Debug, clap::Args)]
pub struct Inputs {
    /// Model file (TOML)
    pub model: PathBuf,
    /// FE result files (f06, punch)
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

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub inputs: Inputs,
    /// Print JSON instead of tables
    #[arg(long)]
    pub json: bool,
}

/// Everything a comparison produces.
pub struct Compared {
    pub model: Model,
    pub native: Modes,
    pub comparison: Comparison,
}

/// Solves the model, reads the FE files and compares.
pub fn compared(inputs: &Inputs) -> Result<Compared> {
    let model = Model::load(&inputs.model)?;
    let native = solve_modes(&model)?;
    let files = load_files(&inputs.fe_files)?;
    let comparison = compare(
        &model,
        &native,
        Request {
            files: &files,
            tolerances: Tolerances::resolve(inputs.tolerances.as_deref())?,
            cg_grid: inputs.cg_grid,
            excitation: inputs.excitation.as_deref(),
        },
    )?;
    Ok(Compared {
        model,
        native,
        comparison,
    })
}

pub fn exit_code(c: &Comparison) -> u8 {
    match c.verdict {
        Verdict::Pass => EXIT_OK,
        Verdict::Fail => EXIT_OUT_OF_TOLERANCE,
    }
}

impl Compared {
    /// The comparison's tables for the terminal, the report written into `report_dir` when
    /// given (its files listed after the tables), the warnings, and the verdict's exit code.
    pub fn outcome(&self, report_dir: Option<&Path>, command: &str) -> Result<Outcome> {
        let tables = comparison_text(&self.model, &self.native, &self.comparison);
        self.outcome_with(tables, report_dir, command)
    }

    /// As [`Compared::outcome`], with `stdout` in place of the tables.
    pub fn outcome_with(
        &self,
        mut stdout: String,
        report_dir: Option<&Path>,
        command: &str,
    ) -> Result<Outcome> {
        if let Some(dir) = report_dir {
            for p in write_report(dir, &self.model, &self.native, &self.comparison, command)? {
                stdout.push_str(&format!("wrote {}\n", p.display()));
            }
        }
        let mut warnings = self.native.warnings.clone();
        warnings.extend(self.comparison.warnings.iter().cloned());
        Ok(Outcome {
            stdout,
            warnings,
            exit: exit_code(&self.comparison),
        })
    }
}

pub fn run(args: &Args) -> Result<Outcome> {
    let c = compared(&args.inputs)?;
    if !args.json {
        return c.outcome(None, "");
    }
    Ok(Outcome {
        stdout: to_json(&ComparisonJson {
            model: summary(&c.model),
            comparison: &c.comparison,
        }),
        warnings: c.comparison.warnings.clone(),
        exit: exit_code(&c.comparison),
    })
}
