//! The UFF reader on pyuff's sample files (`ISOVERIFY_UFF_DATA`, MIT, kept outside the
//! repository), on the traps of SPEC §14 built by hand, on truncated and corrupted copies, and
//! the harness's own UFF 58 read back by pyuff. Every expected number was read off the files
//! (or computed from them with numpy, as the comment says).

use crate::common;

use common::command::run_ok;
use common::{assert_exit, isoverify, stdout, temp_dir};
use isoverify::testdata::uff::parse;
use isoverify::testdata::{MeasuredFile, Values, read_file};
use std::path::{Path, PathBuf};

fn data(test: &str) -> Option<PathBuf> {
    common::skip::env_path(
        "ISOVERIFY_UFF_DATA",
        test,
        "point it at the shared test-data/uff folder, as `.ci/run` does",
    )
}

fn read(dir: &Path, name: &str) -> MeasuredFile {
    match read_file(&dir.join(name)) {
        Ok(m) => m,
        Err(e) => panic!("{name}: {e}"),
    }
}

fn real(v: &Values) -> &[f64] {
    match v {
        Values::Real(v) => v,
        Values::Complex(_) => panic!("expected real values"),
    }
}

#[test]
fn controller_psd_complex_uneven() {
    let Some(dir) = data("controller_psd_complex_uneven") else {
        return;
    };
    let m = read(&dir, "sample_dataset58_psd.uff");
    assert!(m.warnings.is_empty(), "{:?}", m.warnings);
    let c = &m.curves[0];
    assert_eq!(
        (
            c.function().as_str(),
            c.function_type,
            c.ordinate_data_type,
            c.even
        ),
        ("psd", 9, 5, false)
    );
    // Latin-1 ² (0xB2) in the units label.
    assert_eq!(c.ordinate_unit, "g²/Hz");
    assert_eq!(c.abscissa.len(), 3201);
    assert_eq!((c.abscissa[1], c.abscissa[3200]), (1.0, 3200.0));
    let Values::Complex(v) = &c.values else {
        panic!("complex expected")
    };
    assert_eq!(v[1], [1.255863e-06, 0.0]);
    assert_eq!(v[3200], [2.634827e-10, 0.0]);
    // Grms by the trapezoid rule over the 1 Hz lines: numpy.trapz of the same column gives
    // 0.5595259200953188 g; the plain sum × 1 Hz (ends ≈ 0) gives 0.55952592021.
    let rms = c.rms.unwrap();
    assert!((rms - 0.5595259200953188).abs() < 1e-12, "{rms}");
    // The controller's largest line: 4.457989e-4 g²/Hz at 596 Hz.
    let (i, peak) = v
        .iter()
        .enumerate()
        .max_by(|a, b| a.1[0].total_cmp(&b.1[0]))
        .unwrap();
    assert_eq!((c.abscissa[i], peak[0]), (596.0, 4.457989e-4));
}

#[test]
fn ascii_and_binary_pair_agree() {
    let Some(dir) = data("ascii_and_binary_pair_agree") else {
        return;
    };
    let a = read(&dir, "Sample_UFF58_ascii.uff");
    let b = read(&dir, "Sample_UFF58b_bin.uff");
    assert!(
        a.warnings.is_empty() && b.warnings.is_empty(),
        "{:?} {:?}",
        a.warnings,
        b.warnings
    );
    let (a, b) = (&a.curves[0], &b.curves[0]);
    for c in [a, b] {
        assert_eq!(
            (c.function().as_str(), c.points, c.abscissa.len()),
            ("time", 79292, 79292)
        );
        assert_eq!(
            (c.ordinate_unit.as_str(), c.abscissa_unit.as_str()),
            ("Pa", "s")
        );
        assert_eq!(
            (c.response_direction, c.abscissa_increment),
            (1, 1.52588e-05)
        );
    }
    let (va, vb) = (real(&a.values), real(&b.values));
    // The ASCII file is the float32 binary rounded to E13.5: 6 significant digits.
    assert_eq!((va[0], va[79291]), (-1.47553e-02, -4.31469e-03));
    for (x, y) in va.iter().zip(vb) {
        assert!((x - y).abs() <= 5.0001e-6 * y.abs() + 1e-12, "{x} {y}");
    }
    assert_eq!(a.abscissa, b.abscissa);
}

#[test]
fn binary_double_little_endian() {
    let Some(dir) = data("binary_double_little_endian") else {
        return;
    };
    let m = read(&dir, "binary8byte.uff");
    assert!(m.warnings.is_empty(), "{:?}", m.warnings);
    let c = &m.curves[0];
    assert_eq!(
        (c.ordinate_data_type, c.points, c.ordinate_unit.as_str()),
        (4, 250, "g")
    );
    // "sine 5 Hz" sampled at 100 Hz: sin(2π·5·k/100).
    for (k, v) in real(&c.values).iter().enumerate() {
        let expected = (2.0 * std::f64::consts::PI * 5.0 * k as f64 * 0.01).sin();
        assert!((v - expected).abs() < 1e-5, "{k}: {v} vs {expected}");
    }
    assert!((c.abscissa[249] - 2.49).abs() < 1e-12);
}

#[test]
fn frf_with_latin1_units_and_qualifiers() {
    let Some(dir) = data("frf_with_latin1_units_and_qualifiers") else {
        return;
    };
    let m = read(&dir, "non_ascii_header.uff");
    let c = &m.curves[0];
    assert_eq!(
        (c.function().as_str(), c.ordinate_unit.as_str()),
        ("frf", "(1/N)*(m/s²)")
    );
    let Values::Complex(v) = &c.values else {
        panic!("complex expected")
    };
    assert_eq!(v.len(), 6);
    assert_eq!(v[1], [-5.99924e-02, -5.53260e-02]);
    assert_eq!(v[5], [3.75037e+00, 2.93363e+00]);
    assert!((c.abscissa[5] - 5.0 * 1.95313e-01).abs() < 1e-12);

    let q = read(&dir, "1858.uff");
    assert!(q.curves.is_empty());
    assert_eq!(q.qualifiers.len(), 2);
    // Record 2 of the first: window 4 (exponential) with damping factor 5.2706007E-02.
    assert_eq!(
        (
            q.qualifiers[0].window,
            q.qualifiers[0].exponential_window_damping
        ),
        (4, 5.2706007e-2)
    );
    assert_eq!(
        (q.qualifiers[1].octave_format, q.qualifiers[1].normalization),
        (3, 0)
    );
}

/// A hand-built 58b: big-endian float32, even, real; `count` stated bytes, `before_end` between
/// the data and the closing `-1`.
fn binary_58b(values: &[f32], count: usize, before_end: &str, crlf: bool) -> Vec<u8> {
    let nl = if crlf { "\r\n" } else { "\n" };
    let header = [
        "    -1".to_string(),
        format!("    58b     2     2          11{count:>12}     0     0           0           0"),
        "accel".into(),
        "NONE".into(),
        "NONE".into(),
        "NONE".into(),
        "NONE".into(),
        "    9         0    0         0 box                2   3 table              1   3".into(),
        format!(
            "         2{:>10}         1  1.00000E+01  1.00000E+00  0.00000E+00",
            values.len()
        ),
        "        18    0    0    0 Frequency            Hz                  ".into(),
        "        12    0    0    0 Acceleration         g\u{b2}/Hz".into(),
        "         0    0    0    0 NONE                 NONE                ".into(),
        "         0    0    0    0 NONE                 NONE                ".into(),
    ];
    let mut out = Vec::new();
    for h in &header {
        out.extend(h.as_bytes());
        out.extend(nl.as_bytes());
    }
    for v in values {
        out.extend(v.to_be_bytes());
    }
    out.extend(format!("{before_end}    -1  {nl}").as_bytes());
    out
}

#[test]
fn binary_traps() {
    let values = [0.01f32, 0.02, 0.04, 0.02];
    // The right count, CR/LF header lines, a CR/LF before the padded `-1`.
    let m = parse(&binary_58b(&values, 16, "\r\n", true), Path::new("t.uff")).unwrap();
    assert!(m.warnings.is_empty(), "{:?}", m.warnings);
    assert_eq!(real(&m.curves[0].values), values.map(f64::from));
    assert_eq!(m.curves[0].abscissa, [10.0, 11.0, 12.0, 13.0]);
    assert_eq!(m.curves[0].ordinate_unit, "g²/Hz");
    // A wrong byte count (pyuff ≤ 2.5.7 style): read N × 4 bytes anyway and say so.
    let m = parse(&binary_58b(&values, 32, "", false), Path::new("t.uff")).unwrap();
    assert_eq!(real(&m.curves[0].values), values.map(f64::from));
    assert!(
        m.warnings[0].contains("gives 32 data bytes") && m.warnings[0].contains("take 16"),
        "{:?}",
        m.warnings
    );
    // Cut inside the binary block: the whole points that are there, and a warning.
    let full = binary_58b(&values, 16, "", false);
    // The closing `    -1  \n` (9 bytes) and one byte of the last value gone.
    let cut = &full[..full.len() - 10];
    let m = parse(cut, Path::new("t.uff")).unwrap();
    assert_eq!(
        real(&m.curves[0].values),
        [0.01f32, 0.02, 0.04].map(f64::from)
    );
    assert!(
        m.warnings.iter().any(|w| w.contains("cut short")),
        "{:?}",
        m.warnings
    );
}

#[test]
fn ascii_traps() {
    // Touching fields (no space between), a padded last line, CR/LF endings, a missing `-1`.
    let text = "    -1\r\n    58\r\nx\r\nNONE\r\nNONE\r\nNONE\r\nNONE\r\n    9         0    0         0 NONE               1   3 NONE               0   0\r\n         2         3         0  0.00000E+00  0.00000E+00  0.00000E+00\r\n        18    0    0    0 NONE                 Hz\r\n        12    0    0    0 NONE                 g^2/Hz\r\n         0    0    0    0 NONE                 NONE\r\n         0    0    0    0 NONE                 NONE\r\n  1.00000E+01-2.00000E-03  2.00000E+01  4.00000E-03  3.00000E+01  1.00000E-03\r\n  0.00000E+00  0.00000E+00\r\n";
    let m = parse(text.as_bytes(), Path::new("t.uff")).unwrap();
    let c = &m.curves[0];
    assert_eq!(c.abscissa, [10.0, 20.0, 30.0]);
    assert_eq!(real(&c.values), [-2e-3, 4e-3, 1e-3]);
    assert!(
        m.warnings.iter().any(|w| w.contains("closing `-1`")),
        "{:?}",
        m.warnings
    );
    // A header that does not read is an error naming its line.
    let bad = text.replace(
        "         2         3         0",
        "         2       abc         0",
    );
    let e = parse(bad.as_bytes(), Path::new("t.uff"))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("t.uff: line 9: record 7"), "{e}");
}

#[test]
fn truncated_and_corrupted_copies_never_panic() {
    let Some(dir) = data("truncated_and_corrupted_copies_never_panic") else {
        return;
    };
    for name in [
        "sample_dataset58_psd.uff",
        "Sample_UFF58b_bin.uff",
        "binary8byte.uff",
        "non_ascii_header.uff",
        "1858.uff",
    ] {
        let bytes = std::fs::read(dir.join(name)).unwrap();
        let step = (bytes.len() / 97).max(1);
        for cut in (0..bytes.len()).step_by(step) {
            let _ = parse(&bytes[..cut], Path::new(name));
        }
        // Flip bytes at spread positions, one copy each, to any value.
        for (k, at) in (0..bytes.len()).step_by(step).enumerate() {
            let mut copy = bytes.clone();
            copy[at] = copy[at].wrapping_add(1 + (k as u8 % 250));
            if let Ok(m) = parse(&copy, Path::new(name)) {
                for c in &m.curves {
                    serde_json::to_string(&c.json()).unwrap();
                }
            }
        }
    }
}

#[test]
fn parse_cli_prints_the_named_fields() {
    let Some(dir) = data("parse_cli_prints_the_named_fields") else {
        return;
    };
    let out = isoverify(&[
        "parse",
        dir.join("sample_dataset58_psd.uff").to_str().unwrap(),
        "--json",
    ]);
    assert_exit(&out, 0);
    let j: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let c = &j["curves"][0];
    for key in [
        "function",
        "response_node",
        "response_direction",
        "reference_node",
        "reference_direction",
        "abscissa_unit",
        "ordinate_unit",
        "frequencies",
        "values",
        "rms",
    ] {
        assert!(!c[key].is_null(), "{key} missing");
    }
    assert_eq!(c["function"], "psd");
    assert_eq!(c["values"][1], serde_json::json!([1.255863e-06, 0.0]));
    let out = isoverify(&[
        "parse",
        dir.join("binary8byte.uff").to_str().unwrap(),
        "--json",
    ]);
    let j: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert!(j["curves"][0]["times"].is_array() && j["curves"][0]["frequencies"].is_null());
    // Not a UFF at all, named .uff: exit 2 with the file in the message.
    let d = temp_dir("uff-bad");
    let bad = d.join("bad.uff");
    std::fs::write(&bad, "hello\n").unwrap();
    let out = isoverify(&["parse", bad.to_str().unwrap()]);
    assert_exit(&out, 2);
    assert!(common::stderr(&out).contains("bad.uff"));
}

#[test]
fn random_uff_reads_back_in_pyuff() {
    let Some(python) = common::skip::env_path(
        "ISOVERIFY_PYTHON",
        "random_uff_reads_back_in_pyuff",
        "a Python with pyuff; `.ci/run` installs it",
    ) else {
        return;
    };
    let d = temp_dir("uff-random");
    let model = common::fixture("vane1958/model.toml");
    let out = isoverify(&[
        "random",
        model.to_str().unwrap(),
        "--uff",
        d.to_str().unwrap(),
        "--psd-csv",
        d.to_str().unwrap(),
    ]);
    assert_exit(&out, 0);
    // Our own reader and pyuff agree with the CSV on the CG z acceleration (record 15).
    let ours = read_file(&d.join("flat-z.uff")).unwrap();
    let c = &ours.curves[14];
    assert_eq!(
        (c.name.as_str(), c.response_node, c.response_direction),
        ("cg/acceleration/T3", 1, 3)
    );
    let script = "import sys, csv, pyuff\nss = pyuff.UFF(sys.argv[1]).read_sets()\nrows = list(csv.reader(open(sys.argv[2])))\ncol = rows[0].index('cg/acceleration/T3 [(mm/s^2)^2/Hz]')\ns = ss[col - 1]\nassert s['func_type'] == 9 and s['rsp_node'] == 1 and s['rsp_dir'] == 3, s\nassert s['ordinate_axis_units_lab'].strip() == '(mm/s^2)^2/Hz'\nworst = max(abs(float(r[col]) - v) / float(r[col]) for r, v in zip(rows[1:], s['data']))\nassert worst < 1e-12, worst\nassert abs(s['x'][0] - 10.0) < 1e-12 and abs(s['x'][-1] - 2000.0) < 1e-9\nprint(len(ss))\n";
    let run = run_ok(std::process::Command::new(python).args([
        "-c",
        script,
        d.join("flat-z.uff").to_str().unwrap(),
        d.join("flat-z.csv").to_str().unwrap(),
    ]));
    assert_eq!(
        String::from_utf8_lossy(&run.stdout).trim(),
        ours.curves.len().to_string()
    );
}
