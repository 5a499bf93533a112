//! The commands behind the `isoverify` binary: each translates its arguments into a use case of
//! [`crate::app`] and the result into what to print and the exit code, so the binary stays a
//! thin argument parser and tests can call the commands directly.

pub mod check;
pub mod compare;
pub mod correlate;
pub mod deck;
pub mod import;
mod measured;
pub mod modes;
pub mod optimise;
pub mod parse;
pub mod qualify;
pub mod random;
pub mod report;
pub mod shock;
pub mod uncertainty;
pub mod verify;

pub use crate::app::{EXIT_ERROR, EXIT_OK, EXIT_OUT_OF_TOLERANCE};

/// What a command leaves for the terminal.
#[derive(Debug, Default)]
pub struct Outcome {
    pub stdout: String,
    /// Written after `stdout` as it is produced: output too large to hold as one string (the
    /// JSON of a large OP2 runs to gigabytes).
    pub stream: Option<Stream>,
    /// Warnings, one per line.
    pub warnings: Vec<String>,
    pub exit: u8,
}

/// Writes output to the terminal.
type Writes = dyn FnOnce(&mut dyn std::io::Write) -> std::io::Result<()> + Send;

/// Output written straight to the terminal.
pub struct Stream(pub Box<Writes>);

impl Stream {
    /// `value` as [`to_json`] prints it, without the string.
    pub fn json<T: serde::Serialize + Send + 'static>(value: T) -> Stream {
        Stream(Box::new(move |out| {
            crate::report::json::write_json(out, &value)
        }))
    }
}

impl std::fmt::Debug for Stream {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Stream")
    }
}

impl Outcome {
    pub fn ok(stdout: String, warnings: Vec<String>) -> Self {
        Outcome {
            stdout,
            stream: None,
            warnings,
            exit: EXIT_OK,
        }
    }
}

pub use crate::report::json::to_json;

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
