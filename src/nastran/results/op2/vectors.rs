//! Grid-point result blocks of the OUG/OVG/OAG tables that are not random: real eigenvectors,
//! static displacements, velocities and accelerations, transient histories, and complex vectors
//! (frequency response and complex modes).
//!
//! Rows are `(node·10 + device, grid type, T1..R3)`, and complex rows add six imaginary (or
//! phase) words; SORT2 rows start with the frequency (or time) instead, the node being in
//! table 3. Real or
//! complex is told by the words per row, not the format code (NX SOL 108 says format 1 for
//! complex rows).

use super::table3::{Table3, node, point_type};
use super::words::{Row, Word, Words, per_layout};
use crate::nastran::results::complex::Form;
use crate::nastran::results::transient::{self, Cursor};
use crate::nastran::results::{
    ComplexHeading, ComplexPoint, ComplexVectors, Eigenvector, FeResults, Number, PointTable,
    TransientTable,
};

pub const REAL_ROW: usize = 8;
pub const COMPLEX_ROW: usize = 14;

/// Why a block was left out, for the warnings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Skipped {
    /// Real rows of a transient (or other) analysis the result model has no place for.
    RealOfAnalysis(i64),
    /// Rows whose width is neither real (8) nor complex (14).
    Width(usize),
    /// Transient rows at a time other than the one their table holds at that place.
    OffTime,
}

/// Reads one block into `out`; `sort2` from the table name.
pub fn block(t3: &Table3, data: Words, sort2: bool, out: &mut FeResults) -> Option<Skipped> {
    let quantity = t3.quantity()?;
    match t3.num_wide {
        COMPLEX_ROW => {
            complex(t3, quantity, data, sort2, &mut out.complex_vectors);
            None
        }
        REAL_ROW if t3.table_code == 7 => {
            let points = real_points(data, out.eigenvectors.last().map(|v| &v.points));
            out.eigenvectors.push(Eigenvector {
                mode: u32::try_from(t3.word5).unwrap_or(0),
                frequency_hz: None,
                eigenvalue: Some(t3.word6_real),
                subcase: t3.subcase_id(),
                part: None,
                points,
            });
            None
        }
        REAL_ROW if t3.analysis == 1 && !sort2 => {
            let i = out.real_vectors_index(quantity, t3.subcase_id());
            out.real_vectors[i]
                .points
                .extend_from(&real_points(data, None));
            None
        }
        REAL_ROW if t3.analysis == 6 => {
            let sort2 = sort2 || t3.sort2;
            per_layout!(data.layout, W => transient_rows::<W>(t3, quantity, data, sort2, &mut out.transient))
        }
        REAL_ROW => Some(Skipped::RealOfAnalysis(t3.analysis)),
        n => Some(Skipped::Width(n)),
    }
}

/// The points of a block of real rows; the grid and point-type columns are `previous`'s when
/// the block lists the same points (the modes of one table do), so they are held once.
fn real_points(data: Words, previous: Option<&PointTable>) -> PointTable {
    per_layout!(data.layout, W => real_points_as::<W>(data, previous))
}

/// The rows as columns, the values in the file's precision.
fn real_points_as<W: Word>(data: Words, previous: Option<&PointTable>) -> PointTable {
    let rows = data.rows_as::<W>(REAL_ROW);
    let point = |r: &Row<'_, W>| Some((node(r.int(0))?, point_type(r.int(1))));
    // Each point's six values written once, straight from its words.
    let mut values: Vec<[W::Real; 6]> = Vec::with_capacity(rows.len());
    values.extend(
        rows.clone()
            .filter(|r| point(r).is_some())
            .map(|r| r.real_words(2)),
    );
    let values = values.into_flattened();
    let points = rows.filter_map(|r| point(&r));
    match previous.filter(|p| p.lists(points.clone())) {
        Some(same) => same.with_values(values),
        None => {
            let (grids, point_types) = points.unzip();
            PointTable::from_columns(grids, point_types, values)
        }
    }
}

/// One block of a transient table: SORT1 holds one time (table 3's word 5) and a row per point,
/// SORT2 one point (word 5's node) and a row per time. The values stay as the file holds them
/// (an f32 widens to f64 exactly).
fn transient_rows<W: Word>(
    t3: &Table3,
    quantity: &'static str,
    data: Words,
    sort2: bool,
    tables: &mut Vec<TransientTable>,
) -> Option<Skipped> {
    let sort2_grid = if sort2 { Some(node(t3.word5)?) } else { None };
    let mut cursor: Option<Cursor> = None;
    let mut off_time = false;
    for r in data.rows_as::<W>(REAL_ROW) {
        let Some((grid, time)) = row_point(&r, t3, sort2_grid) else {
            continue;
        };
        let Some(point_type) = point_type(r.int(1)) else {
            continue;
        };
        let at = match cursor {
            Some(c) => c.next_point(tables, grid),
            None => transient::open(tables, quantity, t3.subcase_id(), grid),
        };
        let values: [f64; 6] = r.reals(2);
        // A scalar or extra point has one value, in the first column.
        let n = if matches!(point_type, 'S' | 'E') {
            1
        } else {
            6
        };
        off_time |= at.push(tables, time, point_type, &values[..n]).is_err();
        cursor = Some(at);
    }
    off_time.then_some(Skipped::OffTime)
}

fn complex(
    t3: &Table3,
    quantity: &'static str,
    data: Words,
    sort2: bool,
    out: &mut ComplexVectors,
) {
    let form = if t3.format_code == 3 {
        Form::MagnitudePhase
    } else {
        Form::RealImaginary
    };
    let sort2_grid = if sort2 { node(t3.word5) } else { None };
    if sort2 && sort2_grid.is_none() {
        return;
    }
    per_layout!(data.layout, W => complex_rows::<W>(t3, quantity, form, sort2_grid, data, out));
}

/// The rows of one complex block; `sort2_grid` the node of a SORT2 block.
fn complex_rows<W: Word>(
    t3: &Table3,
    quantity: &'static str,
    form: Form,
    sort2_grid: Option<u32>,
    data: Words,
    out: &mut ComplexVectors,
) {
    let complex_mode = t3.analysis == 9;
    let heading = ComplexHeading {
        quantity,
        form,
        subcase: t3.subcase_id(),
        mode: complex_mode.then(|| u32::try_from(t3.word5).unwrap_or(0)),
        eigenvalue: complex_mode.then_some([t3.word6_real, t3.word7_real]),
    };
    for r in data.rows_as::<W>(COMPLEX_ROW) {
        let Some((grid, frequency)) = row_point(&r, t3, sort2_grid) else {
            continue;
        };
        let (re, im) = form.re_im(
            r.reals(2).map(Number::Double),
            r.reals(8).map(Number::Double),
        );
        let point = ComplexPoint {
            grid,
            point_type: point_type(r.int(1)),
            frequency_hz: (!complex_mode).then_some(Number::Double(frequency)),
            re,
            im,
        };
        out.push(&heading, point);
    }
}

/// Mode shapes take the frequency of their LAMA row, else √λ/2π of the table-3 eigenvalue.
pub fn set_frequencies(out: &mut FeResults) {
    for v in &mut out.eigenvectors {
        v.frequency_hz = out
            .eigenvalues
            .iter()
            .find(|e| e.mode == v.mode)
            .map(|e| e.frequency_hz)
            .or_else(|| {
                v.eigenvalue
                    .filter(|&l| l >= 0.0)
                    .map(|l| l.sqrt() / std::f64::consts::TAU)
            });
    }
}

/// A row's grid and its time or frequency: SORT2 rows start with the time or frequency of the
/// block's one grid, SORT1 rows with the grid of the block's one time or frequency (table 3).
fn row_point<W: Word>(r: &Row<'_, W>, t3: &Table3, sort2_grid: Option<u32>) -> Option<(u32, f64)> {
    match sort2_grid {
        Some(g) => Some((g, r.real(0))),
        None => Some((node(r.int(0))?, t3.word5_real)),
    }
}
