//! `isoverify qualify [-o DIR] [--solver mystran|nastran95]... [--corpus DIR] [--require-all]
//! [--json]`: the tool's own qualification kit. Exit 0 when every requirement that ran passed
//! (and, with `--require-all`, every one ran), 1 otherwise, 2 on an error.

use super::{Outcome, to_json};
use crate::app::qualify::{QualifyOptions, qualify};
use crate::app::verify::Solver;
use crate::error::Result;
use crate::qualify::document::markdown;
use crate::report::console::wrote_lines;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Directory for qualification.md/.html/.json, junit.xml and the cases' inputs
    #[arg(
        short = 'o',
        long = "output",
        value_name = "DIR",
        default_value = "qualification"
    )]
    pub output: PathBuf,
    /// A solver for the round-trip cases (repeat for both): mystran or nastran95; its
    /// executable as `verify` finds it (ISOVERIFY_MYSTRAN, ISOVERIFY_NASTRAN95, else PATH)
    #[arg(long, value_name = "SOLVER")]
    pub solver: Vec<String>,
    /// The FE corpus to read (default: ISOVERIFY_FE_CORPUS)
    #[arg(long, value_name = "DIR")]
    pub corpus: Option<PathBuf>,
    /// A requirement not run (no solver, no corpus) fails the kit
    #[arg(long)]
    pub require_all: bool,
    /// The title block's document.toml (id, revision, date, prepared, checked, approved)
    #[arg(long, value_name = "FILE")]
    pub document: Option<PathBuf>,
    /// Print qualification.json instead of the Markdown
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let mut command = format!("isoverify qualify -o {}", args.output.display());
    for s in &args.solver {
        command.push_str(&format!(" --solver {s}"));
    }
    if args.require_all {
        command.push_str(" --require-all");
    }
    if let Some(d) = &args.document {
        command.push_str(&format!(" --document {}", d.display()));
    }
    let solvers = args
        .solver
        .iter()
        .map(|s| Solver::parse(s))
        .collect::<Result<Vec<_>>>()?;
    let q = qualify(&QualifyOptions {
        output: args.output.clone(),
        solvers,
        corpus: args
            .corpus
            .clone()
            .or_else(|| std::env::var_os("ISOVERIFY_FE_CORPUS").map(PathBuf::from)),
        require_all: args.require_all,
        command: command.clone(),
        document: args.document.clone(),
    })?;
    let stdout = if args.json {
        to_json(&q)
    } else {
        let mut text = markdown(&q.qualification, &command);
        text.push_str(&wrote_lines(&q.written));
        text
    };
    Ok(Outcome {
        stdout,
        stream: None,
        warnings: Vec::new(),
        exit: q.exit_code(),
    })
}
