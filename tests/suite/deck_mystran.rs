//! MYSTRAN runs the generated modes decks; its natural frequencies equal the native ones.

use crate::deck_common;

use deck_common::*;
use isoverify::nastran::Solver;
use isoverify::nastran::deck::Analysis;
use isoverify::nastran::run::run_mystran;
use isoverify::solve::solve_modes;

fn mystran_matches_native(case: &str) {
    let test = format!("mystran modes {case}");
    let Some(exe) = solver("ISOVERIFY_MYSTRAN", &test) else {
        return;
    };
    let model = fixture(case);
    let dir = scratch(&format!("mystran-{case}"));
    let decks = write(&model, Solver::Mystran, Analysis::Modes, None, &dir);
    assert_eq!(decks.len(), 1);
    let run = run_mystran(&exe, &decks[0], TIMEOUT).unwrap_or_else(|e| panic!("{test}: {e}"));
    let fe = eigen_frequencies(&run.output);
    let native = solve_modes(&model).unwrap().frequencies_hz();
    let diff = max_relative_difference(&fe, &native);
    eprintln!("{test}: MYSTRAN {fe:?}, native {native:?}, max relative difference {diff:.2e}");
    assert!(diff <= 2e-6, "{test}: {diff:.2e}");
}

#[test]
fn vane1958_modes() {
    mystran_matches_native("vane1958");
}

#[test]
fn inclined_modes() {
    mystran_matches_native("inclined");
}
