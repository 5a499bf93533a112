//! The comparison end to end: the paper's case against the stored MYSTRAN and NASTRAN-95
//! results of `fixtures/vane1958`, a model that is 2 % too stiff, a rotated basis inside the
//! triple root, a stale manifest, and bad input.

use crate::common;
use common::*;
use isoverify::compare::{FeMode, compare_modes};
use isoverify::model::Model;
use isoverify::solve::solve_modes;
use nalgebra::{Matrix3, Vector6};

fn case_file(rel: &str) -> String {
    fixture(&format!("vane1958/{rel}")).display().to_string()
}

/// Results produced by `isoverify verify` with MYSTRAN 18.0 and NASTRAN-95 (stored in the case).
const MYSTRAN_MODES: &str = "mystran/model_mystran_modes.F06";
const NASTRAN95_RANDOM: &str = "nastran95/model_nastran95_random_flat-z.out";

#[test]
fn paper_case_passes_against_both_solvers() {
    let out = isoverify(&[
        "compare",
        &case_file("model.toml"),
        &case_file(MYSTRAN_MODES),
        &case_file(NASTRAN95_RANDOM),
        "--json",
    ]);
    assert_exit(&out, 0);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["verdict"], "pass");
    // Six modes from each file: MYSTRAN's with shapes, NASTRAN-95's random run (modal SOL 11,
    // which prints no shapes) with its large-mass mode left out.
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 12);
    for m in modes {
        // MYSTRAN and NASTRAN-95 print 7 digits: 14.99768 against 14.997678 is 1.3e-5 %.
        assert!(m["delta_pct"].as_f64().unwrap().abs() < 1e-4, "{m}");
        for key in [
            "native_mode",
            "fe_mode",
            "native_hz",
            "fe_hz",
            "delta_pct",
            "mac",
        ] {
            assert!(m.get(key).is_some(), "{key} missing");
        }
    }
    for m in modes
        .iter()
        .filter(|m| m["fe_file"].as_str().unwrap().contains("mystran"))
    {
        assert!(m["mac"].as_f64().unwrap() > 0.99999999, "{m}");
    }
    assert_eq!(
        v["mode_sets"][1]["excluded_fe_modes"],
        serde_json::json!([1])
    );
    // Paper Table 8 on 10..2000 Hz: NASTRAN-95 prints 1.774270 mm, 159.5858 mm/s, 14778.40 mm/s²
    // at the CG along z; native 1.77427, 159.586, 14778.50 (SPEC §5).
    let rms = v["rms"].as_array().unwrap();
    let z = |q: &str| {
        rms.iter()
            .find(|r| r["point"] == "cg" && r["quantity"] == q && r["component"] == "T3")
            .unwrap()
    };
    for (q, native) in [
        ("displacement", 1.77427),
        ("velocity", 159.586),
        ("acceleration", 14778.50),
    ] {
        let r = z(q);
        assert!(rel(r["native"].as_f64().unwrap(), native) < 1e-5, "{r}");
        assert!(r["delta_pct"].as_f64().unwrap().abs() < 1e-3, "{r}");
        assert!(r["fe"].as_f64().is_some());
    }
}

#[test]
fn a_two_percent_stiffer_model_fails() {
    let text = std::fs::read_to_string(fixture("vane1958/model.toml"))
        .unwrap()
        .replace("4027.92", &format!("{}", 4027.92 * 1.02));
    let path = temp_model("stiffer", &text);
    let out = isoverify(&[
        "compare",
        path.to_str().unwrap(),
        &case_file(MYSTRAN_MODES),
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["verdict"], "fail");
    // √1.02 − 1: every frequency is 0.995 % higher natively, so FE reads 0.985 % low.
    let expected = (1.0 / 1.02f64.sqrt() - 1.0) * 100.0;
    for m in v["modes"].as_array().unwrap() {
        assert!(
            (m["delta_pct"].as_f64().unwrap() - expected).abs() < 1e-4,
            "{m}"
        );
    }
    // The same model under test-analysis tolerances (5 %) passes.
    let out = isoverify(&[
        "compare",
        path.to_str().unwrap(),
        &case_file(MYSTRAN_MODES),
        "--tolerances",
        "test-analysis",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
}

/// FE solvers return any basis inside a repeated root. Rotate the triple root's vectors by an
/// arbitrary rotation: vector-to-vector MAC drops, the subspace is still the same and passes.
#[test]
fn rotated_basis_inside_the_triple_root_passes() {
    let model = Model::load(&fixture("vane1958/model.toml")).unwrap();
    let native = solve_modes(&model).unwrap();
    let (a, b) = (0.7f64, 0.4f64);
    let rot = Matrix3::new(a.cos(), -a.sin(), 0.0, a.sin(), a.cos(), 0.0, 0.0, 0.0, 1.0)
        * Matrix3::new(1.0, 0.0, 0.0, 0.0, b.cos(), -b.sin(), 0.0, b.sin(), b.cos());
    let shapes: Vec<Vector6<f64>> = native
        .modes
        .iter()
        .map(|m| Vector6::from(m.shape))
        .collect();
    let fe: Vec<FeMode> = native
        .modes
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let shape = if i < 3 {
                (0..3)
                    .map(|k| shapes[k] * rot[(k, i)])
                    .sum::<Vector6<f64>>()
            } else {
                -shapes[i]
            };
            FeMode {
                mode: i + 1,
                frequency_hz: m.frequency_hz,
                shape: Some(shape.into()),
                generalized_mass: Some(1.0),
            }
        })
        .collect();
    let c = compare_modes(&native, &fe, "synthetic");
    assert_eq!(c.pairs.len(), 6);
    assert!(
        c.pairs[..3].iter().any(|p| p.mac.unwrap() < 0.9),
        "the rotation must spoil vector MAC"
    );
    for p in &c.pairs {
        assert!(p.effective_mac().unwrap() > 1.0 - 1e-12, "{p:?}");
    }
    assert_eq!(c.subspaces.len(), 1);
    assert!(c.subspaces[0].mac > 1.0 - 1e-12);
    assert!(
        c.subspaces[0]
            .principal_angles_deg
            .iter()
            .all(|a| *a < 1e-5)
    );
}

/// A copy of the paper's case (the files its manifest lists) in a fresh directory.
fn copy_case(name: &str) -> std::path::PathBuf {
    let dir = temp_dir(name);
    for rel in [
        "model.toml",
        "manifest.toml",
        MYSTRAN_MODES,
        NASTRAN95_RANDOM,
        "nastran95/model_nastran95_modes.out",
    ] {
        let to = dir.join(rel);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(fixture(&format!("vane1958/{rel}")), &to).unwrap();
    }
    dir
}

/// A case's own tolerances.toml rules its check: a frequency limit tighter than MYSTRAN's
/// 7 printed digits can resolve fails, and the check says the limit is below the floor.
#[test]
fn check_uses_the_cases_tolerances() {
    let dir = copy_case("tolerances");
    std::fs::write(
        dir.join("tolerances.toml"),
        "preset = \"identical-model\"\nfrequency_pct = 1e-6\n",
    )
    .unwrap();
    let out = isoverify(&["check", dir.to_str().unwrap()]);
    assert_exit(&out, 1);
    assert!(
        stdout(&out).contains("tolerances.toml (identical-model with overrides)"),
        "{}",
        stdout(&out)
    );
    assert!(
        stderr(&out).contains("is below what the FE data can resolve"),
        "{}",
        stderr(&out)
    );
    std::fs::write(dir.join("tolerances.toml"), "frequency_pct = \"tight\"\n").unwrap();
    let out = isoverify(&["check", dir.to_str().unwrap()]);
    assert_exit(&out, 2);
    assert!(stderr(&out).contains("tolerances.toml"), "{}", stderr(&out));
}

#[test]
fn check_passes_on_the_stored_case_and_refuses_a_stale_one() {
    let out = isoverify(&["check", &case_file("")]);
    assert_exit(&out, 0);
    assert!(stdout(&out).contains("verdict: PASS"));

    // A copy of the case whose model changed by one comment: refused, naming what changed.
    let dir = copy_case("stale");
    let out = isoverify(&["check", dir.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "the copy itself is fresh: {}",
        stderr(&out)
    );
    let model = dir.join("model.toml");
    let text = std::fs::read_to_string(&model).unwrap();
    std::fs::write(&model, format!("# edited\n{text}")).unwrap();
    let out = isoverify(&["check", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("stale case")
            && err.contains("model.toml changed")
            && err.contains("isoverify verify"),
        "{err}"
    );

    // A result file edited after the manifest was written is refused too.
    std::fs::write(&model, text).unwrap();
    let f06 = dir.join(MYSTRAN_MODES);
    let mut bytes = std::fs::read(&f06).unwrap();
    bytes.extend_from_slice(b"\n");
    std::fs::write(&f06, bytes).unwrap();
    let out = isoverify(&["check", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("model_mystran_modes.F06 changed since the manifest was written"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn bad_input_exits_2() {
    let model = case_file("model.toml");
    let missing = isoverify(&["compare", &model, "/nonexistent/run.f06"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(stderr(&missing).contains("/nonexistent/run.f06"));
    let not_fe = isoverify(&["compare", &model, &model]);
    assert_eq!(not_fe.status.code(), Some(2), "{}", stderr(&not_fe));
    let bad_tol = isoverify(&[
        "compare",
        &model,
        &case_file(MYSTRAN_MODES),
        "--tolerances",
        "/nonexistent/tol.toml",
    ]);
    assert_eq!(bad_tol.status.code(), Some(2));
    // FE results of a different model: the inclined case's grids are not the paper's.
    let other = isoverify(&[
        "compare",
        fixture("inclined/model.toml").to_str().unwrap(),
        &case_file(MYSTRAN_MODES),
    ]);
    assert_eq!(
        other.status.code(),
        Some(1),
        "different frequencies are a failed comparison: {}",
        stderr(&other)
    );
}

/// Without the CG grid in the output, the CG motion is fitted to the body's RBE2 grids — in
/// NASTRAN-95's output those carry the isolator's CORD2R (here p = z, q = x, r = y), so the fit
/// must rotate them into basic axes to find the same shapes.
#[test]
fn cg_motion_fitted_from_the_rbe2_grids() {
    for file in [MYSTRAN_MODES, "nastran95/model_nastran95_modes.out"] {
        let out = isoverify(&[
            "compare",
            &case_file("model.toml"),
            &case_file(file),
            "--cg-grid",
            "999",
            "--json",
        ]);
        assert_eq!(out.status.code(), Some(0), "{file}: {}", stderr(&out));
        assert!(
            stderr(&out).contains("fitted (least squares)"),
            "{}",
            stderr(&out)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        for m in v["modes"].as_array().unwrap() {
            // Grids printed to 7 digits far from the CG leave about 2e-8 of MAC.
            let mac = m["subspace_mac"].as_f64().or(m["mac"].as_f64()).unwrap();
            assert!(mac > 1.0 - 1e-7, "{file}: {m}");
        }
    }
}

/// An FE file that misses native modes fails on each missing one rather than passing on the
/// modes it happens to have.
#[test]
fn a_missing_fe_mode_fails() {
    let text = std::fs::read_to_string(fixture(&format!("vane1958/{MYSTRAN_MODES}"))).unwrap();
    let kept: Vec<&str> = text
        .lines()
        .filter(|l| !(l.starts_with("        5       5") || l.starts_with("        6       6")))
        .collect();
    assert_eq!(
        text.lines().count() - kept.len(),
        2,
        "the two eigenvalue rows are in the file"
    );
    let dir = temp_dir("missing-mode");
    let f06 = dir.join("four_modes.F06");
    std::fs::write(&f06, kept.join("\n")).unwrap();
    let out = isoverify(&[
        "compare",
        &case_file("model.toml"),
        f06.to_str().unwrap(),
        "--json",
    ]);
    assert_exit(&out, 1);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let missing: Vec<&str> = v["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["kind"] == "pairing" && c["pass"] == false)
        .map(|c| c["subject"].as_str().unwrap())
        .collect();
    assert_eq!(missing.len(), 2, "{missing:?}");
    assert!(
        missing[0].contains("native mode 5 (26.1093 Hz)"),
        "{missing:?}"
    );
}

/// An f06 cut in half: its reader's warning reaches the comparison's JSON, and the file that
/// ends before MYSTRAN's end-of-job line is a failed check, not a shorter list of checks.
#[test]
fn an_f06_cut_in_half_fails() {
    let full = std::fs::read(case_file(MYSTRAN_MODES)).unwrap();
    let dir = temp_dir("compare-half-f06");
    let half = dir.join("half.F06");
    std::fs::write(&half, &full[..full.len() / 2]).unwrap();
    let out = isoverify(&[
        "compare",
        &case_file("model.toml"),
        half.to_str().unwrap(),
        "--json",
    ]);
    assert_exit(&out, 1);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let failed: Vec<&str> = v["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["pass"] == false)
        .map(|c| c["kind"].as_str().unwrap())
        .collect();
    assert!(failed.contains(&"fe-file-complete"), "{failed:?}");
    assert!(
        v["warnings"].as_array().unwrap().iter().any(|w| w
            .as_str()
            .unwrap()
            .contains("half.F06: the file ends before")),
        "{}",
        v["warnings"]
    );
}

/// A random run whose CG responses were requested at the wrong grid (`fixtures/asymmetric`'s
/// stored NASTRAN-95 run, its CG curves moved to grid 2): the connector's curves still compare,
/// the CG's are skipped with a warning, and the CG's missing PSD is a failed check.
#[test]
fn cg_responses_at_the_wrong_grid_fail() {
    use isoverify::compare::{FeFile, Request, Tolerances, compare};
    let model = Model::load(&fixture("asymmetric/model.toml")).unwrap();
    let native = solve_modes(&model).unwrap();
    let path = fixture("asymmetric/nastran95/model_nastran95_random_jet-z.out");
    let mut file = FeFile::load(&path).unwrap();
    file.excitation = Some("jet-z".into());
    let files = [file.clone()];
    let tolerances = Tolerances::identical_model();
    let right = compare(&model, &native, Request::case(&files, tolerances.clone())).unwrap();
    assert!(right.checks.iter().all(|c| c.pass));
    for curve in file.results.curves.iter_mut().filter(|c| c.grid == 1) {
        curve.grid = 2;
    }
    let files = [file];
    let wrong = compare(&model, &native, Request::case(&files, tolerances)).unwrap();
    let failed: Vec<String> = wrong
        .checks
        .iter()
        .filter(|c| !c.pass)
        .map(|c| format!("{} {}", c.kind, c.subject))
        .collect();
    assert_eq!(failed.len(), 1, "{failed:?}");
    assert!(
        failed[0].starts_with("fe-results jet-z: cg (grid 1)"),
        "{failed:?}"
    );
    assert!(wrong.rms.iter().all(|r| r.point != "cg") && !wrong.rms.is_empty());
}
