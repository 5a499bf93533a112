//! `isoverify compare` (not built yet: issue 6).

use super::Outcome;
use crate::error::{Error, Result};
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
    /// Print JSON instead of tables
    #[arg(long)]
    pub json: bool,
}

pub fn run(_args: &Args) -> Result<Outcome> {
    Err(Error::Unsupported(
        "`isoverify compare` is not built yet".into(),
    ))
}
