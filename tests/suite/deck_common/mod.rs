//! Helpers for the deck integration tests: which solvers are installed, writing a fixture's decks
//! into a scratch directory, and reading the few numbers the tests need from solver output.
#![allow(dead_code)]

use isoverify::model::Model;
use isoverify::nastran::Solver;
use isoverify::nastran::deck::field::FieldWidth;
use isoverify::nastran::deck::{Analysis, BaseDrive, DeckOptions, save, write_decks};
use isoverify::nastran::results::{FeResults, ParseOptions, parse_file};
use isoverify::solve::solve_modes;
use std::path::{Path, PathBuf};
use std::time::Duration;

pub const TIMEOUT: Duration = Duration::from_secs(300);

pub use crate::common::{command, skip};

/// The executable named by environment variable `var`, or None after a recorded skip.
pub fn solver(var: &str, test: &str) -> Option<PathBuf> {
    skip::env_path(var, test, "`.ci/run` installs it and sets the variable")
}

pub fn fixture(case: &str) -> Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .join(case)
        .join("model.toml");
    Model::load(&path).unwrap_or_else(|e| panic!("{case}: {e}"))
}

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("deck-tests")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Writes the decks of `model` into `dir`; returns their paths.
pub fn write(
    model: &Model,
    dialect: Solver,
    analysis: Analysis,
    drive: Option<BaseDrive>,
    dir: &Path,
) -> Vec<PathBuf> {
    let modes = solve_modes(model).unwrap();
    let options = DeckOptions {
        analysis,
        width: FieldWidth::Large,
        base_drive: drive,
    };
    let decks = write_decks(model, &modes, dialect, options).unwrap();
    save(dir, &decks).unwrap()
}

/// A solver output read by the harness's own parser, with no FATAL message in it.
pub fn results(path: &Path) -> FeResults {
    let r = parse_file(path, &ParseOptions::default())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(!r.has_fatal(), "{}: {:?}", path.display(), r.first_fatal());
    r
}

/// Cyclic frequencies of the real eigenvalue table.
pub fn eigen_frequencies(path: &Path) -> Vec<f64> {
    results(path)
        .eigenvalues
        .iter()
        .map(|e| e.frequency_hz)
        .collect()
}

pub fn max_relative_difference(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    a.iter()
        .zip(b)
        .map(|(x, y)| ((x - y) / y).abs())
        .fold(0.0, f64::max)
}
