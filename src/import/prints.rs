//! What the deck's run prints besides the physics: what it was asked for (the eigenvalue method's
//! mode count and range, the output requests), and what each solver's grid point weight
//! generator prints for its mass cards — the whole model's mass before PARAM,WTMASS, with the
//! solver's own conventions (SPEC §18, README "Known solver deviations").

use super::body::Group;
use super::cards::Card;
use super::case::CaseControl;
use super::mass;
use crate::error::Result;
use crate::model::deviations::{
    GPWG_COUNTS_GROUND_MASS, GPWG_LEAVES_OUT_CMASS, MYSTRAN_CMASS_COMPONENT_1,
    MYSTRAN_CONM2_OFFSET, MYSTRAN_GPWG_CONM2_PRODUCTS,
};
use crate::model::{GpwgPrint, GpwgSolver, Inertia, Requested};
use nalgebra::{Matrix6, Vector3};

/// The METHOD set's EIGR (SID METHOD F1 F2 NE ND) or EIGRL (SID V1 V2 ND), and the requests.
pub fn requested(cards: &[Card], case: &CaseControl) -> Result<Option<Requested>> {
    let mut out = Requested {
        modes: None,
        range_hz: None,
        outputs: case.requests.clone(),
    };
    if let Some(sid) = case.set("METHOD") {
        let method = cards.iter().find(|c| {
            matches!(c.name.as_str(), "EIGR" | "EIGRL")
                && c.int_or_blank(0).ok().flatten() == Some(sid)
        });
        if let Some(card) = method {
            let (range, nd) = if card.name == "EIGR" { (2, 5) } else { (1, 3) };
            let (lo, hi) = (card.real_or_blank(range)?, card.real_or_blank(range + 1)?);
            out.range_hz = match (lo, hi) {
                (None, None) => None,
                (lo, hi) => Some([lo.unwrap_or(0.0), hi.unwrap_or(f64::INFINITY)]),
            };
            out.modes = card
                .int_or_blank(nd)?
                .map(|n| u32::try_from(n).map_err(|_| card.error(format!("ND {n}: expected ≥ 0"))))
                .transpose()?;
        }
    }
    let asked = out.modes.is_some() || out.range_hz.is_some() || !out.outputs.is_empty();
    Ok(asked.then_some(out))
}

/// Each solver's GPWG print of the deck where it departs from the body divided by WTMASS (the
/// print a deck the body alone defines would give).
pub fn gpwg(groups: &[Group], body: &Group, wtmass: f64, cards: &[Card]) -> Vec<GpwgPrint> {
    let reference = body.reference;
    let unscaled = body.mass / wtmass;
    let Some(body_print) = mass::mass_properties(&unscaled, &reference) else {
        return Vec::new();
    };
    let sum = |f: fn(&Group) -> Matrix6<f64>| groups.iter().map(f).sum::<Matrix6<f64>>();
    let mystran = sum(|g| g.mystran_print);
    let nastran = sum(|g| g.nastran_print);
    let scalar = cards
        .iter()
        .any(|c| c.name == "CMASS1" || c.name == "CMASS2");
    let ground = groups
        .iter()
        .any(|g| !std::ptr::eq(g, body) && g.nastran_print[(0, 0)] > 0.0);
    let mut out = Vec::new();
    for (solver, print) in [
        (GpwgSolver::Mystran, mystran),
        (GpwgSolver::Nastran, nastran),
    ] {
        let Some((m, cg, inertia)) = mass::mass_properties(&print, &reference) else {
            continue;
        };
        if same(&(m, cg, inertia), &body_print) {
            continue;
        }
        let mut deviations = Vec::new();
        if solver == GpwgSolver::Mystran && (mystran - nastran).amax() > 0.0 {
            deviations.push(MYSTRAN_GPWG_CONM2_PRODUCTS.to_string());
        }
        if scalar {
            deviations.push(GPWG_LEAVES_OUT_CMASS.to_string());
        }
        if ground {
            deviations.push(GPWG_COUNTS_GROUND_MASS.to_string());
        }
        out.push(GpwgPrint {
            solver,
            mass: m,
            cg,
            inertia,
            deviations,
        });
    }
    out
}

/// Equal to 1e-12 of the mass, the CG's distance and the largest moment.
fn same(a: &(f64, Vector3<f64>, Inertia), b: &(f64, Vector3<f64>, Inertia)) -> bool {
    let (ia, ib) = (a.2.tensor(), b.2.tensor());
    let scale = ib.diagonal().amax().max(f64::MIN_POSITIVE);
    (a.0 - b.0).abs() <= 1e-12 * b.0
        && (a.1 - b.1).norm() <= 1e-12 * b.1.norm().max(1.0)
        && (ia - ib).amax() <= 1e-12 * scale
}

/// Where a solver's eigen solution of the body's mass cards departs from the QRG.
pub fn solution_deviations(body: &Group, cards: &[Card]) -> Result<Vec<String>> {
    let mut out = Vec::new();
    let on_body = |c: &Card, at: usize| -> Result<bool> {
        Ok(c.int_or_blank(at)?.is_some_and(|g| body.grids.contains(&g)))
    };
    let mut offset = false;
    let mut scalar = false;
    for c in cards {
        match c.name.as_str() {
            "CONM2" if on_body(c, 1)? => {
                let moved = (4..7).any(|k| c.real_or(k, 0.0).is_ok_and(|x| x != 0.0));
                offset |= moved || c.int_or_blank(2)?.unwrap_or(0) != 0;
            }
            "CMASS1" | "CMASS2" => scalar |= on_body(c, 2)? || on_body(c, 4)?,
            _ => {}
        }
    }
    if offset {
        out.push(MYSTRAN_CONM2_OFFSET.to_string());
    }
    if scalar {
        out.push(MYSTRAN_CMASS_COMPONENT_1.to_string());
    }
    Ok(out)
}
