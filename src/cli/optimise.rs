//! `isoverify optimise MODEL -o DIR [--json] [--seed S] [--verify SOLVER [--exe PATH]]`: searches
//! the model's `[optimise]` section and writes DIR/model.toml (the optimised model), DIR/history.csv
//! and the report; `--verify` then runs `verify` on the optimised model into DIR/verify, the
//! solver found before the search starts. Exit 1 when a constraint cannot be met, 2 on bad input.

use super::{Outcome, to_json};
use crate::app::optimise::optimise;
use crate::app::verify::{Solver, VerifyOptions, locate, verify};
use crate::error::{Error, Result};
use crate::model::Model;
use crate::optimise::Problem;
use crate::report::console::wrote_lines;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML) with an [optimise] section
    pub model: PathBuf,
    /// Directory to write: model.toml, history.csv, report.md, report.html, PNGs
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: PathBuf,
    /// Print JSON instead of a summary
    #[arg(long)]
    pub json: bool,
    /// Seed of the search (overrides [optimise] seed)
    #[arg(long)]
    pub seed: Option<u64>,
    /// Run `verify` on the optimised model with this solver
    #[arg(long, value_name = "SOLVER", value_enum)]
    pub verify: Option<Solver>,
    /// The --verify solver's executable (default: ISOVERIFY_MYSTRAN / ISOVERIFY_NASTRAN95, else on PATH)
    #[arg(long, value_name = "PATH", requires = "verify")]
    pub exe: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let model = Model::load(&args.model)?;
    let mut problem = Problem::load(&args.model, &model)?;
    if let Some(seed) = args.seed {
        problem.seed = seed;
    }
    // A solver that cannot be started is refused before the search writes anything.
    let solver = match args.verify {
        Some(solver) => Some((solver, locate(solver, args.exe.as_deref())?)),
        None => None,
    };
    let progress = if std::io::stderr().is_terminal() {
        let bar = ProgressBar::new(problem.max_evaluations as u64);
        if let Ok(style) =
            ProgressStyle::with_template("optimise {bar:40} {pos}/{len} evaluations {elapsed}")
        {
            bar.set_style(style);
        }
        bar
    } else {
        ProgressBar::hidden()
    };
    let text = std::fs::read_to_string(&args.model).map_err(|e| Error::io(&args.model, e))?;
    let optimised = optimise(&args.model, &text, model, &problem, &args.output, &progress)?;
    progress.finish_and_clear();
    let stdout = if args.json {
        to_json(&optimised)
    } else {
        let summary: String = optimised.summary.iter().map(|s| format!("{s}\n")).collect();
        summary + &wrote_lines(&optimised.written)
    };
    let mut outcome = Outcome::ok(stdout, Vec::new());
    outcome.exit = optimised.exit_code();
    if let Some((solver, exe)) = solver {
        let options = VerifyOptions {
            exe: Some(exe),
            ..VerifyOptions::defaults(
                args.output.join("model.toml"),
                solver,
                verify_dir(&args.output),
            )
        };
        let verified = super::verify::outcome(&verify(&options)?);
        if !args.json {
            outcome.stdout.push_str(&verified.stdout);
        }
        outcome.warnings.extend(verified.warnings);
        outcome.exit = outcome.exit.max(verified.exit);
    }
    Ok(outcome)
}

/// The directory `verify` writes the case into.
pub fn verify_dir(output: &Path) -> PathBuf {
    output.join("verify")
}
