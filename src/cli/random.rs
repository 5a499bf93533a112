//! `isoverify random` (not built yet: issue 3).

use super::Outcome;
use crate::error::{Error, Result};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML)
    pub model: PathBuf,
    /// Print JSON instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write every PSD curve as CSV into this directory
    #[arg(long, value_name = "DIR")]
    pub psd_csv: Option<PathBuf>,
}

pub fn run(_args: &Args) -> Result<Outcome> {
    Err(Error::Unsupported("`isoverify random` is not built yet".into()))
}
