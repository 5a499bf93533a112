//! Variance-based sensitivity (SPEC §11). Matrices A and B of N rows of the k variables (here
//! from a scrambled Sobol sequence, dimensions 0..k for A and k..2k for B), AB_i = A with column
//! i from B; per row the runs f(A), f(B), f(AB_1) … f(AB_k), so N(k + 2) runs. First order
//! S_i = mean(f(B)·(f(AB_i) − f(A))) / V (Saltelli 2010), total S_Ti = mean((f(A) − f(AB_i))²) /
//! (2V) (Jansen 1999), V the variance over A and B together, the outputs centred on their mean
//! first. Confidence intervals: the percentile bootstrap over rows.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{Rng, SeedableRng};
use serde::Serialize;

/// Bootstrap resamples behind each confidence interval.
pub const BOOTSTRAP_RESAMPLES: usize = 200;
/// The stream of the bootstrap's generator, apart from any sample's.
const BOOTSTRAP_STREAM: u64 = u64::MAX;

/// The runs of one Saltelli row: which matrix each variable comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Run {
    A,
    B,
    /// A with column i from B.
    Ab(usize),
}

impl Run {
    /// Run `slot` of a row, 0..k + 2.
    pub fn of_slot(slot: usize) -> Run {
        match slot {
            0 => Run::A,
            1 => Run::B,
            s => Run::Ab(s - 2),
        }
    }

    /// The point of this run from the row's A and B values.
    pub fn point(self, a: &[f64], b: &[f64], x: &mut [f64]) {
        match self {
            Run::A => x.copy_from_slice(a),
            Run::B => x.copy_from_slice(b),
            Run::Ab(i) => {
                x.copy_from_slice(a);
                x[i] = b[i];
            }
        }
    }
}

/// The uniform numbers of Saltelli row `row` (A then B, 2k of them), from the Owen-scrambled
/// Sobol sequence: a function of (seed, row) only. Each lies inside (0, 1).
pub fn row_uniforms(row: usize, k: usize, seed: u64, u: &mut [f64]) {
    let seed = (seed ^ (seed >> 32)) as u32;
    for (d, u) in u.iter_mut().enumerate().take(2 * k) {
        let x = sobol_burley::sample(row as u32, d as u32, seed) as f64;
        // The f32 cell's centre: never exactly 0, whose quantile is infinite.
        *u = x + 0.5f64.powi(25);
    }
}

/// The largest number of variables the sequence supports (2k dimensions).
pub const MAX_VARIABLES: usize = sobol_burley::NUM_DIMENSIONS as usize / 2;

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Index {
    pub first_order: f64,
    pub total: f64,
    pub first_order_ci: [f64; 2],
    pub total_ci: [f64; 2],
}

/// The indices of every variable for one output, from its runs laid out row by row
/// (`runs[row·(k + 2) + slot]`, slots as [`Run::of_slot`]).
pub fn indices(runs: &[f64], k: usize, seed: u64) -> Vec<Index> {
    let n = runs.len() / (k + 2);
    let all_rows: Vec<usize> = (0..n).collect();
    let point = estimate(runs, k, &all_rows);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(BOOTSTRAP_STREAM);
    let mut first = vec![Vec::with_capacity(BOOTSTRAP_RESAMPLES); k];
    let mut total = vec![Vec::with_capacity(BOOTSTRAP_RESAMPLES); k];
    let mut rows = vec![0; n];
    for _ in 0..BOOTSTRAP_RESAMPLES {
        for r in rows.iter_mut() {
            *r = (rng.next_u64() % n as u64) as usize;
        }
        for (i, (s, t)) in estimate(runs, k, &rows).into_iter().enumerate() {
            first[i].push(s);
            total[i].push(t);
        }
    }
    let interval = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        [
            super::statistics::percentile(v, 0.025),
            super::statistics::percentile(v, 0.975),
        ]
    };
    point
        .into_iter()
        .enumerate()
        .map(|(i, (s, t))| Index {
            first_order: s,
            total: t,
            first_order_ci: interval(&mut first[i]),
            total_ci: interval(&mut total[i]),
        })
        .collect()
}

/// (S_i, S_Ti) of each variable over the given rows (repeats allowed: a bootstrap resample).
fn estimate(runs: &[f64], k: usize, rows: &[usize]) -> Vec<(f64, f64)> {
    let width = k + 2;
    let n = rows.len() as f64;
    let run = |row: usize, slot: usize| runs[row * width + slot];
    let mean = rows.iter().map(|&r| run(r, 0) + run(r, 1)).sum::<f64>() / (2.0 * n);
    let variance = rows
        .iter()
        .map(|&r| (run(r, 0) - mean).powi(2) + (run(r, 1) - mean).powi(2))
        .sum::<f64>()
        / (2.0 * n);
    (0..k)
        .map(|i| {
            let (mut first, mut total) = (0.0, 0.0);
            for &r in rows {
                let (a, b, ab) = (run(r, 0) - mean, run(r, 1) - mean, run(r, 2 + i) - mean);
                first += b * (ab - a);
                total += (a - ab) * (a - ab);
            }
            (first / n / variance, total / n / (2.0 * variance))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Ishigami: f = sin x1 + 7 sin² x2 + 0.1 x3⁴ sin x1, x ~ U(−π, π)³; exact indices from
    /// SPEC §11.
    #[test]
    fn ishigami_indices_within_0_01_at_n_2_14() {
        let (n, k) = (1 << 14, 3);
        let f = |x: &[f64]| x[0].sin() + 7.0 * x[1].sin().powi(2) + 0.1 * x[2].powi(4) * x[0].sin();
        let mut runs = Vec::with_capacity(n * (k + 2));
        let (mut u, mut x) = (vec![0.0; 2 * k], vec![0.0; k]);
        for row in 0..n {
            row_uniforms(row, k, 7, &mut u);
            let v: Vec<f64> = u.iter().map(|u| -PI + 2.0 * PI * u).collect();
            for slot in 0..k + 2 {
                Run::of_slot(slot).point(&v[..k], &v[k..], &mut x);
                runs.push(f(&x));
            }
        }
        let exact = [(0.3139, 0.5576), (0.4424, 0.4424), (0.0, 0.2437)];
        for (i, (index, (s, t))) in indices(&runs, k, 7).iter().zip(exact).enumerate() {
            assert!(
                (index.first_order - s).abs() < 0.01,
                "S{} = {index:?}",
                i + 1
            );
            assert!((index.total - t).abs() < 0.01, "ST{} = {index:?}", i + 1);
            assert!(index.first_order_ci[0] <= index.first_order);
            assert!(index.first_order <= index.first_order_ci[1]);
            assert!(index.total_ci[0] <= index.total && index.total <= index.total_ci[1]);
        }
    }
}
