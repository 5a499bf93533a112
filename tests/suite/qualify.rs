//! `isoverify qualify`: with both solvers and the FE corpus every requirement passes; without
//! them the solver and corpus requirements are not-run, listed first, and `--require-all` makes
//! that exit 1. The JSON carries the traceability matrix and the configuration index, the JUnit
//! file validates.

use crate::common;
use common::*;
use serde_json::Value;

fn json(dir: &std::path::Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("qualification.json")).unwrap()).unwrap()
}

#[test]
fn every_requirement_passes_with_both_solvers_and_the_corpus() {
    let test = "every_requirement_passes_with_both_solvers_and_the_corpus";
    let (Some(_), Some(_), Some(corpus)) = (
        skip::env_path("ISOVERIFY_MYSTRAN", test, ".ci/run installs MYSTRAN"),
        skip::env_path("ISOVERIFY_NASTRAN95", test, ".ci/run installs NASTRAN-95"),
        skip::env_path("ISOVERIFY_FE_CORPUS", test, ".ci/run sets it"),
    ) else {
        return;
    };
    let dir = temp_dir("qualify-all");
    let out = isoverify(&[
        "qualify",
        "-o",
        dir.to_str().unwrap(),
        "--solver",
        "mystran",
        "--solver",
        "nastran95",
        "--corpus",
        corpus.to_str().unwrap(),
        "--require-all",
    ]);
    assert_exit(&out, 0);
    let q = json(&dir);
    assert_eq!(q["status"], "pass");
    let requirements = q["requirements"].as_array().unwrap();
    let ids: Vec<&str> = requirements
        .iter()
        .map(|r| r["id"].as_str().unwrap())
        .collect();
    assert_eq!(
        ids,
        [
            "TOR-1", "TOR-2", "TOR-3", "TOR-4", "TOR-5", "TOR-6", "TOR-7", "TOR-8"
        ]
    );
    for r in requirements {
        assert!(!r["text"].as_str().unwrap().is_empty());
        assert_eq!(r["status"], "pass", "{r}");
        for case in r["cases"].as_array().unwrap() {
            assert!(case["name"].is_string());
            assert_eq!(case["status"], "pass", "{case}");
        }
    }
    // Both round trips ran, each solver named with its executable's sha256.
    let solvers = q["configuration"]["solvers"].as_array().unwrap();
    assert_eq!(solvers.len(), 2);
    for s in solvers {
        let path = s["path"].as_str().unwrap();
        let sha = isoverify::model::sha256_hex(&std::fs::read(path).unwrap());
        assert_eq!(s["sha256"], sha.as_str(), "{s}");
    }
    // The configuration index names the executable that ran, by its sha256.
    let exe = env!("CARGO_BIN_EXE_isoverify");
    let sha = isoverify::model::sha256_hex(&std::fs::read(exe).unwrap());
    assert_eq!(q["configuration"]["binary_sha256"], sha.as_str());
    assert_eq!(q["configuration"]["build_profile"], "release");
    for f in ["qualification.md", "qualification.html", "junit.xml"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    let junit = std::fs::read_to_string(dir.join("junit.xml")).unwrap();
    assert_eq!(junit.matches("<testsuite ").count(), 8);
    assert!(junit.contains(" failures=\"0\" errors=\"0\" skipped=\"0\""));
    crate::junit::validates(&dir.join("junit.xml"), test);
    // The cases' inputs are in the evidence: the paper's model as committed.
    assert_eq!(
        std::fs::read(dir.join("cases/vane1958/model.toml")).unwrap(),
        std::fs::read(fixture("vane1958/model.toml")).unwrap()
    );
}

#[test]
fn without_solvers_or_corpus_those_requirements_are_not_run_and_listed_first() {
    let dir = temp_dir("qualify-bare");
    let run = |extra: &[&str]| {
        let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_isoverify"));
        command
            .args(["qualify", "-o", dir.to_str().unwrap()])
            .args(extra)
            .env_remove("ISOVERIFY_FE_CORPUS");
        command.output().unwrap()
    };
    let out = run(&[]);
    assert_exit(&out, 0);
    let q = json(&dir);
    assert_eq!(q["status"], "not-run");
    let listed: Vec<(&str, &str)> = q["requirements"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| (r["id"].as_str().unwrap(), r["status"].as_str().unwrap()))
        .collect();
    assert_eq!(&listed[..2], [("TOR-7", "not-run"), ("TOR-8", "not-run")]);
    assert!(listed[2..].iter().all(|(_, s)| *s == "pass"), "{listed:?}");
    let md = stdout(&out);
    assert!(
        md.contains("Status: **NOT-RUN** (8 requirements: 6 pass, 0 fail, 2 not run)"),
        "{md}"
    );
    let junit = std::fs::read_to_string(dir.join("junit.xml")).unwrap();
    assert_eq!(junit.matches("<skipped message=").count(), 2);
    crate::junit::validates(
        &dir.join("junit.xml"),
        "without_solvers_or_corpus_those_requirements_are_not_run_and_listed_first",
    );

    assert_exit(&run(&["--require-all"]), 1);
    let out = run(&["--solver", "abaqus"]);
    assert_exit(&out, 2);
    assert!(
        stderr(&out).contains("unknown solver \"abaqus\""),
        "{}",
        stderr(&out)
    );
}
