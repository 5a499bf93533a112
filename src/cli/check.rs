//! `isoverify check` (not built yet: issue 6).

use super::Outcome;
use crate::error::{Error, Result};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Case directory: model.toml, stored FE results, manifest
    pub case_dir: PathBuf,
}

pub fn run(_args: &Args) -> Result<Outcome> {
    Err(Error::Unsupported(
        "`isoverify check` is not built yet".into(),
    ))
}
