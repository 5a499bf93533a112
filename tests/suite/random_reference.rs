//! The paper's random-response case solved natively, against the figures the paper and NASTRAN-95
//! print (SPEC §5). Reference values are as published, never tuned.

use crate::common;
use common::*;
use isoverify::model::{Model, RmsRule};
use isoverify::solve::{Quantity, Response, solve_modes, solve_random, solve_random_on};
use std::path::Path;

fn cg_z(responses: &[Response], quantity: Quantity) -> &Response {
    responses
        .iter()
        .find(|r| r.point == "cg" && r.component == "T3" && r.quantity == quantity)
        .expect("CG T3 response")
}

fn assert_cg_z(responses: &[Response], expected: [f64; 3], tolerance: f64) {
    for (quantity, want) in [
        Quantity::Displacement,
        Quantity::Velocity,
        Quantity::Acceleration,
    ]
    .into_iter()
    .zip(expected)
    {
        let got = cg_z(responses, quantity).rms;
        assert!(
            rel(got, want) <= tolerance,
            "{quantity:?}: {got} vs {want} (rel {:.2e})",
            rel(got, want)
        );
    }
}

/// Paper Table 8: 0.01 g²/Hz along z, grid 10, 11, …, 2000 Hz, trapezoid rule, ζ = 0.05.
/// 1.77427 mm, 159.586 mm/s and 14778.50 mm/s² are the absolute response on this grid (SPEC §5);
/// they match the paper's printed 159.592 mm/s and 14779.08 mm/s² within 4e-5, and its 1.774 mm
/// to the three decimals it prints (1.77427 rounds to it; the relative gap is 1.5e-4).
#[test]
fn paper_table_8() {
    let model = Model::load(&fixture("vane1958/model.toml")).unwrap();
    let modes = solve_modes(&model).unwrap();
    let solution = solve_random(&model, &modes).unwrap();
    assert_eq!(solution.frequencies_hz.len(), 1991);
    assert_cg_z(&solution.responses, [1.77427, 159.586, 14778.50], 1e-5);
    let [d, v, a] = [
        Quantity::Displacement,
        Quantity::Velocity,
        Quantity::Acceleration,
    ]
    .map(|q| cg_z(&solution.responses, q).rms);
    assert_eq!(format!("{d:.3}"), "1.774");
    for (got, paper) in [(v, 159.592), (a, 14779.08)] {
        assert!(rel(got, paper) < 4e-5, "{got} vs the paper's {paper}");
    }
    assert_eq!(
        cg_z(&solution.responses, Quantity::Displacement).units,
        "mm"
    );
    assert_eq!(cg_z(&solution.responses, Quantity::Velocity).units, "mm/s");
    assert_eq!(
        cg_z(&solution.responses, Quantity::Acceleration).units,
        "mm/s^2"
    );
}

/// NASTRAN-95 (SOL 11, TABDMP1 g = 0.1, i.e. ζ = 0.05) on 1, 2, …, 2000 Hz printed 19.19461 mm,
/// 231.5962 mm/s and 15229.70 mm/s² at the CG along z (SPEC §5).
#[test]
fn nastran_95_on_1_to_2000_hz() {
    let text = vane_text().replace("start = 10.0", "start = 1.0");
    let model = Model::from_toml(&text, Path::new("vane-1hz.toml"), String::new()).unwrap();
    let modes = solve_modes(&model).unwrap();
    let solution = solve_random(&model, &modes).unwrap();
    assert_eq!(solution.frequencies_hz.len(), 2000);
    assert_cg_z(&solution.responses, [19.19461, 231.5962, 15229.70], 5e-5);

    // The same through the entry point an FE comparison uses, on the FE's own grid.
    let grid: Vec<f64> = (1..=2000).map(f64::from).collect();
    let responses = solve_random_on(
        &model,
        &modes,
        &model.excitations[0],
        &grid,
        RmsRule::Trapezoid,
    )
    .unwrap();
    assert_eq!(responses, solution.responses);
}

/// The same box in metres and kilograms (positions /1000, inertia Mg·mm² → kg·m² ×1e-3,
/// stiffness N/mm → N/m ×1000): the same frequencies, so RMS in m, m/s, m/s² is the paper's
/// figure /1000 — g²/Hz converts with g = 9.80665 m/s² there. Given as (mm/s²)²/Hz instead of
/// g²/Hz, the input 0.01·9806.65² gives the same response.
#[test]
fn unit_systems_agree() {
    let metric = vane_text()
        .replace("length = \"mm\"", "length = \"m\"")
        .replace("mass = \"Mg\"", "mass = \"kg\"")
        .replace("mass = 1.8144", "mass = 1814.4")
        .replace("[635.0, 406.4, 254.0]", "[0.635, 0.4064, 0.254]")
        .replace(
            "xx = 138906.2888, yy = 282884.9983, zz = 343754.0462",
            "xx = 138.9062888, yy = 282.8849983, zz = 343.7540462",
        )
        .replace("[1219.2, 889.0, 254.0]", "[1.2192, 0.889, 0.254]")
        .replace("[50.8, 889.0, 254.0]", "[0.0508, 0.889, 0.254]")
        .replace("[50.8, -76.2, 254.0]", "[0.0508, -0.0762, 0.254]")
        .replace("[1219.2, -76.2, 254.0]", "[1.2192, -0.0762, 0.254]")
        .replace(
            "axial = 4027.92, radial = 4027.92",
            "axial = 4027920.0, radial = 4027920.0",
        );
    let model = Model::from_toml(&metric, Path::new("metric.toml"), String::new()).unwrap();
    let solution = solve_random(&model, &solve_modes(&model).unwrap()).unwrap();
    assert_cg_z(
        &solution.responses,
        [1.77427e-3, 159.586e-3, 14778.50e-3],
        1e-5,
    );
    assert_eq!(
        cg_z(&solution.responses, Quantity::Acceleration).units,
        "m/s^2"
    );

    let level = 0.01 * 9806.65f64.powi(2);
    let text = vane_text().replace(
        "asd = { unit = \"g2/Hz\", points = [[1.0, 0.01], [2000.0, 0.01]] }",
        &format!("asd = {{ unit = \"accel2/Hz\", points = [[1.0, {level}], [2000.0, {level}]] }}"),
    );
    assert!(text.contains("accel2/Hz"), "the fixture's ASD line changed");
    let model = Model::from_toml(&text, Path::new("accel2.toml"), String::new()).unwrap();
    let solution = solve_random(&model, &solve_modes(&model).unwrap()).unwrap();
    assert_cg_z(&solution.responses, [1.77427, 159.586, 14778.50], 1e-5);
}

/// An FE grid the ASD table does not cover, or one that does not ascend, is refused by name.
#[test]
fn foreign_grid_refusals() {
    let model = Model::load(&fixture("vane1958/model.toml")).unwrap();
    let modes = solve_modes(&model).unwrap();
    let excitation = &model.excitations[0];
    let solve = |grid: &[f64]| {
        solve_random_on(&model, &modes, excitation, grid, RmsRule::Trapezoid)
            .unwrap_err()
            .to_string()
    };
    let err = solve(&[10.0, 100.0, 2500.0]);
    assert!(
        err.contains("excitation.flat-z.asd") && err.contains("2500 Hz"),
        "{err}"
    );
    let err = solve(&[10.0, 5.0, 20.0]);
    assert!(err.contains("strictly increasing"), "{err}");
    let err = solve(&[10.0]);
    assert!(err.contains("at least two"), "{err}");
}

/// Under a z drive the paper's T1/T2 responses are pure round-off, whose relative integration
/// error never shrinks: the exact integral must still converge (through its round-off floor, in
/// bounded work) and say so, and leave those components negligible beside T3.
#[test]
fn round_off_components_converge() {
    let model = Model::load(&fixture("vane1958/model.toml")).unwrap();
    let modes = solve_modes(&model).unwrap();
    let solution = solve_random(&model, &modes).unwrap();
    assert!(
        !solution
            .warnings
            .iter()
            .any(|w| w.contains("did not converge")),
        "{:?}",
        solution.warnings
    );
    for quantity in [
        Quantity::Displacement,
        Quantity::Velocity,
        Quantity::Acceleration,
    ] {
        let t3 = cg_z(&solution.responses, quantity).rms_exact;
        for c in ["T1", "T2"] {
            let r = solution
                .responses
                .iter()
                .find(|r| r.point == "cg" && r.component == c && r.quantity == quantity)
                .unwrap();
            assert!(
                r.rms_exact.is_finite() && r.rms_exact <= 1e-12 * t3,
                "{c} {quantity:?}: {}",
                r.rms_exact
            );
        }
    }
}
