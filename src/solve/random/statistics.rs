//! Integrals of tabulated PSDs (the analysis grid's rule and a converged one) and the statistics
//! that follow from them: RMS, N0 and the expected peak.

use super::transfer::Transfer;
use crate::error::{Error, Result};
use crate::model::{Asd, RmsRule};

/// ∫ y df over the tabulated points by `rule`.
pub fn integral(frequencies: &[f64], y: &[f64], rule: RmsRule) -> f64 {
    frequencies
        .windows(2)
        .zip(y.windows(2))
        .map(|(f, y)| match rule {
            RmsRule::Trapezoid => trapezoid(f[0], f[1], y[0], y[1]),
            RmsRule::Loglog => power_law(f[0], f[1], y[0], y[1]),
        })
        .sum()
}

fn trapezoid(f0: f64, f1: f64, y0: f64, y1: f64) -> f64 {
    0.5 * (y0 + y1) * (f1 - f0)
}

/// Exact integral of the straight line through (f0, y0), (f1, y1) on log-log axes:
/// y = y0 (f/f0)^n gives (y1 f1 − y0 f0)/(n + 1). A zero end has no logarithm: trapezoid there.
fn power_law(f0: f64, f1: f64, y0: f64, y1: f64) -> f64 {
    if y0 <= 0.0 || y1 <= 0.0 {
        return trapezoid(f0, f1, y0, y1);
    }
    let span = (f1 / f0).ln();
    let n1 = (y1 / y0).ln() / span + 1.0;
    if n1.abs() < 1e-8 {
        // n = −1: y0 f0 ln(f1/f0), with the first-order term of the expansion in n + 1.
        y0 * f0 * span * (1.0 + 0.5 * n1 * span)
    } else {
        (y1 * f1 - y0 * f0) / n1
    }
}

/// ∫ f² y df, the second spectral moment (in Hz²) by `rule`.
pub fn second_moment(frequencies: &[f64], y: &[f64], rule: RmsRule) -> f64 {
    let f2y: Vec<f64> = frequencies.iter().zip(y).map(|(f, y)| f * f * y).collect();
    integral(frequencies, &f2y, rule)
}

/// Davenport's expected largest peak of a stationary Gaussian process over `duration_s`:
/// σ·(√(2 ln ν₀T) + γ/√(2 ln ν₀T)), γ = 0.5772 (Euler's constant), ν₀ = N0. It needs ν₀T > 1
/// (at least one expected zero crossing); below that there is no peak statistic to give.
pub fn expected_peak(sigma: f64, n0_hz: f64, duration_s: f64) -> Option<f64> {
    let crossings = n0_hz * duration_s;
    (crossings > 1.0).then(|| {
        let root = (2.0 * crossings.ln()).sqrt();
        sigma * (root + 0.577_215_664_901_532_9 / root)
    })
}

/// Gauss–Legendre 8-point nodes and weights on [−1, 1] (exact for degree ≤ 15).
const GAUSS_8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// Relative agreement between two refinement levels at which the exact integral is accepted.
const EXACT_TOLERANCE: f64 = 1e-10;
/// Refinement levels (each halves every panel) before giving up on the tolerance.
const MAX_LEVELS: usize = 6;
/// The widest panel, as a frequency ratio, away from the modes and breakpoints.
const MAX_PANEL_RATIO: f64 = 1.1;
/// Panel edges around each mode at f_r(1 + mζ_r) for these m: fine inside the half-power band,
/// coarser on the flanks.
const MODE_EDGES: [f64; 17] = [
    -16.0, -8.0, -4.0, -2.0, -1.0, -0.5, -0.25, -0.125, 0.0, 0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0,
    16.0,
];

/// ∫ |H_o|² S_a df over [f_lo, f_hi] for every output, with S_a interpolated log-log between
/// its breakpoints. Panels break at the ASD breakpoints (where S_a has a kink) and cluster around
/// each mode's half-power band; Gauss–Legendre on each panel, every panel halved until two
/// levels agree within [`EXACT_TOLERANCE`] for every output. The flag says whether they did.
pub fn exact_integrals(
    transfer: &Transfer,
    asd: &Asd,
    (f_lo, f_hi): (f64, f64),
    natural_hz: &[f64],
) -> Result<(Vec<f64>, bool)> {
    let mut edges = vec![f_lo, f_hi];
    edges.extend(asd.points.iter().map(|p| p[0]));
    for (&fr, &zeta) in natural_hz.iter().zip(&transfer.modal_damping) {
        edges.extend(MODE_EDGES.iter().map(|m| fr * (1.0 + m * zeta)));
    }
    edges.retain(|&f| f >= f_lo && f <= f_hi);
    edges.sort_by(f64::total_cmp);
    edges.dedup_by(|b, a| *b - *a <= 1e-12 * *a);
    let mut panels = Vec::new();
    for w in edges.windows(2) {
        let parts = ((w[1] / w[0]).ln() / MAX_PANEL_RATIO.ln()).ceil().max(1.0) as usize;
        let ratio = (w[1] / w[0]).powf(1.0 / parts as f64);
        let mut f = w[0];
        for i in 0..parts {
            let next = if i + 1 == parts { w[1] } else { f * ratio };
            panels.push((f, next));
            f = next;
        }
    }

    let mut gains = vec![0.0; transfer.output_count()];
    let mut integrate = |panels: &[(f64, f64)]| -> Result<Vec<f64>> {
        let mut sums = vec![0.0; gains.len()];
        for &(a, b) in panels {
            let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
            for (x, w) in GAUSS_8 {
                let f = mid + half * x;
                let s = asd.level_model_units(f).ok_or_else(|| outside(asd, f))?;
                transfer.gains(f, &mut gains);
                for (sum, g) in sums.iter_mut().zip(&gains) {
                    *sum += w * half * g * s;
                }
            }
        }
        Ok(sums)
    };
    let mut previous = integrate(&panels)?;
    let mut converged = false;
    for _ in 0..MAX_LEVELS {
        panels = panels
            .iter()
            .flat_map(|&(a, b)| [(a, 0.5 * (a + b)), (0.5 * (a + b), b)])
            .collect();
        let current = integrate(&panels)?;
        converged = current
            .iter()
            .zip(&previous)
            .all(|(c, p)| (c - p).abs() <= EXACT_TOLERANCE * c.abs() + f64::MIN_POSITIVE);
        previous = current;
        if converged {
            break;
        }
    }
    Ok((previous, converged))
}

/// The error for a frequency the ASD table does not cover (and may not extrapolate to).
pub fn outside(asd: &Asd, f: f64) -> Error {
    let (f0, f1) = asd.range();
    Error::Numerics(format!(
        "{f} Hz is outside the ASD table ({f0} to {f1} Hz) and the table may not be extrapolated"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_8_is_exact_to_degree_15() {
        for n in 0..=15 {
            let sum: f64 = GAUSS_8.iter().map(|(x, w)| w * x.powi(n)).sum();
            let exact = if n % 2 == 0 {
                2.0 / (n + 1) as f64
            } else {
                0.0
            };
            assert!((sum - exact).abs() < 1e-15, "degree {n}: {sum} vs {exact}");
        }
    }

    #[test]
    fn power_law_is_exact_for_power_laws() {
        // y = f^-2 from 10 to 20: ∫ = 1/10 − 1/20.
        let f = [10.0, 20.0];
        let y = [0.01, 0.0025];
        assert!((integral(&f, &y, RmsRule::Loglog) - 0.05).abs() < 1e-15);
        // y = 1/f: ln 2.
        assert!((integral(&f, &[0.1, 0.05], RmsRule::Loglog) - 2f64.ln()).abs() < 1e-15);
        // Flat: the trapezoid and the power law agree.
        assert!((integral(&f, &[3.0, 3.0], RmsRule::Loglog) - 30.0).abs() < 1e-12);
        assert_eq!(integral(&f, &[3.0, 3.0], RmsRule::Trapezoid), 30.0);
    }

    #[test]
    fn davenport_peak() {
        // ν₀T = e^8: √16 = 4, + 0.5772/4.
        let p = expected_peak(2.0, 8f64.exp(), 1.0).unwrap();
        assert!((p - 2.0 * (4.0 + 0.577_215_664_901_532_9 / 4.0)).abs() < 1e-12);
        assert_eq!(expected_peak(1.0, 0.5, 1.0), None);
    }
}
