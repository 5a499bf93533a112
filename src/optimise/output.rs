//! What `optimise` leaves on disk besides the report: the optimised model (the input model's
//! text with the isolators replaced, loadable by `Model::load` from anywhere) and the history.

use super::problem::{Problem, Variable, VariableKind};
use super::search::Record;
use super::variables::Design;
use crate::error::{Error, Result};
use crate::files::csv_text;
use crate::model::Model;
use crate::model::file::{isolator, number};
use crate::report::number::figures;
use std::fmt::Write as _;
use toml_edit::{DocumentMut, Item};

/// The optimised model file: a header saying what changed, then the input model as the user
/// wrote it — comments, order and layout kept — with its `[[isolator]]` tables rewritten,
/// CSV-fed tables inlined (so the file stands alone) and the `[optimise]` section removed (the
/// design is the answer, not the question).
pub fn optimised_model_toml(
    original: &Model,
    text: &str,
    problem: &Problem,
    design: &Design,
    u: &[f64],
) -> Result<String> {
    let path = &original.source.path;
    let mut doc: DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| Error::model(path, "(file)", e.message()))?;
    doc.remove("optimise");
    doc.remove("isolators");
    let sections: String = design.model.isolators.iter().map(isolator).collect();
    let mut isolators = written(&sections)?
        .remove("isolator")
        .and_then(|item| item.into_array_of_tables().ok())
        .unwrap_or_default();
    // The rewritten tables stand where the user's stood, under the user's comment.
    let comment = doc
        .get("isolator")
        .and_then(Item::as_array_of_tables)
        .and_then(|tables| tables.get(0))
        .map(|first| first.decor().clone());
    for table in isolators.iter_mut() {
        table.set_position(None);
    }
    if let (Some(decor), Some(first)) = (comment, isolators.get_mut(0)) {
        *first.decor_mut() = decor;
    }
    doc.insert("isolator", Item::ArrayOfTables(isolators));
    if let Some(excitations) = doc
        .get_mut("excitation")
        .and_then(Item::as_array_of_tables_mut)
    {
        for (e, parsed) in excitations.iter_mut().zip(&original.excitations) {
            if let Some(asd) = e.get_mut("asd").and_then(Item::as_table_like_mut)
                && asd.remove("csv").is_some()
            {
                let points: Vec<String> = parsed
                    .asd
                    .points
                    .iter()
                    .map(|[f, y]| format!("[{}, {}]", number(*f), number(*y)))
                    .collect();
                let points = written(&format!("points = [{}]", points.join(", ")))?
                    .remove("points")
                    .unwrap_or_default();
                asd.insert("points", points);
            }
        }
    }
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
    out.push_str(&doc.to_string());
    Ok(out)
}

/// TOML text written by `model::file`, parsed for splicing into the user's document.
fn written(text: &str) -> Result<DocumentMut> {
    text.parse().map_err(|e: toml_edit::TomlError| {
        Error::Render(format!("writing the optimised model: {}", e.message()))
    })
}

/// A variable's value as the report prints it: `× 1.25000` for a stiffness scale, `35.6000°`
/// for a tilt, `2.50000 mm` for a shift, the part's name for a catalogue choice.
pub fn value_text(v: &Variable, u: f64, model: &Model) -> String {
    match &v.kind {
        VariableKind::Stiffness { .. } => format!("× {}", figures(v.value(u), 6)),
        VariableKind::Tilt { .. } => format!("{}°", figures(u, 6)),
        VariableKind::Position { .. } => {
            format!("{} {}", figures(u, 6), model.units.length_symbol())
        }
        VariableKind::Catalogue { .. } => v.part(u).map_or("?", |p| p.name.as_str()).into(),
    }
}

/// One line per variable: what it did to which isolators.
pub fn describe(v: &Variable, u: f64, model: &Model) -> String {
    let names = |list: &[usize]| -> String {
        list.iter()
            .map(|&i| model.isolators[i].name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let value = value_text(v, u, model);
    let mirrored = |mirror: &[usize]| {
        if mirror.is_empty() {
            String::new()
        } else {
            format!(", {} by {}", names(mirror), value_text(v, -u, model))
        }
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
                "{}: stiffness {} of {} {value}",
                v.name,
                axes.join(", "),
                names(isolators),
            )
        }
        VariableKind::Tilt {
            isolators,
            mirror,
            axis,
            ..
        } => format!(
            "{}: {} tilted by {value} about [{}, {}, {}] through their elastic centres{}",
            v.name,
            names(isolators),
            axis.x,
            axis.y,
            axis.z,
            mirrored(mirror)
        ),
        VariableKind::Position {
            isolators,
            mirror,
            coordinate,
            ..
        } => format!(
            "{}: {} of {} moved by {value}{}",
            v.name,
            ["x", "y", "z"][*coordinate],
            names(isolators),
            mirrored(mirror)
        ),
        VariableKind::Catalogue { isolators, .. } => format!(
            "{}: {} are catalogue part {value}",
            v.name,
            names(isolators),
        ),
    }
}

/// Every evaluation as CSV: its number, weighting and stage, the variables' values, the cost and
/// violation, the objectives, each constraint's relative margin and the six frequencies.
pub fn history_csv(problem: &Problem, history: &[Record]) -> Result<String> {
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
