//! Several objectives as a Pareto set: the search is repeated over a lattice of weightings, and
//! the non-dominated feasible designs among all the evaluations are returned.

use super::problem::{Goal, Sense};
use super::search::Record;

/// The declared weights first, then a simplex lattice of weightings (`points` of them for two
/// objectives; pure, pairwise-even and equal weightings for more).
pub fn weightings(declared: &[f64], points: usize) -> Vec<Vec<f64>> {
    let m = declared.len();
    let divisions = if m == 2 { points - 1 } else { 2 };
    let mut out = vec![declared.to_vec()];
    let mut lattice = Vec::new();
    lattice_points(m, divisions, &mut Vec::new(), &mut lattice);
    for w in lattice {
        let w: Vec<f64> = w.iter().map(|&k| k as f64 / divisions as f64).collect();
        if !out.iter().any(|o| proportional(o, &w)) {
            out.push(w);
        }
    }
    out
}

fn lattice_points(m: usize, left: usize, prefix: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
    if prefix.len() == m - 1 {
        prefix.push(left);
        out.push(prefix.clone());
        prefix.pop();
        return;
    }
    for k in (0..=left).rev() {
        prefix.push(k);
        lattice_points(m, left - k, prefix, out);
        prefix.pop();
    }
}

fn proportional(a: &[f64], b: &[f64]) -> bool {
    let (sa, sb): (f64, f64) = (a.iter().sum(), b.iter().sum());
    a.iter()
        .zip(b)
        .all(|(x, y)| (x / sa - y / sb).abs() < 1e-12)
}

/// Objective values oriented so that smaller is better.
fn oriented(goals: &[Goal], values: &[f64]) -> Vec<f64> {
    goals
        .iter()
        .zip(values)
        .map(|(g, v)| {
            if g.sense == Sense::Maximize && g.target.is_none() {
                -v
            } else {
                *v
            }
        })
        .collect()
}

/// Objective values closer than this (relative) are one value: designs that differ only by
/// round-off are one point of the front, not two that dominate each other by 1e-16.
const SAME: f64 = 1e-9;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= SAME * a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
}

/// a is no worse than b everywhere and better somewhere, beyond round-off.
fn dominates(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y || close(*x, *y))
        && a.iter().zip(b).any(|(x, y)| x < y && !close(*x, *y))
}

/// Indices of the feasible records no other feasible record dominates, one per distinct
/// objective vector, ordered by the first objective.
pub fn non_dominated(history: &[Record], goals: &[Goal]) -> Vec<usize> {
    let points: Vec<(usize, Vec<f64>)> = history
        .iter()
        .enumerate()
        .filter(|(_, r)| r.feasible())
        .map(|(i, r)| (i, oriented(goals, &r.evaluation.objectives)))
        .collect();
    let mut front: Vec<(usize, Vec<f64>)> = Vec::new();
    for (i, p) in &points {
        let same = |q: &Vec<f64>| q.iter().zip(p).all(|(a, b)| close(*a, *b));
        if points.iter().any(|(_, q)| dominates(q, p)) || front.iter().any(|(_, q)| same(q)) {
            continue;
        }
        front.push((*i, p.clone()));
    }
    front.sort_by(|a, b| a.1[0].total_cmp(&b.1[0]).then(a.0.cmp(&b.0)));
    front.into_iter().map(|(i, _)| i).collect()
}
