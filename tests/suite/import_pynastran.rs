//! pyNastran 1.4.1 reads the analyst decks of fixtures/import/ and its mass properties agree with
//! the import's where it implements them: mass, CG and moments of inertia of CONM2s without a CID
//! (it warns "CONM2 inertia method for CID != 0 is not implemented", SPEC §10, so the CONM2
//! offset deck is checked for its total mass only). Products of inertia agree for a single CONM2
//! at the CG; where the parallel-axis theorem adds products, pyNastran's sum adds +∫xy dm of the
//! points to the CONM2's own tensor entry −I21 (measured on box_four_mounts: +2.99654 against the
//! QRG's −5.99654 = −(4.49654 + 1.5)), so products are not compared there.

use crate::common;

use isoverify::import::{Options, import};
use serde_json::Value;

fn pynastran(deck: &str) -> Option<Value> {
    let python = common::skip::env_path(
        "ISOVERIFY_PYTHON",
        &format!("pyNastran reads {deck}"),
        "`.ci/run` installs pyNastran and sets the variable",
    )?;
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/pynastran_import.py");
    let out = common::command::run_ok(
        std::process::Command::new(python)
            .arg(script)
            .arg(common::fixture(&format!("import/{deck}"))),
    );
    let text = String::from_utf8_lossy(&out.stdout);
    Some(serde_json::from_str(text.lines().last().unwrap()).unwrap())
}

fn imported(deck: &str, units: [&str; 3]) -> isoverify::model::Model {
    let out = common::temp_dir(&format!("pynastran-{deck}")).join("m.toml");
    let options = Options {
        units: units.map(String::from),
        subcase: None,
    };
    import(&common::fixture(&format!("import/{deck}")), &out, &options)
        .unwrap()
        .model
}

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-12 * b.abs().max(1.0),
        "{what}: pyNastran {a} vs import {b}"
    );
}

fn check(deck: &str, units: [&str; 3], products: bool) {
    let Some(py) = pynastran(deck) else { return };
    let model = imported(deck, units);
    let b = &model.body;
    close(
        py["mass"].as_f64().unwrap(),
        b.mass,
        &format!("{deck} mass"),
    );
    let j = b.inertia.tensor();
    for k in 0..3 {
        close(
            py["cg"][k].as_f64().unwrap(),
            b.cg[k],
            &format!("{deck} cg[{k}]"),
        );
        for c in 0..3 {
            if k == c || products {
                let v = py["tensor"][k][c].as_f64().unwrap();
                close(v, j[(k, c)], &format!("{deck} I[{k}][{c}]"));
            }
        }
    }
}

#[test]
fn box_on_four_mounts() {
    check("box_four_mounts.bdf", ["mm", "Mg", "s"], false);
}

#[test]
fn random_box_with_include() {
    check("random_box.bdf", ["in", "lbf-s2/in", "s"], true);
}

#[test]
fn conm2_offsets_total_mass() {
    let Some(py) = pynastran("conm2_offsets.bdf") else {
        return;
    };
    let model = imported("conm2_offsets.bdf", ["mm", "Mg", "s"]);
    close(py["mass"].as_f64().unwrap(), model.body.mass, "mass");
}
