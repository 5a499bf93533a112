//! isoverify: cross-verification of the vibration analysis of passively isolated avionics
//! against Nastran.
//!
//! Data flows one way: [`model`] → [`solve`] → `nastran` (decks, results) → `compare` → `report`.
//! [`app`] holds the use cases; the `isoverify` binary's [`cli`] and the GUI's [`web`] only
//! translate arguments and requests into them.

pub mod app;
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
pub mod qualify;
pub mod report;
pub mod shock;
pub mod solve;
pub mod testdata;
pub mod uncertainty;
#[cfg(feature = "web")]
pub mod web;

pub use error::{Error, Result};
