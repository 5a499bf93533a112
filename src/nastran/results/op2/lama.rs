//! LAMA: the real eigenvalue summary, rows of `(mode, extraction order, eigenvalue, radians,
//! cycles, generalised mass, generalised stiffness)`.

use super::words::Words;
use crate::nastran::results::Eigenvalue;

const ROW: usize = 7;

pub fn rows(data: Words, out: &mut Vec<Eigenvalue>) {
    for r in data.rows(ROW) {
        out.push(Eigenvalue {
            mode: u32::try_from(r.int(0)).unwrap_or(0),
            extraction_order: u32::try_from(r.int(1)).unwrap_or(0),
            eigenvalue: r.real(2),
            radians: r.real(3),
            frequency_hz: r.real(4),
            generalized_mass: r.real(5),
            generalized_stiffness: r.real(6),
            superelement: None,
        });
    }
}
