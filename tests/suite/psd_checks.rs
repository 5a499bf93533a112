//! The PSD checks on a case they were not tuned to: `fixtures/asymmetric` (focalised and rear
//! mounts, one mount 12 % stiffer, ζ = 0.08, offset CG with products of inertia, the jet profile
//! along z), stored by `verify --solver nastran95`. Its NASTRAN-95 curves pass identical-model;
//! the same curves with a fault put in by hand must fail, and round-off noise must not.

use crate::common;
use common::*;
use isoverify::compare::case::Manifest;
use isoverify::compare::{Comparison, FeFile, Request, Tolerances, compare};
use isoverify::model::Model;
use isoverify::nastran::results::Curve;
use isoverify::solve::solve_modes;

const RANDOM: &str = "asymmetric/nastran95/model_nastran95_random_jet-z.out";

/// The stored NASTRAN-95 random output, with `fault` applied to every PSD curve, against the
/// native solution under identical-model.
fn compared(fault: impl Fn(&mut Curve)) -> Comparison {
    let model = Model::load(&fixture("asymmetric/model.toml")).expect("asymmetric model");
    let native = solve_modes(&model).expect("modes");
    let mut file = FeFile::load(&fixture(RANDOM)).expect("stored output");
    file.excitation = Some("jet-z".into());
    for curve in file.results.curves.iter_mut().filter(|c| c.kind == "PSDF") {
        fault(curve);
    }
    let files = [file];
    compare(
        &model,
        &native,
        Request::case(&files, Tolerances::identical_model()),
    )
    .expect("comparison")
}

fn failed(c: &Comparison) -> Vec<String> {
    c.checks
        .iter()
        .filter(|k| !k.pass)
        .map(|k| format!("{} {}", k.kind, k.subject))
        .collect()
}

/// The case as stored passes `check`, and its worst PSD figures stay where they were measured.
#[test]
fn the_asymmetric_case_passes_identical_model() {
    let out = isoverify(&["check", &fixture("asymmetric").display().to_string()]);
    assert_exit(&out, 0);
    let stored = Manifest::load(&fixture("asymmetric"))
        .and_then(|m| m.verified_files(&fixture("asymmetric")))
        .expect("manifest matches");
    assert_eq!(stored.len(), 2);
    let c = compared(|_| {});
    assert!(failed(&c).is_empty(), "{:?}", failed(&c));
    // 18 curves (CG and connector, three quantities, T1–T3), each a dB and a band check.
    assert_eq!(c.psd.len(), 18);
    assert_eq!(c.checks.iter().filter(|k| k.kind == "psd").count(), 18);
    assert_eq!(c.checks.iter().filter(|k| k.kind == "psd-band").count(), 18);
    let worst = c.psd.iter().map(|p| p.max_db).fold(0.0, f64::max);
    // Single precision: a few 1e-4 dB inside the 60 dB range, far inside 0.01 dB.
    assert!(worst > 1e-5 && worst < 2e-3, "{worst}");
    let worst_band = c.psd.iter().map(|p| p.band_db.abs()).fold(0.0, f64::max);
    assert!(worst_band < 1e-4, "{worst_band}");
    // The cross-axis CG T1 curve spans many decades: much of it lies below the range.
    let cg_t1 = c
        .psd
        .iter()
        .find(|p| p.point == "cg" && p.component == "T1")
        .expect("cg T1");
    assert!(cg_t1.excluded_pct > 30.0, "{}", cg_t1.excluded_pct);
    assert!(!cg_t1.round_off);
}

/// What the dynamic range is for: over the whole curve, NASTRAN-95's round-off at −150 dB and
/// below fails the 0.01 dB limit although the RMS agrees to 4e-4 %.
#[test]
fn without_the_dynamic_range_round_off_fails() {
    let model = Model::load(&fixture("asymmetric/model.toml")).expect("model");
    let native = solve_modes(&model).expect("modes");
    let mut file = FeFile::load(&fixture(RANDOM)).expect("stored output");
    file.excitation = Some("jet-z".into());
    let files = [file];
    let mut whole_curve = Tolerances::identical_model();
    whole_curve.psd_dynamic_range_db = 400.0;
    let c = compare(&model, &native, Request::case(&files, whole_curve)).expect("comparison");
    let failures = failed(&c);
    assert!(!failures.is_empty());
    assert!(failures.iter().all(|f| f.contains("cg")), "{failures:?}");
    assert!(c.rms.iter().all(|r| r.delta_pct.abs() < 1e-3));
}

/// Small random-looking factors from a fixed sequence (a linear congruential generator).
struct Noise(u64);

impl Noise {
    /// A factor in [0.5, 1.5).
    fn factor(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        0.5 + (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn noise_below_minus_80_db_passes() {
    let noise = std::cell::RefCell::new(Noise(7));
    let c = compared(|curve| {
        let peak = curve.points.iter().map(|p| p[1]).fold(0.0, f64::max);
        let mut points = curve.points.to_vec();
        for p in &mut points {
            if p[1] < peak * 1e-8 {
                p[1] *= noise.borrow_mut().factor();
            }
        }
        curve.points = points.into();
    });
    assert!(failed(&c).is_empty(), "{:?}", failed(&c));
    // The noise was there: every CG T1 curve reaches below −80 dB.
    let noisy: Vec<_> = c
        .psd
        .iter()
        .filter(|p| {
            let peak = p.curve.iter().map(|q| q[2]).fold(0.0, f64::max);
            p.curve.iter().any(|q| q[2] < peak * 1e-8)
        })
        .collect();
    assert!(noisy.len() >= 3, "{}", noisy.len());
}

/// The band holding the largest share of the CG T3 displacement's mean square (≥ 10 %), raised
/// by 0.5 dB: both the dB and the band check fail, at that band.
#[test]
fn half_a_db_in_a_band_holding_a_tenth_of_the_mean_square_fails() {
    let clean = compared(|_| {});
    let Some(target) = clean
        .psd
        .iter()
        .find(|p| p.point == "cg" && p.quantity.name() == "displacement" && p.component == "T3")
    else {
        panic!("no cg displacement T3");
    };
    // The band the clean comparison names as the worst holds ≥ 10 %; any band that does will do.
    let bands = isoverify::compare::psd::band_differences(
        &target.curve.iter().map(|p| p[0]).collect::<Vec<_>>(),
        &target.curve.iter().map(|p| p[1]).collect::<Vec<_>>(),
        &target.curve.iter().map(|p| p[2]).collect::<Vec<_>>(),
        0.10,
    );
    let Some(band) = bands
        .iter()
        .max_by(|a, b| a.share.total_cmp(&b.share))
        .map(|b| b.band)
    else {
        panic!("no band holds 10 %");
    };
    let c = compared(|curve| {
        if curve.grid == 1 && curve.component == 3 && curve.quantity.starts_with("DISP") {
            let mut points = curve.points.to_vec();
            for p in &mut points {
                if p[0] >= band.lower_hz && p[0] < band.upper_hz {
                    p[1] *= 10f64.powf(0.05);
                }
            }
            curve.points = points.into();
        }
    });
    let failures = failed(&c);
    assert_eq!(failures.len(), 2, "{failures:?}");
    assert!(
        failures.iter().all(|f| f.contains("cg displacement T3")),
        "{failures:?}"
    );
    let Some(hit) = c
        .psd
        .iter()
        .find(|p| p.point == "cg" && p.quantity.name() == "displacement" && p.component == "T3")
    else {
        panic!("no cg displacement T3");
    };
    assert!((hit.max_db - 0.5).abs() < 1e-3, "{}", hit.max_db);
    // The band's mean square moves by the full 0.5 dB where the whole band was raised.
    assert!((hit.band_db - 0.5).abs() < 0.05, "{}", hit.band_db);
    assert_eq!(hit.band_hz, band.centre_hz);
}

/// Every response moved up in frequency by 1 % (FE(f) read at f / 1.01, log-log interpolated):
/// the resonances no longer line up, and every curve fails.
#[test]
fn a_resonance_moved_by_one_per_cent_fails() {
    let c = compared(|curve| {
        let original = curve.points.to_vec();
        let at = |f: f64| {
            let i = original
                .partition_point(|p| p[0] < f)
                .clamp(1, original.len() - 1);
            let ([f0, y0], [f1, y1]) = (original[i - 1], original[i]);
            if y0 <= 0.0 || y1 <= 0.0 {
                return y0;
            }
            let t = (f / f0).ln() / (f1 / f0).ln();
            (y0.ln() + t * (y1.ln() - y0.ln())).exp()
        };
        curve.points = original.iter().map(|&[f, _]| [f, at(f / 1.01)]).collect();
    });
    let db_failures = c
        .checks
        .iter()
        .filter(|k| k.kind == "psd" && !k.pass)
        .count();
    let band_failures = c
        .checks
        .iter()
        .filter(|k| k.kind == "psd-band" && !k.pass)
        .count();
    assert_eq!((db_failures, band_failures), (18, 18));
    // ζ = 0.08: a 1 % shift is an eighth of the half-power bandwidth, about 0.5 dB on a flank.
    let smallest = c.psd.iter().map(|p| p.max_db).fold(f64::MAX, f64::min);
    assert!(smallest > 0.1, "{smallest}");
}

/// The paper's case under a z drive: T1 and T2 at the CG are round-off (below 60 dB of T3 at
/// every frequency), so they are judged by their RMS against T3, never dB by dB; T3's figures
/// hold.
#[test]
fn round_off_components_are_judged_by_rms() {
    let model = Model::load(&fixture("vane1958/model.toml")).expect("vane1958");
    let native = solve_modes(&model).expect("modes");
    let mut file = FeFile::load(&fixture(
        "vane1958/nastran95/model_nastran95_random_flat-z.out",
    ))
    .expect("stored output");
    file.excitation = Some("flat-z".into());
    let files = [file];
    let c = compare(
        &model,
        &native,
        Request::case(&files, Tolerances::identical_model()),
    )
    .expect("comparison");
    assert!(failed(&c).is_empty(), "{:?}", failed(&c));
    let round_off: Vec<&str> = c
        .psd
        .iter()
        .filter(|p| p.round_off)
        .map(|p| p.component.as_str())
        .collect();
    assert_eq!(round_off, ["T1", "T2", "T1", "T2", "T1", "T2"]);
    let psd_checked: Vec<&str> = c
        .checks
        .iter()
        .filter(|k| k.kind == "psd")
        .map(|k| k.subject.as_str())
        .collect();
    assert_eq!(psd_checked.len(), 3);
    assert!(
        psd_checked.iter().all(|s| s.contains(" T3 ")),
        "{psd_checked:?}"
    );
    assert_eq!(
        c.checks
            .iter()
            .filter(|k| k.kind == "rms" && !k.subject.contains("T3"))
            .count(),
        6
    );
    // Paper Table 8 on 1..2000 Hz with the large-mass drive: 1.774270 mm printed by NASTRAN-95.
    let t3 = c
        .rms
        .iter()
        .find(|r| r.point == "cg" && r.component == "T3" && r.quantity.name() == "displacement")
        .expect("cg T3 RMS");
    assert!((t3.fe - 1.774270).abs() < 1e-6, "{}", t3.fe);
}
