//! `isoverify deck` (not built yet: issue 4).

use super::Outcome;
use crate::error::{Error, Result};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML)
    pub model: PathBuf,
    /// Nastran dialect: msc, mystran or nastran95
    #[arg(long)]
    pub dialect: String,
    /// Analysis: modes or random
    #[arg(long)]
    pub analysis: String,
    /// Output directory
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: PathBuf,
    /// Write 8-character small-field cards (refused where a value would lose more than 1e-7)
    #[arg(long)]
    pub small_field: bool,
    /// MSC/NX random base drive: spcd (default) or large-mass
    #[arg(long, value_name = "KIND")]
    pub base_drive: Option<String>,
}

pub fn run(_args: &Args) -> Result<Outcome> {
    Err(Error::Unsupported("`isoverify deck` is not built yet".into()))
}
