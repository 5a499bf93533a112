//! `verify --solver msc` reads the OP2 a PARAM,POST,-1 run writes, end to end. A stand-in
//! `nastran` prints an f06 with no results and copies an OP2 written from the native solution
//! (`op2_stand_in`): the modes run's LAMA and OUGV1; a random run's LAMA with NX's SORT1 PSD table
//! OUGPSD1 (table codes 601/610/611) and RMS table OUGRMS1 (801/810/811), or MSC's PSDF table, at
//! the frequencies and grids its deck asks for. The paper's case and the inclined case with two
//! drives and two response points.

use crate::common;
use crate::op2_stand_in;

use common::*;
use op2_stand_in::*;
use std::collections::BTreeMap;
use std::path::Path;

/// `verify --solver msc` on the paper's case without its excitation (a modes run only): the
/// case must pass, store the OP2 in its manifest, and `check` must pass on it again.
#[test]
fn verify_msc_reads_the_op2_end_to_end() {
    let dir = temp_dir("verify-msc-op2");
    let text = vane_text();
    let modes_only = &text[..text.find("[[excitation]]").unwrap()];
    let model = dir.join("model.toml");
    std::fs::write(&model, modes_only).unwrap();
    let prepared = dir.join("prepared.op2");
    std::fs::write(&prepared, modes_op2(&native_modes(&model))).unwrap();
    let stand_in = stand_in_nastran(&dir, &[("*", &prepared)]);
    let case = dir.join("case");
    let out = verify_msc(&model, &stand_in, &case);
    assert_exit(&out, 0);
    assert!(stdout(&out).contains("verdict: PASS"), "{}", stdout(&out));
    let manifest = std::fs::read_to_string(case.join("manifest.toml")).unwrap();
    assert!(manifest.contains(".op2\""), "{manifest}");
    let out = isoverify(&["check", case.to_str().unwrap()]);
    assert_exit(&out, 0);
    let text = stdout(&out);
    assert!(text.contains("verdict: PASS"), "{text}");
    // Six frequencies and six CG shapes checked from the OP2.
    assert_eq!(check_count(&text, "frequency"), 6, "{text}");
    assert_eq!(check_count(&text, "generalized-mass"), 6, "{text}");
}

/// The number of checks of one kind in `check`'s summary table.
fn check_count(summary: &str, kind: &str) -> usize {
    summary
        .lines()
        .find_map(|l| {
            let mut words = l.split_whitespace();
            (words.next() == Some(kind)).then(|| words.next().unwrap().parse().unwrap())
        })
        .unwrap_or(0)
}

/// Asserts the decks `verify` ran are those the OP2s answer (the same as `deck` wrote, but for
/// the model's path) and that the manifest stores every run's OP2.
fn assert_case_holds_the_op2s(case: &Path, runs: &[RandomRun]) {
    let without_path = |t: &str| -> String {
        t.lines()
            .filter(|l| !l.starts_with("$ model:"))
            .collect::<Vec<_>>()
            .join("\n")
    };
    let manifest = std::fs::read_to_string(case.join("manifest.toml")).unwrap();
    assert!(manifest.contains("msc/model_msc_modes.op2\""), "{manifest}");
    for run in runs {
        let stem = format!("model_msc_random_{}", run.excitation);
        let ran = std::fs::read_to_string(case.join("msc").join(format!("{stem}.bdf"))).unwrap();
        assert_eq!(without_path(&ran), without_path(&run.deck));
        assert!(
            manifest.contains(&format!("msc/{stem}.op2\"")),
            "{manifest}"
        );
    }
}

/// Runs `verify` into `case`, which must pass and store the runs' OP2s, and returns what
/// `check` prints on the case, which must pass again.
fn verify_then_check(model: &Path, stand_in: &Path, case: &Path, runs: &[RandomRun]) -> String {
    let out = verify_msc(model, stand_in, case);
    assert_exit(&out, 0);
    assert!(stdout(&out).contains("verdict: PASS"), "{}", stdout(&out));
    assert_case_holds_the_op2s(case, runs);
    let out = isoverify(&["check", case.to_str().unwrap()]);
    assert_exit(&out, 0);
    let text = stdout(&out);
    assert!(text.contains("verdict: PASS"), "{text}");
    text
}

/// `verify --solver msc` on the paper's case with its random excitation: the modes run's OP2
/// and the random run's OP2 (PSD and RMS of displacement, velocity and acceleration at the
/// deck's FREQ1 frequencies and XY grids) must pass, be stored, pass `check` again with every
/// PSD and RMS check made from the OP2; the same OP2 with one component's PSD 10 % high fails
/// on that curve.
#[test]
fn verify_msc_reads_the_random_op2_end_to_end() {
    let dir = temp_dir("verify-msc-op2-random");
    let model = dir.join("model.toml");
    std::fs::write(&model, vane_text()).unwrap();
    let (runs, stand_in) = random_runs(&dir, &model);
    let [run] = &runs[..] else {
        panic!("the paper's case has one excitation")
    };
    // FREQ1 10 Hz + 1990 steps of 1 Hz, and T1–T3 of each quantity at the CG.
    assert_eq!(run.requests.frequencies.len(), 1991);
    assert_eq!(run.requests.curves.len(), 9);

    // pyNastran reads the stand-in's OP2 as NX's random tables, with the values as written.
    if let Some(py) = pynastran(&run.op2) {
        let table = |kind: &str| {
            py["results"]
                .as_array()
                .unwrap()
                .iter()
                .find(|r| r["kind"] == kind)
                .unwrap_or_else(|| panic!("pyNastran read no {kind}: {py}"))
                .clone()
        };
        let psd = table("psd.accelerations");
        assert_eq!(psd["table"], "OUGPSD1");
        assert_eq!(psd["x"].as_array().unwrap().len(), 1991);
        let t3 = &run.native.psd["cg/acceleration/T3"].1;
        for k in [0, 5, 1990] {
            assert_eq!(psd["re"][k][0][2].as_f64().unwrap(), t3[k] as f32 as f64);
        }
        let rms = table("rms.accelerations");
        assert_eq!(rms["table"], "OUGRMS1");
        let native = run.native.rms["cg/acceleration/T3"] as f32 as f64;
        assert_eq!(rms["re"][0][0][2].as_f64().unwrap(), native);
    }

    let text = verify_then_check(&model, &stand_in, &dir.join("case"), &runs);
    // The OP2's rows hold six components of each quantity at the CG: an RMS check each.
    assert_eq!(check_count(&text, "rms"), 3 * 6, "{text}");
    // A dB-by-dB PSD check for each curve within 60 dB of the largest of its quantity at its
    // point (the others are the drive's round-off, judged by their RMS alone): T3 of each.
    let compared = curves_above_round_off(run, 60.0);
    assert_eq!(
        compared,
        ["cg/acceleration/T3", "cg/displacement/T3", "cg/velocity/T3"]
    );
    assert_eq!(check_count(&text, "psd"), compared.len(), "{text}");
    // Frequencies from both runs' LAMA.
    assert_eq!(check_count(&text, "frequency"), 12, "{text}");

    // MSC writes this deck's XY requests into its PSDF table instead: T1–T3 at the CG only, each
    // with its RMS.
    std::fs::write(&run.op2, psdf_op2(run, &run.native)).unwrap();
    let text = verify_then_check(&model, &stand_in, &dir.join("case-psdf"), &runs);
    assert_eq!(check_count(&text, "rms"), 9, "{text}");
    assert_eq!(check_count(&text, "psd"), 3, "{text}");

    // Another solver's round-off where the symmetric case under a z drive has no response (T1,
    // T2 and the rotations): the same order as the native's, another value (a quarter of it in
    // power, 6 dB). The drive's response, T3, is as before: this must pass too.
    let mut own = run.native.clone();
    for (key, (_, v)) in own.psd.iter_mut() {
        if !key.ends_with("/T3") {
            v.iter_mut().for_each(|v| *v *= 0.25);
        }
    }
    for (key, v) in own.rms.iter_mut() {
        if !key.ends_with("/T3") {
            *v *= 0.5;
        }
    }
    std::fs::write(&run.op2, random_op2(run, &own)).unwrap();
    let out = verify_msc(&model, &stand_in, &dir.join("case-round-off"));
    assert_exit(&out, 0);

    let mut high = run.native.clone();
    for v in &mut high.psd.get_mut("cg/acceleration/T3").unwrap().1 {
        *v *= 1.1;
    }
    std::fs::write(&run.op2, random_op2(run, &high)).unwrap();
    let case = dir.join("case-high");
    let out = verify_msc(&model, &stand_in, &case);
    assert_exit(&out, 1);
    let out = isoverify(&["check", case.to_str().unwrap()]);
    assert_exit(&out, 1);
    let text = stdout(&out);
    let failing: Vec<&str> = text
        .lines()
        .filter(|l| l.trim_start().starts_with("FAIL "))
        .collect();
    // 10·log10(1.1) = 0.4139 dB at every frequency and in every band; the RMS (OUGRMS1) is
    // unchanged.
    assert_eq!(failing.len(), 2, "{text}");
    for (line, kind) in failing.iter().zip(["psd", "psd-band"]) {
        assert!(
            line.contains(&format!("FAIL {kind} flat-z: cg acceleration T3"))
                && line.contains("0.4139"),
            "{line}"
        );
    }
}

/// The case with inclined mounts, an offset CG, products of inertia, two response points and two
/// drives: one random OP2 per excitation, three grids in each. The oblique drive turns the body, so
/// rotations are responses there and must be compared dB by dB, not taken for round-off.
#[test]
fn verify_msc_reads_random_op2s_of_every_drive_and_point() {
    let dir = temp_dir("verify-msc-op2-inclined");
    let model = dir.join("model.toml");
    std::fs::write(&model, fixture_text("inclined/model.toml")).unwrap();
    let (runs, stand_in) = random_runs(&dir, &model);
    assert_eq!(runs.len(), 2);
    let text = verify_then_check(&model, &stand_in, &dir.join("case"), &runs);
    // Per drive, six components of three quantities at the CG and three at the connector and
    // the PCB (the native solution has no rotations of points: theirs are not compared).
    for run in &runs {
        let mut grids: Vec<u32> = run.requests.curves.iter().map(|c| c.1).collect();
        grids.sort();
        grids.dedup();
        assert_eq!(grids, [1, 301, 302]);
    }
    assert_eq!(check_count(&text, "rms"), 2 * 3 * (6 + 3 + 3), "{text}");
    let compared: Vec<String> = runs
        .iter()
        .flat_map(|r| curves_above_round_off(r, 60.0))
        .collect();
    // Every curve is a response of an inclined layout, the CG's rotations under both drives too.
    assert_eq!(compared.len(), 2 * 3 * (6 + 3 + 3), "{compared:?}");
    assert_eq!(check_count(&text, "psd"), compared.len(), "{text}");
    let rotations = compared.iter().filter(|k| k.contains("/R")).count();
    assert_eq!(rotations, 2 * 3 * 3, "{compared:?}");
}

/// The native curves of a run's requested points a dB-by-dB PSD check is made of: peak within
/// `range_db` of the largest peak of the same quantity at the same point, a rotation θ counted
/// as the motion θ·L it gives at the body's extent L (the farthest isolator or point from the
/// CG).
fn curves_above_round_off(run: &RandomRun, range_db: f64) -> Vec<String> {
    let model = &run.model;
    let extent = model
        .isolators
        .iter()
        .map(|i| i.position)
        .chain(model.points.iter().map(|p| p.position))
        .map(|p| (p - model.body.cg).norm())
        .fold(0.0, f64::max);
    let peak = |units: &str, v: &[f64]| {
        let weight = if units.trim_start_matches('(').starts_with("rad") {
            extent * extent
        } else {
            1.0
        };
        weight * v.iter().copied().fold(0.0, f64::max)
    };
    let point_quantity = |key: &str| key.rsplit_once('/').unwrap().0.to_string();
    let mut largest: BTreeMap<String, f64> = BTreeMap::new();
    for (key, (units, v)) in &run.native.psd {
        let e = largest.entry(point_quantity(key)).or_default();
        *e = e.max(peak(units, v));
    }
    let requested: Vec<String> = run
        .requests
        .curves
        .iter()
        .map(|&(_, grid, _)| format!("{}/", point_of(model, grid)))
        .collect();
    run.native
        .psd
        .iter()
        .filter(|(key, _)| requested.iter().any(|p| key.starts_with(p.as_str())))
        .filter(|(key, (units, v))| {
            peak(units, v) >= largest[&point_quantity(key)] * 10f64.powf(-range_db / 10.0)
        })
        .map(|(key, _)| key.clone())
        .collect()
}
