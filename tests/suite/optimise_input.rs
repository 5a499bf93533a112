//! `optimise`: a catalogue choice, refusals that name the key, thread-count independence and a
//! Pareto set that is non-dominated.

use crate::common;

use common::{assert_exit, isoverify, rel, stderr, stdout, temp_dir, temp_model, vane_text};
use isoverify::cli::optimise::{Args, run};
use serde_json::Value;
use std::path::Path;

const STIFFNESS: &str = "[[optimise.variable]]\nname = \"k\"\nkind = \"stiffness\"\n\
    isolators = [\"I\", \"II\", \"III\", \"IV\"]\nrange = [0.5, 2.0]\n";

fn vane_with(section: &str) -> String {
    vane_budget(200, section)
}

fn vane_budget(evaluations: usize, section: &str) -> String {
    format!(
        "{}\n[optimise]\nmax_evaluations = {evaluations}\n{section}",
        vane_text()
    )
}

fn optimise(model: &Path, dir: &Path) -> std::process::Output {
    isoverify(&[
        "optimise",
        model.to_str().unwrap(),
        "-o",
        dir.to_str().unwrap(),
        "--json",
    ])
}

#[test]
fn catalogue_choice_honours_the_parts_rating() {
    // The paper's case: the CG sits over the middle of the four coplanar mounts, so each carries
    // m g / 4 = 1.8144 × 9806.65 / 4 = 4448.3 N under 1 g, and mode 1 is √(k / 4027.92) × 14.99768 Hz.
    let dir = temp_dir("catalogue");
    std::fs::write(
        dir.join("mounts.csv"),
        "name,kp,kq,kr,rated_load,allowed_deflection\n\
         soft,2000,2000,2000,5000,20\nmid,4000,4000,4000,4000,15\nstiff,8000,8000,8000,6000,10\n",
    )
    .unwrap();
    let choose = "[[optimise.variable]]\nname = \"mount\"\nkind = \"catalogue\"\n\
        isolators = [\"I\", \"II\", \"III\", \"IV\"]\ncatalogue = \"mounts.csv\"\n\
        [[optimise.objective]]\nkind = \"frequency\"\nmode = 1\ntarget_hz = 15.0\n";
    let f = |k: f64| 14.99768 * (k / 4027.92f64).sqrt();
    // Unconstrained the part nearest 15 Hz is "mid" (14.97 Hz) …
    let free = dir.join("free.toml");
    std::fs::write(&free, vane_with(choose)).unwrap();
    let out = optimise(&free, &dir.join("free-out"));
    assert_exit(&out, 0);
    let json: Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(json["variables"][0]["value"], "mid");
    // … but it is rated 4000 N < 4448.3 N, so with the rating checked "soft" (|10.57 − 15|)
    // beats "stiff" (|21.14 − 15|).
    let rated = dir.join("rated.toml");
    std::fs::write(
        &rated,
        vane_with(&format!(
            "{choose}[[optimise.constraint]]\nkind = \"static_load\"\n"
        )),
    )
    .unwrap();
    let out = optimise(&rated, &dir.join("rated-out"));
    assert_exit(&out, 0);
    let json: Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(json["variables"][0]["value"], "soft", "{json}");
    let c = &json["constraints"][0];
    let load = 1.8144 * 9806.65 / 4.0;
    assert!(rel(c["value"].as_f64().unwrap(), load) < 1e-9, "{c}");
    assert!(
        rel(c["margin"].as_f64().unwrap(), 5000.0 - load) < 1e-9,
        "{c}"
    );
    assert!(rel(json["frequencies_hz"][0].as_f64().unwrap(), f(2000.0)) < 1e-5);
    // The optimised model loads and carries the part's stiffness.
    let written = std::fs::read_to_string(dir.join("rated-out/model.toml")).unwrap();
    assert!(
        written.contains("mount: I, II, III, IV are catalogue part soft"),
        "{written}"
    );
    let m = isoverify::model::Model::load(&dir.join("rated-out/model.toml")).unwrap();
    assert!(m.isolators.iter().all(|i| i.stiffness == [2000.0; 3]));
}

#[test]
fn refusals_name_the_key() {
    for (name, section, says) in [
        ("unknown", "max_evals = 3\n", "max_evals"),
        (
            "kind-key",
            "[[optimise.variable]]\nname = \"t\"\nkind = \"tilt\"\nisolators = [\"I\"]\naxis = [0.0, 1.0, 0.0]\nrange = [0.0, 1.0]\n[[optimise.objective]]\nkind = \"decoupling\"\n",
            "optimise.variable.t.range: not used by kind \"tilt\"",
        ),
        (
            "isolator",
            "[[optimise.variable]]\nname = \"k\"\nkind = \"stiffness\"\nisolators = [\"V\"]\nrange = [0.5, 2.0]\n[[optimise.objective]]\nkind = \"decoupling\"\n",
            "optimise.variable.k.isolators: no isolator named \"V\"",
        ),
        (
            "statistic",
            &format!(
                "{STIFFNESS}[[optimise.objective]]\nkind = \"decoupling\"\nstatistic = \"p95\"\n"
            ),
            "optimise.objective[0].statistic",
        ),
        (
            "limit",
            &format!(
                "{STIFFNESS}[[optimise.objective]]\nkind = \"decoupling\"\n[[optimise.constraint]]\nkind = \"decoupling\"\ndof = \"x\"\n"
            ),
            "optimise.constraint[0]: missing: a constraint of kind \"decoupling\" needs at_least or at_most",
        ),
        (
            "output",
            &format!(
                "{STIFFNESS}[[optimise.objective]]\nkind = \"rms\"\noutput = \"rms.flat-z.cg.jerk.T3\"\n"
            ),
            "optimise.objective[0].output",
        ),
        (
            "sway-clearance",
            &format!("{STIFFNESS}[[optimise.objective]]\nkind = \"sway\"\n"),
            "optimise.objective[0].clearance: isolator I is not chosen from a catalogue",
        ),
        (
            "range",
            "[[optimise.variable]]\nname = \"k\"\nkind = \"stiffness\"\nisolators = [\"I\"]\nrange = [0.0, 2.0]\n[[optimise.objective]]\nkind = \"decoupling\"\n",
            "optimise.variable.k.range: expected [low, high] with 0 < low < high",
        ),
    ] {
        let model = temp_model(&format!("refuse-{name}"), &vane_with(section));
        let out_dir = model.parent().unwrap().join("out");
        let out = optimise(&model, &out_dir);
        assert_exit(&out, 2);
        assert!(stderr(&out).contains(says), "{name}: {}", stderr(&out));
        assert!(!out_dir.join("model.toml").exists(), "{name}: wrote output");
    }
    let dir = temp_dir("bad-catalogue");
    std::fs::write(
        dir.join("mounts.csv"),
        "name,kp,kq,kr,rated_load,allowed_deflection\na,1,1,1,1,1\nb,1,x,1,1,1\n",
    )
    .unwrap();
    let model = dir.join("model.toml");
    std::fs::write(
        &model,
        vane_with("[[optimise.variable]]\nname = \"m\"\nkind = \"catalogue\"\nisolators = [\"I\"]\ncatalogue = \"mounts.csv\"\n[[optimise.objective]]\nkind = \"decoupling\"\n"),
    )
    .unwrap();
    let out = optimise(&model, &dir.join("out"));
    assert_exit(&out, 2);
    assert!(
        stderr(&out).contains("mounts.csv: line 3"),
        "{}",
        stderr(&out)
    );
}

/// Tilt and stiffness of the four-mount box against two objectives, as a Pareto set.
fn two_objectives() -> String {
    vane_budget(
        800,
        &format!(
            "pareto = true\npareto_points = 4\n{STIFFNESS}\
         [[optimise.variable]]\nname = \"tilt\"\nkind = \"tilt\"\nisolators = [\"II\", \"III\"]\n\
         mirror = [\"I\", \"IV\"]\naxis = [0.0, 1.0, 0.0]\nrange_deg = [0.0, 40.0]\n\
         [[optimise.objective]]\nkind = \"frequency\"\nmode = 6\nsense = \"minimize\"\n\
         [[optimise.objective]]\nkind = \"frequency\"\nmode = 1\nsense = \"maximize\"\n\
         [[optimise.constraint]]\nkind = \"band\"\nat_least_hz = 12.0\n"
        ),
    )
}

#[test]
fn same_result_on_one_and_two_threads() {
    let model = temp_model("threads", &two_objectives());
    let outputs: Vec<(String, Vec<u8>, Vec<u8>)> = [1, 2]
        .iter()
        .map(|&threads| {
            let dir = model.parent().unwrap().join(format!("out-{threads}"));
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let outcome = pool
                .install(|| {
                    run(&Args {
                        model: model.clone(),
                        output: dir.clone(),
                        json: true,
                        seed: Some(7),
                        verify: None,
                        exe: None,
                    })
                })
                .unwrap();
            (
                outcome.stdout,
                std::fs::read(dir.join("history.csv")).unwrap(),
                std::fs::read(dir.join("convergence.png")).unwrap(),
            )
        })
        .collect();
    assert!(
        outputs[0].0 == outputs[1].0,
        "JSON differs between 1 and 2 threads"
    );
    assert!(outputs[0].1 == outputs[1].1, "history.csv differs");
    assert!(outputs[0].2 == outputs[1].2, "convergence.png differs");

    // The Pareto set: feasible, no member dominated by another, several points.
    let json: Value = serde_json::from_str(&outputs[0].0).unwrap();
    let front: Vec<(f64, f64)> = json["pareto"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let o = p["objectives"].as_array().unwrap();
            // Objective 1 is minimised, objective 2 maximised: orient both to "smaller is better".
            (o[0].as_f64().unwrap(), -o[1].as_f64().unwrap())
        })
        .collect();
    assert!(front.len() >= 3, "{front:?}");
    // Better beyond the JSON's last digit (serde_json's parser may round the last bit).
    let better = |x: f64, y: f64| x < y - 1e-12 * y.abs();
    for a in &front {
        for b in &front {
            let no_worse = !better(a.0, b.0) && !better(a.1, b.1);
            assert!(
                !(no_worse && (better(b.0, a.0) || better(b.1, a.1))),
                "{b:?} dominates {a:?}"
            );
        }
    }
    // Along the front, the first objective rises as the second falls.
    for w in front.windows(2) {
        assert!(w[1].0 >= w[0].0 && w[1].1 <= w[0].1, "{front:?}");
    }
    // A different seed is a different search.
    let dir = model.parent().unwrap().join("out-seed");
    let other = run(&Args {
        model: model.clone(),
        output: dir.clone(),
        json: true,
        seed: Some(8),
        verify: None,
        exe: None,
    })
    .unwrap();
    assert!(std::fs::read(dir.join("history.csv")).unwrap() != outputs[0].1);
    assert!(other.stdout.contains("\"evaluations\""));
}
