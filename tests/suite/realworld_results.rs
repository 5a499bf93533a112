//! The readers and `compare` on third-party result files (`fe-corpus/realworld/`, see its
//! SOURCES.md) and on files MYSTRAN writes here: each checked against pyNastran 1.4.1 reading
//! the same bytes or against the tables the file itself prints.

use crate::common;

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

/// An MSC 2019 run whose TITLE is Femap's "Simcenter Nastran Static Analysis Set": the banner and
/// the page header's program field say MSC, and the ten printed eigenvalues are read.
#[test]
fn msc_2019_f06_with_a_simcenter_title() {
    let Some(path) = realworld("cofe/truss72_modes.f06") else {
        return;
    };
    let r = parsed(&path);
    assert_eq!(
        (r.solver, r.version.as_deref()),
        (Solver::Msc, Some("2019.0.0-CL621679"))
    );
    assert_eq!(r.run_date.as_deref(), Some("JUNE 7, 2021"));
    let cycles: Vec<f64> = r.eigenvalues.iter().map(|e| e.frequency_hz).collect();
    assert_eq!(
        cycles,
        [
            2.545570E+01,
            2.545570E+01,
            3.894089E+01,
            6.855535E+01,
            7.370520E+01,
            7.370520E+01,
            1.110227E+02,
            1.276247E+02,
            1.366591E+02,
            1.366591E+02
        ]
    );
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

/// MSC 2018.2 SEMODES: one REAL EIGENVALUES table per superelement, each row keeping the id its
/// page header names (SUPERELEMENT 1 and 2, then 0, the residual).
#[test]
fn superelement_eigenvalue_tables_keep_their_id() {
    let Some(path) = realworld("cofe/cbsuper1mode.f06") else {
        return;
    };
    let r = parsed(&path);
    assert_eq!(
        (r.solver, r.version.as_deref()),
        (Solver::Msc, Some("2018.2.0-CL585948"))
    );
    let rows: Vec<(Option<u32>, u32, f64)> = r
        .eigenvalues
        .iter()
        .map(|e| (e.superelement, e.mode, e.frequency_hz))
        .collect();
    assert_eq!(rows.len(), 10);
    assert_eq!(rows[0], (Some(1), 1, 1.380011E+03));
    assert_eq!(rows[3], (Some(2), 1, 8.933322E+03));
    assert_eq!(rows[6], (Some(0), 1, 3.497555E+02));
    assert_eq!(rows[9].0, Some(0));
}

/// A punch of bulk data only (SOL 200's updated cards) says it holds no results.
#[test]
fn a_bulk_data_punch_says_no_results() {
    let Some(path) = realworld("pynastran/cpmopt.pch") else {
        return;
    };
    let r = parsed(&path);
    assert!(r.eigenvectors.is_empty() && r.real_vectors.is_empty() && r.curves.is_empty());
    assert!(
        r.warnings
            .iter()
            .any(|w| w.starts_with("no results") && w.contains("DESVAR") && w.contains("PBAR")),
        "{:?}",
        r.warnings
    );
    let out = isoverify(&["parse", path.to_str().unwrap()]);
    assert!(stderr(&out).contains("no results"), "{}", stderr(&out));
}

/// A valid UFF without dataset 58 is refused naming the datasets it holds.
#[test]
fn a_uff_without_dataset_58_names_what_it_holds() {
    for (file, holds) in [
        ("UFFFiles.jl/dataset164.unv", "dataset 164 (units)"),
        ("UFFFiles.jl/dataset55.unv", "dataset 55 (data at nodes)"),
    ] {
        let Some(path) = realworld(file) else { return };
        let out = isoverify(&["parse", path.to_str().unwrap()]);
        assert_exit(&out, 2);
        assert!(stderr(&out).contains(holds), "{file}: {}", stderr(&out));
    }
}

/// MYSTRAN prints SPC and MPC forces, element forces and stresses under the same
/// `OUTPUT FOR EIGENVECTOR n` heading as the mode shape: six modes are six vectors, each equal to
/// the vector of the run without those requests, and the other blocks are named in a note.
#[test]
fn mystran_force_and_stress_blocks_are_not_eigenvectors() {
    let test = "MYSTRAN SOL 103 with SPCFORCES, MPCFORCES, ELFORCE, STRESS";
    let Some(exe) = mystran(test) else { return };
    let plain = fixture_text("vane1958/mystran/model_mystran_modes.bdf");
    let deck = plain.replace(
        "DISPLACEMENT(PRINT) = ALL",
        "DISPLACEMENT(PRINT) = ALL\nSPCFORCES = ALL\nMPCFORCES = ALL\nELFORCE = ALL\nSTRESS = ALL",
    );
    assert_ne!(deck, plain);
    let dir = run_mystran(&exe, "mystran-forces", &deck);
    let r = parsed(&dir.join("mystran-forces.F06"));
    let reference = parsed(&fixture("vane1958/mystran/model_mystran_modes.F06"));
    assert_eq!(r.eigenvalues.len(), 6);
    assert_eq!(r.eigenvectors.len(), 6);
    for (a, b) in r.eigenvectors.iter().zip(&reference.eigenvectors) {
        assert_eq!((a.mode, &a.points), (b.mode, &b.points));
    }
    let note = r
        .warnings
        .iter()
        .find(|w| w.contains("OUTPUT FOR EIGENVECTOR"))
        .unwrap_or_else(|| panic!("{:?}", r.warnings));
    for block in [
        "SPC FORCES (6)",
        "MPC FORCES (6)",
        "ELEMENT ENGINEERING FORCES (6)",
    ] {
        assert!(note.contains(block), "{block}: {note}");
    }
}

/// A body that is one grid — CONM2 and CBUSH (six stiffnesses) on grid 10, no RBE2 — imported,
/// solved by MYSTRAN, compared: its grid pairs with the CG, every MAC and cross-orthogonality
/// check is there and passes (the FE shapes once read as zero: MAC 0, a false FAIL).
#[test]
fn a_one_grid_body_pairs_its_grid() {
    let test = "MYSTRAN one-grid body";
    let Some(exe) = mystran(test) else { return };
    let deck = fixture_text("decks/one_grid_body.bdf");
    let dir = run_mystran(&exe, "one-grid-body", &deck);
    let bdf = dir.join("one-grid-body.bdf");
    let model = dir.join("model.toml");
    let out = isoverify(&[
        "import",
        bdf.to_str().unwrap(),
        "-o",
        model.to_str().unwrap(),
        "--units",
        "m,kg,s",
    ]);
    assert_exit(&out, 0);
    let f06 = dir.join("one-grid-body.F06");
    let out = isoverify(&[
        "compare",
        model.to_str().unwrap(),
        f06.to_str().unwrap(),
        "--json",
    ]);
    assert_exit(&out, 0);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let checks = v["checks"].as_array().unwrap();
    let count = |kind: &str| checks.iter().filter(|c| c["kind"] == kind).count();
    // Six pairs and the two repeated roots (K5/Iyy = K6/Izz, K1/m = K4/Ixx).
    assert_eq!(count("mac"), 8);
    assert_eq!(count("cross-orthogonality"), 7);
    for c in checks.iter().filter(|c| c["kind"] == "mac") {
        assert!(c["value"].as_f64().unwrap() > 0.9999, "{c}");
    }
}
