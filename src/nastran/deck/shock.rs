//! Shock pulses (SPEC §16): a modal transient run per `[[shock]]` — MSC/NX SOL 112, NASTRAN-95
//! rigid format 12 — with the base driven by the large mass through TLOAD1 (as the random decks
//! drive it), the pulse in a TABLED1 holding the knots the native solution's SRS uses (a
//! half-sine in fine chords), padded with a zero past the last step because TABLED1
//! extrapolates beyond its end points, and a TSTEP that resolves the pulse and the modes with
//! output at every step.

use super::*;
use crate::shock::{ShockSolution, input_knots, solve_shock};

/// A shock deck's time stepping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeSteps {
    pub step_s: f64,
    pub count: usize,
}

/// Δt: the native solution's sample step (the shortest piece of the pulse / 20 and a twentieth
/// of the highest mode's period), at most T/50, rounded down to 1, 2, 2.5 or 5 × 10ⁿ so that
/// the pulse's breakpoints at round times fall on steps; the steps cover the native window.
pub fn time_steps(solution: &ShockSolution) -> TimeSteps {
    let bound = solution.max_step_s.min(solution.pulse.duration_s / 50.0);
    let decade = 10f64.powf(bound.log10().floor());
    let mantissa = [5.0, 2.5, 2.0, 1.0]
        .into_iter()
        .find(|&m| m * decade <= bound * (1.0 + 1e-12))
        .unwrap_or(1.0);
    let step_s = mantissa * decade;
    TimeSteps {
        step_s,
        count: (solution.window_s / step_s - 1e-9).ceil() as usize,
    }
}

/// The native solution of a deck's pulse (for its window and step).
pub(super) fn native_shock(deck: &Deck, shock: &Shock) -> Result<ShockSolution> {
    solve_shock(deck.model, deck.modes, shock)
}

/// The shock's base drive, pulse and time steps: the large mass along the pulse's direction,
/// TLOAD1 of the pulse table on its DAREA, TABLED1 and TSTEP. `table_axes` writes TABLED1's
/// LINEAR LINEAR (MSC).
pub(super) fn shock_drive(
    w: &mut CardWriter,
    deck: &Deck,
    shock: &Shock,
    rbe2: &'static str,
    table_axes: bool,
) -> Result<()> {
    let native = native_shock(deck, shock)?;
    let steps = time_steps(&native);
    large_mass(w, deck, &shock.direction, rbe2)?;
    w.comment("pulse: TLOAD1 of TABLED1 61 on the large mass (a unit load is a unit acceleration)");
    w.card(&Card::new(
        "TLOAD1",
        vec![
            Field::Int(DLOAD_SET),
            Field::Int(EXCITE_SET),
            Field::Blank,
            Field::Int(0),
            Field::Int(PULSE_TABLE),
        ],
    ))?;
    let mut knots = pulse_knots(shock);
    let end = (steps.count + 1) as f64 * steps.step_s;
    if end > knots[knots.len() - 1].0 {
        knots.push((end, 0.0));
    }
    w.comment(&format!(
        "  {} knots in length/s^2 (a half-sine in chords), zero to {end:e} s: TABLED1 extrapolates beyond its ends",
        knots.len()
    ));
    tabled1(w, PULSE_TABLE, table_axes, knots)?;
    let highest = deck.modes.frequencies_hz().into_iter().fold(0.0, f64::max);
    w.comment(&format!(
        "time steps: {} of {:e} s over the window {:e} s, output at every step",
        steps.count, steps.step_s, native.window_s
    ));
    w.comment(&format!(
        "  (<= T/50 = {:.3e} s, <= 1/(20 f_max) = {:.3e} s at f_max = {highest:.4} Hz)",
        native.pulse.duration_s / 50.0,
        1.0 / (20.0 * highest)
    ));
    w.card(&Card::new(
        "TSTEP",
        vec![
            Field::Int(TSTEP_SET),
            Field::Int(steps.count as i64),
            Field::Real(steps.step_s),
            Field::Int(1),
        ],
    ))
}

/// The pulse as the deck tabulates it: the native solution's knots (`shock::input_knots`)
/// without repeats; a jump stays as two values at one time.
pub fn pulse_knots(shock: &Shock) -> Vec<(f64, f64)> {
    let (times, values) = input_knots(shock);
    let mut knots: Vec<(f64, f64)> = Vec::with_capacity(times.len() + 1);
    for (&t, &a) in times.iter().zip(&values) {
        if knots.last() != Some(&(t, a)) {
            knots.push((t, a));
        }
    }
    knots
}

/// What a shock deck needs from the model, refused before anything is written.
pub(super) fn shocks_of(model: &Model) -> Result<&[Shock]> {
    if model.shocks.is_empty() {
        return Err(Error::Unsupported(
            "a shock deck needs at least one [[shock]]".into(),
        ));
    }
    Ok(&model.shocks)
}
