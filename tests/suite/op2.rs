//! The OP2 reader on the eight sample files of `fe-corpus/op2/`: against the figures the same
//! runs print in their f06 and punch files, against pyNastran 1.4.1 reading the same bytes, and
//! against SPEC §15's worked values; and on files written here in every layout (64-bit, big
//! endian, split records) and damaged ones.

use crate::common;
use crate::op2_writer;

use common::op2_pynastran::{compare_with_pynastran, curve};
use common::*;
use isoverify::nastran::results::{
    Curve, FeResults, ParseOptions, Solver, parse_file, parse_reader,
};
use op2_writer::{Op2Writer, W, real_row, table3};
use std::path::{Path, PathBuf};

fn corpus(rel: &str) -> Option<PathBuf> {
    skip::env_path(
        "ISOVERIFY_FE_CORPUS",
        &format!("op2 test of {rel}"),
        "point it at the shared fe-corpus folder, as `.ci/run` does",
    )
    .map(|dir| dir.join(rel))
}

fn parsed(path: &Path) -> FeResults {
    match parse_file(path, &ParseOptions::default()) {
        Ok(r) => r,
        Err(e) => panic!("{}: {e}", path.display()),
    }
}

/// √(trapezoid ∫ PSD df) over the output frequencies.
fn trapezoid_rms(c: &Curve) -> f64 {
    let area: f64 = c
        .points
        .to_vec()
        .windows(2)
        .map(|p| 0.5 * (p[0][1] + p[1][1]) * (p[1][0] - p[0][0]))
        .sum();
    area.sqrt()
}

#[test]
fn spec_worked_values_of_the_nx_random_file() {
    let Some(path) = corpus("op2/random_test_nx.op2") else {
        return;
    };
    let r = parsed(&path);
    assert_eq!((r.solver, r.version.as_deref()), (Solver::Nx, Some("8.5")));
    let acce = curve(&r, "PSDF", "ACCELERATION", 1, 1);
    // The input PSD at 20 Hz (as f32) and the OUGRMS1 value.
    assert_eq!(acce.points.get(0).unwrap()[0], 20.0);
    assert!(
        (acce.points.get(0).unwrap()[1] - 1.0e-2).abs() < 1e-9,
        "{:?}",
        acce.points.get(0).unwrap()
    );
    assert!(rel(acce.rms.unwrap(), 11.336) < 5e-5, "{:?}", acce.rms);
    assert_eq!(acce.points.len(), 199);
    // NX's RMS is the trapezoid over the output frequencies, for every curve of the file.
    let mut checked = 0;
    for c in r.curves.iter().filter(|c| c.kind == "PSDF") {
        let rms = c.rms.unwrap();
        if rms > 0.0 {
            assert!(
                rel(trapezoid_rms(c), rms) < 1e-5,
                "{} {} {}: {rms}",
                c.quantity,
                c.grid,
                c.component
            );
            checked += 1;
        }
    }
    assert!(checked >= 12, "{checked}");
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn eigenvalues_match_the_f06_of_the_same_run() {
    let (Some(op2), Some(f06)) = (
        corpus("op2/random_test_nx.op2"),
        corpus("msc/random_test_nx.f06"),
    ) else {
        return;
    };
    let (a, b) = (parsed(&op2), parsed(&f06));
    assert_eq!(a.eigenvalues.len(), 14);
    assert_eq!(a.eigenvalues.len(), b.eigenvalues.len());
    for (x, y) in a.eigenvalues.iter().zip(&b.eigenvalues) {
        assert_eq!(x.mode, y.mode);
        // The f06 prints 7 significant digits.
        assert!(rel(x.frequency_hz, y.frequency_hz) < 1e-6, "{x:?} {y:?}");
        assert!(rel(x.eigenvalue, y.eigenvalue) < 1e-6, "{x:?} {y:?}");
        assert!(rel(x.generalized_mass, y.generalized_mass) < 1e-6);
    }
}

#[test]
fn beam_modes_post_minus_1_and_minus_2_match_the_f06() {
    let (Some(m1), Some(m2), Some(f06)) = (
        corpus("op2/beam_modes_m1.op2"),
        corpus("op2/beam_modes_m2.op2"),
        corpus("msc/beam_modes.f06"),
    ) else {
        return;
    };
    let (a, b, f) = (parsed(&m1), parsed(&m2), parsed(&f06));
    // POST -2 has no header, and says so; the results are the same numbers.
    assert_eq!(a.run_date.as_deref(), Some("APRIL 10, 2013"));
    assert!(a.warnings.is_empty(), "{:?}", a.warnings);
    assert!(
        b.warnings.iter().any(|w| w.contains("POST,-2")),
        "{:?}",
        b.warnings
    );
    assert_eq!(a.eigenvalues, b.eigenvalues);
    assert_eq!(a.eigenvectors, b.eigenvectors);
    assert_eq!(a.grid_point_weight, b.grid_point_weight);
    assert_eq!(a.eigenvectors.len(), 10);
    for (x, y) in a.eigenvalues.iter().zip(&f.eigenvalues) {
        assert!(rel(x.frequency_hz, y.frequency_hz) < 1e-6, "{x:?} {y:?}");
    }
    // Modes 5 and 6 are single (the others come in pairs, whose shapes any solver may rotate):
    // their shapes match the printed ones to print precision, up to sign.
    for mode in [5, 6] {
        let (x, y) = (&a.eigenvectors[mode - 1], &f.eigenvectors[mode - 1]);
        assert_eq!(x.frequency_hz, Some(a.eigenvalues[mode - 1].frequency_hz));
        let scale = y
            .points
            .iter()
            .flat_map(|p| p.values)
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        let dot: f64 = x
            .points
            .iter()
            .zip(&y.points)
            .map(|(p, q)| p.values[0] * q.values[0] + p.values[1] * q.values[1])
            .sum();
        let sign = dot.signum();
        for (p, q) in x.points.iter().zip(&y.points) {
            assert_eq!(p.grid, q.grid);
            for c in 0..6 {
                assert!(
                    (sign * p.values[c] - q.values[c]).abs() <= 1e-6 * scale,
                    "mode {mode} grid {} c {c}: {} {}",
                    p.grid,
                    p.values[c],
                    q.values[c]
                );
            }
        }
    }
    let (w, g) = (a.grid_point_weight.unwrap(), f.grid_point_weight.unwrap());
    assert!(
        rel(w.mass, g.mass) < 1e-6 && rel(w.cg[0], g.cg[0]) < 1e-6,
        "{w:?} {g:?}"
    );
    assert!(rel(w.inertia_cg.unwrap()[1][1], g.inertia_cg.unwrap()[1][1]) < 1e-6);
}

#[test]
fn static_displacement_matches_the_punch() {
    let (Some(op2), Some(pch)) = (corpus("op2/cbush.op2"), corpus("msc/cbush.pch")) else {
        return;
    };
    let (a, b) = (parsed(&op2), parsed(&pch));
    assert_eq!((a.solver, a.version.as_deref()), (Solver::Nx, Some("10.1")));
    assert_eq!(a.real_vectors.len(), 1);
    let (x, y) = (&a.real_vectors[0], &b.real_vectors[0]);
    assert_eq!((x.quantity.as_str(), x.subcase), ("DISPLACEMENT", Some(1)));
    assert_eq!(x.points.len(), y.points.len());
    for (p, q) in x.points.iter().zip(&y.points) {
        assert_eq!(p.grid, q.grid);
        for c in 0..6 {
            assert!(
                (p.values[c] - q.values[c]).abs() <= 1e-7 * q.values[c].abs(),
                "{p:?} {q:?}"
            );
        }
    }
    assert_eq!(x.points.get(1).unwrap().values[0] as f32, 1.0e-6);
}

#[test]
fn every_corpus_file_reads_as_pynastran_reads_it() {
    let Some(dir) = corpus("op2") else { return };
    for (file, at_least) in [
        ("beam_modes_m1.op2", 100),
        ("beam_modes_m2.op2", 100),
        ("cbush.op2", 2),
        ("good_sine.op2", 2000),
        ("ofprand1.op2", 100),
        ("random_test_nx.op2", 1000),
        ("rms_tri_oesrmx1.op2", 40),
        ("units_mass_spring_damper.op2", 6),
    ] {
        let path = dir.join(file);
        let r = parsed(&path);
        let Some(py) = pynastran(&path) else { return };
        let n = compare_with_pynastran(&r, &py);
        assert!(n >= at_least, "{file}: only {n} values compared");
        assert!(
            r.warnings.iter().all(|w| !w.contains("truncated")),
            "{file}: {:?}",
            r.warnings
        );
    }
}

#[test]
fn old_msc_random_tables() {
    let Some(path) = corpus("op2/ofprand1.op2") else {
        return;
    };
    let r = parsed(&path);
    // OUGRMS2 and OUGNO2 hold node rows: grid 3306's T3 RMS and N0 land on its PSD curve.
    let h = r.heading.as_ref().unwrap();
    assert_eq!(
        (h.title.as_str(), h.label.as_str()),
        ("RANDOM OFP FORMAT, OFPRAND1", "SUBCASE 1")
    );
    assert_eq!(
        h.subtitle,
        "DATA PRINTED IN F06 FILE, UNCOUPLED EXCITATIONS"
    );
    let c = curve(&r, "PSDF", "DISPLACEMENT", 3306, 3);
    assert_eq!(
        c.points.iter().map(|p| p[0]).collect::<Vec<_>>(),
        [0.0, 2.5, 10.0]
    );
    assert!(rel(c.rms.unwrap(), 2.239164e-2) < 1e-6, "{:?}", c.rms);
    assert!(rel(c.zero_crossings_hz.unwrap(), 3.575772) < 1e-6);
    // The acceleration RMS of OAGRMS2 (which pyNastran misreads).
    assert!(
        rel(
            curve(&r, "PSDF", "ACCELERATION", 3306, 3).rms.unwrap(),
            17.748703
        ) < 1e-6
    );
    assert_eq!(curve(&r, "AUTO", "DISPLACEMENT", 3306, 3).points.len(), 5);
}

/// A small file of every family, written in the given layout.
fn written(big_endian: bool, word: usize, split_words: usize) -> Vec<u8> {
    let mut w = Op2Writer::new(Vec::new(), big_endian, word);
    w.split_words = split_words;
    w.header("NX2019.2");
    w.begin_table("LAMA");
    w.block(&table3(21, 6, 0, W::I(0), W::I(0), 0, 0, 7, "SMALL"));
    // Numbers f32 holds exactly, so every layout carries the same values.
    let lambda = 78.5 * 78.5;
    w.block(&[
        W::I(1),
        W::I(1),
        W::F(lambda),
        W::F(78.5),
        W::F(12.5),
        W::F(1.0),
        W::F(lambda),
    ]);
    w.end_table();
    w.begin_table("GEOM1");
    w.block(&[W::I(1), W::I(2), W::I(3)]);
    w.end_table();
    w.begin_table("OUGV1");
    w.block(&table3(21, 7, 1, W::I(1), W::F(lambda), 0, 1, 8, "SMALL"));
    let mut rows = Vec::new();
    real_row(1, 1, [0.5, -0.25, 0.125, 0.0, 1.0, -2.0], &mut rows);
    real_row(2001, 2, [3.0, 0.0, 0.0, 0.0, 0.0, 0.0], &mut rows);
    w.block(&rows);
    w.end_table();
    // NX SORT2 acceleration PSD of grid 1 at 10, 20, 40 Hz, then its RMS.
    w.begin_table("OUGPSD2");
    w.block(&table3(50, 6611, 1, W::I(10), W::I(0), 0, 1, 8, "SMALL"));
    let mut rows = Vec::new();
    for (f, v) in [(10.0, 0.5), (20.0, 1.0), (40.0, 0.25)] {
        rows.extend([
            W::F(f),
            W::I(1),
            W::F(0.0),
            W::F(0.0),
            W::F(v),
            W::F(0.0),
            W::F(0.0),
            W::F(0.0),
        ]);
    }
    w.block(&rows);
    w.end_table();
    w.begin_table("OUGRMS1");
    w.block(&table3(50, 4811, 1, W::I(0), W::I(0), 0, 1, 8, "SMALL"));
    let mut rows = Vec::new();
    real_row(1, 1, [0.0, 0.0, 4.5, 0.0, 0.0, 0.0], &mut rows);
    w.block(&rows);
    w.end_table();
    // Frequency response at 5 Hz, magnitude/phase.
    w.begin_table("OUGV1");
    w.block(&table3(51, 1011, 1, W::F(5.0), W::I(0), 0, 3, 14, "SMALL"));
    let mut row = vec![W::I(10), W::I(1)];
    row.extend([2.0, 0.0, 0.0, 0.0, 0.0, 0.0].map(W::F));
    row.extend([90.0, 0.0, 0.0, 0.0, 0.0, 0.0].map(W::F));
    w.block(&row);
    w.end_table();
    w.finish();
    w.into_inner()
}

fn parse_bytes(bytes: &[u8]) -> isoverify::Result<FeResults> {
    parse_reader(bytes, Path::new("written.op2"), &ParseOptions::default())
}

#[test]
fn every_layout_reads_the_same() {
    let Ok(reference) = parse_bytes(&written(false, 4, 0)) else {
        panic!("did not parse")
    };
    assert_eq!(
        (reference.solver, reference.version.as_deref()),
        (Solver::Nx, Some("2019.2"))
    );
    assert_eq!(reference.eigenvalues[0].frequency_hz, 12.5);
    let v = &reference.eigenvectors[0];
    assert_eq!(
        (v.mode, v.subcase, v.frequency_hz),
        (1, Some(1), Some(12.5))
    );
    assert_eq!(
        v.points.get(0).unwrap().values,
        [0.5, -0.25, 0.125, 0.0, 1.0, -2.0]
    );
    assert_eq!(
        (
            v.points.get(1).unwrap().grid,
            v.points.get(1).unwrap().point_type
        ),
        (2001, Some('S'))
    );
    let psd = curve(&reference, "PSDF", "ACCELERATION", 1, 3);
    assert_eq!(psd.points, [[10.0, 0.5], [20.0, 1.0], [40.0, 0.25]]);
    assert_eq!(psd.rms, Some(4.5));
    let fr = reference.complex_vectors.get(0).expect("complex row 0");
    assert_eq!(
        (fr.quantity, fr.frequency_hz, fr.printed_as),
        ("ACCELERATION", Some(5.0), "MAGNITUDE/PHASE")
    );
    assert!(fr.re[0].abs() < 1e-15 && (fr.im[0] - 2.0).abs() < 1e-15);
    assert!(reference.warnings.is_empty(), "{:?}", reference.warnings);
    for (big_endian, word, split) in [
        (true, 4, 0),
        (false, 8, 0),
        (true, 8, 0),
        (false, 4, 3),
        (true, 8, 5),
    ] {
        let Ok(r) = parse_bytes(&written(big_endian, word, split)) else {
            panic!("{big_endian} {word} {split} did not parse")
        };
        assert_eq!(
            r, reference,
            "big endian {big_endian}, {word}-byte words, split {split}"
        );
    }
}

#[test]
fn damaged_files_keep_what_was_read_or_exit_2() {
    let bytes = written(false, 4, 0);
    // Cut inside the last table: everything before it is kept, with a warning.
    let cut = bytes.len() - 40;
    let Ok(r) = parse_bytes(&bytes[..cut]) else {
        panic!("did not parse")
    };
    assert_eq!(r.eigenvalues.len(), 1);
    assert!(
        r.warnings.iter().any(|w| w.contains("truncated")),
        "{:?}",
        r.warnings
    );
    // A record length claiming 2 GB: refused, not allocated.
    let mut huge = bytes[..12].to_vec();
    huge.extend_from_slice(&i32::MAX.to_le_bytes());
    huge.extend_from_slice(&[0; 64]);
    assert!(parse_bytes(&huge).is_err());
    let dir = temp_dir("op2-damaged");
    let file = dir.join("cut.op2");
    std::fs::write(&file, &bytes[..60]).unwrap();
    let out = isoverify(&["parse", file.to_str().unwrap()]);
    assert_exit(&out, 2);
    assert!(
        stderr(&out).contains("cut.op2") && stderr(&out).contains("truncated"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn parse_json_of_an_op2() {
    let dir = temp_dir("op2-json");
    let file = dir.join("small.op2");
    std::fs::write(&file, written(false, 4, 0)).unwrap();
    let out = isoverify(&["parse", file.to_str().unwrap(), "--json"]);
    assert_exit(&out, 0);
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(v["kind"], "op2");
    assert_eq!(v["eigenvectors"][0]["points"][0]["grid"], 1);
    let psd = v["curves"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["component"] == 3)
        .unwrap();
    assert_eq!(
        (
            psd["kind"].as_str(),
            psd["quantity"].as_str(),
            psd["rms"].as_f64()
        ),
        (Some("PSDF"), Some("ACCELERATION"), Some(4.5))
    );
    assert_eq!(psd["points"][1], serde_json::json!([20.0, 1.0]));
}

/// NX writes a MEFFMASS request's EFMASSS table with empty records; a zero matrix column is one
/// too. The reader steps over them, and the results after them are read.
#[test]
fn empty_records_are_stepped_over() {
    let mut w = Op2Writer::new(Vec::new(), false, 4);
    w.header("NX2022.1");
    w.begin_table("EFMASSS");
    w.block_bytes(&[]);
    w.block(&[W::I(1), W::I(2)]);
    w.block_bytes(&[]);
    w.end_table();
    w.begin_table("LAMA");
    w.block(&table3(21, 6, 0, W::I(0), W::I(0), 0, 0, 7, "EMPTY"));
    w.block(
        &[1, 1]
            .map(W::I)
            .into_iter()
            .chain([4.0, 2.0, 0.25, 1.0, 4.0].map(W::F))
            .collect::<Vec<_>>(),
    );
    w.end_table();
    w.finish();
    let r = parse_bytes(&w.into_inner()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.eigenvalues.len(), 1);
    assert_eq!(r.eigenvalues[0].frequency_hz, 0.25);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

/// A file that ends after a whole table, without the closing `[0]` marker, is complete; one that
/// ends inside a table is truncated.
#[test]
fn a_file_ending_between_tables_is_complete() {
    let bytes = written(false, 4, 0);
    let complete = &bytes[..bytes.len() - 12];
    let r = parse_bytes(complete).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    assert_eq!(r.complex_vectors.len(), 1);
    let cut = parse_bytes(&bytes[..bytes.len() - 24]).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        cut.warnings.iter().any(|w| w.contains("truncated")),
        "{:?}",
        cut.warnings
    );
}

/// The writing program from the header: MSC's release digits, MYSTRAN's fixed date, and an
/// unknown version named as such.
#[test]
fn the_writer_is_told_by_the_header() {
    for (version, date, solver, printed) in [
        (
            "XXXXXXXX20211   0   ",
            [5, 4, 21],
            Solver::Msc,
            Some("2021.1"),
        ),
        ("XXXXXXXX", [3, 24, 21], Solver::Mystran, None),
        ("XXXXXXXX", [12, 5, 11], Solver::Msc, None),
        ("OS2019.1", [1, 2, 20], Solver::Unknown, Some("OS2019.1")),
    ] {
        let mut w = Op2Writer::new(Vec::new(), false, 4);
        w.header_dated(version, date);
        w.finish();
        let r = parse_bytes(&w.into_inner()).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            (r.solver, r.version.as_deref()),
            (solver, printed),
            "{version}"
        );
    }
}
