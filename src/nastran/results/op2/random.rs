//! Random response tables, as XY curves per grid and component.
//!
//! - NX and recent MSC: OUGPSD1/2 (table codes 601/610/611 for displacement/velocity/
//!   acceleration), OUGCRM (5xx, cumulative RMS), OUGRMS (8xx) and OUGNO (9xx, N0).
//! - Older MSC: OUGPSD2/OVGPSD2/OAGPSD2, OUGATO2, OUGRMS2, OUGNO2, OUGCRM2 with table codes
//!   1/10/11 and the statistic in the name (and the random code, word 8).
//! - MSC's PSDF table: one (frequency, PSD) curve per block, with its RMS in word 8.
//!
//! PSD, autocorrelation and cumulative RMS blocks hold one frequency (SORT1, rows per node) or
//! one node (SORT2, rows per frequency); RMS and N0 blocks hold one row per node in both sorts.
//! The RMS and N0 values land on the PSD curves of the same subcase, grid and component.

use super::table3::{Table3, node, point_type};
use super::vectors::REAL_ROW;
use super::words::{Word, Words, per_layout};
use crate::nastran::results::values::Real;
use crate::nastran::results::{Curve, CurvePoints};
use std::collections::HashMap;
use std::sync::Arc;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Statistic {
    Psd,
    Autocorrelation,
    CumulativeRms,
    Rms,
    ZeroCrossings,
}

impl Statistic {
    /// The statistic of a block of a displacement-family table, when it is random.
    pub fn of(table: &str, t3: &Table3) -> Option<Statistic> {
        let tag = table.get(3..).unwrap_or("");
        let by_name = [
            ("PSD", Statistic::Psd),
            ("ATO", Statistic::Autocorrelation),
            ("CRM", Statistic::CumulativeRms),
            ("RMS", Statistic::Rms),
            ("NO", Statistic::ZeroCrossings),
        ]
        .into_iter()
        .find(|(t, _)| tag.starts_with(t))
        .map(|(_, s)| s);
        by_name.or(match t3.table_code / 100 {
            5 => Some(Statistic::CumulativeRms),
            6 => Some(Statistic::Psd),
            8 => Some(Statistic::Rms),
            9 => Some(Statistic::ZeroCrossings),
            _ => None,
        })
    }

    /// The curve kind of a statistic printed against frequency (or time lag).
    fn curve_kind(self) -> Option<&'static str> {
        match self {
            Statistic::Psd => Some("PSDF"),
            Statistic::Autocorrelation => Some("AUTO"),
            Statistic::CumulativeRms => Some("CRMS"),
            Statistic::Rms | Statistic::ZeroCrossings => None,
        }
    }
}

/// Which curves one grid's components go to.
type Key = (&'static str, Statistic, i64, u32);

/// A per-node RMS or N0 row, applied to the PSD curves once every table is read.
struct Summary {
    statistic: Statistic,
    quantity: &'static str,
    subcase: i64,
    grid: u32,
    scalar: bool,
    values: [f64; 6],
}

/// The random curves of a file, in the order their grids first appear.
#[derive(Default)]
pub struct RandomCurves {
    /// The first of a grid's curves and their number (six for a grid, one for a scalar point).
    first: HashMap<Key, (usize, usize)>,
    /// The previous SORT1 block's first curves by row, to skip the lookup when the next
    /// frequency lists the same grids in the same order.
    order: Vec<(u32, (usize, usize))>,
    order_of: Option<(&'static str, Statistic, i64)>,
    summaries: Vec<Summary>,
}

impl RandomCurves {
    /// Reads one block of a random table.
    pub fn block(
        &mut self,
        statistic: Statistic,
        t3: &Table3,
        data: Words,
        sort2: bool,
        curves: &mut Vec<Curve>,
    ) {
        let Some(quantity) = t3.quantity().filter(|q| *q != "EIGENVECTOR") else {
            return;
        };
        if statistic.curve_kind().is_none() {
            for r in data.rows(REAL_ROW) {
                if let Some(grid) = node(r.int(0)) {
                    self.summaries.push(Summary {
                        statistic,
                        quantity,
                        subcase: t3.subcase,
                        grid,
                        scalar: point_type(r.int(1)) == Some('S'),
                        values: r.reals(2),
                    });
                }
            }
        } else if sort2 {
            let Some(grid) = node(t3.word5) else { return };
            let key = (quantity, statistic, t3.subcase, grid);
            per_layout!(data.layout, W => self.sort2_block::<W>(key, data, curves));
        } else {
            let same = Some((quantity, statistic, t3.subcase));
            if self.order_of != same {
                self.order.clear();
                self.order_of = same;
            }
            per_layout!(data.layout, W => self.sort1_block::<W>(t3.word5_real, data, curves));
        }
    }

    /// One grid's block of a SORT2 table: rows of (frequency, grid type, six values).
    fn sort2_block<W: Word>(&mut self, key: Key, data: Words, curves: &mut Vec<Curve>) {
        let rows = data.rows_as::<W>(REAL_ROW);
        let scalar = rows.clone().next().map(|r| r.int(1)) == Some(2);
        let (first, n) = self.curves_of(key, scalar, curves);
        // The frequencies once for the grid's curves; one pass per component, each curve
        // growing by exactly the block's rows at once.
        let frequencies: Vec<W::Real> = rows.clone().map(|r| r.real_word(0)).collect();
        let frequencies = Arc::new(Real::into_reals(frequencies));
        for (c, curve) in curves[first..first + n].iter_mut().enumerate() {
            let values = rows.clone().map(|r| r.real_word(2 + c)).collect();
            curve.points.extend_shared(&frequencies, values);
        }
    }

    /// One frequency's block of a SORT1 table: rows of (node, grid type, six values), keyed by
    /// the table of the previous block (`order_of`).
    fn sort1_block<W: Word>(&mut self, frequency: f64, data: Words, curves: &mut Vec<Curve>) {
        let Some((quantity, statistic, subcase)) = self.order_of else {
            return;
        };
        for (i, r) in data.rows_as::<W>(REAL_ROW).enumerate() {
            let Some(grid) = node(r.int(0)) else { continue };
            let (first, n) = match self.order.get(i) {
                Some(&(g, curves_at)) if g == grid => curves_at,
                _ => {
                    let scalar = point_type(r.int(1)) == Some('S');
                    let curves_at =
                        self.curves_of((quantity, statistic, subcase, grid), scalar, curves);
                    if i < self.order.len() {
                        self.order[i] = (grid, curves_at);
                    } else if i == self.order.len() {
                        self.order.push((grid, curves_at));
                    }
                    curves_at
                }
            };
            let values: [f64; 6] = r.reals(2);
            for (curve, v) in curves[first..first + n].iter_mut().zip(values) {
                curve.points.push([frequency, v]);
            }
        }
    }

    /// The index of a grid's first curve and the number of its curves, adding them when the
    /// grid is new.
    fn curves_of(&mut self, key: Key, scalar: bool, curves: &mut Vec<Curve>) -> (usize, usize) {
        *self.first.entry(key).or_insert_with(|| {
            let (quantity, statistic, _, grid) = key;
            let first = curves.len();
            let n = if scalar { 1 } else { 6 };
            for component in 1..=n as u32 {
                curves.push(Curve {
                    kind: statistic.curve_kind().unwrap_or("PSDF").to_string(),
                    quantity: quantity.to_string(),
                    grid,
                    component,
                    rms: None,
                    zero_crossings_hz: None,
                    points: CurvePoints::default(),
                });
            }
            (first, n)
        })
    }

    /// Puts the RMS and N0 rows on their PSD curves (a grid with no PSD gets curves without
    /// points, to carry them).
    pub fn finish(mut self, curves: &mut Vec<Curve>) {
        for s in std::mem::take(&mut self.summaries) {
            let key = (s.quantity, Statistic::Psd, s.subcase, s.grid);
            let (first, n) = self.curves_of(key, s.scalar, curves);
            for (c, curve) in curves[first..first + n].iter_mut().enumerate() {
                match s.statistic {
                    Statistic::Rms => curve.rms = Some(s.values[c]),
                    _ => curve.zero_crossings_hz = Some(s.values[c]),
                }
            }
        }
    }
}

/// One block of MSC's PSDF table: word 5 the node, word 6 the component, word 8 the RMS, then
/// (frequency, PSD) pairs.
pub fn psdf_block(t3: &Table3, data: Words, curves: &mut Vec<Curve>) {
    let (Some(quantity), Some(grid), Ok(component)) = (
        t3.quantity().filter(|q| *q != "EIGENVECTOR"),
        node(t3.word5),
        u32::try_from(t3.word6),
    ) else {
        return;
    };
    curves.push(Curve {
        kind: "PSDF".into(),
        quantity: quantity.into(),
        grid,
        component,
        rms: Some(t3.word8_real),
        zero_crossings_hz: None,
        points: data.rows(2).map(|r| [r.real(0), r.real(1)]).collect(),
    });
}
