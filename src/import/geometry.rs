//! Grids and coordinate systems in basic axes: GRID (CP, CD) with GRDSET defaults,
//! CORD2R/2C/2S by three points in their RID system, CORD1R/1C/1S by three grids. Chains resolve
//! in order; a reference to a missing system, or a chain that comes back to itself, is refused.

use super::cards::Card;
use crate::error::Result;
use crate::nastran::card::{Cord2, CordKind, Grid as GridCard};
use nalgebra::{Matrix3, Vector3};
use std::collections::BTreeMap;

/// A resolved coordinate system: origin and axes (columns) in basic.
#[derive(Debug, Clone, Copy)]
pub struct System {
    kind: CordKind,
    origin: Vector3<f64>,
    axes: Matrix3<f64>,
}

impl System {
    fn basic() -> Self {
        System {
            kind: CordKind::Rectangular,
            origin: Vector3::zeros(),
            axes: Matrix3::identity(),
        }
    }

    /// A point given in this system's coordinates (R, θ°, z / R, θ°, φ° for C / S), in basic.
    fn point_in_basic(&self, c: &Vector3<f64>) -> Vector3<f64> {
        let local = match self.kind {
            CordKind::Rectangular => *c,
            CordKind::Cylindrical => {
                let t = c.y.to_radians();
                Vector3::new(c.x * t.cos(), c.x * t.sin(), c.z)
            }
            CordKind::Spherical => {
                let (t, p) = (c.y.to_radians(), c.z.to_radians());
                Vector3::new(
                    c.x * t.sin() * p.cos(),
                    c.x * t.sin() * p.sin(),
                    c.x * t.cos(),
                )
            }
        };
        self.origin + self.axes * local
    }

    /// The axes (columns, basic) of displacements at basic point `at`: for C and S systems the
    /// local radial, tangential and axial (or polar, azimuthal) directions there.
    pub fn axes_at(&self, at: &Vector3<f64>) -> Matrix3<f64> {
        let l = self.axes.transpose() * (at - self.origin);
        let local = match self.kind {
            CordKind::Rectangular => Matrix3::identity(),
            CordKind::Cylindrical => {
                let t = l.y.atan2(l.x);
                let (s, c) = t.sin_cos();
                Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
            }
            CordKind::Spherical => {
                let p = l.y.atan2(l.x);
                let t = (l.x.hypot(l.y)).atan2(l.z);
                let ((st, ct), (sp, cp)) = (t.sin_cos(), p.sin_cos());
                Matrix3::new(st * cp, ct * cp, -sp, st * sp, ct * sp, cp, ct, -st, 0.0)
            }
        };
        self.axes * local
    }
}

/// A grid in basic: position and displacement axes.
#[derive(Debug, Clone, Copy)]
pub struct Grid {
    pub position: Vector3<f64>,
    pub axes: Matrix3<f64>,
}

/// The deck's grids and systems, resolved lazily so that chains resolve in any card order.
pub struct Geometry<'a> {
    grid_cards: BTreeMap<i64, &'a Card>,
    system_cards: BTreeMap<i64, (&'a Card, usize)>,
    grdset: (i64, i64),
    /// GRDSET field 8 (PS), the default permanent constraints, and its card.
    grdset_ps: Option<&'a Card>,
    grids: BTreeMap<i64, Grid>,
    systems: BTreeMap<i64, System>,
}

/// What a resolution is waiting on, to find a chain that comes back to itself.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Pending {
    Grid(i64),
    System(i64),
}

impl<'a> Geometry<'a> {
    /// Indexes GRID, GRDSET and CORD cards; a duplicate id is refused.
    pub fn new(cards: &'a [Card]) -> Result<Self> {
        let mut g = Geometry {
            grid_cards: BTreeMap::new(),
            system_cards: BTreeMap::new(),
            grdset: (0, 0),
            grdset_ps: None,
            grids: BTreeMap::new(),
            systems: BTreeMap::new(),
        };
        for card in cards {
            match card.name.as_str() {
                "GRID" if g.grid_cards.insert(card.id()?, card).is_some() => {
                    return Err(card.error("duplicate GRID id"));
                }
                "GRDSET" => {
                    g.grdset = (
                        card.int_or_blank(1)?.unwrap_or(0),
                        card.int_or_blank(5)?.unwrap_or(0),
                    );
                    g.grdset_ps = (!card.is_blank(6)).then_some(card);
                }
                "CORD2R" | "CORD2C" | "CORD2S" => g.add_system(card, 0)?,
                "CORD1R" | "CORD1C" | "CORD1S" => {
                    g.add_system(card, 0)?;
                    if !card.is_blank(4) {
                        g.add_system(card, 4)?;
                    }
                }
                _ => {}
            }
        }
        Ok(g)
    }

    fn add_system(&mut self, card: &'a Card, at: usize) -> Result<()> {
        let id = card.int(at)?;
        if id <= 0 {
            return Err(card.error(format!(
                "field {}: expected a coordinate system id > 0, found {id}",
                at + 2
            )));
        }
        if self.system_cards.insert(id, (card, at)).is_some() {
            return Err(card.error(format!("duplicate coordinate system id {id}")));
        }
        Ok(())
    }

    /// The permanent single-point constraints of each grid: GRID field 8 (PS), or GRDSET's when
    /// that is blank, with the card that sets them.
    pub fn permanent_constraints(&self) -> Vec<(i64, &'a Card)> {
        self.grid_cards
            .iter()
            .filter_map(|(&id, &card)| match (card.is_blank(6), self.grdset_ps) {
                (true, grdset) => grdset.map(|g| (id, g)),
                (false, _) => Some((id, card)),
            })
            .collect()
    }

    pub fn grid_ids(&self) -> impl Iterator<Item = i64> + '_ {
        self.grid_cards.keys().copied()
    }

    /// Grid `id` in basic; `by` names the card that refers to it.
    pub fn grid(&mut self, id: i64, by: &Card) -> Result<Grid> {
        self.grid_in(id, by, &mut Vec::new())
    }

    /// System `id` in basic (0 = basic).
    pub fn system(&mut self, id: i64, by: &Card) -> Result<System> {
        self.system_in(id, by, &mut Vec::new())
    }

    fn grid_in(&mut self, id: i64, by: &Card, stack: &mut Vec<Pending>) -> Result<Grid> {
        if let Some(g) = self.grids.get(&id) {
            return Ok(*g);
        }
        let card = *self
            .grid_cards
            .get(&id)
            .ok_or_else(|| by.error(format!("GRID {id} is not defined")))?;
        enter(stack, Pending::Grid(id), card)?;
        let grid = GridCard::read(card)?;
        let cp = grid.cp.unwrap_or(self.grdset.0);
        let cd = grid.cd.unwrap_or(self.grdset.1);
        let local = Vector3::from(grid.x);
        let position = self.system_in(cp, card, stack)?.point_in_basic(&local);
        let axes = self.system_in(cd, card, stack)?.axes_at(&position);
        stack.pop();
        let grid = Grid { position, axes };
        self.grids.insert(id, grid);
        Ok(grid)
    }

    fn system_in(&mut self, id: i64, by: &Card, stack: &mut Vec<Pending>) -> Result<System> {
        if id == 0 {
            return Ok(System::basic());
        }
        if let Some(s) = self.systems.get(&id) {
            return Ok(*s);
        }
        let (card, at) = *self
            .system_cards
            .get(&id)
            .ok_or_else(|| by.error(format!("coordinate system {id} is not defined")))?;
        enter(stack, Pending::System(id), card)?;
        let kind = CordKind::of(&card.name);
        let (a, b, c) = if card.name.starts_with("CORD2") {
            let cord = Cord2::read(card)?;
            let reference = self.system_in(cord.rid, card, stack)?;
            let point = |p: [f64; 3]| reference.point_in_basic(&Vector3::from(p));
            (point(cord.a), point(cord.b), point(cord.c))
        } else {
            let mut p = [Vector3::zeros(); 3];
            for (k, slot) in p.iter_mut().enumerate() {
                *slot = self.grid_in(card.int(at + 1 + k)?, card, stack)?.position;
            }
            (p[0], p[1], p[2])
        };
        stack.pop();
        let z = b - a;
        let y = z.cross(&(c - a));
        if z.norm() <= f64::MIN_POSITIVE || y.norm() <= 1e-12 * z.norm() * (c - a).norm() {
            return Err(card.error(format!(
                "coordinate system {id}: its three points do not define axes (coincident or in a line)"
            )));
        }
        let (z, y) = (z.normalize(), y.normalize());
        let x = y.cross(&z);
        let system = System {
            kind,
            origin: a,
            axes: Matrix3::from_columns(&[x, y, z]),
        };
        self.systems.insert(id, system);
        Ok(system)
    }
}

fn enter(stack: &mut Vec<Pending>, what: Pending, card: &Card) -> Result<()> {
    if stack.contains(&what) {
        let chain: Vec<String> = stack
            .iter()
            .chain(std::iter::once(&what))
            .map(|p| match p {
                Pending::Grid(g) => format!("GRID {g}"),
                Pending::System(s) => format!("system {s}"),
            })
            .collect();
        return Err(card.error(format!(
            "circular coordinate system reference: {}",
            chain.join(" -> ")
        )));
    }
    stack.push(what);
    Ok(())
}
