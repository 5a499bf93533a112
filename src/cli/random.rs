//! `isoverify random MODEL [--json] [--psd-csv DIR] [--uff DIR]`; the files are described in
//! [`crate::app::random`].

use super::{Outcome, to_json};
use crate::app::random::{RandomOptions, random};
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
    /// Write every PSD curve as CSV into this directory (one file per excitation)
    #[arg(long, value_name = "DIR")]
    pub psd_csv: Option<PathBuf>,
    /// Write every PSD curve as UFF dataset 58 into this directory (one file per excitation),
    /// for a test lab's software
    #[arg(long, value_name = "DIR")]
    pub uff: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let options = RandomOptions {
        psd_csv: args.psd_csv.clone(),
        uff: args.uff.clone(),
    };
    let r = random(Model::load(&args.model)?, &options)?;
    let stdout = if args.json {
        to_json(&r)
    } else {
        console::random_table(&r.model, &r.solution) + &console::wrote_lines(&r.written)
    };
    Ok(Outcome::ok(stdout, r.warnings()))
}
