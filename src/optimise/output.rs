//! What `optimise` leaves on disk besides the report: the optimised model (the input model's
//! text with the isolators replaced, loadable by `Model::load` from anywhere) and the history.

use super::problem::{Problem, VariableKind};
use super::search::Record;
use super::variables::Design;
use crate::error::{Error, Result};
use crate::files::csv_text;
use crate::model::Model;
use std::fmt::Write as _;
use toml::{Table, Value};

/// The optimised model file: a header saying what changed, then the input model with its
/// `[[isolator]]` tables rewritten, CSV-fed tables inlined (so the file stands alone) and the
/// `[optimise]` section removed (the design is the answer, not the question).
pub fn optimised_model_toml(
    original: &Model,
    text: &str,
    problem: &Problem,
    design: &Design,
    u: &[f64],
) -> Result<String> {
    let path = &original.source.path;
    let mut table: Table =
        toml::from_str(text).map_err(|e| Error::model(path, "(file)", e.message().to_string()))?;
    table.remove("optimise");
    table.remove("isolators");
    let isolators: Vec<Value> = design
        .model
        .isolators
        .iter()
        .map(|iso| {
            let mut t = Table::new();
            let vector = |v: [f64; 3]| Value::Array(v.iter().map(|c| Value::Float(*c)).collect());
            let triple = |keys: [&str; 3], v: [f64; 3], table: &mut Table| {
                for (k, x) in keys.iter().zip(v) {
                    table.insert((*k).into(), Value::Float(x));
                }
            };
            t.insert("name".into(), Value::String(iso.name.clone()));
            t.insert("position".into(), vector(iso.position.into()));
            t.insert(
                "axial".into(),
                vector(iso.axes.column(0).into_owned().into()),
            );
            t.insert(
                "radial".into(),
                vector(iso.axes.column(1).into_owned().into()),
            );
            let mut stiffness = Table::new();
            triple(["p", "q", "r"], iso.stiffness, &mut stiffness);
            // Rotational rates only when the model has them, as its input gave them.
            if iso.rotational != [0.0; 3] {
                triple(["rp", "rq", "rr"], iso.rotational, &mut stiffness);
            }
            t.insert("stiffness".into(), Value::Table(stiffness));
            if let Some(c) = iso.damping {
                let mut damping = Table::new();
                triple(["p", "q", "r"], c, &mut damping);
                t.insert("damping".into(), Value::Table(damping));
            }
            Value::Table(t)
        })
        .collect();
    table.insert("isolator".into(), Value::Array(isolators));
    if let Some(Value::Array(excitations)) = table.get_mut("excitation") {
        for (e, parsed) in excitations.iter_mut().zip(&original.excitations) {
            if let Some(asd) = e.get_mut("asd").and_then(Value::as_table_mut)
                && asd.remove("csv").is_some()
            {
                let points = parsed
                    .asd
                    .points
                    .iter()
                    .map(|[f, y]| Value::Array(vec![Value::Float(*f), Value::Float(*y)]))
                    .collect();
                asd.insert("points".into(), Value::Array(points));
            }
        }
    }
    let body = toml::to_string(&table)
        .map_err(|e| Error::Render(format!("writing the optimised model: {e}")))?;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# Optimised by `isoverify optimise` from {} (sha256 {}).",
        path.display(),
        original.source.sha256
    );
    let _ = writeln!(out, "# Changed, in the order applied:");
    for (v, &x) in problem.variables.iter().zip(u) {
        let _ = writeln!(out, "#   {}", describe(v, x, original));
    }
    let _ = writeln!(
        out,
        "# The [[isolator]] tables below carry the result; the [optimise] section is removed.\n"
    );
    out.push_str(&body);
    Ok(out)
}

/// One line per variable: what it did to which isolators.
pub fn describe(v: &super::problem::Variable, u: f64, model: &Model) -> String {
    let names = |list: &[usize]| -> String {
        list.iter()
            .map(|&i| model.isolators[i].name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    match &v.kind {
        VariableKind::Stiffness {
            isolators, axes, ..
        } => {
            let axes: Vec<&str> = ["p", "q", "r"]
                .iter()
                .zip(axes)
                .filter(|(_, on)| **on)
                .map(|(a, _)| *a)
                .collect();
            format!(
                "{}: stiffness {} of {} × {}",
                v.name,
                axes.join(", "),
                names(isolators),
                v.value(u)
            )
        }
        VariableKind::Tilt {
            isolators,
            mirror,
            axis,
            ..
        } => format!(
            "{}: {} tilted by {}° about [{}, {}, {}] through their elastic centres{}",
            v.name,
            names(isolators),
            u,
            axis.x,
            axis.y,
            axis.z,
            if mirror.is_empty() {
                String::new()
            } else {
                format!(", {} by {}°", names(mirror), -u)
            }
        ),
        VariableKind::Position {
            isolators,
            mirror,
            coordinate,
            ..
        } => format!(
            "{}: {} of {} moved by {}{}",
            v.name,
            ["x", "y", "z"][*coordinate],
            names(isolators),
            u,
            if mirror.is_empty() {
                String::new()
            } else {
                format!(", {} by {}", names(mirror), -u)
            }
        ),
        VariableKind::Catalogue { isolators, .. } => format!(
            "{}: {} are catalogue part {}",
            v.name,
            names(isolators),
            v.part(u).map_or("?", |p| p.name.as_str())
        ),
    }
}

/// Every evaluation as CSV: its number, weighting and stage, the variables' values, the cost and
/// violation, the objectives, each constraint's relative margin and the six frequencies.
pub fn history_csv(problem: &Problem, history: &[Record]) -> String {
    fn numbered(
        prefix: &'static str,
        count: usize,
        suffix: &'static str,
    ) -> impl Iterator<Item = String> {
        (1..=count).map(move |i| format!("{prefix}{i}{suffix}"))
    }
    let header: Vec<String> = ["evaluation", "weighting", "stage"]
        .into_iter()
        .map(String::from)
        .chain(problem.variables.iter().map(|v| v.name.clone()))
        .chain(["cost", "violation", "feasible"].map(String::from))
        .chain(numbered("objective_", problem.objectives.len(), ""))
        .chain(numbered(
            "constraint_",
            problem.constraints.len(),
            "_margin",
        ))
        .chain(numbered("f", 6, "_hz"))
        .collect();
    let rows = history.iter().enumerate().map(|(n, r)| {
        let stage = match r.stage {
            super::search::Stage::Global => "global",
            super::search::Stage::Polish => "polish",
        };
        let e = &r.evaluation;
        [
            (n + 1).to_string(),
            (r.weighting + 1).to_string(),
            stage.to_string(),
        ]
        .into_iter()
        .chain(
            problem
                .variables
                .iter()
                .zip(&r.u)
                .map(|(v, &x)| v.value(x).to_string()),
        )
        .chain([
            r.cost.to_string(),
            e.violation.to_string(),
            r.feasible().to_string(),
        ])
        .chain(e.objectives.iter().map(f64::to_string))
        .chain(e.constraints.iter().map(|c| c.relative_margin.to_string()))
        .chain(e.frequencies_hz.iter().map(f64::to_string))
        .collect()
    });
    csv_text(&header, rows)
}
