//! Nastran input decks of a model: `isoverify deck`, the GUI's `/api/deck`.

use crate::error::Result;
use crate::model::Model;
use crate::nastran::Solver;
use crate::nastran::deck::field::FieldWidth;
use crate::nastran::deck::{Analysis, BaseDrive, DeckFile, DeckOptions, write_decks};
use crate::solve::solve_modes;
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};

/// Which decks: the dialect and how they are written.
#[derive(Debug, Clone, Copy)]
pub struct DeckRequest {
    pub dialect: Solver,
    pub options: DeckOptions,
}

impl DeckRequest {
    /// The request by the names the GUI's query takes: dialect `msc`, `mystran` or `nastran95`,
    /// analysis `modes` or `random`, base drive `spcd` or `large-mass`.
    pub fn from_names(
        dialect: &str,
        analysis: &str,
        small_field: bool,
        base_drive: Option<&str>,
    ) -> Result<DeckRequest> {
        Ok(DeckRequest::new(
            Solver::parse(dialect)?,
            Analysis::parse(analysis)?,
            small_field,
            base_drive.map(BaseDrive::parse).transpose()?,
        ))
    }

    pub fn new(
        dialect: Solver,
        analysis: Analysis,
        small_field: bool,
        base_drive: Option<BaseDrive>,
    ) -> DeckRequest {
        DeckRequest {
            dialect,
            options: DeckOptions {
                analysis,
                width: if small_field {
                    FieldWidth::Small
                } else {
                    FieldWidth::Large
                },
                base_drive,
            },
        }
    }
}

/// The decks in memory, with the modal solution's warnings; serialises to the GUI's answer
/// `{files: [{name, text}], warnings}`.
#[derive(Debug)]
pub struct Decks {
    pub files: Vec<DeckFile>,
    pub warnings: Vec<String>,
}

/// Every deck is built before any is written, so a refusal leaves an output directory untouched.
pub fn decks(model: &Model, request: DeckRequest) -> Result<Decks> {
    let modes = solve_modes(model)?;
    let files = write_decks(model, &modes, request.dialect, request.options)?;
    Ok(Decks {
        files,
        warnings: modes.warnings,
    })
}

impl Serialize for Decks {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        struct File<'a>(&'a DeckFile);
        impl Serialize for File<'_> {
            fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
                let mut f = s.serialize_struct("File", 2)?;
                f.serialize_field("name", &self.0.file_name)?;
                f.serialize_field("text", &self.0.text)?;
                f.end()
            }
        }
        let mut d = s.serialize_struct("Decks", 2)?;
        let files: Vec<File> = self.files.iter().map(File).collect();
        d.serialize_field("files", &files)?;
        d.serialize_field("warnings", &self.warnings)?;
        d.end()
    }
}
