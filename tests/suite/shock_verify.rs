//! Shock pulses against NASTRAN-95 (issue 27): `deck --analysis shock`, the stored asymmetric
//! case that `check` re-judges in CI, and FE decks whose pulse is 5 % too long or whose isolator
//! is 10 % stiffer than the model failing the shock checks they should.

use crate::common::{assert_exit, fixture, isoverify, stderr, stdout, temp_dir, verify};
use crate::deck_common::solver;
use crate::static_loads::model_copy;
use isoverify::app::compare::check;
use isoverify::nastran::results::{ParseOptions, parse_file};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const G: f64 = 9806.65;

fn deck(model: &Path, dialect: &str, dir: &Path) -> std::process::Output {
    isoverify(&[
        "deck",
        &model.display().to_string(),
        "--dialect",
        dialect,
        "--analysis",
        "shock",
        "-o",
        &dir.display().to_string(),
    ])
}

#[test]
fn shock_decks_drive_the_large_mass_with_the_padded_pulse() {
    let dir = temp_dir("shock-deck");
    let model = fixture("asymmetric-shock/model.toml");
    let out = deck(&model, "nastran95", &dir);
    assert_exit(&out, 0);
    let printed = stdout(&out);
    let paths: Vec<&str> = printed.lines().collect();
    assert_eq!(paths.len(), 2, "one deck per pulse: {paths:?}");
    let n95 = std::fs::read_to_string(paths[0]).unwrap();
    for line in [
        "SOL   12,0\n",
        "TSTEP = 60\n",
        "TFL = 70\n",
        "  SET 1 = 1, 301, 400\n",
        "  ACCELERATION = 1\n",
    ] {
        assert!(n95.contains(line), "{line} in {n95}");
    }
    // The trapezoid's four knots in mm/s^2, then zero at (1068 + 1) steps of 0.25 ms: TABLED1
    // would extrapolate its last slope otherwise. Δt = 0.25 ms is the native step (the 5 ms
    // rise / 20), below T/50 = 0.6 ms and 1/(20 · 83.58 Hz) = 0.598 ms.
    for card in [
        "TLOAD1*               30              31                               0",
        "*105                 0.0             0.0            .005         39226.6",
        "*106                 .02         39226.6             .03             0.0",
        "*107              .26725             0.0            ENDT",
        "TSTEP*                60            1068           2.5-4               1",
        // The rear-left damper along p on body and base rows.
        "TF*                   70             105               1             0.0",
        "DAREA*                31             400               1           1.8+4",
    ] {
        assert!(n95.contains(card), "{card} in {n95}");
    }
    assert!((4.0 * G - 39226.6).abs() < 1e-9);
    let out = deck(&model, "msc", &dir);
    assert_exit(&out, 0);
    let msc = std::fs::read_to_string(stdout(&out).lines().next().unwrap()).unwrap();
    for line in [
        "SOL 112\n",
        "  TSTEP = 60\n",
        "  DISPLACEMENT(SORT2,PRINT,PUNCH) = 1\n",
    ] {
        assert!(msc.contains(line), "{line} in {msc}");
    }
    assert!(
        msc.contains("PBUSH*               105               K"),
        "{msc}"
    );
    assert!(msc.contains("TABLED1*              61          LINEAR          LINEAR"));
}

#[test]
fn mystran_shock_deck_is_refused_and_writes_nothing() {
    let dir = temp_dir("shock-mystran").join("out");
    let out = deck(&fixture("asymmetric-shock/model.toml"), "mystran", &dir);
    assert_exit(&out, 2);
    assert!(
        stderr(&out).contains("MYSTRAN has no transient solution"),
        "{}",
        stderr(&out)
    );
    assert!(!dir.exists());
    // A model without a pulse is refused for every dialect.
    let model = model_copy("shock-none", |t| {
        let at = t.find("[[shock]]").unwrap();
        let end = t.find("[[sustained]]").unwrap();
        format!("{}{}", &t[..at], &t[end..])
    });
    let out = deck(&model, "nastran95", &dir);
    assert_exit(&out, 2);
    assert!(stderr(&out).contains("a shock deck needs at least one [[shock]]"));
}

#[test]
fn stored_shock_case_passes_check_with_every_kind_of_shock_check() {
    let case = fixture("asymmetric-shock");
    let compared = check(&case).unwrap();
    let checks = &compared.comparison.checks;
    let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
    for c in checks.iter().filter(|c| c.kind.starts_with("shock")) {
        assert!(c.pass, "{c:?}");
        assert!(!c.unit.is_empty(), "{c:?}");
        *counts.entry(c.kind).or_default() += 1;
    }
    // Two pulses × (CG 18 + connector 9 responses + the base input); SRS of 3 + 3 absolute
    // translational accelerations and the input.
    assert_eq!(counts["shock-peak"], 56, "{counts:?}");
    assert_eq!(counts["shock-history"], 56, "{counts:?}");
    assert_eq!(counts["shock-srs"], 14, "{counts:?}");
    // A time of peak is judged only where the next peak is clear of the floor: the
    // trapezoid's plateau is not, so the base input's time is not judged.
    assert!(counts["shock-time"] < 56, "{counts:?}");
    let deltas = &compared.comparison.shock;
    let base = deltas
        .iter()
        .find(|d| d.shock == "trapezoid-z" && d.point == "base")
        .unwrap();
    assert!(!base.time_judged);
    // NASTRAN-95 averages the load over three steps: at the end of the 5 ms rise the applied
    // acceleration is low by slope·Δt/3 = (4 g / 5 ms)·0.25 ms/3 = 1/60 of the peak.
    assert!((base.history_pct - 100.0 / 60.0).abs() < 1e-3, "{base:?}");
    // The CG's relative z displacement peaks at 0.5888 mm (native) and the FE within 0.04 %.
    let z = deltas
        .iter()
        .find(|d| {
            d.shock == "trapezoid-z"
                && d.point == "cg"
                && d.quantity == "displacement"
                && d.component == "T3"
        })
        .unwrap();
    assert!((z.native_peak - 0.58883).abs() < 1e-5, "{z:?}");
    assert!(z.peak_pct.abs() < 0.05, "{z:?}");
    // The reader: three SORT2 tables of 1069 times, at the CG, the connector and the base.
    let n95 = parse_file(
        &case.join("nastran95/model_nastran95_shock_trapezoid-z.out"),
        &ParseOptions::default(),
    )
    .unwrap();
    assert_eq!(n95.transient.len(), 3);
    for t in &n95.transient {
        assert_eq!(t.times.len(), 1069, "{}", t.quantity);
        let grids: Vec<u32> = t.points.iter().map(|p| p.grid).collect();
        assert_eq!(grids, [1, 301, 400]);
    }
    let out = isoverify(&[
        "parse",
        &case
            .join("nastran95/model_nastran95_shock_table-y.out")
            .display()
            .to_string(),
        "--json",
    ]);
    assert_exit(&out, 0);
    assert!(stdout(&out).contains("\"transient\""));
}

#[test]
fn verify_shock_with_nastran95() {
    let Some(n95) = solver("ISOVERIFY_NASTRAN95", "verify_shock_with_nastran95") else {
        return;
    };
    let model = model_copy("verify-shock", str::to_string);
    let case = model.with_file_name("case");
    let out = verify(&model, "nastran95", Some("shock"), &n95, &case);
    assert_exit(&out, 0);
    assert!(stdout(&out).contains("verdict: PASS"), "{}", stdout(&out));
    let manifest = std::fs::read_to_string(case.join("manifest.toml")).unwrap();
    for pulse in ["trapezoid-z", "table-y"] {
        assert!(
            manifest.contains(&format!("shock = \"{pulse}\"")),
            "{manifest}"
        );
    }
    let out = isoverify(&["check", &case.display().to_string(), "--summary"]);
    assert_exit(&out, 0);
    // Asked by name, MYSTRAN's shock is refused before anything is written.
    let out = verify(
        &model,
        "mystran",
        Some("shock"),
        &n95,
        &model.with_file_name("mystran-case"),
    );
    assert_exit(&out, 2);
    assert!(stderr(&out).contains("--analysis shock: MYSTRAN has no transient solution"));
    assert!(!model.with_file_name("mystran-case").exists());
}

/// The failed check kinds of `compare`ing the fixture's model with `fe`, and their subjects.
fn failures(fe: &Path) -> (BTreeMap<String, usize>, Vec<String>) {
    let out = isoverify(&[
        "compare",
        &fixture("asymmetric-shock/model.toml").display().to_string(),
        &fe.display().to_string(),
        "--json",
    ]);
    assert_exit(&out, 1);
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let mut kinds = BTreeMap::new();
    let mut subjects = Vec::new();
    for c in json["checks"].as_array().unwrap() {
        if c["pass"] == false {
            *kinds
                .entry(c["kind"].as_str().unwrap().to_string())
                .or_default() += 1;
            subjects.push(format!("{} {}", c["kind"], c["subject"]));
        }
    }
    (kinds, subjects)
}

/// Writes the trapezoid's deck of `model` and runs NASTRAN-95 on it; the printed output.
fn run_trapezoid(n95: &Path, model: &Path) -> PathBuf {
    let dir = model.parent().unwrap().join("decks");
    let out = deck(model, "nastran95", &dir);
    assert_exit(&out, 0);
    let deck = dir.join("model_nastran95_shock_trapezoid-z.inp");
    let run = isoverify::nastran::run::run_nastran95(
        n95,
        None,
        &deck,
        std::time::Duration::from_secs(120),
    )
    .unwrap();
    run.output
}

#[test]
fn a_pulse_5_percent_too_long_in_the_fe_deck_fails_the_shock_checks() {
    let name = "a_pulse_5_percent_too_long_in_the_fe_deck_fails_the_shock_checks";
    let Some(n95) = solver("ISOVERIFY_NASTRAN95", name) else {
        return;
    };
    let long = model_copy("shock-long", |t| {
        t.replace(
            "duration_ms = 30.0, rise_ms = 5.0, fall_ms = 10.0",
            "duration_ms = 31.5, rise_ms = 5.25, fall_ms = 10.5",
        )
    });
    let (kinds, subjects) = failures(&run_trapezoid(&n95, &long));
    // The modes are the model's; the input's SRS rises by the velocity change's 5 % (0.42 dB)
    // at low frequency, the late peaks grow and every history departs after the pulse's end.
    assert!(!kinds.contains_key("frequency"), "{subjects:#?}");
    assert_eq!(kinds["shock-srs"], 7, "{subjects:#?}");
    assert_eq!(kinds["shock-history"], 28, "{subjects:#?}");
    assert!(kinds["shock-peak"] >= 3, "{subjects:#?}");
    assert!(
        subjects
            .iter()
            .any(|s| s.contains("shock-srs")
                && s.contains("base drive maximax SRS (worst at 2.0 Hz)")),
        "{subjects:#?}"
    );
}

#[test]
fn an_isolator_10_percent_stiffer_in_the_fe_deck_fails_the_shock_checks() {
    let name = "an_isolator_10_percent_stiffer_in_the_fe_deck_fails_the_shock_checks";
    let Some(n95) = solver("ISOVERIFY_NASTRAN95", name) else {
        return;
    };
    let stiff = model_copy("shock-stiff", |t| {
        t.replacen(
            "stiffness = { axial = 500.0, radial = 250.0 }",
            "stiffness = { axial = 550.0, radial = 275.0 }",
            1,
        )
    });
    let (kinds, subjects) = failures(&run_trapezoid(&n95, &stiff));
    // The FE modes move, and with them the responses, their timing and their SRS — but not
    // the base input, which is the model's pulse.
    assert_eq!(kinds["frequency"], 6, "{subjects:#?}");
    for kind in ["shock-peak", "shock-time", "shock-history", "shock-srs"] {
        assert!(kinds.contains_key(kind), "{kind}: {subjects:#?}");
    }
    assert!(
        subjects.iter().all(|s| !s.contains(": base ")),
        "{subjects:#?}"
    );
}

#[test]
fn a_transient_print_without_the_base_grid_fails_as_missing_results() {
    // The stored trapezoid run with grid 400's tables cut out: relative motion cannot be taken.
    let text = std::fs::read_to_string(fixture(
        "asymmetric-shock/nastran95/model_nastran95_shock_trapezoid-z.out",
    ))
    .unwrap();
    let mut kept = String::new();
    let mut base = false;
    for line in text.lines() {
        if line.contains("POINT-ID =") {
            base = line.contains("POINT-ID =     400");
        }
        if line.starts_with('1') {
            base = false;
        }
        if !base {
            kept.push_str(line);
            kept.push('\n');
        }
    }
    let dir = temp_dir("shock-no-base");
    let fe = dir.join("no_base.out");
    std::fs::write(&fe, kept).unwrap();
    let (kinds, subjects) = failures(&fe);
    assert!(kinds["fe-results"] >= 2, "{subjects:#?}");
    assert!(
        subjects
            .iter()
            .any(|s| s.contains("no DISPLACEMENT history of the base grid 400")),
        "{subjects:#?}"
    );
}

#[test]
fn compare_ties_each_run_to_the_pulse_its_file_is_named_for() {
    // Without the case's manifest: the deck's file names end with the pulse's name.
    let dir = fixture("asymmetric-shock/nastran95");
    let out = isoverify(&[
        "compare",
        &fixture("asymmetric-shock/model.toml").display().to_string(),
        &dir.join("model_nastran95_shock_table-y.out")
            .display()
            .to_string(),
        &dir.join("model_nastran95_shock_trapezoid-z.out")
            .display()
            .to_string(),
        "--json",
    ]);
    assert_exit(&out, 0);
    assert!(!stderr(&out).contains("not tied"), "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let shocks: std::collections::BTreeSet<&str> = json["shock"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["shock"].as_str().unwrap())
        .collect();
    assert_eq!(shocks, ["table-y", "trapezoid-z"].into());
}
