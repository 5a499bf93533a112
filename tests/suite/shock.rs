//! Shock and crash loads (SPEC §16) against independently integrated SDOFs and closed forms: the
//! paper's case under a 6 g 11 ms half-sine in z (its decoupled z mode), the half-sine's SRS, the
//! balance of the sustained forces, and the refusals of bad pulses.

use crate::common;
use isoverify::model::Model;
use isoverify::shock::{solve_shock, solve_sustained};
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

#[test]
fn sustained_forces_balance_the_load_factor() {
    for case in ["vane1958-shock/model.toml", "asymmetric-shock/model.toml"] {
        let model = Model::load(&common::fixture(case)).unwrap();
        for load in &model.sustained {
            let s = solve_sustained(&model, load).unwrap();
            // Σ λ·F over the isolators = m·a, and Σ (P − CG) × λ·F = 0 (no moment on the CG).
            let mut force = nalgebra::Vector3::zeros();
            let mut moment = nalgebra::Vector3::zeros();
            for (iso, r) in model.isolators.iter().zip(&s.isolators) {
                let f = iso.axes * nalgebra::Vector3::new(r.force.p, r.force.q, r.force.r);
                force += f;
                moment += (iso.position - model.body.cg).cross(&f);
            }
            let expected = load.acceleration * model.body.mass;
            assert!(
                (force - expected).norm() < 1e-9 * expected.norm(),
                "{case} {}: {force} vs {expected}",
                load.name
            );
            assert!(moment.norm() < 1e-9 * expected.norm() * 100.0, "{moment}");
            // The load pushes the body along it.
            let cg: nalgebra::Vector3<f64> = nalgebra::Vector3::new(
                s.points[0].displacement[0],
                s.points[0].displacement[1],
                s.points[0].displacement[2],
            );
            assert!(cg.dot(&load.acceleration) > 0.0);
        }
    }
    // The paper's case, 9 g forward: each of the four radial springs carries m·9g/4 along x.
    let model = vane_shock();
    let s = solve_sustained(&model, &model.sustained[0]).unwrap();
    let quarter = 1.8144 * 9.0 * 9806.65 / 4.0;
    for r in &s.isolators {
        let along_x = r.force.q.abs().max(r.force.r.abs());
        assert!((along_x / quarter - 1.0).abs() < 1e-12, "{along_x}");
        assert!((r.deflection.q.abs().max(r.deflection.r.abs()) - quarter / 4027.92).abs() < 1e-9);
    }
    // Margins: allowable/actual − 1 against the isolator's rated load.
    let m = s
        .margins
        .iter()
        .find(|m| m.quantity == Quantity::Force && m.margin.is_some())
        .unwrap();
    assert!((m.margin.unwrap() - (60000.0 / quarter - 1.0)).abs() < 1e-12);
}

#[test]
fn direct_path_with_dampers_matches_the_modal_path_when_the_dampers_are_proportional() {
    // Dampers c = β·k on every spring make C = β·K: proportional, so the direct 6×6 path and the
    // modal path (ζ_r = βω_r/2) must agree.
    let beta = 2e-4;
    let text = common::fixture_text("vane1958-shock/model.toml");
    let with_dampers = text.replace("modal_ratio = 0.05", "").replace(
        "stiffness = { axial = 4027.92, radial = 4027.92 }\n",
        &format!(
            "stiffness = {{ axial = 4027.92, radial = 4027.92 }}\ndamping = {{ p = {c}, q = {c}, r = {c} }}\n",
            c = beta * 4027.92
        ),
    );
    let without = text.replace(
        "modal_ratio = 0.05",
        &format!("rayleigh = {{ alpha = 0.0, beta = {beta} }}"),
    );
    let a = common::temp_model("shock-direct", &with_dampers);
    let b = common::temp_model("shock-rayleigh", &without);
    let (a, b) = (Model::load(&a).unwrap(), Model::load(&b).unwrap());
    let direct = {
        let modes = solve_modes(&a).unwrap();
        solve_shock(&a, &modes, &a.shocks[1]).unwrap()
    };
    let modal = {
        let modes = solve_modes(&b).unwrap();
        solve_shock(&b, &modes, &b.shocks[1]).unwrap()
    };
    assert_eq!(direct.path, "direct");
    assert_eq!(modal.path, "modal");
    for (d, m) in direct.responses.iter().zip(&modal.responses) {
        if m.quantity == Quantity::Force {
            continue; // the dampers carry force, Rayleigh damping does not
        }
        assert!(
            (d.peak - m.peak).abs() <= 1e-7 * m.peak.max(1e-6),
            "{} {:?} {}: {} vs {}",
            d.point,
            d.quantity,
            d.component,
            d.peak,
            m.peak
        );
    }
}

/// The shock fixture with `from` replaced by `to` must be refused naming `key`.
fn refused(from: &str, to: &str, key: &str, why: &str) {
    let text = common::fixture_text("vane1958-shock/model.toml");
    assert!(text.contains(from), "{from}");
    let path = common::temp_model("shock-refused", &text.replacen(from, to, 1));
    let out = common::isoverify(&["shock", path.to_str().unwrap()]);
    let err = common::stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains(key), "{key}: {err}");
    assert!(err.contains(why), "{why}: {err}");
}

#[test]
fn bad_pulses_are_refused_naming_the_key() {
    let half_sine =
        r#"pulse = { shape = "half-sine", peak = 6.0, unit = "g", duration_ms = 11.0 }"#;
    refused(
        half_sine,
        r#"pulse = { shape = "half-sine", peak = 6.0, unit = "g" }"#,
        "shock.half-sine-z.pulse.duration_ms",
        "missing",
    );
    refused(
        half_sine,
        r#"pulse = { shape = "square", peak = 6.0, duration_ms = 11.0 }"#,
        "shock.half-sine-z.pulse.shape",
        "terminal-peak-sawtooth",
    );
    refused(
        "window_s = 0.5",
        "window_s = 0.005",
        "shock.half-sine-z.window_s",
        "at least as long as the pulse",
    );
    refused(
        half_sine,
        r#"pulse = { shape = "half-sine", peak = 6.0, unit = "furlong", duration_ms = 11.0 }"#,
        "shock.half-sine-z.pulse.unit",
        "\"g\" or \"accel\"",
    );
    refused(
        half_sine,
        r#"pulse = { shape = "trapezoid", peak = 6.0, duration_ms = 11.0, rise_ms = 6.0, fall_ms = 6.0 }"#,
        "shock.half-sine-z.pulse.duration_ms",
        "rise_ms + fall_ms",
    );
    refused(
        "allowed_deflection = { p = 12.0, q = 12.0, r = 12.0 }",
        "allowed_deflection = { p = 12.0, q = -1.0, r = 12.0 }",
        "isolator.I.allowed_deflection.q",
        "> 0",
    );
    // A table not monotonic in time, refused naming the file and the line.
    let dir = common::temp_dir("shock-table");
    std::fs::write(dir.join("pulse.csv"), "0.0,0.0\n0.002,3.0\n0.001,1.0\n").unwrap();
    let text = common::fixture_text("vane1958-shock/model.toml").replacen(
        half_sine,
        r#"pulse = { shape = "table", file = "pulse.csv" }"#,
        1,
    );
    std::fs::write(dir.join("model.toml"), text).unwrap();
    let out = common::isoverify(&["shock", dir.join("model.toml").to_str().unwrap()]);
    let err = common::stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("pulse.csv") && err.contains("line 3"), "{err}");
    assert!(err.contains("strictly increase"), "{err}");
}

#[test]
fn exit_code_is_one_when_a_margin_is_negative() {
    let vane = common::isoverify(&[
        "shock",
        common::fixture("vane1958-shock/model.toml")
            .to_str()
            .unwrap(),
        "--json",
    ]);
    assert_eq!(vane.status.code(), Some(0), "{}", common::stderr(&vane));
    let json: serde_json::Value = serde_json::from_slice(&vane.stdout).unwrap();
    let shock = &json["shocks"][0];
    assert_eq!(shock["name"], "half-sine-z");
    let r = &shock["responses"][0];
    for key in [
        "point",
        "quantity",
        "component",
        "peak",
        "max",
        "min",
        "time_of_peak_s",
        "unit",
        "frame",
    ] {
        assert!(r.get(key).is_some(), "{key}");
    }
    assert_eq!(r["frame"], "relative");
    assert!(shock["srs"]["input"][0].as_array().unwrap().len() == 2);
    assert!(json["sustained"][0]["isolators"][0]["force"]["p"].is_number());
    let asym = common::isoverify(&[
        "shock",
        common::fixture("asymmetric-shock/model.toml")
            .to_str()
            .unwrap(),
    ]);
    assert_eq!(asym.status.code(), Some(1), "{}", common::stderr(&asym));
    assert!(String::from_utf8_lossy(&asym.stdout).contains("FAIL"));
}
