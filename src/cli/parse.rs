//! `isoverify parse` (not built yet: issue 5).

use super::Outcome;
use crate::error::{Error, Result};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// An f06 (or NASTRAN-95 output) or punch file
    pub file: PathBuf,
    /// Print JSON instead of a summary
    #[arg(long)]
    pub json: bool,
    /// Name a punch file's bare XYPUNCH pairs from this f06's curve order
    #[arg(long, value_name = "F06")]
    pub curves_from: Option<PathBuf>,
    /// Report results even when the file carries a FATAL message
    #[arg(long)]
    pub allow_fatal: bool,
}

pub fn run(_args: &Args) -> Result<Outcome> {
    Err(Error::Unsupported("`isoverify parse` is not built yet".into()))
}
