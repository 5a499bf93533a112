//! Cards that change the answer, each applied or refused by name, on variants of
//! fixtures/import/spider_grdpnt.bdf (two CONM2 with products of inertia on an RBE2 spider, four
//! CBUSH, PARAM,GRDPNT) solved with MYSTRAN 18 here: PARAM,WTMASS, scalar masses, masses on
//! ground, permanent constraints, element ids per family, and the GPWG print conventions with
//! their named deviations (README "Known solver deviations"). The real-world decks come from
//! ISOVERIFY_FE_CORPUS.

use crate::common;

use common::{assert_exit, fixture_text, isoverify, stderr, stdout, temp_dir};
use isoverify::model::Model;
use isoverify::nastran::results::{ParseOptions, parse_file};
use isoverify::nastran::run::run_mystran;
use isoverify::solve::solve_modes;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::time::Duration;

const UNITS: &str = "in,lbf-s2/in,s";

/// The spider deck with each (old, new) replaced once; old "ENDDATA" adds cards at the end.
fn spider(edits: &[(&str, &str)]) -> String {
    let mut text = fixture_text("import/spider_grdpnt.bdf");
    for (old, new) in edits {
        assert!(text.contains(old), "{old}");
        let new = if *old == "ENDDATA" {
            format!("{new}\nENDDATA")
        } else {
            new.to_string()
        };
        text = text.replacen(old, &new, 1);
    }
    text
}

/// Writes `text` as `<name>/<name>.bdf` in a fresh directory.
fn write_deck(name: &str, text: &str) -> PathBuf {
    let deck = temp_dir(&format!("cards-{name}")).join(format!("{name}.bdf"));
    std::fs::write(&deck, text).unwrap();
    deck
}

fn import_cli(deck: &Path, units: &str) -> (std::process::Output, PathBuf) {
    let toml = deck.with_extension("toml");
    let out = isoverify(&[
        "import",
        deck.to_str().unwrap(),
        "-o",
        toml.to_str().unwrap(),
        "--units",
        units,
    ]);
    (out, toml)
}

fn imported(deck: &Path, units: &str) -> (Model, String) {
    let (out, toml) = import_cli(deck, units);
    assert_exit(&out, 0);
    (Model::load(&toml).unwrap(), stdout(&out))
}

/// stderr of an import that must be refused, after checking nothing was written.
fn refused(deck: &Path, units: &str) -> String {
    let (out, toml) = import_cli(deck, units);
    assert_exit(&out, 2);
    assert!(!toml.exists(), "{}: a model was written", deck.display());
    stderr(&out)
}

fn mystran(test: &str) -> Option<PathBuf> {
    common::skip::env_path(
        "ISOVERIFY_MYSTRAN",
        test,
        "`.ci/run` installs it and sets the variable",
    )
}

/// MYSTRAN's F06 for `deck` (which may stop with errors: the F06 is read anyway).
fn solve(exe: &Path, deck: &Path) -> PathBuf {
    let _ = run_mystran(exe, deck, Duration::from_secs(300));
    let f06 = deck.with_extension("F06");
    assert!(f06.is_file(), "{}", f06.display());
    f06
}

fn fe_frequencies(f06: &Path) -> Vec<f64> {
    let r = parse_file(f06, &ParseOptions::default()).unwrap();
    r.eigenvalues.iter().map(|e| e.frequency_hz).collect()
}

fn native_frequencies(model: &Model) -> Vec<f64> {
    solve_modes(model).unwrap().frequencies_hz()
}

/// |a − b| within half a unit of the 7th significant digit MYSTRAN prints.
fn within_print_precision(fe: &[f64], native: &[f64]) {
    assert_eq!(fe.len(), native.len(), "{fe:?} vs {native:?}");
    for (f, n) in fe.iter().zip(native) {
        let unit = 10f64.powf(f.abs().log10().floor() - 6.0);
        assert!(
            (f - n).abs() <= 0.5 * unit * (1.0 + 1e-9),
            "MYSTRAN {f} vs native {n}"
        );
    }
}

/// `compare --json`: its exit code and JSON.
fn compare(toml: &Path, f06: &Path) -> (i32, Value) {
    let out = isoverify(&[
        "compare",
        toml.to_str().unwrap(),
        f06.to_str().unwrap(),
        "--json",
    ]);
    let json =
        serde_json::from_str(&stdout(&out)).unwrap_or_else(|e| panic!("{e}: {}", stderr(&out)));
    (out.status.code().unwrap_or(-1), json)
}

fn checks<'a>(json: &'a Value, kind: &str) -> Vec<&'a Value> {
    json["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["kind"] == kind)
        .collect()
}

/// MYSTRAN 18's GPWG takes each CONM2's own I21/I31/I32 with the sign opposite to the QRG's
/// while its modes follow the QRG. By hand about the CG (5, 8/3, 10/3), m = 0.03: the QRG tensor
/// xy is 0.39 about the origin (local −0.05 + 0.04, parallel axis 0.4) + m·cx·cy = 0.4, so 0.79;
/// MYSTRAN prints 0.41 + 0.4 = 0.81. The old rule (negate every printed product) failed here.
#[test]
fn two_conm2_on_a_spider_pass_with_the_gpwg_deviation_named() {
    let Some(exe) = mystran("import cards: spider GPWG") else {
        return;
    };
    let deck = write_deck("spider", &spider(&[]));
    let (model, _) = imported(&deck, UNITS);
    let f06 = solve(&exe, &deck);
    within_print_precision(&fe_frequencies(&f06), &native_frequencies(&model));
    let (code, json) = compare(&deck.with_extension("toml"), &f06);
    assert_eq!(
        (code, &json["verdict"]),
        (0, &Value::from("pass")),
        "{json}"
    );
    let mp = &json["mass_properties"];
    assert!((mp["native_inertia"][0][1].as_f64().unwrap() - 0.79).abs() < 1e-12);
    assert!((mp["fe_inertia"][0][1].as_f64().unwrap() - 0.81).abs() < 1e-9);
    assert!((mp["expected_inertia"][0][1].as_f64().unwrap() - 0.81).abs() < 1e-12);
    let mass = checks(&json, "mass-properties");
    assert_eq!(mass.len(), 7);
    for c in mass {
        assert_eq!(c["pass"], true, "{c}");
        assert_eq!(c["deviation"], "mystran-gpwg-conm2-products", "{c}");
    }
    let warnings = json["warnings"].to_string();
    assert!(
        warnings.contains("known deviations (mystran-gpwg-conm2-products"),
        "{warnings}"
    );
    // The deck's run asked for 6 modes below 1e5 Hz and every grid's displacement.
    let requested = model.numbering.unwrap().requested.unwrap();
    assert_eq!(requested.modes, Some(6));
    assert_eq!(requested.range_hz, Some([0.0, 1e5]));
    assert_eq!(requested.outputs, ["DISPLACEMENT = ALL"]);
}

/// PARAM,WTMASS scales all structural mass as Nastran does: MYSTRAN's frequencies are the
/// spider's × 1/√0.00259 = 19.649, the native ones equal them, and the GPWG prints the mass
/// before WTMASS (0.03, not 7.77e-5) — compare passes. `--units in,lbm,s` names the same model.
#[test]
fn wtmass_scales_every_mass_and_the_gpwg_prints_before_it() {
    let text = spider(&[("PARAM,GRDPNT,100", "PARAM,GRDPNT,100\nPARAM,WTMASS,0.00259")]);
    let deck = write_deck("wtmass", &text);
    let (model, out) = imported(&deck, UNITS);
    assert!(
        (model.body.mass - 0.03 * 0.00259).abs() < 1e-18,
        "{}",
        model.body.mass
    );
    assert!(out.contains("PARAM,WTMASS 0.00259 applied"), "{out}");
    let (lbm, _) = imported(&deck, "in,lbm,s");
    assert_eq!(lbm.units.mass.symbol(), "lbf-s2/in");
    assert_eq!(lbm.body, model.body);
    let plain = write_deck("lbm-no-wtmass", &spider(&[]));
    let message = refused(&plain, "in,lbm,s");
    assert!(message.contains("PARAM,WTMASS ≈ 0.002590"), "{message}");
    let Some(exe) = mystran("import cards: WTMASS") else {
        return;
    };
    let f06 = solve(&exe, &deck);
    let fe = fe_frequencies(&f06);
    within_print_precision(&fe, &native_frequencies(&model));
    assert!((fe[0] - 875.1946).abs() < 1e-3, "{fe:?}");
    let (code, json) = compare(&deck.with_extension("toml"), &f06);
    assert_eq!(code, 0, "{json}");
    assert_eq!(json["mass_properties"]["fe_mass"], 0.03);
    assert_eq!(json["mass_properties"]["expected_mass"], 0.03);
}

/// CMASS2 on components 1, 2, 3 of a body grid is a point mass there (QRG): mass 0.035, CG
/// (0.025·(10, 0, 5) + 0.01·(−5, 8, 0))/0.035. MYSTRAN 18 solves it otherwise — each CMASS on
/// component 1, only the first on a grid counting: its frequencies equal those of one CMASS2 on
/// component 3 alone. So its mode checks fail naming that deviation, and its GPWG (which leaves
/// CMASS out) passes naming that one. A CMASS on one component only is refused by name.
#[test]
fn scalar_masses_enter_the_body_and_mystran_departs_by_name() {
    let three = "CMASS2,61,0.005,101,1\nCMASS2,62,0.005,101,2\nCMASS2,63,0.005,101,3";
    let deck = write_deck("cmass2", &spider(&[("ENDDATA", three)]));
    let (model, _) = imported(&deck, UNITS);
    assert!((model.body.mass - 0.035).abs() < 1e-15);
    let cg = [0.2 / 0.035, 0.08 / 0.035, 0.125 / 0.035];
    for (a, b) in model.body.cg.iter().zip(cg) {
        assert!((a - b).abs() < 1e-12, "{:?}", model.body.cg);
    }
    let pmass = "CMASS1,61,7,101,1\nCMASS1,62,7,101,2\nCMASS1,63,7,101,3\nPMASS,7,0.005";
    let (cmass1, _) = imported(&write_deck("cmass1", &spider(&[("ENDDATA", pmass)])), UNITS);
    assert_eq!(cmass1.body, model.body);
    let one = write_deck("cmass-x", &spider(&[("ENDDATA", "CMASS2,61,0.005,101,1")]));
    let message = refused(&one, UNITS);
    assert!(
        message.contains("CMASS2 61: the body's mass matrix is not that of a rigid body"),
        "{message}"
    );
    let spoint = write_deck(
        "cmass3",
        &spider(&[("ENDDATA", "CMASS3,61,7,1,2\nPMASS,7,0.1")]),
    );
    assert!(refused(&spoint, UNITS).contains("CMASS3 61: CMASS3: a mass on scalar points"));
    let Some(exe) = mystran("import cards: CMASS2") else {
        return;
    };
    let f06 = solve(&exe, &deck);
    let lone = write_deck("cmass-z", &spider(&[("ENDDATA", "CMASS2,61,0.005,101,3")]));
    assert_eq!(fe_frequencies(&f06), fe_frequencies(&solve(&exe, &lone)));
    let (code, json) = compare(&deck.with_extension("toml"), &f06);
    assert_eq!(
        (code, &json["verdict"]),
        (1, &Value::from("fail")),
        "{json}"
    );
    let frequency = checks(&json, "frequency");
    let failed: Vec<&&Value> = frequency.iter().filter(|c| c["pass"] == false).collect();
    assert!(!failed.is_empty());
    for c in failed {
        assert_eq!(c["deviation"], "mystran-cmass-component-1", "{c}");
    }
    for c in checks(&json, "mass-properties") {
        assert_eq!(c["pass"], true, "{c}");
        let d = c["deviation"].as_str().unwrap();
        assert!(d.contains("gpwg-leaves-out-cmass"), "{c}");
    }
    assert_eq!(json["mass_properties"]["expected_mass"], 0.03);
}

/// A CONM2 on a grid in SPC1 123456 is ground: noted, not "a second body"; MYSTRAN's GPWG counts
/// it (0.53), which compare expects and names.
#[test]
fn a_mass_on_a_grounded_grid_is_ground() {
    let deck = write_deck("ground", &spider(&[("ENDDATA", "CONM2,3,211,,0.5")]));
    let (model, out) = imported(&deck, UNITS);
    assert_eq!(model.body.mass, 0.03);
    assert!(
        out.contains("CONM2 3 on grids {211}, constrained in all six DOF: ground"),
        "{out}"
    );
    let Some(exe) = mystran("import cards: ground mass") else {
        return;
    };
    let f06 = solve(&exe, &deck);
    within_print_precision(&fe_frequencies(&f06), &native_frequencies(&model));
    let (code, json) = compare(&deck.with_extension("toml"), &f06);
    assert_eq!(code, 0, "{json}");
    assert_eq!(json["mass_properties"]["fe_mass"], 0.53);
    let mass = checks(&json, "mass-properties");
    assert!(
        mass[0]["deviation"]
            .as_str()
            .unwrap()
            .contains("gpwg-counts-ground-mass")
    );
}

/// Element ids are unique per family: MYSTRAN accepts a CONM2 or an RBE2 with a CBUSH's id and
/// refuses two CBUSH of one id (ERROR 1400); the import does the same.
#[test]
fn element_ids_are_unique_per_family() {
    let mass = write_deck("id-mass", &spider(&[("CONM2,2,102", "CONM2,11,102")]));
    let rigid = write_deck("id-rigid", &spider(&[("RBE2,50,", "RBE2,11,")]));
    let twice = write_deck("id-twice", &spider(&[("CBUSH,12,", "CBUSH,11,")]));
    let (model, _) = imported(&mass, UNITS);
    imported(&rigid, UNITS);
    let message = refused(&twice, UNITS);
    assert!(
        message.contains("CBUSH 11: duplicate structural element id 11 (also CBUSH at line"),
        "{message}"
    );
    let Some(exe) = mystran("import cards: element ids") else {
        return;
    };
    within_print_precision(
        &fe_frequencies(&solve(&exe, &mass)),
        &native_frequencies(&model),
    );
    let f06 = std::fs::read_to_string(solve(&exe, &twice)).unwrap();
    assert!(f06.contains("IS A DUPLICATE ELEMENT NUMBER"));
}

/// Permanent constraints (GRID or GRDSET field 8) on a body grid are refused by name — MYSTRAN
/// solves that body with fewer DOF (4 modes for PS = 12) — while PS = 123456 grounds a base
/// grid as an SPC1 does.
#[test]
fn permanent_constraints_ground_a_grid_and_are_refused_on_the_body() {
    let ps = write_deck(
        "ps",
        &spider(&[("GRID,100,,0.,0.,0.", "GRID,100,,0.,0.,0.,,12")]),
    );
    let message = refused(&ps, UNITS);
    assert!(
        message.contains(
            "GRID 100: GRID 100 of the rigid body has permanent constraints PS = 12 (GRID field 8)"
        ),
        "{message}"
    );
    let grdset = write_deck("grdset", &spider(&[("ENDDATA", "GRDSET,,,,,,,6")]));
    let message = refused(&grdset, UNITS);
    assert!(
        message.contains(
            "GRDSET: GRID 100 of the rigid body has permanent constraints PS = 6 (GRDSET field 8)"
        ),
        "{message}"
    );
    let mut edits = vec![("SPC = 1\n", ""), ("SPC1,1,123456,211,212,213,214\n", "")];
    let grids = [
        ("GRID,211,,12.,10.,-4.", "GRID,211,,12.,10.,-4.,,123456"),
        ("GRID,212,,-12.,10.,-4.", "GRID,212,,-12.,10.,-4.,,123456"),
        ("GRID,213,,-12.,-10.,-4.", "GRID,213,,-12.,-10.,-4.,,123456"),
        ("GRID,214,,12.,-10.,-4.", "GRID,214,,12.,-10.,-4.,,123456"),
    ];
    edits.extend(grids);
    let grounded = write_deck("ps-ground", &spider(&edits));
    let (model, _) = imported(&grounded, UNITS);
    assert_eq!(model.isolators.len(), 4);
    let Some(exe) = mystran("import cards: PS") else {
        return;
    };
    assert_eq!(fe_frequencies(&solve(&exe, &ps)).len(), 4);
    within_print_precision(
        &fe_frequencies(&solve(&exe, &grounded)),
        &native_frequencies(&model),
    );
}

/// PARAMs: one that cannot change a rigid-body answer is noted, one that can is refused by name;
/// likewise cards such as DMIG and an MPC selection.
#[test]
fn every_param_is_applied_noted_or_refused() {
    let (_, out) = imported(
        &write_deck("param-post", &spider(&[("ENDDATA", "PARAM,POST,-1")])),
        UNITS,
    );
    assert!(
        out.contains("PARAMs that cannot change a rigid-body answer: GRDPNT"),
        "{out}"
    );
    for (param, expected) in [
        (
            "PARAM,LMODES,3",
            "PARAM,LMODES 3 keeps fewer than the system's 6 modes",
        ),
        (
            "PARAM,KDAMP,-1",
            "PARAM,KDAMP is not represented: it makes CBUSH/CDAMP damping structural",
        ),
        (
            "PARAM,FOO,1",
            "PARAM,FOO is not represented: the import does not know what it does",
        ),
        (
            "PARAM,ALPHA1,0.1",
            "PARAM,ALPHA1 (Rayleigh damping) is not represented",
        ),
    ] {
        let deck = write_deck("param", &spider(&[("ENDDATA", param)]));
        let message = refused(&deck, UNITS);
        assert!(message.contains(expected), "{param}: {message}");
    }
    let mpc = write_deck("mpc", &spider(&[("SPC = 1\n", "SPC = 1\nMPC = 4\n")]));
    assert!(refused(&mpc, UNITS).contains("MPC = 4: multipoint constraints are not represented"));
}

/// The mass names `--units` accepts, and an error that lists them.
#[test]
fn unit_aliases_name_the_models_units() {
    let deck = write_deck("units", &spider(&[]));
    for (alias, model) in [
        ("t", "Mg"),
        ("tonne", "Mg"),
        ("g", "g"),
        ("slinch", "lbf-s2/in"),
    ] {
        let (m, _) = imported(&deck, &format!("in,{alias},s"));
        assert_eq!(m.units.mass.symbol(), model, "{alias}");
    }
    let message = refused(&write_deck("units-bad", &spider(&[])), "in,stone,s");
    assert!(
        message.contains(
            "mass \"stone\": expected one of Mg, t, tonne, kg, g, lbf-s2/in, slinch, lbm"
        ),
        "{message}"
    );
}

/// A copy of a realworld/pynastran deck in a fresh directory (the import writes beside it).
fn corpus_deck(name: &str, test: &str) -> Option<PathBuf> {
    let root = common::skip::env_path(
        "ISOVERIFY_FE_CORPUS",
        test,
        "`.ci/run` sets it to the shared corpus",
    )?;
    let copy = temp_dir(&format!("cards-{name}")).join(name);
    std::fs::copy(root.join("realworld/pynastran").join(name), &copy).unwrap();
    Some(copy)
}

/// pyNastran's cbus129.bdf (MSC SOL 129): its masses are CMASS2 on all six components of three
/// grids, each on its own CBUSH and not tied to the others — refused as two bodies, naming the
/// CMASS2, not as "a body without mass".
#[test]
fn realworld_cmass2_deck_is_refused_as_three_bodies() {
    let Some(deck) = corpus_deck("cbus129.bdf", "import cards: cbus129") else {
        return;
    };
    let message = refused(&deck, "m,kg,s");
    assert!(
        message.contains("line 35: CMASS2 221: two bodies not tied together: this mass is on grids {22}, the body's (CMASS2 121, CMASS2 122, CMASS2 123, CMASS2 124, CMASS2 125, CMASS2 126) on {12}"),
        "{message}"
    );
}

/// pyNastran's z402cdamp1_04.bdf (NX SOL 402): a CONM1 on grid 1 (SPC 123456) is ground, not a
/// second body; the moving grid 2 is constrained in 13456 (SPC), which the model's free body
/// cannot hold — refused naming the grid.
#[test]
fn realworld_ground_conm1_deck_is_refused_for_its_constrained_body() {
    let Some(deck) = corpus_deck("z402cdamp1_04.bdf", "import cards: z402cdamp1_04") else {
        return;
    };
    let message = refused(&deck, "mm,t,s");
    assert!(
        message.contains("GRID 2 of the rigid body is constrained (SPC components 13456)"),
        "{message}"
    );
}

/// A CONM2 offset from its grid (CONM2 2 on the spider's centre with X = (−5, 8, 0), the same
/// mass where grid 102 holds it otherwise): MYSTRAN's GPWG prints the QRG mass (with its product
/// sign), but its modes depart from the QRG by 0.2 % to 9 % — the mode checks fail naming
/// `mystran-conm2-offset`, while the QRG model is the spider's own.
#[test]
fn a_conm2_offset_fails_mystrans_modes_by_name() {
    let edit = (
        "CONM2,2,102,,0.01,,,,,+M2",
        "CONM2,2,100,,0.01,-5.,8.,0.,,+M2",
    );
    let deck = write_deck("offset", &spider(&[edit]));
    let (model, _) = imported(&deck, UNITS);
    let (plain, _) = imported(&write_deck("no-offset", &spider(&[])), UNITS);
    assert_eq!(model.body.mass, plain.body.mass);
    assert!((model.body.inertia.tensor() - plain.body.inertia.tensor()).amax() < 1e-14);
    assert_eq!(
        model.numbering.as_ref().unwrap().solution_deviations,
        ["mystran-conm2-offset"]
    );
    let Some(exe) = mystran("import cards: CONM2 offset") else {
        return;
    };
    let f06 = solve(&exe, &deck);
    let (code, json) = compare(&deck.with_extension("toml"), &f06);
    assert_eq!(code, 1, "{json}");
    let frequency = checks(&json, "frequency");
    let worst = frequency
        .iter()
        .map(|c| c["value"].as_f64().unwrap().abs())
        .fold(0.0, f64::max);
    assert!(worst > 5.0, "{worst}");
    for c in frequency.iter().filter(|c| c["pass"] == false) {
        assert_eq!(c["deviation"], "mystran-conm2-offset", "{c}");
    }
    for c in checks(&json, "mass-properties") {
        assert_eq!(c["pass"], true, "{c}");
    }
}

/// An analyst's deck that asks for no mode shapes: its f06 has eigenvalues only. Compared with
/// the model imported from that deck, the missing shapes are a result never requested — a
/// warning names the requests and MAC is not checked; compared with the model of the same deck
/// that did request DISPLACEMENT, the same f06 lacks a requested result and fails `fe-results`.
#[test]
fn mode_shapes_never_requested_are_a_warning_not_a_failure() {
    let text = fixture_text("import/box_four_mounts.bdf");
    let asked = "  DISPLACEMENT(PRINT) = 11\n";
    assert!(text.contains(asked));
    let deck = write_deck("no-shapes", &text.replacen(asked, "", 1));
    let (model, _) = imported(&deck, "mm,Mg,s");
    assert_eq!(
        model.numbering.unwrap().requested.unwrap().outputs,
        Vec::<String>::new()
    );
    let Some(exe) = mystran("import cards: no displacement request") else {
        return;
    };
    let f06 = solve(&exe, &deck);
    let fe = parse_file(&f06, &ParseOptions::default()).unwrap();
    assert_eq!((fe.eigenvalues.len(), fe.eigenvectors.len()), (6, 0));

    let (code, json) = compare(&deck.with_extension("toml"), &f06);
    assert_eq!(code, 0, "{json}");
    assert!(checks(&json, "fe-results").is_empty(), "{json}");
    assert_eq!(checks(&json, "frequency").len(), 6);
    assert!(
        json["warnings"].as_array().unwrap().iter().any(|w| w
            .as_str()
            .unwrap()
            .contains("asks for no mode shapes (no output requests)")),
        "{json}"
    );

    let requested = write_deck("shapes", &text);
    imported(&requested, "mm,Mg,s");
    let (code, json) = compare(&requested.with_extension("toml"), &f06);
    assert_eq!(code, 1, "{json}");
    let missing = checks(&json, "fe-results");
    assert_eq!(missing.len(), 1, "{json}");
    assert_eq!(missing[0]["pass"], false);
}
