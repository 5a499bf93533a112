//! The search over the model's `[optimise]` section: `isoverify optimise`, the GUI's
//! `/api/optimise`. Writes DIR/model.toml (the optimised model), DIR/history.csv and the report.

use crate::error::{Error, Result};
use crate::files::write_atomic;
use crate::model::{Model, sha256_hex};
use crate::optimise::{
    Design, Limit, Measured, Problem, Variable, VariableKind, apply_all, history_csv, limit_text,
    objective_value, optimise as search, optimised_model_toml, worst,
};
use crate::progress::Progress;
use crate::report::optimise::write_optimise_report;
use serde::Serialize;
use std::path::{Path, PathBuf};

mod report;

#[derive(Debug, Serialize)]
pub struct VariableJson {
    pub name: String,
    pub kind: &'static str,
    /// Degrees for a tilt, the scale for a stiffness, the offset for a position, the part name
    /// for a catalogue choice.
    pub value: serde_json::Value,
}

#[derive(Debug, Serialize)]
pub struct ObjectiveJson {
    pub key: String,
    pub label: String,
    pub before: f64,
    pub value: f64,
    /// ASCII, of `before` and `value` as the search scores them: the model's own for an RMS,
    /// `Hz` for a frequency without target, `""` for a normalised distance, margin or ratio.
    pub unit: String,
    /// As the report shows them: a frequency itself (not its distance to the target), an RMS
    /// in the user's units (g when the ASD is in g²/Hz), a band's margin in %.
    pub shown_before: f64,
    pub shown_value: f64,
    pub shown_unit: String,
}

#[derive(Debug, Serialize)]
pub struct ConstraintJson {
    pub key: String,
    pub label: String,
    pub item: String,
    pub value: f64,
    /// Written as the user typed it: `15 to 60`, `≥ 0.95`.
    #[serde(serialize_with = "limit_as_text")]
    pub limit: Limit,
    pub margin: f64,
    pub relative_margin: f64,
    /// Within the search's feasibility tolerance of zero: the limit reached, not passed.
    pub at_limit: bool,
    /// ASCII, the model's own (`Hz`, `mm`, `N`, `mm/s^2`; `""` for a ratio or fraction).
    pub unit: String,
    pub met: bool,
}

fn limit_as_text<S: serde::Serializer>(
    limit: &Limit,
    s: S,
) -> std::result::Result<S::Ok, S::Error> {
    s.serialize_str(&limit_text(limit))
}

#[derive(Debug, Serialize)]
pub struct ParetoJson {
    pub variables: Vec<VariableJson>,
    pub objectives: Vec<f64>,
}

/// A finished search, its files written; serialises to what `optimise --json` prints.
#[derive(Debug, Serialize)]
pub struct Optimised {
    #[serde(serialize_with = "super::model_summary")]
    pub model: Model,
    pub variables: Vec<VariableJson>,
    pub objectives: Vec<ObjectiveJson>,
    pub constraints: Vec<ConstraintJson>,
    pub frequencies_before_hz: [f64; 6],
    pub frequencies_hz: [f64; 6],
    pub evaluations: usize,
    pub converged: bool,
    pub notes: Vec<String>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub pareto: Vec<ParetoJson>,
    /// The report's summary lines (what `optimise` prints without `--json`).
    #[serde(skip)]
    pub summary: Vec<String>,
    /// The optimised model file's text, as written to `model.toml`.
    #[serde(skip)]
    pub optimised_toml: String,
    /// The files written: the model, the history, the report.
    #[serde(skip)]
    pub written: Vec<PathBuf>,
}

impl Optimised {
    /// Exit 1 when a constraint cannot be met.
    pub fn exit_code(&self) -> u8 {
        if self.constraints.iter().all(|c| c.met) {
            super::EXIT_OK
        } else {
            super::EXIT_OUT_OF_TOLERANCE
        }
    }
}

/// Searches `problem` on `model` (the text of the file `path`), counting its evaluations into
/// `progress` (whose cancel stops it), and writes the optimised model, its history and report
/// into `output`.
pub fn optimise(
    path: &Path,
    text: &str,
    base: Model,
    problem: &Problem,
    output: &Path,
    progress: &dyn Progress,
) -> Result<Optimised> {
    let model = &base;
    let optimum = search(model, problem, progress)?;

    let evaluator = crate::optimise::Evaluator::new(model, problem)?;
    let baseline = Design {
        model: model.clone(),
        parts: vec![None; model.isolators.len()],
    };
    let design = apply_all(&problem.variables, &optimum.u, model);
    let before = evaluator.measure(&baseline)?;
    let after = evaluator.measure(&design)?;

    let optimised = optimised_model_toml(model, text, problem, &design, &optimum.u)?;
    let target = output.join("model.toml");
    // The optimised model must load before anything is written.
    Model::from_toml(&optimised, &target, sha256_hex(optimised.as_bytes()))?;

    let constraints = constraint_rows(model, problem, &after);
    let mut notes = optimum.notes.clone();
    notes.extend(report::unmet_notes(model, problem, &constraints));
    notes.extend(report::infeasible_start_notes(
        model, problem, &before, &after,
    ));
    let command = format!("isoverify optimise {}", path.display());
    let report = report::build_report(
        model,
        problem,
        &optimum,
        &before,
        &after,
        &constraints,
        &notes,
        &command,
    )?;
    std::fs::create_dir_all(output).map_err(|e| Error::io(output, e))?;
    write_atomic(&target, optimised.as_bytes())?;
    let history = output.join("history.csv");
    write_atomic(&history, history_csv(problem, &optimum.history)?.as_bytes())?;
    let mut written = vec![target, history];
    written.extend(write_optimise_report(output, &report)?);

    let objectives = problem
        .objectives
        .iter()
        .zip(before.objectives.iter().zip(&after.objectives))
        .map(|(g, (b, a))| {
            let (shown_before, shown_unit) = report::objective_shown(model, g, b);
            ObjectiveJson {
                key: g.key.clone(),
                label: g.label.clone(),
                before: objective_value(g, b),
                value: objective_value(g, a),
                unit: report::objective_json_unit(model, g),
                shown_before,
                shown_value: report::objective_shown(model, g, a).0,
                shown_unit,
            }
        })
        .collect();
    let pareto = optimum
        .pareto
        .iter()
        .map(|&i| ParetoJson {
            variables: variables_json(problem, &optimum.history[i].u),
            objectives: optimum.history[i].evaluation.objectives.clone(),
        })
        .collect();
    Ok(Optimised {
        model: base,
        variables: variables_json(problem, &optimum.u),
        objectives,
        constraints,
        frequencies_before_hz: before.modes_hz,
        frequencies_hz: after.modes_hz,
        evaluations: optimum.history.len(),
        converged: optimum.converged,
        notes,
        pareto,
        summary: report.summary,
        optimised_toml: optimised,
        written,
    })
}

fn variables_json(problem: &Problem, u: &[f64]) -> Vec<VariableJson> {
    problem
        .variables
        .iter()
        .zip(u)
        .map(|(v, &x)| VariableJson {
            name: v.name.clone(),
            kind: kind_name(v),
            value: match &v.kind {
                VariableKind::Catalogue { .. } => {
                    v.part(x).map_or(String::new(), |p| p.name.clone()).into()
                }
                _ => v.value(x).into(),
            },
        })
        .collect()
}

/// The variable's kind as the `[optimise]` section names it.
fn kind_name(v: &Variable) -> &'static str {
    match v.kind {
        VariableKind::Stiffness { .. } => "stiffness",
        VariableKind::Tilt { .. } => "tilt",
        VariableKind::Position { .. } => "position",
        VariableKind::Catalogue { .. } => "catalogue",
    }
}

fn constraint_rows(model: &Model, problem: &Problem, after: &Measured) -> Vec<ConstraintJson> {
    problem
        .constraints
        .iter()
        .zip(&after.constraints)
        .map(|(g, items)| {
            let m = worst(items);
            ConstraintJson {
                key: g.key.clone(),
                label: g.label.clone(),
                met: m.met(),
                at_limit: m.at_limit(),
                item: m.item,
                value: m.value,
                limit: m.limit,
                margin: m.margin,
                relative_margin: m.relative_margin,
                unit: report::json_unit(model, g),
            }
        })
        .collect()
}
