//! The search: differential evolution over the variables' bounds (rand/1/bin, F dithered per
//! generation, Deb's feasibility rules), then a COBYLA polish of the continuous variables from
//! the best member with the constraints' relative margins as inequalities. Random numbers come
//! from one ChaCha stream in a fixed order and a population is evaluated in parallel with its
//! results kept in member order, so the result does not depend on the number of threads.

use super::goals::{Evaluation, Evaluator};
use super::variables::apply_all;
use crate::error::Result;
use crate::progress::Progress;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use std::cell::RefCell;

/// A constraint as COBYLA takes it: ≥ 0 when met.
type ConstraintFn<'a> = Box<dyn Fn(&[f64], &mut ()) -> f64 + 'a>;

/// A relative constraint violation below this counts as met (COBYLA ends on the boundary).
pub const FEASIBILITY_TOLERANCE: f64 = 1e-9;
/// Crossover rate of the differential evolution.
const CROSSOVER: f64 = 0.9;
/// The population has converged when every member lies within this fraction of each
/// variable's range of the best one, or when every member is feasible and their costs agree to
/// [`COST_TOLERANCE`] (a flat optimum, such as a kinetic-energy fraction near 1, that only the
/// polish can resolve further).
const SPREAD_TOLERANCE: f64 = 1e-3;
const COST_TOLERANCE: f64 = 1e-6;
/// Generations without the best member improving by [`COST_TOLERANCE`] that end the global
/// stage as converged: the population keeps finding the same optimum.
const STALL_GENERATIONS: usize = 10;

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Stage {
    Global,
    Polish,
}

/// One evaluated design, in evaluation order.
#[derive(Debug, Clone)]
pub struct Record {
    pub stage: Stage,
    /// The weighting searched (0 unless a Pareto set is asked for).
    pub weighting: usize,
    pub u: Vec<f64>,
    pub cost: f64,
    pub evaluation: Evaluation,
}

impl Record {
    pub fn feasible(&self) -> bool {
        self.evaluation.violation <= FEASIBILITY_TOLERANCE
    }

    /// Deb's rules: feasible beats infeasible, then the lower cost, or the lower violation.
    pub fn better_than(&self, other: &Record) -> bool {
        match (self.feasible(), other.feasible()) {
            (true, true) => self.cost < other.cost,
            (true, false) => true,
            (false, true) => false,
            (false, false) => self.evaluation.violation < other.evaluation.violation,
        }
    }
}

/// How one weighting's search ended.
#[derive(Debug, Clone)]
pub struct Outcome {
    pub best: Record,
    /// The global stage's spread fell below tolerance and the polish ended on its tolerance.
    pub converged: bool,
    pub notes: Vec<String>,
}

pub struct Search<'a, 'b> {
    pub evaluator: &'b Evaluator<'a>,
    pub weights: Vec<f64>,
    pub weighting: usize,
    pub budget: usize,
    pub seed: u64,
    pub progress: &'b dyn Progress,
}

impl Search<'_, '_> {
    fn record(&self, stage: Stage, u: Vec<f64>) -> Result<Record> {
        if self.progress.is_cancelled() {
            return Err(crate::Error::Cancelled);
        }
        let design = apply_all(&self.evaluator.problem.variables, &u, self.evaluator.base);
        let evaluation = self.evaluator.evaluate_design(&design)?;
        Ok(Record {
            stage,
            weighting: self.weighting,
            cost: self.evaluator.cost(&evaluation.objectives, &self.weights),
            u,
            evaluation,
        })
    }

    fn evaluate_all(&self, stage: Stage, members: Vec<Vec<f64>>) -> Result<Vec<Record>> {
        let out = members
            .into_par_iter()
            .map(|u| self.record(stage, u))
            .collect::<Result<Vec<_>>>()?;
        self.progress.inc(out.len() as u64);
        Ok(out)
    }

    /// Runs both stages, appending every evaluation to `history`.
    pub fn run(&self, history: &mut Vec<Record>) -> Result<Outcome> {
        let variables = &self.evaluator.problem.variables;
        let bounds: Vec<[f64; 2]> = variables.iter().map(|v| v.bounds()).collect();
        let continuous = variables.iter().filter(|v| !v.is_discrete()).count();
        // The polish needs a few simplex rebuilds per continuous variable; the rest is global.
        let polish_budget = if continuous > 0 {
            (self.budget * 3 / 10)
                .max(20 * (continuous + 1))
                .min(self.budget / 2)
        } else {
            0
        };
        let global_budget = self.budget - polish_budget;
        let (best, global_converged) = self.evolve(&bounds, global_budget, history)?;
        let mut notes = Vec::new();
        if !global_converged {
            notes.push(format!(
                "the global stage used its budget ({global_budget} evaluations) before the population converged"
            ));
        }
        let (best, polished) = if continuous > 0 {
            self.polish(
                &bounds,
                best,
                self.budget - history_len(history, self.weighting),
                history,
            )?
        } else {
            (best, true)
        };
        if !polished {
            notes.push(
                "the local polish used the rest of the budget before reaching its tolerance".into(),
            );
        }
        // Frequencies put on their targets to round-off are the answer, whatever the population
        // or the simplex still spread: no further evaluation can improve them.
        let on_target = self.on_target(&best);
        if let Some(distance) = on_target {
            notes = vec![format!(
                "every objective is a frequency on its target (largest distance {distance:.1e} \
                 of the target) in a feasible design"
            )];
        }
        Ok(Outcome {
            converged: (global_converged && polished) || on_target.is_some(),
            best,
            notes,
        })
    }

    /// The largest relative distance of a frequency to its target when every objective is one
    /// within [`FEASIBILITY_TOLERANCE`] of it and the design is feasible.
    fn on_target(&self, best: &Record) -> Option<f64> {
        let objectives = &self.evaluator.problem.objectives;
        let all_targets = objectives.iter().all(|g| {
            matches!(g.measure, super::problem::Measure::Frequency { .. }) && g.target.is_some()
        });
        let distance = best
            .evaluation
            .objectives
            .iter()
            .copied()
            .fold(0.0, f64::max);
        (!objectives.is_empty()
            && all_targets
            && best.feasible()
            && distance <= FEASIBILITY_TOLERANCE)
            .then_some(distance)
    }

    fn evolve(
        &self,
        bounds: &[[f64; 2]],
        budget: usize,
        history: &mut Vec<Record>,
    ) -> Result<(Record, bool)> {
        let variables = &self.evaluator.problem.variables;
        let size = self.evaluator.problem.population.min(budget).max(4);
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let mut members: Vec<Vec<f64>> = vec![variables.iter().map(|v| v.baseline()).collect()];
        while members.len() < size {
            members.push(
                bounds
                    .iter()
                    .map(|[lo, hi]| lo + rng.random::<f64>() * (hi - lo))
                    .collect(),
            );
        }
        let mut population = self.evaluate_all(Stage::Global, members)?;
        history.extend(population.iter().cloned());
        let mut used = population.len();
        let mut converged = false;
        let mut stalled = 0;
        let mut leader = population[best_index(&population)].clone();
        while used + size <= budget {
            let best = best_index(&population);
            if population[best].better_than(&leader) {
                let gain = leader.cost - population[best].cost;
                let feasible_now = population[best].feasible() && leader.feasible();
                if !feasible_now || gain > COST_TOLERANCE * leader.cost.abs().max(1.0) {
                    stalled = 0;
                }
                leader = population[best].clone();
            }
            if spread(&population, best, bounds) <= SPREAD_TOLERANCE
                || flat(&population, population[best].cost)
                || stalled >= STALL_GENERATIONS
            {
                converged = true;
                break;
            }
            stalled += 1;
            let f = 0.5 + 0.5 * rng.random::<f64>();
            let trials: Vec<Vec<f64>> = (0..size)
                .map(|i| {
                    let [a, b, c] = distinct(&mut rng, size, i);
                    let j_rand = rng.random_range(0..bounds.len());
                    let x = &population[i].u;
                    (0..bounds.len())
                        .map(|j| {
                            let [lo, hi] = bounds[j];
                            if j != j_rand && rng.random::<f64>() >= CROSSOVER {
                                return x[j];
                            }
                            let v =
                                population[a].u[j] + f * (population[b].u[j] - population[c].u[j]);
                            // Out of bounds: land between the parent and the violated bound.
                            let r = rng.random::<f64>();
                            if v < lo {
                                lo + r * (x[j] - lo)
                            } else if v > hi {
                                hi - r * (hi - x[j])
                            } else {
                                v
                            }
                        })
                        .collect()
                })
                .collect();
            let trials = self.evaluate_all(Stage::Global, trials)?;
            used += trials.len();
            history.extend(trials.iter().cloned());
            for (slot, trial) in population.iter_mut().zip(trials) {
                if !slot.better_than(&trial) {
                    *slot = trial;
                }
            }
        }
        let best = population.swap_remove(best_index(&population));
        Ok((best, converged))
    }

    /// COBYLA on the continuous variables, scaled to [0, 1], discrete ones fixed.
    fn polish(
        &self,
        bounds: &[[f64; 2]],
        start: Record,
        budget: usize,
        history: &mut Vec<Record>,
    ) -> Result<(Record, bool)> {
        let variables = &self.evaluator.problem.variables;
        let free: Vec<usize> = (0..variables.len())
            .filter(|&i| !variables[i].is_discrete())
            .collect();
        let fixed: Vec<f64> = start
            .u
            .iter()
            .zip(variables)
            .map(|(u, v)| v.snap(*u))
            .collect();
        let to_u = |z: &[f64]| -> Vec<f64> {
            let mut u = fixed.clone();
            for (k, &i) in free.iter().enumerate() {
                let [lo, hi] = bounds[i];
                u[i] = lo + z[k].clamp(0.0, 1.0) * (hi - lo);
            }
            u
        };
        let z0: Vec<f64> = free
            .iter()
            .map(|&i| (fixed[i] - bounds[i][0]) / (bounds[i][1] - bounds[i][0]))
            .collect();
        let cache: RefCell<Vec<Record>> = RefCell::new(Vec::new());
        let failure: RefCell<Option<crate::Error>> = RefCell::new(None);
        // Objective and constraints ask for the same point in turn: evaluate it once.
        let at = |z: &[f64], read: &dyn Fn(&Record) -> f64| -> f64 {
            let u = to_u(z);
            if let Some(r) = cache.borrow().iter().rev().find(|r| r.u == u) {
                return read(r);
            }
            match self.record(Stage::Polish, u) {
                Ok(r) => {
                    let v = read(&r);
                    self.progress.inc(1);
                    cache.borrow_mut().push(r);
                    v
                }
                Err(e) => {
                    failure.borrow_mut().get_or_insert(e);
                    f64::MAX / 4.0
                }
            }
        };
        let objective = |z: &[f64], _: &mut ()| at(z, &|r| r.cost);
        let constraints: Vec<ConstraintFn<'_>> = (0..self.evaluator.problem.constraints.len())
            .map(|c| {
                let at = &at;
                Box::new(move |z: &[f64], _: &mut ()| {
                    at(z, &|r| r.evaluation.constraints[c].relative_margin)
                }) as ConstraintFn<'_>
            })
            .collect();
        let refs: Vec<&dyn cobyla::Func<()>> = constraints
            .iter()
            .map(|b| b as &dyn cobyla::Func<()>)
            .collect();
        let unit = vec![(0.0, 1.0); free.len()];
        let tolerances = cobyla::StopTols {
            xtol_rel: 1e-7,
            xtol_abs: vec![1e-10; free.len()],
            ..Default::default()
        };
        let status = cobyla::minimize(
            objective,
            &z0,
            &unit,
            &refs,
            (),
            budget.max(free.len() + 2),
            cobyla::RhoBeg::All(0.05),
            Some(tolerances),
        );
        drop(refs);
        drop(constraints);
        if let Some(e) = failure.into_inner() {
            return Err(e);
        }
        let polished =
            matches!(status, Ok((s, _, _)) if !matches!(s, cobyla::SuccessStatus::MaxEvalReached));
        let evaluated = cache.into_inner();
        let mut best = start;
        for r in &evaluated {
            if r.better_than(&best) {
                best = r.clone();
            }
        }
        history.extend(evaluated);
        Ok((best, polished))
    }
}

fn history_len(history: &[Record], weighting: usize) -> usize {
    history.iter().filter(|r| r.weighting == weighting).count()
}

fn best_index(population: &[Record]) -> usize {
    let mut best = 0;
    for (i, r) in population.iter().enumerate() {
        if r.better_than(&population[best]) {
            best = i;
        }
    }
    best
}

/// The largest distance of a member from the best, as a fraction of each variable's range.
fn spread(population: &[Record], best: usize, bounds: &[[f64; 2]]) -> f64 {
    population
        .iter()
        .flat_map(|r| {
            r.u.iter()
                .zip(&population[best].u)
                .zip(bounds)
                .map(|((a, b), [lo, hi])| (a - b).abs() / (hi - lo))
        })
        .fold(0.0, f64::max)
}

/// Every member feasible, and the costs within [`COST_TOLERANCE`] of the best (relative to it,
/// or absolute near zero).
fn flat(population: &[Record], best: f64) -> bool {
    population
        .iter()
        .all(|r| r.feasible() && (r.cost - best).abs() <= COST_TOLERANCE * best.abs().max(1.0))
}

/// Three member indices, distinct from each other and from `i`.
fn distinct(rng: &mut ChaCha8Rng, size: usize, i: usize) -> [usize; 3] {
    let mut picked = [usize::MAX; 3];
    for k in 0..3 {
        picked[k] = loop {
            let c = rng.random_range(0..size);
            if c != i && !picked[..k].contains(&c) {
                break c;
            }
        };
    }
    picked
}
