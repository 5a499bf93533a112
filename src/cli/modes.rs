//! `isoverify modes MODEL [--json]`

use super::{ModelSummary, Outcome, summary, to_json};
use crate::error::Result;
use crate::model::Model;
use crate::report::console;
use crate::solve::{Modes, solve_modes};
use serde::Serialize;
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
    let model = Model::load(&args.model)?;
    let modes = solve_modes(&model)?;
    let stdout = if args.json {
        json(&model, &modes)
    } else {
        console::modes_table(&model, &modes)
    };
    Ok(Outcome::ok(stdout, modes.warnings.clone()))
}

/// What `modes --json` prints (also the web API's answer).
pub fn json(model: &Model, modes: &Modes) -> String {
    #[derive(Serialize)]
    struct Out<'a> {
        model: ModelSummary<'a>,
        #[serde(flatten)]
        modes: &'a Modes,
    }
    to_json(&Out {
        model: summary(model),
        modes,
    })
}
