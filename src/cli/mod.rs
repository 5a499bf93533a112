//! The commands behind the `isoverify` binary. Each returns what to print and the exit code, so
//! the binary stays a thin argument parser and tests can call the commands directly.

pub mod check;
pub mod compare;
pub mod deck;
pub mod modes;
pub mod parse;
pub mod random;
pub mod report;
pub mod verify;

use crate::model::Model;
use serde::Serialize;

/// Exit codes: 0 pass, 1 out of tolerance, 2 bad input or error.
pub const EXIT_OK: u8 = 0;
pub const EXIT_OUT_OF_TOLERANCE: u8 = 1;
pub const EXIT_ERROR: u8 = 2;

/// What a command leaves for the terminal.
#[derive(Debug, Default)]
pub struct Outcome {
    pub stdout: String,
    /// Warnings, one per line.
    pub warnings: Vec<String>,
    pub exit: u8,
}

impl Outcome {
    pub fn ok(stdout: String, warnings: Vec<String>) -> Self {
        Outcome {
            stdout,
            warnings,
            exit: EXIT_OK,
        }
    }
}

/// Pretty JSON with a trailing newline; serde_json writes floats in the shortest form that reads
/// back to the same double, so the text is byte-identical for identical inputs.
pub fn to_json<T: Serialize>(value: &T) -> String {
    let mut s =
        serde_json::to_string_pretty(value).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"));
    s.push('\n');
    s
}

#[derive(Serialize)]
pub struct ModelSummary<'a> {
    pub title: &'a str,
    pub file: String,
    pub sha256: &'a str,
}

/// Title, file and sha256 of the model, for the head of every JSON output.
pub fn summary(model: &Model) -> ModelSummary<'_> {
    ModelSummary {
        title: &model.title,
        file: model.source.path.display().to_string(),
        sha256: &model.source.sha256,
    }
}
