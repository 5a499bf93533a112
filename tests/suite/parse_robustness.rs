//! The parsers on hand-written layouts (page breaks inside tables, blank columns, touching
//! Fortran fields, CRLF) and on damaged input: random bytes and truncated files must give
//! results or an error, never a panic.

use crate::common;

use isoverify::nastran::results::{
    FeResults, ParseOptions, Severity, Solver, parse_file, parse_reader,
};
use std::path::{Path, PathBuf};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/parse")
        .join(name)
}

fn parse_bytes(bytes: &[u8], name: &str) -> isoverify::Result<FeResults> {
    parse_reader(bytes, Path::new(name), &ParseOptions::default())
}

fn parsed(name: &str) -> FeResults {
    match parse_file(&fixture(name), &ParseOptions::default()) {
        Ok(r) => r,
        Err(e) => panic!("{name}: {e}"),
    }
}

#[test]
fn msc_eigenvector_across_a_page_break_with_blank_and_touching_fields() {
    let r = parsed("msc_pages.f06");
    assert_eq!(r.solver, Solver::Msc);
    assert_eq!(r.version.as_deref(), Some("2005.1.0"));
    assert_eq!(r.eigenvalues.len(), 2);
    assert_eq!(r.eigenvectors.len(), 2);
    let mode1 = &r.eigenvectors[0];
    assert_eq!(
        (mode1.mode, mode1.subcase, mode1.frequency_hz),
        (1, Some(1), Some(14.99768))
    );
    let values: Vec<[f64; 6]> = mode1.points.iter().map(|p| p.values).collect();
    assert_eq!(
        values,
        [
            [7.423923E-01, 0.0, 0.0, 0.0, 0.0, 0.0],
            // `-1.000000E+00-2.500000E-01` touch; `3.0-3` and `1.0D-2` are Fortran exponents.
            [-1.0, -0.25, 3.0e-3, 1.0e-2, 0.0, 0.0],
            // T2 and R1 left blank.
            [1.0, 0.0, 3.0, 0.0, 5.0, 6.0],
            // The scalar point on the next page, under the repeated heading.
            [0.4, 0.0, 0.0, 0.0, 0.0, 0.0],
            // Consecutive scalar points 2001, 2002, 2003 printed on one row.
            [1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [3.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        ]
    );
    let grids: Vec<u32> = mode1.points.iter().map(|p| p.grid).collect();
    assert_eq!(grids, [1, 2, 3, 1001, 2001, 2002, 2003]);
    assert_eq!(mode1.points.get(3).unwrap().point_type, Some('S'));
    assert_eq!(
        r.eigenvectors[1].points.get(0).unwrap().values[4],
        -1.880161E-03
    );
    assert_eq!(r.messages.len(), 1);
    assert_eq!(
        r.messages[0].text,
        "BLANK ENTRIES ENCOUNTERED WILL BE IGNORED."
    );
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn msc_sort1_complex_tables_one_frequency_each() {
    let r = parsed("msc_sort1_complex.f06");
    let rows: Vec<_> = r
        .complex_vectors
        .iter()
        .map(|v| (v.quantity, v.subcase, v.frequency_hz, v.grid, v.printed_as))
        .collect();
    assert_eq!(
        rows,
        [
            ("ACCELERATION", Some(2), Some(20.0), 1, "MAGNITUDE/PHASE"),
            ("ACCELERATION", Some(2), Some(20.0), 11, "MAGNITUDE/PHASE"),
            ("ACCELERATION", Some(2), Some(30.0), 1, "REAL/IMAGINARY"),
        ]
    );
    // 2 at 180° and 1 at 90°, as real and imaginary parts.
    let rows: Vec<_> = r.complex_vectors.iter().collect();
    let [at_cg, at_11, at_30hz] = &rows[..] else {
        panic!("three rows expected")
    };
    assert!((at_cg.re[2] + 2.0).abs() < 1e-15 && at_cg.im[2].abs() < 1e-15);
    assert!(at_11.re[0].abs() < 1e-15 && (at_11.im[0] - 1.0).abs() < 1e-15);
    assert_eq!((at_30hz.re[2], at_30hz.im[2]), (1.5, -0.25));
    // Grid 11 at 30 Hz lost its second line: dropped, and said so.
    assert!(
        r.warnings.iter().any(|w| w.contains("1 complex row(s)")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn crlf_line_ends_read_the_same() {
    let Ok(text) = std::fs::read_to_string(fixture("msc_pages.f06")) else {
        panic!("fixture missing")
    };
    let crlf = text.replace('\n', "\r\n");
    let (Ok(lf), Ok(crlf)) = (
        parse_bytes(text.as_bytes(), "a.f06"),
        parse_bytes(crlf.as_bytes(), "a.f06"),
    ) else {
        panic!("did not parse")
    };
    assert_eq!(lf, crlf);
}

#[test]
fn punch_real_eigenvectors_with_continuations() {
    let r = parsed("eigenvectors.pch");
    assert_eq!(r.eigenvectors.len(), 2);
    let mode1 = &r.eigenvectors[0];
    assert_eq!(mode1.eigenvalue, Some(8.879894E+03));
    let f = (8.879894E+03_f64).sqrt() / std::f64::consts::TAU;
    assert_eq!(mode1.frequency_hz, Some(f));
    assert_eq!(
        mode1.points.get(0).unwrap().values,
        [7.423923E-01, 0.0, 0.0, 0.0, 0.0, 1.0e-3]
    );
    assert_eq!(
        mode1.points.get(1).unwrap().values,
        [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
    );
    assert_eq!(
        r.eigenvectors[1].points.get(0).unwrap().values[4],
        -1.880161E-03
    );
}

#[test]
fn fatal_message_is_reported_with_its_number_and_text() {
    let r = parsed("n95_fatal.out");
    assert!(r.has_fatal());
    let Some(m) = r.first_fatal() else {
        panic!("no fatal")
    };
    assert_eq!(
        (m.severity, m.number, m.origin.as_deref()),
        (Severity::Fatal, Some(3019), Some("USER"))
    );
    assert_eq!(m.text, "MAXIMUM LINES EXCEEDED (MAXLINES = 20000)");
    assert_eq!(r.run_date.as_deref(), Some("DEC 13, 26"));
}

/// Parses `text` as an f06.
fn parsed_text(text: &str) -> FeResults {
    match parse_reader(
        text.as_bytes(),
        Path::new("edited.out"),
        &ParseOptions::default(),
    ) {
        Ok(r) => r,
        Err(e) => panic!("{e}"),
    }
}

/// NASTRAN-95's DMAP compiler prints POTENTIALLY FATAL and the run goes on to END OF JOB: a
/// warning, not a stop. Without END OF JOB, or with a JOB TERMINATED line, the run stopped.
#[test]
fn potentially_fatal_stops_nothing_when_the_run_reaches_end_of_job() {
    let r = parsed("n95_potentially_fatal.out");
    assert_eq!(r.stopped, None);
    assert!(!r.has_fatal());
    assert_eq!(
        (r.messages[0].severity, r.messages[0].number),
        (Severity::PotentiallyFatal, Some(22))
    );
    assert_eq!(
        r.messages[0].text,
        "POSSIBLE ERROR IN DMAP INSTRUCTION TA1        INSTRUCTION NO.  22"
    );
    assert_eq!(r.eigenvalues.len(), 2);

    let Ok(text) = std::fs::read_to_string(fixture("n95_potentially_fatal.out")) else {
        panic!("fixture missing")
    };
    let cut = text.replace("* * * END OF JOB * * *", "");
    assert_eq!(
        parsed_text(&cut).stopped.as_deref(),
        Some(
            "USER POTENTIALLY FATAL MESSAGE 22: POSSIBLE ERROR IN DMAP INSTRUCTION TA1        \
             INSTRUCTION NO.  22, and no END OF JOB"
        )
    );
    let terminated = text.replace(
        "0          **NO ERRORS FOUND",
        " *** JOB TERMINATED DUE TO PREVIOUS ERRORS\n0          **NO ERRORS FOUND",
    );
    assert_eq!(
        parsed_text(&terminated).stopped.as_deref(),
        Some("*** JOB TERMINATED DUE TO PREVIOUS ERRORS")
    );
    assert_eq!(
        parsed("n95_fatal.out").stopped.as_deref(),
        Some("USER FATAL MESSAGE 3019: MAXIMUM LINES EXCEEDED (MAXLINES = 20000)")
    );
}

/// A mode printed once per part (the page heading's COMPONENT), or printed twice, gives one
/// vector per print, each with every grid once.
#[test]
fn a_mode_printed_per_part_or_twice_is_kept_apart() {
    let r = parsed("n95_potentially_fatal.out");
    let shape = |v: &isoverify::nastran::results::Eigenvector| {
        let parts: Vec<(u32, [f64; 6])> = v.points.iter().map(|p| (p.grid, p.values)).collect();
        (v.mode, v.part.clone(), parts)
    };
    let vectors: Vec<_> = r.eigenvectors.iter().map(shape).collect();
    let z = 0.0;
    assert_eq!(
        vectors,
        [
            (
                1,
                Some("PARTA".to_string()),
                vec![
                    (1, [1.0, z, z, z, z, z]),
                    // Grid 2's T2 and T1 on two rows: one point.
                    (2, [0.25, 0.5, z, z, z, z]),
                    (3, [0.75, z, z, z, z, z]),
                ]
            ),
            (
                1,
                Some("PARTB".to_string()),
                vec![(1, [-1.0, z, z, z, z, z]), (2, [-0.25, -0.5, z, z, z, z])]
            ),
            (
                2,
                None,
                vec![(1, [0.2, z, z, z, z, z]), (2, [z, -0.4, z, z, z, z])]
            ),
            (
                2,
                None,
                vec![(1, [0.2, z, z, z, z, z]), (2, [z, -0.4, z, z, z, z])]
            ),
        ]
    );
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);

    // Two rows of one grid that both print T2: the first stands, and the parser says so.
    let Ok(text) = std::fs::read_to_string(fixture("n95_potentially_fatal.out")) else {
        panic!("fixture missing")
    };
    let clash = text.replace(
        "2      G     2.500000E-01   0.0 ",
        "2      G     2.500000E-01   9.000000E-01",
    );
    let r = parsed_text(&clash);
    assert_eq!(
        r.eigenvectors[0].points.get(1).unwrap().values[..2],
        [0.0, 0.5]
    );
    assert_eq!(r.eigenvectors[0].points.len(), 3);
    assert_eq!(
        r.warnings,
        [
            "1 eigenvector row(s) of a grid already printed in the same vector, with different \
          values, were dropped (the first row stands)"
        ]
    );
}

#[test]
fn truncated_f06_gives_partial_results_and_a_warning() {
    let Ok(text) = std::fs::read_to_string(fixture("msc_pages.f06")) else {
        panic!("fixture missing")
    };
    let cut = text.find("          1001      S").unwrap_or(text.len());
    let Ok(r) = parse_bytes(&text.as_bytes()[..cut], "cut.f06") else {
        panic!("did not parse")
    };
    assert_eq!(r.eigenvalues.len(), 2);
    assert_eq!(r.eigenvectors[0].points.len(), 3);
    assert!(
        r.warnings.iter().any(|w| w.contains("truncated")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn an_unfinished_mystran_weight_table_ends_at_its_link() {
    // (No `\` line continuation: it would eat the carriage-control column.)
    let text = "
 MYSTRAN Version 18.0.0   APR 20 2026 MYSTRAN developed by Dr Bill Case
       O U T P U T   F R O M   T H E   G R I D   P O I N T   W E I G H T   G E N E R A T O R
                                                      Total mass =  1.814400E+00
                                       C.G. location :  6.350000E+02  4.064000E+02  2.540000E+02
 >> LINK  0 END
 *WARNING    : NO MASS IN ROTATIONAL DOF
                                            R E A L   E I G E N V A L U E S
        1       1        8.879894E+03        9.423319E+01        1.499768E+01        1.000000E+00        8.879894E+03
 >> MYSTRAN END    : 12/13/2026 at 18:17:34.847
";
    let Ok(r) = parse_bytes(text.as_bytes(), "run.F06") else {
        panic!("did not parse")
    };
    assert_eq!(
        r.grid_point_weight.map(|w| (w.mass, w.cg)),
        Some((1.8144, [635.0, 406.4, 254.0]))
    );
    assert_eq!(r.messages.len(), 1);
    assert_eq!(r.messages[0].text, "NO MASS IN ROTATIONAL DOF");
    assert_eq!(r.eigenvalues.len(), 1);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn not_an_f06_is_an_error() {
    assert!(parse_bytes(b"hello world\nthis is not solver output\n", "notes.txt").is_err());
    assert!(parse_bytes(b"", "empty.f06").is_err());
    assert!(parse_file(Path::new("/nonexistent/run.f06"), &ParseOptions::default()).is_err());
}

/// xorshift64: reproducible noise without a crate.
struct Noise(u64);

impl Noise {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Pieces that drive the readers into their tables, mixed with noise.
const PIECES: [&str; 22] = [
    "\n",
    "\r\n",
    "1 PAGE 3\n",
    "      POINT ID.   TYPE          T1             T2             T3             R1             R2             R3\n",
    "             2      G      1.5E-18  -3.3-03   1.8D+02",
    "R E A L   E I G E N V A L U E S\n",
    "        1         1        8.2E+06        2.8E+03        4.5E+02        8.8E-03        7.2E+04\n",
    "R E A L   E I G E N V E C T O R   N O .   ",
    "C O M P L E X   D I S P L A C E M E N T   V E C T O R\n",
    "(MAGNITUDE/PHASE)\n",
    "POINT-ID =  ",
    "0  1.0E+01  G  1.0 2.0\n   22.9 0.0\n",
    "X Y - O U T P U T   S U M M A R Y\n ROOT MEAN SQUARE VALUE = 1.9E+01\n",
    " DISPLACEMENT CURVE 1( 3)\n DISPLACEMENT CURVE ID = 1 COMPONENT = 3\n",
    "      1    1.0E+00    6.2E+02\n",
    "O U T P U T   F R O M   G R I D   P O I N T   W E I G H T   G E N E R A T O R\n M O\n",
    "*  2.6E-02  0.0  *\n",
    " *** USER FATAL MESSAGE ",
    "$EIGENVECTOR\n$REAL-IMAGINARY OUTPUT\n$EIGENVALUE = ( 0.0, 2.4E+02) MODE = 2\n",
    "-CONT-   1.0  2.0  3.0\n",
    "\u{fffd}é\u{0}\t",
    "99999999999999999999999 -.E+ 1.0E+99999 ((( ",
];

fn noise_file(noise: &mut Noise) -> Vec<u8> {
    let mut bytes = Vec::new();
    for _ in 0..noise.below(200) {
        if noise.below(3) == 0 {
            for _ in 0..noise.below(40) {
                bytes.push(noise.next() as u8);
            }
        } else {
            bytes.extend_from_slice(PIECES[noise.below(PIECES.len())].as_bytes());
        }
    }
    bytes
}

#[test]
fn random_bytes_never_panic() {
    let mut noise = Noise(0x9E37_79B9_7F4A_7C15);
    for i in 0..3000 {
        let bytes = noise_file(&mut noise);
        let name = if i % 3 == 0 { "x.pch" } else { "x.f06" };
        // Any outcome but a panic is fine; the results must still serialize.
        if let Ok(r) = parse_bytes(&bytes, name) {
            let _ = serde_json::to_string(&r);
        }
    }
}

#[test]
fn truncations_of_real_files_never_panic() {
    let mut files = vec![
        fixture("msc_pages.f06"),
        fixture("eigenvectors.pch"),
        fixture("n95_fatal.out"),
    ];
    if let Some(dir) = common::skip::env_path(
        "ISOVERIFY_FE_CORPUS",
        "truncations of corpus files",
        "point it at the shared fe-corpus folder, as `.ci/run` does",
    ) {
        for rel in [
            "msc/beam_modes.f06",
            "msc/actuator_tf_modeling.f06",
            "msc/fsi.pch",
            "mystran/vane1958_sol103.F06",
            "nastran95/d03011a.out",
            "nastran95/d11011a.out",
        ] {
            files.push(dir.join(rel));
        }
    }
    let mut noise = Noise(42);
    for path in files {
        let Ok(bytes) = std::fs::read(&path) else {
            panic!("{} unreadable", path.display())
        };
        let name = path.to_string_lossy().into_owned();
        for _ in 0..60 {
            let cut = noise.below(bytes.len() + 1);
            let _ = parse_bytes(&bytes[..cut], &name);
            // A damaged middle: one byte flipped.
            let mut damaged = bytes.clone();
            if let Some(b) = damaged.get_mut(noise.below(bytes.len().max(1))) {
                *b ^= noise.next() as u8;
            }
            let _ = parse_bytes(&damaged, &name);
        }
    }
}

/// Whether `cut` falls between two tables of a 32-bit little-endian OP2: after a table's closing
/// `[0]` marker, where the next table's name record (announced by a `[2]` marker) starts. A file
/// that ends there is whole as far as its framing tells.
fn between_tables(bytes: &[u8], cut: usize) -> bool {
    let marker =
        |value: i32| [4i32.to_le_bytes(), value.to_le_bytes(), 4i32.to_le_bytes()].concat();
    cut >= 12 && bytes[cut - 12..cut] == marker(0)[..] && bytes[cut..].starts_with(&marker(2))
}

/// OP2: truncations and byte flips of every sample file, and record-shaped noise, give results
/// (with a warning) or an error, never a panic or an allocation a damaged length asks for.
#[test]
fn damaged_op2_files_never_panic() {
    let Some(dir) = common::skip::env_path(
        "ISOVERIFY_FE_CORPUS",
        "OP2 truncations",
        "point it at the shared fe-corpus folder, as `.ci/run` does",
    ) else {
        return;
    };
    let mut noise = Noise(7);
    for name in [
        "beam_modes_m1.op2",
        "beam_modes_m2.op2",
        "cbush.op2",
        "good_sine.op2",
        "ofprand1.op2",
        "random_test_nx.op2",
        "rms_tri_oesrmx1.op2",
        "units_mass_spring_damper.op2",
    ] {
        let path = dir.join("op2").join(name);
        let Ok(bytes) = std::fs::read(&path) else {
            panic!("{} unreadable", path.display())
        };
        for _ in 0..40 {
            let cut = noise.below(bytes.len() + 1);
            if let Ok(r) = parse_bytes(&bytes[..cut], name) {
                assert!(
                    cut == bytes.len()
                        || !r.warnings.is_empty()
                        || cut < 16
                        || between_tables(&bytes, cut),
                    "{name} cut at {cut}"
                );
            }
            let mut damaged = bytes.clone();
            for _ in 0..1 + noise.below(4) {
                let at = noise.below(bytes.len());
                damaged[at] ^= (noise.next() as u8) | 1;
            }
            if let Ok(r) = parse_bytes(&damaged, name) {
                let _ = serde_json::to_string(&r);
            }
        }
    }
    // Noise made of plausible records: markers, lengths, table names, floats.
    for _ in 0..2000 {
        let mut bytes = vec![4, 0, 0, 0, 3, 0, 0, 0, 4, 0, 0, 0];
        for _ in 0..noise.below(300) {
            let word: i32 = match noise.below(6) {
                0 => 4,
                1 => -(noise.below(8) as i32),
                2 => noise.below(200) as i32,
                3 => i32::from_le_bytes(*b"OUGV"),
                4 => 146 * 4,
                _ => noise.next() as i32,
            };
            bytes.extend_from_slice(&word.to_le_bytes());
        }
        if let Ok(r) = parse_bytes(&bytes, "noise.op2") {
            let _ = serde_json::to_string(&r);
        }
    }
}

/// The grid-row grammar refuses a malformed row, naming its line and column and what it
/// expected there, and reads on: the rows before and after it are kept.
#[test]
fn a_malformed_row_is_refused_with_its_line_and_column() {
    let f06 = [
        "1    GRAMMAR TEST                                                          DECEMBER  29, 2015  MSC.NASTRAN  6/17/05   PAGE     1",
        "0                                                                                                            SUBCASE 1",
        "      EIGENVALUE =  3.947842E+03",
        "          CYCLES =  1.000000E+01         R E A L   E I G E N V E C T O R   N O .          1",
        " ",
        "      POINT ID.   TYPE          T1             T2             T3             R1             R2             R3",
        "             1      G      1.000000E+00   0.0            0.0            0.0            0.0            0.0",
        "             2      G      2.000000E+00   0.0            0.0            0.0            0.0            0.0",
        // Line 9: T3 (from column 58) is not a number.
        "             3      G      3.000000E+00   0.0            X.000000E+00   0.0            0.0            0.0",
        "             4      G      4.000000E+00   0.0            0.0            0.0            0.0            0.0",
        "1                                        * * * END OF JOB * * *",
    ]
    .join("\n");
    let r = match parse_bytes(f06.as_bytes(), "grammar.f06") {
        Ok(r) => r,
        Err(e) => panic!("{e}"),
    };
    let grids: Vec<(u32, f64)> = r.eigenvectors[0]
        .points
        .iter()
        .map(|p| (p.grid, p.values[0]))
        .collect();
    assert_eq!(grids, [(1, 1.0), (2, 2.0), (4, 4.0)]);
    assert!(
        r.warnings
            .iter()
            .any(|w| w.contains("1 grid row(s)")
                && w.contains("line 9, column 58: expected a number")),
        "{:?}",
        r.warnings
    );
    // Blank lines before the first text count, as an editor numbers the file.
    let r = parse_bytes(format!("\n  \n{f06}").as_bytes(), "grammar.f06").unwrap();
    assert!(
        r.warnings
            .iter()
            .any(|w| w.contains("line 11, column 58: expected a number")),
        "{:?}",
        r.warnings
    );
    // Nothing readable at all is an error, not empty results.
    assert!(parse_bytes(b"not a solver's output\nat all\n", "text.f06").is_err());
}

/// The punch record grammar refuses a malformed point record and a malformed `-CONT-` record,
/// naming each one's line and column and what it expected there, and reads on.
#[test]
fn a_malformed_punch_record_is_refused_with_its_line_and_column() {
    let pch = [
        "$TITLE   = GRAMMAR TEST                                                        1",
        "$EIGENVECTOR                                                                   2",
        "$REAL OUTPUT                                                                   3",
        "$SUBCASE ID =           1                                                      4",
        "$EIGENVALUE =  3.947842E+03  MODE =     1                                      5",
        "         1       G      1.000000E+00      0.000000E+00      0.000000E+00       6",
        "-CONT-                  0.000000E+00      0.000000E+00      0.000000E+00       7",
        // Line 8: T2 (from column 43) is not a number.
        "         2       G      2.000000E+00      X.000000E+00      0.000000E+00       8",
        "-CONT-                  0.000000E+00      0.000000E+00      0.000000E+00       9",
        "         3       G      3.000000E+00      0.000000E+00      0.000000E+00      10",
        "-CONT-                  0.000000E+00      0.000000E+00      0.000000E+00      11",
        "         4       G      4.000000E+00      0.000000E+00      0.000000E+00      12",
        // Line 13: R3 stops at its letter O (column 67).
        "-CONT-                  0.000000E+00      0.000000E+00      0.0000O0E+00      13",
    ]
    .join("\n");
    let r = match parse_bytes(pch.as_bytes(), "grammar.pch") {
        Ok(r) => r,
        Err(e) => panic!("{e}"),
    };
    let grids: Vec<(u32, f64)> = r.eigenvectors[0]
        .points
        .iter()
        .map(|p| (p.grid, p.values[0]))
        .collect();
    assert_eq!(grids, [(1, 1.0), (3, 3.0), (4, 4.0)]);
    assert!(
        r.warnings.iter().any(|w| w.contains("2 punch record(s)")
            && w.contains("line 8, column 43: expected a number")
            && w.contains("line 13, column 67: expected a number")),
        "{:?}",
        r.warnings
    );
}
