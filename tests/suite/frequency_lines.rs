//! The FE run's frequency lines judged against the model's own grid: NASTRAN-95 run on the
//! paper's random deck with its FREQ1 every 1 Hz (the model's grid) and every 20 Hz, where the
//! half-power bands 2ζf at 15–26 Hz are 1.5–2.6 Hz wide. Both sides evaluated on the coarse lines
//! would miss the peaks together and agree; on the model's grid the RMS checks show the
//! difference and `fe-frequency-lines` names what is missing.

use crate::common;
use common::*;
use isoverify::nastran::run::run_nastran95;
use std::time::Duration;

const DECK: &str = "vane1958/nastran95/model_nastran95_random_flat-z.inp";
/// The stored deck's FREQ1: 10 Hz, step 1 Hz, 1990 steps (the model's [frequencies]).
const FAITHFUL: &str = "FREQ1*                20             10.              1.            1990";
/// The same band every 20 Hz: 10, 30, …, 1990 Hz.
const COARSE: &str = "FREQ1*                20             10.             20.              99";

/// `compare` of the paper's model with NASTRAN-95 run on `freq1`, as JSON.
fn compare_with(name: &str, freq1: &str) -> Option<(i32, serde_json::Value)> {
    let exe = skip::env_path(
        "ISOVERIFY_NASTRAN95",
        "frequency_lines",
        "`.ci/run` installs it and sets the variable",
    )?;
    let deck = fixture_text(DECK);
    assert!(deck.contains(FAITHFUL), "the stored deck's FREQ1 changed");
    let dir = temp_dir(&format!("frequency-lines-{name}"));
    let path = dir.join(format!("{name}.inp"));
    std::fs::write(&path, deck.replace(FAITHFUL, freq1)).unwrap();
    let run = run_nastran95(&exe, None, &path, Duration::from_secs(300)).unwrap();
    let out = isoverify(&[
        "compare",
        fixture("vane1958/model.toml").to_str().unwrap(),
        run.output.to_str().unwrap(),
        "--json",
    ]);
    let json = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!("{e}: {}\n{}", stdout(&out), stderr(&out));
    });
    Some((out.status.code().unwrap(), json))
}

fn checks<'a>(v: &'a serde_json::Value, kind: &str) -> Vec<&'a serde_json::Value> {
    v["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["kind"] == kind)
        .collect()
}

/// The RMS delta of the CG's T3 `quantity`, in per cent.
fn rms_delta(v: &serde_json::Value, quantity: &str) -> f64 {
    v["rms"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["point"] == "cg" && r["quantity"] == quantity && r["component"] == "T3")
        .unwrap()["delta_pct"]
        .as_f64()
        .unwrap()
}

#[test]
fn coarse_lines_fail_and_the_model_grid_passes() {
    let Some((code, faithful)) = compare_with("faithful", FAITHFUL) else {
        return;
    };
    assert_eq!(code, 0, "{faithful:#}");
    let lines = checks(&faithful, "fe-frequency-lines");
    assert_eq!(lines.len(), 1);
    assert_eq!(lines[0]["pass"], true);
    assert!(
        lines[0]["subject"]
            .as_str()
            .unwrap()
            .contains("0 of 1991 model lines")
    );

    let Some((code, coarse)) = compare_with("coarse", COARSE) else {
        return;
    };
    assert_eq!(code, 1);
    let lines = checks(&coarse, "fe-frequency-lines");
    assert_eq!(lines[0]["pass"], false);
    // 100 of the model's 1991 lines are FE lines; the other 1891 are not.
    assert!((lines[0]["value"].as_f64().unwrap() - 100.0 * 1891.0 / 1991.0).abs() < 1e-9);
    let subject = lines[0]["subject"].as_str().unwrap();
    assert!(
        subject.contains("1891 of 1991 model lines")
            && subject.contains("(FE lines 10–1990 Hz)")
            && subject.contains(
                "FE lines 10 and 30 Hz, spacing 20.0000 Hz against the model's 1.0000 Hz"
            ),
        "{subject}"
    );
    // The coarse lines step over the 15 Hz triple root and the 22–26 Hz modes: NASTRAN-95's
    // RMS over 10, 30, 50 Hz (1.407962 mm, 88.7905 mm/s, 5779.323 mm/s²) misses the peaks the
    // model's 1 Hz grid holds (1.774273, 159.5860, 14778.50: SPEC §5).
    for (quantity, delta_pct) in [
        ("displacement", -20.6457),
        ("velocity", -44.3620),
        ("acceleration", -60.8937),
    ] {
        let d = rms_delta(&coarse, quantity);
        assert!((d - delta_pct).abs() < 1e-3, "{quantity}: {d} %");
    }
    // On its own lines the FE PSD agrees point by point: both sides miss the peaks together,
    // which is why the RMS is not taken there.
    let psd = checks(&coarse, "psd");
    assert!(
        !psd.is_empty() && psd.iter().all(|c| c["pass"] == true),
        "{psd:#?}"
    );
    assert!(
        checks(&coarse, "rms")
            .iter()
            .any(|c| c["pass"] == false && c["subject"] == "flat-z: cg displacement T3")
    );
}
