//! The rigid body: grids tied by RBE2 (all six DOF) and RBAR, through each other, form rigid
//! groups; the CONM2, CONM1 and scalar masses (CMASS1/2) on a group sum into one 6×6 mass about
//! a reference point (`mass`), scaled by PARAM,WTMASS as Nastran scales all structural mass. A
//! group carrying ≥ 10⁴ × the body's mass is the large-mass base.

use super::cards::Card;
use super::geometry::Geometry;
use super::mass::{self, Contribution};
use crate::error::Result;
use crate::nastran::card::Rbe2;
use nalgebra::{Matrix6, Vector3};
use std::collections::{BTreeMap, BTreeSet};

/// A group carrying this many times the body's mass is a large-mass base drive.
pub const LARGE_MASS_RATIO: f64 = 1e4;

/// Grids tied rigidly together, with their mass about the reference point.
#[derive(Debug, Clone)]
pub struct Group {
    pub grids: BTreeSet<i64>,
    /// 6×6 rigid-body mass about `reference`, basic axes, after PARAM,WTMASS.
    pub mass: Matrix6<f64>,
    /// What MYSTRAN's and Nastran's grid point weight generators print for the group's mass
    /// cards, about `reference` and before WTMASS (as the GPWG prints).
    pub mystran_print: Matrix6<f64>,
    pub nastran_print: Matrix6<f64>,
    /// The grid of the deck's first mass card: mass about a point near the body keeps the
    /// parallel-axis sums free of cancellation.
    pub reference: Vector3<f64>,
    /// The mass elements on the group, e.g. "CONM2 7".
    pub elements: Vec<String>,
    /// The first mass card, for messages.
    pub first_mass: Option<usize>,
    /// The first mass card that is not a CONM2 (a CONM1 or CMASS can make the mass one no
    /// rigid body has), for messages.
    pub first_general: Option<usize>,
}

impl Group {
    pub fn total_mass(&self) -> f64 {
        self.mass[(0, 0)]
    }
}

/// Union-find over grid ids.
struct Ties(BTreeMap<i64, i64>);

impl Ties {
    fn root(&mut self, g: i64) -> i64 {
        let mut r = g;
        while let Some(&p) = self.0.get(&r) {
            if p == r {
                break;
            }
            r = p;
        }
        self.0.insert(g, r);
        r
    }

    fn tie(&mut self, a: i64, b: i64) {
        let (ra, rb) = (self.root(a), self.root(b));
        if ra != rb {
            self.0.insert(ra.max(rb), ra.min(rb));
        }
    }
}

/// The rigid groups of the deck: one per set of tied grids that carries mass or a rigid element.
/// `fixed`: grids constrained in all six DOF, where a scalar mass's end does not move.
pub fn rigid_groups(
    cards: &[Card],
    geometry: &mut Geometry,
    fixed: &BTreeSet<i64>,
    wtmass: f64,
) -> Result<Vec<Group>> {
    let mut ties = Ties(BTreeMap::new());
    for card in cards {
        match card.name.as_str() {
            "RBE2" | "CRBE2" => {
                let rbe2 = Rbe2::read(card)?;
                let (master, cm) = (rbe2.independent, rbe2.components);
                if !all_six(cm) {
                    return Err(card.error(format!(
                        "components {cm}: only an RBE2 on all six DOF (123456) ties a rigid body"
                    )));
                }
                check_grid(geometry, master, card)?;
                ties.root(master);
                for &g in &rbe2.dependents {
                    check_grid(geometry, g, card)?;
                    ties.tie(master, g);
                }
            }
            "RBAR" => {
                card.id()?;
                let (a, b) = (card.int(1)?, card.int(2)?);
                let c: Vec<i64> = (3..7)
                    .map(|k| card.int_or_blank(k).map(|v| v.unwrap_or(0)))
                    .collect::<Result<_>>()?;
                let rigid = (all_six(c[0]) && c[1] == 0 && c[2] == 0 && all_six(c[3]))
                    || (c[0] == 0 && all_six(c[1]) && all_six(c[2]) && c[3] == 0);
                if !rigid {
                    return Err(card.error(
                        "only an RBAR with CNA = 123456 and CMB = 123456 (or CNB and CMA) ties a rigid body",
                    ));
                }
                check_grid(geometry, a, card)?;
                check_grid(geometry, b, card)?;
                ties.tie(a, b);
            }
            _ => {}
        }
    }
    let mut reference = Vector3::zeros();
    if let Some(first) = cards.iter().find(|c| MASS_CARDS.contains(&c.name.as_str())) {
        let at = if first.name.starts_with("CMASS") {
            2
        } else {
            1
        };
        if let Some(g) = first.int_or_blank(at)? {
            reference = geometry.grid(g, first)?.position;
        }
    }
    let empty_group = || Group {
        grids: BTreeSet::new(),
        mass: Matrix6::zeros(),
        mystran_print: Matrix6::zeros(),
        nastran_print: Matrix6::zeros(),
        reference,
        elements: Vec::new(),
        first_mass: None,
        first_general: None,
    };
    let mut by_root: BTreeMap<i64, Group> = BTreeMap::new();
    let ids: Vec<i64> = ties.0.keys().copied().collect();
    for g in ids {
        let r = ties.root(g);
        by_root.entry(r).or_insert_with(empty_group).grids.insert(g);
    }
    let pmass = mass::pmass(cards)?;
    for (index, card) in cards.iter().enumerate() {
        let (g, contribution) = match card.name.as_str() {
            "CONM2" => (card.int(1)?, mass::conm2(card, geometry, &reference)?),
            "CONM1" => (card.int(1)?, mass::conm1(card, geometry, &reference)?),
            "CMASS1" | "CMASS2" => {
                scalar_mass(card, geometry, &reference, &pmass, fixed, &mut ties)?
            }
            "CMASS3" | "CMASS4" => {
                return Err(card.error(format!(
                    "{}: a mass on scalar points is not part of a rigid body",
                    card.name
                )));
            }
            _ => continue,
        };
        let r = ties.root(g);
        let group = by_root.entry(r).or_insert_with(empty_group);
        group.grids.insert(g);
        group.mass += contribution.mass * wtmass;
        group.mystran_print += contribution.mystran_print;
        group.nastran_print += contribution.nastran_print;
        group.elements.push(card.label());
        group.first_mass.get_or_insert(index);
        if card.name != "CONM2" {
            group.first_general.get_or_insert(index);
        }
    }
    Ok(by_root.into_values().collect())
}

/// The mass cards the body is built from.
pub const MASS_CARDS: [&str; 6] = ["CONM2", "CONM1", "CMASS1", "CMASS2", "CMASS3", "CMASS4"];

/// A CMASS1/CMASS2 on the group of its moving end: m·(u₁ − u₂)² with u₂ = 0 for a grounded or
/// fixed end; both ends moving must be on one rigid group.
fn scalar_mass(
    card: &Card,
    geometry: &mut Geometry,
    reference: &Vector3<f64>,
    pmass: &BTreeMap<i64, f64>,
    fixed: &BTreeSet<i64>,
    ties: &mut Ties,
) -> Result<(i64, Contribution)> {
    let (m, a, b) = mass::scalar_ends(card, pmass)?;
    let moving = |e: &mass::ScalarEnd| !fixed.contains(&e.grid);
    let (on, other) = match b {
        Some(b) if !moving(&a) && moving(&b) => (b, None),
        Some(b) if moving(&b) => (a, Some(b)),
        _ => (a, None),
    };
    let mut row = mass::scalar_row(&on, geometry, reference, card)?;
    if let Some(other) = other {
        if ties.root(on.grid) != ties.root(other.grid) {
            return Err(card.error(format!(
                "it joins GRID {} and GRID {}, which are not on one rigid body: a mass between two bodies is not represented",
                on.grid, other.grid
            )));
        }
        row -= mass::scalar_row(&other, geometry, reference, card)?;
    }
    Ok((on.grid, mass::scalar_mass(m, &row)))
}

fn all_six(c: i64) -> bool {
    c == 123456
}

fn check_grid(geometry: &mut Geometry, id: i64, card: &Card) -> Result<()> {
    geometry.grid(id, card).map(|_| ())
}
