//! `verify` end to end with the real solvers on the case with inclined mounts, an offset CG and
//! products of inertia, then `check` on the case it wrote; and the runner's refusals, with
//! stand-in executables where no real solver can fail on purpose. The OP2 path of `--solver msc`
//! is in `verify_op2.rs`.

use crate::common;
use common::*;
use std::path::{Path, PathBuf};

fn solver(variable: &str, test: &str) -> Option<PathBuf> {
    skip::env_path(
        variable,
        test,
        "`.ci/run` installs it and sets the variable",
    )
}

#[test]
fn verify_inclined_with_both_solvers_then_check() {
    let (Some(mystran), Some(nastran95)) = (
        solver(
            "ISOVERIFY_MYSTRAN",
            "verify_inclined_with_both_solvers_then_check",
        ),
        solver(
            "ISOVERIFY_NASTRAN95",
            "verify_inclined_with_both_solvers_then_check",
        ),
    ) else {
        return;
    };
    let case = temp_dir("verify-inclined");
    let model = fixture("inclined/model.toml");
    for (name, exe) in [("mystran", &mystran), ("nastran95", &nastran95)] {
        let junit = case.join(format!("junit-{name}.xml"));
        let out = isoverify(&[
            "verify",
            model.to_str().unwrap(),
            "--solver",
            name,
            "--exe",
            exe.to_str().unwrap(),
            "-o",
            case.to_str().unwrap(),
            "--junit",
            junit.to_str().unwrap(),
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
        // One suite per FE file of this solver's run, every check a pass.
        crate::junit::validates(&junit, "verify_inclined_with_both_solvers_then_check");
        let xml = std::fs::read_to_string(&junit).unwrap();
        assert!(xml.contains(" failures=\"0\" "), "{xml}");
        assert!(xml.contains(&format!("<testsuite name=\"{}", case.join(name).display())));
    }
    let manifest = std::fs::read_to_string(case.join("manifest.toml")).unwrap();
    // MYSTRAN modes; NASTRAN-95 modes and one random run per excitation.
    assert_eq!(manifest.matches("[[result]]").count(), 4, "{manifest}");
    assert!(manifest.contains("excitation = \"jet-oblique\""));

    let out = isoverify(&["check", "--full", case.to_str().unwrap()]);
    assert_exit(&out, 0);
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
    write_script(
        &fatal,
        "#!/bin/sh\nstem=$(basename \"$1\" .bdf)\nprintf ' *** USER FATAL MESSAGE 316 (IFPDRV)\\n     ILLEGAL DATA ON BULK DATA ENTRY CBUSH\\n' > \"$stem.f06\"\nexit 0\n",
    );
    let silent = dir.join("silent.sh");
    write_script(
        &silent,
        "#!/bin/sh\necho licence server not reachable\nexit 3\n",
    );
    let model = fixture("vane1958/model.toml");
    let run = |exe: &Path, out: &str| verify_msc(&model, exe, &dir.join(out));
    let out = run(&fatal, "a");
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("USER FATAL MESSAGE 316") && stderr(&out).contains("ILLEGAL DATA"),
        "{}",
        stderr(&out)
    );
    let out = run(&silent, "b");
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("licence server not reachable"),
        "{}",
        stderr(&out)
    );
    let out = run(Path::new("/nonexistent/nastran"), "c");
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("cannot start MSC at /nonexistent/nastran")
            && stderr(&out).contains("--exe PATH or set ISOVERIFY_MSC"),
        "{}",
        stderr(&out)
    );
    // No manifest is written for a failed run.
    assert!(!dir.join("a/manifest.toml").exists());
}

/// The sign slip SPEC §6 warns of: CONM2's I21 written as the tensor entry (−Ixy) instead of
/// +Ixy. Run MYSTRAN on a deck with that slip: the comparison must fail on the frequencies and on
/// the xy term of the grid point weight generator's inertia, while the right deck passes.
#[test]
fn a_conm2_product_of_inertia_sign_slip_is_caught() {
    let Some(mystran) = solver(
        "ISOVERIFY_MYSTRAN",
        "a_conm2_product_of_inertia_sign_slip_is_caught",
    ) else {
        return;
    };
    let dir = temp_dir("conm2-slip");
    let model = fixture("inclined/model.toml");
    let out = isoverify(&[
        "deck",
        model.to_str().unwrap(),
        "--dialect",
        "mystran",
        "--analysis",
        "modes",
        "-o",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let deck = dir.join("model_mystran_modes.bdf");
    let text = std::fs::read_to_string(&deck).unwrap();
    // CONM2 continuation 2: I11, I21, I22, I31 in large field (Ixy = 4.2 in the model).
    let right = "61.5             4.2             88.";
    assert!(text.contains(right), "the CONM2 layout changed:\n{text}");
    let run = |name: &str, deck_text: &str| {
        let path = dir.join(format!("{name}.bdf"));
        std::fs::write(&path, deck_text).unwrap();
        command::run_ok(
            std::process::Command::new(&mystran)
                .arg(format!("{name}.bdf"))
                .current_dir(&dir),
        );
        isoverify(&[
            "compare",
            model.to_str().unwrap(),
            dir.join(format!("{name}.F06")).to_str().unwrap(),
            "--json",
        ])
    };
    let good = run("right", &text);
    assert_eq!(good.status.code(), Some(0), "{}", stdout(&good));
    let bad = run(
        "slip",
        &text.replace(right, "61.5            -4.2             88."),
    );
    assert_eq!(bad.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&bad.stdout).unwrap();
    let failed: Vec<&str> = v["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["pass"] == false)
        .map(|c| c["subject"].as_str().unwrap())
        .collect();
    assert!(
        failed.iter().any(|s| s.contains("inertia tensor xy")),
        "{failed:?}"
    );
    assert!(
        failed.iter().any(|s| s.contains("native mode")),
        "{failed:?}"
    );
}
