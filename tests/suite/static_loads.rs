//! Sustained loads against real solvers (issue 27): `deck --analysis static`, the stored
//! asymmetric case that `check` re-judges in CI, and a deck whose isolator is 10 % stiffer than
//! the model failing the static checks.

use crate::common::{assert_exit, fixture, isoverify, stderr, stdout, temp_dir, verify};
use crate::deck_common::solver;
use isoverify::app::compare::check;
use isoverify::model::Model;
use isoverify::nastran::deck::{celas2_id, isolator_cord};
use isoverify::nastran::results::{ParseOptions, parse_file};
use isoverify::shock::solve_sustained;
use nalgebra::Vector3;
use std::path::Path;

const G: f64 = 9806.65;

/// The asymmetric shock model and its pulse table copied into a fresh directory, with `edit`
/// applied to the model text.
pub fn model_copy(name: &str, edit: impl Fn(&str) -> String) -> std::path::PathBuf {
    let dir = temp_dir(name);
    let text = std::fs::read_to_string(fixture("asymmetric-shock/model.toml")).unwrap();
    std::fs::write(dir.join("model.toml"), edit(&text)).unwrap();
    std::fs::copy(fixture("asymmetric-shock/pulse.csv"), dir.join("pulse.csv")).unwrap();
    dir.join("model.toml")
}

#[test]
fn static_deck_has_a_grav_subcase_per_sustained_load_and_no_large_mass() {
    let dir = temp_dir("static-deck");
    for dialect in ["msc", "mystran", "nastran95"] {
        let out = isoverify(&[
            "deck",
            &fixture("asymmetric-shock/model.toml").display().to_string(),
            "--dialect",
            dialect,
            "--analysis",
            "static",
            "-o",
            &dir.display().to_string(),
        ]);
        // MYSTRAN reads no PBUSH B, but dampers carry no static load: the deck is written.
        assert_exit(&out, 0);
        let path = stdout(&out).trim().to_string();
        let deck = std::fs::read_to_string(&path).unwrap();
        // 9 g forward and 3 g up in mm/s^2, A = 1: the load factor is N itself.
        for grav in [
            "GRAV*                101               0              1.        88259.85",
            "GRAV*                102               0              1.             0.0",
        ] {
            assert!(deck.contains(grav), "{deck}");
        }
        assert!(
            deck.contains("SUBCASE 2\n  LABEL = crash-up\n  LOAD = 102\n"),
            "{deck}"
        );
        assert!(
            !deck.contains("CONM2*                 2"),
            "no large mass: {deck}"
        );
        assert!(
            deck.contains("SPC1*                  1          123456             201"),
            "{deck}"
        );
    }
}

#[test]
fn stored_static_case_passes_check_and_balances_the_load() {
    let case = fixture("asymmetric-shock");
    let out = isoverify(&["check", &case.display().to_string(), "--summary"]);
    assert_exit(&out, 0);
    let compared = check(&case).unwrap();
    let checks = &compared.comparison.checks;
    // Two files × two loads × (CG 6 + connector 3 deflections, 6 isolators × 3 forces).
    for kind in ["static-deflection", "static-force"] {
        let n = checks.iter().filter(|c| c.kind == kind).count();
        assert_eq!(n, if kind == "static-force" { 72 } else { 36 }, "{kind}");
    }
    // The stored prints balance m·n·g: the CELAS2 forces (NASTRAN-95) rotated from p, q, r to
    // basic sum to 0.018 Mg × 9 g = 1588.68 N forward, and native equals them to print precision.
    let model = Model::load(&case.join("model.toml")).unwrap();
    let n95 = parse_file(
        &case.join("nastran95/model_nastran95_static.out"),
        &ParseOptions::default(),
    )
    .unwrap();
    let forward = n95
        .element_forces
        .iter()
        .find(|f| f.subcase == Some(1))
        .unwrap();
    let force = |i: usize, a: usize| {
        forward
            .elements
            .iter()
            .find(|e| i64::from(e.element) == celas2_id(i, a))
            .map(|e| e.values[0])
            .unwrap()
    };
    let mut total = Vector3::zeros();
    for (i, iso) in model.isolators.iter().enumerate() {
        total += iso.axes * Vector3::new(force(i, 0), force(i, 1), force(i, 2));
    }
    assert!((total.x - 0.018 * 9.0 * G).abs() < 1e-3, "{total}");
    assert!(total.y.abs() < 1e-3 && total.z.abs() < 1e-3, "{total}");
    let native = solve_sustained(&model, &model.sustained[0]).unwrap();
    assert!((native.isolators[0].force.p - 371.9142).abs() < 1e-4);
    assert!((force(0, 0) - 371.9142).abs() < 1e-12);
    assert_eq!(isolator_cord(0), 1);
}

#[test]
fn verify_static_with_mystran_and_nastran95() {
    let Some(mystran) = solver(
        "ISOVERIFY_MYSTRAN",
        "verify_static_with_mystran_and_nastran95",
    ) else {
        return;
    };
    let Some(n95) = solver(
        "ISOVERIFY_NASTRAN95",
        "verify_static_with_mystran_and_nastran95",
    ) else {
        return;
    };
    let model = model_copy("verify-static", str::to_string);
    let case = model.with_file_name("case");
    for (name, exe) in [("mystran", &mystran), ("nastran95", &n95)] {
        let out = verify(&model, name, Some("static"), exe, &case);
        assert_exit(&out, 0);
        assert!(stdout(&out).contains("PASS"), "{}", stdout(&out));
    }
    // The case reads on its own: the pulse table was copied beside its model.
    assert!(case.join("pulse.csv").is_file());
    let out = isoverify(&["check", &case.display().to_string(), "--summary"]);
    assert_exit(&out, 0);
    // Without --analysis, MYSTRAN runs what it can (statics: its modes deck would drop the rear
    // mounts' dampers) and says why it skipped the rest.
    let out = verify(&model, "mystran", None, &mystran, &case);
    assert_exit(&out, 0);
    for skipped in [
        "random analysis skipped: MYSTRAN has no frequency response",
        "shock analysis skipped: MYSTRAN has no transient solution",
        "modes analysis skipped: isolator \"rear-left\" has viscous dampers",
    ] {
        assert!(stderr(&out).contains(skipped), "{}", stderr(&out));
    }
    let manifest = std::fs::read_to_string(case.join("manifest.toml")).unwrap();
    assert_eq!(
        manifest.matches("analysis = \"static\"").count(),
        2,
        "{manifest}"
    );
    // Asked by name, an analysis the solver cannot do is refused.
    let out = verify(&model, "mystran", Some("random"), &mystran, &case);
    assert_exit(&out, 2);
    assert!(stderr(&out).contains("--analysis random: MYSTRAN has no frequency response"));
}

#[test]
fn an_isolator_10_percent_stiffer_in_the_fe_deck_fails_the_static_checks() {
    let Some(n95) = solver(
        "ISOVERIFY_NASTRAN95",
        "an_isolator_10_percent_stiffer_in_the_fe_deck_fails_the_static_checks",
    ) else {
        return;
    };
    // The FE deck's base-front-left mount 10 % stiffer (500 → 550, 250 → 275) than the model's.
    let stiff = model_copy("static-stiff", |t| {
        t.replacen(
            "stiffness = { axial = 500.0, radial = 250.0 }",
            "stiffness = { axial = 550.0, radial = 275.0 }",
            1,
        )
    });
    let dir = stiff.parent().unwrap();
    let out = isoverify(&[
        "deck",
        &stiff.display().to_string(),
        "--dialect",
        "nastran95",
        "--analysis",
        "static",
        "-o",
        &dir.display().to_string(),
    ]);
    assert_exit(&out, 0);
    let deck = Path::new(stdout(&out).trim()).to_path_buf();
    let run = isoverify::nastran::run::run_nastran95(
        &n95,
        None,
        &deck,
        std::time::Duration::from_secs(120),
    )
    .unwrap();
    let out = isoverify(&[
        "compare",
        &fixture("asymmetric-shock/model.toml").display().to_string(),
        &run.output.display().to_string(),
        "--json",
    ]);
    assert_exit(&out, 1);
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let failed: Vec<String> = json["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["pass"] == false)
        .map(|c| format!("{} {}", c["kind"].as_str().unwrap(), c["subject"]))
        .collect();
    assert!(
        failed.iter().any(|f| f.starts_with("static-force")
            && f.contains("crash-forward: base-front-left force p")),
        "{failed:#?}"
    );
    assert!(
        failed
            .iter()
            .any(|f| f.starts_with("static-deflection") && f.contains("cg deflection")),
        "{failed:#?}"
    );
    assert!(
        failed.iter().all(|f| f.starts_with("static-")),
        "{failed:#?}"
    );
}

#[test]
fn static_results_for_a_model_without_sustained_loads_are_refused_as_a_mismatch() {
    // The asymmetric box's static run holds results, but the paper's model has no [[sustained]]
    // load to compare them with: an error naming what the model lacks, not a pass.
    let out = isoverify(&[
        "compare",
        &fixture("vane1958/model.toml").display().to_string(),
        &fixture("asymmetric-shock/nastran95/model_nastran95_static.out")
            .display()
            .to_string(),
    ]);
    assert_exit(&out, 2);
    assert!(
        stderr(&out).contains("no static results of its [[sustained]] loads"),
        "{}",
        stderr(&out)
    );
}
