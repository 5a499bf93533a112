//! Closed forms the kit checks the native solution against, written from the textbook
//! formulas, not from the solver's code.

use std::f64::consts::PI;

/// An isolator of a decoupled layout: position relative to the CG and the spring rates along
/// the body axes x, y, z.
pub struct AxisSpring {
    pub offset: [f64; 3],
    pub k: [f64; 3],
}

/// Natural frequencies (Hz, ascending) of a rigid body whose isolators are all axis-aligned and
/// placed so that every mode is pure (the elastic centre at the CG, no coupling terms):
/// translations sqrt(Σk/m), rotations sqrt(Σ k·arm²/I) about each axis.
pub fn pure_mode_frequencies(mass: f64, inertia: [f64; 3], springs: &[AxisSpring]) -> [f64; 6] {
    let sum = |f: &dyn Fn(&AxisSpring) -> f64| springs.iter().map(f).sum::<f64>();
    let hz = |k: f64, m: f64| (k / m).sqrt() / (2.0 * PI);
    let mut f = [
        hz(sum(&|s| s.k[0]), mass),
        hz(sum(&|s| s.k[1]), mass),
        hz(sum(&|s| s.k[2]), mass),
        hz(
            sum(&|s| s.k[2] * s.offset[1].powi(2) + s.k[1] * s.offset[2].powi(2)),
            inertia[0],
        ),
        hz(
            sum(&|s| s.k[2] * s.offset[0].powi(2) + s.k[0] * s.offset[2].powi(2)),
            inertia[1],
        ),
        hz(
            sum(&|s| s.k[0] * s.offset[1].powi(2) + s.k[1] * s.offset[0].powi(2)),
            inertia[2],
        ),
    ];
    f.sort_by(f64::total_cmp);
    f
}

/// Whether the layout couples no two of the six motions: Σk·offset terms that would couple a
/// translation with a rotation vanish (to `tol` of the largest).
pub fn is_decoupled(springs: &[AxisSpring], tol: f64) -> bool {
    let coupling = |a: usize, b: usize| {
        springs
            .iter()
            .map(|s| s.k[a] * s.offset[b])
            .sum::<f64>()
            .abs()
    };
    let scale = springs
        .iter()
        .flat_map(|s| (0..3).map(move |i| s.k[i] * s.offset[i].abs().max(1.0)))
        .fold(0.0, f64::max);
    (0..3).all(|a| (0..3).all(|b| a == b || coupling(a, b) <= tol * scale))
}

/// ∫ |T(r)|² dr from 0 to r for the absolute transmissibility of a viscously damped SDOF,
/// |T|² = (1 + 4ζ²r²) / ((1 − r²)² + 4ζ²r²), r = f/f_n, by partial fractions: with
/// s = sqrt(1 − ζ²) the denominator is ((r − s)² + ζ²)((r + s)² + ζ²), and
/// F(r) = (a/2)·ln(((r − s)² + ζ²)/((r + s)² + ζ²)) + ((a·s + 1/2)/ζ)·(atan((r − s)/ζ) +
/// atan((r + s)/ζ)), a = (4ζ² − 1)/(4s). F(∞) = π(1 + 4ζ²)/(4ζ).
pub fn transmissibility_integral(r: f64, zeta: f64) -> f64 {
    let s = (1.0 - zeta * zeta).sqrt();
    let a = (4.0 * zeta * zeta - 1.0) / (4.0 * s);
    let lower = (r - s).powi(2) + zeta * zeta;
    let upper = (r + s).powi(2) + zeta * zeta;
    0.5 * a * (lower / upper).ln()
        + (a * s + 0.5) / zeta * (((r - s) / zeta).atan() + ((r + s) / zeta).atan())
}

/// RMS absolute acceleration of an SDOF (f_n, ζ) under a flat base ASD `s` (per Hz) between
/// f1 and f2: sqrt(s·f_n·(F(f2/f_n) − F(f1/f_n))).
pub fn band_limited_rms(s: f64, fn_hz: f64, zeta: f64, f1: f64, f2: f64) -> f64 {
    let band =
        transmissibility_integral(f2 / fn_hz, zeta) - transmissibility_integral(f1 / fn_hz, zeta);
    (s * fn_hz * band).sqrt()
}

/// Miles' estimate sqrt(π/2 · f_n · Q · S), Q = 1/(2ζ), shown beside the exact value.
pub fn miles(s: f64, fn_hz: f64, zeta: f64) -> f64 {
    (PI / 2.0 * fn_hz / (2.0 * zeta) * s).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The antiderivative against a fine Simpson rule of |T|², and its limit at infinity.
    #[test]
    fn integral_matches_simpson_and_its_infinite_band_limit() {
        let zeta = 0.05;
        let t2 = |r: f64| {
            let d = (1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2);
            (1.0 + (2.0 * zeta * r).powi(2)) / d
        };
        let (a, b, n) = (0.3, 7.0, 200_000);
        let h = (b - a) / n as f64;
        let simpson: f64 = (0..=n)
            .map(|i| {
                let w = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * t2(a + i as f64 * h)
            })
            .sum::<f64>()
            * h
            / 3.0;
        let exact = transmissibility_integral(b, zeta) - transmissibility_integral(a, zeta);
        assert!((exact / simpson - 1.0).abs() < 1e-10, "{exact} {simpson}");
        let infinite = PI * (1.0 + 4.0 * zeta * zeta) / (4.0 * zeta);
        assert!((transmissibility_integral(1e9, zeta) / infinite - 1.0).abs() < 1e-8);
        assert_eq!(transmissibility_integral(0.0, zeta), 0.0);
    }

    /// SPEC §17 on the paper's case: Miles 1.535 g, the exact infinite band 1.5425 g.
    #[test]
    fn miles_and_the_infinite_band_on_the_papers_case() {
        let (s, fn_hz, zeta) = (0.01, 14.99768, 0.05);
        assert!((miles(s, fn_hz, zeta) - 1.535).abs() < 5e-4);
        let infinite = (s * fn_hz * PI * (1.0 + 4.0 * zeta * zeta) / (4.0 * zeta)).sqrt();
        assert!((infinite - 1.5425).abs() < 5e-5, "{infinite}");
    }
}
