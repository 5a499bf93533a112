//! `isoverify correlate MODEL TESTPLAN.toml [--tolerances FILE|test-analysis] [--json] [-o DIR]`:
//! the measured shaker test against the analysis driven by the measured input. Exit 0 when
//! every channel is within tolerance, 1 when one is not, 2 on bad input.

use super::{Outcome, to_json};
use crate::app::correlate::{CorrelateOptions, correlate};
use crate::correlate::report::markdown;
use crate::error::Result;
use crate::report::console::wrote_lines;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML)
    pub model: PathBuf,
    // The help as an attribute: rustdoc would read the TOML table names as links.
    #[arg(help = "Test plan (TOML): the [[control]] input and the measured [[channel]]s")]
    pub plan: PathBuf,
    /// Tolerance file (TOML) or the preset test-analysis (default)
    #[arg(long, value_name = "FILE")]
    pub tolerances: Option<String>,
    /// Print JSON instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write the correlation report (Markdown, HTML, JSON, overlay PNGs) into this directory
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: Option<PathBuf>,
    /// Also write the checks as JUnit XML (one suite per channel), on a pass and on a failure
    #[arg(long, value_name = "FILE")]
    pub junit: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let mut command = format!(
        "isoverify correlate {} {}",
        args.model.display(),
        args.plan.display()
    );
    if let Some(t) = &args.tolerances {
        command.push_str(&format!(" --tolerances {t}"));
    }
    let mut c = correlate(&CorrelateOptions {
        model: args.model.clone(),
        plan: args.plan.clone(),
        tolerances: args.tolerances.clone(),
        output: args.output.clone(),
        command: command.clone(),
    })?;
    if let Some(path) = &args.junit {
        c.write_junit(path, &command)?;
    }
    let stdout = if args.json {
        to_json(&c)
    } else {
        let mut text = markdown(&c.model, &c.correlation, &command);
        text.push_str(&wrote_lines(&c.written));
        text
    };
    Ok(Outcome {
        stdout,
        stream: None,
        warnings: c.correlation.warnings.clone(),
        exit: c.exit_code(),
    })
}
