//! Integrals of tabulated PSDs (the analysis grid's rule and a converged one) and the statistics
//! that follow from them: RMS, N0 and the expected peak.

use super::transfer::{BLOCK, Transfer};
use crate::error::{Error, Result};
use crate::model::{Asd, RmsRule};

/// ∫ y df and ∫ f² y df (the spectral moments m0 and m2) over the tabulated points by `rule`;
/// f²·y is interpolated the same way as y (log-log: f² times a power law is a power law).
pub fn moments(frequencies: &[f64], y: &[f64], rule: RmsRule) -> (f64, f64) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above.
        return unsafe { moments_avx2(frequencies, y, rule) };
    }
    moments_portable(frequencies, y, rule)
}

/// The same code compiled for 4-wide vectors: the four running sums are the vector's lanes,
/// and without FMA contraction the bits are the same as the portable build's.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn moments_avx2(frequencies: &[f64], y: &[f64], rule: RmsRule) -> (f64, f64) {
    moments_portable(frequencies, y, rule)
}

#[inline(always)]
fn moments_portable(frequencies: &[f64], y: &[f64], rule: RmsRule) -> (f64, f64) {
    match rule {
        RmsRule::Trapezoid => sum_segments(frequencies, y, trapezoid_segment),
        RmsRule::Loglog => sum_segments(frequencies, y, power_law),
    }
}

/// Σ segment(f_k, f_k+1, y_k, y_k+1) and the same for f²·y.
#[inline(always)]
fn sum_segments(
    frequencies: &[f64],
    y: &[f64],
    segment: impl Fn(f64, f64, f64, f64) -> f64,
) -> (f64, f64) {
    let n = frequencies.len().min(y.len());
    if n < 2 {
        return (0.0, 0.0);
    }
    let (f0, f1, y0, y1) = (
        &frequencies[..n - 1],
        &frequencies[1..n],
        &y[..n - 1],
        &y[1..n],
    );
    // m0 and m2 in separate passes, each with one kind of running sum, so the four lanes are
    // what the compiler puts side by side in a vector.
    let m0 = lane_sums(f0, f1, y0, y1, &segment);
    let m2 = lane_sums(f0, f1, y0, y1, |f0, f1, y0, y1| {
        segment(f0, f1, f0 * f0 * y0, f1 * f1 * y1)
    });
    (m0, m2)
}

/// Σ term(f0_k, f1_k, y0_k, y1_k) in four running sums (lanes), not one: a single chain of
/// dependent additions is what would limit the speed. Segment k goes to lane k mod 4, the tail
/// past the last full four to lane 0; the lanes are added pairwise at the end.
#[inline(always)]
fn lane_sums(
    f0: &[f64],
    f1: &[f64],
    y0: &[f64],
    y1: &[f64],
    term: impl Fn(f64, f64, f64, f64) -> f64,
) -> f64 {
    let mut sums = [0.0; 4];
    let chunks = f0
        .chunks_exact(4)
        .zip(f1.chunks_exact(4))
        .zip(y0.chunks_exact(4))
        .zip(y1.chunks_exact(4));
    for (((a, b), c), d) in chunks {
        for lane in 0..4 {
            sums[lane] += term(a[lane], b[lane], c[lane], d[lane]);
        }
    }
    let tail = f0.len() / 4 * 4;
    for k in tail..f0.len() {
        sums[0] += term(f0[k], f1[k], y0[k], y1[k]);
    }
    (sums[0] + sums[1]) + (sums[2] + sums[3])
}

/// ∫y dx over one interval by the trapezoid rule: the mean of its ends times its width.
#[inline(always)]
pub fn trapezoid_segment(f0: f64, f1: f64, y0: f64, y1: f64) -> f64 {
    0.5 * (y0 + y1) * (f1 - f0)
}

/// ∫y dx by the trapezoid rule over the given lines (the rule Nastran and the paper use), for a
/// tabulated curve such as a measured PSD.
pub fn trapezoid(x: &[f64], y: &[f64]) -> f64 {
    x.windows(2)
        .zip(y.windows(2))
        .map(|(x, y)| trapezoid_segment(x[0], x[1], y[0], y[1]))
        .sum()
}

/// Exact integral of the straight line through (f0, y0), (f1, y1) on log-log axes:
/// y = y0 (f/f0)^n gives (y1 f1 − y0 f0)/(n + 1). A zero end has no logarithm: trapezoid there.
fn power_law(f0: f64, f1: f64, y0: f64, y1: f64) -> f64 {
    if y0 <= 0.0 || y1 <= 0.0 {
        return trapezoid_segment(f0, f1, y0, y1);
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

/// Kronrod 15-point nodes on [0, 1] (mirrored to [−1, 0]) with their weights, and the weights
/// of the embedded 7-point Gauss rule on the odd nodes (QUADPACK's QK15).
const KRONROD_15: [(f64, f64); 8] = [
    (0.991_455_371_120_812_6, 0.022_935_322_010_529_225),
    (0.949_107_912_342_758_5, 0.063_092_092_629_978_55),
    (0.864_864_423_359_769_1, 0.104_790_010_322_250_18),
    (0.741_531_185_599_394_4, 0.140_653_259_715_525_92),
    (0.586_087_235_467_691_1, 0.169_004_726_639_267_9),
    (0.405_845_151_377_397_2, 0.190_350_578_064_785_4),
    (0.207_784_955_007_898_5, 0.204_432_940_075_298_9),
    (0.0, 0.209_482_141_084_727_83),
];
const GAUSS_7: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// The converged integral is accepted when the summed error estimates |K15 − G7| of the panels
/// are below this fraction of the integral, for every output. The estimate is pessimistic: the
/// Kronrod value it bounds is far more accurate than that.
const EXACT_TOLERANCE: f64 = 1e-9;
/// Bisection rounds, and panels, before giving up on the tolerance: bounded time and memory
/// whatever the integrand does.
const MAX_ROUNDS: usize = 30;
const MAX_PANELS: usize = 50_000;
/// The widest starting panel, as a frequency ratio.
const MAX_PANEL_RATIO: f64 = 1.5;
/// Starting panel edges around each mode at f_r(1 + mζ_r): the half-power band and its flanks.
const MODE_EDGES: [f64; 9] = [-10.0, -3.0, -1.0, -0.3, 0.0, 0.3, 1.0, 3.0, 10.0];

/// ∫ |H_o|² S_a df over [f_lo, f_hi] for every output, with S_a interpolated log-log between its
/// breakpoints. Panels start at the ASD breakpoints (where S_a has a kink) and around each mode's
/// half-power band; each panel is integrated by the 15-point Gauss–Kronrod rule, and the panels
/// whose error estimate |K15 − G7| is largest are bisected until the estimates sum to less than
/// [`EXACT_TOLERANCE`] of the integral, or to less than the output's `floor`, for every output.
/// The floor lets an output that is pure round-off (a component the drive leaves at zero, whose
/// relative error never shrinks) count as converged. The flag says whether all did.
pub fn exact_integrals(
    transfer: &Transfer,
    asd: &Asd,
    (f_lo, f_hi): (f64, f64),
    natural_hz: &[f64],
    floors: &[f64],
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

    let outputs = transfer.output_count();
    let mut rule = PanelRule::new(outputs);
    // Per panel and output: the Kronrod integral and its error estimate, flat [panel][output].
    let mut values = Vec::new();
    let mut errors = Vec::new();
    for &(a, b) in &panels {
        rule.integrate(transfer, asd, a, b, &mut values, &mut errors)?;
    }
    for _ in 0..MAX_ROUNDS {
        let total = column_sums(&values, outputs);
        let error = column_sums(&errors, outputs);
        let allowed: Vec<f64> = (0..outputs)
            .map(|o| EXACT_TOLERANCE * total[o].abs() + floors.get(o).copied().unwrap_or(0.0))
            .collect();
        let worst = |p: usize| {
            (0..outputs).any(|o| errors[p * outputs + o] * panels.len() as f64 > allowed[o])
        };
        if error.iter().zip(&allowed).all(|(e, a)| e <= a) {
            return Ok((total, true));
        }
        if panels.len() > MAX_PANELS {
            break;
        }
        // Bisect every panel whose error exceeds its share of the tolerance.
        let (mut next_panels, mut next_values, mut next_errors) =
            (Vec::new(), Vec::new(), Vec::new());
        for (p, &(a, b)) in panels.iter().enumerate() {
            if worst(p) {
                let mid = 0.5 * (a + b);
                for (a, b) in [(a, mid), (mid, b)] {
                    rule.integrate(transfer, asd, a, b, &mut next_values, &mut next_errors)?;
                    next_panels.push((a, b));
                }
            } else {
                next_values.extend_from_slice(&values[p * outputs..(p + 1) * outputs]);
                next_errors.extend_from_slice(&errors[p * outputs..(p + 1) * outputs]);
                next_panels.push((a, b));
            }
        }
        (panels, values, errors) = (next_panels, next_values, next_errors);
    }
    Ok((column_sums(&values, outputs), false))
}

fn column_sums(flat: &[f64], columns: usize) -> Vec<f64> {
    let mut sums = vec![0.0; columns];
    for row in flat.chunks(columns) {
        for (s, v) in sums.iter_mut().zip(row) {
            *s += v;
        }
    }
    sums
}

/// Scratch space for one panel's 15 nodes.
struct PanelRule {
    gains: Vec<[f64; BLOCK]>,
}

impl PanelRule {
    fn new(outputs: usize) -> PanelRule {
        PanelRule {
            gains: vec![[0.0; BLOCK]; outputs],
        }
    }

    /// Appends the Kronrod integral over [a, b] and |K15 − G7| of every output.
    fn integrate(
        &mut self,
        transfer: &Transfer,
        asd: &Asd,
        a: f64,
        b: f64,
        values: &mut Vec<f64>,
        errors: &mut Vec<f64>,
    ) -> Result<()> {
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        // Nodes ascending: −x₀ … −x₆, 0, x₆ … x₀.
        let mut nodes = [0.0; 15];
        for (i, (x, _)) in KRONROD_15.iter().enumerate() {
            nodes[i] = mid - half * x;
            nodes[14 - i] = mid + half * x;
        }
        let mut levels = [0.0; 15];
        asd.levels_model_units(&nodes, &mut levels)
            .ok_or_else(|| outside(asd, a))?;
        transfer.gains(&nodes, &mut self.gains);
        for gains in &self.gains {
            let y: [f64; 15] = std::array::from_fn(|i| gains[i] * levels[i]);
            let (mut kronrod, mut gauss) = (0.0, 0.0);
            for (i, (_, wk)) in KRONROD_15.iter().enumerate() {
                let pair = if i == 7 { y[7] } else { y[i] + y[14 - i] };
                kronrod += wk * pair;
                if i % 2 == 1 {
                    gauss += GAUSS_7[i / 2] * pair;
                }
            }
            values.push(kronrod * half);
            errors.push(((kronrod - gauss) * half).abs());
        }
        Ok(())
    }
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
    fn trapezoid_of_a_tabulated_curve() {
        // ∫ 2 df from 0 to 10 = 20; ∫ f df from 0 to 4 on lines 0, 1, 4 = 0.5 + 7.5.
        assert!((trapezoid(&[0.0, 5.0, 10.0], &[2.0, 2.0, 2.0]) - 20.0).abs() < 1e-12);
        assert!((trapezoid(&[0.0, 1.0, 4.0], &[0.0, 1.0, 4.0]) - 8.0).abs() < 1e-12);
    }

    #[test]
    fn kronrod_15_and_gauss_7_are_exact_to_their_degrees() {
        // K15 integrates polynomials of degree ≤ 22 exactly, its embedded G7 degree ≤ 13.
        let rule = |n: i32| -> (f64, f64) {
            let (mut k, mut g) = (0.0, 0.0);
            for (i, (x, w)) in KRONROD_15.iter().enumerate() {
                let pair = if i == 7 {
                    x.powi(n)
                } else {
                    x.powi(n) + (-x).powi(n)
                };
                k += w * pair;
                if i % 2 == 1 {
                    g += GAUSS_7[i / 2] * pair;
                }
            }
            (k, g)
        };
        for n in 0..=22 {
            let exact = if n % 2 == 0 {
                2.0 / (n + 1) as f64
            } else {
                0.0
            };
            let (k, g) = rule(n);
            assert!((k - exact).abs() < 1e-15, "K15 degree {n}: {k} vs {exact}");
            if n <= 13 {
                assert!((g - exact).abs() < 1e-15, "G7 degree {n}: {g} vs {exact}");
            }
        }
        assert!(
            (rule(14).1 - 2.0 / 15.0).abs() > 1e-6,
            "G7 is not exact at degree 14"
        );
    }

    #[test]
    fn power_law_is_exact_for_power_laws() {
        // y = f^-2 from 10 to 20: ∫ = 1/10 − 1/20.
        let f = [10.0, 20.0];
        let y = [0.01, 0.0025];
        let m0 = |y: &[f64], rule| moments(&f, y, rule).0;
        assert!((m0(&y, RmsRule::Loglog) - 0.05).abs() < 1e-15);
        // and f²·f^-2 = 1: m2 = 10.
        assert!((moments(&f, &y, RmsRule::Loglog).1 - 10.0).abs() < 1e-13);
        // y = 1/f: ln 2.
        assert!((m0(&[0.1, 0.05], RmsRule::Loglog) - 2f64.ln()).abs() < 1e-15);
        // Flat: the trapezoid and the power law agree.
        assert!((m0(&[3.0, 3.0], RmsRule::Loglog) - 30.0).abs() < 1e-12);
        assert_eq!(m0(&[3.0, 3.0], RmsRule::Trapezoid), 30.0);
    }

    #[test]
    fn davenport_peak() {
        // ν₀T = e^8: √16 = 4, + 0.5772/4.
        let p = expected_peak(2.0, 8f64.exp(), 1.0).unwrap();
        assert!((p - 2.0 * (4.0 + 0.577_215_664_901_532_9 / 4.0)).abs() < 1e-12);
        assert_eq!(expected_peak(1.0, 0.5, 1.0), None);
    }
}
