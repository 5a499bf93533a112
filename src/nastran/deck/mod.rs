//! Nastran input decks of a model, one writer per dialect. Executive and case control come from
//! the templates in `bdf_templates/` (embedded in the binary); the bulk data is written by the
//! shared pieces below, so every dialect numbers the model the same way:
//!
//! | id            | what                                                                  |
//! |---------------|-----------------------------------------------------------------------|
//! | GRID 1        | the CG; carries CONM2 1 (the body)                                    |
//! | GRID 100+i    | isolator i's elastic centre on the body, RBE2 3 dependent on grid 1   |
//! | GRID 200+i    | isolator i's base side, coincident with 100+i                         |
//! | CORD2R i      | isolator i's axes: x = p (axial), y = q, z = r (radial)               |
//! | GRID 300+j    | named point j, RBE2 3 dependent on grid 1                             |
//! | GRID 400      | large-mass base drive: master of the base grids (RBE2 4), CONM2 2     |
//! | CORD2R 400    | the drive system: x = the excitation direction                        |
//! | CBUSH 100+i   | isolator i, base -> body grid in CORD2R i, PBUSH 100+i (MSC, MYSTRAN)  |
//! | CELAS2 1000+10i+a | isolator i along (a = 1, 2, 3) or about (4, 5, 6) p, q, r (NASTRAN-95) |
//!
//! i and j count from 1 in model order. Set ids: SPC 1, METHOD 10, FREQUENCY 20, DLOAD 30,
//! SDAMPING 40, RANDOM 50 (the templates refer to them); the base drive's SPCD or DAREA is set 31,
//! its TABLED1 32, the ASD's TABRND1 51; sustained load k's GRAV is set 101+k (subcase k+1); a
//! shock's TLOAD1 is DLOAD 30 on DAREA 31 with the pulse in TABLED1 61, TSTEP 60, and NASTRAN-95
//! carries the isolators' dampers as TF set 70 (TFL).

mod bulk;
mod dynamics;
pub mod field;
mod msc;
mod mystran;
mod nastran95;
mod numbering;
mod shock;
mod statics;
mod templates;

use crate::error::{Error, Result};
use crate::files::write_atomic;
use crate::model::{Excitation, Model, Shock, frequency_grid};
use crate::nastran::{Solver, choice};
use crate::solve::Modes;
use field::{Card, CardWriter, Field, FieldWidth};
use nalgebra::Vector3;
use std::path::{Path, PathBuf};

use bulk::*;
use dynamics::*;
pub use numbering::*;
use shock::*;
pub use shock::{TimeSteps, pulse_knots, time_steps};
use statics::static_deck;
pub use statics::sustained_load_set;
use templates::*;

/// A dialect's deck writer (see [`Solver::dialect`]).
fn writer(dialect: Solver) -> &'static dyn DeckWriter {
    match dialect {
        Solver::Mystran => &mystran::Mystran,
        Solver::Nastran95 => &nastran95::Nastran95,
        _ => &msc::Msc,
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Analysis {
    Modes,
    Random,
    /// The sustained loads: one static subcase per `[[sustained]]` load.
    Static,
    /// Modal transient response to each `[[shock]]` pulse, one deck per pulse.
    Shock,
}

impl Analysis {
    /// The analysis by the name the CLI and the GUI take.
    pub fn parse(name: &str) -> Result<Self> {
        choice("analysis", name)
    }

    pub fn name(self) -> &'static str {
        match self {
            Analysis::Modes => "modes",
            Analysis::Random => "random",
            Analysis::Static => "static",
            Analysis::Shock => "shock",
        }
    }
}

/// How the base acceleration enters a random deck.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum BaseDrive {
    /// Enforced motion: SPCD on the base grids, RLOAD2 TYPE=ACCE.
    Spcd,
    /// A mass of [`LARGE_MASS_FACTOR`] × the body's on a base master grid, loaded by DAREA.
    LargeMass,
}

impl BaseDrive {
    /// The base drive by the name the CLI and the GUI take.
    pub fn parse(name: &str) -> Result<Self> {
        choice("base drive", name)
    }
}

/// The large mass is this many times the body's: it perturbs the response by about 1/factor.
pub const LARGE_MASS_FACTOR: f64 = 1e6;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DeckOptions {
    pub analysis: Analysis,
    pub width: FieldWidth,
    /// None: the dialect's default (SPCD for MSC, large mass for NASTRAN-95).
    pub base_drive: Option<BaseDrive>,
}

/// One deck: its file name (no directory) and its text.
#[derive(Debug, Clone, PartialEq)]
pub struct DeckFile {
    pub file_name: String,
    pub text: String,
}

/// What a dialect does: refuse what it cannot express, or write its decks. A new dialect is one
/// new file implementing this and one line in [`writer`].
trait DeckWriter {
    fn write(&self, deck: &Deck) -> Result<Vec<DeckFile>>;
}

/// Everything a dialect's writer needs: the model, its native modes (for the eigenvalue range and
/// per-mode damping) and the options.
pub struct Deck<'a> {
    pub model: &'a Model,
    pub modes: &'a Modes,
    pub options: DeckOptions,
    /// Msc, Mystran or Nastran95.
    pub dialect: Solver,
}

/// Writes the decks of `model` in `solver`'s dialect; one per excitation for a random analysis,
/// one per pulse for a shock analysis.
pub fn write_decks(
    model: &Model,
    modes: &Modes,
    solver: Solver,
    options: DeckOptions,
) -> Result<Vec<DeckFile>> {
    if model.isolators.len() > MAX_PER_KIND || model.points.len() > MAX_PER_KIND {
        return Err(Error::Unsupported(format!(
            "the deck numbering holds at most {MAX_PER_KIND} isolators and {MAX_PER_KIND} points; the model has {} and {}",
            model.isolators.len(),
            model.points.len()
        )));
    }
    let deck = Deck {
        model,
        modes,
        options,
        dialect: solver.dialect()?,
    };
    writer(deck.dialect).write(&deck)
}

/// Writes each deck into `dir` through a temporary file and a rename, so an error never leaves
/// a half-written deck; returns the paths written.
pub fn save(dir: &Path, decks: &[DeckFile]) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let mut written = Vec::new();
    for d in decks {
        let path = dir.join(&d.file_name);
        write_atomic(&path, d.text.as_bytes())?;
        written.push(path);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_template_placeholder_is_known() {
        for t in [
            msc::MODES_TEMPLATE,
            msc::RANDOM_TEMPLATE,
            mystran::MODES_TEMPLATE,
            nastran95::MODES_TEMPLATE,
            nastran95::RANDOM_TEMPLATE,
            msc::STATIC_TEMPLATE,
            mystran::STATIC_TEMPLATE,
            nastran95::STATIC_TEMPLATE,
            msc::SHOCK_TEMPLATE,
            nastran95::SHOCK_TEMPLATE,
        ] {
            let values = [
                ("HEADER", ""),
                ("TITLE", ""),
                ("SUBTITLE", ""),
                ("OUTPUT_SET", ""),
                ("XY_REQUESTS", ""),
                ("SUBCASES", ""),
                ("BULK", ""),
            ];
            render(t, &values).unwrap();
        }
        assert!(render("{{NOPE}}", &[]).is_err());
    }

    #[test]
    fn templates_select_the_sets_the_bulk_data_defines() {
        let modes = [
            msc::MODES_TEMPLATE,
            mystran::MODES_TEMPLATE,
            nastran95::MODES_TEMPLATE,
        ];
        let random = [msc::RANDOM_TEMPLATE, nastran95::RANDOM_TEMPLATE];
        for t in modes.iter().chain(&random) {
            assert!(t.contains(&format!("\nMETHOD = {METHOD_SET}\n")), "{t}");
            assert!(t.contains(&format!("\nSPC = {SPC_SET}\n")), "{t}");
        }
        for t in random {
            for (name, id) in [
                ("FREQUENCY", FREQUENCY_SET),
                ("DLOAD", DLOAD_SET),
                ("SDAMPING", SDAMPING_SET),
                ("RANDOM", RANDOM_SET),
            ] {
                assert!(t.contains(&format!("{name} = {id}\n")), "{name} in {t}");
            }
        }
    }

    #[test]
    fn perpendicular_is_perpendicular() {
        for d in [
            Vector3::x(),
            Vector3::z(),
            Vector3::new(1.0, 0.5, 0.25).normalize(),
        ] {
            let z = perpendicular(&d);
            assert!(d.dot(&z).abs() < 1e-15 && (z.norm() - 1.0).abs() < 1e-15);
        }
    }
}
