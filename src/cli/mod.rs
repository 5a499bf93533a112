//! The commands behind the `isoverify` binary. Each returns what to print and the exit code, so
//! the binary stays a thin argument parser and tests can call the commands directly.

pub mod check;
pub mod compare;
pub mod correlate;
pub mod deck;
pub mod import;
mod measured;
pub mod modes;
pub mod optimise;
pub mod parse;
pub mod random;
pub mod report;
pub mod serve;
pub mod uncertainty;
pub mod verify;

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

pub use crate::report::json::{ModelSummary, summary, to_json};

/// The library's progress shown on a terminal; the CLI has no cancel but Ctrl-C.
impl crate::progress::Progress for indicatif::ProgressBar {
    fn set_length(&self, total: u64) {
        indicatif::ProgressBar::set_length(self, total);
    }

    fn inc(&self, done: u64) {
        indicatif::ProgressBar::inc(self, done);
    }

    fn is_cancelled(&self) -> bool {
        false
    }
}
