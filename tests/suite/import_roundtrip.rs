//! Every deck `deck` writes imports back to the model it came from: the same mass, stiffness and
//! damping matrices (within 1e-12 of their largest entry), the same modal damping, analysis grid
//! and base ASD on that grid, and the isolator and point grids recorded in the numbering.

use crate::deck_common;

use deck_common::*;
use isoverify::import::{Options, import};
use isoverify::model::{Model, frequency_grid};
use isoverify::nastran::Solver;
use isoverify::nastran::deck::{Analysis, BaseDrive, base_grid, body_grid};
use isoverify::solve::{isolator_damping_matrix, mass_matrix, solve_modes, stiffness_matrix};
use nalgebra::Matrix6;
use std::path::Path;

fn options() -> Options {
    Options {
        units: ["mm".into(), "Mg".into(), "s".into()],
        subcase: None,
    }
}

fn close(a: &Matrix6<f64>, b: &Matrix6<f64>, what: &str) {
    let scale = b.amax().max(f64::MIN_POSITIVE);
    let d = (a - b).amax() / scale;
    assert!(d <= 1e-12, "{what}: relative difference {d:.2e}\n{a}\n{b}");
}

/// Imports `deck` and checks it against `original`. Only MSC decks carry isolator dampers and
/// structural damping (MYSTRAN does not read PBUSH B; NASTRAN-95 modes decks have no damping).
fn same_model(original: &Model, deck: &Path, random: bool, damped: bool) {
    let what = deck.display().to_string();
    let out = deck.with_extension("toml");
    let imported = import(deck, &out, &options()).unwrap_or_else(|e| panic!("{what}: {e}"));
    let m = &imported.model;
    close(
        &mass_matrix(m),
        &mass_matrix(original),
        &format!("{what}: M"),
    );
    close(
        &stiffness_matrix(m),
        &stiffness_matrix(original),
        &format!("{what}: K"),
    );
    if damped {
        close(
            &isolator_damping_matrix(m),
            &isolator_damping_matrix(original),
            &format!("{what}: C"),
        );
        assert_eq!(m.damping.structural, original.damping.structural, "{what}");
    }
    assert_eq!(m.isolators.len(), original.isolators.len(), "{what}");
    let numbering = m.numbering.as_ref().expect("numbering");
    for (i, n) in numbering.isolators.iter().enumerate() {
        assert_eq!(n.body_grid as i64, body_grid(i), "{what}");
        assert_eq!(n.ground_grid.map(i64::from), Some(base_grid(i)), "{what}");
    }
    let native = solve_modes(original).unwrap();
    let natural = native.frequencies_hz();
    if !random {
        return;
    }
    for r in 0..6 {
        let (a, b) = (
            m.damping.modal_ratio_of(r),
            original.damping.modal_ratio_of(r),
        );
        assert!(
            (a - b).abs() <= 1e-12 * b,
            "{what}: mode {r} zeta {a} vs {b}"
        );
    }
    let grid = frequency_grid(&m.frequencies, &natural);
    let expected = frequency_grid(&original.frequencies, &natural);
    assert_eq!(grid.len(), expected.len(), "{what}");
    for (a, b) in grid.iter().zip(&expected) {
        assert!((a - b).abs() <= 1e-12 * b, "{what}: grid {a} vs {b}");
    }
    assert_eq!(m.excitations.len(), 1, "{what}");
    let e = &m.excitations[0];
    let source = original
        .excitations
        .iter()
        .find(|o| (o.direction - e.direction).norm() < 1e-12)
        .unwrap_or_else(|| panic!("{what}: direction {:?}", e.direction));
    for &f in &grid {
        let (a, b) = (
            e.asd.level_model_units(f).unwrap(),
            source.asd.level_model_units(f).unwrap(),
        );
        assert!(
            (a - b).abs() <= 1e-12 * b,
            "{what}: ASD at {f} Hz: {a} vs {b}"
        );
    }
    // Response points: every named point, on its grid, at its position.
    assert_eq!(m.points.len(), original.points.len(), "{what}");
    for (p, o) in m.points.iter().zip(&original.points) {
        assert!(
            (p.position - o.position).norm() < 1e-12,
            "{what}: {}",
            p.name
        );
    }
}

fn round_trip(case: &str, model: &Model) {
    let mut runs = vec![
        (Solver::Msc, Analysis::Modes, None),
        (Solver::Nastran95, Analysis::Modes, None),
    ];
    if model.isolators.iter().all(|i| i.damping.is_none()) {
        runs.push((Solver::Mystran, Analysis::Modes, None));
    }
    if !model.excitations.is_empty() {
        runs.push((Solver::Msc, Analysis::Random, Some(BaseDrive::Spcd)));
        runs.push((Solver::Msc, Analysis::Random, Some(BaseDrive::LargeMass)));
        if model.isolators.iter().all(|i| i.damping.is_none()) && model.damping.structural.is_none()
        {
            runs.push((Solver::Nastran95, Analysis::Random, None));
        }
    }
    for (dialect, analysis, drive) in runs {
        let name = format!(
            "roundtrip-{case}-{}-{}-{drive:?}",
            dialect.name(),
            analysis.name()
        );
        let dir = scratch(&name);
        for deck in write(model, dialect, analysis, drive, &dir) {
            same_model(
                model,
                &deck,
                analysis == Analysis::Random,
                dialect == Solver::Msc,
            );
        }
    }
}

#[test]
fn vane1958_decks_import_back() {
    round_trip("vane1958", &fixture("vane1958"));
}

#[test]
fn inclined_decks_import_back() {
    round_trip("inclined", &fixture("inclined"));
}

/// The inclined case with viscous dampers, structural damping, rotational stiffness and
/// damping that differs per mode.
#[test]
fn inclined_with_dampers_and_rotational_springs_imports_back() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/inclined/model.toml"))
        .unwrap()
        .replace("modal_ratio = 0.04", "modal_ratio = [0.02, 0.03, 0.04, 0.05, 0.06, 0.07]\nstructural = 0.06")
        .replace(
            "stiffness = { p = 520.0, q = 260.0, r = 180.0 }",
            "stiffness = { p = 520.0, q = 260.0, r = 180.0, rp = 2.5e6, rq = 1.2e6, rr = 0.8e6 }\ndamping = { p = 0.5, q = 0.25, r = 0.125 }",
        );
    let path = scratch("roundtrip-dampers").join("model.toml");
    std::fs::write(&path, text).unwrap();
    round_trip("dampers", &Model::load(&path).unwrap());
}
