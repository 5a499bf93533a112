//! Running the helper programs the tests compare against (Python scripts, a solver).

use std::process::{Command, Output};

/// Runs `command` and returns its output, failing the test with the command and its stderr
/// when it does not exit successfully.
#[track_caller]
pub fn run_ok(command: &mut Command) -> Output {
    let out = command
        .output()
        .unwrap_or_else(|e| panic!("{command:?}: {e}"));
    assert!(
        out.status.success(),
        "{command:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}
