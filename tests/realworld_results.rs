//! The readers and `compare` on third-party result files (`fe-corpus/realworld/`, see its
//! SOURCES.md) and on files MYSTRAN writes here: each checked against pyNastran 1.4.1 reading
//! the same bytes or against the tables the file itself prints.

mod common;

use common::op2_pynastran::compare_with_pynastran;
use common::*;
use isoverify::nastran::results::{FeResults, ParseOptions, Solver, parse_file};
use std::path::{Path, PathBuf};

fn realworld(rel: &str) -> Option<PathBuf> {
    skip::env_path(
        "ISOVERIFY_FE_CORPUS",
        &format!("real-world file {rel}"),
        "point it at the shared fe-corpus folder, as `.ci/run` does",
    )
    .map(|dir| dir.join("realworld").join(rel))
}

fn parsed(path: &Path) -> FeResults {
    parse_file(path, &ParseOptions::default()).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn mystran(test: &str) -> Option<PathBuf> {
    skip::env_path(
        "ISOVERIFY_MYSTRAN",
        test,
        "`.ci/run` installs MYSTRAN and sets the variable",
    )
}

/// Runs MYSTRAN on `deck` (text) as `dir/name.bdf`; returns the directory.
fn run_mystran(exe: &Path, name: &str, deck: &str) -> PathBuf {
    let dir = temp_dir(name);
    let path = dir.join(format!("{name}.bdf"));
    std::fs::write(&path, deck).unwrap();
    command::run_ok(std::process::Command::new(exe).arg(&path).current_dir(&dir));
    dir
}

/// MSC 2021 writes the OP2 header's version record in two blocks (`XXXXXXXX`, then the release
/// digits): read, and every displacement equal to pyNastran's.
#[test]
fn msc_2021_split_header_op2() {
    let Some(path) = realworld("pynastran/cbush_test.op2") else {
        return;
    };
    let r = parsed(&path);
    assert_eq!(
        (r.solver, r.version.as_deref()),
        (Solver::Msc, Some("2021.1"))
    );
    assert_eq!(r.run_date.as_deref(), Some("MAY 4, 2021"));
    let displacements = &r.real_vectors[0];
    assert_eq!(displacements.quantity, "DISPLACEMENT");
    assert_eq!(displacements.points.len(), 252);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    let Some(py) = pynastran(&path) else { return };
    assert_eq!(compare_with_pynastran(&r, &py), 252);
}

/// pmultrand.op2's PCOMPT table has an empty record early in the file; the reader steps over it
/// and reads to the end: the element force, stress and random tables pyNastran 1.4.1 reads after
/// it (OEF1X, OES1X, OESATO1, OESRMS1, OESNO1, OESCRM1) are met, and said to hold nothing
/// isoverify reads.
#[test]
fn op2_with_an_empty_record_is_read_to_its_end() {
    let Some(path) = realworld("pynastran/pmultrand.op2") else {
        return;
    };
    let r = parsed(&path);
    assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
    let note = &r.warnings[0];
    assert!(note.starts_with("no results"), "{note}");
    for table in [
        "PCOMPT", "OEF1X", "OES1X", "OESATO1", "OESRMS1", "OESNO1", "OESCRM1",
    ] {
        assert!(note.contains(table), "{table}: {note}");
    }
}

/// MYSTRAN writes an OP2 (PARAM,POST,-1) with MSC's `XXXXXXXX` header: recognised as MYSTRAN by
/// its fixed header date, and its mode shapes equal to pyNastran's and to the F06 of the run.
#[test]
fn mystran_op2_is_mystran() {
    let test = "MYSTRAN OP2";
    let Some(exe) = mystran(test) else { return };
    let deck = fixture_text("vane1958/mystran/model_mystran_modes.bdf")
        .replace(
            "DISPLACEMENT(PRINT) = ALL",
            "DISPLACEMENT(PRINT,PLOT) = ALL",
        )
        .replace("BEGIN BULK", "BEGIN BULK\nPARAM,POST,-1");
    let dir = run_mystran(&exe, "mystran-op2", &deck);
    let op2 = parsed(&dir.join("mystran-op2.OP2"));
    assert_eq!(
        (op2.solver, op2.version.as_deref()),
        (Solver::Mystran, None)
    );
    assert_eq!(op2.run_date, None);
    let f06 = parsed(&dir.join("mystran-op2.F06"));
    assert_eq!(f06.solver, Solver::Mystran);
    assert_eq!(op2.eigenvectors.len(), 6);
    assert_eq!(f06.eigenvectors.len(), 6);
    for (a, b) in op2.eigenvectors.iter().zip(&f06.eigenvectors) {
        assert_eq!(a.mode, b.mode);
        for (p, q) in a.points.iter().zip(&b.points) {
            assert_eq!(p.grid, q.grid);
            for (x, y) in p.values.iter().zip(&q.values) {
                // The F06 prints 6 significant digits; the OP2 holds f32.
                assert!(
                    (x - y).abs() <= 1e-5 * x.abs().max(1e-12) + 1e-12,
                    "{a:?} {b:?}"
                );
            }
        }
    }
    let Some(py) = pynastran(&dir.join("mystran-op2.OP2")) else {
        return;
    };
    assert!(compare_with_pynastran(&op2, &py) >= 6 * 9);
}
