//! The application layer: one typed use case per thing the tool does, the same for the command
//! line (`cli`) and the GUI (`web`). Each takes typed options (no clap type, no HTTP request) and
//! returns a typed result that serialises (serde) to the JSON the tool writes: `--json`,
//! `comparison.json`, `correlation.json` and the GUI's answers are these results, so the two
//! front ends cannot drift apart. `cli` and `web` only translate arguments and requests into
//! these calls and the results into text, files and answers; neither imports the other, and
//! nothing below this layer imports either.

pub mod compare;
pub mod correlate;
pub mod decks;
pub mod import;
pub mod modes;
pub mod optimise;
pub mod qualify;
pub mod random;
pub mod shock;
pub mod uncertainty;
pub mod verify;

use crate::compare::Verdict;
use crate::model::Model;
use crate::report::json::summary;
use serde::{Serialize, Serializer};

/// Exit codes: 0 pass, 1 out of tolerance, 2 bad input or error. The GUI answers them too, so a
/// verify run reads the same in both.
pub const EXIT_OK: u8 = 0;
pub const EXIT_OUT_OF_TOLERANCE: u8 = 1;
pub const EXIT_ERROR: u8 = 2;

/// A verdict as its exit code.
pub fn exit_code(verdict: Verdict) -> u8 {
    match verdict {
        Verdict::Pass => EXIT_OK,
        Verdict::Fail => EXIT_OUT_OF_TOLERANCE,
    }
}

/// A result's model as the head of its JSON: title, file and sha256 (`serialize_with`).
pub fn model_summary<S: Serializer>(model: &Model, s: S) -> Result<S::Ok, S::Error> {
    summary(model).serialize(s)
}
