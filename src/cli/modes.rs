//! `isoverify modes MODEL [--json]`

use super::{Outcome, to_json};
use crate::app::modes::modes;
use crate::error::Result;
use crate::model::Model;
use crate::report::console;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML)
    pub model: PathBuf,
    /// Print JSON instead of tables
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let m = modes(Model::load(&args.model)?)?;
    let stdout = if args.json {
        to_json(&m)
    } else {
        console::modes_table(&m.model, &m.modes)
    };
    Ok(Outcome::ok(stdout, m.modes.warnings.clone()))
}
