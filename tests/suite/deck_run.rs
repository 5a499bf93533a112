//! The solver runner's failures, with stand-in executables (no solver needed): a missing
//! executable, a FATAL message, a non-zero exit and a timeout are each an Error::Solver that says
//! what happened, and a stale output of an earlier run is never taken for this run's.

use crate::deck_common;

use deck_common::scratch;
use isoverify::Error;
use isoverify::nastran::run::{run_mystran, run_nastran95};
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// A shell script standing in for a solver.
fn stand_in(dir: &Path, name: &str, body: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, format!("#!/bin/sh\n{body}\n")).unwrap();
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
    path
}

fn solver_message(result: isoverify::Result<impl std::fmt::Debug>) -> String {
    match result {
        Err(Error::Solver(m)) => m,
        other => panic!("expected Error::Solver, got {other:?}"),
    }
}

fn deck(dir: &Path) -> PathBuf {
    let deck = dir.join("case.bdf");
    std::fs::write(&deck, "SOL 103\nCEND\nBEGIN BULK\nENDDATA\n").unwrap();
    deck
}

#[test]
fn missing_executable() {
    let dir = scratch("run-missing");
    let m = solver_message(run_mystran(
        &dir.join("no-such-mystran"),
        &deck(&dir),
        Duration::from_secs(5),
    ));
    assert!(m.contains("cannot start MYSTRAN"), "{m}");
}

#[test]
fn fatal_message_is_the_solvers_own() {
    let dir = scratch("run-fatal");
    let exe = stand_in(
        &dir,
        "mystran",
        "printf ' *** USER FATAL MESSAGE 1234: NO EIGENVALUES FOUND\\n   IN THE RANGE GIVEN\\n' > \"${1%.bdf}.F06\"",
    );
    let m = solver_message(run_mystran(&exe, &deck(&dir), Duration::from_secs(5)));
    assert!(
        m.contains("FATAL MESSAGE 1234") && m.contains("IN THE RANGE GIVEN"),
        "{m}"
    );
}

#[test]
fn non_zero_exit_and_stale_output() {
    let dir = scratch("run-exit");
    std::fs::write(dir.join("case.F06"), "an old run's output\n").unwrap();
    let exe = stand_in(&dir, "mystran", "echo crashed; exit 3");
    let m = solver_message(run_mystran(&exe, &deck(&dir), Duration::from_secs(5)));
    assert!(m.contains("wrote no") && m.contains("crashed"), "{m}");
}

#[test]
fn timeout_kills_the_run() {
    let dir = scratch("run-timeout");
    std::fs::create_dir_all(dir.join("rf")).unwrap();
    let bin = dir.join("bin");
    std::fs::create_dir_all(&bin).unwrap();
    let exe = stand_in(&bin, "nastrn", "sleep 30");
    let start = Instant::now();
    let m = solver_message(run_nastran95(
        &exe,
        None,
        &deck(&dir),
        Duration::from_millis(300),
    ));
    assert!(m.contains("did not finish"), "{m}");
    assert!(start.elapsed() < Duration::from_secs(10));
}

#[test]
fn nastran95_reads_stdin_and_environment() {
    let dir = scratch("run-n95");
    std::fs::create_dir_all(dir.join("rf")).unwrap();
    let bin = dir.join("bin");
    std::fs::create_dir_all(&bin).unwrap();
    // Echo the deck, prove the environment arrived, punch a line, end the way NASTRAN-95 does.
    let exe = stand_in(
        &bin,
        "nastrn",
        "cat; echo \"RFDIR=$RFDIR\"; echo punched > \"$PUNCHNM\"; echo ' * * * END OF JOB * * *'",
    );
    let out = run_nastran95(&exe, None, &deck(&dir), Duration::from_secs(5)).unwrap();
    let text = std::fs::read_to_string(&out.output).unwrap();
    assert!(text.starts_with("SOL 103"), "{text}");
    assert!(
        text.contains(&format!("RFDIR={}", dir.join("rf").display())),
        "{text}"
    );
    assert_eq!(
        std::fs::read_to_string(out.punch.unwrap()).unwrap(),
        "punched\n"
    );
    assert!(
        !dir.join("case.scratch").exists(),
        "scratch directory left behind"
    );
}

/// The solver runs in the deck's (or a scratch) directory, so relative paths given by the caller
/// must not reach it as they are. (The only test here that changes the working directory; the
/// others use absolute paths only.)
#[test]
fn relative_deck_and_executable() {
    let dir = scratch("run-relative");
    std::fs::create_dir_all(dir.join("rf")).unwrap();
    let bin = dir.join("bin");
    std::fs::create_dir_all(&bin).unwrap();
    stand_in(
        &bin,
        "nastrn",
        "cat > /dev/null; echo punched > \"$PUNCHNM\"; echo ' * * * END OF JOB * * *'",
    );
    deck(&dir);
    std::env::set_current_dir(&dir).unwrap();
    let out = run_nastran95(
        Path::new("bin/nastrn"),
        None,
        Path::new("case.bdf"),
        Duration::from_secs(5),
    )
    .unwrap();
    assert_eq!(
        std::fs::read_to_string(out.punch.unwrap()).unwrap(),
        "punched\n"
    );
    assert!(out.output.is_absolute() && out.output.is_file());
}
