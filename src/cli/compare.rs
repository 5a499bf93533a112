//! `isoverify compare MODEL FE_FILE... [--tolerances FILE] [--cg-grid N] [--json]`

use super::{EXIT_OK, EXIT_OUT_OF_TOLERANCE, Outcome, summary, to_json};
use crate::compare::{Comparison, Request, Tolerances, Verdict, compare, load_files};
use crate::error::Result;
use crate::model::Model;
use crate::report::json::ComparisonJson;
use crate::report::tables::comparison_text;
use crate::solve::{Modes, solve_modes};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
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
    /// Print JSON instead of tables
    #[arg(long)]
    pub json: bool,
}

/// Everything a comparison produces, for `compare`, `report`, `verify` and `check`.
pub struct Compared {
    pub model: Model,
    pub native: Modes,
    pub comparison: Comparison,
}

/// Solves the model, reads the FE files and compares.
pub fn compared(
    model: &std::path::Path,
    fe_files: &[PathBuf],
    tolerances: Option<&str>,
    cg_grid: u32,
    excitation: Option<&str>,
) -> Result<Compared> {
    let model = Model::load(model)?;
    let native = solve_modes(&model)?;
    let files = load_files(fe_files)?;
    let comparison = compare(
        &model,
        &native,
        Request {
            files: &files,
            tolerances: Tolerances::resolve(tolerances)?,
            cg_grid,
            excitation,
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

pub fn run(args: &Args) -> Result<Outcome> {
    let c = compared(
        &args.model,
        &args.fe_files,
        args.tolerances.as_deref(),
        args.cg_grid,
        args.excitation.as_deref(),
    )?;
    let stdout = if args.json {
        to_json(&ComparisonJson {
            model: summary(&c.model),
            comparison: &c.comparison,
        })
    } else {
        comparison_text(&c.model, &c.native, &c.comparison)
    };
    Ok(Outcome {
        stdout,
        warnings: c.comparison.warnings.clone(),
        exit: exit_code(&c.comparison),
    })
}
