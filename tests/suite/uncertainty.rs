//! `isoverify uncertainty`: Monte Carlo statistics against an independent calculation, Sobol
//! indices that can be derived, byte-identical results on any number of threads, and refusals
//! that name the key.

use crate::common;
use common::*;
use serde_json::Value;

/// The paper's case (four identical isolators placed symmetrically about the CG) with an
/// uncertainty section appended.
fn vane_with(name: &str, section: &str) -> std::path::PathBuf {
    temp_model(name, &format!("{}\n{section}", vane_text()))
}

fn json_of(args: &[&str]) -> Value {
    let out = isoverify(args);
    assert_exit(&out, 0);
    serde_json::from_str(&stdout(&out)).expect("JSON")
}

fn output<'a>(json: &'a Value, name: &str) -> &'a Value {
    json["outputs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["name"] == name)
        .unwrap_or_else(|| panic!("no output {name}"))
}

const SHARED_SCALE: &str = r#"
[uncertainty]
samples = 3000
seed = 3
outputs = ["frequency.mode.1", "frequency.mode.6", "frequency.tracked.4"]
[[uncertainty.parameter]]
target = "isolator.*.stiffness"
distribution = "uniform"
tolerance = 0.15
shared = true
"#;

/// One stiffness factor s for all four isolators scales K, so every frequency is f0·√s and the
/// mode shapes do not change. Check each sample against f0·√s from its own draw, the statistics
/// against the same values summarised here, and the mean against the analytic
/// E[√s] = (2/3)(b^1.5 − a^1.5)/(b − a) for s ~ U(a, b) within four standard errors.
#[test]
fn monte_carlo_matches_the_square_root_of_a_shared_stiffness_factor() {
    let model = vane_with("mc-shared", SHARED_SCALE);
    let csv = model.with_file_name("samples.csv");
    let json = json_of(&[
        "uncertainty",
        model.to_str().unwrap(),
        "--json",
        "--samples-csv",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(json["samples"], 3000);
    assert_eq!(json["seed"], 3);
    assert_eq!(json["parameters"][0]["parameter"], "isolator.*.stiffness");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "sample,isolator.*.stiffness,frequency.mode.1,frequency.mode.6,frequency.tracked.4"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 3000);
    for (name, column) in [
        ("frequency.mode.1", 2),
        ("frequency.mode.6", 3),
        ("frequency.tracked.4", 4),
    ] {
        let o = output(&json, name);
        let f0 = o["nominal"].as_f64().unwrap();
        let mut values: Vec<f64> = rows.iter().map(|r| f0 * r[1].sqrt()).collect();
        for (r, v) in rows.iter().zip(&values) {
            assert!(rel(r[column], *v) < 1e-9, "{name}: {} vs {v}", r[column]);
            assert!(r[1] >= 0.85 && r[1] <= 1.15);
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let std = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        values.sort_by(f64::total_cmp);
        // Type-7 percentile: (n − 1)·0.95 = 2849.05.
        let p95 = values[2849] + 0.05 * (values[2850] - values[2849]);
        for (key, expected) in [("mean", mean), ("std", std), ("p95", p95)] {
            let got = o[key].as_f64().unwrap();
            assert!(
                rel(got, expected) < 1e-9,
                "{name} {key}: {got} vs {expected}"
            );
        }
        let (a, b) = (0.85f64, 1.15f64);
        let analytic = f0 * 2.0 / 3.0 * (b.powf(1.5) - a.powf(1.5)) / (b - a);
        let standard_error = std / n.sqrt();
        assert!(
            (mean - analytic).abs() < 4.0 * standard_error,
            "{name}: mean {mean} vs analytic {analytic} (se {standard_error})"
        );
        // The analytic spread: Var √s = E[s] − E[√s]² for s ~ U(a, b).
        let analytic_std = f0 * (1.0 - (analytic / f0).powi(2)).sqrt();
        assert!(
            rel(std, analytic_std) < 0.05,
            "{name}: std {std} vs {analytic_std}"
        );
    }
}

/// With the stiffness factor shared and the modal damping ratio also uncertain, a frequency
/// depends on the stiffness alone: S = ST = 1 for the stiffness, 0 for the damping (the Jansen
/// total exactly 0, since f(A) and f(AB_damping) have the same stiffness).
#[test]
fn sobol_gives_all_the_variance_of_a_frequency_to_the_stiffness() {
    let model = vane_with(
        "sobol-scale",
        r#"
[uncertainty]
samples = 2048
seed = 9
method = "sobol"
outputs = ["frequency.mode.4", "rms.flat-z.cg.acceleration.T3"]
[[uncertainty.parameter]]
target = "isolator.*.stiffness"
distribution = "uniform"
tolerance = 0.15
shared = true
[[uncertainty.parameter]]
target = "damping.modal_ratio"
distribution = "uniform"
tolerance = 0.3
"#,
    );
    let json = json_of(&["uncertainty", model.to_str().unwrap(), "--json"]);
    assert_eq!(json["method"], "sobol");
    assert_eq!(json["runs"], 2048 * 4);
    let index = |output: &str, parameter: &str| -> Value {
        json["sensitivity"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["output"] == output && s["parameter"] == parameter)
            .unwrap()
            .clone()
    };
    let k = index("frequency.mode.4", "isolator.*.stiffness");
    assert_eq!(k["kind"], "frequency");
    assert_eq!(k["mode"], 4);
    for key in ["first_order", "total"] {
        let v = k[key].as_f64().unwrap();
        assert!((v - 1.0).abs() < 0.02, "stiffness {key} = {v}");
    }
    let ci = k["first_order_ci"].as_array().unwrap();
    assert!(ci[0].as_f64().unwrap() < 1.02 && ci[1].as_f64().unwrap() > 0.98);
    let z = index("frequency.mode.4", "damping.modal_ratio");
    assert_eq!(z["total"].as_f64().unwrap(), 0.0);
    assert!(z["first_order"].as_f64().unwrap().abs() < 0.02);
    // The CG acceleration depends on both: the indices of each lie inside [0, 1] and the
    // damping's total is far from zero (RMS ∝ √Q of the dominant mode).
    let a = index("rms.flat-z.cg.acceleration.T3", "damping.modal_ratio");
    assert_eq!(a["kind"], "rms");
    assert_eq!(a["excitation"], "flat-z");
    assert_eq!(a["point"], "cg");
    assert_eq!(a["quantity"], "acceleration");
    assert_eq!(a["component"], "T3");
    let t = a["total"].as_f64().unwrap();
    assert!(t > 0.3 && t < 1.0, "damping total {t}");
}

/// The random numbers depend on (seed, run index) only: 1 and 16 threads give the same bytes.
#[test]
fn one_and_sixteen_threads_give_byte_identical_json() {
    for (name, method) in [("threads-mc", "monte-carlo"), ("threads-sobol", "sobol")] {
        let model = vane_with(
            name,
            &format!(
                r#"
[uncertainty]
samples = 300
seed = 21
method = "{method}"
[[uncertainty.parameter]]
target = "isolator.*.stiffness"
distribution = "normal"
cov = 0.1
[[uncertainty.parameter]]
target = "body.cg.x"
distribution = "triangular"
tolerance = 20.0
[[uncertainty.limit]]
output = "frequency.mode.1"
below = 14.5
"#
            ),
        );
        let path = model.to_str().unwrap();
        let run = |threads: &str| {
            let out = isoverify(&["uncertainty", path, "--json", "--threads", threads]);
            assert_exit(&out, 0);
            out.stdout
        };
        let one = run("1");
        assert_eq!(one, run("16"), "{method}");
        let json: Value = serde_json::from_slice(&one).unwrap();
        // Four isolators drawn apart: four stiffness variables and the CG shift.
        assert_eq!(json["parameters"].as_array().unwrap().len(), 5);
        assert_eq!(json["parameters"][1]["parameter"], "isolator.II.stiffness");
        let limit = &json["limits"][0];
        let p = limit["probability"].as_f64().unwrap();
        let ci = limit["ci95"].as_array().unwrap();
        assert!(ci[0].as_f64().unwrap() <= p && p <= ci[1].as_f64().unwrap());
        // Another seed, other numbers.
        let other = isoverify(&["uncertainty", path, "--json", "--seed", "22"]);
        assert_ne!(one, other.stdout);
    }
}

/// Every refusal exits 2 and names the key.
#[test]
fn refusals_name_the_key() {
    let parameter = |body: &str| format!("[uncertainty]\n[[uncertainty.parameter]]\n{body}\n");
    for (case, section, key) in [
        (
            "unknown-target",
            parameter("target = \"isolator.*.stifness\"\ndistribution = \"normal\"\ncov = 0.1"),
            "uncertainty.parameter[0].target",
        ),
        (
            "unknown-isolator",
            parameter("target = \"isolator.V.stiffness\"\ndistribution = \"normal\"\ncov = 0.1"),
            "uncertainty.parameter[0].target",
        ),
        (
            "cov-zero",
            parameter("target = \"body.mass\"\ndistribution = \"normal\"\ncov = 0.0"),
            "uncertainty.parameter[0].cov",
        ),
        (
            "cov-negative",
            parameter("target = \"body.mass\"\ndistribution = \"lognormal\"\ncov = -0.1"),
            "uncertainty.parameter[0].cov",
        ),
        (
            "stiffness-can-reach-zero",
            parameter("target = \"isolator.*.stiffness\"\ndistribution = \"normal\"\ncov = 0.3"),
            "uncertainty.parameter[0].cov",
        ),
        (
            "tolerance-too-wide",
            parameter(
                "target = \"isolator.I.stiffness.p\"\ndistribution = \"uniform\"\ntolerance = 1.2",
            ),
            "uncertainty.parameter[0].tolerance",
        ),
        (
            "truncation-below-zero",
            parameter(
                "target = \"body.mass\"\ndistribution = \"normal\"\ncov = 0.3\ntruncate = [-0.1, 2.0]",
            ),
            "uncertainty.parameter[0].truncate",
        ),
        (
            "lognormal-position",
            parameter("target = \"body.cg.z\"\ndistribution = \"lognormal\"\ncov = 0.1"),
            "uncertainty.parameter[0].distribution",
        ),
        (
            "cov-on-position",
            parameter("target = \"body.cg.z\"\ndistribution = \"normal\"\ncov = 0.1"),
            "uncertainty.parameter[0].cov",
        ),
        (
            "no-dampers",
            parameter(
                "target = \"isolator.*.damping\"\ndistribution = \"uniform\"\ntolerance = 0.1",
            ),
            "uncertainty.parameter[0].target",
        ),
        (
            "unknown-distribution",
            parameter("target = \"body.mass\"\ndistribution = \"gaussian\"\ncov = 0.1"),
            "uncertainty.parameter[0].distribution",
        ),
        (
            "unknown-output",
            parameter("target = \"body.mass\"\ndistribution = \"normal\"\ncov = 0.1").replace(
                "[uncertainty]\n",
                "[uncertainty]\noutputs = [\"frequency.mode.9\"]\n",
            ),
            "uncertainty.outputs[0]",
        ),
        (
            "unknown-key",
            "[uncertainty]\nsamplez = 10\n".to_string(),
            "samplez",
        ),
        ("no-section", String::new(), "uncertainty"),
    ] {
        let model = vane_with(&format!("refuse-{case}"), &section);
        let out = isoverify(&["uncertainty", model.to_str().unwrap(), "--json"]);
        assert_exit(&out, 2);
        assert!(stdout(&out).is_empty(), "{case}: nothing on stdout");
        assert!(
            stderr(&out).contains(key),
            "{case}: expected the key {key} in: {}",
            stderr(&out)
        );
    }
}
