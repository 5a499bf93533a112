//! One bulk data card type for both directions: `import` reads a deck's cards into it and
//! `nastran::deck` builds cards in it to write. The cards both sides know (GRID, CORD2R/C/S,
//! CONM2, RBE2, CBUSH, PBUSH, CELAS2) have a typed form with `read` and `card`, so a field's
//! position and its default are stated once and the importer and the deck writer cannot disagree.

mod geometry;
mod mass;
mod springs;

pub use geometry::{Cord2, CordKind, Grid};
pub use mass::Conm2;
pub use springs::{Cbush, Celas2, Orientation, Pbush, Rbe2};

use crate::error::{Error, Result};
use std::borrow::Cow;
use std::path::PathBuf;

/// One data field of a card: blank, a number, or text as read from a deck (trimmed, upper-cased).
#[derive(Debug, Clone, PartialEq)]
pub enum Field {
    Blank,
    Int(i64),
    Real(f64),
    Text(String),
}

impl Field {
    /// A field as read from a deck: empty is blank, anything else text.
    pub fn read(text: String) -> Self {
        if text.is_empty() {
            Field::Blank
        } else {
            Field::Text(text)
        }
    }
}

impl From<i64> for Field {
    fn from(v: i64) -> Self {
        Field::Int(v)
    }
}

impl From<f64> for Field {
    fn from(v: f64) -> Self {
        Field::Real(v)
    }
}

impl From<&str> for Field {
    fn from(v: &str) -> Self {
        Field::Text(v.to_string())
    }
}

impl From<Option<i64>> for Field {
    fn from(v: Option<i64>) -> Self {
        v.map_or(Field::Blank, Field::Int)
    }
}

/// Where a card read from a deck starts.
#[derive(Debug, Clone, PartialEq)]
pub struct Source {
    pub file: PathBuf,
    pub line: usize,
}

/// A logical card: its name and its data fields 2, 3, … (8 per logical line, continued as
/// needed), and where it was read from, if it was.
#[derive(Debug, Clone, PartialEq)]
pub struct Card {
    pub name: String,
    pub fields: Vec<Field>,
    pub source: Option<Source>,
}

impl Card {
    /// A card to be written.
    pub fn new(name: impl Into<String>, fields: Vec<Field>) -> Self {
        Card {
            name: name.into(),
            fields,
            source: None,
        }
    }

    /// A card read from `file` at `line`: empty fields are blank, the rest text.
    pub fn read(name: String, fields: Vec<String>, file: PathBuf, line: usize) -> Self {
        Card {
            name,
            fields: fields.into_iter().map(Field::read).collect(),
            source: Some(Source { file, line }),
        }
    }

    /// The line the card starts on, for a card read from a deck.
    pub fn line(&self) -> Option<usize> {
        self.source.as_ref().map(|s| s.line)
    }

    /// The card's id (field 2) for messages, or its name alone.
    pub fn label(&self) -> String {
        match self.text(0) {
            id if id.is_empty() => self.name.clone(),
            id => format!("{} {id}", self.name),
        }
    }

    /// An error naming the file, the line and the card.
    pub fn error(&self, message: impl std::fmt::Display) -> Error {
        match &self.source {
            Some(s) => Error::Parse {
                file: s.file.clone(),
                message: format!("line {}: {}: {message}", s.line, self.label()),
            },
            // A card built to be written and read back (the round-trip tests).
            None => Error::Parse {
                file: PathBuf::from("(card being written)"),
                message: format!("{}: {message}", self.label()),
            },
        }
    }

    /// Data field `index` (0 = field 2) as text, empty when blank or past the card's end.
    pub fn text(&self, index: usize) -> Cow<'_, str> {
        match self.fields.get(index) {
            None | Some(Field::Blank) => Cow::Borrowed(""),
            Some(Field::Text(t)) => Cow::Borrowed(t),
            Some(Field::Int(v)) => Cow::Owned(v.to_string()),
            Some(Field::Real(v)) => Cow::Owned(format!("{v:?}")),
        }
    }

    pub fn is_blank(&self, index: usize) -> bool {
        matches!(self.fields.get(index), None | Some(Field::Blank))
    }

    fn field_error(&self, index: usize, expected: &str) -> Error {
        self.error(format!(
            "field {}: expected {expected}, found \"{}\"",
            index + 2,
            self.text(index)
        ))
    }

    /// An integer field; None when blank.
    pub fn int_or_blank(&self, index: usize) -> Result<Option<i64>> {
        match self.fields.get(index) {
            None | Some(Field::Blank) => Ok(None),
            Some(Field::Int(v)) => Ok(Some(*v)),
            Some(Field::Text(t)) => t
                .parse::<i64>()
                .map(Some)
                .map_err(|_| self.field_error(index, "an integer")),
            Some(Field::Real(_)) => Err(self.field_error(index, "an integer")),
        }
    }

    pub fn int(&self, index: usize) -> Result<i64> {
        self.int_or_blank(index)?
            .ok_or_else(|| self.field_error(index, "an integer"))
    }

    pub fn int_or(&self, index: usize, default: i64) -> Result<i64> {
        Ok(self.int_or_blank(index)?.unwrap_or(default))
    }

    /// A real field (integers accepted); None when blank.
    pub fn real_or_blank(&self, index: usize) -> Result<Option<f64>> {
        let value = match self.fields.get(index) {
            None | Some(Field::Blank) => return Ok(None),
            Some(Field::Int(v)) => Some(*v as f64),
            Some(Field::Real(v)) => Some(*v),
            Some(Field::Text(t)) => parse_real(t),
        };
        match value {
            Some(v) if v.is_finite() => Ok(Some(v)),
            _ => Err(self.field_error(index, "a real number")),
        }
    }

    pub fn real(&self, index: usize) -> Result<f64> {
        self.real_or_blank(index)?
            .ok_or_else(|| self.field_error(index, "a real number"))
    }

    pub fn real_or(&self, index: usize, default: f64) -> Result<f64> {
        Ok(self.real_or_blank(index)?.unwrap_or(default))
    }

    /// Three consecutive reals from `index`, each blank read as 0.
    pub fn vector_or_zero(&self, index: usize) -> Result<[f64; 3]> {
        Ok([
            self.real_or(index, 0.0)?,
            self.real_or(index + 1, 0.0)?,
            self.real_or(index + 2, 0.0)?,
        ])
    }

    /// The card's id (field 2) as a positive integer.
    pub fn id(&self) -> Result<i64> {
        match self.int(0)? {
            id if id > 0 => Ok(id),
            _ => Err(self.field_error(0, "a positive id")),
        }
    }

    /// A card of the expected name, else an error naming what was found.
    fn expect(&self, names: &[&str]) -> Result<()> {
        if names.contains(&self.name.as_str()) {
            Ok(())
        } else {
            Err(self.error(format!("expected a {} card", names.join(" or "))))
        }
    }
}

/// Reads a real the way Nastran does: `1.5`, `1.5E-3`, `1.5D-3`, `1.5-3`, `.5+2`.
pub fn parse_real(s: &str) -> Option<f64> {
    let s = s.trim().to_ascii_uppercase().replace('D', "E");
    if let Ok(v) = s.parse::<f64>() {
        return Some(v);
    }
    // An exponent sign after the first character that is not preceded by E.
    let bytes = s.as_bytes();
    let at = (1..bytes.len())
        .rev()
        .find(|&i| (bytes[i] == b'+' || bytes[i] == b'-') && bytes[i - 1] != b'E')?;
    format!("{}E{}", &s[..at], &s[at..]).parse().ok()
}

fn reals(values: &[f64]) -> impl Iterator<Item = Field> + '_ {
    values.iter().map(|&v| Field::Real(v))
}
