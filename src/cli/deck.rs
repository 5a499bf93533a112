//! `isoverify deck MODEL --dialect D --analysis A -o DIR`: writes the Nastran deck(s) and prints
//! the path of every file written, one per line.

use super::Outcome;
use crate::error::Result;
use crate::model::Model;
use crate::nastran::deck::field::FieldWidth;
use crate::nastran::deck::{
    Analysis, BaseDrive, DeckFile, DeckOptions, Dialect, save, write_decks,
};
use crate::solve::solve_modes;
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
    let (decks, warnings) = decks(&model, args)?;
    let written = save(&args.output, &decks)?;
    let stdout: String = written
        .iter()
        .map(|p| format!("{}\n", p.display()))
        .collect();
    Ok(Outcome::ok(stdout, warnings))
}

/// The decks `args` asks for, in memory (the web API's deck endpoint too), with the modal
/// solution's warnings. Every deck is built before any is written, so a refusal leaves the
/// output directory untouched.
pub fn decks(model: &Model, args: &Args) -> Result<(Vec<DeckFile>, Vec<String>)> {
    let dialect = Dialect::parse(&args.dialect)?;
    let options = DeckOptions {
        analysis: Analysis::parse(&args.analysis)?,
        width: if args.small_field {
            FieldWidth::Small
        } else {
            FieldWidth::Large
        },
        base_drive: args
            .base_drive
            .as_deref()
            .map(BaseDrive::parse)
            .transpose()?,
    };
    let modes = solve_modes(model)?;
    let decks = write_decks(model, &modes, dialect, options)?;
    Ok((decks, modes.warnings))
}
