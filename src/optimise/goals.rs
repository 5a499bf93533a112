//! What a goal measures on a solved design, as items (one per mode, isolator axis, …) each with
//! its limit; a constraint's margin is its worst item's, an objective's value folds the items.

use super::problem::{Goal, Limit, Measure, Problem, Sense};
use super::search::FEASIBILITY_TOLERANCE;
use super::variables::Design;
use crate::error::{Error, Result};
use crate::model::{Model, frequency_grid};
use crate::solve::modal::DOF_NAMES;
use crate::solve::random::{Quantity, outputs, solve_random_grid};
use crate::solve::{Modes, NamedResult, rigid_transfer, solve_modes};
use nalgebra::Vector6;
use serde::Serialize;

/// One measured value against its limit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Item {
    pub label: String,
    pub value: f64,
    #[serde(skip)]
    pub limit: Limit,
}

impl Item {
    /// Margin in the value's units (≥ 0 when the limit is met) and relative to the limit.
    pub fn margin(&self) -> (f64, f64) {
        let v = self.value;
        let rel = |m: f64, l: f64| if l != 0.0 { m / l.abs() } else { m };
        match self.limit {
            Limit::None => (f64::INFINITY, f64::INFINITY),
            Limit::AtLeast(l) => (v - l, rel(v - l, l)),
            Limit::AtMost(u) => (u - v, rel(u - v, u)),
            Limit::Between(l, u) => {
                let (a, b) = ((v - l, rel(v - l, l)), (u - v, rel(u - v, u)));
                if a.1 <= b.1 { a } else { b }
            }
            Limit::Outside(l, u) => {
                let (a, b) = ((l - v, rel(l - v, l)), (v - u, rel(v - u, u)));
                if a.1 >= b.1 { a } else { b }
            }
        }
    }

    /// value / limit for an upper limit (the utilisation of a clearance or a rating).
    fn utilisation(&self) -> f64 {
        match self.limit {
            Limit::AtMost(u) if u != 0.0 => self.value / u,
            _ => self.value,
        }
    }
}

/// A constraint's state: its worst item.
#[derive(Debug, Clone, PartialEq)]
pub struct Margin {
    pub item: String,
    pub value: f64,
    pub limit: Limit,
    /// In the value's units; negative when violated.
    pub margin: f64,
    pub relative_margin: f64,
}

impl Margin {
    /// Met, to the search's feasibility tolerance.
    pub fn met(&self) -> bool {
        self.relative_margin >= -FEASIBILITY_TOLERANCE
    }

    /// On the limit to that tolerance: round-off either side of zero (−2.2e-16) is neither a
    /// margin nor a violation.
    pub fn at_limit(&self) -> bool {
        self.relative_margin.abs() <= FEASIBILITY_TOLERANCE
    }
}

/// Everything one design evaluation yields.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    pub frequencies_hz: [f64; 6],
    /// Raw objective values, in the problem's order.
    pub objectives: Vec<f64>,
    pub constraints: Vec<Margin>,
    /// Σ max(0, −relative margin): zero for a feasible design.
    pub violation: f64,
}

/// Evaluates designs of one problem; the objectives' scales come from the model as given.
pub struct Evaluator<'a> {
    pub base: &'a Model,
    pub problem: &'a Problem,
    /// Per excitation, the output indices (into [`outputs`]) the goals read.
    random: Vec<Vec<usize>>,
    /// Per isolator, the output indices of its p, q, r deflection.
    deflection: Vec<[usize; 3]>,
    scales: Vec<f64>,
}

impl<'a> Evaluator<'a> {
    pub fn new(base: &'a Model, problem: &'a Problem) -> Result<Evaluator<'a>> {
        let all = outputs(base);
        let deflection = base
            .isolators
            .iter()
            .map(|iso| {
                let point = format!("isolator:{}", iso.name);
                std::array::from_fn(|axis| {
                    all.iter()
                        .position(|o| {
                            o.point == point
                                && o.quantity == Quantity::Deflection
                                && o.component == ["p", "q", "r"][axis]
                        })
                        .unwrap_or(0)
                })
            })
            .collect::<Vec<[usize; 3]>>();
        let mut random = vec![Vec::new(); base.excitations.len()];
        let goals = problem.objectives.iter().chain(&problem.constraints);
        for goal in goals.clone() {
            match &goal.measure {
                Measure::Rms {
                    result: NamedResult::Rms { excitation, output },
                    ..
                } => random[*excitation].push(*output),
                Measure::Sway { isolators, .. } => {
                    for list in random.iter_mut() {
                        list.extend(isolators.iter().flat_map(|&i| deflection[i]));
                    }
                }
                _ => {}
            }
        }
        for list in random.iter_mut() {
            list.sort_unstable();
            list.dedup();
        }
        if random.iter().any(|l| !l.is_empty()) && base.frequencies.is_empty() {
            return Err(Error::model(
                &base.source.path,
                "frequencies",
                "missing: rms and sway goals need the random response's analysis grid",
            ));
        }
        for goal in goals {
            needs_part_data(base, problem, goal)?;
        }
        let mut evaluator = Evaluator {
            base,
            problem,
            random,
            deflection,
            scales: vec![1.0; problem.objectives.len()],
        };
        let design = Design {
            model: base.clone(),
            parts: vec![None; base.isolators.len()],
        };
        let start = evaluator.evaluate_design(&design)?;
        evaluator.scales = problem
            .objectives
            .iter()
            .zip(&start.objectives)
            .map(|(g, v)| match (&g.measure, g.target) {
                (Measure::Rms { .. }, _) | (Measure::Frequency { .. }, None) => {
                    v.abs().max(f64::MIN_POSITIVE)
                }
                _ => 1.0,
            })
            .collect();
        Ok(evaluator)
    }

    /// The weighted, scaled sum to minimise.
    pub fn cost(&self, objectives: &[f64], weights: &[f64]) -> f64 {
        self.problem
            .objectives
            .iter()
            .zip(objectives)
            .zip(weights.iter().zip(&self.scales))
            .map(|((g, v), (w, s))| {
                let signed = if g.sense == Sense::Maximize && g.target.is_none() {
                    -v
                } else {
                    *v
                };
                w * signed / s
            })
            .sum()
    }

    pub fn evaluate_design(&self, design: &Design) -> Result<Evaluation> {
        let measured = self.measure(design)?;
        let objectives: Vec<f64> = self
            .problem
            .objectives
            .iter()
            .zip(&measured.objectives)
            .map(|(g, items)| objective_value(g, items))
            .collect();
        let constraints: Vec<Margin> = measured.constraints.iter().map(|i| worst(i)).collect();
        let violation = constraints
            .iter()
            .map(|m| (-m.relative_margin).max(0.0))
            .fold(0.0, |a, b| a + b);
        Ok(Evaluation {
            frequencies_hz: measured.modes_hz,
            objectives,
            constraints,
            violation,
        })
    }

    /// Every goal's items on one design.
    pub fn measure(&self, design: &Design) -> Result<Measured> {
        let model = &design.model;
        let modes = solve_modes(model)?;
        let rms = self.random_rms(model, &modes)?;
        // Each sample: the design with one draw of the [uncertainty] variables on top.
        let mut samples = Vec::new();
        if let Some(s) = &self.problem.samples {
            for x in &s.draws {
                let mut sample = design.clone();
                for (v, &value) in s.variables.iter().zip(x) {
                    crate::uncertainty::targets::apply(&mut sample.model, v, value);
                }
                let modes = solve_modes(&sample.model)?;
                let rms = self.random_rms(&sample.model, &modes)?;
                samples.push((sample, modes, rms));
            }
        }
        let items = |g: &Goal| {
            let nominal = self.items(g, design, &modes, &rms);
            let Some(statistic) = g.statistic else {
                return nominal;
            };
            let per_sample: Vec<Vec<Item>> = samples
                .iter()
                .map(|(d, m, r)| self.items(g, d, m, r))
                .collect();
            nominal
                .into_iter()
                .enumerate()
                .map(|(k, item)| {
                    let mut values: Vec<f64> = per_sample.iter().map(|p| p[k].value).collect();
                    Item {
                        label: format!("{} ({})", item.label, statistic.name()),
                        value: statistic.of(&mut values),
                        limit: item.limit,
                    }
                })
                .collect()
        };
        Ok(Measured {
            modes_hz: std::array::from_fn(|i| modes.modes[i].frequency_hz),
            objectives: self.problem.objectives.iter().map(items).collect(),
            constraints: self.problem.constraints.iter().map(items).collect(),
            modes,
        })
    }

    /// RMS by the model's rule of the outputs the goals read, indexed [excitation][output].
    fn random_rms(&self, model: &Model, modes: &Modes) -> Result<Vec<Vec<f64>>> {
        let all = outputs(model);
        let mut rms = vec![vec![0.0; all.len()]; model.excitations.len()];
        if self.random.iter().all(Vec::is_empty) {
            return Ok(rms);
        }
        let grid = frequency_grid(&model.frequencies, &modes.frequencies_hz());
        for (e, wanted) in self.random.iter().enumerate() {
            if wanted.is_empty() {
                continue;
            }
            let chosen: Vec<_> = wanted.iter().map(|&i| all[i].clone()).collect();
            let grid_rms = solve_random_grid(
                model,
                modes,
                &model.excitations[e],
                &grid,
                model.rms_rule,
                &chosen,
            )?;
            for (&i, r) in wanted.iter().zip(grid_rms) {
                rms[e][i] = r.rms;
            }
        }
        Ok(rms)
    }

    fn items(&self, goal: &Goal, design: &Design, modes: &Modes, rms: &[Vec<f64>]) -> Vec<Item> {
        let f = |i: usize| modes.modes[i].frequency_hz;
        let item = |label: String, value: f64, limit: Limit| Item {
            label,
            value,
            limit,
        };
        match &goal.measure {
            Measure::Frequency { mode } => {
                vec![item(format!("mode {}", mode + 1), f(*mode), goal.limit)]
            }
            Measure::Band { modes: list } => list
                .iter()
                .map(|&m| item(format!("mode {}", m + 1), f(m), goal.limit))
                .collect(),
            Measure::Separation { modes: list } => list
                .windows(2)
                .map(|w| {
                    let ratio = if f(w[0]) > 0.0 {
                        f(w[1]) / f(w[0])
                    } else {
                        1.0
                    };
                    item(
                        format!("mode {} / mode {}", w[1] + 1, w[0] + 1),
                        ratio,
                        goal.limit,
                    )
                })
                .collect(),
            Measure::Decoupling { dof } => {
                let ke = |r: usize, j: usize| modes.modes[r].kinetic_energy_fraction[j];
                let (label, value) = match dof {
                    Some(j) => {
                        let r = (0..6)
                            .max_by(|&a, &b| ke(a, *j).total_cmp(&ke(b, *j)))
                            .unwrap_or(0);
                        (format!("mode {}, {}", r + 1, DOF_NAMES[*j]), ke(r, *j))
                    }
                    None => {
                        let dominant = |r: usize| (0..6).map(|j| ke(r, j)).fold(0.0, f64::max);
                        let r = (0..6)
                            .min_by(|&a, &b| dominant(a).total_cmp(&dominant(b)))
                            .unwrap_or(0);
                        (format!("mode {}", r + 1), dominant(r))
                    }
                };
                vec![item(label, value, goal.limit)]
            }
            Measure::Rms { result, name } => {
                let value = match result {
                    NamedResult::Rms { excitation, output } => rms[*excitation][*output],
                    _ => 0.0,
                };
                vec![item(name.clone(), value, goal.limit)]
            }
            Measure::Sway {
                isolators,
                clearance,
                gravity,
            } => {
                let sag = static_deflections(design, modes, gravity);
                let mut out = Vec::new();
                for &i in isolators {
                    // Without its own clearance the goal reads the part's; the model as given
                    // (before a part is chosen) has no limit to show.
                    let limit = clearance.map(|c| c.map(Limit::AtMost)).unwrap_or_else(|| {
                        [design.parts[i]
                            .as_ref()
                            .map_or(Limit::None, |p| Limit::AtMost(p.allowed_deflection));
                            3]
                    });
                    for axis in 0..3 {
                        let three_sigma = rms
                            .iter()
                            .map(|e| 3.0 * e[self.deflection[i][axis]])
                            .fold(0.0, f64::max);
                        out.push(item(
                            format!(
                                "{} {}",
                                design.model.isolators[i].name,
                                ["p", "q", "r"][axis]
                            ),
                            three_sigma + sag[i][axis].abs(),
                            limit[axis],
                        ));
                    }
                }
                out
            }
            Measure::StaticLoad {
                isolators,
                rated_load,
                gravity,
            } => {
                let sag = static_deflections(design, modes, gravity);
                isolators
                    .iter()
                    .map(|&i| {
                        let iso = &design.model.isolators[i];
                        let force: f64 = (0..3)
                            .map(|a| (iso.stiffness[a] * sag[i][a]).powi(2))
                            .sum::<f64>()
                            .sqrt();
                        let rating = rated_load.or(design.parts[i].as_ref().map(|p| p.rated_load));
                        item(
                            iso.name.clone(),
                            force,
                            rating.map_or(Limit::None, Limit::AtMost),
                        )
                    })
                    .collect()
            }
        }
    }
}

/// One design's items per goal, and its modes.
pub struct Measured {
    pub modes_hz: [f64; 6],
    pub modes: Modes,
    pub objectives: Vec<Vec<Item>>,
    pub constraints: Vec<Vec<Item>>,
}

/// A deflection far beyond any clearance, for a design with a mechanism (no static solution);
/// finite, so the local search still sees a number.
const NO_STATIC_SOLUTION: f64 = 1e12;

/// Each isolator's p, q, r deflection under 1 g of body weight along `gravity`.
fn static_deflections(
    design: &Design,
    modes: &Modes,
    gravity: &nalgebra::Vector3<f64>,
) -> Vec<[f64; 3]> {
    let model = &design.model;
    let Some(unit) = modes.static_deflection_1g else {
        return vec![[NO_STATIC_SOLUTION; 3]; model.isolators.len()];
    };
    let x: Vector6<f64> = (0..3).map(|a| Vector6::from(unit[a]) * gravity[a]).sum();
    model
        .isolators
        .iter()
        .map(|iso| {
            let local = iso.axes.transpose() * rigid_transfer(&iso.position, &model.body.cg) * x;
            [local.x, local.y, local.z]
        })
        .collect()
}

/// An objective's value from its items (see `Measure`).
pub fn objective_value(goal: &Goal, items: &[Item]) -> f64 {
    match (&goal.measure, goal.target) {
        (Measure::Frequency { .. }, Some(t)) => (items[0].value - t).abs() / t,
        (Measure::Frequency { .. } | Measure::Decoupling { .. } | Measure::Rms { .. }, None) => {
            items[0].value
        }
        (Measure::Band { .. }, _) => items
            .iter()
            .map(|i| i.margin().1)
            .fold(f64::INFINITY, f64::min),
        (Measure::Separation { .. }, _) => {
            items.iter().map(|i| i.value).fold(f64::INFINITY, f64::min)
        }
        (Measure::Sway { .. } | Measure::StaticLoad { .. }, _) => {
            items.iter().map(Item::utilisation).fold(0.0, f64::max)
        }
        (_, Some(_)) => items[0].value,
    }
}

/// The item with the smallest relative margin.
pub fn worst(items: &[Item]) -> Margin {
    let mut best: Option<(&Item, (f64, f64))> = None;
    for i in items {
        let m = i.margin();
        if best.is_none_or(|(_, b)| m.1 < b.1) {
            best = Some((i, m));
        }
    }
    match best {
        Some((i, (margin, relative_margin))) => Margin {
            item: i.label.clone(),
            value: i.value,
            limit: i.limit,
            margin,
            relative_margin,
        },
        None => Margin {
            item: String::new(),
            value: 0.0,
            limit: Limit::None,
            margin: 0.0,
            relative_margin: 0.0,
        },
    }
}

pub fn limit_text(l: &Limit) -> String {
    match *l {
        Limit::None => "none".into(),
        Limit::AtLeast(v) => format!("≥ {v}"),
        Limit::AtMost(v) => format!("≤ {v}"),
        Limit::Between(a, b) => format!("{a} to {b}"),
        Limit::Outside(a, b) => format!("outside {a} to {b}"),
    }
}

/// A sway or static-load goal without its own clearance or rating reads the catalogue part of
/// each isolator, so every checked isolator must be chosen from a catalogue.
fn needs_part_data(base: &Model, problem: &Problem, goal: &Goal) -> Result<()> {
    use super::problem::VariableKind;
    let (isolators, what) = match &goal.measure {
        Measure::Sway {
            isolators,
            clearance: None,
            ..
        } => (isolators, "clearance"),
        Measure::StaticLoad {
            isolators,
            rated_load: None,
            ..
        } => (isolators, "rated_load"),
        _ => return Ok(()),
    };
    for &i in isolators {
        let from_catalogue = problem.variables.iter().any(|v| {
            matches!(&v.kind, VariableKind::Catalogue { isolators, .. } if isolators.contains(&i))
        });
        if !from_catalogue {
            return Err(Error::model(
                &base.source.path,
                format!("{}.{what}", goal.key),
                format!(
                    "isolator {} is not chosen from a catalogue, so give `{what}`",
                    base.isolators[i].name
                ),
            ));
        }
    }
    Ok(())
}
