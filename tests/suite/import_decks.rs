//! Importing decks written by hand the way an analyst would (fixtures/import/): the box on four
//! mounts against its MYSTRAN run (stored, and re-run when ISOVERIFY_MYSTRAN is set), the CONM2
//! offset conventions against an independent calculation from the QRG, a SOL 111 deck with an
//! INCLUDE and two subcases, the regenerated decks verified by MYSTRAN and NASTRAN-95, and every
//! refusal with its card, id and line and nothing written.

use crate::common;

use common::{assert_exit, fixture, isoverify, stderr, stdout, temp_dir};
use isoverify::import::{Options, import};
use isoverify::model::Model;
use isoverify::nastran::results::{ParseOptions, parse_file};
use isoverify::nastran::run::run_mystran;
use isoverify::solve::solve_modes;
use nalgebra::{Matrix3, Vector3};
use std::path::{Path, PathBuf};

fn options(units: [&str; 3]) -> Options {
    Options {
        units: units.map(String::from),
        subcase: None,
    }
}

fn imported(deck: &str, units: [&str; 3]) -> Model {
    let path = fixture(&format!("import/{deck}"));
    let out = temp_dir(&format!("imported-{deck}")).join("model.toml");
    import(&path, &out, &options(units))
        .unwrap_or_else(|e| panic!("{deck}: {e}"))
        .model
}

/// The natural frequencies of a solver's output, read by the harness's parser.
fn eigen_frequencies(path: &Path) -> Vec<f64> {
    let r = parse_file(path, &ParseOptions::default()).unwrap();
    assert!(!r.has_fatal(), "{}", path.display());
    r.eigenvalues.iter().map(|e| e.frequency_hz).collect()
}

fn executable(var: &str, test: &str) -> Option<PathBuf> {
    common::skip::env_path(var, test, "`.ci/run` installs it and sets the variable")
}

/// `isoverify import DECK -o TOML --units UNITS`.
fn import_cli(deck: &Path, toml: &Path, units: &str) -> std::process::Output {
    let (deck, toml) = (deck.to_str().unwrap(), toml.to_str().unwrap());
    isoverify(&["import", deck, "-o", toml, "--units", units])
}

/// |a − b| within half a unit of the 7th significant digit MYSTRAN prints.
fn within_print_precision(fe: f64, native: f64) -> bool {
    let unit = 10f64.powf(fe.abs().log10().floor() - 6.0);
    (fe - native).abs() <= 0.5 * unit * (1.0 + 1e-9)
}

#[test]
fn box_on_four_mounts_equals_its_mystran_run() {
    let model = imported("box_four_mounts.bdf", ["mm", "Mg", "s"]);
    let native = solve_modes(&model).unwrap().frequencies_hz();
    let fe = eigen_frequencies(&fixture("import/box_four_mounts.F06"));
    assert_eq!(fe.len(), 6);
    for (f, n) in fe.iter().zip(&native) {
        assert!(within_print_precision(*f, *n), "MYSTRAN {f} vs native {n}");
    }
    // The mounts: two CBUSH in their CIDs (20 defined in 10; 30 by three grids), two CELAS2
    // triples in the grids' CD axes, one with rotational stiffness K4-K6.
    assert_eq!(model.isolators.len(), 4);
    assert_eq!(model.isolators[1].rotational, [1.5e6, 8e5, 8e5]);
    assert_eq!(model.isolators[2].stiffness, [450.0, 220.0, 220.0]);
    let n = model.numbering.as_ref().unwrap();
    let body: Vec<u32> = n.grids.iter().map(|g| g.id).collect();
    assert_eq!(body, [5001, 5002, 5003, 5010, 5011, 5012, 5020]);
    assert_eq!(n.isolators[3].ground_grid, Some(6012));
    let points: Vec<&str> = model.points.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(points, ["g5020", "g5010", "g5011"]);
}

#[test]
fn compare_with_the_analysts_f06_passes_without_flags() {
    let toml = temp_dir("import-compare").join("box.toml");
    let out = import_cli(&fixture("import/box_four_mounts.bdf"), &toml, "mm,Mg,s");
    assert_exit(&out, 0);
    assert!(
        stdout(&out).contains("cbush-11 (GRID 5010: CBUSH 11)"),
        "{}",
        stdout(&out)
    );
    let f06 = fixture("import/box_four_mounts.F06");
    let out = isoverify(&["compare", toml.to_str().unwrap(), f06.to_str().unwrap()]);
    assert_exit(&out, 0);
    assert!(stdout(&out).contains("verdict: PASS"), "{}", stdout(&out));
}

#[test]
fn mystran_rerun_gives_the_stored_frequencies() {
    let Some(exe) = executable("ISOVERIFY_MYSTRAN", "import: MYSTRAN re-run") else {
        return;
    };
    let dir = temp_dir("import-mystran-rerun");
    let deck = dir.join("box_four_mounts.bdf");
    std::fs::copy(fixture("import/box_four_mounts.bdf"), &deck).unwrap();
    let run = run_mystran(&exe, &deck, std::time::Duration::from_secs(300)).unwrap();
    let now = eigen_frequencies(&run.output);
    let stored = eigen_frequencies(&fixture("import/box_four_mounts.F06"));
    assert_eq!(now, stored);
}

/// Regenerating the imported model's decks for another solver: `verify` passes with each.
#[test]
fn regenerated_decks_verify_with_mystran_and_nastran95() {
    let toml = temp_dir("import-verify").join("box.toml");
    let imported = import(
        &fixture("import/box_four_mounts.bdf"),
        &toml,
        &options(["mm", "Mg", "s"]),
    )
    .unwrap();
    std::fs::write(&toml, &imported.toml).unwrap();
    for (solver, var) in [
        ("mystran", "ISOVERIFY_MYSTRAN"),
        ("nastran95", "ISOVERIFY_NASTRAN95"),
    ] {
        let Some(exe) = executable(var, &format!("import: verify {solver}")) else {
            continue;
        };
        let case = temp_dir(&format!("import-verify-{solver}"));
        let out = common::verify(&toml, solver, None, &exe, &case);
        assert_exit(&out, 0);
        assert!(
            stdout(&out).contains("verdict: PASS"),
            "{solver}: {}",
            stdout(&out)
        );
    }
}

/// The QRG's CONM2 conventions computed independently: CID ≥ 0 puts the offset X from G along
/// CID's axes and the inertia in CID's axes; CID = −1 puts the CG at X (basic) with the inertia
/// in basic; the combination about the combined CG is Σ J + m(|d|² I − d dᵀ).
#[test]
fn conm2_offsets_and_cid_follow_the_qrg() {
    let model = imported("conm2_offsets.bdf", ["mm", "Mg", "s"]);
    // CORD2R 3: A, B on z, C in the x-z plane.
    let (a, b, c) = (
        Vector3::new(1.0, 2.0, 3.0),
        Vector3::new(1.3, 2.4, 3.866),
        Vector3::new(2.0, 2.0, 2.9),
    );
    let z = (b - a).normalize();
    let y = z.cross(&(c - a)).normalize();
    let t = Matrix3::from_columns(&[y.cross(&z), y, z]);
    let tensor =
        |i: [f64; 6]| Matrix3::new(i[0], -i[1], -i[3], -i[1], i[2], -i[4], -i[3], -i[4], i[5]);
    let masses = [
        (
            0.002,
            Vector3::new(10.0, 20.0, 30.0) + t * Vector3::new(5.0, -3.0, 8.0),
            t * tensor([1.0, 0.1, 2.0, -0.2, 0.3, 3.0]) * t.transpose(),
        ),
        (
            0.003,
            Vector3::new(45.0, -15.0, 50.0),
            tensor([2.0, 0.2, 1.5, 0.1, -0.1, 2.5]),
        ),
        (
            0.001,
            Vector3::new(50.0, -20.0, 40.0),
            Matrix3::from_diagonal(&Vector3::new(0.5, 0.6, 0.7)),
        ),
    ];
    let m: f64 = masses.iter().map(|x| x.0).sum();
    let cg = masses.iter().map(|x| x.1 * x.0).sum::<Vector3<f64>>() / m;
    let j: Matrix3<f64> = masses
        .iter()
        .map(|(mi, p, ji)| {
            let d = p - cg;
            ji + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * *mi
        })
        .sum();
    assert!((model.body.mass - m).abs() <= 1e-15);
    assert!(
        (model.body.cg - cg).norm() <= 1e-12 * cg.norm(),
        "{} vs {cg}",
        model.body.cg
    );
    let d = (model.body.inertia.tensor() - j).amax() / j.amax();
    assert!(d <= 1e-12, "{d:e}\n{}\n{j}", model.body.inertia.tensor());
    // CBUSH 30 from 11 to 40 with CID blank: x along GA→GB, y towards X = (1, 0, 0); the
    // spring at the midpoint.
    let bush = &model.isolators[2];
    assert_eq!(bush.position, Vector3::new(50.0, -20.0, 30.0));
    assert_eq!(bush.axes.column(0), Vector3::new(0.0, 0.0, -1.0));
    assert_eq!(bush.axes.column(1), Vector3::new(1.0, 0.0, 0.0));
    // CELAS1 + PELAS (two properties on one card), grounded by a blank G2.
    assert_eq!(model.isolators[0].stiffness, [250.0, 240.0, 400.0]);
    let n = model.numbering.as_ref().unwrap();
    assert_eq!(n.isolators[0].ground_grid, None);
}

#[test]
fn random_deck_with_include_and_two_subcases() {
    let path = fixture("import/random_box.bdf");
    let out = temp_dir("import-random").join("model.toml");
    let units = ["in", "lbf-s2/in", "s"];
    let first = import(&path, &out, &options(units)).unwrap();
    let m = &first.model;
    assert_eq!(m.units.gravity, 386.08858267716535);
    assert_eq!(m.damping.modal_ratio, Some(vec![0.03]));
    assert_eq!(m.damping.structural, Some(0.06));
    assert_eq!(m.isolators[0].damping, Some([0.4, 0.4, 0.6]));
    assert_eq!(
        m.isolators.len(),
        4,
        "the mounts come from the INCLUDE file"
    );
    let e = &m.excitations[0];
    assert!((e.direction - Vector3::new(0.6, 0.0, 0.8)).norm() < 1e-15);
    // RANDPS X = 2 scales the TABRND1; log-log between 80 and 350 Hz is flat.
    assert_eq!(e.asd.level_model_units(200.0), Some(12000.0));
    assert!(
        first
            .summary
            .notes
            .iter()
            .any(|n| n.contains("subcase 1 is used"))
    );
    let mut second_options = options(units);
    second_options.subcase = Some(2);
    let second = import(&path, &out, &second_options).unwrap();
    assert_eq!(
        second.model.excitations[0].direction,
        Vector3::new(0.0, 1.0, 0.0)
    );
    let points: Vec<&str> = m.points.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(points, ["g7", "g8"]);
}

/// Runs `import` on `text` (a variant of the box deck); returns stderr after checking exit 2 and
/// that nothing was written.
fn refused(name: &str, text: &str) -> String {
    let dir = temp_dir(&format!("refused-{name}"));
    let deck = dir.join("deck.bdf");
    std::fs::write(&deck, text).unwrap();
    let toml: PathBuf = dir.join("model.toml");
    let out = import_cli(&deck, &toml, "mm,Mg,s");
    assert_exit(&out, 2);
    assert!(!toml.exists(), "{name}: a model was written");
    let leftovers: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert_eq!(leftovers.len(), 1, "{name}: {leftovers:?}");
    stderr(&out)
}

fn box_deck() -> String {
    common::fixture_text("import/box_four_mounts.bdf")
}

fn with(replace: &str, by: &str) -> String {
    let text = box_deck();
    assert!(text.contains(replace), "{replace}");
    text.replacen(replace, by, 1)
}

#[test]
fn refusals_name_the_card_its_id_and_its_line() {
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "flexible",
            with(
                "$ ---- mounts",
                "CBAR    900     1       5001    5003    1.      0.      0.",
            ),
            "line 49: CBAR 900: CBAR is a flexible element; only a rigid body on isolators",
        ),
        (
            "two-bodies",
            with(
                "RBE2    802     5003    123456  5011    5012    5020",
                "RBE2    802     5011    123456  5012    5020\nCONM2   73      5011            0.002",
            ),
            "line 49: CONM2 73: two bodies not tied together",
        ),
        (
            "massless",
            box_deck()
                .replace(
                    "CONM2   71      5001            0.010",
                    "CONM2   71      5001            0.0",
                )
                .replace("CONM2,72,5003,,0.004", "CONM2,72,5003,,0.0"),
            "a body without mass",
        ),
        (
            "spring-within-body",
            with(
                "CELAS2  31      450.    5002    1       6002    1",
                "CELAS2  31      450.    5010    1       5011    1",
            ),
            "line 54: CELAS2 31: a spring between two grids of the rigid body",
        ),
        (
            "spring-to-nowhere",
            with(
                "SPC1    3       123456  6002    6010",
                "SPC1    3       123456  6003    6010",
            ),
            "CELAS2 31: GRID 6002 is neither on the rigid body nor grounded",
        ),
        (
            "undefined-system",
            with("CBUSH,12,22,6011,5011,,,,30", "CBUSH,12,22,6011,5011,,,,31"),
            "line 51: CBUSH 12: coordinate system 31 is not defined",
        ),
        (
            "circular-system",
            with(
                "CORD2R  10      0       100.",
                "CORD2R  10      20      100.",
            ),
            "line 17: CORD2R 10: circular coordinate system reference: GRID 5002 -> system 10 -> system 20 -> system 10",
        ),
        (
            "duplicate-id",
            with("CELAS2,43,200.", "CELAS2,42,200."),
            "line 60: CELAS2 42: duplicate structural element id 42 (also CELAS2 at line 59)",
        ),
        (
            "missing-property",
            with("PBUSH   21      K", "PBUSH   23      K"),
            "line 50: CBUSH 11: property PBUSH 21 is not defined",
        ),
        (
            "frequency-dependent",
            with("$ ---- mounts", "PBUSHT  21      K       7"),
            "line 49: PBUSHT 21: PBUSHT: frequency-dependent or nonlinear isolator properties are not represented",
        ),
        (
            "duplicate-grid",
            with("GRID    5020    10", "GRID    5011    10"),
            "GRID 5011: duplicate GRID id",
        ),
    ];
    for (name, text, expected) in cases {
        let message = refused(name, &text);
        assert!(message.contains(expected), "{name}: {message}");
        assert!(message.contains("deck.bdf"), "{name}: {message}");
    }
}

#[test]
fn units_are_checked_before_anything_is_read() {
    let toml = temp_dir("import-units").join("m.toml");
    let out = import_cli(&fixture("import/box_four_mounts.bdf"), &toml, "mm,tons,s");
    assert_exit(&out, 2);
    assert!(stderr(&out).contains("mass \"tons\": expected one of Mg, t, tonne, kg, g"));
    assert!(!Path::new(&toml).exists());
}

/// FREQ3 and FREQ5 (grids that follow the modes) come in as the model's "between-modes" and
/// "fractions" spacings, with Nastran's defaults for blank fields.
#[test]
fn freq3_and_freq5_follow_the_modes() {
    use isoverify::model::FrequencySpec;
    let dir = temp_dir("import-freq35");
    let deck = dir.join("deck.bdf");
    let base = common::fixture_text("import/random_box.bdf");
    let line = "FREQ4,20,10.,1000.,0.05,11";
    assert!(base.contains(line));
    let text = base.replacen(
        line,
        "FREQ3,20,10.,1000.,LOG,,2.\nFREQ5,20,,1000.,0.9,1.0,1.1",
        1,
    );
    std::fs::write(&deck, text).unwrap();
    let includes = ["random_box_mounts.inc"];
    for inc in includes {
        std::fs::copy(fixture(&format!("import/{inc}")), dir.join(inc)).unwrap();
    }
    let out = dir.join("model.toml");
    // The model is built from the TOML text the import writes, so this reads it back too.
    let imported = import(&deck, &out, &options(["in", "lbf-s2/in", "s"])).unwrap();
    assert!(
        imported.toml.contains("spacing = \"between-modes\""),
        "{}",
        imported.toml
    );
    let m = imported.model;
    assert_eq!(
        m.frequencies[1..],
        [
            FrequencySpec::BetweenModes {
                start: 10.0,
                stop: 1000.0,
                points: 10,
                cluster: 2.0,
                log: true,
            },
            FrequencySpec::Fractions {
                start: 0.0,
                stop: 1000.0,
                fractions: vec![0.9, 1.0, 1.1],
            },
        ]
    );
}
