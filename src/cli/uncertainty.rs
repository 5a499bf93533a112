//! `isoverify uncertainty MODEL [--samples N] [--seed S] [--threads T] [--json] [-o DIR]
//! [--samples-csv FILE]`
//!
//! Monte Carlo statistics (and, with `method = "sobol"`, Sobol indices) of the model's
//! frequencies, RMS responses and 3σ isolator deflections over the `[uncertainty]` section's
//! tolerances. The same seed gives the same bytes on any number of threads.

use super::{Outcome, to_json};
use crate::app;
use crate::app::uncertainty::{StudyOptions, prepare};
use crate::error::Result;
use crate::model::Model;
use crate::report::console::wrote_lines;
use crate::uncertainty::distribution::truncation_note;
use crate::uncertainty::{self, Results, Study};
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML) with an [uncertainty] section
    pub model: PathBuf,
    /// Monte Carlo draws (Sobol: the base sample size N); overrides the model's `samples`
    #[arg(long)]
    pub samples: Option<usize>,
    /// Random seed; overrides the model's `seed`
    #[arg(long)]
    pub seed: Option<u64>,
    /// Worker threads (default: one per core); the results do not depend on it
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Print JSON instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write the uncertainty report (report.md, report.html, histograms, tornado) into DIR
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: Option<PathBuf>,
    /// Write every run's draws and outputs as CSV
    #[arg(long, value_name = "FILE")]
    pub samples_csv: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let model = Model::load(&args.model)?;
    let study = prepare(&model, args.samples, args.seed)?;
    let bar = progress_bar(uncertainty::run_count(&study) as u64);
    let options = StudyOptions {
        threads: args.threads,
        output: args.output.clone(),
        samples_csv: args.samples_csv.clone(),
    };
    let studied = app::uncertainty::study(model, study, &options, &bar)?;
    bar.finish_and_clear();
    let stdout = if args.json {
        to_json(&studied)
    } else {
        table(&studied.study, &studied.results) + &wrote_lines(&studied.written)
    };
    Ok(Outcome::ok(stdout, Vec::new()))
}

/// indicatif on stderr when it is a terminal; nothing otherwise (logs and pipes stay clean).
fn progress_bar(runs: u64) -> indicatif::ProgressBar {
    if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(runs)
    } else {
        indicatif::ProgressBar::hidden()
    }
}

fn table(study: &Study, r: &Results) -> String {
    let mut s = String::new();
    let n = r.values.len() / r.outputs.len().max(1);
    let _ = writeln!(
        s,
        "{} samples (seed {}), {} runs; {}",
        n,
        study.seed,
        r.runs,
        truncation_note()
    );
    let _ = writeln!(
        s,
        "{:<48} {:>12} {:>12} {:>12} {:>12} {:>12}",
        "output", "nominal", "mean", "std", "p05", "p95"
    );
    for (o, m) in r.outputs.iter().zip(&r.summaries) {
        let _ = writeln!(
            s,
            "{:<48} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e}",
            o.name, o.nominal, m.mean, m.std, m.p05, m.p95
        );
    }
    for (l, p) in study.limits.iter().zip(&r.limits) {
        let _ = writeln!(
            s,
            "limit {}{}{}: P = {:.5} (95 % CI {:.5}–{:.5}, {} of {n})",
            l.output,
            l.below.map(|b| format!(" below {b}")).unwrap_or_default(),
            l.above.map(|a| format!(" above {a}")).unwrap_or_default(),
            p.probability,
            p.ci95[0],
            p.ci95[1],
            p.count
        );
    }
    for (o, indices) in r.outputs.iter().zip(&r.sensitivity) {
        for (v, i) in study.variables.iter().zip(indices) {
            let _ = writeln!(
                s,
                "sobol {} / {}: S = {:.4} [{:.4}, {:.4}], ST = {:.4} [{:.4}, {:.4}]",
                o.name,
                v.parameter,
                i.first_order,
                i.first_order_ci[0],
                i.first_order_ci[1],
                i.total,
                i.total_ci[0],
                i.total_ci[1]
            );
        }
    }
    s
}
