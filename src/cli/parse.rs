//! `isoverify parse FILE [--json] [--curves-from F06] [--allow-fatal]`

use super::{Outcome, Stream};
use crate::error::{Error, Result};
use crate::nastran::results::{FeResults, ParseOptions, parse_file};
use std::fmt::Write;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// An f06 (or NASTRAN-95 output), punch or OP2 file, or measured data (UFF 58/58b)
    pub file: PathBuf,
    /// Print JSON instead of a summary
    #[arg(long)]
    pub json: bool,
    /// Name a punch file's bare XYPUNCH pairs from this f06's curve order
    #[arg(long, value_name = "F06")]
    pub curves_from: Option<PathBuf>,
    /// Report results even when the file carries a FATAL message
    #[arg(long)]
    pub allow_fatal: bool,
}

pub fn run(args: &Args) -> Result<Outcome> {
    if crate::testdata::is_measured_file(&args.file) {
        return super::measured::run(&args.file, args.json);
    }
    let options = ParseOptions {
        curves_from: args.curves_from.clone(),
    };
    let results = parse_file(&args.file, &options)?;
    if !args.allow_fatal
        && let Some(why) = &results.stopped
    {
        return Err(Error::Solver(format!(
            "{}: the run stopped: {why} (use --allow-fatal to read what it printed anyway)",
            args.file.display()
        )));
    }
    let warnings = results.warnings.clone();
    if args.json {
        // Written as it is serialised: a large OP2's JSON is never one string.
        return Ok(Outcome {
            stream: Some(Stream::json(results)),
            ..Outcome::ok(String::new(), warnings)
        });
    }
    let summary = summary(&results);
    // The process ends after printing: freeing a large OP2's results (hundreds of megabytes
    // in many blocks) would only delay the exit, which returns the memory at once.
    std::mem::forget(results);
    Ok(Outcome::ok(summary, warnings))
}

/// What a structural engineer checks first: who ran it, the frequencies, the RMS values.
fn summary(r: &FeResults) -> String {
    let mut s = String::new();
    let kind = match r.kind {
        crate::nastran::results::FileKind::F06 => "f06",
        crate::nastran::results::FileKind::Punch => "punch",
        crate::nastran::results::FileKind::Op2 => "op2",
    };
    let _ = writeln!(
        s,
        "{} {} ({kind}){}",
        r.solver,
        r.version.as_deref().unwrap_or("(version not printed)"),
        r.run_date
            .as_deref()
            .map(|d| format!(", run {d}"))
            .unwrap_or_default()
    );
    if !r.eigenvalues.is_empty() {
        let _ = writeln!(
            s,
            "\n  mode  frequency [Hz]    eigenvalue    gen. mass   gen. stiffness"
        );
        for e in &r.eigenvalues {
            let _ = writeln!(
                s,
                "  {:>4}  {:>14.7}  {:>12.6e}  {:>11.6e}  {:>14.6e}",
                e.mode, e.frequency_hz, e.eigenvalue, e.generalized_mass, e.generalized_stiffness
            );
        }
    }
    if !r.eigenvectors.is_empty() {
        let points = r.eigenvectors.first().map_or(0, |v| v.points.len());
        let _ = writeln!(
            s,
            "\n  {} eigenvector(s), {points} point(s) in the first",
            r.eigenvectors.len()
        );
    }
    for v in &r.real_vectors {
        let _ = writeln!(s, "  {} table: {} point(s)", v.quantity, v.points.len());
    }
    if !r.complex_vectors.is_empty() {
        let _ = writeln!(s, "  {} complex point result(s)", r.complex_vectors.len());
    }
    if let Some(w) = &r.grid_point_weight {
        let _ = writeln!(
            s,
            "\n  grid point weight: mass {:.6e}, CG ({:.6e}, {:.6e}, {:.6e})",
            w.mass, w.cg[0], w.cg[1], w.cg[2]
        );
    }
    if !r.curves.is_empty() {
        let _ = writeln!(
            s,
            "\n  curve  quantity        grid  comp          RMS   N0 [Hz]  points"
        );
        for c in &r.curves {
            let or_dash = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.6e}"));
            let _ = writeln!(
                s,
                "  {:<5}  {:<14} {:>5}  {:>4}  {:>12}  {:>8}  {:>6}",
                c.kind,
                c.quantity,
                c.grid,
                c.component,
                or_dash(c.rms),
                or_dash(c.zero_crossings_hz),
                c.points.len()
            );
        }
    }
    let count = |sev| r.messages.iter().filter(|m| m.severity == sev).count();
    use crate::nastran::results::Severity;
    let _ = writeln!(
        s,
        "\n  messages: {} fatal, {} potentially fatal, {} warning, {} information",
        count(Severity::Fatal),
        count(Severity::PotentiallyFatal),
        count(Severity::Warning),
        count(Severity::Information)
    );
    for m in r
        .messages
        .iter()
        .filter(|m| m.severity != Severity::Information)
    {
        let _ = writeln!(s, "    {m}");
    }
    s
}
