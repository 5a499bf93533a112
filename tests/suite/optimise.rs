//! `optimise` against closed forms (SPEC §12 and a single-axis random derivation), on cases of
//! our own.

use crate::common;

use common::{assert_exit, isoverify, rel, stdout, temp_dir, temp_model, vane_text};
use serde_json::Value;
use std::f64::consts::PI;
use std::path::PathBuf;

/// Four identical mounts at (±ax, ±ay, −az) from the CG, axial along z, radial stiffness
/// `r`·kp, with the given [optimise] section appended.
fn four_mounts(ax: f64, ay: f64, az: f64, kp: f64, r: f64, extra: &str) -> String {
    let mut t = String::from(
        "title = \"four mounts\"\n[units]\nlength = \"mm\"\nmass = \"Mg\"\ntime = \"s\"\n\
         [body]\nmass = 0.01\ncg = [0.0, 0.0, 0.0]\ninertia = { xx = 30.0, yy = 40.0, zz = 50.0 }\n\
         [damping]\nmodal_ratio = 0.05\n",
    );
    for (name, sx, sy) in [
        ("A", 1.0, 1.0),
        ("B", 1.0, -1.0),
        ("C", -1.0, 1.0),
        ("D", -1.0, -1.0),
    ] {
        t.push_str(&format!(
            "[[isolator]]\nname = \"{name}\"\nposition = [{}, {}, {}]\naxial = [0.0, 0.0, 1.0]\n\
             stiffness = {{ axial = {kp}, radial = {} }}\n",
            sx * ax,
            sy * ay,
            -az,
            r * kp
        ));
    }
    t.push_str(extra);
    t
}

/// `optimise --json` on `text`: the model file, the output directory and the JSON.
fn optimised(name: &str, text: &str, code: i32) -> (PathBuf, PathBuf, Value) {
    let model = temp_model(name, text);
    let out_dir = temp_dir(&format!("{name}-out"));
    let json = optimise_json(&model, &out_dir, code);
    (model, out_dir, json)
}

/// `optimise MODEL -o OUT --json`, its exit code asserted.
fn optimise_json(model: &std::path::Path, out_dir: &std::path::Path, code: i32) -> Value {
    let out = isoverify(&[
        "optimise",
        model.to_str().unwrap(),
        "-o",
        out_dir.to_str().unwrap(),
        "--json",
    ]);
    assert_exit(&out, code);
    serde_json::from_str(&stdout(&out)).unwrap()
}

fn run_json(name: &str, text: &str, code: i32) -> Value {
    optimised(name, text, code).2
}

const TILT: &str = "[optimise]\nmax_evaluations = 600\n\
    [[optimise.variable]]\nname = \"tilt\"\nkind = \"tilt\"\nisolators = [\"C\", \"D\"]\n\
    mirror = [\"A\", \"B\"]\naxis = [0.0, 1.0, 0.0]\nrange_deg = [0.0, 30.0]\n\
    [[optimise.objective]]\nkind = \"decoupling\"\ndof = \"x\"\n";

#[test]
fn tilt_that_decouples_a_symmetric_four_mount_layout() {
    // SPEC §12: x and rotation about y decouple when az/ax = (1 − r) tan φ / (tan² φ + r),
    // i.e. (az/ax) t² − (1 − r) t + r (az/ax) = 0 with t = tan φ; the smaller root is the tilt
    // inside 0..30°.
    for (ax, az, r) in [(100.0f64, 40.0f64, 0.4f64), (150.0, 30.0, 0.25)] {
        let c = az / ax;
        let t = ((1.0 - r) - ((1.0 - r) * (1.0 - r) - 4.0 * c * c * r).sqrt()) / (2.0 * c);
        let expected = t.atan().to_degrees();
        assert!(expected > 1.0 && expected < 29.0, "{expected}");
        let json = run_json(
            &format!("tilt-{ax}-{az}"),
            &four_mounts(ax, 80.0, az, 100.0, r, TILT),
            0,
        );
        let found = json["variables"][0]["value"].as_f64().unwrap();
        assert!(
            (found - expected).abs() < 0.01,
            "tilt {found}° against the closed form {expected}°"
        );
        assert_eq!(json["variables"][0]["name"], "tilt");
        assert!(json["objectives"][0]["value"].as_f64().unwrap() > 1.0 - 1e-9);
        assert_eq!(json["converged"], true, "{json}");
    }
}

#[test]
fn stiffness_scale_puts_a_mode_on_its_target() {
    // A uniform stiffness scale s moves every frequency by √s: s = (f_target / f_1)².
    let f1: f64 = 14.99768; // the paper's case, SPEC §5 (MYSTRAN, Table 6)
    let target: f64 = 21.5;
    let text = format!(
        "{}\n[optimise]\nmax_evaluations = 300\n\
         [[optimise.variable]]\nname = \"k\"\nkind = \"stiffness\"\nisolators = [\"I\", \"II\", \"III\", \"IV\"]\nrange = [0.2, 5.0]\n\
         [[optimise.objective]]\nkind = \"frequency\"\nmode = 1\ntarget_hz = {target}\n",
        vane_text()
    );
    let json = run_json("stiffness-target", &text, 0);
    let s = json["variables"][0]["value"].as_f64().unwrap();
    let expected = (target / f1).powi(2);
    assert!(rel(s, expected) < 2e-5, "scale {s} against {expected}");
    let f = json["frequencies_hz"][0].as_f64().unwrap();
    assert!(rel(f, target) < 1e-8, "mode 1 at {f} Hz");
    // Every mode moved by the same √s.
    for i in 0..6 {
        let before = json["frequencies_before_hz"][i].as_f64().unwrap();
        let after = json["frequencies_hz"][i].as_f64().unwrap();
        assert!(rel(after / before, s.sqrt()) < 1e-9, "mode {}", i + 1);
    }
}

#[test]
fn a_frequency_put_on_its_target_is_converged_even_on_a_small_budget() {
    // The GUI's first example: 100 evaluations leave the population spread, but mode 1 sits on
    // 20 Hz to round-off (s = (20/14.99768)²), which no further evaluation can improve.
    let text = format!("{}\n{}", vane_text(), common::GUI_EXAMPLE_OPTIMISE);
    let json = run_json("on-target-small-budget", &text, 0);
    let f = json["frequencies_hz"][0].as_f64().unwrap();
    assert!(rel(f, 20.0) < 1e-9, "mode 1 at {f} Hz");
    assert_eq!(json["converged"], true, "{json}");
    let notes = json["notes"].to_string();
    assert!(notes.contains("on its target"), "{notes}");
    assert_eq!(json["objectives"][0]["shown_value"].as_f64().unwrap(), f);
    assert_eq!(json["objectives"][0]["shown_unit"], "Hz");
}

#[test]
fn sway_space_limits_the_softest_mount_on_a_white_spectrum() {
    // One axis: mounts in the CG plane, so x translation is a mode of its own. Under a white base
    // ASD P along x the relative displacement has σ² = P g² ∫ df / |ωn² − ω² + 2iζωnω|²
    // = P g² / (8 ζ ωn³). Softer mounts transmit less acceleration, so the optimum sits where
    // 3σ reaches the clearance S: fn* = [9 g² P / (64 π³ ζ S²)]^(1/3).
    let (p, zeta, s_clear, g) = (0.04, 0.05, 25.0, 9806.65);
    let expected = (9.0 * g * g * p / (64.0 * PI.powi(3) * zeta * s_clear * s_clear)).cbrt();
    let extra = format!(
        "[[excitation]]\nname = \"white-x\"\ndirection = [1.0, 0.0, 0.0]\n\
         asd = {{ unit = \"g2/Hz\", points = [[0.01, {p}], [1000.0, {p}]] }}\n\
         [frequencies]\nspacing = \"log\"\nstart = 0.01\nstop = 1000.0\npoints = 40000\n\
         [optimise]\nmax_evaluations = 400\n\
         [[optimise.variable]]\nname = \"k\"\nkind = \"stiffness\"\nisolators = [\"A\", \"B\", \"C\", \"D\"]\nrange = [0.05, 5.0]\n\
         [[optimise.objective]]\nkind = \"rms\"\noutput = \"rms.white-x.cg.acceleration.T1\"\n\
         [[optimise.constraint]]\nkind = \"sway\"\nclearance = [1000.0, {s_clear}, 1000.0]\n"
    );
    // kp = kq = kr = 100 N/mm on 10 kg: fx = √(4k/m)/2π = 31.8 Hz before, far too stiff for a
    // good isolator, and the optimum must soften it to fn*.
    let json = run_json(
        "sway",
        &four_mounts(100.0, 80.0, 0.0, 100.0, 1.0, &extra),
        0,
    );
    let c = &json["constraints"][0];
    assert_eq!(c["met"], true, "{c}");
    assert!(
        c["relative_margin"].as_f64().unwrap().abs() < 1e-6,
        "the optimum lies on the sway constraint: {c}"
    );
    assert!(c["item"].as_str().unwrap().ends_with(" q"), "{c}");
    // The x mode: kp = kq = kr, so x, y, z share one frequency √(4ks/m)/2π.
    let s = json["variables"][0]["value"].as_f64().unwrap();
    let fx = (4.0 * 100.0 * s / 0.01).sqrt() / (2.0 * PI);
    assert!(
        rel(fx, expected) < 1e-4,
        "fn {fx} Hz against the closed form {expected} Hz"
    );
}

#[test]
fn a_constraint_that_cannot_be_met_is_reported_with_its_shortfall() {
    // Stiffness at most doubled: mode 1 can reach 14.99768·√2 = 21.2099 Hz, not 40 Hz.
    let text = format!(
        "{}\n[optimise]\nmax_evaluations = 200\n\
         [[optimise.variable]]\nname = \"k\"\nkind = \"stiffness\"\nisolators = [\"I\", \"II\", \"III\", \"IV\"]\nrange = [0.5, 2.0]\n\
         [[optimise.objective]]\nkind = \"decoupling\"\ndof = \"all\"\n\
         [[optimise.constraint]]\nkind = \"band\"\nmodes = \"all\"\nat_least_hz = 40.0\n",
        vane_text()
    );
    let json = run_json("unmeetable", &text, 1);
    let c = &json["constraints"][0];
    assert_eq!(c["met"], false);
    assert_eq!(c["item"], "mode 1");
    let best = 14.99768 * 2f64.sqrt();
    assert!((c["value"].as_f64().unwrap() - best).abs() < 1e-3, "{c}");
    assert!(
        (c["margin"].as_f64().unwrap() - (best - 40.0)).abs() < 1e-3,
        "{c}"
    );
    assert_eq!(json["variables"][0]["value"].as_f64().unwrap(), 2.0);
    let notes = json["notes"].to_string();
    assert!(
        notes.contains("optimise.constraint[0]") && notes.contains("cannot be met"),
        "{notes}"
    );
}

#[test]
fn the_optimised_design_leaves_with_its_fe_evidence() {
    let test = "the_optimised_design_leaves_with_its_fe_evidence";
    let Some(_) = common::skip::env_path(
        "ISOVERIFY_MYSTRAN",
        test,
        "`.ci/run` installs it and sets the variable",
    ) else {
        return;
    };
    let model = temp_model("verify", &four_mounts(100.0, 80.0, 40.0, 100.0, 0.4, TILT));
    let dir = temp_dir("verify-out");
    let out = isoverify(&[
        "optimise",
        model.to_str().unwrap(),
        "-o",
        dir.to_str().unwrap(),
        "--verify",
        "mystran",
    ]);
    assert_exit(&out, 0);
    // MYSTRAN solved the tilted mounts of the optimised model, and the case checks again.
    let case = dir.join("verify");
    assert!(case.join("manifest.toml").exists());
    assert!(case.join("model.toml").exists());
    let check = isoverify(&["check", case.to_str().unwrap()]);
    assert_exit(&check, 0);
}

#[test]
fn a_p95_constraint_is_the_uncertainty_commands_p95_of_the_optimised_design() {
    // Common random numbers: the p95 the optimiser constrains is drawn exactly as
    // `isoverify uncertainty` draws it, so the optimised model's own study reports p95 = 20 Hz
    // for mode 1, the constraint's bound, while the nominal design sits below it.
    let text = format!(
        "{}\n[uncertainty]\nsamples = 200\nseed = 3\noutputs = [\"frequency.mode.1\"]\n\
         [[uncertainty.parameter]]\ntarget = \"isolator.*.stiffness\"\ndistribution = \"uniform\"\ntolerance = 0.15\n\
         [optimise]\nmax_evaluations = 300\n\
         [[optimise.variable]]\nname = \"k\"\nkind = \"stiffness\"\nisolators = [\"I\", \"II\", \"III\", \"IV\"]\nrange = [0.5, 3.0]\n\
         [[optimise.objective]]\nkind = \"frequency\"\nmode = 1\nsense = \"maximize\"\n\
         [[optimise.constraint]]\nkind = \"frequency\"\nmode = 1\nat_most_hz = 20.0\nstatistic = \"p95\"\n",
        vane_text()
    );
    let json = run_json("p95", &text, 0);
    let c = &json["constraints"][0];
    assert!(c["relative_margin"].as_f64().unwrap().abs() < 1e-6, "{c}");
    assert_eq!(c["item"], "mode 1 (p95)");
    let dir = temp_dir("p95-out");
    let model = temp_model("p95-again", &text);
    let out = isoverify(&[
        "optimise",
        model.to_str().unwrap(),
        "-o",
        dir.to_str().unwrap(),
    ]);
    assert_exit(&out, 0);
    let study = isoverify(&[
        "uncertainty",
        dir.join("model.toml").to_str().unwrap(),
        "--json",
    ]);
    assert_exit(&study, 0);
    let study: Value = serde_json::from_str(&stdout(&study)).unwrap();
    let o = study["outputs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["name"] == "frequency.mode.1")
        .unwrap();
    let p95 = o["p95"].as_f64().unwrap();
    assert!(
        rel(p95, 20.0) < 1e-6,
        "the optimised design's p95 is {p95} Hz"
    );
    assert!(o["nominal"].as_f64().unwrap() < 20.0 * 0.99);
}

/// The optimised model file is the optimised design: loaded again, its modes are the
/// frequencies the search reports. With rotational rates on the mounts (CBUSH K4–K6), which
/// the scale multiplies with the translational ones and the file must carry.
#[test]
fn the_optimised_model_file_reproduces_the_optimised_frequencies() {
    let text = vane_text().replace(
        "stiffness = { axial = 4027.92, radial = 4027.92 }",
        "stiffness = { axial = 4027.92, radial = 4027.92, rp = 2.0e8, rq = 1.0e8, rr = 1.0e8 }",
    );
    let text = format!(
        "{text}\n[optimise]\nmax_evaluations = 300\n\
         [[optimise.variable]]\nname = \"k\"\nkind = \"stiffness\"\nisolators = [\"I\", \"II\", \"III\", \"IV\"]\nrange = [0.2, 5.0]\n\
         [[optimise.objective]]\nkind = \"frequency\"\nmode = 1\ntarget_hz = 21.5\n"
    );
    let (model, out_dir, json) = optimised("optimised-file", &text, 0);
    let s = json["variables"][0]["value"].as_f64().unwrap();
    let written = std::fs::read_to_string(out_dir.join("model.toml")).unwrap();
    assert!(written.contains("rp = "), "{written}");
    let out = isoverify(&[
        "modes",
        out_dir.join("model.toml").to_str().unwrap(),
        "--json",
    ]);
    assert_exit(&out, 0);
    let modes: Value = serde_json::from_str(&stdout(&out)).unwrap();
    let before = isoverify(&["modes", model.to_str().unwrap(), "--json"]);
    let before: Value = serde_json::from_str(&stdout(&before)).unwrap();
    for i in 0..6 {
        let f = modes["modes"][i]["frequency_hz"].as_f64().unwrap();
        let reported = json["frequencies_hz"][i].as_f64().unwrap();
        assert!(
            rel(f, reported) < 1e-12,
            "mode {}: {f} against {reported}",
            i + 1
        );
        // Every rate scaled by s, so every frequency by √s, the rotational modes included.
        let f0 = before["modes"][i]["frequency_hz"].as_f64().unwrap();
        assert!(rel(f / f0, s.sqrt()) < 1e-9, "mode {}", i + 1);
    }
}

/// The optimised model is the user's file edited, not rewritten: its comments and layout stay,
/// and isolator keys the search does not touch (a shock rating) carry over to the new tables.
#[test]
fn the_optimised_model_keeps_the_users_comments_and_ratings() {
    let text = vane_text()
        .replacen(
            "[body]",
            "# The box as weighed on 3 March: the analyst's note.\n[body]",
            1,
        )
        .replace(
            "stiffness = { axial = 4027.92, radial = 4027.92 }",
            "stiffness = { axial = 4027.92, radial = 4027.92 }\nrated_load = { p = 400.0, q = 250.0, r = 250.0 }",
        );
    let text = format!(
        "{text}\n[optimise]\nmax_evaluations = 60\n\
         [[optimise.variable]]\nname = \"k\"\nkind = \"stiffness\"\nisolators = [\"I\", \"II\", \"III\", \"IV\"]\nrange = [0.2, 5.0]\n\
         [[optimise.objective]]\nkind = \"frequency\"\nmode = 1\ntarget_hz = 21.5\n"
    );
    let (_, out_dir, _) = optimised("optimised-comments", &text, 0);
    let written = std::fs::read_to_string(out_dir.join("model.toml")).unwrap();
    assert!(
        written.contains("# The box as weighed on 3 March: the analyst's note.\n[body]"),
        "{written}"
    );
    assert_eq!(
        written
            .matches("rated_load = { p = 400.0, q = 250.0, r = 250.0 }")
            .count(),
        4,
        "{written}"
    );
    assert!(
        !written
            .lines()
            .any(|l| l.starts_with("[optimise") || l.starts_with("[[optimise")),
        "{written}"
    );
    let reloaded = isoverify::model::Model::load(&out_dir.join("model.toml")).unwrap();
    assert_eq!(
        reloaded.isolators[0].rated_load,
        Some([400.0, 250.0, 250.0])
    );
}

/// `--verify` with a solver that cannot be started is refused before the search runs: exit 2,
/// the message names --exe and the variable, and the output directory is never created.
#[test]
fn optimise_verify_refuses_a_missing_solver_before_writing() {
    let model = temp_model(
        "verify-missing",
        &four_mounts(100.0, 80.0, 40.0, 100.0, 0.4, TILT),
    );
    let dir = temp_dir("verify-missing-out").join("never");
    let out = isoverify(&[
        "optimise",
        model.to_str().unwrap(),
        "-o",
        dir.to_str().unwrap(),
        "--verify",
        "mystran",
        "--exe",
        "/nonexistent/mystran",
    ]);
    assert_exit(&out, 2);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--exe PATH") && err.contains("ISOVERIFY_MYSTRAN"),
        "{err}"
    );
    assert!(!dir.exists(), "optimise wrote {}", dir.display());
}

#[test]
fn the_readme_example_says_its_start_broke_the_band_and_prints_margins_in_the_users_units() {
    // The paper's box starts with mode 1 at 14.99768 Hz (SPEC §9), below the 15–60 Hz band:
    // (15 − 14.99768)/15 = 0.01548 % short, so the optimum's higher RMS is no regression.
    let out_dir = temp_dir("optimise-readme-example");
    let json = optimise_json(
        &common::fixture("vane1958-optimise/model.toml"),
        &out_dir,
        0,
    );
    let notes = json["notes"].to_string();
    assert!(
        notes.contains("mode 1 is 14.9977 Hz against 15 to 60 Hz, 0.01548 % short"),
        "{notes}"
    );
    assert!(notes.contains("worse after") && notes.contains("the start was infeasible"));
    assert_eq!(json["constraints"][0]["unit"], "Hz");
    assert_eq!(json["constraints"][2]["unit"], "mm");
    assert_eq!(json["constraints"][3]["unit"], "N");
    let report = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    // The decoupling constraint ends on its limit: −2.2e-16 is round-off, not a violation.
    assert_eq!(json["constraints"][1]["met"], true);
    assert!(report.contains("| 0 (at the limit) |"), "{report}");
    assert!(
        !report.contains("-0.0000") && !report.contains("-0 "),
        "{report}"
    );
    // The RMS objective in g (the ASD is in g²/Hz): the JSON's mm/s² over 9806.65.
    let before_g = json["objectives"][0]["before"].as_f64().unwrap() / 9806.65;
    assert!(
        report.contains(&format!("| — | {before_g:.5} |")),
        "{before_g} {report}"
    );
    // A tilt in degrees to six figures, not seventeen.
    let tilt = json["variables"][1]["value"].as_f64().unwrap();
    assert!(
        report.contains(&format!("| tilt | tilt | 0° | {tilt:.4}° |")),
        "{report}"
    );
}
