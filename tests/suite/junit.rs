//! `--junit FILE` on check, compare and correlate (verify's is in `verify.rs`, beside its solver
//! run): the file validates against the JUnit schema GitLab and Jenkins read
//! (`tests/suite/junit/junit.xsd`, checked with xmllint), holds one suite per FE file or
//! channel and one case per check, names value, limit and unit in each failure, is written on
//! exit 1 too, and is the same bytes run after run.

use crate::common;
use common::*;
use serde_json::Value;
use std::path::Path;
use std::process::Command;

/// Validates `xml` against the schema with xmllint; false when xmllint is missing (a recorded
/// skip).
pub fn validates(xml: &Path, test: &str) -> bool {
    let Some(xmllint) = skip::env_path(
        "ISOVERIFY_XMLLINT",
        test,
        ".ci/run installs Debian's libxml2-utils and sets it",
    ) else {
        return false;
    };
    let schema = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/suite/junit/junit.xsd");
    let out = Command::new(xmllint)
        .args(["--noout", "--schema"])
        .arg(&schema)
        .arg(xml)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{} does not validate:\n{}",
        xml.display(),
        stderr(&out)
    );
    true
}

/// `name="…"` of every `tag` element, in order.
fn names(xml: &str, tag: &str) -> Vec<String> {
    xml.split(&format!("<{tag} "))
        .skip(1)
        .map(|rest| {
            let start = rest.find("name=\"").unwrap() + 6;
            let len = rest[start..].find('"').unwrap();
            rest[start..start + len].to_string()
        })
        .collect()
}

/// The number in `attribute="N"` of the first `tag` element.
fn count(xml: &str, tag: &str, attribute: &str) -> usize {
    let rest = &xml[xml.find(&format!("<{tag} ")).unwrap()..];
    let key = format!(" {attribute}=\"");
    let start = rest.find(&key).unwrap() + key.len();
    let len = rest[start..].find('"').unwrap();
    rest[start..start + len].parse().unwrap()
}

#[test]
fn check_writes_one_suite_per_fe_file_and_the_same_bytes_twice() {
    let dir = temp_dir("junit-check");
    let junit = dir.join("junit.xml");
    let report = dir.join("report");
    let case = fixture("vane1958");
    let out = isoverify(&[
        "check",
        case.to_str().unwrap(),
        "-o",
        report.to_str().unwrap(),
        "--junit",
        junit.to_str().unwrap(),
    ]);
    assert_exit(&out, 0);
    assert!(stdout(&out).contains(&format!("wrote {}", junit.display())));
    validates(
        &junit,
        "check_writes_one_suite_per_fe_file_and_the_same_bytes_twice",
    );
    let xml = std::fs::read_to_string(&junit).unwrap();

    // Every check of the comparison is one case, grouped by the FE file it judges.
    let json: Value =
        serde_json::from_str(&std::fs::read_to_string(report.join("comparison.json")).unwrap())
            .unwrap();
    let checks = json["checks"].as_array().unwrap();
    assert_eq!(count(&xml, "testsuites", "tests"), checks.len());
    assert_eq!(count(&xml, "testsuites", "failures"), 0);
    let files: Vec<String> = json["fe_files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["path"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(names(&xml, "testsuite"), files);
    for file in &files {
        let suite = &xml[xml.find(&format!("<testsuite name=\"{file}\"")).unwrap()..];
        let suite = &suite[..suite.find("</testsuite>").unwrap()];
        let owned = checks
            .iter()
            .filter(|c| c["fe_file"] == file.as_str())
            .count();
        assert!(owned > 0, "{file}");
        assert_eq!(suite.matches("<testcase ").count(), owned, "{file}");
        assert_eq!(
            suite.matches(&format!("classname=\"{file}\"")).count(),
            owned
        );
    }
    // Each check carries its unit in the JSON: per cent for frequencies, none for a MAC.
    for c in checks {
        let unit = match c["kind"].as_str().unwrap() {
            "frequency" | "rms" | "fe-frequency-lines" => "%",
            "psd" | "psd-band" => "dB",
            _ => "",
        };
        assert_eq!(c["unit"], unit, "{c}");
    }
    // Provenance: the model's sha256 as the case's manifest records it, no wall-clock time.
    let manifest = std::fs::read_to_string(case.join("manifest.toml")).unwrap();
    let sha = manifest
        .lines()
        .find_map(|l| l.strip_prefix("model_sha256 = \""))
        .unwrap()
        .trim_end_matches('"');
    assert!(xml.contains(&format!(
        "<property name=\"model.sha256\" value=\"{sha}\"/>"
    )));
    assert!(!xml.contains("timestamp"));
    assert_eq!(
        xml.matches("time=\"0\"").count(),
        1 + files.len() + checks.len()
    );

    let again = dir.join("again.xml");
    let out = isoverify(&[
        "check",
        case.to_str().unwrap(),
        "--junit",
        again.to_str().unwrap(),
    ]);
    assert_exit(&out, 0);
    assert_eq!(std::fs::read(&again).unwrap(), xml.as_bytes());
}

/// 2 % stiffer isolators against the stored MYSTRAN modes: exit 1, and the JUnit file names
/// each failing frequency with its value, limit and unit.
#[test]
fn a_stiffer_model_fails_with_value_limit_and_unit() {
    let text = vane_text().replace("4027.92", &format!("{}", 4027.92 * 1.02));
    let model = temp_model("junit-stiffer", &text);
    let fe = fixture("vane1958/mystran/model_mystran_modes.F06");
    let dir = temp_dir("junit-stiffer-out");
    let junit = dir.join("junit.xml");
    let args = [model.to_str().unwrap(), fe.to_str().unwrap(), "--json"];
    let out = isoverify(
        &[
            &["compare"],
            &args[..],
            &["--junit", junit.to_str().unwrap()],
        ]
        .concat(),
    );
    assert_exit(&out, 1);
    validates(&junit, "a_stiffer_model_fails_with_value_limit_and_unit");
    let xml = std::fs::read_to_string(&junit).unwrap();
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    let failing: Vec<&Value> = json["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["pass"] == false)
        .collect();
    assert!(failing.len() >= 6, "six frequencies at least");
    assert_eq!(count(&xml, "testsuites", "failures"), failing.len());
    assert_eq!(xml.matches("<failure ").count(), failing.len());
    // The messages in the order of the checks: the frequencies' name the value (as the JSON
    // gives it), the limit and the unit.
    let messages: Vec<&str> = xml
        .split("<failure message=\"")
        .skip(1)
        .map(|rest| &rest[..rest.find('"').unwrap()])
        .collect();
    let expected = (1.0 / 1.02f64.sqrt() - 1.0) * 100.0;
    let mut frequencies = 0;
    for (c, message) in failing.iter().zip(&messages) {
        if c["kind"] != "frequency" {
            continue;
        }
        frequencies += 1;
        let limit = c["limit"].as_f64().unwrap();
        let value: f64 = message
            .strip_prefix("value ")
            .and_then(|m| m.strip_suffix(&format!(" % exceeds the limit {limit} % (in magnitude)")))
            .unwrap_or_else(|| panic!("{message}"))
            .parse()
            .unwrap();
        assert!(
            (value - c["value"].as_f64().unwrap()).abs() < 1e-12,
            "{message}"
        );
        // √1.02 − 1: the FE frequencies read 0.985 % low.
        assert!((value - expected).abs() < 1e-4, "{message}");
    }
    assert_eq!(frequencies, 6);
}

/// A shaker run of a box with 25 % stiffer isolators: one suite per channel, and the
/// channel's peak-frequency check is the failure.
#[test]
fn correlate_writes_one_suite_per_channel() {
    let dir = temp_dir("junit-correlate");
    let junit = dir.join("junit.xml");
    let (out, json) = correlate_json(
        &fixture("vane1958/model.toml"),
        &fixture("shaker-test/plan-stiff.toml"),
        &["--junit", junit.to_str().unwrap()],
    );
    assert_exit(&out, 1);
    validates(&junit, "correlate_writes_one_suite_per_channel");
    let xml = std::fs::read_to_string(&junit).unwrap();
    let channels: Vec<String> = json["channels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(names(&xml, "testsuite"), channels);
    assert!(
        xml.contains("<testcase classname=\"accelerometer on the box, z\" name=\"peak-frequency: ")
    );
    assert!(xml.contains("type=\"peak-frequency\""), "{xml}");
}
