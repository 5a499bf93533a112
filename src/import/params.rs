//! PARAM entries: each one the import knows is applied (WTMASS, G, RMSINT), refused because it
//! changes an answer the model cannot hold, or noted as one that cannot change a rigid-body
//! answer; a PARAM it does not know is refused, since it might.

use super::cards::Card;
use crate::error::Result;
use crate::model::file::number;

/// PARAMs the model applies (read where they are used).
pub const APPLIED: [(&str, &str); 3] = [
    ("WTMASS", "scales all structural mass (CONM2, CONM1, CMASS)"),
    ("G", "the model's structural damping G"),
    (
        "RMSINT",
        "LOGLOG: RMS integrated log-log (the model's random.rms_rule)",
    ),
];

/// PARAMs that cannot change a rigid-body answer, and why.
pub const IRRELEVANT: [(&str, &str); 16] = [
    (
        "GRDPNT",
        "the reference point of the grid point weight print",
    ),
    ("POST", "the output file format (OP2)"),
    ("POSTEXT", "what the OP2 holds"),
    ("OGEOM", "geometry in the OP2"),
    ("OIBULK", "bulk data echoed to the OP2"),
    ("OMACHPR", "machine precision printed"),
    ("PRTMAXIM", "maximum displacement printed"),
    ("UNITSYS", "a units label; --units gives the units"),
    (
        "AUTOSPC",
        "constrains singular DOF; a rigid body on isolators has none",
    ),
    (
        "COUPMASS",
        "coupled mass of flexible elements; point and scalar masses are unaffected",
    ),
    ("MAXRATIO", "the singularity test's threshold"),
    ("BAILOUT", "whether a singular matrix stops the run"),
    ("NOCOMPS", "composite stress output"),
    ("SRCOMPS", "composite strength ratios"),
    ("F56", "NX SOL 402 output options"),
    ("K6ROT", "drilling stiffness of shells (not in the model)"),
];

/// PARAMs that change an answer the model cannot hold.
pub const REFUSED: [(&str, &str); 6] = [
    ("LFREQ", "it limits the modes the modal response uses"),
    ("HFREQ", "it limits the modes the modal response uses"),
    ("KDAMP", "it makes CBUSH/CDAMP damping structural"),
    ("W3", "transient structural damping"),
    ("W4", "transient element damping"),
    (
        "AUTOMSET",
        "it chooses dependent DOF of multipoint constraints",
    ),
];

/// Checks every PARAM; `modes`: how many modes the deck's system has (6, and one more for a
/// large-mass base). Notes those that cannot change the answer.
pub fn check(cards: &[Card], modes: i64, notes: &mut Vec<String>) -> Result<()> {
    let mut irrelevant: Vec<String> = Vec::new();
    for card in cards.iter().filter(|c| c.name == "PARAM") {
        let name = card.text(0).to_ascii_uppercase();
        if APPLIED.iter().any(|(n, _)| *n == name) {
            continue;
        }
        if matches!(name.as_str(), "ALPHA1" | "ALPHA2") {
            // Rayleigh damping B = ALPHA1·M + ALPHA2·K (real and imaginary parts).
            if card.real_or(1, 0.0)? != 0.0 || card.real_or(2, 0.0)? != 0.0 {
                return Err(card.error(format!(
                    "PARAM,{name} (Rayleigh damping) is not represented; write the model's damping.rayleigh"
                )));
            }
            irrelevant.push(format!("{name} (zero Rayleigh damping)"));
            continue;
        }
        if name == "LMODES" {
            let n = card.int(1)?;
            if n < modes {
                return Err(card.error(format!(
                    "PARAM,LMODES {n} keeps fewer than the system's {modes} modes in the modal response; the model uses all"
                )));
            }
            irrelevant.push(format!("LMODES ({n}: keeps all {modes} modes)"));
            continue;
        }
        if let Some((_, why)) = IRRELEVANT.iter().find(|(n, _)| *n == name) {
            irrelevant.push(format!("{name} ({why})"));
            continue;
        }
        let why = REFUSED.iter().find(|(n, _)| *n == name).map_or(
            "the import does not know what it does to the answer",
            |(_, w)| w,
        );
        return Err(card.error(format!("PARAM,{name} is not represented: {why}")));
    }
    if !irrelevant.is_empty() {
        notes.push(format!(
            "PARAMs that cannot change a rigid-body answer: {}",
            irrelevant.join(", ")
        ));
    }
    Ok(())
}

/// PARAM,WTMASS (default 1): Nastran multiplies all structural mass (CONM2, CONM1, CMASS) by it.
pub fn wtmass(cards: &[Card], notes: &mut Vec<String>) -> Result<f64> {
    let mut out = 1.0;
    for card in cards
        .iter()
        .filter(|c| c.name == "PARAM" && c.text(0) == "WTMASS")
    {
        let w = card.real(1)?;
        if !(w > 0.0 && w.is_finite()) {
            return Err(card.error(format!("field 3: expected WTMASS > 0, found {w}")));
        }
        out = w;
    }
    if out != 1.0 {
        notes.push(format!(
            "PARAM,WTMASS {} applied: the model's mass is the deck's CONM2, CONM1 and CMASS mass × {}",
            number(out),
            number(out)
        ));
    }
    Ok(out)
}

/// PARAM,GRDPNT (≥ 0; −1, the default, prints no GPWG).
pub fn grdpnt(cards: &[Card]) -> Result<Option<u32>> {
    let mut out = None;
    for card in cards
        .iter()
        .filter(|c| c.name == "PARAM" && c.text(0) == "GRDPNT")
    {
        out = u32::try_from(card.int(1)?).ok();
    }
    Ok(out)
}

/// PARAM,RMSINT: LINEAR (the default) or LOGLOG.
pub fn rms_loglog(cards: &[Card]) -> Result<bool> {
    let mut out = false;
    for card in cards
        .iter()
        .filter(|c| c.name == "PARAM" && c.text(0) == "RMSINT")
    {
        out = match card.text(1).as_ref() {
            "LINEAR" => false,
            "LOGLOG" => true,
            other => {
                return Err(card.error(format!(
                    "field 3: expected LINEAR or LOGLOG, found \"{other}\""
                )));
            }
        };
    }
    Ok(out)
}
