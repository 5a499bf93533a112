//! The rigid body: grids tied by RBE2 (all six DOF) and RBAR, through each other, form rigid
//! groups; the CONM2 and CONM1 on a group combine by the parallel-axis theorem into mass, CG and
//! the inertia tensor at the CG. A group carrying ≥ 10⁴ × the body's mass is the large-mass base.

use super::cards::Card;
use super::geometry::Geometry;
use crate::error::Result;
use crate::model::Inertia;
use crate::solve::skew;
use nalgebra::{Matrix3, Matrix6, Vector3};
use std::collections::{BTreeMap, BTreeSet};

/// A group carrying this many times the body's mass is a large-mass base drive.
pub const LARGE_MASS_RATIO: f64 = 1e4;

/// Grids tied rigidly together, with their mass about the reference point.
#[derive(Debug, Clone)]
pub struct Group {
    pub grids: BTreeSet<i64>,
    /// 6×6 rigid-body mass about `reference`, basic axes.
    pub mass: Matrix6<f64>,
    /// The grid of the deck's first mass card: mass about a point near the body keeps the
    /// parallel-axis sums free of cancellation.
    pub reference: Vector3<f64>,
    /// The mass elements on the group, e.g. "CONM2 7".
    pub elements: Vec<String>,
    /// The first mass card, for messages.
    pub first_mass: Option<usize>,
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
pub fn rigid_groups(cards: &[Card], geometry: &mut Geometry) -> Result<Vec<Group>> {
    let mut ties = Ties(BTreeMap::new());
    for card in cards {
        match card.name.as_str() {
            "RBE2" | "CRBE2" => {
                card.id()?;
                let master = card.int(1)?;
                let cm = card.int(2)?;
                if !all_six(cm) {
                    return Err(card.error(format!(
                        "components {cm}: only an RBE2 on all six DOF (123456) ties a rigid body"
                    )));
                }
                check_grid(geometry, master, card)?;
                ties.root(master);
                for k in 3..card.fields.len() {
                    // The list may end in ALPHA (a real); only integers are grids.
                    let Ok(Some(g)) = card.int_or_blank(k) else {
                        continue;
                    };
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
    if let Some(first) = cards
        .iter()
        .find(|c| c.name == "CONM2" || c.name == "CONM1")
    {
        reference = geometry.grid(first.int(1)?, first)?.position;
    }
    let empty_group = || Group {
        grids: BTreeSet::new(),
        mass: Matrix6::zeros(),
        reference,
        elements: Vec::new(),
        first_mass: None,
    };
    let mut by_root: BTreeMap<i64, Group> = BTreeMap::new();
    let ids: Vec<i64> = ties.0.keys().copied().collect();
    for g in ids {
        let r = ties.root(g);
        by_root.entry(r).or_insert_with(empty_group).grids.insert(g);
    }
    for (index, card) in cards.iter().enumerate() {
        let mass = match card.name.as_str() {
            "CONM2" => conm2(card, geometry, &reference)?,
            "CONM1" => conm1(card, geometry, &reference)?,
            _ => continue,
        };
        let g = card.int(1)?;
        let r = ties.root(g);
        let group = by_root.entry(r).or_insert_with(empty_group);
        group.grids.insert(g);
        group.mass += mass;
        group.elements.push(card.label());
        group.first_mass.get_or_insert(index);
    }
    Ok(by_root.into_values().collect())
}

fn all_six(c: i64) -> bool {
    c == 123456
}

fn check_grid(geometry: &mut Geometry, id: i64, card: &Card) -> Result<()> {
    geometry.grid(id, card).map(|_| ())
}

/// 6×6 mass of a point mass `m` at `p` (relative to the reference point) with inertia `j`
/// (basic, about p): with u = u₀ + θ × p = [I | skew(p)ᵀ]·X, M = Bᵀ m B + diag(0, J).
fn point_mass(m: f64, p: &Vector3<f64>, j: &Matrix3<f64>) -> Matrix6<f64> {
    let s = skew(p);
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * m));
    out.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(s.transpose() * m));
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(s * m));
    out.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(s * s.transpose() * m + j));
    out
}

/// CONM2 EID G CID M X1 X2 X3 / I11 I21 I22 I31 I32 I33 (QRG): CID ≥ 0 — the offset X from G
/// and the inertia in CID's axes (at G); CID = −1 — X is the CG in basic, the inertia in basic.
/// The matrix is [[I11, −I21, −I31], [−I21, I22, −I32], [−I31, −I32, I33]].
fn conm2(card: &Card, geometry: &mut Geometry, reference: &Vector3<f64>) -> Result<Matrix6<f64>> {
    card.id()?;
    let g = geometry.grid(card.int(1)?, card)?;
    let cid = card.int_or_blank(2)?.unwrap_or(0);
    let m = card.real(3)?;
    if m < 0.0 {
        return Err(card.error(format!("field 5: expected a mass ≥ 0, found {m}")));
    }
    let x = Vector3::new(
        card.real_or(4, 0.0)?,
        card.real_or(5, 0.0)?,
        card.real_or(6, 0.0)?,
    );
    let i: Vec<f64> = (8..14)
        .map(|k| card.real_or(k, 0.0))
        .collect::<Result<_>>()?;
    let local = Matrix3::new(
        i[0], -i[1], -i[3], //
        -i[1], i[2], -i[4], //
        -i[3], -i[4], i[5],
    );
    let (at, axes) = match cid {
        -1 => (x, Matrix3::identity()),
        c if c >= 0 => {
            let axes = geometry.system(c, card)?.axes_at(&g.position);
            (g.position + axes * x, axes)
        }
        c => return Err(card.error(format!("field 4: expected CID ≥ −1, found {c}"))),
    };
    Ok(point_mass(
        m,
        &(at - reference),
        &(axes * local * axes.transpose()),
    ))
}

/// CONM1 EID G CID M11 M21 M22 M31 M32 / M33 M41 … M66: a 6×6 mass at G in CID's axes.
fn conm1(card: &Card, geometry: &mut Geometry, reference: &Vector3<f64>) -> Result<Matrix6<f64>> {
    card.id()?;
    let g = geometry.grid(card.int(1)?, card)?;
    let cid = card.int_or_blank(2)?.unwrap_or(0);
    let mut local = Matrix6::zeros();
    // The lower triangle by rows, M11 to M66, in consecutive data fields from field 5.
    let mut k = 3;
    for r in 0..6 {
        for c in 0..=r {
            let v = card.real_or(k, 0.0)?;
            local[(r, c)] = v;
            local[(c, r)] = v;
            k += 1;
        }
    }
    let axes = geometry.system(cid.max(0), card)?.axes_at(&g.position);
    let mut t = Matrix6::zeros();
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(&axes);
    t.fixed_view_mut::<3, 3>(3, 3).copy_from(&axes);
    let at_grid = t * local * t.transpose();
    // Move from the grid to the reference: X_grid = [I skew(g − ref)ᵀ; 0 I]·X_ref.
    let mut b = Matrix6::identity();
    b.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&skew(&(g.position - reference)).transpose());
    Ok(b.transpose() * at_grid * b)
}

/// Mass, CG (basic) and inertia at the CG of a 6×6 mass about `reference`. None when the
/// translational mass is not the same along every axis (a CONM1 no rigid body has).
pub fn mass_properties(
    mass: &Matrix6<f64>,
    reference: &Vector3<f64>,
) -> Option<(f64, Vector3<f64>, Inertia)> {
    let m = mass[(0, 0)];
    let tt = mass.fixed_view::<3, 3>(0, 0).into_owned();
    if m <= 0.0 || (tt - Matrix3::identity() * m).amax() > 1e-9 * m {
        return None;
    }
    // M_tθ = m·skew(c)ᵀ: the CG is read from the skew entries.
    let st = mass.fixed_view::<3, 3>(0, 3).into_owned() / m;
    let cg = Vector3::new(st[(1, 2)], st[(2, 0)], st[(0, 1)]);
    let s = skew(&cg);
    let j = mass.fixed_view::<3, 3>(3, 3).into_owned() - s * s.transpose() * m;
    let j = (j + j.transpose()) / 2.0;
    Some((
        m,
        reference + cg,
        Inertia {
            xx: j[(0, 0)],
            yy: j[(1, 1)],
            zz: j[(2, 2)],
            xy: -j[(0, 1)],
            xz: -j[(0, 2)],
            yz: -j[(1, 2)],
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_point_masses_combine_by_the_parallel_axis_theorem() {
        // 2 at (1, 0, 0) and 1 at (−2, 3, 0): CG (0, 1, 0); about the CG the two points sit at
        // (1, −1, 0) and (−2, 2, 0): Ixx = 2·1 + 1·4 = 6, Iyy = 2·1 + 4 = 6, Izz = 12,
        // Ixy = ∫xy dm = 2·(−1) + 1·(−4) = −6.
        let m = point_mass(2.0, &Vector3::new(1.0, 0.0, 0.0), &Matrix3::zeros())
            + point_mass(1.0, &Vector3::new(-2.0, 3.0, 0.0), &Matrix3::zeros());
        let (mass, cg, i) = mass_properties(&m, &Vector3::zeros()).unwrap();
        assert_eq!(mass, 3.0);
        assert!((cg - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-15);
        for (a, b) in [
            (i.xx, 6.0),
            (i.yy, 6.0),
            (i.zz, 12.0),
            (i.xy, -6.0),
            (i.xz, 0.0),
        ] {
            assert!((a - b).abs() < 1e-12, "{i:?}");
        }
    }
}
