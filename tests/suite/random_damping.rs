//! The damping models against each other and against closed forms: the direct complex solve
//! against the modal sum when C is proportional, structural damping against the single-DOF
//! transmissibility, and the converged RMS against a Richardson-extrapolated fine trapezoid.

use crate::common;
use common::*;
use isoverify::model::{Model, RmsRule};
use isoverify::solve::{Quantity, Response, outputs, solve_modes, solve_random, solve_random_for};
use std::f64::consts::PI;
use std::path::Path;

fn model_from(text: &str) -> Model {
    Model::from_toml(text, Path::new("test.toml"), String::new()).unwrap()
}

fn solve(model: &Model) -> Vec<Response> {
    solve_random(model, &solve_modes(model).unwrap())
        .unwrap()
        .responses
}

fn inclined() -> String {
    std::fs::read_to_string(fixture("inclined/model.toml")).unwrap()
}

/// Same responses within `tol` relative to the curve's largest value, point by point and in RMS.
fn assert_same(a: &Response, b: &Response, tol: f64) {
    let scale = b.psd.iter().copied().fold(0.0, f64::max);
    for (x, y) in a.psd.iter().zip(&b.psd) {
        assert!(
            (x - y).abs() <= tol * scale,
            "{} {:?} {}: {x} vs {y}",
            a.point,
            a.quantity,
            a.component
        );
    }
    assert!(
        (a.rms - b.rms).abs() <= tol * b.rms.max(1e-300),
        "{} {:?} {}",
        a.point,
        a.quantity,
        a.component
    );
}

const BETA: f64 = 4.0e-4;

/// Dampers c = β·k on every isolator axis make C = βK, so the direct 6×6 solve must give what the
/// modal sum gives for Rayleigh β. The isolator force differs by design: a damper carries
/// iωc·δ, Rayleigh damping is not an element, so |F|² gains the factor 1 + (ωβ)².
#[test]
fn stiffness_proportional_dampers_equal_rayleigh_beta() {
    let base = inclined();
    let rayleigh = model_from(&base.replace(
        "modal_ratio = 0.04",
        &format!("rayleigh = {{ alpha = 0.0, beta = {BETA} }}"),
    ));
    let mut dampers = base.replace("[damping]\nmodal_ratio = 0.04\n", "");
    for (k, c) in [
        (
            "stiffness = { p = 520.0, q = 260.0, r = 180.0 }",
            [520.0, 260.0, 180.0],
        ),
        (
            "stiffness = { p = 480.0, q = 240.0, r = 210.0 }",
            [480.0, 240.0, 210.0],
        ),
        (
            "stiffness = { axial = 500.0, radial = 230.0 }",
            [500.0, 230.0, 230.0],
        ),
        (
            "stiffness = { p = 610.0, q = 200.0, r = 275.0 }",
            [610.0, 200.0, 275.0],
        ),
    ] {
        assert!(dampers.contains(k), "fixture changed: {k}");
        let line = format!(
            "{k}\ndamping = {{ p = {}, q = {}, r = {} }}",
            c[0] * BETA,
            c[1] * BETA,
            c[2] * BETA
        );
        dampers = dampers.replace(k, &line);
    }
    let dampers = model_from(&dampers);
    let grid = solve_random(&rayleigh, &solve_modes(&rayleigh).unwrap())
        .unwrap()
        .frequencies_hz;
    let (modal, direct) = (solve(&rayleigh), solve(&dampers));
    assert_eq!(modal.len(), direct.len());
    for (d, m) in direct.iter().zip(&modal) {
        assert_eq!(
            (&d.point, d.quantity, &d.component),
            (&m.point, m.quantity, &m.component)
        );
        if d.quantity == Quantity::Force {
            for ((x, y), f) in d.psd.iter().zip(&m.psd).zip(&grid) {
                let w = 2.0 * PI * f * BETA;
                assert!(
                    (x - y * (1.0 + w * w)).abs() <= 1e-9 * x.abs().max(1e-30),
                    "{}: {x} vs {y}",
                    d.point
                );
            }
        } else {
            assert_same(d, m, 1e-9);
        }
    }
}

/// Modal ratios enter the direct path as C = MΦ diag(2ζω)ΦᵀM: a model with zero dampers (which
/// takes the direct path) must match the modal sum.
#[test]
fn modal_ratio_on_the_direct_path_equals_the_modal_sum() {
    let base = inclined();
    let direct = base.replace(
        "stiffness = { p = 520.0, q = 260.0, r = 180.0 }",
        "stiffness = { p = 520.0, q = 260.0, r = 180.0 }\ndamping = { p = 0.0, q = 0.0, r = 0.0 }",
    );
    for (d, m) in solve(&model_from(&direct))
        .iter()
        .zip(&solve(&model_from(&base)))
    {
        assert_same(d, m, 1e-9);
    }
}

/// The paper's box along z is a single DOF (the z translation is decoupled): with structural
/// damping G only, the absolute acceleration transmissibility is
/// |T|² = (1 + G²) / ((1 − r²)² + G²), r = f/f_n, ω_n² = 4k/m.
#[test]
fn structural_damping_matches_the_single_dof_transmissibility() {
    let g = 0.08;
    let model =
        model_from(&vane_text().replace("modal_ratio = 0.05", &format!("structural = {g}")));
    let responses = solve(&model);
    let solution_grid = solve_random(&model, &solve_modes(&model).unwrap())
        .unwrap()
        .frequencies_hz;
    let a = responses
        .iter()
        .find(|r| r.point == "cg" && r.quantity == Quantity::Acceleration && r.component == "T3")
        .unwrap();
    let s_a = 0.01 * 9806.65f64.powi(2);
    let fn2 = 4.0 * 4027.92 / 1.8144 / (2.0 * PI).powi(2);
    for (psd, f) in a.psd.iter().zip(&solution_grid) {
        let r2 = f * f / fn2;
        let t2 = (1.0 + g * g) / ((1.0 - r2).powi(2) + g * g);
        assert!(rel(psd / s_a, t2) < 1e-9, "{f} Hz: {} vs {t2}", psd / s_a);
    }
    // Structural damping sets ζ = G/2 at resonance.
    let zeta = solve_random(&model, &solve_modes(&model).unwrap())
        .unwrap()
        .modal_damping_ratio;
    assert!(zeta.iter().all(|z| (z - g / 2.0).abs() < 1e-15));
}

/// rms_exact against an independent integral: the trapezoid rule on 0.02 Hz and 0.01 Hz grids,
/// Richardson-extrapolated (error O(h⁴)). The MIL-STD-810G profile's breakpoints fall on both
/// grids, so its kinks do not spoil the extrapolation.
#[test]
fn rms_exact_is_the_converged_integral() {
    for (text, name) in [(vane_text(), "vane"), (inclined(), "inclined")] {
        let model = model_from(&text);
        let modes = solve_modes(&model).unwrap();
        let solution = solve_random(&model, &modes).unwrap();
        let (lo, hi) = (
            solution.frequencies_hz[0],
            *solution.frequencies_hz.last().unwrap(),
        );
        let chosen: Vec<_> = outputs(&model)
            .into_iter()
            .filter(|o| {
                o.point == "cg" && ["T3", "R1"].contains(&o.component.as_str())
                    || o.quantity == Quantity::Force
            })
            .collect();
        let excitation = &model.excitations[0];
        let fine = |h: f64| {
            let n = ((hi - lo) / h).round() as usize;
            let grid: Vec<f64> = (0..=n).map(|i| lo + i as f64 * h).collect();
            solve_random_for(
                &model,
                &modes,
                excitation,
                &grid,
                RmsRule::Trapezoid,
                &chosen,
            )
            .unwrap()
        };
        let (coarse, finer) = (fine(0.02), fine(0.01));
        for ((c, f), o) in coarse.iter().zip(&finer).zip(&chosen) {
            let extrapolated = ((4.0 * f.rms.powi(2) - c.rms.powi(2)) / 3.0).sqrt();
            let exact = solution
                .responses
                .iter()
                .find(|r| {
                    r.excitation == excitation.name
                        && r.point == o.point
                        && r.quantity == o.quantity
                        && r.component == o.component
                })
                .unwrap()
                .rms_exact;
            assert!(
                rel(exact, extrapolated) < 1e-7,
                "{name} {} {:?} {}: {exact} vs {extrapolated}",
                o.point,
                o.quantity,
                o.component
            );
        }
    }
}

/// The paper's grid (1 Hz steps) puts 1 to 3 points in each half-power band: one warning per mode.
#[test]
fn coarse_grid_warns_per_mode() {
    let model = model_from(&vane_text());
    let solution = solve_random(&model, &solve_modes(&model).unwrap()).unwrap();
    let half_power: Vec<&String> = solution
        .warnings
        .iter()
        .filter(|w| w.contains("half-power band"))
        .collect();
    assert_eq!(half_power.len(), 6, "{half_power:?}");
    assert!(
        half_power[0].contains("only 1 analysis frequency inside"),
        "{}",
        half_power[0]
    );
    // A 0.05 Hz grid resolves every band.
    let fine = model_from(&vane_text().replace("step = 1.0", "step = 0.05"));
    let solution = solve_random(&fine, &solve_modes(&fine).unwrap()).unwrap();
    assert!(
        solution
            .warnings
            .iter()
            .all(|w| !w.contains("half-power band")),
        "{:?}",
        solution.warnings
    );
}

/// Miles' estimate for the paper's case: sqrt(π/2 · 14.9977 · 10 · 0.01) g, and the expected
/// peak follows Davenport's formula from the reported σ and N0.
#[test]
fn miles_and_expected_peak() {
    let model = model_from(&vane_text());
    let solution = solve_random(&model, &solve_modes(&model).unwrap()).unwrap();
    let m = &solution.miles[0];
    assert_eq!(m.mode, 3);
    assert!((m.q - 10.0).abs() < 1e-12);
    assert!(rel(m.grms, (PI / 2.0 * m.frequency_hz * 10.0 * 0.01).sqrt()) < 1e-12);
    assert!(solution.responses.iter().all(|r| r.expected_peak.is_none()));

    let model = model_from(&inclined());
    let solution = solve_random(&model, &solve_modes(&model).unwrap()).unwrap();
    for r in &solution.responses {
        let nu_t = r.n0_hz * 3600.0;
        match r.excitation.as_str() {
            "jet-z" => {
                let root = (2.0 * nu_t.ln()).sqrt();
                let want = r.rms * (root + 0.5772156649015329 / root);
                assert!(rel(r.expected_peak.unwrap(), want) < 1e-12);
                assert!(r.expected_peak.unwrap() > r.three_sigma);
            }
            _ => assert_eq!(r.expected_peak, None),
        }
    }
}
