//! Everything Nastran: writing decks per dialect, reading f06 and punch output, running a solver.

pub mod card;
pub mod deck;
pub mod results;
pub mod run;
mod solver;

pub use solver::{Solver, choice};
