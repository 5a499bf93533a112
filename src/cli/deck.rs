//! `isoverify deck MODEL --dialect D --analysis A -o DIR`: writes the Nastran deck(s) and prints
//! the path of every file written, one per line.

use super::Outcome;
use crate::app::decks::{DeckRequest, decks};
use crate::error::Result;
use crate::model::Model;
use crate::nastran::deck::save;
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

pub fn run(args: &Args) -> Result<Outcome> {
    let model = Model::load(&args.model)?;
    let request = DeckRequest::from_names(
        &args.dialect,
        &args.analysis,
        args.small_field,
        args.base_drive.as_deref(),
    )?;
    let decks = decks(&model, request)?;
    let written = save(&args.output, &decks.files)?;
    let stdout: String = written
        .iter()
        .map(|p| format!("{}\n", p.display()))
        .collect();
    Ok(Outcome::ok(stdout, decks.warnings))
}
