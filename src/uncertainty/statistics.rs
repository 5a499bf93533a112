//! Statistics of one output over the Monte Carlo samples: moments, percentiles, Wilks' one-sided
//! tolerance limits and the probability of violating a limit with its confidence interval.

use serde::Serialize;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub mean: f64,
    /// Sample standard deviation (n − 1).
    pub std: f64,
    pub min: f64,
    pub max: f64,
    pub p01: f64,
    pub p05: f64,
    pub p50: f64,
    pub p95: f64,
    pub p99: f64,
    /// Bounds that hold 95 % of the population with 50 % confidence (Wilks, one-sided each).
    pub wilks_95_50: Option<Bounds>,
    /// Bounds that hold 99 % of the population with 90 % confidence.
    pub wilks_99_90: Option<Bounds>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Bounds {
    pub lower: f64,
    pub upper: f64,
}

impl Summary {
    pub fn of(values: &[f64]) -> Summary {
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let n = sorted.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
        let p = |q: f64| percentile(&sorted, q);
        let wilks = |coverage, confidence| {
            wilks_rank(sorted.len(), coverage, confidence).map(|m| Bounds {
                lower: sorted[m - 1],
                upper: sorted[sorted.len() - m],
            })
        };
        Summary {
            mean,
            std: var.sqrt(),
            min: sorted[0],
            max: sorted[sorted.len() - 1],
            p01: p(0.01),
            p05: p(0.05),
            p50: p(0.50),
            p95: p(0.95),
            p99: p(0.99),
            wilks_95_50: wilks(0.95, 0.50),
            wilks_99_90: wilks(0.99, 0.90),
        }
    }
}

/// The q-quantile of sorted values, interpolated linearly between order statistics at
/// (n − 1)·q (the common "type 7" definition).
pub fn percentile(sorted: &[f64], q: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * q;
    let (lo, frac) = (h.floor() as usize, h - h.floor());
    match sorted.get(lo + 1) {
        Some(next) => sorted[lo] + frac * (next - sorted[lo]),
        None => sorted[lo],
    }
}

/// Wilks' rank: the largest m such that the m-th largest of n samples exceeds the `coverage`
/// quantile with at least `confidence`, i.e. P(Binomial(n, 1 − coverage) ≥ m) ≥ confidence.
/// None when even the largest sample does not reach the confidence (n too small).
pub fn wilks_rank(n: usize, coverage: f64, confidence: f64) -> Option<usize> {
    // P(fewer than m of the n samples above the quantile) = Σ_{i<m} C(n,i) (1−γ)^i γ^(n−i),
    // summed in logarithms since γ^n underflows for large n.
    let (ln_q, ln_p) = ((1.0 - coverage).ln(), coverage.ln());
    let mut ln_choose = 0.0;
    let mut below = 0.0;
    let mut best = None;
    for m in 1..=n {
        let i = m - 1;
        if i > 0 {
            ln_choose += ((n - i + 1) as f64).ln() - (i as f64).ln();
        }
        below += (ln_choose + i as f64 * ln_q + (n - i) as f64 * ln_p).exp();
        if 1.0 - below >= confidence {
            best = Some(m);
        } else {
            break;
        }
    }
    best
}

/// A probability estimated from `count` of `n` samples with its 95 % Wilson score interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Probability {
    pub count: usize,
    pub probability: f64,
    pub ci95: [f64; 2],
}

impl Probability {
    pub fn of(count: usize, n: usize) -> Probability {
        const Z: f64 = 1.959_963_984_540_054;
        let (k, n_f) = (count as f64, n as f64);
        let p = k / n_f;
        let centre = (p + Z * Z / (2.0 * n_f)) / (1.0 + Z * Z / n_f);
        let half =
            Z / (1.0 + Z * Z / n_f) * (p * (1.0 - p) / n_f + Z * Z / (4.0 * n_f * n_f)).sqrt();
        Probability {
            count,
            probability: p,
            ci95: [(centre - half).max(0.0), (centre + half).min(1.0)],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilks_59_samples_is_the_classic_95_95() {
        // 59 runs: the largest bounds the 95 % quantile with 95 % confidence (0.95^59 = 0.0485).
        assert_eq!(wilks_rank(59, 0.95, 0.95), Some(1));
        assert_eq!(wilks_rank(58, 0.95, 0.95), None);
        // 93 runs give the second largest (Wilks' second order).
        assert_eq!(wilks_rank(93, 0.95, 0.95), Some(2));
        assert_eq!(wilks_rank(92, 0.95, 0.95), Some(1));
    }

    #[test]
    fn percentiles_interpolate_between_order_statistics() {
        let v: Vec<f64> = (0..=100).map(f64::from).collect();
        assert_eq!(percentile(&v, 0.05), 5.0);
        assert_eq!(percentile(&[1.0, 3.0], 0.25), 1.5);
    }

    #[test]
    fn wilson_interval_of_zero_events() {
        // 0 of 100: the upper end is z²/(n + z²).
        let p = Probability::of(0, 100);
        let z2 = 1.959_963_984_540_054f64.powi(2);
        assert!((p.ci95[1] - z2 / (100.0 + z2)).abs() < 1e-12);
        assert!(p.ci95[0].abs() < 1e-15);
    }
}
