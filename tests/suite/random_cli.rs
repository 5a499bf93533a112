//! `isoverify random` end to end: JSON names and values, the PSD CSV files, and every refusal
//! (exit 2, a message naming the key).

use crate::common;
use common::*;

fn model_path(name: &str, from: &str, to: &str) -> String {
    let text = vane_text();
    assert!(
        text.contains(from),
        "the fixture no longer contains {from:?}"
    );
    temp_model(name, &text.replacen(from, to, 1))
        .to_str()
        .unwrap()
        .to_string()
}

#[test]
fn json_names_and_the_paper_figure() {
    let out = isoverify(&[
        "random",
        fixture("vane1958/model.toml").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert!(json["model"]["sha256"].is_string());
    let responses = json["responses"].as_array().unwrap();
    // CG: 3 quantities × 6 components; 4 isolators × (deflection + force) × 3 axes.
    assert_eq!(responses.len(), 18 + 4 * 6);
    let a = responses
        .iter()
        .find(|r| r["point"] == "cg" && r["quantity"] == "acceleration" && r["component"] == "T3")
        .unwrap();
    assert_eq!(a["excitation"], "flat-z");
    assert_eq!(a["units"], "mm/s^2");
    assert!(rel(a["rms"].as_f64().unwrap(), 14778.50) < 1e-5);
    for key in ["rms_exact", "n0_hz", "three_sigma"] {
        assert!(a[key].as_f64().unwrap() > 0.0, "{key}");
    }
    let force = responses
        .iter()
        .find(|r| r["point"] == "isolator:I" && r["quantity"] == "force")
        .unwrap();
    assert_eq!(
        (force["component"].as_str(), force["units"].as_str()),
        (Some("p"), Some("N"))
    );
    assert!(responses.iter().any(|r| r["point"] == "isolator:IV"
        && r["quantity"] == "deflection"
        && r["component"] == "r"));
    assert_eq!(json["grid"]["points"], 1991);
    assert!(json["miles"][0]["grms"].as_f64().unwrap() > 1.5);
    assert!(stderr(&out).contains("half-power band"));
}

#[test]
fn psd_csv_is_complete_and_deterministic() {
    let dir = temp_dir("random-csv");
    let csv = dir.join("psd");
    let model = fixture("inclined/model.toml");
    let run = || {
        let out = isoverify(&[
            "random",
            model.to_str().unwrap(),
            "--psd-csv",
            csv.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        let mut files: Vec<_> = std::fs::read_dir(&csv)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        files.sort();
        assert_eq!(
            files,
            ["jet-oblique.csv", "jet-z.csv"],
            "one file per excitation, no leftovers"
        );
        std::fs::read(csv.join("jet-z.csv")).unwrap()
    };
    let first = run();
    assert_eq!(first, run(), "byte-identical on a second run");
    let text = String::from_utf8(first).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1 + 3991);
    let header: Vec<&str> = lines[0].split(',').collect();
    // 18 CG + 2 points × 9 + 4 isolators × 6 curves.
    assert_eq!(header.len(), 1 + 18 + 18 + 24);
    assert_eq!(header[0], "frequency_hz");
    assert_eq!(header[1], "cg/displacement/T1 [mm^2/Hz]");
    assert!(header.contains(&"connector/acceleration/T3 [(mm/s^2)^2/Hz]"));
    assert!(header.contains(&"isolator:RR/force/q [N^2/Hz]"));
    let row: Vec<f64> = lines[1].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(row[0], 5.0);
    assert_eq!(row.len(), header.len());
}

#[test]
fn psd_csv_into_a_file_is_refused() {
    let dir = temp_dir("random-csv-file");
    let blocker = dir.join("not-a-dir");
    std::fs::write(&blocker, "x").unwrap();
    let out = isoverify(&[
        "random",
        fixture("vane1958/model.toml").to_str().unwrap(),
        "--psd-csv",
        blocker.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("not-a-dir"), "{}", stderr(&out));
}

/// `random` on the paper's model with `from` replaced by `to`: exit 2 naming `key`, saying `why`.
fn refused(name: &str, from: &str, to: &str, key: &str, why: &str) {
    let path = model_path(name, from, to);
    let out = isoverify(&["random", &path]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{name}: {err}");
    assert!(err.contains(&path), "{name}: names the file: {err}");
    assert!(err.contains(key), "{name}: names {key:?}: {err}");
    assert!(err.contains(why), "{name}: says {why:?}: {err}");
    assert!(out.stdout.is_empty(), "{name}: nothing on stdout");
}

#[test]
fn asd_frequencies_not_increasing() {
    refused(
        "r-order",
        "points = [[1.0, 0.01], [2000.0, 0.01]]",
        "points = [[1.0, 0.01], [1.0, 0.01], [2000.0, 0.01]]",
        "excitation.flat-z.asd.points[1]",
        "strictly increase",
    );
}

#[test]
fn asd_level_not_positive() {
    refused(
        "r-level",
        "points = [[1.0, 0.01], [2000.0, 0.01]]",
        "points = [[1.0, 0.01], [2000.0, 0.0]]",
        "excitation.flat-z.asd.points[1] level",
        "expected a number > 0",
    );
}

#[test]
fn zero_step() {
    refused(
        "r-step",
        "step = 1.0",
        "step = 0.0",
        "frequencies.step",
        "expected a number > 0",
    );
}

#[test]
fn zero_direction() {
    refused(
        "r-dir",
        "direction = [0.0, 0.0, 1.0]",
        "direction = [0.0, 0.0, 0.0]",
        "excitation.flat-z.direction",
        "zero-length",
    );
}

#[test]
fn grid_outside_the_table() {
    refused(
        "r-outside",
        "start = 10.0",
        "start = 0.5",
        "excitation.flat-z.asd",
        "extend the table",
    );
}

#[test]
fn no_damping() {
    refused(
        "r-undamped",
        "[damping]\nmodal_ratio = 0.05\n",
        "",
        "damping",
        "has no damping",
    );
}

#[test]
fn no_excitation() {
    let text = vane_text();
    let start = text.find("# Paper Table 8").unwrap();
    let end = text.find("[frequencies]").unwrap();
    let path = temp_model("r-noexc", &format!("{}{}", &text[..start], &text[end..]));
    let out = isoverify(&["random", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains(": excitation: missing"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn loglog_rule_is_used_when_asked() {
    let path = model_path(
        "r-loglog",
        "[frequencies]",
        "[random]\nrms_rule = \"loglog\"\n\n[frequencies]",
    );
    let out = isoverify(&["random", &path, "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(json["rms_rule"], "loglog");
    let a = json["responses"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["point"] == "cg" && r["quantity"] == "acceleration" && r["component"] == "T3")
        .unwrap();
    // A power law through two points lies below their chord wherever it falls off (or rises
    // faster than linearly), so on this coarse grid log-log integration gives less than the
    // trapezoid's 14778.50, a few percent across the resonance.
    let rms = a["rms"].as_f64().unwrap();
    assert!(rms < 14778.50 && rel(rms, 14778.50) < 0.05, "{rms}");
}
