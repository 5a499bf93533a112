//! `isoverify verify MODEL --solver mystran|nastran95|msc [--analysis A] [--exe PATH] -o DIR`: writes the decks,
//! runs the solver, stores its output as a case (model, results, manifest), compares and
//! reports.

use super::Outcome;
use super::compare::tables;
use crate::app::verify::{Solver, Verified, VerifyOptions, command, verify};
use crate::error::Result;
use crate::nastran::deck::Analysis;
use crate::report::console::wrote_lines;
use std::path::PathBuf;
use std::time::Duration;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML)
    pub model: PathBuf,
    /// Solver
    #[arg(long, value_enum)]
    pub solver: Solver,
    /// One analysis (default: every analysis the model asks for that the solver can do)
    #[arg(long, value_enum)]
    pub analysis: Option<Analysis>,
    /// Solver executable (default: ISOVERIFY_MYSTRAN / ISOVERIFY_NASTRAN95, else `mystran`, `nastrn` or `nastran` on PATH)
    #[arg(long, value_name = "PATH")]
    pub exe: Option<PathBuf>,
    /// NASTRAN-95 rigid formats (default: ISOVERIFY_NASTRAN95_RF, else ../rf beside the exe)
    #[arg(long, value_name = "DIR")]
    pub rfdir: Option<PathBuf>,
    /// Seconds a solver run may take
    #[arg(long, default_value_t = 600)]
    pub timeout: u64,
    /// Tolerance file (TOML) or preset name: identical-model (default) or test-analysis
    #[arg(long, value_name = "FILE")]
    pub tolerances: Option<String>,
    /// Case directory to write: model.toml, decks and results per solver, manifest.toml
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: PathBuf,
    /// Also write the checks as JUnit XML (one suite per FE file), on a pass and on a failure
    #[arg(long, value_name = "FILE")]
    pub junit: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let options = VerifyOptions {
        model: args.model.clone(),
        solver: args.solver,
        exe: args.exe.clone(),
        rfdir: args.rfdir.clone(),
        timeout: Duration::from_secs(args.timeout),
        tolerances: args.tolerances.clone(),
        output: args.output.clone(),
        analysis: args.analysis,
    };
    let mut verified = verify(&options)?;
    if let Some(path) = &args.junit {
        verified.compared.write_junit(path, &command(&options))?;
    }
    Ok(outcome(&verified))
}

/// The comparison's tables and the report's files, every warning, the verdict's exit code.
pub fn outcome(v: &Verified) -> Outcome {
    let mut stdout = tables(&v.compared);
    stdout.push_str(&wrote_lines(&v.compared.written));
    Outcome {
        stdout,
        stream: None,
        warnings: v.warnings(),
        exit: v.compared.exit_code(),
    }
}
