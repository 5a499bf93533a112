//! `verify` end to end with the real solvers on the case with inclined mounts, an offset CG and
//! products of inertia, then `check` on the case it wrote; and the runner's refusals, with
//! stand-in executables where no real solver can fail on purpose.

mod common;
use common::*;
use std::path::PathBuf;

fn solver(variable: &str) -> Option<PathBuf> {
    match std::env::var_os(variable) {
        Some(p) if PathBuf::from(&p).exists() => Some(PathBuf::from(p)),
        _ => {
            eprintln!(
                "SKIPPED: {variable} is not set to a solver executable (.ci/run installs it)"
            );
            None
        }
    }
}

#[test]
fn verify_inclined_with_both_solvers_then_check() {
    let (Some(mystran), Some(nastran95)) =
        (solver("ISOVERIFY_MYSTRAN"), solver("ISOVERIFY_NASTRAN95"))
    else {
        return;
    };
    let case = temp_dir("verify-inclined");
    let model = fixture("inclined/model.toml");
    for (name, exe) in [("mystran", &mystran), ("nastran95", &nastran95)] {
        let out = isoverify(&[
            "verify",
            model.to_str().unwrap(),
            "--solver",
            name,
            "--exe",
            exe.to_str().unwrap(),
            "-o",
            case.to_str().unwrap(),
        ]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{name}: {}\n{}",
            stdout(&out),
            stderr(&out)
        );
        let text = stdout(&out);
        assert!(text.contains("verdict: PASS"), "{text}");
        assert!(case.join(name).join("report/report.html").exists());
    }
    let manifest = std::fs::read_to_string(case.join("manifest.toml")).unwrap();
    // MYSTRAN modes; NASTRAN-95 modes and one random run per excitation.
    assert_eq!(manifest.matches("[[result]]").count(), 4, "{manifest}");
    assert!(manifest.contains("excitation = \"jet-oblique\""));

    let out = isoverify(&["check", case.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}\n{}",
        stdout(&out),
        stderr(&out)
    );
    let text = stdout(&out);
    // Both drives' RMS: T1–T3 of displacement, velocity and acceleration at the CG and both points.
    assert!(text.matches("| jet-oblique |").count() >= 27, "{text}");
    assert!(text.matches("| jet-z |").count() >= 27, "{text}");
    assert!(
        !stderr(&out).contains("compared with the first"),
        "every curve knows its excitation"
    );
}

/// A stand-in `nastran` that prints a FATAL message, one that writes nothing, and a missing
/// executable: each is exit 2 with the solver's own words.
#[test]
fn solver_failures_exit_2_with_the_solvers_words() {
    let dir = temp_dir("verify-failures");
    let fatal = dir.join("fatal.sh");
    std::fs::write(
        &fatal,
        "#!/bin/sh\nstem=$(basename \"$1\" .bdf)\nprintf ' *** USER FATAL MESSAGE 316 (IFPDRV)\\n     ILLEGAL DATA ON BULK DATA ENTRY CBUSH\\n' > \"$stem.f06\"\nexit 0\n",
    )
    .unwrap();
    let silent = dir.join("silent.sh");
    std::fs::write(
        &silent,
        "#!/bin/sh\necho licence server not reachable\nexit 3\n",
    )
    .unwrap();
    for f in [&fatal, &silent] {
        std::process::Command::new("chmod")
            .arg("+x")
            .arg(f)
            .status()
            .unwrap();
    }
    let model = fixture("vane1958/model.toml");
    let run = |exe: &str, out: &str| {
        isoverify(&[
            "verify",
            model.to_str().unwrap(),
            "--solver",
            "msc",
            "--exe",
            exe,
            "-o",
            dir.join(out).to_str().unwrap(),
        ])
    };
    let out = run(fatal.to_str().unwrap(), "a");
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("USER FATAL MESSAGE 316") && stderr(&out).contains("ILLEGAL DATA"),
        "{}",
        stderr(&out)
    );
    let out = run(silent.to_str().unwrap(), "b");
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("licence server not reachable"),
        "{}",
        stderr(&out)
    );
    let out = run("/nonexistent/nastran", "c");
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("cannot start MSC/NX Nastran at /nonexistent/nastran"),
        "{}",
        stderr(&out)
    );
    // No manifest is written for a failed run.
    assert!(!dir.join("a/manifest.toml").exists());
}
