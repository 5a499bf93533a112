//! CONM2: the body's mass and inertia.

use super::{Card, Field, reals};
use crate::error::Result;

/// CONM2 EID G CID M X1 X2 X3 / I11 I21 I22 I31 I32 I33 (QRG). CID blank is 0; X and I blank
/// are 0. CID ≥ 0: X is the offset from G and I is in CID's axes at G; CID = −1: X is the CG in
/// basic. The inertia matrix is [[I11, −I21, −I31], [−I21, I22, −I32], [−I31, −I32, I33]].
#[derive(Debug, Clone, PartialEq)]
pub struct Conm2 {
    pub eid: i64,
    pub grid: i64,
    pub cid: i64,
    pub mass: f64,
    pub offset: [f64; 3],
    /// I11, I21, I22, I31, I32, I33 as the card orders them.
    pub inertia: [f64; 6],
}

impl Conm2 {
    pub fn read(card: &Card) -> Result<Self> {
        card.expect(&["CONM2"])?;
        let mut inertia = [0.0; 6];
        for (k, slot) in inertia.iter_mut().enumerate() {
            *slot = card.real_or(8 + k, 0.0)?;
        }
        Ok(Conm2 {
            eid: card.id()?,
            grid: card.int(1)?,
            cid: card.int_or(2, 0)?,
            mass: card.real(3)?,
            offset: card.vector_or_zero(4)?,
            inertia,
        })
    }

    /// The offset and inertia written out, zeros too, up to the last group that holds a
    /// non-zero: a point mass (the base drive's large mass) is the four fields it needs.
    pub fn card(&self) -> Card {
        let mut f = vec![
            Field::Int(self.eid),
            Field::Int(self.grid),
            Field::Int(self.cid),
            Field::Real(self.mass),
        ];
        let inertia = self.inertia.iter().any(|&v| v != 0.0);
        if inertia || self.offset.iter().any(|&v| v != 0.0) {
            f.extend(reals(&self.offset));
        }
        if inertia {
            f.push(Field::Blank);
            f.extend(reals(&self.inertia));
        }
        Card::new("CONM2", f)
    }
}
