//! The parsers on real solver output (`ISOVERIFY_FE_CORPUS`, third-party files kept outside the
//! repository). Every expected number below was read off the printed file.

use crate::common;

use isoverify::nastran::results::{
    FeResults, FileKind, Message, ParseOptions, Severity, Solver, parse_file,
};
use std::path::PathBuf;

/// The corpus folder, or `None` after a recorded skip.
fn corpus(test: &str) -> Option<PathBuf> {
    common::skip::env_path(
        "ISOVERIFY_FE_CORPUS",
        test,
        "point it at the shared fe-corpus folder, as `.ci/run` does",
    )
}

/// One corpus file parsed, or `None` after a recorded skip.
fn corpus_file(test: &str, rel: &str) -> Option<FeResults> {
    corpus(test).map(|dir| parse(&dir, rel))
}

fn parse(dir: &std::path::Path, rel: &str) -> FeResults {
    match parse_file(&dir.join(rel), &ParseOptions::default()) {
        Ok(r) => r,
        Err(e) => panic!("{rel}: {e}"),
    }
}

fn close(actual: f64, expected: f64) -> bool {
    (actual - expected).abs() <= 1e-12 * expected.abs().max(1e-300)
}

#[track_caller]
fn assert_close(actual: f64, expected: f64) {
    assert!(close(actual, expected), "{actual} != {expected}");
}

#[track_caller]
fn assert_values(actual: [f64; 6], expected: [f64; 6]) {
    for (a, e) in actual.iter().zip(expected) {
        assert_close(*a, e);
    }
}

fn point(r: &FeResults, mode_index: usize, grid: u32) -> [f64; 6] {
    match r.eigenvectors[mode_index]
        .points
        .iter()
        .find(|p| p.grid == grid)
    {
        Some(p) => p.values,
        None => panic!("grid {grid} not in eigenvector {}", mode_index + 1),
    }
}

fn potentially_fatal(r: &FeResults) -> impl Iterator<Item = &Message> {
    r.messages
        .iter()
        .filter(|m| m.severity == Severity::PotentiallyFatal)
}

fn warnings_of(r: &FeResults, kind: &str) -> usize {
    r.messages
        .iter()
        .filter(|m| m.severity == Severity::Warning && m.text.contains(kind))
        .count()
}

#[test]
fn every_corpus_file_parses() {
    let Some(dir) = corpus("every_corpus_file_parses") else {
        return;
    };
    let mut count = 0;
    for solver in ["msc", "mystran", "nastran95", "nastran95-demos"] {
        let Ok(entries) = std::fs::read_dir(dir.join(solver)) else {
            panic!("{solver} folder missing")
        };
        for entry in entries.flatten() {
            let path = entry.path();
            let ext = path
                .extension()
                .and_then(|e| e.to_str())
                .unwrap_or("")
                .to_ascii_lowercase();
            if ["f06", "out", "pch"].contains(&ext.as_str()) {
                let r = parse_file(&path, &ParseOptions::default());
                let Ok(r) = r else {
                    panic!("{}: {:?}", path.display(), r.err())
                };
                // A run that printed END OF JOB and no FATAL message did not stop.
                let text =
                    String::from_utf8_lossy(&std::fs::read(&path).unwrap_or_default()).into_owned();
                if text.contains("END OF JOB") && !r.has_fatal() {
                    assert_eq!(r.stopped, None, "{}", path.display());
                }
                count += 1;
            }
        }
    }
    assert_eq!(count, 14);
}

#[test]
fn simcenter_beam_modes() {
    let Some(r) = corpus_file("simcenter_beam_modes", "msc/beam_modes.f06") else {
        return;
    };
    assert_eq!((r.solver, r.kind), (Solver::Simcenter, FileKind::F06));
    assert_eq!(r.version.as_deref(), Some("2019.2"));
    assert_eq!(r.run_date.as_deref(), Some("SEPTEMBER 3, 2021"));
    assert_eq!(r.eigenvalues.len(), 10);
    let first = &r.eigenvalues[0];
    assert_eq!((first.mode, first.extraction_order), (1, 1));
    assert_close(first.eigenvalue, 8.232777E+06);
    assert_close(first.radians, 2.869282E+03);
    assert_close(first.frequency_hz, 4.566603E+02);
    assert_close(first.generalized_mass, 8.801022E-03);
    assert_close(first.generalized_stiffness, 7.245685E+04);
    assert_close(r.eigenvalues[9].frequency_hz, 1.111159E+04);
    assert_eq!(r.eigenvectors.len(), 10);
    assert!(r.eigenvectors.iter().all(|v| v.points.len() == 12));
    assert_eq!(r.eigenvectors[0].frequency_hz, Some(4.566603E+02));
    assert_eq!(r.eigenvectors[0].eigenvalue, Some(8.232777E+06));
    assert_values(
        point(&r, 0, 11),
        [
            1.086305E-17,
            -1.784742E-01,
            1.000000E+00,
            5.277323E-17,
            -1.388265E-01,
            -2.477695E-02,
        ],
    );
    assert_values(
        point(&r, 2, 2),
        [
            -1.704770E-17,
            1.574319E-01,
            4.787118E-02,
            -1.236536E-16,
            -4.893741E-02,
            1.609383E-01,
        ],
    );
    let Some(w) = &r.grid_point_weight else {
        panic!("no GPWG")
    };
    assert_eq!(w.reference_point, Some(0));
    assert_close(w.mass, 2.610514E-02);
    assert_values(
        [w.cg[0], w.cg[1], w.cg[2], 0.0, 0.0, 0.0],
        [5.496071E+00, 0.0, 0.0, 0.0, 0.0, 0.0],
    );
    assert_eq!(
        w.principal_inertia,
        Some([3.765757E-03, 2.607945E-01, 2.607945E-01])
    );
    assert_eq!(w.rigid_body_mass.map(|m| m[4][4]), Some(1.049347E+00));
    assert_eq!(
        warnings_of(&r, "BLANK ENTRIES ENCOUNTERED WILL BE IGNORED."),
        1
    );
    assert!(!r.has_fatal());
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn nx_random_test() {
    let Some(r) = corpus_file("nx_random_test", "msc/random_test_nx.f06") else {
        return;
    };
    assert_eq!(r.solver, Solver::Nx);
    assert_eq!(r.version.as_deref(), Some("8.5 MP1"));
    assert_eq!(r.run_date.as_deref(), Some("NOVEMBER 16, 2016"));
    assert_eq!(r.eigenvalues.len(), 14);
    assert_close(r.eigenvalues[0].frequency_hz, 2.523134E+01);
    assert_close(r.eigenvalues[13].eigenvalue, 1.397138E+08);
    let Some(w) = &r.grid_point_weight else {
        panic!("no GPWG")
    };
    assert_close(w.mass, 4.800000E-02);
    assert_eq!(w.cg, [7.666667E+00, -4.166667E-01, 0.0]);
    assert_eq!(w.inertia_cg.map(|i| i[0][1]), Some(-2.666667E-02));
    let autosup = r.messages.iter().find(|m| m.number == Some(9247));
    assert_eq!(
        autosup.map(|m| (m.severity, m.module.as_deref())),
        Some((Severity::Warning, Some("AUTOSUP")))
    );
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn msc_actuator_complex_modes() {
    let Some(r) = corpus_file("msc_actuator_complex_modes", "msc/actuator_tf_modeling.f06") else {
        return;
    };
    assert_eq!(r.solver, Solver::Msc);
    assert_eq!(r.version.as_deref(), Some("2005.1.0"));
    assert_eq!(r.run_date.as_deref(), Some("JULY 12, 2016"));
    assert_eq!(r.eigenvalues.len(), 3);
    assert_close(r.eigenvalues[1].frequency_hz, 7.957747E-02);
    assert_close(r.eigenvalues[1].generalized_mass, 2.444444E+00);
    // 7 complex modes × 3 grids and a scalar point.
    assert_eq!(r.complex_vectors.len(), 28);
    let first = r.complex_vectors.get(0).expect("complex row 0");
    assert_eq!(
        (first.quantity, first.mode, first.grid),
        ("EIGENVECTOR", Some(1), 1)
    );
    assert_eq!(first.eigenvalue, Some([0.0, -4.633926E-01]));
    assert_close(first.re[0], 6.558146E-01);
    let scalar = r.complex_vectors.get(3).expect("complex row 3");
    assert_eq!((scalar.grid, scalar.point_type), (1001, Some('S')));
    assert_eq!(scalar.re, [8.589310E-04, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let mode3 = r
        .complex_vectors
        .iter()
        .find(|v| v.mode == Some(3) && v.grid == 2);
    assert_eq!(mode3.map(|v| v.re[0]), Some(-2.822163E-01));
    assert_eq!(
        warnings_of(&r, "STATISTICS FOR DECOMPOSITION OF MATRIX KYY."),
        1
    );
}

#[test]
fn msc_cbush_f06_and_punch() {
    let Some(dir) = corpus("msc_cbush_f06_and_punch") else {
        return;
    };
    let r = parse(&dir, "msc/cbush.f06");
    assert_eq!(r.solver, Solver::Msc);
    assert_eq!(r.run_date.as_deref(), Some("DECEMBER 29, 2015"));
    let m = r.messages.iter().find(|m| m.severity == Severity::Warning);
    assert_eq!(
        m.map(|m| (m.number, m.module.as_deref())),
        Some((Some(6418), Some("SDR2A")))
    );
    let p = parse(&dir, "msc/cbush.pch");
    assert_eq!(p.kind, FileKind::Punch);
    assert_eq!(p.real_vectors.len(), 1);
    let d = &p.real_vectors[0];
    assert_eq!(
        (d.quantity.as_str(), d.subcase, d.points.len()),
        ("DISPLACEMENT", Some(1), 2)
    );
    assert_eq!(
        d.points.get(1).unwrap().values,
        [1.000000E-06, 0.0, 0.0, 0.0, 0.0, 0.0]
    );
    // $SPCF and $ELEMENT STRAINS are not kept; nothing else is lost.
    assert!(p.eigenvectors.is_empty() && p.complex_vectors.is_empty());
}

#[test]
fn msc_fsi_complex_eigenvector_punch() {
    let Some(r) = corpus_file("msc_fsi_complex_eigenvector_punch", "msc/fsi.pch") else {
        return;
    };
    // 10 modes × 36 points (G and S), four records each.
    assert_eq!(r.complex_vectors.len(), 360);
    let grid2 = r.complex_vectors.get(1).expect("complex row 1");
    assert_eq!(
        (grid2.mode, grid2.grid, grid2.point_type),
        (Some(1), 2, Some('G'))
    );
    assert_eq!(
        grid2.re,
        [0.0, 0.0, 2.754819E-01, 9.244185E-03, -8.594752E-16, 0.0]
    );
    assert_eq!(grid2.im, [0.0; 6]);
    let mode2 = r.complex_vectors.iter().find(|v| v.mode == Some(2));
    assert_eq!(mode2.and_then(|v| v.eigenvalue), Some([0.0, 2.4578596E+02]));
    assert_close(
        mode2.and_then(|v| v.frequency_hz).unwrap_or(0.0),
        2.4578596E+02 / std::f64::consts::TAU,
    );
    let scalar = r
        .complex_vectors
        .iter()
        .find(|v| v.grid == 233 && v.mode == Some(1));
    assert_eq!(
        scalar.map(|v| (v.point_type, v.re[0])),
        Some((Some('S'), 1.0))
    );
    assert!(
        r.warnings.iter().all(|w| !w.contains("fewer or more")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn mystran_vane1958_modes() {
    let Some(r) = corpus_file("mystran_vane1958_modes", "mystran/vane1958_sol103.F06") else {
        return;
    };
    assert_eq!(r.solver, Solver::Mystran);
    assert_eq!(r.version.as_deref(), Some("18.0.0"));
    assert_eq!(r.run_date.as_deref(), Some("12/13/2026 18:17:34.821"));
    let hz: Vec<f64> = r.eigenvalues.iter().map(|e| e.frequency_hz).collect();
    assert_eq!(
        hz,
        [14.99768, 14.99768, 14.99768, 22.18948, 26.10931, 26.15875]
    );
    assert_close(r.eigenvalues[3].eigenvalue, 1.943811E+04);
    assert_close(r.eigenvalues[5].radians, 1.643602E+02);
    assert_eq!(r.eigenvectors.len(), 6);
    assert!(r.eigenvectors.iter().all(|v| v.points.len() == 9));
    // No frequency on MYSTRAN's eigenvector headings: taken from the eigenvalue table.
    assert_eq!(r.eigenvectors[3].frequency_hz, Some(22.18948));
    assert_values(point(&r, 0, 1), [7.423923E-01, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert_values(
        point(&r, 3, 11),
        [0.0, 0.0, 1.098390E+00, 0.0, -1.880161E-03, 0.0],
    );
    assert_values(
        point(&r, 4, 12),
        [-8.231205E-01, -9.964090E-01, 0.0, 0.0, 0.0, 1.705596E-03],
    );
    assert_values(point(&r, 5, 1), [0.0, 0.0, 0.0, -2.683114E-03, 0.0, 0.0]);
    assert_eq!(
        r.eigenvectors[5].points.get(0).unwrap().coordinate_system,
        Some(0)
    );
    let Some(w) = &r.grid_point_weight else {
        panic!("no GPWG")
    };
    assert_close(w.mass, 1.814400E+00);
    assert_eq!(w.cg, [6.350000E+02, 4.064000E+02, 2.540000E+02]);
    assert_eq!(
        w.principal_inertia,
        Some([1.389063E+05, 2.828850E+05, 3.437540E+05])
    );
    assert_eq!(w.inertia_cg.map(|i| i[1][1]), Some(2.828850E+05));
    assert_eq!(w.rigid_body_mass.map(|m| m[0][4]), Some(4.608576E+02));
    assert_eq!(r.messages.len(), 1);
    assert_eq!(r.messages[0].severity, Severity::Information);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn nastran95_plate_modes() {
    let Some(r) = corpus_file("nastran95_plate_modes", "nastran95/d03011a.out") else {
        return;
    };
    assert_eq!(r.solver, Solver::Nastran95);
    assert_eq!(r.version.as_deref(), Some("1995 ED."));
    assert_eq!(r.run_date.as_deref(), Some("MAY 17, 95"));
    // The table is interrupted by a boxed INFORMATION MESSAGE 3307 before its rows.
    assert_eq!(r.eigenvalues.len(), 3);
    assert_eq!(
        (r.eigenvalues[0].mode, r.eigenvalues[0].extraction_order),
        (1, 2)
    );
    assert_close(r.eigenvalues[0].frequency_hz, 9.055634E-01);
    assert_close(r.eigenvalues[2].generalized_mass, 5.601166E+03);
    assert!(
        r.messages
            .iter()
            .any(|m| m.number == Some(3307) && m.origin.as_deref() == Some("NASTRAN"))
    );
    // Each eigenvector spans a page break and continues under the repeated heading.
    assert_eq!(r.eigenvectors.len(), 3);
    assert_eq!(r.eigenvectors[0].points.len(), 55);
    assert_eq!(r.eigenvectors[0].frequency_hz, Some(9.055634E-01));
    assert_eq!(r.eigenvectors[0].eigenvalue, Some(0.323741E+02));
    assert_values(
        point(&r, 0, 111),
        [0.0, 0.0, 1.000000E+00, -1.489614E-11, 0.0, 0.0],
    );
    assert_values(point(&r, 0, 121), [0.0, 0.0, 0.0, 0.0, 1.569410E-01, 0.0]);
    assert_values(point(&r, 1, 1), [0.0, 0.0, 0.0, 3.145222E-01, 0.0, 0.0]);
    let Some(w) = &r.grid_point_weight else {
        panic!("no GPWG")
    };
    assert_eq!(w.reference_point, Some(111));
    assert_close(w.mass, 4.120878601E+04);
    assert_eq!(w.cg, [5.0, 0.0, 0.0]);
    assert_eq!(
        w.inertia_cg.map(|i| [i[0][0], i[1][1], i[2][2]]),
        Some([1.380494331E+06, 3.502746811E+05, 1.730769012E+06])
    );
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn nastran95_beam_frequency_response_and_random() {
    let Some(r) = corpus_file(
        "nastran95_beam_frequency_response_and_random",
        "nastran95/d11011a.out",
    ) else {
        return;
    };
    assert_eq!(r.eigenvalues.len(), 5);
    assert_close(r.eigenvalues[0].frequency_hz, 4.989950E+01);
    // SORT2 magnitude/phase tables at point 6, 41 frequencies each; load vectors are not kept.
    let displacement: Vec<_> = r
        .complex_vectors
        .iter()
        .filter(|v| v.quantity == "DISPLACEMENT")
        .collect();
    let acceleration = r
        .complex_vectors
        .iter()
        .filter(|v| v.quantity == "ACCELERATION")
        .count();
    assert_eq!((displacement.len(), acceleration), (246, 246));
    let at_5hz = displacement
        .iter()
        .find(|v| v.grid == 6 && v.frequency_hz == Some(5.0));
    let Some(at_5hz) = at_5hz else {
        panic!("no point 6 at 5 Hz")
    };
    assert_eq!(at_5hz.printed_as, "MAGNITUDE/PHASE");
    let (m, phase) = (4.333244E-02_f64, 22.7685_f64.to_radians());
    assert_close(at_5hz.re[2], m * phase.cos());
    assert_close(at_5hz.im[2], m * phase.sin());
    // Three XY summaries: PSD of displacement (printed), PSD of acceleration (plotted only),
    // autocorrelation of displacement (printed).
    let summary: Vec<_> = r
        .curves
        .iter()
        .map(|c| {
            (
                c.kind.as_str(),
                c.quantity.as_str(),
                c.grid,
                c.component,
                c.rms,
                c.zero_crossings_hz,
                c.points.len(),
            )
        })
        .collect();
    assert_eq!(
        summary,
        [
            (
                "PSDF",
                "DISPLACEMENT",
                6,
                3,
                Some(7.516472E+01),
                Some(4.993961E+01),
                41
            ),
            (
                "PSDF",
                "ACCELERATION",
                6,
                3,
                Some(7.416824E+06),
                Some(5.034361E+01),
                0
            ),
            (
                "AUTO",
                "DISPLACEMENT",
                6,
                3,
                Some(7.516472E+01),
                Some(4.993961E+01),
                101
            ),
        ]
    );
    assert_eq!(
        r.curves[0].points.get(10).unwrap(),
        [5.000000E+01, 1.091940E+03]
    );
    assert_eq!(
        r.curves[2].points.get(1).unwrap(),
        [1.000000E-03, 5.373677E+03]
    );
    assert_eq!(warnings_of(&r, "SDR2 OUTPUT DATA BLOCK NO. 1 IS PURGED"), 2);
}

#[test]
fn nastran95_beam_restart_displacements() {
    let Some(r) = corpus_file(
        "nastran95_beam_restart_displacements",
        "nastran95/d11011b.out",
    ) else {
        return;
    };
    assert_eq!(r.real_vectors.len(), 1);
    let d = &r.real_vectors[0];
    assert_eq!((d.quantity.as_str(), d.points.len()), ("DISPLACEMENT", 11));
    assert_eq!(
        d.points.get(1).unwrap().values,
        [-8.769585E-03, 0.0, 1.292265E-04, 0.0, -6.222019E-05, 0.0]
    );
    let Some(w) = &r.grid_point_weight else {
        panic!("no GPWG")
    };
    assert_close(w.mass, 1.069208042E-01);
    assert_close(w.cg[0], 1.000000016E+01);
    let m = r.messages.iter().find(|m| m.number == Some(2184));
    assert_eq!(
        m.map(|m| (m.severity, m.origin.as_deref())),
        Some((Severity::Warning, Some("SYSTEM")))
    );
}

#[test]
fn nastran95_vane1958_random_matches_spec() {
    let Some(r) = corpus_file(
        "nastran95_vane1958_random_matches_spec",
        "nastran95/vane1958_random.out",
    ) else {
        return;
    };
    assert_eq!(r.solver, Solver::Nastran95);
    // The large base mass adds a rigid-body mode near 0 Hz (SPEC §6).
    let hz: Vec<f64> = r.eigenvalues.iter().map(|e| e.frequency_hz).collect();
    assert_eq!(
        hz,
        [
            5.627360E-11,
            14.99768,
            14.99768,
            14.99769,
            22.18948,
            26.10931,
            26.15874
        ]
    );
    // SPEC §5: RMS at the CG (grid 1) along z.
    let rms: Vec<_> = r
        .curves
        .iter()
        .map(|c| {
            (
                c.kind.as_str(),
                c.quantity.as_str(),
                c.grid,
                c.component,
                c.rms,
            )
        })
        .collect();
    assert_eq!(
        rms,
        [
            ("PSDF", "DISPLACEMENT", 1, 3, Some(19.19461)),
            ("PSDF", "VELOCITY", 1, 3, Some(231.5962)),
            ("PSDF", "ACCELERATION", 1, 3, Some(15229.70)),
        ]
    );
    assert_eq!(r.curves[2].zero_crossings_hz, Some(1.564012E+01));
    // 1, 2, …, 2000 Hz, printed over 40 pages.
    assert!(r.curves.iter().all(|c| c.points.len() == 2000));
    assert_eq!(r.curves[0].points.get(0).unwrap(), [1.0, 6.225740E+02]);
    assert_eq!(r.curves[0].points.get(1999).unwrap()[0], 2000.0);
    // Complex acceleration at the CG, SORT2, real/imaginary.
    assert_eq!(r.complex_vectors.len(), 2000);
    let first = r.complex_vectors.get(0).expect("complex row 0");
    assert_eq!(
        (first.grid, first.frequency_hz, first.printed_as),
        (1, Some(1.0), "REAL/IMAGINARY")
    );
    assert_eq!(first.re[2], 1.004465E+00);
    assert_eq!(first.im[2], -2.990732E-05);
    assert_eq!(
        r.messages.iter().filter(|m| m.number == Some(3022)).count(),
        16
    );
    // The text is the line after NASTRAN-95's `+` overprint (a manual reference).
    let data_block = r.messages.iter().find(|m| m.number == Some(3022));
    assert_eq!(
        data_block.map(|m| m.text.as_str()),
        Some(
            "DATA BLOCK OPPC2    MAY BE REQUIRED AS INPUT AND IS NOT OUTPUT BY A PREVIOUS MODULE IN THE CURRENT DMAP ROUTE."
        )
    );
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn nastran95_bare_xypunch_named_from_the_f06() {
    let Some(dir) = corpus("nastran95_bare_xypunch_named_from_the_f06") else {
        return;
    };
    let pch = dir.join("nastran95/vane1958_random.pch");
    let bare = parse(&dir, "nastran95/vane1958_random.pch");
    assert_eq!(
        (bare.solver, bare.kind),
        (Solver::Nastran95, FileKind::Punch)
    );
    assert_eq!(bare.curves.len(), 3);
    assert!(
        bare.curves
            .iter()
            .all(|c| c.kind == "XY" && c.points.len() == 2000)
    );
    assert!(bare.warnings.iter().any(|w| w.contains("--curves-from")));
    let options = ParseOptions {
        curves_from: Some(dir.join("nastran95/vane1958_random.out")),
    };
    let named = match parse_file(&pch, &options) {
        Ok(r) => r,
        Err(e) => panic!("{e}"),
    };
    let f06 = parse(&dir, "nastran95/vane1958_random.out");
    let names: Vec<_> = named
        .curves
        .iter()
        .map(|c| (c.quantity.as_str(), c.grid, c.component, c.rms))
        .collect();
    assert_eq!(
        names,
        [
            ("DISPLACEMENT", 1, 3, Some(19.19461)),
            ("VELOCITY", 1, 3, Some(231.5962)),
            ("ACCELERATION", 1, 3, Some(15229.70)),
        ]
    );
    // Punched and printed pairs are the same numbers.
    for (punched, printed) in named.curves.iter().zip(&f06.curves) {
        assert_eq!(punched.points, printed.points);
    }
    assert_eq!(
        named.curves[2].points.get(1999).unwrap(),
        [2.000000E+03, 5.438780E-01]
    );
    assert!(named.warnings.is_empty(), "{:?}", named.warnings);
}

/// NASTRAN-95's substructuring demonstration: two POTENTIALLY FATAL messages from the DMAP
/// compiler, a run to END OF JOB, and mode 1 printed once per component.
#[test]
fn nastran95_demo_potentially_fatal_substructure_modes() {
    let Some(r) = corpus_file(
        "nastran95_demo_potentially_fatal_substructure_modes",
        "nastran95-demos/d02027a.out",
    ) else {
        return;
    };
    assert_eq!(r.stopped, None);
    let potentially: Vec<_> = potentially_fatal(&r)
        .map(|m| (m.number, m.text.as_str()))
        .collect();
    assert_eq!(
        potentially,
        [
            (
                Some(22),
                "POSSIBLE ERROR IN DMAP INSTRUCTION TA1        INSTRUCTION NO.  22"
            ),
            (
                Some(22),
                "POSSIBLE ERROR IN DMAP INSTRUCTION GP4        INSTRUCTION NO.  45"
            ),
        ]
    );
    assert_eq!(r.eigenvalues.len(), 1);
    assert_close(r.eigenvalues[0].frequency_hz, 2.883316E+02);
    assert_close(r.eigenvalues[0].generalized_mass, 1.257053E-02);
    let parts: Vec<_> = r
        .eigenvectors
        .iter()
        .map(|v| (v.mode, v.part.as_deref().unwrap_or(""), v.points.len()))
        .collect();
    assert_eq!(parts.len(), 17);
    assert_eq!(parts[0], (1, "DHUB", 32));
    assert_eq!(parts[1], (1, "DVANE1", 8));
    assert_eq!(parts[16], (1, "DRVANE2", 8));
    for v in &r.eigenvectors {
        let mut grids: Vec<u32> = v.points.iter().map(|p| p.grid).collect();
        grids.sort_unstable();
        grids.dedup();
        assert_eq!(grids.len(), v.points.len(), "{:?}: a grid twice", v.part);
    }
    // DHUB prints grid 5's T2 and T1 on two rows.
    assert_values(
        point(&r, 0, 5),
        [-1.466363E-01, 7.825273E-06, 0.0, 0.0, 0.0, 0.0],
    );
    assert_values(
        point(&r, 0, 108),
        [-1.452955E-02, 1.558556E-01, 0.0, 0.0, 0.0, 0.0],
    );
    assert_values(
        point(&r, 2, 2),
        [1.000000E+00, 1.441494E-01, 0.0, 0.0, 0.0, 0.0],
    );
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

/// A differential-stiffness test problem: 29 POTENTIALLY FATAL messages 45, then 30 modes with
/// their eigenvectors, to END OF JOB.
#[test]
fn nastran95_demo_potentially_fatal_thirty_modes() {
    let Some(r) = corpus_file(
        "nastran95_demo_potentially_fatal_thirty_modes",
        "nastran95-demos/t13022a.out",
    ) else {
        return;
    };
    assert_eq!(r.stopped, None);
    let potentially: Vec<_> = potentially_fatal(&r).collect();
    assert_eq!(potentially.len(), 29);
    assert!(potentially.iter().all(|m| m.number == Some(45)));
    assert_eq!(r.eigenvalues.len(), 30);
    assert_close(r.eigenvalues[0].eigenvalue, -5.200633E-04);
    assert_close(r.eigenvalues[11].generalized_mass, 2.079408E+00);
    assert_close(r.eigenvalues[29].frequency_hz, 5.971198E+02);
    assert_eq!(r.eigenvectors.len(), 30);
    assert_eq!(
        (r.eigenvectors[0].subcase, r.eigenvectors[0].points.len()),
        (Some(3), 18)
    );
    assert_values(
        point(&r, 0, 3),
        [-1.908410E-01, 9.816075E-01, 0.0, 0.0, 0.0, 2.000407E-01],
    );
    assert_values(
        point(&r, 29, 4),
        [-7.426060E-02, 5.191436E-01, 0.0, 0.0, 0.0, 1.000000E+00],
    );
}
