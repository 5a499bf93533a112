//! MSC / NX / Simcenter Nastran: SOL 103 with EIGRL; SOL 111 random with CBUSH/PBUSH (K, B, GE),
//! the base driven by SPCD + RLOAD2 TYPE=ACCE or by a large mass, TABDMP1 TYPE CRIT, RANDPS and a
//! LOG LOG TABRND1, XY output of DISP, VELO, ACCE PSDF; SOL 101 with a GRAV subcase per sustained
//! load; SOL 112 modal transient per shock pulse (large mass, TLOAD1, TABLED1, TSTEP), with
//! PBUSH B for the dampers and structural damping folded into TABDMP1 as ζ = G/2 (SOL 112 reads
//! no GE without PARAM,W3/W4; the native transient takes G the same way).

use super::BaseMotion;
use super::field::{Card, CardWriter, Field};
use super::{
    Analysis, BaseDrive, DLOAD_SET, Deck, DeckFile, DeckWriter, EXCITE_SET, LOAD_TABLE, METHOD_SET,
    asd_breakpoints, assemble, base_grids, body_and_isolators, bushes, damping_table, frequencies,
    grid_point_weight, large_mass_drive, modes_deck, randps, shock_drive, shocks_of, spc1,
    static_deck, tabrnd1, unit_load_table, upper_frequency,
};
use crate::error::{Error, Result};
use crate::model::Excitation;

pub const MODES_TEMPLATE: &str = include_str!("../../../bdf_templates/msc_modes.bdf");
pub const RANDOM_TEMPLATE: &str = include_str!("../../../bdf_templates/msc_random.bdf");
pub const STATIC_TEMPLATE: &str = include_str!("../../../bdf_templates/msc_static.bdf");
pub const SHOCK_TEMPLATE: &str = include_str!("../../../bdf_templates/msc_shock.bdf");

pub struct Msc;

impl DeckWriter for Msc {
    fn write(&self, deck: &Deck) -> Result<Vec<DeckFile>> {
        let m = deck.model;
        let structural = m.damping.structural;
        match deck.options.analysis {
            Analysis::Modes => {
                if deck.options.base_drive.is_some() {
                    return Err(Error::Unsupported(
                        "--base-drive applies to random decks only".into(),
                    ));
                }
                let mut w = CardWriter::new(deck.options.width);
                grid_point_weight(&mut w)?;
                post_op2(&mut w)?;
                body_and_isolators(&mut w, m, false, "RBE2")?;
                bushes(&mut w, m, true, structural)?;
                modes_deck(deck, w, |w| eigrl(w, 6), MODES_TEMPLATE, "bdf")
            }
            Analysis::Shock => {
                if deck.options.base_drive.is_some() {
                    return Err(Error::Unsupported(
                        "--base-drive applies to random decks only".into(),
                    ));
                }
                let mut out = Vec::new();
                for s in shocks_of(m)? {
                    let mut w = CardWriter::new(deck.options.width);
                    post_op2(&mut w)?;
                    body_and_isolators(&mut w, m, false, "RBE2")?;
                    bushes(&mut w, m, true, None)?;
                    shock_drive(&mut w, deck, s, "RBE2", true)?;
                    // The large mass adds a near-zero rigid-body mode.
                    eigrl(&mut w, 7)?;
                    damping_table(&mut w, deck, Some("CRIT"), 1.0)?;
                    out.push(assemble(
                        deck,
                        SHOCK_TEMPLATE,
                        Some(&BaseMotion::shock(s)),
                        &[],
                        "",
                        w.finish(),
                        "bdf",
                    )?);
                }
                Ok(out)
            }
            Analysis::Static => {
                // Dampers and structural damping carry no static load.
                let mut w = CardWriter::new(deck.options.width);
                body_and_isolators(&mut w, m, false, "RBE2")?;
                bushes(&mut w, m, false, None)?;
                static_deck(deck, w, STATIC_TEMPLATE, "bdf")
            }
            Analysis::Random => {
                if m.excitations.is_empty() {
                    return Err(Error::Unsupported(
                        "a random deck needs at least one [[excitation]]".into(),
                    ));
                }
                let drive = deck.options.base_drive.unwrap_or(BaseDrive::Spcd);
                let mut out = Vec::new();
                for e in &m.excitations {
                    let mut w = CardWriter::new(deck.options.width);
                    post_op2(&mut w)?;
                    body_and_isolators(&mut w, m, false, "RBE2")?;
                    bushes(&mut w, m, true, structural)?;
                    match drive {
                        BaseDrive::Spcd => {
                            spc1(&mut w, 123456, &base_grids(m))?;
                            enforced_acceleration(&mut w, deck, e)?;
                            eigrl(&mut w, 6)?;
                        }
                        BaseDrive::LargeMass => {
                            large_mass_drive(&mut w, deck, e, "RBE2", Some("LOAD"))?;
                            // The large mass adds a near-zero rigid-body mode.
                            eigrl(&mut w, 7)?;
                        }
                    }
                    let grid = frequencies(&mut w, deck)?;
                    damping_table(&mut w, deck, Some("CRIT"), 1.0)?;
                    unit_load_table(
                        &mut w,
                        upper_frequency(deck.modes).max(grid[grid.len() - 1]) * 10.0,
                        true,
                    )?;
                    randps(&mut w)?;
                    w.comment("base ASD in (length/s^2)^2/Hz: g^2/Hz times g^2 in the TABRND1 values, RANDPS factor 1");
                    tabrnd1(&mut w, Some(("LOG", "LOG")), &asd_breakpoints(e, &grid)?)?;
                    out.push(assemble(
                        deck,
                        RANDOM_TEMPLATE,
                        Some(&BaseMotion::excitation(e)),
                        &["XYPRINT", "XYPUNCH"],
                        "",
                        w.finish(),
                        "bdf",
                    )?);
                }
                Ok(out)
            }
        }
    }
}

/// PARAM,POST,-1: results also in an OP2, which `verify` and the users' post-processors read.
fn post_op2(w: &mut CardWriter) -> Result<()> {
    w.card(&Card::new("PARAM", vec!["POST".into(), Field::Int(-1)]))
}

/// The lowest `roots` modes, mass normalised.
fn eigrl(w: &mut CardWriter, roots: i64) -> Result<()> {
    let mut f = vec![
        Field::Int(METHOD_SET),
        Field::Blank,
        Field::Blank,
        Field::Int(roots),
    ];
    f.extend([Field::Blank, Field::Blank, Field::Blank, "MASS".into()]);
    w.card(&Card::new("EIGRL", f))
}

/// Unit base acceleration along the drive direction: SPCD of its basic components on every base
/// grid, scaled in frequency by RLOAD2 TYPE=ACCE.
fn enforced_acceleration(w: &mut CardWriter, deck: &Deck, e: &Excitation) -> Result<()> {
    w.comment("base drive: enforced acceleration SPCD (direction cosines) + RLOAD2 TYPE ACCE");
    for g in base_grids(deck.model) {
        for c in 0..3 {
            if e.direction[c] != 0.0 {
                let f = vec![
                    Field::Int(EXCITE_SET),
                    Field::Int(g),
                    Field::Int(c as i64 + 1),
                    Field::Real(e.direction[c]),
                ];
                w.card(&Card::new("SPCD", f))?;
            }
        }
    }
    let f = vec![
        Field::Int(DLOAD_SET),
        Field::Int(EXCITE_SET),
        Field::Blank,
        Field::Blank,
        Field::Int(LOAD_TABLE),
        Field::Blank,
        "ACCE".into(),
    ];
    w.card(&Card::new("RLOAD2", f))
}
