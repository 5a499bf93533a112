//! The bulk data of the model itself: coordinate systems, grids, the body's CONM2 and RBE2s,
//! the isolators (CBUSH/PBUSH or CELAS2) and their constraints.

use super::*;
use crate::nastran::card::{Cbush, Conm2, Cord2, CordKind, Grid, Orientation, Pbush, Rbe2};

pub(super) fn vector_fields(v: &Vector3<f64>) -> [Field; 3] {
    [Field::Real(v.x), Field::Real(v.y), Field::Real(v.z)]
}

/// CORD2R `id` with origin `origin`, x axis `x` and z axis `z` (unit, perpendicular).
pub(super) fn cord2r(
    w: &mut CardWriter,
    id: i64,
    origin: &Vector3<f64>,
    x: &Vector3<f64>,
    z: &Vector3<f64>,
) -> Result<()> {
    // A = origin, B on the z axis, C in the x-z plane. B and C sit as far from A as A is from
    // the basic origin, so rounding the coordinates tilts the axes no more than it moves A.
    let reach = origin.amax().max(1.0);
    let point = |v: Vector3<f64>| [v.x, v.y, v.z];
    let cord = Cord2 {
        kind: CordKind::Rectangular,
        cid: id,
        rid: 0,
        a: point(*origin),
        b: point(origin + z * reach),
        c: point(origin + x * reach),
    };
    w.card(&cord.card())
}

/// The geometry every deck shares: CORD2R per isolator, the CG grid, body and base grids, point
/// grids, the body's CONM2 and the RBE2 that makes the body rigid. `isolator_cd` puts the
/// isolator grids in their CORD2R (NASTRAN-95 orients its scalar springs that way).
pub(super) fn body_and_isolators(
    w: &mut CardWriter,
    model: &Model,
    isolator_cd: bool,
    rbe2: &'static str,
) -> Result<()> {
    w.comment("isolator axes: CORD2R i, x = p (axial), y = q, z = r");
    for (i, iso) in model.isolators.iter().enumerate() {
        let (p, r) = (
            iso.axes.column(0).into_owned(),
            iso.axes.column(2).into_owned(),
        );
        cord2r(w, isolator_cord(i), &iso.position, &p, &r)?;
    }
    w.comment("grids: CG, isolator body sides, isolator base sides, named points");
    grid(w, CG_GRID, &model.body.cg, 0)?;
    for (i, iso) in model.isolators.iter().enumerate() {
        let cd = if isolator_cd { isolator_cord(i) } else { 0 };
        grid(w, body_grid(i), &iso.position, cd)?;
    }
    for (i, iso) in model.isolators.iter().enumerate() {
        let cd = if isolator_cd { isolator_cord(i) } else { 0 };
        grid(w, base_grid(i), &iso.position, cd)?;
    }
    for (j, p) in model.points.iter().enumerate() {
        grid(w, point_grid(j), &p.position, 0)?;
    }
    let b = &model.body;
    let i = &b.inertia;
    w.comment("body: I21, I31, I32 are +Ixy, +Ixz, +Iyz (Nastran puts -I21 off the diagonal)");
    let conm2 = Conm2 {
        eid: BODY_CONM2,
        grid: CG_GRID,
        cid: 0,
        mass: b.mass,
        offset: [0.0; 3],
        inertia: [i.xx, i.xy, i.yy, i.xz, i.yz, i.zz],
    };
    w.card(&conm2.card())?;
    let mut dependents: Vec<i64> = (0..model.isolators.len()).map(body_grid).collect();
    dependents.extend((0..model.points.len()).map(point_grid));
    rigid(w, rbe2, BODY_RBE2, CG_GRID, &dependents)
}

pub(super) fn grid(w: &mut CardWriter, id: i64, at: &Vector3<f64>, cd: i64) -> Result<()> {
    let grid = Grid {
        id,
        cp: None,
        x: [at.x, at.y, at.z],
        cd: (cd != 0).then_some(cd),
    };
    w.card(&grid.card())
}

pub(super) fn rigid(
    w: &mut CardWriter,
    name: &'static str,
    id: i64,
    master: i64,
    dependents: &[i64],
) -> Result<()> {
    let rbe2 = Rbe2 {
        eid: id,
        independent: master,
        components: 123456,
        dependents: dependents.to_vec(),
    };
    w.card(&rbe2.card(name))
}

pub(super) fn base_grids(model: &Model) -> Vec<i64> {
    (0..model.isolators.len()).map(base_grid).collect()
}

/// What every modes deck ends with: the base grids fixed, the eigenvalue method, the template.
pub(super) fn modes_deck(
    deck: &Deck,
    mut w: CardWriter,
    method: impl FnOnce(&mut CardWriter) -> Result<()>,
    template: &str,
    extension: &str,
) -> Result<Vec<DeckFile>> {
    spc1(&mut w, 123456, &base_grids(deck.model))?;
    method(&mut w)?;
    Ok(vec![assemble(
        deck,
        template,
        None,
        &[],
        "",
        w.finish(),
        extension,
    )?])
}

/// PARAM,GRDPNT,1: the grid point weight generator prints the deck's mass, CG and inertia about
/// the CG grid, which the comparison checks against the model.
pub(super) fn grid_point_weight(w: &mut CardWriter) -> Result<()> {
    w.card(&Card::new(
        "PARAM",
        vec!["GRDPNT".into(), Field::Int(CG_GRID)],
    ))
}

pub(super) fn spc1(w: &mut CardWriter, components: i64, grids: &[i64]) -> Result<()> {
    let mut f = vec![Field::Int(SPC_SET), Field::Int(components)];
    f.extend(grids.iter().map(|&g| Field::Int(g)));
    w.card(&Card::new("SPC1", f))
}

/// CBUSH from base to body grid in the isolator's CORD2R, and its PBUSH: K1–K3 = kp, kq, kr,
/// K4–K6 = the rotational stiffness about p, q, r (SPEC §2), B for viscous dampers, GE for
/// structural damping.
pub(super) fn bushes(
    w: &mut CardWriter,
    model: &Model,
    dampers: bool,
    structural: Option<f64>,
) -> Result<()> {
    w.comment("isolators: CBUSH base -> body in CORD2R i; PBUSH K1..K3 = kp, kq, kr");
    for (i, iso) in model.isolators.iter().enumerate() {
        let cbush = Cbush {
            eid: bush_id(i),
            pid: bush_id(i),
            ga: base_grid(i),
            gb: Some(body_grid(i)),
            orientation: Orientation::None,
            cid: Some(isolator_cord(i)),
            s: Cbush::S,
            ocid: Cbush::OCID,
        };
        w.card(&cbush.card())?;
        let ([kp, kq, kr], [krp, krq, krr]) = (iso.stiffness, iso.rotational);
        let pbush = Pbush {
            pid: bush_id(i),
            k: Some([kp, kq, kr, krp, krq, krr]),
            b: iso
                .damping
                .filter(|_| dampers)
                .map(|[cp, cq, cr]| [cp, cq, cr, 0.0, 0.0, 0.0]),
            ge: structural.map(|g| [g; 6]),
        };
        w.card(&pbush.card())?;
    }
    Ok(())
}
