//! `isoverify verify` (not built yet: issue 6).

use super::Outcome;
use crate::error::{Error, Result};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML)
    pub model: PathBuf,
    /// Solver: mystran, nastran95 or msc
    #[arg(long)]
    pub solver: String,
    /// Solver executable (default: from ISOVERIFY_MYSTRAN / ISOVERIFY_NASTRAN95, or `nastran` on PATH for msc)
    #[arg(long, value_name = "PATH")]
    pub exe: Option<PathBuf>,
    /// NASTRAN-95 rigid formats (default: ../rf beside the exe, or ISOVERIFY_NASTRAN95_RF)
    #[arg(long, value_name = "DIR")]
    pub rfdir: Option<PathBuf>,
    /// Seconds a solver run may take
    #[arg(long, default_value_t = 600)]
    pub timeout: u64,
    /// Output directory
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: PathBuf,
}

pub fn run(_args: &Args) -> Result<Outcome> {
    Err(Error::Unsupported(
        "`isoverify verify` is not built yet".into(),
    ))
}
