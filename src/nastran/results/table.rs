//! The one reader for grid-point tables (eigenvectors, real and complex displacement, velocity
//! and acceleration): `ID TYPE T1 T2 T3 R1 R2 R3`, MYSTRAN's `GRID COORD-SYS T1 … R3`, and the
//! value-only second line of complex output.
//!
//! Columns may be blank (a scalar point prints T1 only; pyNastran's issue #143 shows tables with
//! gaps). When a row has fewer than six values, each value goes to the column whose heading
//! (`T1` … `R3`) is nearest to it; without a heading the values fill T1, T2, … in order.

use super::decimal::Number;
use super::needle::Needle;
use super::number::{Refusal, Row, fields, fortran_value, skip_blanks};

/// Centres of the T1 … R3 headings.
#[derive(Debug, Clone, Copy, Default)]
pub struct Columns(Option<[usize; 6]>);

impl Columns {
    /// Reads the heading line `POINT ID.   TYPE   T1   T2   T3   R1   R2   R3`.
    pub fn from_heading(body: &str) -> Option<Columns> {
        let mut centres = [0; 6];
        let mut found = 0;
        for field in fields(body) {
            if found < 6 && field.text == ["T1", "T2", "T3", "R1", "R2", "R3"][found] {
                centres[found] = field.centre();
                found += 1;
            }
        }
        (found == 6).then_some(Columns(Some(centres)))
    }

    /// Puts up to six (centre, value) pairs into their columns; blank columns are 0.
    fn place(&self, values: &[(usize, Number)]) -> Option<[Number; 6]> {
        let mut out = [Number::ZERO; 6];
        if values.len() == 6 || (self.0.is_none() && values.len() <= 6) {
            for (slot, (_, v)) in out.iter_mut().zip(values) {
                *slot = *v;
            }
            return Some(out);
        }
        let centres = self.0?;
        if values.len() > 6 {
            return None;
        }
        let mut used = [false; 6];
        for &(centre, v) in values {
            let column = (0..6).min_by_key(|&c| centres[c].abs_diff(centre))?;
            if used[column] {
                return None;
            }
            used[column] = true;
            out[column] = v;
        }
        Some(out)
    }
}

/// The second column of a grid row.
#[derive(Debug, Clone, PartialEq)]
pub enum PointKind {
    /// `G`, `S`, `E`, … (MSC, NX, Simcenter, NASTRAN-95).
    Type(char),
    /// MYSTRAN's output coordinate system.
    CoordinateSystem(u32),
}

#[derive(Debug, Clone, PartialEq)]
pub struct GridRow {
    /// Grid number, or the frequency in SORT2 tables.
    pub id: f64,
    pub kind: PointKind,
    pub values: [Number; 6],
    /// How many values the row printed (blank columns are not counted).
    pub printed: usize,
}

impl GridRow {
    /// The id as a grid number, when it is one.
    pub fn grid(&self) -> Option<u32> {
        (self.id >= 0.0 && self.id <= f64::from(u32::MAX) && self.id.fract() == 0.0)
            .then_some(self.id as u32)
    }

    pub fn point_type(&self) -> Option<char> {
        match self.kind {
            PointKind::Type(t) => Some(t),
            PointKind::CoordinateSystem(_) => None,
        }
    }

    pub fn coordinate_system(&self) -> Option<u32> {
        match self.kind {
            PointKind::Type(_) => None,
            PointKind::CoordinateSystem(c) => Some(c),
        }
    }

    /// The points the row holds: MSC prints consecutive scalar points up to six to a row
    /// (`1001 S v1001 v1002 …`), every other row is one point. Yields (grid, column of its
    /// values: None for all six, Some(i) for a scalar point's single value).
    pub fn points(&self) -> impl Iterator<Item = (u32, Option<usize>)> {
        let grid = self.grid().unwrap_or(0);
        let scalars = self.point_type() == Some('S') && self.printed > 1;
        let count = if scalars { self.printed.min(6) } else { 1 };
        (0..count).map(move |i| {
            if scalars {
                (grid.saturating_add(i as u32), Some(i))
            } else {
                (grid, None)
            }
        })
    }
}

/// The six values of one point of a row: all of them, or a scalar point's one value as T1.
pub fn values_of_point(values: &[Number; 6], column: Option<usize>) -> [Number; 6] {
    match column {
        None => *values,
        Some(i) => {
            let mut one = [Number::ZERO; 6];
            one[0] = values[i.min(5)];
            one
        }
    }
}

/// Why a line is not a grid row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NotARow {
    /// It does not start as one (`ID TYPE`): a heading, a footer, text.
    Other,
    /// It starts as a row, but the grammar stopped there: a malformed row.
    Malformed(Refusal),
}

/// The grammar of a grid row: `ID TYPE values…` or `ID CSYS values…`, up to six values placed
/// under their column headings. `row` is reused between rows.
pub fn grid_row(body: &str, columns: &Columns, row: &mut Row) -> Result<GridRow, NotARow> {
    let line = body.as_bytes();
    // `ID TYPE`: two fields, each a run of non-blanks after blanks.
    let field = |from: usize| {
        let start = skip_blanks(line, from);
        let end = line[start..]
            .iter()
            .position(u8::is_ascii_whitespace)
            .map_or(line.len(), |n| start + n);
        (start < end).then_some((start, end))
    };
    let (id_start, id_end) = field(0).ok_or(NotARow::Other)?;
    let (second_start, from) = field(id_end).ok_or(NotARow::Other)?;
    let (id, second) = (&line[id_start..id_end], &line[second_start..from]);
    let id = match fortran_value(id) {
        Ok((b"", id)) => id.value(),
        _ => return Err(NotARow::Other),
    };
    let kind = match second {
        [letter] if letter.is_ascii_uppercase() => PointKind::Type(char::from(*letter)),
        digits => std::str::from_utf8(digits)
            .ok()
            .and_then(|d| d.parse().ok())
            .map(PointKind::CoordinateSystem)
            .ok_or(NotARow::Other)?,
    };
    let values = values_of(line, from, columns, row)?;
    Ok(GridRow {
        id,
        kind,
        values,
        printed: row.len(),
    })
}

/// A line of values only (the imaginary or phase line of complex output).
pub fn values_row(body: &str, columns: &Columns, row: &mut Row) -> Option<[Number; 6]> {
    values_of(body.as_bytes(), 0, columns, row).ok()
}

/// One to six values from byte `from`, under their column headings.
fn values_of(
    line: &[u8],
    from: usize,
    columns: &Columns,
    row: &mut Row,
) -> Result<[Number; 6], NotARow> {
    let malformed = |offset, expected| NotARow::Malformed(Refusal { offset, expected });
    row.read(line, from).map_err(NotARow::Malformed)?;
    match row.len() {
        0 => Err(malformed(line.len(), "a value (T1)")),
        7.. => Err(malformed(
            row.items()[6].0,
            "no more than six values (T1 … R3)",
        )),
        _ => columns
            .place(row.items())
            .ok_or_else(|| malformed(from, "one value under each of the T1 … R3 headings")),
    }
}

/// The quantity a vector-table heading names, and whether the table is complex:
/// `C O M P L E X   D I S P L A C E M E N T   V E C T O R`, `V E L O C I T Y   V E C T O R`,
/// `C O M P L E X   E I G E N V E C T O R   NO. 1`, MYSTRAN's `D I S P L A C E M E N T S`, …
pub fn vector_heading(body: &str) -> Option<(&'static str, bool)> {
    static QUANTITIES: [(Needle, &str); 4] = [
        (
            Needle::new("D I S P L A C E M E N T   V E C T O R"),
            "DISPLACEMENT",
        ),
        (Needle::new("V E L O C I T Y   V E C T O R"), "VELOCITY"),
        (
            Needle::new("A C C E L E R A T I O N   V E C T O R"),
            "ACCELERATION",
        ),
        (
            Needle::new("C O M P L E X   E I G E N V E C T O R"),
            "EIGENVECTOR",
        ),
    ];
    static COMPLEX: Needle = Needle::new("C O M P L E X");
    // MYSTRAN's static displacements: the spaced word alone.
    if body.trim() == "D I S P L A C E M E N T S" {
        return Some(("DISPLACEMENT", false));
    }
    let (_, quantity) = QUANTITIES.iter().find(|(heading, _)| heading.is_in(body))?;
    Some((quantity, COMPLEX.is_in(body)))
}

#[cfg(test)]
mod tests {
    use super::*;

    const MSC_HEADING: &str = "     POINT ID.   TYPE          T1             T2             T3             R1             R2             R3";

    #[test]
    fn full_row_and_blank_columns() {
        let columns = Columns::from_heading(MSC_HEADING).unwrap_or_default();
        let mut scratch = Row::default();
        let row = grid_row(
            "            2      G      1.500483E-18  -3.315288E-03   1.857573E-02   5.360878E-18  -3.055872E-02  -5.453943E-03",
            &columns,
            &mut scratch,
        );
        assert_eq!(row.as_ref().ok().and_then(GridRow::grid), Some(2));
        assert_eq!(row.ok().map(|r| r.values[4].value()), Some(-3.055872E-02));
        // T2 and R1 blank (issue #143 style).
        let gappy = "            7      G      1.0E+00                       3.0E+00                       5.0E+00        6.0E+00";
        let row = grid_row(gappy, &columns, &mut scratch);
        assert_eq!(
            row.ok().map(|r| r.values.map(|n| n.value())),
            Some([1.0, 0.0, 3.0, 0.0, 5.0, 6.0])
        );
        // A scalar point prints T1 only.
        let scalar = "         1001      S      8.589310E-04";
        assert_eq!(
            grid_row(scalar, &columns, &mut scratch)
                .ok()
                .map(|r| r.values[0].value()),
            Some(8.589310E-04)
        );
    }

    #[test]
    fn mystran_row_and_non_rows() {
        let mut scratch = Row::default();
        let row = grid_row(
            "            11        0 -8.231205E-01  9.964090E-01  0.0           0.0           0.0           1.705596E-03",
            &Columns::default(),
            &mut scratch,
        );
        assert_eq!(
            row.as_ref().ok().and_then(GridRow::coordinate_system),
            Some(0)
        );
        assert_eq!(row.ok().map(|r| r.values[1].value()), Some(9.964090E-01));
        assert!(
            grid_row(
                "               MAX* :    7.423923E-01  0.0",
                &Columns::default(),
                &mut scratch
            )
            .is_err()
        );
        assert!(grid_row("   POINT ID.   TYPE  T1", &Columns::default(), &mut scratch).is_err());
    }
}
