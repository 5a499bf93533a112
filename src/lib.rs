//! isoverify: cross-verification of the vibration analysis of passively isolated avionics
//! against Nastran.
//!
//! Data flows one way: [`model`] → [`solve`] → `nastran` (decks, results) → `compare` → `report`.
//! The `isoverify` binary is a thin command-line layer over [`cli`].

pub mod cli;
pub mod compare;
pub mod correlate;
pub mod error;
pub mod files;
pub mod import;
pub mod model;
pub mod nastran;
pub mod optimise;
pub mod progress;
pub mod report;
pub mod solve;
pub mod testdata;
pub mod uncertainty;
pub mod web;

pub use error::{Error, Result};
