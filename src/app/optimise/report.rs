//! The optimisation report's tables and notes: every value in the units the user reads (an RMS
//! in g when the ASD is in g²/Hz), a margin within the search's feasibility tolerance said to
//! be at the limit, and a start that broke a constraint said so beside the objectives it beat.

use super::{ConstraintJson, kind_name};
use crate::error::Result;
use crate::model::Model;
use crate::optimise::{
    FEASIBILITY_TOLERANCE, Goal, Item, Limit, Measure, Measured, Optimum, Problem, Record, Sense,
    objective_value, variable_value_text, worst,
};
use crate::report::number::{figures, pretty_unit, round_off, with_unit};
use crate::report::optimise::{OptimiseReport, Table};
use crate::report::optimise_plots;
use crate::report::shown::{Shown, named};
use crate::solve::modal::DOF_NAMES;
use crate::solve::{NamedResult, outputs};

/// The model's own unit (ASCII) of a goal's items, values, limits and margins: what
/// `optimise --json` gives them in.
pub(super) fn json_unit(model: &Model, goal: &Goal) -> String {
    match &goal.measure {
        Measure::Frequency { .. } | Measure::Band { .. } => "Hz".into(),
        Measure::Separation { .. } | Measure::Decoupling { .. } => String::new(),
        Measure::Rms {
            result: NamedResult::Rms { output, .. },
            ..
        } => outputs(model)
            .get(*output)
            .map_or(String::new(), |o| o.units.clone()),
        Measure::Rms { .. } => String::new(),
        Measure::Sway { .. } => model.units.length_symbol().into(),
        Measure::StaticLoad { .. } => model.units.force_symbol(),
    }
}

/// How the report shows a goal's items: an RMS in the user's units (g when the ASD is in
/// g²/Hz), everything else in the model's.
fn item_unit(model: &Model, goal: &Goal) -> Shown {
    match &goal.measure {
        Measure::Rms { result, .. } => named(model, result),
        _ => Shown::plain(&json_unit(model, goal)),
    }
}

/// The ASCII unit of an objective's `before` and `value` in `optimise --json`.
pub(super) fn objective_json_unit(model: &Model, goal: &Goal) -> String {
    match (&goal.measure, goal.target) {
        (Measure::Frequency { .. }, None) => "Hz".into(),
        (Measure::Rms { .. }, _) => json_unit(model, goal),
        _ => String::new(),
    }
}

/// An objective's value as the report shows it: a frequency itself (not its normalised distance
/// to the target the search minimises), a band's worst margin in %, a sway or load as the
/// utilisation of its limit, anything else in its items' unit.
pub(super) fn objective_shown(model: &Model, goal: &Goal, items: &[Item]) -> (f64, String) {
    let unit = item_unit(model, goal);
    match goal.measure {
        Measure::Frequency { .. } => (items[0].value, unit.unit),
        Measure::Band { .. } => (100.0 * objective_value(goal, items), "%".into()),
        Measure::Sway { .. } | Measure::StaticLoad { .. } => {
            (objective_value(goal, items), String::new())
        }
        _ => (objective_value(goal, items) * unit.scale, unit.unit),
    }
}

fn value(v: f64) -> String {
    if v.is_finite() {
        figures(v, 6)
    } else {
        "—".into()
    }
}

/// A limit in the shown unit: as the user typed it (`≥ 0.95`, `15 to 60`), or converted to
/// six figures.
fn limit_shown(limit: &Limit, scale: f64) -> String {
    let v = |x: f64| {
        if scale == 1.0 {
            x.to_string()
        } else {
            value(x * scale)
        }
    };
    match *limit {
        Limit::None => "none".into(),
        Limit::AtLeast(a) => format!("≥ {}", v(a)),
        Limit::AtMost(a) => format!("≤ {}", v(a)),
        Limit::Between(a, b) => format!("{} to {}", v(a), v(b)),
        Limit::Outside(a, b) => format!("outside {} to {}", v(a), v(b)),
    }
}

/// The largest magnitude a limit names (0 for none).
fn bound_size(limit: &Limit) -> f64 {
    match *limit {
        Limit::None => 0.0,
        Limit::AtLeast(a) | Limit::AtMost(a) => a.abs(),
        Limit::Between(a, b) | Limit::Outside(a, b) => a.abs().max(b.abs()),
    }
}

/// A margin in the shown unit; on the limit to the search's tolerance it is said to be, since
/// the solver's round-off (−2.2e-16) printed as data would read as a violation marked met.
fn margin_shown(margin: f64, at_limit: bool, scale: f64) -> String {
    if at_limit {
        "0 (at the limit)".into()
    } else {
        value(margin * scale)
    }
}

fn relative_shown(relative_margin: f64, at_limit: bool) -> String {
    if !relative_margin.is_finite() {
        "—".into()
    } else if at_limit {
        "0 % (at the limit)".into()
    } else {
        format!("{} %", figures(100.0 * relative_margin, 4))
    }
}

/// A constraint no design met: how close the best came, in the units the tables use.
pub(super) fn unmet_notes(
    model: &Model,
    problem: &Problem,
    constraints: &[ConstraintJson],
) -> Vec<String> {
    problem
        .constraints
        .iter()
        .zip(constraints)
        .filter(|(_, c)| !c.met)
        .map(|(g, c)| {
            let unit = item_unit(model, g);
            format!(
                "{} ({}) cannot be met: the best design reaches {} = {} against {}, short by {} ({})",
                c.key,
                c.label,
                c.item,
                with_unit(&value(c.value * unit.scale), &unit.unit),
                with_unit(&limit_shown(&c.limit, unit.scale), &unit.unit),
                with_unit(&value(-c.margin * unit.scale), &unit.unit),
                relative_shown(-c.relative_margin, c.at_limit)
            )
        })
        .collect()
}

/// What the start did not meet, and an objective the optimum is worse on because of it: the
/// search only keeps feasible designs, so an infeasible start can look better than the answer.
pub(super) fn infeasible_start_notes(
    model: &Model,
    problem: &Problem,
    before: &Measured,
    after: &Measured,
) -> Vec<String> {
    let mut notes = Vec::new();
    for (g, items) in problem.constraints.iter().zip(&before.constraints) {
        let m = worst(items);
        if m.met() {
            continue;
        }
        let unit = item_unit(model, g);
        notes.push(format!(
            "The model as given does not meet {} ({}): {} is {} against {}, {} short.",
            g.label,
            g.key,
            m.item,
            with_unit(&value(m.value * unit.scale), &unit.unit),
            with_unit(&limit_shown(&m.limit, unit.scale), &unit.unit),
            relative_shown(-m.relative_margin, m.at_limit())
        ));
    }
    if notes.is_empty() {
        return notes;
    }
    for (g, (b, a)) in problem
        .objectives
        .iter()
        .zip(before.objectives.iter().zip(&after.objectives))
    {
        let (start, end) = (objective_value(g, b), objective_value(g, a));
        let worse = match (g.sense, g.target) {
            (_, Some(_)) | (Sense::Minimize, None) => end > start,
            (Sense::Maximize, None) => end < start,
        };
        if worse {
            let (shown_start, unit) = objective_shown(model, g, b);
            let (shown_end, _) = objective_shown(model, g, a);
            notes.push(format!(
                "{} is worse after ({} → {}) because the start was infeasible: the optimum is \
                 the best design that meets every constraint.",
                g.label,
                value(shown_start),
                with_unit(&value(shown_end), &unit)
            ));
        }
    }
    notes
}

#[allow(clippy::too_many_arguments)]
pub(super) fn build_report(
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
        note: "The starting point is the model as given (clamped into the range); a stiffness is a scale on the isolators' own, a tilt in degrees.".into(),
        header: ["variable", "kind", "start", "optimum"].map(String::from).to_vec(),
        rows: problem
            .variables
            .iter()
            .zip(baseline.iter().zip(&optimum.u))
            .map(|(v, (&start, &end))| {
                vec![
                    v.name.clone(),
                    kind_name(v).into(),
                    variable_value_text(v, start, model),
                    variable_value_text(v, end, model),
                ]
            })
            .collect(),
    };
    let objectives = Table {
        title: "Objectives".into(),
        note: "A frequency objective is shown as the frequency (the search minimises its distance to the target); a band as its worst relative margin; a sway or static load as the utilisation of its limit.".into(),
        header: ["objective", "target", "before", "after", "unit"]
            .map(String::from)
            .to_vec(),
        rows: problem
            .objectives
            .iter()
            .zip(before.objectives.iter().zip(&after.objectives))
            .map(|(g, (b, a))| {
                let (start, unit) = objective_shown(model, g, b);
                let (end, _) = objective_shown(model, g, a);
                let scale = item_unit(model, g).scale;
                vec![
                    format!("{} ({})", g.label, g.key),
                    g.target.map_or("—".into(), |t| value(t * scale)),
                    value(start),
                    value(end),
                    pretty_unit(&unit),
                ]
            })
            .collect(),
    };
    let constraints_table = Table {
        title: "Constraints".into(),
        note: "Each constraint's binding item after optimisation; the margin is negative when it is not met, and within the search's feasibility tolerance (1e-9 relative) of zero it is the limit reached.".into(),
        header: ["constraint", "item", "value", "limit", "margin", "unit", "relative", "before (relative)", "met"]
            .map(String::from)
            .to_vec(),
        rows: problem
            .constraints
            .iter()
            .zip(constraints)
            .zip(&before.constraints)
            .map(|((g, c), b)| {
                let unit = item_unit(model, g);
                let start = worst(b);
                let start_shown = relative_shown(start.relative_margin, start.at_limit());
                vec![
                    format!("{} ({})", c.label, c.key),
                    c.item.clone(),
                    value(c.value * unit.scale),
                    limit_shown(&c.limit, unit.scale),
                    margin_shown(c.margin, c.at_limit, unit.scale),
                    pretty_unit(&unit.unit),
                    relative_shown(c.relative_margin, c.at_limit),
                    if start.met() {
                        start_shown
                    } else {
                        format!("{start_shown} (not met)")
                    },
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
                    value(before.modes_hz[i]),
                    value(after.modes_hz[i]),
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
        .filter(|(g, _)| matches!(g.measure, Measure::Rms { .. } | Measure::Sway { .. }))
        .flat_map(|(g, (b, a))| {
            let unit = item_unit(model, g);
            // What the search resolves: its tolerance on the goal's largest value or limit.
            let largest = b
                .iter()
                .chain(a)
                .flat_map(|i| [i.value, bound_size(&i.limit)])
                .fold(0.0, |m: f64, v| m.max(v.abs()));
            let floor = FEASIBILITY_TOLERANCE * largest;
            let shown = move |v: f64| {
                if v != 0.0 && v.abs() < floor {
                    round_off(floor * unit.scale, "")
                } else {
                    value(v * unit.scale)
                }
            };
            b.iter().zip(a).map(move |(b, a)| {
                vec![
                    g.label.clone(),
                    a.label.clone(),
                    shown(b.value),
                    shown(a.value),
                    limit_shown(&a.limit, unit.scale),
                    pretty_unit(&unit.unit),
                ]
            })
        })
        .collect();
    if !rms_rows.is_empty() {
        tables.push(Table {
            title: "RMS response and sway space".into(),
            note: format!("RMS by the model's rule ({:?}) on its analysis grid; sway is 3σ deflection plus the static sag under 1 g.", model.rms_rule),
            header: ["goal", "item", "before", "after", "limit", "unit"].map(String::from).to_vec(),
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
                "The non-dominated feasible designs among all evaluations, by the first objective, each objective as the search scores it."
                    .into(),
            header,
            rows: optimum
                .pareto
                .iter()
                .map(|&i| {
                    let r = &optimum.history[i];
                    let mut row: Vec<String> = problem
                        .variables
                        .iter()
                        .zip(&r.u)
                        .map(|(v, &x)| variable_value_text(v, x, model))
                        .collect();
                    row.extend(r.evaluation.objectives.iter().map(|&o| value(o)));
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
