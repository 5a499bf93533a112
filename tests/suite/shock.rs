//! Shock and crash loads (SPEC §16) against independently integrated SDOFs and closed forms: the
//! paper's case under a 6 g 11 ms half-sine in z (its decoupled z mode), the half-sine's SRS, the
//! balance of the sustained forces, and the refusals of bad pulses.

use crate::common;
use isoverify::model::Model;
use isoverify::shock::{solve_shock, solve_sustained, srs};
use isoverify::solve::{Quantity, solve_modes};
use std::f64::consts::PI;

fn vane_shock() -> Model {
    Model::load(&common::fixture("vane1958-shock/model.toml")).unwrap()
}

/// q̈ + 2ζωq̇ + ω²q = −a(t) by classical RK4 with a fine fixed step: (time, q, absolute
/// acceleration −(2ζωq̇ + ω²q)) at every step.
fn rk4_sdof(omega: f64, zeta: f64, a: impl Fn(f64) -> f64, end: f64, dt: f64) -> Vec<[f64; 3]> {
    let f = |t: f64, q: f64, v: f64| (v, -a(t) - 2.0 * zeta * omega * v - omega * omega * q);
    let (mut t, mut q, mut v) = (0.0, 0.0, 0.0);
    let mut out = vec![[0.0, 0.0, 0.0]];
    let steps = (end / dt).round() as usize;
    for _ in 0..steps {
        let (k1q, k1v) = f(t, q, v);
        let (k2q, k2v) = f(t + dt / 2.0, q + dt / 2.0 * k1q, v + dt / 2.0 * k1v);
        let (k3q, k3v) = f(t + dt / 2.0, q + dt / 2.0 * k2q, v + dt / 2.0 * k2v);
        let (k4q, k4v) = f(t + dt, q + dt * k3q, v + dt * k3v);
        q += dt / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        t += dt;
        out.push([t, q, -(2.0 * zeta * omega * v + omega * omega * q)]);
    }
    out
}

/// The largest |column| of an RK4 run and its time.
fn rk4_peak(run: &[[f64; 3]], column: usize) -> (f64, f64) {
    run.iter()
        .map(|r| (r[column].abs(), r[0]))
        .fold((0.0, 0.0), |best, x| if x.0 > best.0 { x } else { best })
}

#[test]
fn half_sine_in_z_is_the_sdof_of_the_decoupled_z_mode() {
    let model = vane_shock();
    let modes = solve_modes(&model).unwrap();
    let shock = &model.shocks[0];
    assert_eq!(shock.name, "half-sine-z");
    let solution = solve_shock(&model, &modes, shock).unwrap();
    // The z mode of the paper's case: four springs kp = 4027.92 N/mm in parallel on m = 1.8144
    // Mg, ζ = 0.05; the base drive along z moves nothing else.
    let omega = (4.0 * 4027.92 / 1.8144f64).sqrt();
    let (peak_g, duration) = (6.0 * 9806.65, 0.011);
    let pulse = |t: f64| {
        if t <= duration {
            peak_g * (PI * t / duration).sin()
        } else {
            0.0
        }
    };
    let run = rk4_sdof(omega, 0.05, pulse, 0.5, 2e-6);
    let find = |point: &str, quantity: Quantity, component: &str| {
        solution
            .responses
            .iter()
            .find(|r| r.point == point && r.quantity == quantity && r.component == component)
            .unwrap()
    };
    let (q_peak, q_time) = rk4_peak(&run, 1);
    let (a_peak, a_time) = rk4_peak(&run, 2);
    let d = find("cg", Quantity::Displacement, "T3");
    let a = find("cg", Quantity::Acceleration, "T3");
    assert!(
        (d.peak / q_peak - 1.0).abs() < 1e-7,
        "{} vs {q_peak}",
        d.peak
    );
    assert!(
        (a.peak / a_peak - 1.0).abs() < 1e-7,
        "{} vs {a_peak}",
        a.peak
    );
    assert!(
        (d.time_of_peak_s - q_time).abs() < 2e-5,
        "{} vs {q_time}",
        d.time_of_peak_s
    );
    assert!(
        (a.time_of_peak_s - a_time).abs() < 2e-5,
        "{} vs {a_time}",
        a.time_of_peak_s
    );
    // The history at every sample, not only the peak: RK4's step divides none of the samples, so
    // compare with its value at the nearest step (|Δt| ≤ 1 µs: |Δq| ≤ |q̇|·1e-6).
    for (i, &t) in solution.times_s.iter().enumerate() {
        let r = &run[(t / 2e-6).round() as usize];
        assert!((d.values[i] - r[1]).abs() < 2e-4 * q_peak, "t = {t}");
    }
    // Each isolator carries a quarter: deflection along p (= z) is the CG's, force k·δ.
    let defl = find("isolator:I", Quantity::Deflection, "p");
    let force = find("isolator:I", Quantity::Force, "p");
    assert!((defl.peak / q_peak - 1.0).abs() < 1e-7);
    assert!((force.peak / (4027.92 * q_peak) - 1.0).abs() < 1e-7);
    // Nothing else moves.
    let lateral = find("cg", Quantity::Acceleration, "T1");
    assert!(lateral.peak < 1e-9 * a.peak, "{}", lateral.peak);
    assert_eq!(solution.path, "modal");
}

#[test]
fn half_sine_srs_has_the_shape_spec_16_gives_and_matches_an_sdof() {
    let model = vane_shock();
    let modes = solve_modes(&model).unwrap();
    let solution = solve_shock(&model, &modes, &model.shocks[0]).unwrap();
    let (peak, duration) = (6.0 * 9806.65, 0.011);
    let input = &solution.srs.input;
    assert_eq!(solution.srs.q, 10.0);
    // 1/12 octave, 1 to 2000 Hz.
    assert_eq!(input[0][0], 1.0);
    assert!((input[12][0] - 2.0).abs() < 1e-12);
    assert!(input[input.len() - 1][0] <= 2000.0 && input[input.len() - 1][0] > 1900.0);
    // Low frequency: ∝ f, ω·ΔV with ΔV = 2AT/π (within the damping's few per cent).
    let dv = 2.0 * peak * duration / PI;
    let low = input[0][1] / (2.0 * PI * input[0][0] * dv);
    assert!((0.9..1.0).contains(&low), "{low}");
    // Peak ≈ 1.6·A near f·T ≈ 0.8 at Q = 10.
    let (f_max, s_max) = input
        .iter()
        .fold((0.0, 0.0), |b, p| if p[1] > b.1 { (p[0], p[1]) } else { b });
    assert!((1.55..1.68).contains(&(s_max / peak)), "{}", s_max / peak);
    assert!(
        (0.6..1.0).contains(&(f_max * duration)),
        "{}",
        f_max * duration
    );
    // High frequency: tends to A.
    let high = input[input.len() - 1][1] / peak;
    assert!((high - 1.0).abs() < 0.01, "{high}");
    // Against RK4 at three of the spectrum's frequencies, the run long enough for the free
    // vibration's first peak.
    for k in [28, 72, 103] {
        let f = input[k][0];
        assert!((f - 2f64.powf(k as f64 / 12.0)).abs() < 1e-9 * f);
        let pulse = |t: f64| {
            if t <= duration {
                peak * (PI * t / duration).sin()
            } else {
                0.0
            }
        };
        let run = rk4_sdof(2.0 * PI * f, 0.05, pulse, duration + 1.0 / f, 1e-6);
        let expected = rk4_peak(&run, 2).0;
        assert!(
            (input[k][1] / expected - 1.0).abs() < 1e-4,
            "{f} Hz: {} vs {expected}",
            input[k][1]
        );
    }
}
