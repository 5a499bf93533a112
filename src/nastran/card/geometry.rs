//! GRID and CORD2R/C/S: where the model's points and axes are.

use super::{Card, Field, reals};
use crate::error::Result;

/// GRID ID CP X1 X2 X3 CD: X blank is 0; CP and CD stay optional because a blank one takes
/// GRDSET's, which only the whole deck knows. (PS, field 8, is read with GRDSET's by the import.)
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    pub id: i64,
    pub cp: Option<i64>,
    pub x: [f64; 3],
    pub cd: Option<i64>,
}

impl Grid {
    pub fn read(card: &Card) -> Result<Self> {
        card.expect(&["GRID"])?;
        Ok(Grid {
            id: card.id()?,
            cp: card.int_or_blank(1)?,
            x: card.vector_or_zero(2)?,
            cd: card.int_or_blank(5)?,
        })
    }

    pub fn card(&self) -> Card {
        let mut f = vec![Field::Int(self.id), self.cp.into()];
        f.extend(reals(&self.x));
        f.push(self.cd.into());
        Card::new("GRID", f)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CordKind {
    Rectangular,
    Cylindrical,
    Spherical,
}

impl CordKind {
    /// The kind a CORD1x/CORD2x card's last letter names.
    pub fn of(name: &str) -> Self {
        match name.as_bytes().last() {
            Some(b'C') => CordKind::Cylindrical,
            Some(b'S') => CordKind::Spherical,
            _ => CordKind::Rectangular,
        }
    }
}

/// CORD2R/C/S CID RID A1 A2 A3 B1 B2 B3 / C1 C2 C3: the system by three points given in system
/// RID (blank: basic): A the origin, B on the z axis, C in the x-z plane; a blank coordinate is 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Cord2 {
    pub kind: CordKind,
    pub cid: i64,
    pub rid: i64,
    pub a: [f64; 3],
    pub b: [f64; 3],
    pub c: [f64; 3],
}

impl Cord2 {
    pub const NAMES: [&str; 3] = ["CORD2R", "CORD2C", "CORD2S"];

    pub fn read(card: &Card) -> Result<Self> {
        card.expect(&Self::NAMES)?;
        let cid = card.int(0)?;
        if cid <= 0 {
            return Err(card.error(format!(
                "field 2: expected a coordinate system id > 0, found {cid}"
            )));
        }
        Ok(Cord2 {
            kind: CordKind::of(&card.name),
            cid,
            rid: card.int_or(1, 0)?,
            a: card.vector_or_zero(2)?,
            b: card.vector_or_zero(5)?,
            c: card.vector_or_zero(8)?,
        })
    }

    pub fn card(&self) -> Card {
        let name = match self.kind {
            CordKind::Rectangular => "CORD2R",
            CordKind::Cylindrical => "CORD2C",
            CordKind::Spherical => "CORD2S",
        };
        let mut f = vec![Field::Int(self.cid), Field::Int(self.rid)];
        for p in [&self.a, &self.b, &self.c] {
            f.extend(reals(p));
        }
        Card::new(name, f)
    }
}
