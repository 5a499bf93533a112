//! `correlate`'s mode pairing on complex transmissibilities synthesised by the test itself from a
//! modal model: the asymmetric box (six separated modes, 42–84 Hz) with its damping lightened to
//! ζ = 0.0005, driven along z, measured at the CG (T3) and at the connector (T1–T3). The test
//! computes the modes' shapes at those DOF itself (B = [I | skew(P − CG)ᵀ]) and the base-drive
//! transmissibility T(ω) = r·T + Σ ω² ψ_r Γ_r / (ω_r² − ω² + 2iζω_rω), Γ_r = φ_rᵀ M T, writes it
//! as UFF 58 complex double through the crate's own writer, and checks what quadrature picking
//! and MAC make of it.

use crate::common;

use common::{assert_exit, fixture, fixture_text, isoverify, stdout, temp_dir};
use isoverify::testdata::write::{Record, write_58};
use serde_json::Value;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

const ZETA: f64 = 0.0005;
const CG: [f64; 3] = [162.0, 94.0, 88.0];
const CONNECTOR: [f64; 3] = [290.0, 10.0, 140.0];
/// The measured lines: 35–95 Hz every 0.005 Hz, eight lines per half-power band at 42 Hz.
const START: f64 = 35.0;
const STEP: f64 = 0.005;
const LINES: usize = 12001;

fn frequencies() -> Vec<f64> {
    (0..LINES).map(|i| START + i as f64 * STEP).collect()
}

/// The rows r (the DOF's motion is r·X of the CG's six) of cg T3 and connector T1, T2, T3.
fn rows() -> [[f64; 6]; 4] {
    let a = [
        CONNECTOR[0] - CG[0],
        CONNECTOR[1] - CG[1],
        CONNECTOR[2] - CG[2],
    ];
    [
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0, 0.0, a[2], -a[1]],
        [0.0, 1.0, 0.0, -a[2], 0.0, a[0]],
        [0.0, 0.0, 1.0, a[1], -a[0], 0.0],
    ]
}

const DOFS: [(&str, &str); 4] = [
    ("cg", "T3"),
    ("connector", "T1"),
    ("connector", "T2"),
    ("connector", "T3"),
];

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The test's modal model: frequency, Γ and the shape on the four DOF, per mode.
#[derive(Clone)]
struct ModalModel {
    modes: Vec<(f64, f64, Vec<f64>)>,
}

/// The light-damped asymmetric box and its native modes (frequencies, shapes on the DOF, Γ).
fn model(test: &str) -> (PathBuf, ModalModel) {
    let d = temp_dir(&format!("pairing-model-{test}"));
    let text = fixture_text("asymmetric/model.toml")
        .replace("modal_ratio = 0.08", &format!("modal_ratio = {ZETA}"));
    let path = d.join("model.toml");
    std::fs::write(&path, text).unwrap();
    let out = isoverify(&["modes", path.to_str().unwrap(), "--json"]);
    assert_exit(&out, 0);
    let j: Value = serde_json::from_str(&stdout(&out)).unwrap();
    let m: Vec<Vec<f64>> = j["mass_matrix"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect()
        })
        .collect();
    let rows = rows();
    let modes = j["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|mode| {
            let phi: Vec<f64> = mode["shape"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            // Γ = φᵀ M T with T = [0, 0, 1, 0, 0, 0].
            let gamma: f64 = (0..6).map(|i| phi[i] * m[i][2]).sum();
            let shape = rows.iter().map(|r| dot(r, &phi)).collect();
            (mode["frequency_hz"].as_f64().unwrap(), gamma, shape)
        })
        .collect();
    (path, ModalModel { modes })
}

/// Complex transmissibility of each DOF on the lines.
fn transmissibility(m: &ModalModel) -> Vec<Vec<[f64; 2]>> {
    let rows = rows();
    (0..DOFS.len())
        .map(|c| {
            frequencies()
                .iter()
                .map(|f| {
                    let w = 2.0 * PI * f;
                    let (mut re, mut im) = (rows[c][2], 0.0);
                    for (fr, gamma, shape) in &m.modes {
                        let wr = 2.0 * PI * fr;
                        let (a, b) = (wr * wr - w * w, 2.0 * ZETA * wr * w);
                        let k = w * w * shape[c] * gamma / (a * a + b * b);
                        re += k * a;
                        im -= k * b;
                    }
                    [re, im]
                })
                .collect()
        })
        .collect()
}

/// A UFF 58 record of complex double ordinates on the even lines, through the crate's writer:
/// the writer writes real doubles, so it gets the interleaved (re, im) words and its record 7
/// is turned into ordinate type 6 with N complex points.
fn complex_record(name: &str, node: i64, direction: i64, values: &[[f64; 2]]) -> String {
    let f = frequencies();
    let words: Vec<f64> = values.iter().flat_map(|v| *v).collect();
    let text = write_58(&[Record {
        name,
        description: "jet-z",
        function_type: 5,
        response_entity: "box",
        response_node: node,
        response_direction: direction,
        ordinate_type: 12,
        ordinate_label: "transmissibility",
        ordinate_unit: "g/g",
        frequencies: &f,
        values: &words,
    }]);
    let real = format!("{:>10}{:>10}{:>10}", 4, words.len(), 1);
    let complex = format!("{:>10}{:>10}{:>10}", 6, values.len(), 1);
    assert!(text.contains(&real));
    text.replacen(&real, &complex, 1)
}

/// run.uff (the flat control PSD, then the four transmissibilities) and plan.toml in `d`.
fn write_run(d: &Path, values: &[Vec<[f64; 2]>]) -> PathBuf {
    let f = frequencies();
    let control = vec![0.01; f.len()];
    let mut uff = write_58(&[Record {
        name: "control",
        description: "jet-z",
        function_type: 9,
        response_entity: "table",
        response_node: 1,
        response_direction: 3,
        ordinate_type: 12,
        ordinate_label: "acceleration",
        ordinate_unit: "g^2/Hz",
        frequencies: &f,
        values: &control,
    }]);
    let mut plan =
        String::from("[[control]]\nexcitation = \"jet-z\"\nfile = \"run.uff\"\nrecord = 1\n");
    for (c, ((point, component), v)) in DOFS.iter().zip(values).enumerate() {
        uff += &complex_record(&format!("{point} {component}"), c as i64 + 2, 3, v);
        plan += &format!(
            "\n[[channel]]\nfile = \"run.uff\"\nrecord = {}\npoint = \"{point}\"\ncomponent = \"{component}\"\nkind = \"transmissibility\"\nexcitation = \"jet-z\"\n",
            c + 2
        );
    }
    std::fs::write(d.join("run.uff"), uff).unwrap();
    let path = d.join("plan.toml");
    std::fs::write(&path, plan).unwrap();
    path
}

use common::correlate_json as correlate;

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The test is the model itself: every mode found, each pairs with its own analysis mode at
/// MAC 1 (to 1e-6, the other modes' share of Im H at ζ = 0.0005), at its frequency to a line.
#[test]
fn shapes_of_the_model_pair_exactly() {
    let (model_path, m) = model("exact");
    let d = temp_dir("pairing-exact");
    let plan = write_run(&d, &transmissibility(&m));
    let (out, j) = correlate(
        &model_path,
        &plan,
        &["-o", d.join("report").to_str().unwrap()],
    );
    assert_exit(&out, 0);
    let modes = j["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 6, "{modes:?}");
    for (n, p) in modes.iter().enumerate() {
        assert_eq!(p["analysis_mode"], n + 1);
        let mac = p["mac"].as_f64().unwrap();
        assert!(mac > 1.0 - 1e-6, "test mode {}: MAC {mac}", n + 1);
        let (test_hz, analysis_hz) = (
            p["test_hz"].as_f64().unwrap(),
            p["analysis_hz"].as_f64().unwrap(),
        );
        assert_eq!(analysis_hz, m.modes[n].0);
        assert!(
            (test_hz - analysis_hz).abs() < STEP,
            "{test_hz} vs {analysis_hz}"
        );
        // The half-power band of a lightly damped mode: 2ζf.
        let bw = p["half_power_bandwidth_hz"].as_f64().unwrap();
        assert!((bw / (2.0 * ZETA * analysis_hz) - 1.0).abs() < 0.1, "{bw}");
        assert_eq!(p["close_modes"], false);
    }
    let set = &j["mode_pairing"][0];
    assert_eq!(set["mac_matrix"].as_array().unwrap().len(), 6);
    assert!(set["unobservable_modes"].as_array().unwrap().is_empty());
    // Off the diagonal the matrix is the MAC of the analysis shapes themselves on the DOF.
    let row = f64s(&set["mac_matrix"][0]);
    let (a, b) = (&m.modes[0].2, &m.modes[1].2);
    let expected = dot(a, b).powi(2) / (dot(a, a) * dot(b, b));
    assert!((row[1] - expected).abs() < 1e-4, "{} vs {expected}", row[1]);
    let md = std::fs::read_to_string(d.join("report/correlation.md")).unwrap();
    assert!(md.contains("## Mode pairing"));
    assert!(md.contains("correlate-mac-01.png"));
    assert!(d.join("report/correlate-mac-01.png").is_file());
}

/// The test's second mode shape turned by θ away from the analysis's, within the measured DOF
/// (ψ' = cos θ·ψ + sin θ·|ψ|·u with u ⊥ ψ, |u| = 1), so MAC(ψ', ψ) = cos²θ exactly: 10° passes
/// (0.970), 20° fails the 0.9 limit (0.883) and the exit is 1.
#[test]
fn a_rotated_shape_gives_cos_squared() {
    let (model_path, nominal) = model("rotated");
    for (degrees, passes) in [(10.0f64, true), (20.0, false)] {
        let mut m = nominal.clone();
        let psi = m.modes[1].2.clone();
        // u: the connector-T2 axis made orthogonal to ψ.
        let e = [0.0, 0.0, 1.0, 0.0];
        let k = dot(&e, &psi) / dot(&psi, &psi);
        let u: Vec<f64> = e.iter().zip(&psi).map(|(e, p)| e - k * p).collect();
        let (nu, npsi) = (dot(&u, &u).sqrt(), dot(&psi, &psi).sqrt());
        let th = degrees.to_radians();
        m.modes[1].2 = psi
            .iter()
            .zip(&u)
            .map(|(p, u)| th.cos() * p + th.sin() * npsi * u / nu)
            .collect();
        let d = temp_dir(&format!("pairing-rotated-{degrees}"));
        let plan = write_run(&d, &transmissibility(&m));
        let (out, j) = correlate(&model_path, &plan, &[]);
        let p = &j["modes"][1];
        assert_eq!(p["analysis_mode"], 2, "{degrees}°: {p}");
        let mac = p["mac"].as_f64().unwrap();
        assert!(
            (mac - th.cos().powi(2)).abs() < 1e-3,
            "{degrees}°: MAC {mac} vs {}",
            th.cos().powi(2)
        );
        let check = &p["checks"][0];
        assert_eq!(check["kind"], "pairing-mac");
        assert_eq!(check["pass"], passes, "{degrees}°");
        assert_eq!(j["modes"][0]["checks"][0]["pass"], true);
        if !passes {
            assert_exit(&out, 1);
            assert_eq!(j["verdict"], "fail");
        }
    }
}

/// The test's first mode moved to 0.9 of a half-power bandwidth above its third (52.42 Hz):
/// the sum shows one peak, the channels two; the pair is flagged, and the shape picked at the
/// weaker peak mixes both modes (MAC well under 0.9) — why the flag is there.
#[test]
fn close_modes_are_flagged() {
    let (model_path, nominal) = model("close");
    let mut m = nominal.clone();
    let f3 = m.modes[2].0;
    let moved = f3 * (1.0 + 0.9 * 2.0 * ZETA);
    m.modes[0].0 = moved;
    let d = temp_dir("pairing-close");
    let plan = write_run(&d, &transmissibility(&m));
    let (_, j) = correlate(&model_path, &plan, &[]);
    let set = &j["mode_pairing"][0];
    let close = set["close_peaks"].as_array().unwrap();
    assert_eq!(close.len(), 1, "{set}");
    let pair = f64s(&close[0]);
    assert!((pair[0] - f3).abs() < 2.0 * STEP, "{pair:?}");
    assert!((pair[1] - moved).abs() < 2.0 * STEP, "{pair:?}");
    let flagged: Vec<bool> = j["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["close_modes"].as_bool().unwrap())
        .collect();
    assert_eq!(flagged, [false, true, true, false, false, false]);
    assert!(j["modes"][2]["mac"].as_f64().unwrap() < 0.9);
}

/// PSD and magnitude-only channels give no `modes` and a note, not an error.
#[test]
fn no_complex_frfs_no_pairing() {
    let model = fixture("vane1958/model.toml");
    let plan = fixture("shaker-test/plan.toml");
    let (out, j) = correlate(&model, &plan, &[]);
    assert_exit(&out, 0);
    assert!(j.get("modes").is_none());
    assert!(j.get("mode_pairing").is_none());
    let notes = j["notes"].as_array().unwrap();
    assert!(
        notes[0].as_str().unwrap().contains("1 magnitude-only"),
        "{notes:?}"
    );
    // PSD channels only.
    let d = temp_dir("pairing-psd-only");
    let text = fixture_text("shaker-test/plan.toml").replace("fe = [", "# fe = [");
    let psd_only = text
        .split("[[channel]]\nname = \"transmissibility")
        .next()
        .unwrap();
    std::fs::write(d.join("plan.toml"), psd_only).unwrap();
    std::fs::copy(fixture("shaker-test/run1.uff"), d.join("run1.uff")).unwrap();
    let (out, j) = correlate(&model, &d.join("plan.toml"), &[]);
    assert_exit(&out, 0);
    assert!(j.get("modes").is_none());
    assert!(
        j["notes"][0].as_str().unwrap().contains("no complex FRF"),
        "{}",
        j["notes"]
    );
}
