//! `correlate` on shaker runs synthesised from the model itself: the paper's case (Vane 1958)
//! driven along z, the response written as UFF 58 with pyuff (tests/synth_shaker.py) with 0.5 dB
//! of scatter and a 1e-7 g²/Hz floor. The noise-only run must pass; a run of a box whose
//! isolators are 25 % stiffer axially must fail on the right channel and check.

use crate::common;

use common::command::run_ok;
use common::{assert_exit, fixture, isoverify, temp_dir};
use serde_json::Value;
use std::path::Path;

fn correlate(plan: &Path, extra: &[&str]) -> (std::process::Output, Value) {
    common::correlate_json(&fixture("vane1958/model.toml"), plan, extra)
}

fn failing(j: &Value) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for ch in j["channels"].as_array().unwrap() {
        for k in ch["checks"].as_array().unwrap() {
            if k["pass"] == false {
                out.push((
                    ch["name"].as_str().unwrap().to_string(),
                    k["kind"].as_str().unwrap().to_string(),
                ));
            }
        }
    }
    out
}

fn assert_fails(failed: &[(String, String)], channel: &str, check: &str) {
    assert!(
        failed.contains(&(channel.to_string(), check.to_string())),
        "{channel} {check} not among the failures {failed:?}"
    );
}

/// The stored worked example (fixtures/shaker-test, made by tests/synth_shaker.py): the
/// noise-only run passes with figures close to the model's own.
#[test]
fn worked_example_noise_only_passes() {
    let (out, j) = correlate(&fixture("shaker-test/plan.toml"), &[]);
    assert_exit(&out, 0);
    assert_eq!(j["verdict"], "pass");
    let ch = &j["channels"][0];
    for key in [
        "point",
        "component",
        "quantity",
        "kind",
        "peak_hz_test",
        "peak_hz_analysis",
        "grms_test",
        "grms_analysis",
        "frac",
        "checks",
    ] {
        assert!(!ch[key].is_null(), "{key} missing");
    }
    // Absolute acceleration transmissibility of a 14.998 Hz mode at ζ = 0.05 peaks at
    // r = f/fn = sqrt(sqrt(1 + 8ζ²) − 1)/(2ζ) with T² = (1 + (2ζr)²)/((1 − r²)² + (2ζr)²).
    let zeta: f64 = 0.05;
    let r = ((1.0 + 8.0 * zeta * zeta).sqrt() - 1.0).sqrt() / (2.0 * zeta);
    let t = ((1.0 + (2.0 * zeta * r).powi(2)) / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)))
        .sqrt();
    let fp = ch["peak_hz_analysis"].as_f64().unwrap();
    let q = ch["q_analysis"].as_f64().unwrap();
    // On 1 Hz lines the parabola finds the peak within 0.3 % and its height within 1 %.
    assert!(
        (fp / (14.99768 * r) - 1.0).abs() < 3e-3,
        "{fp} vs {}",
        14.99768 * r
    );
    assert!((q / t - 1.0).abs() < 0.01, "{q} vs {t}");
    // The measured input: 0.01 g²/Hz over 10–2000 Hz is sqrt(0.01 · 1990) = 4.461 g; its
    // 0.5 dB scatter moves it by well under 1 %.
    let grms_input = j["controls"][0]["grms"].as_f64().unwrap();
    assert!(
        (grms_input / (0.01f64 * 1990.0).sqrt() - 1.0).abs() < 0.01,
        "{grms_input}"
    );
    // Noise only: the RMS within 0.2 dB, FRAC near 1, the 1e-7 g²/Hz floor found.
    assert!(
        ch["grms_db"].as_f64().unwrap().abs() < 0.2,
        "{}",
        ch["grms_db"]
    );
    assert!(ch["frac"].as_f64().unwrap() > 0.99);
    let floor = ch["noise_floor"].as_f64().unwrap();
    assert!((0.9e-7..1.3e-7).contains(&floor), "{floor}");
    // The third column: NASTRAN-95's transfer function (its PSD over the flat 0.01 g²/Hz it was
    // run with) under the measured input gives the native figures to the print's 5 digits.
    let fe = &ch["fe"];
    assert_eq!(fe["grid"], 1);
    let (fe_grms, grms) = (
        fe["grms"].as_f64().unwrap(),
        ch["grms_analysis"].as_f64().unwrap(),
    );
    assert!((fe_grms / grms - 1.0).abs() < 1e-4, "{fe_grms} vs {grms}");
    assert!((fe["peak_hz"].as_f64().unwrap() - fp).abs() < 1e-3);
}

#[test]
fn worked_example_stiffer_isolators_fail_on_frequency() {
    let (out, j) = correlate(&fixture("shaker-test/plan-stiff.toml"), &[]);
    assert_exit(&out, 1);
    let failed = failing(&j);
    assert_fails(&failed, "accelerometer on the box, z", "peak-frequency");
    // 25 % stiffer: the test's peak is sqrt(1.25) = 1.118 times the model's, so the model sits
    // 1 − 1/1.118 = 10.6 % low.
    let pct = j["channels"][0]["peak_pct"].as_f64().unwrap();
    assert!(
        (pct - (1.0 / 1.25f64.sqrt() - 1.0) * 100.0).abs() < 1.0,
        "{pct}"
    );
    // The same isolators, the same damping: the amplification still agrees.
    assert!(
        !failed.iter().any(|(_, k)| k == "amplification"),
        "{failed:?}"
    );
}

/// The same from scratch in CI: the harness predicts, pyuff writes the run, correlate judges it.
#[test]
fn synthesised_with_pyuff() {
    let Some(python) = common::skip::env_path(
        "ISOVERIFY_PYTHON",
        "synthesised_with_pyuff",
        "a Python with pyuff; `.ci/run` installs it",
    ) else {
        return;
    };
    let d = temp_dir("correlate-synth");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/synth_shaker.py");
    let stiff_model = d.join("stiff.toml");
    std::fs::write(
        &stiff_model,
        common::vane_text().replace("axial = 4027.92", "axial = 5034.9"),
    )
    .unwrap();
    for (name, model) in [
        ("nominal", fixture("vane1958/model.toml")),
        ("stiff", stiff_model),
    ] {
        let csv_dir = d.join(name);
        assert_exit(
            &isoverify(&[
                "random",
                model.to_str().unwrap(),
                "--psd-csv",
                csv_dir.to_str().unwrap(),
            ]),
            0,
        );
        run_ok(std::process::Command::new(&python).arg(&script).args([
            csv_dir.join("flat-z.csv").to_str().unwrap(),
            d.join(format!("{name}.uff")).to_str().unwrap(),
            "7",
            "0.5",
            "1e-7",
        ]));
        let plan = std::fs::read_to_string(fixture("shaker-test/plan.toml"))
            .unwrap()
            .replace("run1.uff", &format!("{name}.uff"))
            .replace("fe = [", "# fe = [");
        std::fs::write(d.join(format!("{name}.toml")), plan).unwrap();
    }
    let (out, j) = correlate(&d.join("nominal.toml"), &[]);
    assert_exit(&out, 0);
    assert_eq!(j["verdict"], "pass");
    let (out, j) = correlate(
        &d.join("stiff.toml"),
        &["-o", d.join("report").to_str().unwrap()],
    );
    assert_exit(&out, 1);
    let failed = failing(&j);
    assert_fails(&failed, "accelerometer on the box, z", "peak-frequency");
    assert_fails(&failed, "transmissibility box/table, z", "peak-frequency");
    // The report names every test file with its sha256.
    let md = std::fs::read_to_string(d.join("report/correlation.md")).unwrap();
    let bytes = std::fs::read(d.join("stiff.uff")).unwrap();
    assert!(md.contains(&isoverify::model::sha256_hex(&bytes)));
    assert!(
        d.join("report/correlate-01-cg-acceleration-t3.png")
            .is_file()
    );
}

#[test]
fn tolerance_file_and_bad_plans() {
    let d = temp_dir("correlate-bad");
    let tol = d.join("tol.toml");
    // A 0.01 % frequency limit cannot be met by a 1 Hz grid with scatter: exit 1.
    std::fs::write(&tol, "frequency_pct = 0.01\n").unwrap();
    let (out, j) = correlate(
        &fixture("shaker-test/plan.toml"),
        &["--tolerances", tol.to_str().unwrap()],
    );
    assert_exit(&out, 1);
    assert!(
        failing(&j).iter().all(|(_, k)| k == "peak-frequency"),
        "{:?}",
        failing(&j)
    );
    // A plan naming a point the model does not have: exit 2, the key named.
    let plan = std::fs::read_to_string(fixture("shaker-test/plan.toml"))
        .unwrap()
        .replace("point = \"cg\"", "point = \"pcb\"")
        .replace("fe = [", "# fe = [");
    let bad = d.join("plan.toml");
    std::fs::write(&bad, plan).unwrap();
    std::fs::copy(fixture("shaker-test/run1.uff"), d.join("run1.uff")).unwrap();
    let (out, _) = correlate(&bad, &[]);
    assert_exit(&out, 2);
    assert!(
        common::stderr(&out).contains("channel[1]"),
        "{}",
        common::stderr(&out)
    );
}

/// CSV in, the harness's own prediction as the "test": the correlation is exact — the same
/// input, lines and rule on both sides — so every difference is round-off.
#[test]
fn csv_of_the_model_itself_correlates_exactly() {
    let d = temp_dir("correlate-csv");
    let model = fixture("vane1958/model.toml");
    assert_exit(
        &isoverify(&[
            "random",
            model.to_str().unwrap(),
            "--psd-csv",
            d.to_str().unwrap(),
        ]),
        0,
    );
    let mut control = String::from("Frequency (Hz), Control (g²/Hz)\n");
    for f in 10..=2000 {
        control.push_str(&format!("{f}, 0.01\n"));
    }
    std::fs::write(d.join("control.csv"), control).unwrap();
    let header = std::fs::read_to_string(d.join("flat-z.csv")).unwrap();
    let header = header.lines().next().unwrap();
    let record = header
        .split(',')
        .position(|h| h == "cg/acceleration/T3 [(mm/s^2)^2/Hz]")
        .unwrap();
    let plan = format!(
        "[[control]]\nexcitation = \"flat-z\"\nfile = \"control.csv\"\n\n[[channel]]\nfile = \"flat-z.csv\"\nrecord = {record}\npoint = \"cg\"\ncomponent = \"T3\"\nkind = \"psd\"\nexcitation = \"flat-z\"\n"
    );
    std::fs::write(d.join("plan.toml"), plan).unwrap();
    let (out, j) = correlate(&d.join("plan.toml"), &[]);
    assert_exit(&out, 0);
    let ch = &j["channels"][0];
    assert_eq!(ch["peak_hz_test"], ch["peak_hz_analysis"]);
    assert!(ch["grms_db"].as_f64().unwrap().abs() < 1e-12);
    assert!((ch["frac"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    // The paper's Table 8 figure on this grid, from the test side: 14778.50 mm/s² = 1.50699 g.
    let grms = ch["grms_test"].as_f64().unwrap();
    assert!((grms * 9806.65 / 14778.50 - 1.0).abs() < 1e-5, "{grms}");
    // A cell that is not a number: exit 2 naming line and column.
    std::fs::write(
        d.join("control.csv"),
        "Frequency [Hz],Control [g^2/Hz]\n10,0.01\n11,x\n",
    )
    .unwrap();
    let (out, _) = correlate(&d.join("plan.toml"), &[]);
    assert_exit(&out, 2);
    assert!(
        common::stderr(&out).contains("control.csv: line 3, column `Control [g^2/Hz]`"),
        "{}",
        common::stderr(&out)
    );
}
