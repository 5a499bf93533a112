//! The rigid body and its isolators: RBE2, CBUSH with its PBUSH, CELAS2.

use super::{Card, Field, reals};
use crate::error::Result;

/// RBE2 EID GN CM GM1 GM2 …: the dependent grids GM move with GN in components CM. NASTRAN-95
/// calls the same card CRBE2. A real at the end of the list is ALPHA, the thermal expansion
/// coefficient, which a dynamic analysis does not use.
#[derive(Debug, Clone, PartialEq)]
pub struct Rbe2 {
    pub eid: i64,
    pub independent: i64,
    pub components: i64,
    pub dependents: Vec<i64>,
}

impl Rbe2 {
    pub const NAMES: [&str; 2] = ["RBE2", "CRBE2"];

    pub fn read(card: &Card) -> Result<Self> {
        card.expect(&Self::NAMES)?;
        let mut dependents = Vec::new();
        for k in 3..card.fields.len() {
            if card.is_blank(k) {
                continue;
            }
            match card.int_or_blank(k) {
                Ok(Some(g)) => dependents.push(g),
                _ if k == card.fields.len() - 1 && card.real_or_blank(k).is_ok() => {}
                _ => {
                    return Err(card.error(format!(
                        "field {}: expected a dependent grid id (or ALPHA, last), found \"{}\"",
                        k + 2,
                        card.text(k)
                    )));
                }
            }
        }
        Ok(Rbe2 {
            eid: card.id()?,
            independent: card.int(1)?,
            components: card.int(2)?,
            dependents,
        })
    }

    /// The card under `name`: "RBE2", or "CRBE2" for NASTRAN-95.
    pub fn card(&self, name: &str) -> Card {
        let mut f = vec![
            Field::Int(self.eid),
            Field::Int(self.independent),
            Field::Int(self.components),
        ];
        f.extend(self.dependents.iter().map(|&g| Field::Int(g)));
        Card::new(name, f)
    }
}

/// How a CBUSH without CID finds its element y axis: a grid GO, a vector X in GA's
/// displacement axes, or nothing (then CID must be given).
#[derive(Debug, Clone, PartialEq)]
pub enum Orientation {
    None,
    Grid(i64),
    Vector([f64; 3]),
}

/// CBUSH EID PID GA GB GO/X1 X2 X3 CID / S OCID: PID blank is EID, GB blank is ground, S blank is
/// 0.5 (the spring midway from GA to GB), OCID blank is −1 (no offset).
#[derive(Debug, Clone, PartialEq)]
pub struct Cbush {
    pub eid: i64,
    pub pid: i64,
    pub ga: i64,
    pub gb: Option<i64>,
    pub orientation: Orientation,
    /// The element axes' system; blank (or −1) takes them from GA→GB and the orientation.
    pub cid: Option<i64>,
    pub s: f64,
    pub ocid: i64,
}

impl Cbush {
    pub const S: f64 = 0.5;
    pub const OCID: i64 = -1;

    pub fn read(card: &Card) -> Result<Self> {
        card.expect(&["CBUSH"])?;
        let eid = card.id()?;
        // GO is an integer in field 6 with fields 7 and 8 blank; otherwise they are X1–X3.
        let orientation = match (card.int_or_blank(4), card.is_blank(5), card.is_blank(6)) {
            (Ok(None), true, true) => Orientation::None,
            (Ok(Some(go)), true, true) => Orientation::Grid(go),
            _ => Orientation::Vector(card.vector_or_zero(4)?),
        };
        Ok(Cbush {
            eid,
            pid: card.int_or(1, eid)?,
            ga: card.int(2)?,
            gb: card.int_or_blank(3)?,
            orientation,
            cid: card.int_or_blank(7)?.filter(|&c| c >= 0),
            s: card.real_or(8, Self::S)?,
            ocid: card.int_or(9, Self::OCID)?,
        })
    }

    /// The card, with S and OCID left blank when they are their defaults.
    pub fn card(&self) -> Card {
        let mut f = vec![
            Field::Int(self.eid),
            Field::Int(self.pid),
            Field::Int(self.ga),
            self.gb.into(),
        ];
        match &self.orientation {
            Orientation::None => f.extend([Field::Blank, Field::Blank, Field::Blank]),
            Orientation::Grid(go) => f.extend([Field::Int(*go), Field::Blank, Field::Blank]),
            Orientation::Vector(x) => f.extend(reals(x)),
        }
        f.push(self.cid.into());
        f.push(if self.s == Self::S {
            Field::Blank
        } else {
            Field::Real(self.s)
        });
        f.push(if self.ocid == Self::OCID {
            Field::Blank
        } else {
            Field::Int(self.ocid)
        });
        Card::new("CBUSH", f)
    }
}

/// PBUSH PID K K1…K6 / B B1…B6 / GE GE1…GE6: each keyword opens a logical line; a line left out
/// is zero. GE1 alone applies to all six components. RCV (stress recovery) does not change the
/// dynamics and is passed over; any other keyword is refused.
#[derive(Debug, Clone, PartialEq)]
pub struct Pbush {
    pub pid: i64,
    pub k: Option<[f64; 6]>,
    pub b: Option<[f64; 6]>,
    pub ge: Option<[f64; 6]>,
}

impl Pbush {
    pub fn read(card: &Card) -> Result<Self> {
        card.expect(&["PBUSH"])?;
        let mut p = Pbush {
            pid: card.id()?,
            k: None,
            b: None,
            ge: None,
        };
        let mut at = 1;
        while at < card.fields.len() {
            let key = card.text(at).into_owned();
            let line = at;
            at += 8;
            if key.is_empty() {
                continue;
            }
            let mut v = [0.0; 6];
            for (k, slot) in v.iter_mut().enumerate() {
                *slot = card.real_or(line + 1 + k, 0.0)?;
            }
            match key.as_str() {
                "K" => p.k = Some(v),
                "B" => p.b = Some(v),
                "GE" if v[1..].iter().all(|&g| g == 0.0) => p.ge = Some([v[0]; 6]),
                "GE" => p.ge = Some(v),
                "RCV" => {}
                other => {
                    return Err(card.error(format!(
                        "keyword {other}: only K, B, GE (and RCV) of PBUSH are represented"
                    )));
                }
            }
        }
        Ok(p)
    }

    /// One logical line per keyword given; GE is written with all six values, so no reader has
    /// to know that GE1 alone applies to every axis.
    pub fn card(&self) -> Card {
        let mut f = vec![Field::Int(self.pid)];
        for (key, values) in [("K", &self.k), ("B", &self.b), ("GE", &self.ge)] {
            if let Some(v) = values {
                if f.len() > 1 {
                    f.push(Field::Blank);
                }
                f.push(key.into());
                f.extend(reals(v));
            }
        }
        Card::new("PBUSH", f)
    }
}

/// CELAS2 EID K G1 C1 G2 C2 GE S: a scalar spring on component C1 of G1 and C2 of G2 (blank:
/// ground); GE blank is 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Celas2 {
    pub eid: i64,
    pub k: f64,
    pub g1: Option<i64>,
    pub c1: Option<i64>,
    pub g2: Option<i64>,
    pub c2: Option<i64>,
    pub ge: f64,
}

impl Celas2 {
    pub fn read(card: &Card) -> Result<Self> {
        card.expect(&["CELAS2"])?;
        Ok(Celas2 {
            eid: card.id()?,
            k: card.real(1)?,
            g1: card.int_or_blank(2)?,
            c1: card.int_or_blank(3)?,
            g2: card.int_or_blank(4)?,
            c2: card.int_or_blank(5)?,
            ge: card.real_or(6, 0.0)?,
        })
    }

    pub fn card(&self) -> Card {
        let mut f = vec![
            Field::Int(self.eid),
            Field::Real(self.k),
            self.g1.into(),
            self.c1.into(),
            self.g2.into(),
            self.c2.into(),
        ];
        if self.ge != 0.0 {
            f.push(Field::Real(self.ge));
        }
        Card::new("CELAS2", f)
    }
}
