//! `isoverify random MODEL [--json] [--psd-csv DIR]`
//!
//! `--psd-csv DIR` writes one file per excitation, `DIR/<excitation>.csv`: a header row
//! `frequency_hz,<point>/<quantity>/<component> [<units>^2/Hz],…` (compound units bracketed,
//! `(mm/s^2)^2/Hz`; the responses in the order of the JSON), then one row per analysis
//! frequency, numbers in the shortest exponent form that reads back to the same double. Each file is written under a temporary name in DIR and renamed into place,
//! so an error never leaves a half-written curve file.

use super::{ModelSummary, Outcome, summary, to_json};
use crate::error::{Error, Result};
use crate::files::write_atomic;
use crate::model::{Model, RmsRule};
use crate::report::console;
use crate::solve::{MilesEstimate, RandomSolution, Response, solve_modes, solve_random};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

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
}

pub fn run(args: &Args) -> Result<Outcome> {
    let model = Model::load(&args.model)?;
    let modes = solve_modes(&model)?;
    let solution = solve_random(&model, &modes)?;
    if let Some(dir) = &args.psd_csv {
        write_psd_csv(dir, &model, &solution)?;
    }
    let stdout = if args.json {
        json(&model, &solution)
    } else {
        console::random_table(&model, &solution)
    };
    let warnings = modes
        .warnings
        .iter()
        .chain(&solution.warnings)
        .cloned()
        .collect();
    Ok(Outcome::ok(stdout, warnings))
}

/// What `random --json` prints (also the web API's answer).
pub fn json(model: &Model, solution: &RandomSolution) -> String {
    to_json(&Out {
        model: summary(model),
        rms_rule: solution.rms_rule,
        grid: Grid::of(&solution.frequencies_hz),
        modal_damping_ratio: &solution.modal_damping_ratio,
        responses: &solution.responses,
        miles: &solution.miles,
        warnings: &solution.warnings,
    })
}

#[derive(Serialize)]
struct Out<'a> {
    model: ModelSummary<'a>,
    rms_rule: RmsRule,
    grid: Grid,
    modal_damping_ratio: &'a [f64],
    responses: &'a [Response],
    miles: &'a [MilesEstimate],
    warnings: &'a [String],
}

/// The analysis grid in brief; the curves themselves go to `--psd-csv`.
#[derive(Serialize)]
struct Grid {
    points: usize,
    start_hz: f64,
    stop_hz: f64,
}

impl Grid {
    fn of(frequencies_hz: &[f64]) -> Grid {
        Grid {
            points: frequencies_hz.len(),
            start_hz: frequencies_hz.first().copied().unwrap_or(0.0),
            stop_hz: frequencies_hz.last().copied().unwrap_or(0.0),
        }
    }
}

fn write_psd_csv(dir: &Path, model: &Model, solution: &RandomSolution) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    for excitation in &model.excitations {
        let curves: Vec<&Response> = solution
            .responses
            .iter()
            .filter(|r| r.excitation == excitation.name)
            .collect();
        let mut text = String::from("frequency_hz");
        for r in &curves {
            let _ = write!(
                text,
                ",{}/{}/{} [{}]",
                r.point,
                r.quantity.name(),
                r.component,
                psd_units(&r.units)
            );
        }
        text.push('\n');
        for (k, f) in solution.frequencies_hz.iter().enumerate() {
            let _ = write!(text, "{f:e}");
            for r in &curves {
                let _ = write!(text, ",{:e}", r.psd[k]);
            }
            text.push('\n');
        }
        write_atomic(
            &dir.join(format!("{}.csv", excitation.name)),
            text.as_bytes(),
        )?;
    }
    Ok(())
}

/// The PSD's units from the amplitude's: "mm" → "mm^2/Hz", "mm/s^2" → "(mm/s^2)^2/Hz".
fn psd_units(units: &str) -> String {
    if units.contains(['/', '*']) {
        format!("({units})^2/Hz")
    } else {
        format!("{units}^2/Hz")
    }
}
