//! The stored solver runs of generated decks (fixtures/solver-runs/), checked without the
//! solvers: the writer still produces the very decks that were run, and the runs agree with the
//! native solution.

use crate::deck_common;

use deck_common::*;
use isoverify::model::{Model, RmsRule, frequency_grid};
use isoverify::nastran::Solver;
use isoverify::nastran::deck::field::FieldWidth;
use isoverify::nastran::deck::{Analysis, DeckOptions, response_grid, write_decks};
use isoverify::solve::random::{Quantity, solve_random_on};
use isoverify::solve::solve_modes;
use std::path::Path;

const RUNS: &str = "fixtures/solver-runs";

/// Loads a model by the relative path the stored decks record (tests run in the package root).
fn load(path: &str) -> Model {
    Model::load(Path::new(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn deck_text(model: &Model, dialect: Solver, analysis: Analysis) -> Vec<(String, String)> {
    let modes = solve_modes(model).unwrap();
    let options = DeckOptions {
        analysis,
        width: FieldWidth::Large,
        base_drive: None,
    };
    write_decks(model, &modes, dialect, options)
        .unwrap()
        .into_iter()
        .map(|d| (d.file_name, d.text))
        .collect()
}

#[test]
fn stored_decks_are_what_the_writer_writes() {
    let cases = [
        (
            "fixtures/vane1958/model.toml",
            "vane1958",
            Solver::Mystran,
            Analysis::Modes,
        ),
        (
            "fixtures/vane1958/model.toml",
            "vane1958",
            Solver::Nastran95,
            Analysis::Modes,
        ),
        (
            "fixtures/inclined/model.toml",
            "inclined",
            Solver::Mystran,
            Analysis::Modes,
        ),
        (
            "fixtures/inclined/model.toml",
            "inclined",
            Solver::Nastran95,
            Analysis::Modes,
        ),
        (
            "fixtures/solver-runs/vane1958-random/model.toml",
            "vane1958-random",
            Solver::Nastran95,
            Analysis::Random,
        ),
    ];
    for (model, folder, dialect, analysis) in cases {
        for (name, text) in deck_text(&load(model), dialect, analysis) {
            let stored = std::fs::read_to_string(Path::new(RUNS).join(folder).join(&name)).unwrap();
            assert!(
                stored == text,
                "{folder}/{name} differs from what the writer writes now; rerun the solver (README)"
            );
        }
    }
}

#[test]
fn stored_modes_runs_match_native() {
    for case in ["vane1958", "inclined"] {
        let native = solve_modes(&load(&format!("fixtures/{case}/model.toml")))
            .unwrap()
            .frequencies_hz();
        for output in ["model_mystran_modes.F06", "model_nastran95_modes.out"] {
            let fe = eigen_frequencies(&Path::new(RUNS).join(case).join(output));
            let diff = max_relative_difference(&fe, &native);
            assert!(diff <= 2e-6, "{case} {output}: {diff:.2e}");
        }
    }
}

#[test]
fn stored_random_run_matches_native() {
    let model = load("fixtures/solver-runs/vane1958-random/model.toml");
    let modes = solve_modes(&model).unwrap();
    let grid = frequency_grid(&model.frequencies, &modes.frequencies_hz());
    let native = solve_random_on(
        &model,
        &modes,
        &model.excitations[0],
        &grid,
        RmsRule::Trapezoid,
    )
    .unwrap();
    let fe = results(&Path::new(RUNS).join("vane1958-random/model_nastran95_random_flat-z.out"));
    let mut compared = 0;
    for c in fe.curves.iter().filter(|c| c.component == 3) {
        let quantity = match c.quantity.as_str() {
            "DISPLACEMENT" => Quantity::Displacement,
            "VELOCITY" => Quantity::Velocity,
            "ACCELERATION" => Quantity::Acceleration,
            other => panic!("unexpected curve {other}"),
        };
        let n = native
            .iter()
            .find(|r| {
                r.quantity == quantity
                    && r.component == "T3"
                    && response_grid(&model, &r.point) == Some(i64::from(c.grid))
            })
            .unwrap();
        let rms = c.rms.unwrap();
        assert!(
            ((rms - n.rms) / n.rms).abs() <= 2e-4,
            "{quantity:?}: {rms} vs {}",
            n.rms
        );
        compared += 1;
    }
    assert_eq!(compared, 3);
}
