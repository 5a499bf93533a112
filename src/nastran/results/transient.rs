//! Transient output sorted by point (SORT2): a `POINT-ID = n` line, a real displacement,
//! velocity or acceleration heading, then one row per output time — `TIME TYPE T1 … R3`. MSC's
//! SOL 112 and NASTRAN-95's rigid format 12 print it so (NASTRAN-95 spaces VELOCITY and
//! ACCELERATION headings with four blanks before VECTOR). A table holds one quantity of one
//! subcase: the times once, and per point a contiguous array of each component's values. The
//! OP2 reader fills the same tables from its transient blocks (SORT1 or SORT2).

use super::number::number;
use serde::Serialize;

/// One quantity's histories.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransientTable {
    /// `DISPLACEMENT`, `VELOCITY` or `ACCELERATION`.
    pub quantity: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub subcase: Option<u32>,
    /// The output times, s (as printed), shared by every point of the table.
    pub times: Vec<f64>,
    pub points: Vec<TransientPoint>,
}

/// One point's histories: `values[c][k]` is component c (T1..R3; a scalar point has one) at
/// `times[k]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransientPoint {
    pub grid: u32,
    /// `G` grid, `S` scalar, `E` extra point.
    pub point_type: char,
    pub values: Vec<Vec<f64>>,
}

impl TransientTable {
    pub fn point(&self, grid: u32) -> Option<&TransientPoint> {
        self.points.iter().find(|p| p.grid == grid)
    }
}

/// The quantity of a SORT2 heading (spaces ignored, so both solvers' spacings read), if it is a
/// real displacement, velocity or acceleration heading.
pub fn heading(body: &str) -> Option<&'static str> {
    if !body.contains("V E C T O R") || body.contains("C O M P L E X") {
        return None;
    }
    let squeezed: String = body.chars().filter(|c| *c != ' ').collect();
    [
        ("DISPLACEMENTVECTOR", "DISPLACEMENT"),
        ("VELOCITYVECTOR", "VELOCITY"),
        ("ACCELERATIONVECTOR", "ACCELERATION"),
    ]
    .into_iter()
    .find(|(h, _)| squeezed.trim() == *h)
    .map(|(_, q)| q)
}

/// Where the rows under a SORT2 heading go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Cursor {
    table: usize,
    point: usize,
}

/// What a row line said that the table cannot take.
#[derive(Debug, Clone, PartialEq)]
pub enum RowError {
    /// Not a row (a heading, a blank, text): the table reader looks at it otherwise.
    NotARow,
    /// A row whose time is not the table's time at that place.
    Time { expected: f64, found: f64 },
}

/// The table and point a heading of `quantity` for `grid` in `subcase` continues or opens.
pub fn open(
    tables: &mut Vec<TransientTable>,
    quantity: &'static str,
    subcase: Option<u32>,
    grid: u32,
) -> Cursor {
    let table = match tables
        .iter()
        .position(|t| t.quantity == quantity && t.subcase == subcase)
    {
        Some(i) => i,
        None => {
            tables.push(TransientTable {
                quantity,
                subcase,
                times: Vec::new(),
                points: Vec::new(),
            });
            tables.len() - 1
        }
    };
    let point = point_of(&mut tables[table], grid);
    Cursor { table, point }
}

/// The index of `grid`'s point in `table`, adding it when the grid is new.
fn point_of(table: &mut TransientTable, grid: u32) -> usize {
    match table.points.iter().position(|p| p.grid == grid) {
        Some(i) => i,
        None => {
            table.points.push(TransientPoint {
                grid,
                point_type: 'G',
                values: Vec::new(),
            });
            table.points.len() - 1
        }
    }
}

impl Cursor {
    /// Reads one `TIME TYPE v1 … v6` row into the table (as `push`).
    pub fn row(self, tables: &mut [TransientTable], body: &str) -> Result<(), RowError> {
        let mut words = body.split_whitespace();
        let time = words.next().and_then(number).ok_or(RowError::NotARow)?;
        let point_type = match words.next() {
            Some(t) if matches!(t, "G" | "S" | "E") => t.chars().next().unwrap_or('G'),
            _ => return Err(RowError::NotARow),
        };
        let mut values = [0.0; 6];
        let mut n = 0;
        for w in words {
            if n == 6 {
                return Err(RowError::NotARow);
            }
            values[n] = number(w).ok_or(RowError::NotARow)?;
            n += 1;
        }
        let wanted = if point_type == 'G' { 6 } else { 1 };
        if n != wanted {
            return Err(RowError::NotARow);
        }
        self.push(tables, time, point_type, &values[..n])
    }

    /// The cursor of `grid` in the same table; this point and the one after it are tried
    /// first, as SORT2 output gives one point many rows and SORT1 output lists the points in
    /// the same order at every time.
    pub fn next_point(self, tables: &mut [TransientTable], grid: u32) -> Cursor {
        let table = &mut tables[self.table];
        let point = if table.points[self.point].grid == grid {
            self.point
        } else {
            match table.points.get(self.point + 1) {
                Some(p) if p.grid == grid => self.point + 1,
                _ => point_of(table, grid),
            }
        };
        Cursor { point, ..self }
    }

    /// Adds the point's values at `time` (six for a grid, one for a scalar or extra point).
    /// The first point of a table sets its times; every later point's k-th value must be at
    /// the same time.
    pub fn push(
        self,
        tables: &mut [TransientTable],
        time: f64,
        point_type: char,
        values: &[f64],
    ) -> Result<(), RowError> {
        let table = &mut tables[self.table];
        let point = &mut table.points[self.point];
        let k = point.values.first().map_or(0, Vec::len);
        match table.times.get(k) {
            Some(&expected) if expected != time => {
                return Err(RowError::Time {
                    expected,
                    found: time,
                });
            }
            Some(_) => {}
            None => table.times.push(time),
        }
        if point.values.is_empty() {
            point.point_type = point_type;
            point.values = vec![Vec::new(); values.len()];
        }
        for (c, &v) in point.values.iter_mut().zip(values) {
            c.push(v);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_of_both_spacings() {
        let n95 =
            "                                             A C C E L E R A T I O N    V E C T O R";
        assert_eq!(heading(n95), Some("ACCELERATION"));
        assert_eq!(
            heading("  D I S P L A C E M E N T   V E C T O R"),
            Some("DISPLACEMENT")
        );
        assert_eq!(
            heading("  C O M P L E X   D I S P L A C E M E N T   V E C T O R"),
            None
        );
        assert_eq!(
            heading("  R E A L   E I G E N V E C T O R   N O .   1"),
            None
        );
    }

    #[test]
    fn rows_share_the_first_points_times() {
        let mut tables = Vec::new();
        let a = open(&mut tables, "DISPLACEMENT", None, 1);
        let row = |t: &str| format!("   {t}     G      1.0  2.0  3.0  4.0  5.0  -6.000000E-01");
        a.row(&mut tables, &row("0.0")).unwrap();
        a.row(&mut tables, &row("2.500000E-04")).unwrap();
        let b = open(&mut tables, "DISPLACEMENT", None, 301);
        b.row(&mut tables, &row("0.0")).unwrap();
        assert_eq!(
            b.row(&mut tables, &row("5.000000E-04")),
            Err(RowError::Time {
                expected: 2.5e-4,
                found: 5e-4
            })
        );
        assert_eq!(
            a.row(&mut tables, "       TIME       TYPE   T1"),
            Err(RowError::NotARow)
        );
        assert_eq!(tables[0].times, [0.0, 2.5e-4]);
        assert_eq!(tables[0].points[0].values[5], [-0.6, -0.6]);
        assert_eq!(tables[0].point(301).map(|p| p.values[0].len()), Some(1));
    }
}
