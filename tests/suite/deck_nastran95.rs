//! NASTRAN-95 runs the generated decks: its natural frequencies equal the native ones, and the
//! RMS values of its XY summaries equal the native random response on the same grid.

use crate::deck_common;

use deck_common::*;
use isoverify::model::{Model, frequency_grid};
use isoverify::nastran::Solver;
use isoverify::nastran::deck::{Analysis, response_grid};
use isoverify::nastran::run::run_nastran95;
use isoverify::solve::random::{Quantity, solve_random_on};
use isoverify::solve::solve_modes;
use std::path::PathBuf;

/// NASTRAN-95 computes in single precision.
const FREQUENCY_TOLERANCE: f64 = 2e-6;
/// The large mass perturbs the response by about 1/LARGE_MASS_FACTOR (SPEC §6).
const RMS_TOLERANCE: f64 = 2e-4;

fn nastran95(test: &str) -> Option<PathBuf> {
    solver("ISOVERIFY_NASTRAN95", test)
}

fn modes_match_native(case: &str) {
    let test = format!("nastran95 modes {case}");
    let Some(exe) = nastran95(&test) else { return };
    let model = fixture(case);
    let dir = scratch(&format!("nastran95-modes-{case}"));
    let decks = write(&model, Solver::Nastran95, Analysis::Modes, None, &dir);
    let run =
        run_nastran95(&exe, None, &decks[0], TIMEOUT).unwrap_or_else(|e| panic!("{test}: {e}"));
    let fe = eigen_frequencies(&run.output);
    let native = solve_modes(&model).unwrap().frequencies_hz();
    let diff = max_relative_difference(&fe, &native);
    eprintln!("{test}: NASTRAN-95 {fe:?}, native {native:?}, max relative difference {diff:.2e}");
    assert!(diff <= FREQUENCY_TOLERANCE, "{test}: {diff:.2e}");
}

/// (quantity, grid, component 1–3, rms) of every XY summary.
fn xy_summaries(path: &std::path::Path) -> Vec<(Quantity, i64, u32, f64)> {
    results(path)
        .curves
        .iter()
        .filter_map(|c| {
            let quantity = match c.quantity.as_str() {
                "DISPLACEMENT" => Quantity::Displacement,
                "VELOCITY" => Quantity::Velocity,
                "ACCELERATION" => Quantity::Acceleration,
                _ => return None,
            };
            Some((quantity, i64::from(c.grid), c.component, c.rms?))
        })
        .collect()
}

/// `label` names the variant (scratch directory and messages); `adjust` changes the fixture.
fn random_matches_native(case: &str, label: &str, adjust: impl Fn(&mut Model)) {
    let test = format!("nastran95 random {label}");
    let Some(exe) = nastran95(&test) else { return };
    let mut model = fixture(case);
    adjust(&mut model);
    let modes = solve_modes(&model).unwrap();
    let grid = frequency_grid(&model.frequencies, &modes.frequencies_hz());
    let dir = scratch(&format!("nastran95-random-{label}"));
    let decks = write(&model, Solver::Nastran95, Analysis::Random, None, &dir);
    assert_eq!(decks.len(), model.excitations.len());
    let mut worst: f64 = 0.0;
    for (deck, excitation) in decks.iter().zip(&model.excitations) {
        let run =
            run_nastran95(&exe, None, deck, TIMEOUT).unwrap_or_else(|e| panic!("{test}: {e}"));
        let fe = xy_summaries(&run.output);
        let native = solve_random_on(
            &model,
            &modes,
            excitation,
            &grid,
            isoverify::model::RmsRule::Trapezoid,
        )
        .unwrap();
        let expected = 3 * 3 * (1 + model.points.len());
        assert_eq!(
            fe.len(),
            expected,
            "{test}: {} XY summaries, expected {expected}",
            fe.len()
        );
        for (quantity, g, c, rms) in fe {
            let component = format!("T{c}");
            let n = native
                .iter()
                .find(|r| {
                    r.quantity == quantity
                        && r.component == component
                        && response_grid(&model, &r.point) == Some(g)
                })
                .unwrap_or_else(|| {
                    panic!("{test}: no native {quantity:?} at grid {g} {component}")
                });
            // A component the drive barely excites (zero by symmetry, say) is compared against the
            // largest component of the same quantity at the same point.
            let scale = native
                .iter()
                .filter(|r| {
                    r.quantity == quantity && r.point == n.point && r.component.starts_with('T')
                })
                .map(|r| r.rms)
                .fold(0.0, f64::max);
            let diff = (rms - n.rms).abs() / n.rms.max(1e-3 * scale);
            eprintln!(
                "{test} {}: {:?} grid {g} {component}: NASTRAN-95 {rms:e}, native {:e}, relative {diff:.1e}",
                excitation.name, quantity, n.rms
            );
            worst = worst.max(diff);
            assert!(
                diff <= RMS_TOLERANCE,
                "{test} {} {quantity:?} {g} {component}: {diff:.2e}",
                excitation.name
            );
        }
    }
    eprintln!("{test}: largest relative RMS difference {worst:.2e}");
}

#[test]
fn vane1958_modes() {
    modes_match_native("vane1958");
}

#[test]
fn inclined_modes() {
    modes_match_native("inclined");
}

/// The paper's case on NASTRAN-95's own grid of SPEC §5 (1, 2, …, 2000 Hz).
#[test]
fn vane1958_random() {
    random_matches_native("vane1958", "vane1958", |m| {
        m.frequencies = vec![isoverify::model::FrequencySpec::Linear {
            start: 1.0,
            stop: 2000.0,
            step: 1.0,
        }];
    });
}

#[test]
fn inclined_random() {
    random_matches_native("inclined", "inclined", |_| {});
}

/// NASTRAN-95's SOL 11 ignores element dampers, so a damped model is refused, not written.
#[test]
fn dampers_are_refused_not_dropped() {
    let mut model = fixture("inclined");
    model.isolators[1].damping = Some([0.08, 0.05, 0.04]);
    let modes = isoverify::solve::solve_modes(&model).unwrap();
    let options = isoverify::nastran::deck::DeckOptions {
        analysis: Analysis::Random,
        width: isoverify::nastran::deck::field::FieldWidth::Large,
        base_drive: None,
    };
    let e = isoverify::nastran::deck::write_decks(&model, &modes, Solver::Nastran95, options)
        .unwrap_err();
    assert!(e.to_string().contains("\"FR\" has viscous dampers"), "{e}");
}

/// A grid that is not evenly spaced (log-spaced plus clusters around each mode) goes in as FREQ
/// with every value.
#[test]
fn inclined_random_on_log_and_modal_grid() {
    random_matches_native("inclined", "inclined-log-modal-grid", |m| {
        use isoverify::model::FrequencySpec;
        m.frequencies = vec![
            FrequencySpec::Log {
                start: 5.0,
                stop: 2000.0,
                points: 300,
            },
            FrequencySpec::Modal {
                start: 5.0,
                stop: 2000.0,
                spread: 0.1,
                points_per_mode: 21,
            },
        ];
    });
}

/// Rayleigh damping is a ζ per mode: a TABDMP1 with a point at each native frequency.
#[test]
fn inclined_random_rayleigh_damping() {
    random_matches_native("inclined", "inclined-rayleigh", |m| {
        m.damping.modal_ratio = None;
        m.damping.rayleigh = Some((10.0, 1e-4));
    });
}
