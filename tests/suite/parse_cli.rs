//! `isoverify parse` as a user runs it: exit codes, JSON field names, FATAL handling.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/parse")
        .join(name)
}

fn isoverify(args: &[&str]) -> Output {
    match Command::new(env!("CARGO_BIN_EXE_isoverify"))
        .args(args)
        .output()
    {
        Ok(out) => out,
        Err(e) => panic!("cannot run isoverify: {e}"),
    }
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn json_has_the_field_names_others_read() {
    let f06 = fixture("msc_pages.f06");
    let out = isoverify(&["parse", "--json", &f06.to_string_lossy()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let json: serde_json::Value = match serde_json::from_slice(&out.stdout) {
        Ok(v) => v,
        Err(e) => panic!("not JSON: {e}"),
    };
    assert_eq!(json["solver"], "MSC");
    assert_eq!(json["kind"], "f06");
    assert_eq!(json["version"], "2005.1.0");
    assert_eq!(json["run_date"], "DECEMBER 29, 2015");
    let e = &json["eigenvalues"][1];
    assert_eq!(
        (e["mode"].as_u64(), e["frequency_hz"].as_f64()),
        (Some(2), Some(22.18948))
    );
    assert_eq!(e["eigenvalue"].as_f64(), Some(1.943811E+04));
    assert_eq!(e["generalized_mass"].as_f64(), Some(1.0));
    assert_eq!(e["generalized_stiffness"].as_f64(), Some(1.943811E+04));
    let v = &json["eigenvectors"][0];
    assert_eq!(
        (v["mode"].as_u64(), v["frequency_hz"].as_f64()),
        (Some(1), Some(14.99768))
    );
    assert_eq!(v["points"][1]["grid"].as_u64(), Some(2));
    assert_eq!(v["points"][1]["values"][1].as_f64(), Some(-0.25));
    let m = &json["messages"][0];
    assert_eq!(
        (m["severity"].as_str(), m["number"].as_u64()),
        (Some("WARNING"), Some(324))
    );
    assert!(json["curves"].as_array().is_some_and(|c| c.is_empty()));
    assert!(json["complex_vectors"].is_array() && json["warnings"].is_array());
    assert!(json["grid_point_weight"].is_null());
}

#[test]
fn summary_names_solver_and_frequencies() {
    let out = isoverify(&["parse", &fixture("msc_pages.f06").to_string_lossy()]);
    assert_eq!(out.status.code(), Some(0));
    let stdout = text(&out.stdout);
    assert!(
        stdout.starts_with("MSC 2005.1.0 (f06), run DECEMBER 29, 2015"),
        "{stdout}"
    );
    assert!(stdout.contains("22.1894800"), "{stdout}");
}

#[test]
fn fatal_message_exits_2_and_names_it_unless_allowed() {
    let f06 = fixture("n95_fatal.out");
    let out = isoverify(&["parse", &f06.to_string_lossy()]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("USER FATAL MESSAGE 3019: MAXIMUM LINES EXCEEDED"),
        "{stderr}"
    );
    assert!(out.stdout.is_empty());
    let out = isoverify(&["parse", "--allow-fatal", "--json", &f06.to_string_lossy()]);
    assert_eq!(out.status.code(), Some(0));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap_or_default();
    assert_eq!(json["solver"], "NASTRAN-95");
    assert_eq!(json["messages"][0]["severity"], "FATAL");
    assert_eq!(
        json["eigenvalues"][0]["frequency_hz"].as_f64(),
        Some(14.99768)
    );
}

#[test]
fn unreadable_or_foreign_file_exits_2() {
    let out = isoverify(&["parse", "/nonexistent/run.f06"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("/nonexistent/run.f06"));
    let out = isoverify(&[
        "parse",
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("Cargo.toml")
            .to_string_lossy(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("not an f06 or punch file"));
}

#[test]
fn punch_with_curves_from_needs_a_readable_f06() {
    let pch = fixture("eigenvectors.pch");
    let out = isoverify(&[
        "parse",
        &pch.to_string_lossy(),
        "--curves-from",
        "/nonexistent/run.f06",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let out = isoverify(&["parse", "--json", &pch.to_string_lossy()]);
    assert_eq!(out.status.code(), Some(0));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap_or_default();
    assert_eq!(json["kind"], "punch");
    assert_eq!(json["eigenvectors"][1]["mode"].as_u64(), Some(2));
}
