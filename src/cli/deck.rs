//! `isoverify deck MODEL --dialect D --analysis A -o DIR`: writes the Nastran deck(s) and prints
//! the path of every file written, one per line.

use super::Outcome;
use crate::app::decks::{DeckRequest, decks};
use crate::error::Result;
use crate::model::Model;
use crate::nastran::Solver;
use crate::nastran::deck::{Analysis, BaseDrive, save};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML)
    pub model: PathBuf,
    /// Nastran dialect
    #[arg(long, value_enum)]
    pub dialect: Solver,
    /// Analysis
    #[arg(long, value_enum)]
    pub analysis: Analysis,
    /// Output directory
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: PathBuf,
    /// Write 8-character small-field cards (refused where a value would lose more than 1e-7)
    #[arg(long)]
    pub small_field: bool,
    /// MSC/NX random base drive (default: spcd)
    #[arg(long, value_enum, value_name = "KIND")]
    pub base_drive: Option<BaseDrive>,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let model = Model::load(&args.model)?;
    let request = DeckRequest::new(
        args.dialect,
        args.analysis,
        args.small_field,
        args.base_drive,
    );
    let decks = decks(&model, request)?;
    let written = save(&args.output, &decks.files)?;
    let stdout: String = written
        .iter()
        .map(|p| format!("{}\n", p.display()))
        .collect();
    Ok(Outcome::ok(stdout, decks.warnings))
}
