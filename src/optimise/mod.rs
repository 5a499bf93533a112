//! Optimisation of the isolation layout (SPEC §12): stiffness scales, tilts, positions and
//! catalogue parts of the isolators, searched against frequency, decoupling, response,
//! sway-space and static-load goals. Every evaluation is the native solution the rest of the
//! harness verifies against Nastran.
//!
//! - `problem.rs` and `goal_rules.rs` the validation of the `[optimise]` section as written
//!   (its schema is the model file's, `model::schema::optimise`);
//! - `variables.rs` the variables applied to a copy of the model, and the catalogue CSV;
//! - `goals.rs` what each goal measures and its margin;
//! - `search.rs` differential evolution, then a COBYLA polish;
//! - `pareto.rs` the non-dominated set; `output.rs` the optimised model file and history.

mod goal_rules;
mod goals;
mod output;
mod pareto;
mod problem;
mod search;
mod variables;

pub use crate::model::schema::optimise::OptimiseFile;
pub use goals::{
    Evaluation, Evaluator, Item, Margin, Measured, limit_text, objective_value, worst,
};
pub use output::{
    describe as describe_variable, history_csv, optimised_model_toml,
    value_text as variable_value_text,
};
pub use pareto::non_dominated;
pub use problem::{
    Goal, Limit, Measure, Problem, Samples, Sense, Statistic, Variable, VariableKind,
};
pub use search::{FEASIBILITY_TOLERANCE, Record, Stage};
pub use variables::{Design, Part, apply_all, read_catalogue};

use crate::error::Result;
use crate::model::Model;
use crate::progress::Progress;
use search::Search;

/// The result of one optimisation.
#[derive(Debug, Clone)]
pub struct Optimum {
    /// Search coordinates of the chosen design.
    pub u: Vec<f64>,
    pub best: Record,
    /// Every evaluation, in order.
    pub history: Vec<Record>,
    pub converged: bool,
    /// Budget and convergence notes.
    pub notes: Vec<String>,
    /// With `pareto = true`: indices into `history` of the non-dominated feasible designs,
    /// ordered by the first objective.
    pub pareto: Vec<usize>,
}

/// Runs the search. `progress` is advanced once per evaluation; a cancel meanwhile stops the
/// search with `Error::Cancelled`.
pub fn optimise(model: &Model, problem: &Problem, progress: &dyn Progress) -> Result<Optimum> {
    let evaluator = Evaluator::new(model, problem)?;
    let declared: Vec<f64> = problem.objectives.iter().map(|g| g.weight).collect();
    let weightings = if problem.pareto {
        pareto::weightings(&declared, problem.pareto_points)
    } else {
        vec![declared.clone()]
    };
    progress.set_length(problem.max_evaluations as u64);
    let budget = problem.max_evaluations / weightings.len();
    let mut history = Vec::new();
    let mut chosen: Option<search::Outcome> = None;
    let mut notes = Vec::new();
    let mut converged = true;
    for (k, weights) in weightings.iter().enumerate() {
        let outcome = Search {
            evaluator: &evaluator,
            weights: weights.clone(),
            weighting: k,
            budget,
            seed: problem.seed.wrapping_add(k as u64),
            progress,
        }
        .run(&mut history)?;
        converged &= outcome.converged;
        let prefix = if weightings.len() > 1 {
            format!("weighting {}: ", k + 1)
        } else {
            String::new()
        };
        notes.extend(outcome.notes.iter().map(|n| format!("{prefix}{n}")));
        // The design written out is the one for the declared weights (the first weighting).
        if k == 0 {
            chosen = Some(outcome);
        }
    }
    let Some(chosen) = chosen else {
        return Err(crate::Error::Numerics("no weighting was searched".into()));
    };
    let pareto = if problem.pareto {
        non_dominated(&history, &problem.objectives)
    } else {
        Vec::new()
    };
    Ok(Optimum {
        u: chosen.best.u.clone(),
        best: chosen.best,
        history,
        converged,
        notes,
        pareto,
    })
}
