//! The search over the model's `[optimise]` section: `isoverify optimise`, the GUI's
//! `/api/optimise`. Writes DIR/model.toml (the optimised model), DIR/history.csv and the report.

use crate::error::{Error, Result};
use crate::files::write_atomic;
use crate::model::{Model, sha256_hex};
use crate::optimise::{
    Design, Measured, Optimum, Problem, Record, VariableKind, apply_all, history_csv, limit_text,
    objective_value, optimise as search, optimised_model_toml, worst,
};
use crate::progress::Progress;
use crate::report::optimise::{OptimiseReport, Table, write_optimise_report};
use crate::report::optimise_plots;
use crate::solve::modal::DOF_NAMES;
use serde::Serialize;
use std::path::{Path, PathBuf};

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
}

#[derive(Debug, Serialize)]
pub struct ConstraintJson {
    pub key: String,
    pub label: String,
    pub item: String,
    pub value: f64,
    pub limit: String,
    pub margin: f64,
    pub relative_margin: f64,
    pub met: bool,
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

    let constraints = constraint_rows(problem, &after);
    let unmet: Vec<&ConstraintJson> = constraints.iter().filter(|c| !c.met).collect();
    let mut notes = optimum.notes.clone();
    for c in &unmet {
        notes.push(format!(
            "{} ({}) cannot be met: the best design reaches {} = {} against {}, short by {} ({:.3} %)",
            c.key,
            c.label,
            c.item,
            c.value,
            c.limit,
            -c.margin,
            -100.0 * c.relative_margin
        ));
    }
    let command = format!("isoverify optimise {}", path.display());
    let report = build_report(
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
        .map(|(g, (b, a))| ObjectiveJson {
            key: g.key.clone(),
            label: g.label.clone(),
            before: objective_value(g, b),
            value: objective_value(g, a),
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
        .map(|(v, &x)| {
            let (kind, value) = match &v.kind {
                VariableKind::Stiffness { .. } => ("stiffness", v.value(x).into()),
                VariableKind::Tilt { .. } => ("tilt", v.value(x).into()),
                VariableKind::Position { .. } => ("position", v.value(x).into()),
                VariableKind::Catalogue { .. } => (
                    "catalogue",
                    v.part(x).map_or(String::new(), |p| p.name.clone()).into(),
                ),
            };
            VariableJson {
                name: v.name.clone(),
                kind,
                value,
            }
        })
        .collect()
}

fn constraint_rows(problem: &Problem, after: &Measured) -> Vec<ConstraintJson> {
    problem
        .constraints
        .iter()
        .zip(&after.constraints)
        .map(|(g, items)| {
            let m = worst(items);
            ConstraintJson {
                key: g.key.clone(),
                label: g.label.clone(),
                met: m.relative_margin >= -crate::optimise::FEASIBILITY_TOLERANCE,
                item: m.item,
                value: m.value,
                limit: m.limit,
                margin: m.margin,
                relative_margin: m.relative_margin,
            }
        })
        .collect()
}

fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.6}")
    } else {
        "—".into()
    }
}

fn percent(v: f64) -> String {
    if v.is_finite() {
        format!("{:.4} %", 100.0 * v)
    } else {
        "—".into()
    }
}

#[allow(clippy::too_many_arguments)]
fn build_report(
    model: &Model,
    problem: &Problem,
    optimum: &Optimum,
    before: &Measured,
    after: &Measured,
    constraints: &[ConstraintJson],
    notes: &[String],
    command: &str,
) -> Result<OptimiseReport> {
    let mut summary = vec![format!(
        "{} evaluations; {}.",
        optimum.history.len(),
        if optimum.converged {
            "the search converged"
        } else {
            "the search did NOT converge"
        }
    )];
    for (v, &x) in problem.variables.iter().zip(&optimum.u) {
        summary.push(crate::optimise::describe_variable(v, x, model));
    }
    summary.extend(notes.iter().cloned());
    let baseline: Vec<f64> = problem.variables.iter().map(|v| v.baseline()).collect();
    let variables = Table {
        title: "Variables".into(),
        note: "Degrees for a tilt, the scale for a stiffness, the offset for a position, the part for a catalogue; the starting point is the model as given (clamped into the range).".into(),
        header: ["variable", "kind", "start", "optimum"].map(String::from).to_vec(),
        rows: variables_json(problem, &optimum.u)
            .into_iter()
            .zip(variables_json(problem, &baseline))
            .map(|(a, b)| vec![a.name, a.kind.into(), b.value.to_string(), a.value.to_string()])
            .collect(),
    };
    let objectives = Table {
        title: "Objectives".into(),
        note: String::new(),
        header: ["objective", "before", "after"].map(String::from).to_vec(),
        rows: problem
            .objectives
            .iter()
            .zip(before.objectives.iter().zip(&after.objectives))
            .map(|(g, (b, a))| {
                vec![
                    format!("{} ({})", g.label, g.key),
                    number(objective_value(g, b)),
                    number(objective_value(g, a)),
                ]
            })
            .collect(),
    };
    let constraints_table = Table {
        title: "Constraints".into(),
        note: "Each constraint's binding item after optimisation; the margin is negative when it is not met.".into(),
        header: ["constraint", "item", "value", "limit", "margin", "relative", "before (relative)", "met"]
            .map(String::from)
            .to_vec(),
        rows: constraints
            .iter()
            .zip(&before.constraints)
            .map(|(c, b)| {
                vec![
                    format!("{} ({})", c.label, c.key),
                    c.item.clone(),
                    number(c.value),
                    c.limit.clone(),
                    number(c.margin),
                    percent(c.relative_margin),
                    percent(worst(b).relative_margin),
                    if c.met { "yes" } else { "**NO**" }.into(),
                ]
            })
            .collect(),
    };
    let frequencies = Table {
        title: "Natural frequencies".into(),
        note: String::new(),
        header: [
            "mode",
            "before, Hz",
            "after, Hz",
            "dominant DOF after (KE fraction)",
        ]
        .map(String::from)
        .to_vec(),
        rows: (0..6)
            .map(|i| {
                let ke = after.modes.modes[i].kinetic_energy_fraction;
                let j = (0..6).max_by(|&a, &b| ke[a].total_cmp(&ke[b])).unwrap_or(0);
                vec![
                    (i + 1).to_string(),
                    number(before.modes_hz[i]),
                    number(after.modes_hz[i]),
                    format!("{} ({:.4})", DOF_NAMES[j], ke[j]),
                ]
            })
            .collect(),
    };
    let mut tables = vec![variables, objectives, constraints_table, frequencies];
    let rms_rows: Vec<Vec<String>> = problem
        .objectives
        .iter()
        .chain(&problem.constraints)
        .zip(
            before
                .objectives
                .iter()
                .chain(&before.constraints)
                .zip(after.objectives.iter().chain(&after.constraints)),
        )
        .filter(|(g, _)| {
            matches!(
                g.measure,
                crate::optimise::Measure::Rms { .. } | crate::optimise::Measure::Sway { .. }
            )
        })
        .flat_map(|(g, (b, a))| {
            b.iter().zip(a).map(move |(b, a)| {
                vec![
                    g.label.clone(),
                    a.label.clone(),
                    number(b.value),
                    number(a.value),
                    limit_text(&a.limit),
                ]
            })
        })
        .collect();
    if !rms_rows.is_empty() {
        tables.push(Table {
            title: "RMS response and sway space".into(),
            note: format!("RMS by the model's rule ({:?}) on its analysis grid; sway is 3σ deflection plus the static sag under 1 g.", model.rms_rule),
            header: ["goal", "item", "before", "after", "limit"].map(String::from).to_vec(),
            rows: rms_rows,
        });
    }
    let mut plots = vec![
        optimise_plots::frequencies(&before.modes_hz, &after.modes_hz)?,
        optimise_plots::kinetic_energy(
            "kinetic_energy_before.png",
            "Kinetic-energy fractions before (DOF down, mode across)",
            &before.modes,
        )?,
        optimise_plots::kinetic_energy(
            "kinetic_energy_after.png",
            "Kinetic-energy fractions after (DOF down, mode across)",
            &after.modes,
        )?,
        optimise_plots::convergence(
            &optimum
                .history
                .iter()
                .filter(|r| r.weighting == 0)
                .map(|r: &Record| (r.cost, r.feasible()))
                .collect::<Vec<_>>(),
        )?,
    ];
    if problem.pareto {
        let pair = |r: &Record| (r.evaluation.objectives[0], r.evaluation.objectives[1]);
        let all: Vec<(f64, f64)> = optimum
            .history
            .iter()
            .filter(|r| r.feasible())
            .map(pair)
            .collect();
        let front: Vec<(f64, f64)> = optimum
            .pareto
            .iter()
            .map(|&i| pair(&optimum.history[i]))
            .collect();
        plots.push(optimise_plots::pareto(
            [&problem.objectives[0].label, &problem.objectives[1].label],
            &all,
            &front,
        )?);
        let mut header: Vec<String> = problem.variables.iter().map(|v| v.name.clone()).collect();
        header.extend(problem.objectives.iter().map(|g| g.label.clone()));
        tables.push(Table {
            title: "Pareto set".into(),
            note:
                "The non-dominated feasible designs among all evaluations, by the first objective."
                    .into(),
            header,
            rows: optimum
                .pareto
                .iter()
                .map(|&i| {
                    let r = &optimum.history[i];
                    let mut row: Vec<String> = variables_json(problem, &r.u)
                        .into_iter()
                        .map(|v| v.value.to_string())
                        .collect();
                    row.extend(r.evaluation.objectives.iter().map(|&o| number(o)));
                    row
                })
                .collect(),
        });
    }
    Ok(OptimiseReport {
        kind: "Optimisation",
        title: model.title.clone(),
        command: command.into(),
        model_file: model.source.path.display().to_string(),
        model_sha256: model.source.sha256.clone(),
        summary,
        tables,
        plots,
        title_block: crate::report::title_block::TitleBlock::beside(&model.source.path, None)?,
    })
}
