//! The shock response spectrum, maximax (SPEC §16): the largest |absolute acceleration| of a
//! base-driven SDOF of natural frequency f and damping ζ = 1/(2Q), over the signal and the free
//! vibration after it. The signal is piecewise linear between its knots and each SDOF is advanced
//! by the ramp-invariant recursion — exact for that signal at any step, the state-space form of
//! Smallwood's filter (ISO 18431-4), which takes steps of any length, so a jump is a zero-length
//! interval and uneven steps need no resampling.

use crate::model::SrsSpec;
use std::f64::consts::PI;

/// Distinct step lengths whose propagators one SDOF keeps while it runs over a signal.
const PROPAGATORS_KEPT: usize = 8;
/// Points per period of the SDOF at which the peak is looked for inside a long interval.
const SAMPLES_PER_PERIOD: f64 = 50.0;

/// The 1/n-octave frequencies from `min_hz` (exactly) up to `max_hz`.
pub fn frequencies(spec: &SrsSpec) -> Vec<f64> {
    let step = 2f64.powf(1.0 / spec.octave_fraction as f64);
    let mut out = Vec::new();
    let mut k = 0;
    loop {
        let f = spec.min_hz * step.powi(k);
        if f > spec.max_hz * (1.0 + 1e-9) {
            break;
        }
        out.push(f);
        k += 1;
    }
    out
}

/// The maximax SRS of a signal given by knots (t, x), linear between them, zero after the last.
pub fn maximax(times: &[f64], values: &[f64], frequencies: &[f64], q: f64) -> Vec<[f64; 2]> {
    frequencies
        .iter()
        .map(|&f| [f, Sdof::new(f, q).maximax(times, values)])
        .collect()
}

/// q̈ + 2ζωq̇ + ω²q = −x(t): q is the SDOF's displacement relative to its base, and its absolute
/// acceleration is −(2ζω q̇ + ω² q).
struct Sdof {
    omega: f64,
    zeta: f64,
    sigma: f64,
    omega_d: f64,
}

impl Sdof {
    fn new(f: f64, q: f64) -> Sdof {
        let omega = 2.0 * PI * f;
        let zeta = 1.0 / (2.0 * q);
        Sdof {
            omega,
            zeta,
            sigma: zeta * omega,
            omega_d: omega * (1.0 - zeta * zeta).sqrt(),
        }
    }

    fn acceleration(&self, q: f64, v: f64) -> f64 {
        -(2.0 * self.zeta * self.omega * v + self.omega * self.omega * q)
    }

    /// exp(A·h) of the free SDOF (underdamped: Q > 0.5 is checked with the model).
    fn propagator(&self, h: f64) -> [[f64; 2]; 2] {
        let e = (-self.sigma * h).exp();
        let (s, c) = (self.omega_d * h).sin_cos();
        let r = self.sigma / self.omega_d;
        [
            [e * (c + r * s), e * s / self.omega_d],
            [
                -e * self.omega * self.omega / self.omega_d * s,
                e * (c - r * s),
            ],
        ]
    }

    /// The particular solution (q, q̇) for x = x0 + slope·τ at τ.
    fn particular(&self, x0: f64, slope: f64, tau: f64) -> (f64, f64) {
        let w2 = self.omega * self.omega;
        (
            -(x0 + slope * tau) / w2 + 2.0 * self.zeta * slope / (w2 * self.omega),
            -slope / w2,
        )
    }

    /// The peak is looked for at the knots and at [`SAMPLES_PER_PERIOD`] points per period of
    /// the SDOF inside a longer interval (the recursion is exact at any point, so a sparse
    /// signal — a trapezoid's four knots — loses no peak between its knots; at this density a
    /// peak between samples is at most (2π/50)²/8 = 0.2 % higher).
    fn maximax(&self, times: &[f64], values: &[f64]) -> f64 {
        let (mut q, mut v) = (0.0, 0.0);
        let mut peak: f64 = 0.0;
        // Equal steps differ in their last bits (t0 + i·h rounds), so a run of "equal" steps
        // takes a few distinct h: keep the last few propagators, not only the last one.
        let mut cache: Vec<(f64, [[f64; 2]; 2])> = Vec::with_capacity(PROPAGATORS_KEPT);
        let mut oldest = 0;
        let longest = 2.0 * PI / (self.omega * SAMPLES_PER_PERIOD);
        for i in 1..times.len() {
            let h = times[i] - times[i - 1];
            if h <= 0.0 {
                continue;
            }
            let pieces = (h / longest).ceil().max(1.0);
            let step = h / pieces;
            let p = match cache.iter().find(|(k, _)| *k == step) {
                Some(&(_, p)) => p,
                None => {
                    let p = self.propagator(step);
                    if cache.len() < PROPAGATORS_KEPT {
                        cache.push((step, p));
                    } else {
                        cache[oldest] = (step, p);
                        oldest = (oldest + 1) % PROPAGATORS_KEPT;
                    }
                    p
                }
            };
            let slope = (values[i] - values[i - 1]) / h;
            for k in 0..pieces as usize {
                let x0 = values[i - 1] + slope * step * k as f64;
                let (q0, v0) = self.particular(x0, slope, 0.0);
                let (q1, v1) = self.particular(x0, slope, step);
                let (dq, dv) = (q - q0, v - v0);
                q = p[0][0] * dq + p[0][1] * dv + q1;
                v = p[1][0] * dq + p[1][1] * dv + v1;
                peak = peak.max(self.acceleration(q, v).abs());
            }
        }
        peak.max(self.residual(q, v))
    }

    /// The largest |absolute acceleration| of the free vibration from (q, q̇): y(τ) =
    /// e^{−στ}(α cos ω_dτ + β sin ω_dτ) = R e^{−στ} cos(ω_dτ − θ), whose first stationary point
    /// after τ = 0 is the largest extremum that follows.
    fn residual(&self, q: f64, v: f64) -> f64 {
        // With no input the absolute acceleration is q̈ itself, and y' = −(2ζω q̈ + ω² q̇).
        let alpha = self.acceleration(q, v);
        let slope = -(2.0 * self.zeta * self.omega * alpha + self.omega * self.omega * v);
        let beta = (slope + self.sigma * alpha) / self.omega_d;
        let r = alpha.hypot(beta);
        if r == 0.0 {
            return 0.0;
        }
        let theta = beta.atan2(alpha);
        // y' = 0 where ω_dτ − θ = −atan(σ/ω_d) + kπ.
        let phi = (self.sigma / self.omega_d).atan();
        let mut x = theta - phi;
        while x <= 0.0 {
            x += PI;
        }
        while x > PI {
            x -= PI;
        }
        let tau = x / self.omega_d;
        let extremum = r * (-self.sigma * tau).exp() * self.omega_d / self.omega;
        alpha.abs().max(extremum)
    }
}
