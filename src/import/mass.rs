//! The deck's mass cards as 6×6 rigid-body masses about a reference point (basic axes): CONM2
//! and CONM1 at their grid, CMASS1 (+PMASS) and CMASS2 on one component of a grid's displacement
//! system. Beside the QRG mass each card carries what the solvers' grid point weight generators
//! add for it, since those prints depart from the QRG (SPEC §18, README "Known solver deviations").

use super::cards::Card;
use super::geometry::{Geometry, Grid};
use crate::error::Result;
use crate::model::Inertia;
use crate::nastran::card::Conm2;
use crate::solve::{rigid_transfer, skew};
use nalgebra::{Matrix3, Matrix6, RowVector6, Vector3};
use std::collections::BTreeMap;

/// One mass card's contribution about the reference point, before PARAM,WTMASS.
pub struct Contribution {
    /// The QRG mass, what every solver's eigen solution is defined by.
    pub mass: Matrix6<f64>,
    /// What MYSTRAN 18's GPWG adds: a CONM2's own I21/I31/I32 enter with the sign opposite to
    /// the QRG's, and a scalar mass (CMASS) is left out.
    pub mystran_print: Matrix6<f64>,
    /// What MSC/NX Nastran's GPWG adds: the QRG mass, scalar masses left out.
    pub nastran_print: Matrix6<f64>,
}

impl Contribution {
    fn rigid(mass: Matrix6<f64>, mystran_print: Matrix6<f64>) -> Self {
        Contribution {
            mass,
            mystran_print,
            nastran_print: mass,
        }
    }

    fn scalar(mass: Matrix6<f64>) -> Self {
        Contribution {
            mass,
            mystran_print: Matrix6::zeros(),
            nastran_print: Matrix6::zeros(),
        }
    }
}

/// 6×6 mass of a point mass `m` at `p` (relative to the reference point) with inertia `j`
/// (basic, about p): with u = u₀ + θ × p = [I | skew(p)ᵀ]·X, M = Bᵀ m B + diag(0, J).
pub fn point_mass(m: f64, p: &Vector3<f64>, j: &Matrix3<f64>) -> Matrix6<f64> {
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

/// CONM2 (fields and defaults in `nastran::card::Conm2`) about the reference point.
pub fn conm2(
    card: &Card,
    geometry: &mut Geometry,
    reference: &Vector3<f64>,
) -> Result<Contribution> {
    let conm2 = Conm2::read(card)?;
    let g = geometry.grid(conm2.grid, card)?;
    let (m, cid, i) = (conm2.mass, conm2.cid, conm2.inertia);
    if m < 0.0 {
        return Err(card.error(format!("field 5: expected a mass ≥ 0, found {m}")));
    }
    let x = Vector3::from(conm2.offset);
    let products = |sign: f64| {
        Matrix3::new(
            i[0],
            sign * i[1],
            sign * i[3], //
            sign * i[1],
            i[2],
            sign * i[4], //
            sign * i[3],
            sign * i[4],
            i[5],
        )
    };
    let (at, axes) = match cid {
        -1 => (x, Matrix3::identity()),
        c if c >= 0 => {
            let axes = geometry.system(c, card)?.axes_at(&g.position);
            (g.position + axes * x, axes)
        }
        c => return Err(card.error(format!("field 4: expected CID ≥ −1, found {c}"))),
    };
    let about = at - reference;
    let basic = |j: Matrix3<f64>| point_mass(m, &about, &(axes * j * axes.transpose()));
    Ok(Contribution::rigid(
        basic(products(-1.0)),
        basic(products(1.0)),
    ))
}

/// CONM1 EID G CID M11 M21 M22 M31 M32 / M33 M41 … M66: a 6×6 mass at G in CID's axes.
pub fn conm1(
    card: &Card,
    geometry: &mut Geometry,
    reference: &Vector3<f64>,
) -> Result<Contribution> {
    let (g, cid) = grid_and_system(card, geometry)?;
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
    let b = grid_transfer(&g.position, reference);
    let mass = b.transpose() * t * local * t.transpose() * b;
    Ok(Contribution::rigid(mass, mass))
}

/// A CONM's grid (field 3) and coordinate system (field 4, blank = 0).
fn grid_and_system(card: &Card, geometry: &mut Geometry) -> Result<(Grid, i64)> {
    card.id()?;
    let g = geometry.grid(card.int(1)?, card)?;
    Ok((g, card.int_or_blank(2)?.unwrap_or(0)))
}

/// X_grid = [I skew(g − ref)ᵀ; 0 I]·X_ref: a grid's six motions from the reference point's.
/// The translations are the rigid transfer the isolators use; rotations are the body's.
fn grid_transfer(grid: &Vector3<f64>, reference: &Vector3<f64>) -> Matrix6<f64> {
    let mut b = Matrix6::identity();
    b.fixed_view_mut::<3, 6>(0, 0)
        .copy_from(&rigid_transfer(grid, reference));
    b
}

/// One end of a scalar mass: a grid and its component (1–6, in the grid's CD axes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ScalarEnd {
    pub grid: i64,
    pub component: u8,
}

/// CMASS1 EID PID G1 C1 G2 C2 (PMASS) or CMASS2 EID M G1 C1 G2 C2: the mass and its two ends
/// (the second None for a grounded end). Scalar points (CMASS3/4, a blank component) are refused.
pub fn scalar_ends(
    card: &Card,
    pmass: &BTreeMap<i64, f64>,
) -> Result<(f64, ScalarEnd, Option<ScalarEnd>)> {
    card.id()?;
    let m = match card.name.as_str() {
        "CMASS1" => {
            let pid = card.int_or_blank(1)?.unwrap_or(card.id()?);
            *pmass
                .get(&pid)
                .ok_or_else(|| card.error(format!("property PMASS {pid} is not defined")))?
        }
        _ => card.real_or(1, 0.0)?,
    };
    let end = |at: usize| -> Result<Option<ScalarEnd>> {
        let Some(grid) = card.int_or_blank(at)? else {
            return Ok(None);
        };
        let component = card.int_or_blank(at + 1)?.unwrap_or(0);
        if !(1..=6).contains(&component) {
            return Err(card.error(format!(
                "field {}: component {component} — a scalar point is not part of a rigid body; expected a grid component 1 to 6",
                at + 3
            )));
        }
        Ok(Some(ScalarEnd {
            grid,
            component: component as u8,
        }))
    };
    match (end(2)?, end(4)?) {
        (Some(a), b) => Ok((m, a, b)),
        (None, Some(b)) => Ok((m, b, None)),
        (None, None) => Err(card.error("neither G1 nor G2 is given")),
    }
}

/// The row that gives a grid component's motion from the reference point's six motions.
pub fn scalar_row(
    end: &ScalarEnd,
    geometry: &mut Geometry,
    reference: &Vector3<f64>,
    card: &Card,
) -> Result<RowVector6<f64>> {
    let g = geometry.grid(end.grid, card)?;
    let c = usize::from(end.component - 1);
    let mut select = RowVector6::zeros();
    // Components 1–3 are translations along the CD axes, 4–6 rotations about them.
    let axis = g.axes.column(c % 3);
    for k in 0..3 {
        select[3 * (c / 3) + k] = axis[k];
    }
    Ok(select * grid_transfer(&g.position, reference))
}

/// A scalar mass `m` on the motion `row`·X.
pub fn scalar_mass(m: f64, row: &RowVector6<f64>) -> Contribution {
    Contribution::scalar(row.transpose() * row * m)
}

/// PMASS PID1 M1 PID2 M2 PID3 M3 PID4 M4.
pub fn pmass(cards: &[Card]) -> Result<BTreeMap<i64, f64>> {
    let mut out = BTreeMap::new();
    for card in cards.iter().filter(|c| c.name == "PMASS") {
        for k in (0..8).step_by(2) {
            if let Some(pid) = card.int_or_blank(k)?
                && out.insert(pid, card.real(k + 1)?).is_some()
            {
                return Err(card.error(format!("duplicate property id {pid}")));
            }
        }
    }
    Ok(out)
}

/// Mass, CG (basic) and inertia at the CG of a 6×6 mass about `reference`. None when the matrix
/// is not that of a rigid body: translational mass not the same along every axis, or a
/// translation–rotation coupling that is not m·skew(CG) (a CMASS on some components only, a
/// general CONM1).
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
    if (st - s.transpose()).amax() > 1e-9 * cg.norm().max(reference.norm()).max(1.0) {
        return None;
    }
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

    #[test]
    fn a_coupling_that_is_not_a_lever_arm_is_no_rigid_body() {
        let mut m = point_mass(2.0, &Vector3::new(1.0, 0.0, 0.0), &Matrix3::identity());
        m[(0, 3)] += 0.5;
        m[(3, 0)] += 0.5;
        assert!(mass_properties(&m, &Vector3::zeros()).is_none());
    }
}
