//! The grid-rule mean square of chosen outputs, solved again and again for perturbed copies of one
//! model (an uncertainty study). What the copies share is computed once: the analysis grid (unless
//! it is spaced about the modes), ω on it, the ASD levels and — for the trapezoid rule — each
//! frequency's integration weight times its level, so that a sample's mean square is a dot product
//! of |H|² with fixed weights and no PSD is stored.

use super::transfer::{BLOCK, Transfer, WeightedGrid, modal_damping};
use super::{Kinematics, Output, kinematics_into, outputs, refuse_undamped, solve_random_grid};
use crate::error::Result;
use crate::model::{FrequencySpec, Model, RmsRule, frequency_grid};
use crate::solve::Modes;

/// One output of one excitation: indices into `model.excitations` and into [`outputs`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Wanted {
    pub excitation: usize,
    pub output: usize,
}

/// The shared part of the study; see the module note.
pub struct RepeatedGrid {
    /// Per excitation that has wanted outputs: its index, the wanted outputs (positions in the
    /// caller's list and output indices) and, on a fixed grid, what its levels give.
    excitations: Vec<ExcitationPart>,
    /// The fixed grid, or None when it follows the modes.
    grid: Option<Vec<f64>>,
    /// The fixed grid for the fused trapezoid kernel.
    weighted: Option<WeightedGrid>,
    rule: RmsRule,
}

struct ExcitationPart {
    excitation: usize,
    /// (position in the caller's list, index into [`outputs`]).
    outputs: Vec<(usize, usize)>,
    /// Trapezoid: w_k·S(f_k) (padded for the fused kernel); log-log: S(f_k). Empty when the
    /// grid follows the modes.
    weights: Vec<f64>,
}

/// Per-thread scratch space, reused from sample to sample.
#[derive(Default)]
pub struct Scratch {
    kinematics: Vec<Kinematics>,
    gains: Vec<[f64; BLOCK]>,
    sums: Vec<f64>,
    /// Log-log rule only: the PSDs, which its nonlinear rule needs whole.
    psd: Vec<Vec<f64>>,
}

impl RepeatedGrid {
    /// Prepares the study for `wanted` outputs of `model` (whose nominal modes are `modes`).
    pub fn new(model: &Model, modes: &Modes, wanted: &[Wanted]) -> Result<RepeatedGrid> {
        let follows_modes = model.frequencies.iter().any(FrequencySpec::follows_modes);
        let grid = (!follows_modes).then(|| frequency_grid(&model.frequencies, &[]));
        let mut excitations: Vec<ExcitationPart> = Vec::new();
        for (position, w) in wanted.iter().enumerate() {
            match excitations
                .iter_mut()
                .find(|e| e.excitation == w.excitation)
            {
                Some(e) => e.outputs.push((position, w.output)),
                None => excitations.push(ExcitationPart {
                    excitation: w.excitation,
                    outputs: vec![(position, w.output)],
                    weights: Vec::new(),
                }),
            }
        }
        let all = outputs(model);
        let weighted = grid
            .as_deref()
            .filter(|_| model.rms_rule == RmsRule::Trapezoid)
            .map(WeightedGrid::new);
        for part in &mut excitations {
            let excitation = &model.excitations[part.excitation];
            // The nominal solve checks the grid and the ASD table once, with the usual messages.
            let chosen: Vec<Output> = part.outputs.iter().map(|&(_, o)| all[o].clone()).collect();
            let nominal_grid = grid
                .clone()
                .unwrap_or_else(|| frequency_grid(&model.frequencies, &modes.frequencies_hz()));
            solve_random_grid(
                model,
                modes,
                excitation,
                &nominal_grid,
                model.rms_rule,
                &chosen,
            )?;
            if let Some(f) = &grid {
                let mut levels = vec![0.0; f.len()];
                // Cannot fail: the nominal solve above evaluated the same levels.
                excitation.asd.levels_model_units(f, &mut levels);
                part.weights = match model.rms_rule {
                    RmsRule::Trapezoid => trapezoid_weights(f)
                        .zip(&levels)
                        .map(|(w, s)| w * s)
                        .collect(),
                    RmsRule::Loglog => levels,
                };
                if let Some(w) = &weighted {
                    w.pad(&mut part.weights);
                }
            }
        }
        Ok(RepeatedGrid {
            excitations,
            grid,
            weighted,
            rule: model.rms_rule,
        })
    }

    /// The mean square of every wanted output of a perturbed copy of the model, in the order of
    /// the `wanted` list given to [`RepeatedGrid::new`].
    pub fn mean_squares(
        &self,
        model: &Model,
        modes: &Modes,
        scratch: &mut Scratch,
        out: &mut [f64],
    ) -> Result<()> {
        let Some(grid) = &self.grid else {
            return self.mean_squares_on_modal_grid(model, modes, out);
        };
        kinematics_into(model, &mut scratch.kinematics);
        for part in &self.excitations {
            let excitation = &model.excitations[part.excitation];
            let transfer = Transfer::new(
                model,
                modes,
                modal_damping(model, modes),
                &excitation.direction,
                part.outputs.iter().map(|&(_, o)| scratch.kinematics[o]),
            );
            refuse_undamped(model, modes, &transfer.modal_damping)?;
            let count = part.outputs.len();
            scratch.sums.clear();
            scratch.sums.resize(count, 0.0);
            let fused = self
                .weighted
                .as_ref()
                .is_some_and(|w| transfer.weighted_sums(w, &part.weights, &mut scratch.sums));
            if fused {
                for (o, &(position, _)) in part.outputs.iter().enumerate() {
                    out[position] = scratch.sums[o];
                }
                continue;
            }
            scratch.gains.resize(count, [0.0; BLOCK]);
            if self.rule == RmsRule::Loglog {
                scratch.psd.resize_with(count, Vec::new);
                scratch.psd.iter_mut().for_each(Vec::clear);
            }
            for (frequencies, weights) in grid.chunks(BLOCK).zip(part.weights.chunks(BLOCK)) {
                transfer.gains(frequencies, &mut scratch.gains);
                for (o, gains) in scratch.gains.iter().enumerate() {
                    let gains = &gains[..frequencies.len()];
                    match self.rule {
                        RmsRule::Trapezoid => {
                            scratch.sums[o] += dot(gains, &weights[..gains.len()])
                        }
                        RmsRule::Loglog => {
                            scratch.psd[o].extend(gains.iter().zip(weights).map(|(g, s)| g * s))
                        }
                    }
                }
            }
            for (o, &(position, _)) in part.outputs.iter().enumerate() {
                out[position] = match self.rule {
                    RmsRule::Trapezoid => scratch.sums[o],
                    RmsRule::Loglog => {
                        super::statistics::moments(grid, &scratch.psd[o], self.rule).0
                    }
                };
            }
        }
        Ok(())
    }

    /// A grid spaced about the modes moves with them: the ordinary grid solve, sample by sample.
    fn mean_squares_on_modal_grid(
        &self,
        model: &Model,
        modes: &Modes,
        out: &mut [f64],
    ) -> Result<()> {
        let grid = frequency_grid(&model.frequencies, &modes.frequencies_hz());
        let all = outputs(model);
        for part in &self.excitations {
            let chosen: Vec<Output> = part.outputs.iter().map(|&(_, o)| all[o].clone()).collect();
            let excitation = &model.excitations[part.excitation];
            let responses = solve_random_grid(model, modes, excitation, &grid, self.rule, &chosen)?;
            for (&(position, _), r) in part.outputs.iter().zip(responses) {
                out[position] = r.rms * r.rms;
            }
        }
        Ok(())
    }
}

/// The trapezoid rule as weights: Σ ½(y_k + y_k+1)(f_k+1 − f_k) = Σ w_k y_k with
/// w_k = ½(f_k+1 − f_k−1), the ends taking half their one segment.
fn trapezoid_weights(f: &[f64]) -> impl Iterator<Item = f64> + '_ {
    let n = f.len();
    (0..n).map(move |k| {
        let next = f[(k + 1).min(n - 1)];
        let previous = f[k.saturating_sub(1)];
        0.5 * (next - previous)
    })
}

/// Σ a_k b_k in four running sums, so the additions do not wait on each other.
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut sums = [0.0; 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (a4.remainder(), b4.remainder());
    for (x, y) in a4.zip(b4) {
        for lane in 0..4 {
            sums[lane] += x[lane] * y[lane];
        }
    }
    for (x, y) in ra.iter().zip(rb) {
        sums[0] += x * y;
    }
    (sums[0] + sums[1]) + (sums[2] + sums[3])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::solve_modes;
    use std::path::Path;

    /// The paper's case made asymmetric (so no response is pure round-off), with variants for
    /// the direct path (isolator dampers) and the log-log rule.
    fn model(extra: &str, rule: &str) -> Model {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/vane1958/model.toml");
        let text = std::fs::read_to_string(&path)
            .unwrap()
            .replace("cg = [635.0, 406.4, 254.0]", "cg = [600.0, 420.0, 300.0]")
            .replace("direction = [0.0, 0.0, 1.0]", "direction = [0.2, 0.1, 1.0]")
            .replacen(
                "stiffness = { axial = 4027.92, radial = 4027.92 }",
                &format!("stiffness = {{ axial = 5000.0, radial = 3000.0 }}\n{extra}"),
                1,
            );
        Model::from_toml(
            &format!("{text}\n[random]\nrms_rule = \"{rule}\"\n"),
            &path,
            String::new(),
        )
        .unwrap()
    }

    /// Every output's repeated mean square against the ordinary grid solve's RMS², to round-off.
    #[test]
    fn repeated_mean_squares_match_the_grid_solve() {
        for (extra, rule) in [
            ("", "trapezoid"),
            ("damping = { p = 2.0, q = 1.0, r = 1.0 }", "trapezoid"),
            ("", "loglog"),
        ] {
            let m = model(extra, rule);
            let modes = solve_modes(&m).unwrap();
            let all = outputs(&m);
            let wanted: Vec<Wanted> = (0..all.len())
                .map(|output| Wanted {
                    excitation: 0,
                    output,
                })
                .collect();
            let repeated = RepeatedGrid::new(&m, &modes, &wanted).unwrap();
            let mut got = vec![0.0; wanted.len()];
            repeated
                .mean_squares(&m, &modes, &mut Scratch::default(), &mut got)
                .unwrap();
            let grid = frequency_grid(&m.frequencies, &modes.frequencies_hz());
            let reference =
                solve_random_grid(&m, &modes, &m.excitations[0], &grid, m.rms_rule, &all).unwrap();
            for ((o, r), g) in all.iter().zip(&reference).zip(&got) {
                let expected = r.rms * r.rms;
                assert!(
                    (g - expected).abs() <= 1e-12 * expected,
                    "{extra} {rule} {} {} {}: {g} vs {expected}",
                    o.point,
                    o.quantity.name(),
                    o.component
                );
            }
        }
    }
}
