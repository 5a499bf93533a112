//! `isoverify shock MODEL [--json] [-o DIR]`: shock pulses, SRS and sustained loads with the
//! isolators' margins ([`crate::app::shock`]). Exit code 0 when every margin is positive, 1 when
//! one is negative, 2 on bad input.

use super::{Outcome, to_json};
use crate::app::shock::{ShockOptions, shock};
use crate::error::Result;
use crate::model::Model;
use crate::report::console::wrote_lines;
use crate::report::shock::shock_text;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    // The help as an attribute: rustdoc would read the TOML table names as links.
    #[arg(help = "Model file (TOML) with [[shock]] and/or [[sustained]]")]
    pub model: PathBuf,
    /// Print JSON instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write the report (report.md, report.html, time-history and SRS plots) into this directory
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let mut command = format!("isoverify shock {}", args.model.display());
    if let Some(dir) = &args.output {
        command.push_str(&format!(" -o {}", dir.display()));
    }
    let options = ShockOptions {
        report: args.output.clone(),
        command,
    };
    let r = shock(Model::load(&args.model)?, &options)?;
    let mut stdout = if args.json {
        to_json(&r)
    } else {
        shock_text(&r.report_input())
    };
    if !args.json && !r.written.is_empty() {
        stdout.push_str(&wrote_lines(&r.written));
    }
    Ok(Outcome {
        stdout,
        stream: None,
        warnings: r.warnings(),
        exit: r.exit_code(),
    })
}
