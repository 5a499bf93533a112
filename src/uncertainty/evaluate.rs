//! One sample: the draws applied to a copy of the model, its modes (by order and tracked to the
//! nominal modes by MAC), the grid-rule RMS of the random outputs and the 3σ isolator deflections.

use super::schema::Study;
use super::targets::{Variable, apply, reset};
use crate::error::{Error, Result};
use crate::model::Model;
use crate::solve::random::repeated::{RepeatedGrid, Scratch, Wanted};
use crate::solve::{NamedResult, Quantity, mass_matrix, outputs, solve_modes};
use nalgebra::{Matrix6, Vector6};
use serde::Serialize;

/// What an output of the study is, with the keys `--json` prints.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum OutputKind {
    /// `tracking` is "order" (the N-th lowest) or "mac" (the mode most like nominal mode N).
    Frequency { mode: usize, tracking: &'static str },
    Rms {
        excitation: String,
        point: String,
        quantity: Quantity,
        component: String,
    },
    /// 3σ, the largest over the excitations.
    Deflection { isolator: String, component: String },
}

/// One tracked output.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudyOutput {
    pub name: String,
    #[serde(flatten)]
    pub kind: OutputKind,
    /// The nominal model's value.
    pub nominal: f64,
}

/// How an output's value follows from a solved sample.
#[derive(Debug, Clone)]
enum Source {
    Order(usize),
    Mac(usize),
    /// Index into the wanted mean squares.
    Rms(usize),
    /// The wanted mean squares of one isolator axis, one per excitation.
    Deflection(Vec<usize>),
}

/// The name prefix of frequencies tracked by MAC: `frequency.tracked.N`.
pub const TRACKED_PREFIX: &str = "frequency.tracked.";

/// Everything a sample shares with the others.
pub struct Evaluator<'a> {
    nominal: &'a Model,
    variables: &'a [Variable],
    /// Nominal mass matrix and mode shapes, for the MAC.
    mass: Matrix6<f64>,
    shapes: [Vector6<f64>; 6],
    sources: Vec<Source>,
    pub outputs: Vec<StudyOutput>,
    grid: RepeatedGrid,
    wanted_count: usize,
}

/// Per-thread working copy of the model and buffers.
pub struct Workspace {
    model: Model,
    grid: Scratch,
    mean_squares: Vec<f64>,
}

impl<'a> Evaluator<'a> {
    pub fn new(model: &'a Model, study: &'a Study) -> Result<Evaluator<'a>> {
        let modes = solve_modes(model)?;
        let names = output_names(model, study);
        let all = outputs(model);
        let mut wanted: Vec<Wanted> = Vec::new();
        let mut want = |w: Wanted| match wanted.iter().position(|x| *x == w) {
            Some(i) => i,
            None => {
                wanted.push(w);
                wanted.len() - 1
            }
        };
        let mut sources = Vec::new();
        let mut kinds = Vec::new();
        for (key, name) in &names {
            if let Some(n) = name.strip_prefix(TRACKED_PREFIX) {
                let mode = n
                    .parse::<usize>()
                    .ok()
                    .filter(|m| (1..=6).contains(m))
                    .ok_or_else(|| {
                        Error::model(
                            &model.source.path,
                            key,
                            format!("`{name}`: expected {TRACKED_PREFIX}N with N in 1..6"),
                        )
                    })?;
                sources.push(Source::Mac(mode - 1));
                kinds.push(OutputKind::Frequency {
                    mode,
                    tracking: "mac",
                });
                continue;
            }
            let result = NamedResult::resolve(model, name)
                .map_err(|m| Error::model(&model.source.path, key, m))?;
            match result {
                NamedResult::Frequency { mode } => {
                    sources.push(Source::Order(mode - 1));
                    kinds.push(OutputKind::Frequency {
                        mode,
                        tracking: "order",
                    });
                }
                NamedResult::Rms { excitation, output } => {
                    sources.push(Source::Rms(want(Wanted { excitation, output })));
                    let o = &all[output];
                    kinds.push(OutputKind::Rms {
                        excitation: model.excitations[excitation].name.clone(),
                        point: o.point.clone(),
                        quantity: o.quantity,
                        component: o.component.clone(),
                    });
                }
                NamedResult::Deflection { isolator, axis } => {
                    let point = format!("isolator:{}", model.isolators[isolator].name);
                    let component = ["p", "q", "r"][axis];
                    let output = all
                        .iter()
                        .position(|o| {
                            o.point == point
                                && o.quantity == Quantity::Deflection
                                && o.component == component
                        })
                        .ok_or_else(|| Error::Numerics(format!("no output {point}")))?;
                    let per_excitation = (0..model.excitations.len())
                        .map(|excitation| want(Wanted { excitation, output }))
                        .collect();
                    sources.push(Source::Deflection(per_excitation));
                    kinds.push(OutputKind::Deflection {
                        isolator: model.isolators[isolator].name.clone(),
                        component: component.to_string(),
                    });
                }
            }
        }
        let grid = RepeatedGrid::new(model, &modes, &wanted)?;
        let mut evaluator = Evaluator {
            nominal: model,
            variables: &study.variables,
            mass: mass_matrix(model),
            shapes: std::array::from_fn(|r| Vector6::from(modes.modes[r].shape)),
            sources,
            outputs: Vec::new(),
            grid,
            wanted_count: wanted.len(),
        };
        // The nominal values: every variable at its centre (factor 1, shift 0).
        let centre: Vec<f64> = study
            .variables
            .iter()
            .map(|v| if v.distribution.scale { 1.0 } else { 0.0 })
            .collect();
        let mut values = vec![0.0; names.len()];
        let mut ws = evaluator.workspace();
        evaluator.evaluate(&centre, &mut ws, &mut values)?;
        evaluator.outputs = names
            .into_iter()
            .zip(kinds)
            .zip(values)
            .map(|(((_, name), kind), nominal)| StudyOutput {
                name,
                kind,
                nominal,
            })
            .collect();
        Ok(evaluator)
    }

    pub fn workspace(&self) -> Workspace {
        Workspace {
            model: self.nominal.clone(),
            grid: Scratch::default(),
            mean_squares: vec![0.0; self.wanted_count],
        }
    }

    pub fn output_count(&self) -> usize {
        self.sources.len()
    }

    /// The outputs of the model with the variables at `x`, into `out` (one per output).
    pub fn evaluate(&self, x: &[f64], ws: &mut Workspace, out: &mut [f64]) -> Result<()> {
        reset(&mut ws.model, self.nominal);
        for (v, &value) in self.variables.iter().zip(x) {
            apply(&mut ws.model, v, value);
        }
        let modes = solve_modes(&ws.model)?;
        if self.wanted_count > 0 {
            self.grid
                .mean_squares(&ws.model, &modes, &mut ws.grid, &mut ws.mean_squares)?;
        }
        let tracked = self.sources.iter().any(|s| matches!(s, Source::Mac(_)));
        let by_mac = if tracked {
            self.mac_order(&modes.modes.iter().map(|m| m.shape).collect::<Vec<_>>())
        } else {
            [0; 6]
        };
        for (source, out) in self.sources.iter().zip(out) {
            *out = match source {
                Source::Order(r) => modes.modes[*r].frequency_hz,
                Source::Mac(r) => modes.modes[by_mac[*r]].frequency_hz,
                Source::Rms(w) => ws.mean_squares[*w].sqrt(),
                Source::Deflection(ws_) => {
                    3.0 * ws_
                        .iter()
                        .map(|&w| ws.mean_squares[w])
                        .fold(0.0, f64::max)
                        .sqrt()
                }
            };
        }
        Ok(())
    }

    /// For each nominal mode, the sample mode most like it: the pairs of largest MAC (with the
    /// nominal mass matrix) taken first, each mode used once.
    fn mac_order(&self, shapes: &[[f64; 6]]) -> [usize; 6] {
        let mut mac = [[0.0; 6]; 6];
        for (i, n) in self.shapes.iter().enumerate() {
            let mn = self.mass * n;
            for (j, s) in shapes.iter().enumerate() {
                let s = Vector6::from(*s);
                let ms = self.mass * s;
                let c = mn.dot(&s);
                mac[i][j] = c * c / (n.dot(&mn) * s.dot(&ms));
            }
        }
        let mut order = [usize::MAX; 6];
        let mut used = [false; 6];
        for _ in 0..6 {
            let mut best = (0, 0, -1.0);
            for (i, row) in mac.iter().enumerate() {
                for (j, &m) in row.iter().enumerate() {
                    if order[i] == usize::MAX && !used[j] && m > best.2 {
                        best = (i, j, m);
                    }
                }
            }
            order[best.0] = best.1;
            used[best.1] = true;
        }
        order
    }
}

/// The outputs to track, each with the key that asked for it: the section's `outputs` (or every
/// frequency by order and by MAC, every RMS and every deflection), then any limit's output
/// not among them.
fn output_names(model: &Model, study: &Study) -> Vec<(String, String)> {
    let mut names: Vec<(String, String)> = match &study.outputs {
        Some(list) => list
            .iter()
            .enumerate()
            .map(|(i, n)| (format!("uncertainty.outputs[{i}]"), n.clone()))
            .collect(),
        None => {
            let all = outputs(model);
            let mut v: Vec<String> = NamedResult::all(model)
                .iter()
                .map(|r| r.name(model, &all))
                .collect();
            // The frequencies by order come first; those tracked by MAC right after them.
            v.splice(6..6, (1..=6).map(|mode| format!("{TRACKED_PREFIX}{mode}")));
            v.into_iter()
                .map(|n| ("uncertainty.outputs".to_string(), n))
                .collect()
        }
    };
    for (i, l) in study.limits.iter().enumerate() {
        if !names.iter().any(|(_, n)| *n == l.output) {
            names.push((format!("uncertainty.limit[{i}].output"), l.output.clone()));
        }
    }
    names
}
