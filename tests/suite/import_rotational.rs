//! Rotational isolator stiffness (rp, rq, rr about p, q, r; CBUSH K4–K6, CELAS2 on components
//! 4–6): the native K against the strain energy written out with dot products, and the decks of
//! every dialect run by MYSTRAN and NASTRAN-95 against the native frequencies.

use crate::deck_common;

use deck_common::*;
use isoverify::model::Model;
use isoverify::nastran::Solver;
use isoverify::nastran::deck::Analysis;
use isoverify::nastran::run::{run_mystran, run_nastran95};
use isoverify::solve::{solve_modes, stiffness_matrix};
use nalgebra::{Matrix6, Vector3, Vector6};

/// The inclined fixture with torsional and rocking stiffness on three of its four isolators.
fn rotational_model(name: &str) -> Model {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/fixtures/inclined/model.toml"
    ))
    .unwrap()
    .replace(
        "stiffness = { p = 520.0, q = 260.0, r = 180.0 }",
        "stiffness = { p = 520.0, q = 260.0, r = 180.0, rp = 2.5e6, rq = 1.2e6, rr = 0.8e6 }",
    )
    .replace(
        "stiffness = { axial = 500.0, radial = 230.0 }",
        "stiffness = { axial = 500.0, radial = 230.0, rp = 3.0e6 }",
    )
    .replace(
        "stiffness = { p = 610.0, q = 200.0, r = 275.0 }",
        "stiffness = { p = 610.0, q = 200.0, r = 275.0, rq = 1.5e6, rr = 2.0e6 }",
    );
    let path = scratch(&format!("rotational-{name}")).join("model.toml");
    std::fs::write(&path, text).unwrap();
    Model::load(&path).unwrap()
}

/// ½ Σ k (u·axis)² + ½ Σ k_rot (θ·axis)², u = x + θ × a with the cross product.
fn energy(model: &Model, x: &Vector6<f64>) -> f64 {
    let t = Vector3::new(x[0], x[1], x[2]);
    let theta = Vector3::new(x[3], x[4], x[5]);
    model
        .isolators
        .iter()
        .map(|iso| {
            let u = t + theta.cross(&(iso.position - model.body.cg));
            (0..3)
                .map(|a| {
                    let axis = iso.axes.column(a);
                    0.5 * iso.stiffness[a] * u.dot(&axis).powi(2)
                        + 0.5 * iso.rotational[a] * theta.dot(&axis).powi(2)
                })
                .sum::<f64>()
        })
        .sum()
}

#[test]
fn rotational_springs_add_their_energy_to_k() {
    let model = rotational_model("energy");
    assert_eq!(model.isolators[0].rotational, [2.5e6, 1.2e6, 0.8e6]);
    assert_eq!(model.isolators[1].rotational, [0.0; 3]);
    let e = |i: usize| Vector6::ith(i, 1.0);
    let expected = Matrix6::from_fn(|i, j| {
        if i == j {
            2.0 * energy(&model, &e(i))
        } else {
            energy(&model, &(e(i) + e(j))) - energy(&model, &e(i)) - energy(&model, &e(j))
        }
    });
    let k = stiffness_matrix(&model);
    let scale = expected.amax();
    assert!((k - expected).amax() <= 1e-12 * scale, "{k}\n{expected}");
    // The rotational springs matter: the rotational block grows by more than 10 %.
    let without = {
        let mut m = model.clone();
        m.isolators.iter_mut().for_each(|i| i.rotational = [0.0; 3]);
        stiffness_matrix(&m)
    };
    assert!(
        k[(3, 3)] > 1.1 * without[(3, 3)],
        "{} vs {}",
        k[(3, 3)],
        without[(3, 3)]
    );
}

fn solver_matches_native(dialect: Solver, var: &str) {
    let test = format!("rotational stiffness, {} modes", dialect.name());
    let Some(exe) = solver(var, &test) else {
        return;
    };
    let model = rotational_model(dialect.name());
    let dir = scratch(&format!("rotational-{}", dialect.name()));
    let decks = write(&model, dialect, Analysis::Modes, None, &dir);
    let run = match dialect {
        Solver::Nastran95 => run_nastran95(&exe, None, &decks[0], TIMEOUT),
        _ => run_mystran(&exe, &decks[0], TIMEOUT),
    }
    .unwrap_or_else(|e| panic!("{test}: {e}"));
    let fe = eigen_frequencies(&run.output);
    let native = solve_modes(&model).unwrap().frequencies_hz();
    let diff = max_relative_difference(&fe, &native);
    eprintln!("{test}: FE {fe:?}, native {native:?}, max relative difference {diff:.2e}");
    // NASTRAN-95 computes in single precision; MYSTRAN prints 7 digits.
    assert!(diff <= 2e-6, "{test}: {diff:.2e}");
}

#[test]
fn mystran_reads_pbush_k4_to_k6() {
    solver_matches_native(Solver::Mystran, "ISOVERIFY_MYSTRAN");
}

#[test]
fn nastran95_reads_celas2_on_components_4_to_6() {
    solver_matches_native(Solver::Nastran95, "ISOVERIFY_NASTRAN95");
}
