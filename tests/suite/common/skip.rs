//! Skipping a test that needs something the machine lacks (a solver, the FE corpus, Chromium),
//! visibly, and never under CI.
//!
//! The API is two functions:
//! - [`env_path`]`(var, test, how)` returns the existing path named by environment variable
//!   `var` (for the FE corpus and the UFF data, `../shared/…` beside the checkout when the
//!   variable is unset and that folder is there), or records a skip of `test` and returns `None`;
//! - [`skip`]`(test, missing, how)` records a skip for any other reason.
//!
//! A skip is recorded by
//! - panicking, when `ISOVERIFY_REQUIRE_ALL=1` (`.ci/run` sets it): on CI a skip is a failure,
//!   and the panic names what is missing and how to provide it;
//! - otherwise writing one line straight to the process's stderr (not the test harness's
//!   captured `eprintln!`, so it shows in `cargo test` output) and appending it to a log that
//!   `tests/zz_skip_summary.rs` — the last test target cargo runs, a plain `main` without
//!   libtest's capture — prints as the final list and deletes.
//!
//! Every test binary of one `cargo test` is a child of the same cargo process, so the log is
//! keyed by the parent process id: a summary never lists a previous run's skips.

use std::io::Write;
use std::path::PathBuf;

/// The environment variable under which a skip fails the test.
pub const REQUIRE_ALL: &str = "ISOVERIFY_REQUIRE_ALL";

/// Third-party data a fresh checkout beside `../shared` finds without being told.
const SHARED_DEFAULTS: [(&str, &str); 2] = [
    ("ISOVERIFY_FE_CORPUS", "../shared/fe-corpus"),
    ("ISOVERIFY_UFF_DATA", "../shared/test-data/uff"),
];

/// The path named by `var` when it is set and exists (or its `../shared` default, unset);
/// otherwise a recorded skip of `test`. `how` says how to provide it, e.g. "`.ci/run` installs
/// it".
pub fn env_path(var: &str, test: &str, how: &str) -> Option<PathBuf> {
    let shared = SHARED_DEFAULTS
        .iter()
        .find(|(name, _)| *name == var)
        .map(|(_, relative)| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(relative))
        .filter(|path| path.exists());
    match std::env::var_os(var).map(PathBuf::from).or(shared) {
        Some(path) if path.exists() => Some(path),
        Some(path) => {
            skip(
                test,
                &format!("{var}={} does not exist", path.display()),
                how,
            );
            None
        }
        None => {
            skip(test, &format!("{var} is not set"), how);
            None
        }
    }
}

/// Records that `test` did not run because `missing`; `how` says how to provide it.
/// Panics under `ISOVERIFY_REQUIRE_ALL=1`.
pub fn skip(test: &str, missing: &str, how: &str) {
    let line = format!("SKIPPED {test}: {missing} ({how})");
    if std::env::var_os(REQUIRE_ALL).is_some_and(|v| v == "1") {
        panic!("{line}; {REQUIRE_ALL}=1 forbids skips");
    }
    // One write each, so lines from parallel tests never interleave. Straight to the file
    // descriptor: libtest captures only the print macros.
    let line = format!("{line}\n");
    let _ = std::io::stderr().write_all(line.as_bytes());
    if let Ok(mut log) = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(log_path())
    {
        let _ = log.write_all(line.as_bytes());
    }
}

/// The skip log of the current `cargo test` run (one per parent process).
pub fn log_path() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("skips");
    let _ = std::fs::create_dir_all(&dir);
    dir.join(format!("{}.log", std::os::unix::process::parent_id()))
}
