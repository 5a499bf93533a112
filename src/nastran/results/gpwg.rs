//! GRID POINT WEIGHT GENERATOR output: mass, centre of gravity, inertia.
//!
//! MSC/NX/Simcenter and NASTRAN-95 print the matrices MO, S, I(S), I(Q), Q between `*` marks
//! and a `MASS AXIS SYSTEM (S)` table (mass and CG per direction X, Y, Z); NASTRAN-95 names them
//! `MO - RIGID BODY MASS MATRIX …` and prints D exponents. MYSTRAN prints `Total mass =`,
//! `C.G. location :` and `M.O.I. matrix - about above c.g. location …` matrices.

use super::GridPointWeight;
use super::number::{all_numbers, integer_after, value_after};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Part {
    RigidBodyMass,
    Directions,
    InertiaCg,
    PrincipalInertia,
    PrincipalAxes,
    /// Printed but not kept (S, MYSTRAN's inertia about the reference point).
    Skipped,
}

impl Part {
    fn rows(self) -> usize {
        if self == Part::RigidBodyMass { 6 } else { 3 }
    }
}

#[derive(Debug, Default)]
pub struct Reader {
    part: Option<Part>,
    rows: Vec<Vec<f64>>,
    reference_point: Option<u32>,
    rigid_body_mass: Option<[[f64; 6]; 6]>,
    /// Rows of `MASS AXIS SYSTEM (S)`: mass, x-cg, y-cg, z-cg for X, Y, Z.
    directions: Option<[[f64; 4]; 3]>,
    inertia_cg: Option<[[f64; 3]; 3]>,
    principal_inertia: Option<[f64; 3]>,
    principal_axes: Option<[[f64; 3]; 3]>,
    total_mass: Option<f64>,
    cg: Option<[f64; 3]>,
}

impl Reader {
    /// True once the last matrix (the principal axes) is read.
    pub fn done(&self) -> bool {
        self.principal_axes.is_some()
    }

    pub fn line(&mut self, body: &str) {
        let text = body.trim();
        if text.is_empty() {
            return;
        }
        if let Some(part) = marker(text) {
            self.part = Some(part);
            self.rows.clear();
            return;
        }
        // MSC/NX `REFERENCE POINT = 1`; MYSTRAN `(reference point is grid point      1)`.
        if let Some(point) = integer_after(text, "REFERENCE POINT =")
            .or_else(|| integer_after(text, "reference point is grid point"))
        {
            self.reference_point = Some(point);
        } else if let Some(mass) = value_after(text, "Total mass =") {
            self.total_mass = Some(mass);
        } else if let Some((_, rest)) = text.split_once("C.G. location :") {
            if let Some(&[x, y, z]) = all_numbers(rest).as_deref() {
                self.cg = Some([x, y, z]);
            }
        } else if let Some(part) = self.part {
            self.row(part, text);
        }
    }

    fn row(&mut self, part: Part, text: &str) {
        let numbers = if part == Part::Directions {
            // `X   4.120878601D+04   0.0   0.0   0.0`
            match text.split_once(|c: char| c.is_ascii_whitespace()) {
                Some((axis, rest)) if ["X", "Y", "Z"].contains(&axis) => all_numbers(rest),
                _ => None,
            }
        } else {
            all_numbers(&text.replace('*', " "))
        };
        let Some(numbers) = numbers.filter(|n| !n.is_empty()) else {
            return;
        };
        self.rows.push(numbers);
        if self.rows.len() < part.rows() {
            return;
        }
        let rows = std::mem::take(&mut self.rows);
        self.part = None;
        match part {
            Part::RigidBodyMass => self.rigid_body_mass = square(&rows),
            Part::Directions => self.directions = square(&rows),
            Part::InertiaCg => self.inertia_cg = square(&rows),
            // One number a row (the diagonal), or the full matrix (MYSTRAN).
            Part::PrincipalInertia => {
                let mut diagonal = [0.0; 3];
                for (i, row) in rows.iter().enumerate() {
                    diagonal[i] = if row.len() == 3 { row[i] } else { row[0] };
                }
                self.principal_inertia = Some(diagonal);
            }
            Part::PrincipalAxes => self.principal_axes = square(&rows),
            Part::Skipped => {}
        }
    }

    pub fn finish(self) -> Option<GridPointWeight> {
        let (masses, cg) = match (self.directions, self.total_mass, self.cg) {
            // The X row holds the y and z of the CG, the Y row its x.
            (Some(d), _, _) => ([d[0][0], d[1][0], d[2][0]], [d[1][1], d[0][2], d[0][3]]),
            (None, Some(m), Some(cg)) => ([m; 3], cg),
            _ => return None,
        };
        Some(GridPointWeight {
            reference_point: self.reference_point,
            mass: masses[0],
            masses,
            cg,
            rigid_body_mass: self.rigid_body_mass,
            inertia_cg: self.inertia_cg,
            principal_inertia: self.principal_inertia,
            principal_axes: self.principal_axes,
        })
    }
}

/// The line that names the next matrix or table.
fn marker(text: &str) -> Option<Part> {
    let named = |short: &str, long: &str| text == short || text.starts_with(long);
    if named("M O", "MO -") || text.starts_with("6x6 Rigid body mass matrix") {
        Some(Part::RigidBodyMass)
    } else if text.starts_with("MASS AXIS SYSTEM (S)") {
        Some(Part::Directions)
    } else if named("I(S)", "I(S) -")
        || text.starts_with("M.O.I. matrix - about above c.g. location in basic")
    {
        Some(Part::InertiaCg)
    } else if named("I(Q)", "I(Q) -")
        || text.starts_with("M.O.I. matrix - about above c.g. location in principal")
    {
        Some(Part::PrincipalInertia)
    } else if named("Q", "Q -")
        || text.starts_with("Transformation from basic coordinates to principal")
    {
        Some(Part::PrincipalAxes)
    } else if named("S", "S -") || text.starts_with("M.O.I. matrix - about reference point") {
        Some(Part::Skipped)
    } else {
        None
    }
}

/// N rows of at least M numbers as an N×M array (extra numbers are ignored).
fn square<const N: usize, const M: usize>(rows: &[Vec<f64>]) -> Option<[[f64; M]; N]> {
    let mut out = [[0.0; M]; N];
    for (row_out, row) in out.iter_mut().zip(rows) {
        if row.len() < M {
            return None;
        }
        row_out.copy_from_slice(&row[..M]);
    }
    (rows.len() >= N).then_some(out)
}
