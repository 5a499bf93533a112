//! NASTRAN-95 (COSMIC): SOL 3 normal modes, SOL 11 modal frequency response with RANDOM, SOL 12
//! modal transient per shock pulse, and SOL 1 statics with a GRAV subcase per sustained load.
//! It has no CBUSH, so each isolator is three CELAS2 between body and base grids that both carry
//! the isolator's CORD2R as CD (and three more on components 4–6 for rotational stiffness); RBE2 is spelled CRBE2; the base is driven by a large mass; TABDMP1
//! holds g = 2ζ; TABRND1 interpolates linearly, so the log-log profile is densified.
//!
//! Viscous isolator dampers are refused for random decks: rigid format 11 builds no element
//! damping matrix (its EMG call produces stiffness and mass only), so a CDAMP2 is silently
//! ignored — a run with CDAMP2 gave the undamped RMS to the last digit. (A DMIG for B2PP would
//! carry them, but NASTRAN-95's bulk sort does not keep a DMIG header ahead of its columns.)
//! The transient carries them as transfer functions (TF, selected by TFL), which rigid format 12
//! adds to B2PP and projects on the modes as coupled modal damping: with them its peaks
//! matched the native direct solution of the asymmetric case to the time step's error (0.5 % at
//! Δt = 0.25 ms, 0.2 % at half that step).

use super::field::{Card, CardWriter, Field};
use super::{
    Analysis, BaseDrive, Deck, DeckFile, DeckWriter, asd_breakpoints, assemble, base_grid,
    body_and_isolators, body_grid, celas2_id, damping_table, eigr_givens, frequencies,
    large_mass_drive, modes_deck, randps, shock_drive, shocks_of, static_deck, tabrnd1,
    unit_load_table, upper_frequency,
};
use super::{BaseMotion, TF_SET};
use crate::error::{Error, Result};
use crate::nastran::card::Celas2;

pub const MODES_TEMPLATE: &str = include_str!("../../../bdf_templates/nastran95_modes.inp");
pub const RANDOM_TEMPLATE: &str = include_str!("../../../bdf_templates/nastran95_random.inp");
pub const STATIC_TEMPLATE: &str = include_str!("../../../bdf_templates/nastran95_static.inp");
pub const SHOCK_TEMPLATE: &str = include_str!("../../../bdf_templates/nastran95_shock.inp");

/// Largest relative deviation the densified linear TABRND1 may have from the log-log profile.
const DENSIFY_TOLERANCE: f64 = 1e-6;

pub struct Nastran95;

impl DeckWriter for Nastran95 {
    fn write(&self, deck: &Deck) -> Result<Vec<DeckFile>> {
        let m = deck.model;
        match (deck.options.analysis, deck.options.base_drive) {
            (Analysis::Modes | Analysis::Shock, Some(_)) => {
                return Err(Error::Unsupported(
                    "--base-drive applies to random decks only".into(),
                ));
            }
            (Analysis::Random, Some(BaseDrive::Spcd)) => {
                return Err(Error::Unsupported(
                    "NASTRAN-95 decks drive the base with a large mass; --base-drive spcd is for MSC/NX".into(),
                ));
            }
            _ => {}
        }
        match deck.options.analysis {
            Analysis::Shock => {
                let mut out = Vec::new();
                for s in shocks_of(m)? {
                    let mut w = CardWriter::new(deck.options.width);
                    structure(&mut w, deck)?;
                    dampers(&mut w, deck)?;
                    shock_drive(&mut w, deck, s, "CRBE2", false)?;
                    // Six modes of the body and the large mass's near-zero rigid-body mode.
                    eigr_givens(&mut w, deck, 7)?;
                    w.card(&Card::new("PARAM", vec!["LMODES".into(), Field::Int(7)]))?;
                    damping_table(&mut w, deck, None, 2.0)?;
                    out.push(assemble(
                        deck,
                        SHOCK_TEMPLATE,
                        Some(&BaseMotion::shock(s)),
                        &[],
                        &tfl(deck),
                        w.finish(),
                        "inp",
                    )?);
                }
                Ok(out)
            }
            Analysis::Static => {
                let mut w = CardWriter::new(deck.options.width);
                structure(&mut w, deck)?;
                static_deck(deck, w, STATIC_TEMPLATE, "inp")
            }
            Analysis::Modes => {
                let mut w = CardWriter::new(deck.options.width);
                structure(&mut w, deck)?;
                modes_deck(deck, w, |w| eigr_givens(w, deck, 6), MODES_TEMPLATE, "inp")
            }
            Analysis::Random => {
                if m.damping.structural.is_some() {
                    return Err(Error::Unsupported(
                        "the model has structural damping; isoverify writes no NASTRAN-95 equivalent \
                         (use --dialect msc, whose PBUSH GE carries it)"
                            .into(),
                    ));
                }
                if let Some(iso) = m.isolators.iter().find(|i| i.damping.is_some()) {
                    return Err(Error::Unsupported(format!(
                        "isolator \"{}\" has viscous dampers, which NASTRAN-95's modal frequency response \
                         (SOL 11) ignores: a CDAMP2 there gives the undamped answer (use --dialect msc)",
                        iso.name
                    )));
                }
                if m.excitations.is_empty() {
                    return Err(Error::Unsupported(
                        "a random deck needs at least one [[excitation]]".into(),
                    ));
                }
                let mut out = Vec::new();
                for e in &m.excitations {
                    let mut w = CardWriter::new(deck.options.width);
                    structure(&mut w, deck)?;
                    large_mass_drive(&mut w, deck, e, "CRBE2", None)?;
                    // Six modes of the body and the large mass's near-zero rigid-body mode.
                    eigr_givens(&mut w, deck, 7)?;
                    w.card(&Card::new("PARAM", vec!["LMODES".into(), Field::Int(7)]))?;
                    let grid = frequencies(&mut w, deck)?;
                    damping_table(&mut w, deck, None, 2.0)?;
                    unit_load_table(
                        &mut w,
                        upper_frequency(deck.modes).max(grid[grid.len() - 1]) * 10.0,
                        false,
                    )?;
                    randps(&mut w)?;
                    let (table, bound) = densify(&asd_breakpoints(e, &grid)?);
                    w.comment(
                        "base ASD in (length/s^2)^2/Hz: g^2/Hz times g^2 in the TABRND1 values, RANDPS factor 1;",
                    );
                    w.comment(&format!(
                        "  densified to {} points for linear interpolation; largest relative deviation {bound:.1e}",
                        table.len()
                    ));
                    tabrnd1(&mut w, None, &table)?;
                    out.push(assemble(
                        deck,
                        RANDOM_TEMPLATE,
                        Some(&BaseMotion::excitation(e)),
                        &["XYPRINT,XYPUNCH"],
                        "",
                        w.finish(),
                        "inp",
                    )?);
                }
                Ok(out)
            }
        }
    }
}

/// Body, isolator grids in their CORD2R, and a CELAS2 per axis.
fn structure(w: &mut CardWriter, deck: &Deck) -> Result<()> {
    let m = deck.model;
    body_and_isolators(w, m, true, "CRBE2")?;
    w.comment("isolators: CELAS2 1000+10i+a body -> base along CORD2R i axis a");
    for (i, iso) in m.isolators.iter().enumerate() {
        // Along p, q, r always; about them only where the isolator has rotational stiffness.
        let springs = iso.stiffness.iter().chain(&iso.rotational).enumerate();
        for (a, &k) in springs.filter(|&(a, &k)| a < 3 || k != 0.0) {
            let c = a as i64 + 1;
            let spring = Celas2 {
                eid: celas2_id(i, a),
                k,
                g1: Some(body_grid(i)),
                c1: Some(c),
                g2: Some(base_grid(i)),
                c2: Some(c),
                ge: 0.0,
            };
            w.card(&spring.card())?;
        }
    }
    Ok(())
}

/// The isolators' viscous dampers as transfer functions: for damper c along axis a of isolator
/// i, the rows of its body and base grid each get c·u̇ of their own and −c·u̇ of the other (the
/// damper's matrix [[c, −c], [−c, c]]), both grids carrying the isolator's CORD2R.
fn dampers(w: &mut CardWriter, deck: &Deck) -> Result<()> {
    let m = deck.model;
    if m.isolators.iter().all(|i| i.damping.is_none()) {
        return Ok(());
    }
    w.comment("isolator dampers: TF 70, B1 = c on each grid's row, A1 = -c on the other grid");
    for (i, iso) in m.isolators.iter().enumerate() {
        let Some(c) = iso.damping else { continue };
        for (a, &c) in c.iter().enumerate().filter(|(_, c)| **c != 0.0) {
            let axis = a as i64 + 1;
            for (row, other) in [(body_grid(i), base_grid(i)), (base_grid(i), body_grid(i))] {
                let mut f = vec![
                    Field::Int(TF_SET),
                    Field::Int(row),
                    Field::Int(axis),
                    Field::Real(0.0),
                    Field::Real(c),
                    Field::Real(0.0),
                    Field::Blank,
                    Field::Blank,
                ];
                f.extend([
                    Field::Int(other),
                    Field::Int(axis),
                    Field::Real(0.0),
                    Field::Real(-c),
                    Field::Real(0.0),
                ]);
                w.card(&Card::new("TF", f))?;
            }
        }
    }
    Ok(())
}

/// The case control line selecting the dampers' transfer functions, when there are any.
fn tfl(deck: &Deck) -> String {
    if deck.model.isolators.iter().any(|i| i.damping.is_some()) {
        format!("TFL = {TF_SET}\n")
    } else {
        String::new()
    }
}

/// Log-log breakpoints → points for linear interpolation, each segment split evenly in log f so
/// that the chord of the power law y ∝ f^s stays within [`DENSIFY_TOLERANCE`] (the chord error is
/// about |s(s−1)|·h²/8 over a log-width h). Returns the points and the largest relative
/// deviation found by sampling 64 points inside every interval.
fn densify(points: &[(f64, f64)]) -> (Vec<(f64, f64)>, f64) {
    let mut out = vec![points[0]];
    let mut bound: f64 = 0.0;
    for pair in points.windows(2) {
        let ((f0, y0), (f1, y1)) = (pair[0], pair[1]);
        let h = (f1 / f0).ln();
        let s = (y1 / y0).ln() / h;
        let n = (h * ((s * (s - 1.0)).abs() / (8.0 * DENSIFY_TOLERANCE)).sqrt())
            .ceil()
            .max(1.0) as usize;
        let at = |k: usize| -> (f64, f64) {
            if k == n {
                return (f1, y1);
            }
            let f = f0 * (h * k as f64 / n as f64).exp();
            (f, y0 * (f / f0).powf(s))
        };
        for k in 1..=n {
            let ((a, ya), (b, yb)) = (at(k - 1), at(k));
            for t in 1..64 {
                let f = a + (b - a) * t as f64 / 64.0;
                let exact = y0 * (f / f0).powf(s);
                let linear = ya + (yb - ya) * (f - a) / (b - a);
                bound = bound.max((linear / exact - 1.0).abs());
            }
            out.push((b, yb));
        }
    }
    (out, bound)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn densified_profile_stays_within_tolerance() {
        let mil: Vec<(f64, f64)> = crate::model::MIL_STD_810G_JET
            .iter()
            .map(|p| (p[0], p[1]))
            .collect();
        let (table, bound) = densify(&mil);
        assert!(bound < 1.2 * DENSIFY_TOLERANCE, "{bound}");
        assert!(table.len() < 2000);
        // Breakpoints survive exactly.
        for p in &mil {
            assert!(table.contains(p));
        }
        // A flat profile needs no extra points.
        let (flat, bound) = densify(&[(1.0, 0.01), (2000.0, 0.01)]);
        assert_eq!(flat.len(), 2);
        assert!(bound < 1e-15);
    }
}
