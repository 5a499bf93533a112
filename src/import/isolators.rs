//! Isolators: CBUSH/PBUSH, CELAS1/CELAS2 (+PELAS) and CDAMP1/CDAMP2 (+PDAMP) between a body grid
//! and a ground grid. The springs between one body grid and one ground grid are one isolator;
//! its stiffness, read in the first element's axes (the CBUSH's, or the body grid's CD), becomes
//! kp, kq, kr along and rp, rq, rr about p, q, r.

use super::cards::Card;
use super::geometry::Geometry;
use crate::error::{Error, Result};
use crate::nastran::card::{Cbush, Celas2, Orientation, Pbush};
use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use std::collections::{BTreeMap, BTreeSet};

/// An isolator as the deck defines it, in basic axes.
#[derive(Debug, Clone)]
pub struct DeckIsolator {
    pub body_grid: i64,
    pub ground_grid: Option<i64>,
    pub elements: Vec<String>,
    pub position: Vector3<f64>,
    pub axes: Matrix3<f64>,
    pub stiffness: [f64; 3],
    pub rotational: [f64; 3],
    pub damping: Option<[f64; 3]>,
    /// Structural damping GE of the isolator's springs (one value, or none).
    pub structural: Option<f64>,
}

/// Where a spring's end is.
pub struct Ends<'a> {
    pub body: &'a BTreeSet<i64>,
    pub ground: &'a BTreeSet<i64>,
}

/// Stiffness and damping in basic axes: translational (t) and rotational (r) 3×3 blocks.
#[derive(Default, Clone, Copy)]
struct Springs {
    k_t: Matrix3<f64>,
    k_r: Matrix3<f64>,
    c_t: Matrix3<f64>,
    c_r: Matrix3<f64>,
}

impl std::ops::AddAssign for Springs {
    fn add_assign(&mut self, o: Springs) {
        self.k_t += o.k_t;
        self.k_r += o.k_r;
        self.c_t += o.c_t;
        self.c_r += o.c_r;
    }
}

/// One element's contribution, before the isolator is assembled.
#[derive(Default)]
struct Parts {
    first_card: usize,
    elements: Vec<String>,
    position: Option<Vector3<f64>>,
    axes: Option<Matrix3<f64>>,
    m: Springs,
    ge: BTreeSet<u64>,
    /// K1–K6 and B1–B3 summed as given, while every element acts in the first one's axes: the
    /// deck's own numbers, without the round-off of a rotation to basic and back.
    exact: Option<[f64; 9]>,
}

pub fn isolators(
    cards: &[Card],
    geometry: &mut Geometry,
    ends: &Ends,
    notes: &mut Vec<String>,
) -> Result<Vec<DeckIsolator>> {
    let properties = Properties::read(cards)?;
    let mut parts: BTreeMap<(i64, Option<i64>), Parts> = BTreeMap::new();
    for (index, card) in cards.iter().enumerate() {
        let element = match card.name.as_str() {
            "CBUSH" => bush(card, geometry, &properties)?,
            "CELAS1" | "CELAS2" | "CDAMP1" | "CDAMP2" => scalar(card, geometry, &properties)?,
            _ => continue,
        };
        let (body, ground) = classify(card, &element, ends)?;
        let Some(body) = body else {
            notes.push(format!(
                "{} (line {}) joins two ground grids: it carries no load and is ignored",
                card.label(),
                card.line().unwrap_or(0)
            ));
            continue;
        };
        let p = parts.entry((body, ground)).or_insert_with(|| Parts {
            first_card: index,
            ..Parts::default()
        });
        let position = element
            .position
            .unwrap_or(geometry.grid(body, card)?.position);
        match p.position {
            Some(at) if (at - position).norm() > 1e-9 * at.norm().max(1.0) => {
                return Err(card.error(format!(
                    "its elastic centre {position:?} differs from that of the other springs between GRID {body} and {} ({at:?}); one isolator has one elastic centre",
                    ground.map_or("ground".to_string(), |g| format!("GRID {g}"))
                )));
            }
            _ => p.position = Some(position),
        }
        let axes = element.axes.unwrap_or(geometry.grid(body, card)?.axes);
        match p.axes {
            None => {
                p.axes = Some(axes);
                p.exact = Some(element.local);
            }
            Some(first) if first == axes => {
                if let Some(sum) = &mut p.exact {
                    sum.iter_mut()
                        .zip(&element.local)
                        .for_each(|(s, v)| *s += v);
                }
            }
            Some(_) => p.exact = None,
        }
        p.m += element.m;
        p.ge.extend(element.ge.iter().map(|g| g.to_bits()));
        p.elements.push(card.label());
    }
    let mut out: Vec<(usize, DeckIsolator)> = Vec::new();
    for ((body, ground), p) in parts {
        let card = &cards[p.first_card];
        if p.m.c_r.amax() > 0.0 {
            return Err(card.error(
                "rotational dampers (CBUSH B4–B6, CDAMP on components 4–6) are not represented",
            ));
        }
        let axes = principal_axes(&p, card)?;
        let diag = |m: &Matrix3<f64>, at: usize| match p.exact {
            Some(e) if p.axes == Some(axes) => [e[at], e[at + 1], e[at + 2]],
            _ => {
                let d = axes.transpose() * m * axes;
                [d[(0, 0)], d[(1, 1)], d[(2, 2)]]
            }
        };
        let c = diag(&p.m.c_t, 6);
        let structural = match p.ge.len() {
            0 => None,
            1 => p.ge.first().map(|&b| f64::from_bits(b)),
            _ => {
                return Err(card.error(
                    "its springs carry different GE; the model has one structural damping G",
                ));
            }
        };
        out.push((
            p.first_card,
            DeckIsolator {
                body_grid: body,
                ground_grid: ground,
                elements: p.elements.clone(),
                position: p.position.unwrap_or_default(),
                axes,
                stiffness: diag(&p.m.k_t, 0),
                rotational: diag(&p.m.k_r, 3),
                damping: (c.iter().any(|&v| v != 0.0)).then_some(c),
                structural,
            },
        ));
    }
    out.sort_by_key(|(first, _)| *first);
    Ok(out.into_iter().map(|(_, i)| i).collect())
}

/// Axes in which every matrix of the isolator is diagonal: the first element's own axes when
/// they do, otherwise the principal axes of the translational stiffness.
fn principal_axes(p: &Parts, card: &Card) -> Result<Matrix3<f64>> {
    let all = [&p.m.k_t, &p.m.k_r, &p.m.c_t];
    if all.iter().any(|m| m.iter().any(|v| !v.is_finite())) {
        return Err(card.error("the isolator's stiffness or damping is not finite"));
    }
    let diagonal_in = |a: &Matrix3<f64>| {
        all.iter().all(|m| {
            let d = a.transpose() * *m * a;
            let scale = m.amax();
            (0..3).all(|r| (0..3).all(|c| r == c || d[(r, c)].abs() <= 1e-9 * scale))
        })
    };
    if let Some(a) = p.axes
        && diagonal_in(&a)
    {
        return Ok(a);
    }
    let eig = SymmetricEigen::new(p.m.k_t);
    let mut a = eig.eigenvectors;
    if a.determinant() < 0.0 {
        let flipped = -a.column(2);
        a.set_column(2, &flipped);
    }
    if diagonal_in(&a) {
        return Ok(a);
    }
    Err(card.error(
        "the rotational stiffness or the dampers of this isolator are not aligned with the principal axes of its translational stiffness; the model holds one set of axes per isolator",
    ))
}

/// One spring element in basic axes.
#[derive(Default)]
struct Element {
    grids: [Option<i64>; 2],
    position: Option<Vector3<f64>>,
    axes: Option<Matrix3<f64>>,
    m: Springs,
    ge: Vec<f64>,
    /// K1–K6, B1–B3 in the element's own axes.
    local: [f64; 9],
}

/// Which end is the body; the other end must be ground (or blank).
fn classify(card: &Card, e: &Element, ends: &Ends) -> Result<(Option<i64>, Option<i64>)> {
    let on_body = |g: Option<i64>| g.is_some_and(|g| ends.body.contains(&g));
    let grounded = |g: Option<i64>| g.is_none_or(|g| ends.ground.contains(&g));
    let [a, b] = e.grids;
    match (on_body(a), on_body(b)) {
        (true, true) => Err(card.error(
            "a spring between two grids of the rigid body carries no load and has no place in the model; only springs from the body to ground are represented",
        )),
        (true, false) if grounded(b) => Ok((a, b)),
        (false, true) if grounded(a) => Ok((b, a)),
        (false, false) if grounded(a) && grounded(b) => Ok((None, None)),
        _ => {
            let stray = [a, b]
                .into_iter()
                .flatten()
                .find(|g| !ends.body.contains(g) && !ends.ground.contains(g))
                .unwrap_or(0);
            Err(card.error(format!(
                "GRID {stray} is neither on the rigid body nor grounded (SPC on all six DOF or the large-mass base); only springs from the body to ground are represented"
            )))
        }
    }
}

/// The element properties by id: PBUSH, PELAS (two per card), PDAMP (four per card).
struct Properties {
    pbush: BTreeMap<i64, Pbush>,
    pelas: BTreeMap<i64, (f64, f64)>,
    pdamp: BTreeMap<i64, f64>,
}

impl Properties {
    fn read(cards: &[Card]) -> Result<Self> {
        let mut p = Properties {
            pbush: BTreeMap::new(),
            pelas: BTreeMap::new(),
            pdamp: BTreeMap::new(),
        };
        let duplicate = |card: &Card, id: i64| card.error(format!("duplicate property id {id}"));
        for card in cards {
            match card.name.as_str() {
                "PBUSH" => {
                    let pbush = Pbush::read(card)?;
                    let pid = pbush.pid;
                    if p.pbush.insert(pid, pbush).is_some() {
                        return Err(duplicate(card, pid));
                    }
                }
                "PELAS" => {
                    for at in [0, 4] {
                        if let Some(id) = card.int_or_blank(at)? {
                            let value = (card.real(at + 1)?, card.real_or(at + 2, 0.0)?);
                            if p.pelas.insert(id, value).is_some() {
                                return Err(duplicate(card, id));
                            }
                        }
                    }
                }
                "PDAMP" => {
                    for at in [0, 2, 4, 6] {
                        if let Some(id) = card.int_or_blank(at)?
                            && p.pdamp.insert(id, card.real(at + 1)?).is_some()
                        {
                            return Err(duplicate(card, id));
                        }
                    }
                }
                _ => {}
            }
        }
        Ok(p)
    }
}

fn missing_property(card: &Card, pid: i64, kind: &str) -> Error {
    card.error(format!("property {kind} {pid} is not defined"))
}

/// CBUSH EID PID GA GB GO/X1 X2 X3 CID / S OCID: the spring at GA + S·(GB − GA) in the axes of
/// CID, or with CID blank x along GA→GB and y towards the orientation vector (or GO).
fn bush(card: &Card, geometry: &mut Geometry, properties: &Properties) -> Result<Element> {
    let bush = Cbush::read(card)?;
    let pbush = properties
        .pbush
        .get(&bush.pid)
        .ok_or_else(|| missing_property(card, bush.pid, "PBUSH"))?;
    let (ga, gb) = (bush.ga, bush.gb);
    let a = geometry.grid(ga, card)?;
    let b_position = match gb {
        Some(g) => geometry.grid(g, card)?.position,
        None => a.position,
    };
    if bush.ocid >= 0 {
        return Err(card.error("offsets (OCID ≥ 0) are not represented"));
    }
    let position = a.position + (b_position - a.position) * bush.s;
    let axes = match bush.cid {
        Some(cid) => geometry.system(cid, card)?.axes_at(&a.position),
        None => {
            let x = b_position - a.position;
            if x.norm() <= 1e-12 * a.position.norm().max(1.0) {
                return Err(card.error(
                    "GA and GB coincide and CID is blank: the element axes are undefined (give a CID)",
                ));
            }
            let v = match bush.orientation {
                Orientation::Grid(go) => geometry.grid(go, card)?.position - a.position,
                Orientation::Vector(x) => a.axes * Vector3::from(x),
                Orientation::None => Vector3::zeros(),
            };
            let z = x.cross(&v);
            if z.norm() <= 1e-12 * x.norm() * v.norm().max(f64::MIN_POSITIVE) {
                return Err(card.error(
                    "the orientation vector (X1–X3 or GO) is missing or parallel to GA→GB",
                ));
            }
            let (x, z) = (x.normalize(), z.normalize());
            Matrix3::from_columns(&[x, z.cross(&x), z])
        }
    };
    let rotate = |d: &[f64]| {
        axes * Matrix3::from_diagonal(&Vector3::new(d[0], d[1], d[2])) * axes.transpose()
    };
    let (k, c) = (pbush.k.unwrap_or([0.0; 6]), pbush.b.unwrap_or([0.0; 6]));
    let ge: Vec<f64> = pbush
        .ge
        .map(|g| {
            g.iter()
                .zip(&k)
                .filter(|(_, k)| **k != 0.0)
                .map(|(g, _)| *g)
                .collect()
        })
        .unwrap_or_default();
    Ok(Element {
        grids: [Some(ga), gb],
        position: Some(position),
        axes: Some(axes),
        m: Springs {
            k_t: rotate(&k[..3]),
            k_r: rotate(&k[3..]),
            c_t: rotate(&c[..3]),
            c_r: rotate(&c[3..]),
        },
        ge: ge.into_iter().filter(|&g| g != 0.0).collect(),
        local: [k[0], k[1], k[2], k[3], k[4], k[5], c[0], c[1], c[2]],
    })
}

/// CELAS1/CELAS2/CDAMP1/CDAMP2: a scalar spring or damper on component C1 of G1 and C2 of G2
/// (each in its grid's CD axes); G2 blank is ground.
fn scalar(card: &Card, geometry: &mut Geometry, properties: &Properties) -> Result<Element> {
    card.id()?;
    let damper = card.name.starts_with("CDAMP");
    let (value, ge) = match card.name.as_str() {
        "CELAS2" => {
            let spring = Celas2::read(card)?;
            (spring.k, spring.ge)
        }
        "CDAMP2" => (card.real(1)?, 0.0),
        "CELAS1" => {
            let pid = card.int(1)?;
            *properties
                .pelas
                .get(&pid)
                .ok_or_else(|| missing_property(card, pid, "PELAS"))?
        }
        _ => {
            let pid = card.int(1)?;
            let b = *properties
                .pdamp
                .get(&pid)
                .ok_or_else(|| missing_property(card, pid, "PDAMP"))?;
            (b, 0.0)
        }
    };
    let mut grids = [None, None];
    let mut directions = Vec::new();
    for (end, at) in [(0, 2), (1, 4)] {
        let Some(g) = card.int_or_blank(at)? else {
            continue;
        };
        let c = card.int_or_blank(at + 1)?.unwrap_or(0);
        if !(1..=6).contains(&c) {
            return Err(card.error(format!(
                "field {}: expected a component 1 to 6 of GRID {g}, found {c} (scalar points are not represented)",
                at + 3
            )));
        }
        let grid = geometry.grid(g, card)?;
        grids[end] = Some(g);
        directions.push((c > 3, grid.axes.column(((c - 1) % 3) as usize).into_owned()));
    }
    if grids[0].is_none() {
        return Err(card.error("G1 is blank: the spring is not attached to a grid"));
    }
    if let [(ra, da), (rb, db)] = directions[..]
        && (ra != rb || da.dot(&db) < 1.0 - 1e-9)
    {
        return Err(card.error(
            "its two ends act in different directions (components or CD axes differ); the model's springs act alike at both ends",
        ));
    }
    let (rotational, e) = directions[0];
    let m = e * e.transpose() * value;
    // In the grid's CD axes the spring sits on one component.
    let c1 = card.int_or_blank(3)?.unwrap_or(1) as usize;
    let mut local = [0.0; 9];
    local[if damper { 6 + (c1 - 1) % 3 } else { c1 - 1 }] = value;
    let mut el = Element {
        grids,
        local,
        ..Element::default()
    };
    match (damper, rotational) {
        (false, false) => el.m.k_t = m,
        (false, true) => el.m.k_r = m,
        (true, false) => el.m.c_t = m,
        (true, true) => el.m.c_r = m,
    }
    if ge != 0.0 {
        el.ge.push(ge);
    }
    Ok(el)
}
