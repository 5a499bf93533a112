//! The compact arrays the result model holds its tables in: the values of a table contiguous,
//! as `f32` while the file's values are `f32` (a 32-bit OP2) and `f64` otherwise, and the
//! points of a table as parallel columns. A row is handed out by value ([`PointValues`], an
//! `[f64; 2]` curve point), so consumers read `f64` as before; a 500 MB OP2 no longer becomes
//! a gigabyte of per-point structs. Serialised row by row through `f64::from`, so the JSON is
//! what the per-point structs gave.

use super::PointValues;
use super::decimal::{Decimals, Number, same_bits};
use std::sync::Arc;

/// Reals as the file holds them: `f32` while every value is exactly an `f32` (a 32-bit OP2),
/// printed decimals while values come as text ([`Decimals`], four bytes a value), `f64` from
/// the first value neither holds (a 64-bit OP2, computed values). Every change of store is
/// exact, so no value changes.
#[derive(Debug, Clone)]
pub enum Reals {
    F32(Vec<f32>),
    Printed(Decimals),
    F64(Vec<f64>),
}

impl Default for Reals {
    fn default() -> Self {
        Reals::F32(Vec::new())
    }
}

impl PartialEq for Reals {
    fn eq(&self, other: &Self) -> bool {
        self.len() == other.len() && self.iter().eq(other.iter())
    }
}

impl Reals {
    pub fn len(&self) -> usize {
        match self {
            Reals::F32(v) => v.len(),
            Reals::Printed(v) => v.len(),
            Reals::F64(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Value `i`; 0 past the end (callers index within `len`).
    #[inline]
    pub fn get(&self, i: usize) -> f64 {
        match self {
            Reals::F32(v) => v.get(i).copied().map_or(0.0, f64::from),
            Reals::Printed(v) => v.get(i).unwrap_or(0.0),
            Reals::F64(v) => v.get(i).copied().unwrap_or(0.0),
        }
    }

    pub fn iter(&self) -> impl ExactSizeIterator<Item = f64> + Clone + '_ {
        (0..self.len()).map(|i| self.get(i))
    }

    /// Whether the two hold the same values bit for bit in the same store (so `-0.0` and `0.0`
    /// differ, as they print); a cheap test, not equality.
    pub fn stored_alike(&self, other: &Reals) -> bool {
        match (self, other) {
            (Reals::F32(a), Reals::F32(b)) => same_bits(a, b),
            (Reals::Printed(a), Reals::Printed(b)) => a.stored_alike(b),
            (Reals::F64(a), Reals::F64(b)) => same_bits(a, b),
            _ => false,
        }
    }

    /// The values as `f64`, widening another store first.
    fn f64s(&mut self) -> &mut Vec<f64> {
        if !matches!(self, Reals::F64(_)) {
            *self = Reals::F64(self.iter().collect());
        }
        match self {
            Reals::F64(v) => v,
            _ => unreachable!("widened above"),
        }
    }

    #[inline]
    pub fn push(&mut self, x: f64) {
        self.push_number(Number::Double(x));
    }

    /// Appends a value read from a file: an empty store of reals takes printed decimals.
    // Always inlined: it is the store of every value a text reader reads.
    #[inline(always)]
    pub fn push_number(&mut self, n: Number) {
        let stored = match (&mut *self, n) {
            (Reals::Printed(v), n) => v.push(n),
            (Reals::F64(v), n) => {
                v.push(n.value());
                true
            }
            // An empty store takes printed decimals as such (below).
            (Reals::F32(v), Number::Printed(_)) if v.is_empty() => false,
            (Reals::F32(v), n) => {
                let x = n.value();
                let exact = f64::from(x as f32) == x;
                if exact {
                    v.push(x as f32);
                }
                exact
            }
        };
        if !stored {
            self.push_into_another_store(n);
        }
    }

    /// Appends values read from a file (see [`push_number`](Reals::push_number)).
    #[inline]
    pub fn extend_numbers(&mut self, numbers: &[Number]) {
        if let Reals::Printed(v) = self
            && v.extend_printed(numbers)
        {
            return;
        }
        for &n in numbers {
            self.push_number(n);
        }
    }

    /// The first value, or one the store cannot hold: the store changes (exactly).
    #[cold]
    #[inline(never)]
    fn push_into_another_store(&mut self, n: Number) {
        match (&*self, n) {
            (Reals::F32(v), Number::Printed(_)) if v.is_empty() => {
                let mut decimals = Decimals::default();
                if decimals.push(n) {
                    *self = Reals::Printed(decimals);
                    return;
                }
            }
            _ => {}
        }
        self.f64s().push(n.value());
    }

    /// Sets value `i` (within `len`).
    pub fn set(&mut self, i: usize, x: f64) {
        let done = match self {
            Reals::F32(v) if f64::from(x as f32) == x => {
                if let Some(slot) = v.get_mut(i) {
                    *slot = x as f32;
                }
                true
            }
            Reals::Printed(v) => v.set(i, x),
            _ => false,
        };
        if !done && let Some(slot) = self.f64s().get_mut(i) {
            *slot = x;
        }
    }

    pub fn extend_from(&mut self, other: &Reals) {
        let done = match (&mut *self, other) {
            (Reals::F32(a), Reals::F32(b)) => {
                a.extend_from_slice(b);
                true
            }
            (Reals::F64(a), Reals::F64(b)) => {
                a.extend_from_slice(b);
                true
            }
            (Reals::Printed(a), Reals::Printed(b)) => a.extend_from(b),
            (Reals::F32(a), Reals::Printed(b)) if a.is_empty() => {
                *self = Reals::Printed(b.clone());
                true
            }
            _ => false,
        };
        if !done {
            self.f64s().extend(other.iter());
        }
    }
}

/// `f32` or `f64`, as a decoder of a file's words yields them (see the OP2 reader's `Word`).
pub trait Real: Copy + Into<f64> {
    fn into_reals(values: Vec<Self>) -> Reals;
}

impl Real for f32 {
    fn into_reals(values: Vec<f32>) -> Reals {
        Reals::F32(values)
    }
}

impl Real for f64 {
    fn into_reals(values: Vec<f64>) -> Reals {
        Reals::F64(values)
    }
}

/// The rows of a grid-point table (a mode shape, a static displacement table): one grid
/// number, point type and (MYSTRAN) output system per point, and six values per point. The
/// grid and point-type columns may be shared with another table that lists the same points
/// (the mode shapes of one OP2 table); a table that grows takes a copy of its own.
#[derive(Debug, Clone, Default)]
pub struct PointTable {
    grids: Arc<Vec<u32>>,
    point_types: Arc<Vec<Option<char>>>,
    /// Empty while no point has one (only MYSTRAN prints it).
    coordinate_systems: Vec<Option<u32>>,
    /// T1..R3 of point `i` at `6 i .. 6 i + 6`.
    values: Reals,
}

impl PointTable {
    /// The points of an OP2 block: grids, point types and their T1..R3 (six per point), as the
    /// file's words hold them.
    pub fn from_columns<T: Real>(
        grids: Vec<u32>,
        point_types: Vec<Option<char>>,
        values: Vec<T>,
    ) -> PointTable {
        debug_assert!(grids.len() == point_types.len() && values.len() == 6 * grids.len());
        PointTable {
            grids: Arc::new(grids),
            point_types: Arc::new(point_types),
            coordinate_systems: Vec::new(),
            values: T::into_reals(values),
        }
    }

    pub fn len(&self) -> usize {
        self.grids.len()
    }

    pub fn is_empty(&self) -> bool {
        self.grids.is_empty()
    }

    pub fn get(&self, i: usize) -> Option<PointValues> {
        (i < self.len()).then(|| self.row(i))
    }

    /// Point `i`; a point past the end reads as grid 0 with zeros.
    fn row(&self, i: usize) -> PointValues {
        PointValues {
            grid: self.grids.get(i).copied().unwrap_or(0),
            point_type: self.point_types.get(i).copied().flatten(),
            coordinate_system: self.coordinate_systems.get(i).copied().flatten(),
            values: std::array::from_fn(|c| self.values.get(6 * i + c)),
        }
    }

    pub fn iter(&self) -> Rows<'_, PointTable> {
        Rows::of(self)
    }

    /// The grid numbers in row order.
    pub fn grids(&self) -> &[u32] {
        &self.grids
    }

    pub fn push(&mut self, point: PointValues) {
        let values = point.values.map(Number::Double);
        self.push_numbers(
            point.grid,
            point.point_type,
            point.coordinate_system,
            values,
        );
    }

    /// Appends a point read from a file, its values as printed (see [`Reals::push_number`]).
    pub fn push_numbers(
        &mut self,
        grid: u32,
        point_type: Option<char>,
        coordinate_system: Option<u32>,
        values: [Number; 6],
    ) {
        if coordinate_system.is_some() || !self.coordinate_systems.is_empty() {
            self.coordinate_systems.resize(self.grids.len(), None);
            self.coordinate_systems.push(coordinate_system);
        }
        Arc::make_mut(&mut self.grids).push(grid);
        Arc::make_mut(&mut self.point_types).push(point_type);
        self.values.extend_numbers(&values);
    }

    /// Replaces the six values of point `i` (within `len`).
    pub fn set_values(&mut self, i: usize, values: [f64; 6]) {
        for (c, v) in values.into_iter().enumerate() {
            self.values.set(6 * i + c, v);
        }
    }

    pub fn extend_from(&mut self, other: &PointTable) {
        if !other.coordinate_systems.is_empty() || !self.coordinate_systems.is_empty() {
            self.coordinate_systems.resize(self.grids.len(), None);
            self.coordinate_systems
                .extend_from_slice(&other.coordinate_systems);
            self.coordinate_systems
                .resize(self.grids.len() + other.len(), None);
        }
        Arc::make_mut(&mut self.grids).extend_from_slice(&other.grids);
        Arc::make_mut(&mut self.point_types).extend_from_slice(&other.point_types);
        self.values.extend_from(&other.values);
    }

    /// Whether `points` (grid, point type) are this table's, in its order.
    pub fn lists(&self, points: impl Iterator<Item = (u32, Option<char>)>) -> bool {
        let own = self
            .grids
            .iter()
            .copied()
            .zip(self.point_types.iter().copied());
        points.eq(own)
    }

    /// A table of the same points with other `values` (six per point): the grid and point-type
    /// columns are shared, so the mode shapes of one table hold their points once.
    pub fn with_values<T: Real>(&self, values: Vec<T>) -> PointTable {
        debug_assert!(values.len() == 6 * self.len());
        PointTable {
            grids: Arc::clone(&self.grids),
            point_types: Arc::clone(&self.point_types),
            coordinate_systems: self.coordinate_systems.clone(),
            values: T::into_reals(values),
        }
    }
}

impl FromIterator<PointValues> for PointTable {
    fn from_iter<I: IntoIterator<Item = PointValues>>(points: I) -> Self {
        let mut table = PointTable::default();
        for p in points {
            table.push(p);
        }
        table
    }
}

/// The (frequency, value) points of a curve. The frequencies may be shared with the other
/// components of the same grid (an OP2 SORT2 block lists them once for all six); a curve that
/// grows past them takes a copy of its own.
#[derive(Debug, Clone, Default)]
pub struct CurvePoints {
    frequencies: Arc<Reals>,
    values: Reals,
}

impl CurvePoints {
    pub fn len(&self) -> usize {
        self.values.len()
    }

    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    pub fn get(&self, i: usize) -> Option<[f64; 2]> {
        (i < self.len()).then(|| self.row(i))
    }

    fn row(&self, i: usize) -> [f64; 2] {
        [self.frequencies.get(i), self.values.get(i)]
    }

    pub fn iter(&self) -> Rows<'_, CurvePoints> {
        Rows::of(self)
    }

    pub fn to_vec(&self) -> Vec<[f64; 2]> {
        self.iter().collect()
    }

    pub fn push(&mut self, [x, y]: [f64; 2]) {
        self.push_numbers([x, y].map(Number::Double));
    }

    /// Appends a point read from a file (printed decimals are kept as such).
    pub fn push_numbers(&mut self, [x, y]: [Number; 2]) {
        Arc::make_mut(&mut self.frequencies).push_number(x);
        self.values.push_number(y);
    }

    /// Holds the frequencies of `other` instead of its own when they are the same, bit for bit.
    pub fn share_frequencies_of(&mut self, other: &CurvePoints) {
        if !Arc::ptr_eq(&self.frequencies, &other.frequencies)
            && self.frequencies.stored_alike(&other.frequencies)
        {
            self.frequencies = Arc::clone(&other.frequencies);
        }
    }

    /// Appends the points at `frequencies` (shared with other curves while this one held
    /// none) with `values` (as many).
    pub fn extend_shared<T: Real>(&mut self, frequencies: &Arc<Reals>, values: Vec<T>) {
        let values = T::into_reals(values);
        if self.is_empty() && values.len() == frequencies.len() {
            self.frequencies = Arc::clone(frequencies);
            self.values = values;
        } else {
            let n = values.len().min(frequencies.len());
            for i in 0..n {
                self.push([frequencies.get(i), values.get(i)]);
            }
        }
    }
}

impl<const N: usize> PartialEq<[[f64; 2]; N]> for CurvePoints {
    fn eq(&self, other: &[[f64; 2]; N]) -> bool {
        self.len() == N && self.iter().eq(other.iter().copied())
    }
}

impl FromIterator<[f64; 2]> for CurvePoints {
    fn from_iter<I: IntoIterator<Item = [f64; 2]>>(points: I) -> Self {
        let mut curve = CurvePoints::default();
        for p in points {
            curve.push(p);
        }
        curve
    }
}

impl From<Vec<[f64; 2]>> for CurvePoints {
    fn from(points: Vec<[f64; 2]>) -> Self {
        points.into_iter().collect()
    }
}

/// What every table read row by row has, from its `len` and `row`: rows by index ([`RowsOf`]),
/// iteration by reference, equality row by row, and JSON as the list of its rows (so the JSON is
/// what a list of per-row structs gave).
macro_rules! row_table {
    ($table:ty, $row:ty) => {
        impl $crate::nastran::results::values::RowsOf for $table {
            type Row = $row;
            fn rows(&self) -> usize {
                self.len()
            }
            fn row_at(&self, i: usize) -> $row {
                self.row(i)
            }
        }

        impl<'a> IntoIterator for &'a $table {
            type Item = $row;
            type IntoIter = $crate::nastran::results::values::Rows<'a, $table>;
            fn into_iter(self) -> Self::IntoIter {
                $crate::nastran::results::values::Rows::of(self)
            }
        }

        impl PartialEq for $table {
            fn eq(&self, other: &Self) -> bool {
                self.len() == other.len() && self.into_iter().eq(other)
            }
        }

        impl serde::Serialize for $table {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.collect_seq(self)
            }
        }
    };
}
pub(crate) use row_table;

row_table!(PointTable, PointValues);
row_table!(CurvePoints, [f64; 2]);

/// A table whose rows are read one by one by index.
pub trait RowsOf {
    type Row;
    fn rows(&self) -> usize;
    fn row_at(&self, i: usize) -> Self::Row;
}

/// The rows of a [`PointTable`] or [`CurvePoints`], by value.
pub struct Rows<'a, T> {
    of: &'a T,
    next: usize,
}

impl<'a, T: RowsOf> Rows<'a, T> {
    /// The rows of `table` from the first.
    pub fn of(table: &'a T) -> Rows<'a, T> {
        Rows { of: table, next: 0 }
    }
}

impl<T> Clone for Rows<'_, T> {
    fn clone(&self) -> Self {
        Rows {
            of: self.of,
            next: self.next,
        }
    }
}

impl<T: RowsOf> Iterator for Rows<'_, T> {
    type Item = T::Row;

    #[inline]
    fn next(&mut self) -> Option<T::Row> {
        (self.next < self.of.rows()).then(|| {
            self.next += 1;
            self.of.row_at(self.next - 1)
        })
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = self.of.rows().saturating_sub(self.next);
        (n, Some(n))
    }
}

impl<T: RowsOf> ExactSizeIterator for Rows<'_, T> {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_stay_f32_until_a_value_is_not_one_and_widen_exactly() {
        let mut r = Reals::default();
        r.push(0.5);
        r.push(f64::from(1.1f32));
        assert!(matches!(r, Reals::F32(_)));
        r.push(1.1);
        assert!(matches!(r, Reals::F64(_)));
        assert_eq!(r.iter().collect::<Vec<_>>(), [0.5, f64::from(1.1f32), 1.1]);
    }

    #[test]
    fn a_point_table_hands_rows_back_as_pushed() {
        let p = |grid, coordinate_system| PointValues {
            grid,
            point_type: Some('G'),
            coordinate_system,
            values: [1.0, 2.0, 3.0, 4.0, 5.0, 1e-300],
        };
        let table: PointTable = [p(1, Some(0)), p(2, None), p(3, Some(3))]
            .into_iter()
            .collect();
        let rows = [p(1, Some(0)), p(2, None), p(3, Some(3))];
        assert_eq!(table.iter().collect::<Vec<_>>(), rows);
        let mut joined: PointTable = [p(1, Some(0))].into_iter().collect();
        joined.extend_from(&[p(2, None), p(3, Some(3))].into_iter().collect());
        assert_eq!(joined, table);
        assert!(table.lists([(1, Some('G')), (2, Some('G')), (3, Some('G'))].into_iter()));
        assert!(!table.lists([(1, Some('G')), (2, Some('G'))].into_iter()));
        let again = table.with_values(vec![0.0f32; 18]);
        assert!(Arc::ptr_eq(&again.grids, &table.grids));
        assert_eq!(
            again.get(2).map(|p| (p.grid, p.values)),
            Some((3, [0.0; 6]))
        );
        let json = serde_json::to_string(&table).unwrap_or_default();
        assert_eq!(json, serde_json::to_string(&rows).unwrap_or_default());
    }

    #[test]
    fn curves_share_frequencies_until_one_grows() {
        let frequencies = Arc::new(Reals::F32(vec![10.0, 20.0]));
        let (mut a, mut b) = (CurvePoints::default(), CurvePoints::default());
        a.extend_shared(&frequencies, vec![1.0f32, 2.0]);
        b.extend_shared(&frequencies, vec![3.0f32, 4.0]);
        assert!(Arc::ptr_eq(&a.frequencies, &b.frequencies));
        a.push([30.0, 0.1]);
        assert_eq!(a, [[10.0, 1.0], [20.0, 2.0], [30.0, 0.1]]);
        assert_eq!(b, [[10.0, 3.0], [20.0, 4.0]]);
    }

    #[test]
    fn a_curve_takes_the_frequencies_before_it_only_when_they_are_the_same_bits() {
        let printed = |text: &str| {
            crate::nastran::results::decimal::table_decimal_prefix(text.as_bytes())
                .map_or(Number::ZERO, |(n, _)| n)
        };
        let curve = |f: [&str; 2]| {
            let mut c = CurvePoints::default();
            for x in f {
                c.push_numbers([printed(x), printed("1.0")]);
            }
            c
        };
        let first = curve(["0.0", "2.000000E+00"]);
        let mut same = curve(["0.0", "2.000000E+00"]);
        let mut signed_zero = curve(["-0.0", "2.000000E+00"]);
        assert!(matches!(*first.frequencies, Reals::Printed(_)));
        same.share_frequencies_of(&first);
        assert!(Arc::ptr_eq(&same.frequencies, &first.frequencies));
        // -0.0 == 0.0, but it prints as -0.0: not shared.
        signed_zero.share_frequencies_of(&first);
        assert!(!Arc::ptr_eq(&signed_zero.frequencies, &first.frequencies));
        assert_eq!(
            signed_zero.get(0).map(|[f, _]| f.to_bits()),
            Some((-0.0f64).to_bits())
        );
    }
}
