//! Random response to the model's base excitations: `isoverify random`, the GUI's `/api/random`
//! and `/api/psd`.
//!
//! `psd_csv` writes one file per excitation, `DIR/<excitation>.csv`: a header row
//! `frequency_hz,<point>/<quantity>/<component> [<units>^2/Hz],…` (compound units bracketed,
//! `(mm/s^2)^2/Hz`; the responses in the order of the JSON), then one row per analysis
//! frequency, numbers in the shortest exponent form that reads back to the same double. Each file is written under a temporary name in DIR and renamed into place,
//! so an error never leaves a half-written curve file.
//!
//! `uff` writes the same curves as `DIR/<excitation>.uff`, one ASCII dataset 58 (function
//! type 9, PSD) per response in the same order. The response node is the grid the decks use:
//! 1 the CG, 301 + j the j-th `[[point]]`, 101 + i the i-th isolator's body grid; direction 1–3
//! is T1–T3 (an isolator's p, q, r), 4–6 R1–R3. ID line 1 names the curve as the CSV header does.

use crate::error::{Error, Result};
use crate::files::{csv_text, write_atomic};
use crate::model::{Model, RmsRule};
use crate::solve::{MilesEstimate, Modes, RandomSolution, Response, solve_modes, solve_random};
use serde::{Serialize, Serializer};
use std::path::{Path, PathBuf};

/// Where to write the curves besides the result.
#[derive(Debug, Default, Clone)]
pub struct RandomOptions {
    pub psd_csv: Option<PathBuf>,
    pub uff: Option<PathBuf>,
}

/// The random response of a model; serialises to what `random --json` prints.
#[derive(Debug)]
pub struct RandomResponse {
    pub model: Model,
    pub modes: Modes,
    pub solution: RandomSolution,
    /// The CSV and UFF files written (not part of the JSON).
    pub written: Vec<PathBuf>,
}

pub fn random(model: Model, options: &RandomOptions) -> Result<RandomResponse> {
    let modes = solve_modes(&model)?;
    let solution = solve_random(&model, &modes)?;
    let mut written = Vec::new();
    if let Some(dir) = &options.psd_csv {
        written.extend(write_psd_csv(dir, &model, &solution)?);
    }
    if let Some(dir) = &options.uff {
        written.extend(write_psd_uff(dir, &model, &solution)?);
    }
    Ok(RandomResponse {
        model,
        modes,
        solution,
        written,
    })
}

impl RandomResponse {
    /// The modal solution's warnings, then the random response's.
    pub fn warnings(&self) -> Vec<String> {
        self.modes
            .warnings
            .iter()
            .chain(&self.solution.warnings)
            .cloned()
            .collect()
    }

    /// Every PSD curve on the analysis grid (what `psd_csv` writes), for the GUI's plots.
    pub fn curves(&self) -> Curves<'_> {
        Curves {
            frequencies_hz: &self.solution.frequencies_hz,
            curves: self
                .solution
                .responses
                .iter()
                .map(|r| Curve {
                    excitation: &r.excitation,
                    point: &r.point,
                    quantity: r.quantity,
                    component: &r.component,
                    units: &r.units,
                    psd: &r.psd,
                })
                .collect(),
        }
    }
}

impl Serialize for RandomResponse {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let solution = &self.solution;
        Out {
            model: crate::report::json::summary(&self.model),
            rms_rule: solution.rms_rule,
            grid: Grid::of(&solution.frequencies_hz),
            modal_damping_ratio: &solution.modal_damping_ratio,
            responses: &solution.responses,
            miles: &solution.miles,
            warnings: &solution.warnings,
        }
        .serialize(s)
    }
}

#[derive(Serialize)]
struct Out<'a> {
    model: crate::report::json::ModelSummary<'a>,
    rms_rule: RmsRule,
    grid: Grid,
    modal_damping_ratio: &'a [f64],
    responses: &'a [Response],
    miles: &'a [MilesEstimate],
    warnings: &'a [String],
}

/// The analysis grid in brief; the curves themselves go to `psd_csv`.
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

/// One PSD curve.
#[derive(Serialize)]
pub struct Curve<'a> {
    excitation: &'a str,
    point: &'a str,
    quantity: crate::solve::Quantity,
    component: &'a str,
    units: &'a str,
    psd: &'a [f64],
}

/// Every PSD curve of a response on its grid.
#[derive(Serialize)]
pub struct Curves<'a> {
    frequencies_hz: &'a [f64],
    curves: Vec<Curve<'a>>,
}

/// The responses to one excitation, in the order of the JSON.
fn responses_of<'a>(solution: &'a RandomSolution, excitation: &str) -> Vec<&'a Response> {
    solution
        .responses
        .iter()
        .filter(|r| r.excitation == excitation)
        .collect()
}

fn write_psd_csv(dir: &Path, model: &Model, solution: &RandomSolution) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let mut written = Vec::new();
    for excitation in &model.excitations {
        let curves = responses_of(solution, &excitation.name);
        let header: Vec<String> = std::iter::once("frequency_hz".to_string())
            .chain(curves.iter().map(|r| {
                format!(
                    "{}/{}/{} [{}]",
                    r.point,
                    r.quantity.name(),
                    r.component,
                    psd_units(&r.units)
                )
            }))
            .collect();
        let rows = solution.frequencies_hz.iter().enumerate().map(|(k, f)| {
            std::iter::once(format!("{f:e}"))
                .chain(curves.iter().map(|r| format!("{:e}", r.psd[k])))
                .collect()
        });
        let text = csv_text(&header, rows)?;
        let path = dir.join(format!("{}.csv", excitation.name));
        write_atomic(&path, text.as_bytes())?;
        written.push(path);
    }
    Ok(written)
}

/// The PSD's units from the amplitude's: "mm" → "mm^2/Hz", "mm/s^2" → "(mm/s^2)^2/Hz".
fn psd_units(units: &str) -> String {
    if units.contains(['/', '*']) {
        format!("({units})^2/Hz")
    } else {
        format!("{units}^2/Hz")
    }
}

/// The UFF response node and direction of an output: the node is the grid the decks put it on.
fn uff_node(model: &Model, r: &Response) -> (i64, i64) {
    use crate::nastran::deck::{body_grid, response_grid};
    let isolator = r.point.strip_prefix("isolator:").and_then(|name| {
        model
            .isolators
            .iter()
            .position(|i| i.name == name)
            .map(body_grid)
    });
    let node = response_grid(model, &r.point).or(isolator).unwrap_or(0);
    let direction = match r.component.as_str() {
        "T1" | "p" => 1,
        "T2" | "q" => 2,
        "T3" | "r" => 3,
        "R1" => 4,
        "R2" => 5,
        "R3" => 6,
        _ => 0,
    };
    (node, direction)
}

fn write_psd_uff(dir: &Path, model: &Model, solution: &RandomSolution) -> Result<Vec<PathBuf>> {
    use crate::solve::Quantity;
    use crate::testdata::write::{Record, write_58};
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let mut written = Vec::new();
    for excitation in &model.excitations {
        let curves = responses_of(solution, &excitation.name);
        let names: Vec<String> = curves
            .iter()
            .map(|r| format!("{}/{}/{}", r.point, r.quantity.name(), r.component))
            .collect();
        let units: Vec<String> = curves.iter().map(|r| psd_units(&r.units)).collect();
        let records: Vec<Record> = curves
            .iter()
            .zip(names.iter().zip(&units))
            .map(|(r, (name, unit))| {
                let (node, direction) = uff_node(model, r);
                Record {
                    name,
                    description: &excitation.name,
                    function_type: 9,
                    response_entity: &r.point,
                    response_node: node,
                    response_direction: direction,
                    ordinate_type: match r.quantity {
                        Quantity::Acceleration => 12,
                        Quantity::Velocity => 11,
                        Quantity::Displacement | Quantity::Deflection => 8,
                        Quantity::Force => 13,
                    },
                    ordinate_label: r.quantity.name(),
                    ordinate_unit: unit,
                    frequencies: &solution.frequencies_hz,
                    values: &r.psd,
                }
            })
            .collect();
        let path = dir.join(format!("{}.uff", excitation.name));
        write_atomic(&path, write_58(&records).as_bytes())?;
        written.push(path);
    }
    Ok(written)
}
