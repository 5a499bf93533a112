//! Punch files: 80-column records, a sequence number in columns 73–80.
//!
//! ```text
//! $EIGENVECTOR                                                                   4
//! $REAL-IMAGINARY OUTPUT                                                         5
//! $SUBCASE ID =           1                                                      6
//! $EIGENVALUE = (  0.0000000E+00,  2.4578596E+02) MODE =     2                   7
//!          1       G      0.000000E+00      0.000000E+00      0.000000E+00       8
//! -CONT-                  4.325581E-02     -4.325581E-02      0.000000E+00       9
//! ```
//! A real point takes two lines (T1–T3, R1–R3), a complex one four (real then imaginary parts,
//! or magnitudes then phases). XYPUNCH from NASTRAN-95 writes bare `n  x  y` rows, one block per
//! curve with `n` restarting at 1; the f06 of the same run names them (`--curves-from`).
//! `records.rs` is the grammar of each record; this file keeps what they say in results.

mod records;

use super::complex::{Form, eigenvalue_frequency};
use super::lines::Lines;
use super::number::{Refusal, Refusals, Row};
use super::xy::push_curve;
use super::{
    ComplexHeading, ComplexPoint, Curve, CurvePoints, Eigenvector, FeResults, FileKind, Number,
    PointTable, Solver,
};
use records::Header;
use std::collections::BTreeSet;
use std::io::{self, BufRead};

/// Columns 73–80 hold the sequence number.
const DATA_COLUMNS: usize = 72;

/// The start of a continuation record.
const CONTINUATION: &[u8] = b"-CONT-";

/// True when the first line with text is a punch record.
pub fn looks_like_punch(first: &str) -> bool {
    first.starts_with('$') || xy_row(data_part(first).as_bytes()).is_some()
}

fn data_part(line: &str) -> &str {
    line.get(..DATA_COLUMNS).unwrap_or(line)
}

/// `n  x  y` (NASTRAN-95) or `x  y` → (n, x, y).
fn xy_row(data: &[u8]) -> Option<(Option<f64>, Number, Number)> {
    let mut row = Row::default();
    row.read(data, 0).ok()?;
    match *row.items() {
        [(_, n), (_, x), (_, y)] if n.value().fract() == 0.0 => Some((Some(n.value()), x, y)),
        [(_, x), (_, y)] => Some((None, x, y)),
        _ => None,
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Block {
    None,
    /// `$EIGENVECTOR`, `$DISPLACEMENTS`, `$VELOCITY`, `$ACCELERATION`.
    Vectors(&'static str),
    /// A table this reader does not keep (`$SPCF`, `$ELEMENT STRAINS`, …).
    Skipped,
}

/// A point's first line, until the next point; its values are the reader's `values`.
struct Point {
    id: f64,
    point_type: char,
}

struct Reader<'a> {
    results: FeResults,
    names: Option<&'a FeResults>,
    block: Block,
    /// None: real output.
    form: Option<Form>,
    subcase: Option<u32>,
    mode: Option<u32>,
    eigenvalue: Option<[f64; 2]>,
    frequency_hz: Option<f64>,
    /// SORT2: the point whose frequencies follow.
    sort2_point: Option<u32>,
    point: Option<Point>,
    /// The values of `point`'s first line and its `-CONT-` lines (one buffer for all points).
    values: Vec<Number>,
    short_points: u64,
    /// Records the grammar refuses.
    refused: Refusals,
    /// The index of the last XY pair, to see a new curve start.
    last_xy_index: Option<f64>,
    start_new_curve: bool,
    /// Names of the bulk data entries met outside any result table (a SOL 200 punch).
    bulk_cards: BTreeSet<String>,
}

pub fn parse<R: BufRead>(
    lines: &mut Lines<R>,
    names: Option<&FeResults>,
) -> io::Result<Option<FeResults>> {
    let mut reader = Reader {
        results: FeResults::new(names.map_or(Solver::Msc, |n| n.solver), FileKind::Punch),
        names,
        block: Block::None,
        form: None,
        subcase: None,
        mode: None,
        eigenvalue: None,
        frequency_hz: None,
        sort2_point: None,
        point: None,
        values: Vec::with_capacity(12),
        short_points: 0,
        refused: Refusals::default(),
        last_xy_index: None,
        start_new_curve: true,
        bulk_cards: BTreeSet::new(),
    };
    let mut headers = 0u64;
    // Warnings name lines as an editor numbers them, blank lines before the first text too.
    let mut line_no = lines.leading_blank_lines;
    while let Some(line) = lines.next_line()? {
        line_no += 1;
        let data = data_part(line).as_bytes();
        let read = if data.starts_with(b"$") {
            headers += 1;
            reader.header(data)
        } else if data.starts_with(CONTINUATION) {
            reader.continuation(data)
        } else if !data.trim_ascii().is_empty() {
            reader.record(data)
        } else {
            Ok(())
        };
        if let Err(refusal) = read {
            reader
                .refused
                .note(line_no, refusal.offset + 1, refusal.expected);
        }
    }
    reader.flush_point();
    Ok(reader.finish(headers))
}

impl Reader<'_> {
    fn header(&mut self, data: &[u8]) -> Result<(), Refusal> {
        self.flush_point();
        self.start_new_curve = true;
        // A value the grammar refuses is not kept: the header's field is cleared.
        let mut refused = None;
        match records::header(data) {
            Header::Title => {}
            Header::Form(form) => self.form = form,
            Header::Subcase(subcase) => self.subcase = kept(subcase, &mut refused),
            Header::Eigenvalue(read) => {
                let read = kept(read, &mut refused);
                self.eigenvalue = read.map(|(eigenvalue, _)| eigenvalue);
                self.mode = read.map(|(_, mode)| mode);
            }
            Header::Frequency(frequency) => self.frequency_hz = kept(frequency, &mut refused),
            Header::Point(point) => self.sort2_point = kept(point, &mut refused),
            Header::Table(name) => {
                self.block = match name {
                    b"EIGENVECTOR" => Block::Vectors("EIGENVECTOR"),
                    b"DISPLACEMENTS" => Block::Vectors("DISPLACEMENT"),
                    b"VELOCITY" => Block::Vectors("VELOCITY"),
                    b"ACCELERATION" => Block::Vectors("ACCELERATION"),
                    _ => Block::Skipped,
                };
                self.form = None;
                self.mode = None;
                self.eigenvalue = None;
                self.frequency_hz = None;
                self.sort2_point = None;
            }
        }
        refused.map_or(Ok(()), Err)
    }

    fn record(&mut self, data: &[u8]) -> Result<(), Refusal> {
        match self.block {
            Block::Vectors(_) => {
                self.flush_point();
                self.values.clear();
                let (id, point_type) = records::point(data, &mut self.values)?;
                self.point = Some(Point { id, point_type });
            }
            _ => match bulk_card(data) {
                Some(card) => {
                    self.bulk_cards.insert(card);
                }
                None if self.block == Block::None => self.xy_pair(data),
                None => {}
            },
        }
        Ok(())
    }

    fn continuation(&mut self, data: &[u8]) -> Result<(), Refusal> {
        match self.point {
            Some(_) => records::continuation_values(data, CONTINUATION.len(), &mut self.values),
            None => Ok(()),
        }
    }

    /// Stores the point read so far, now that its last `-CONT-` line has passed.
    fn flush_point(&mut self) {
        let Some(point) = self.point.take() else {
            return;
        };
        let Block::Vectors(quantity) = self.block else {
            return;
        };
        let values = &self.values;
        let expected = if self.form.is_some() { 12 } else { 6 };
        let scalar = point.point_type == 'S';
        if values.len() > expected || (values.len() < expected && !scalar) {
            self.short_points += 1;
        }
        let grid = if point.id >= 0.0 && point.id.fract() == 0.0 && point.id <= f64::from(u32::MAX)
        {
            point.id as u32
        } else {
            0
        };
        match self.form {
            None => {
                let (point_type, values) = (Some(point.point_type), six(values));
                let points = if quantity == "EIGENVECTOR" {
                    self.eigenvector_points()
                } else {
                    let index = self.results.real_vectors_index(quantity, self.subcase);
                    self.results
                        .real_vectors
                        .get_mut(index)
                        .map(|v| &mut v.points)
                };
                if let Some(points) = points {
                    points.push_numbers(grid, point_type, None, values);
                }
            }
            Some(form) => {
                let half = values.len().div_ceil(2);
                let (first, second) = values.split_at(half);
                let (re, im) = form.re_im(six(first), six(second));
                // SORT2 records start with the frequency, SORT1 with the point.
                let (grid, frequency_hz) = match self.sort2_point {
                    Some(p) => (p, Some(point.id)),
                    None => (grid, self.frequency_hz),
                };
                let eigenvalue = self.eigenvalue;
                let heading = ComplexHeading {
                    quantity,
                    form,
                    subcase: self.subcase,
                    mode: self.mode,
                    eigenvalue,
                };
                let frequency_hz = frequency_hz.or_else(|| eigenvalue_frequency(eigenvalue));
                let point = ComplexPoint {
                    grid,
                    point_type: Some(point.point_type),
                    frequency_hz: frequency_hz.map(Number::Double),
                    re,
                    im,
                };
                self.results.complex_vectors.push(&heading, point);
            }
        }
    }

    /// The mode shape a point of the current mode goes to: the last, or a new one.
    fn eigenvector_points(&mut self) -> Option<&mut PointTable> {
        let mode = self.mode.unwrap_or(0);
        let same = self
            .results
            .eigenvectors
            .last()
            .is_some_and(|v| v.mode == mode && v.subcase == self.subcase);
        if !same {
            // A real eigenvalue is ω²; f = ω / 2π.
            let eigenvalue = self.eigenvalue.map(|[re, _]| re);
            self.results.eigenvectors.push(Eigenvector {
                mode,
                frequency_hz: eigenvalue
                    .filter(|l| *l >= 0.0)
                    .map(|l| l.sqrt() / std::f64::consts::TAU),
                eigenvalue,
                subcase: self.subcase,
                part: None,
                points: PointTable::default(),
            });
        }
        self.results.eigenvectors.last_mut().map(|v| &mut v.points)
    }

    fn xy_pair(&mut self, data: &[u8]) {
        let Some((index, x, y)) = xy_row(data) else {
            return;
        };
        // A curve's rows are numbered from 1; a number that does not rise starts the next curve.
        let restarted = matches!((index, self.last_xy_index), (Some(i), Some(last)) if i <= last);
        self.last_xy_index = index;
        if self.start_new_curve || restarted || self.results.curves.is_empty() {
            self.start_new_curve = false;
            let curve = Curve {
                kind: "XY".into(),
                quantity: String::new(),
                grid: 0,
                component: 0,
                rms: None,
                zero_crossings_hz: None,
                points: CurvePoints::default(),
            };
            push_curve(&mut self.results.curves, curve);
        }
        if let Some(curve) = self.results.curves.last_mut() {
            curve.points.push_numbers([x, y]);
        }
    }

    fn finish(mut self, headers: u64) -> Option<FeResults> {
        let r = &mut self.results;
        let found_anything = !r.eigenvectors.is_empty()
            || !r.real_vectors.is_empty()
            || !r.complex_vectors.is_empty()
            || !r.curves.is_empty();
        if !found_anything && headers == 0 && self.bulk_cards.is_empty() {
            return None;
        }
        if !found_anything {
            let cards: Vec<&str> = self.bulk_cards.iter().map(String::as_str).collect();
            r.warnings.push(if cards.is_empty() {
                "no results: the punch file holds no eigenvector, displacement, velocity, \
                 acceleration or XY table"
                    .into()
            } else {
                format!(
                    "no results: the punch file holds bulk data entries only ({}), no result table",
                    cards.join(", ")
                )
            });
        }
        r.warnings.extend(
            self.refused
                .warning("punch record(s) the record grammar refuses"),
        );
        if self.short_points > 0 {
            r.warnings.push(format!(
                "{} punch record(s) had fewer or more values than their output type needs \
                 (a truncated file gives partial results)",
                self.short_points
            ));
        }
        match self.names {
            Some(names) => {
                r.version = names.version.clone();
                r.run_date = names.run_date.clone();
                name_curves(r, names);
            }
            None => {
                if headers == 0 && !r.curves.is_empty() {
                    r.solver = Solver::Nastran95;
                    r.warnings.push(
                        "bare XYPUNCH pairs carry no curve names: give the run's f06 with --curves-from to name them".into(),
                    );
                } else {
                    r.warnings.push(
                        "a punch file carries no banner: MSC assumed (NX and Simcenter write the same records)".into(),
                    );
                }
            }
        }
        Some(self.results)
    }
}

/// The value read, or None with its refusal kept in `refused`.
fn kept<T>(read: Result<T, Refusal>, refused: &mut Option<Refusal>) -> Option<T> {
    read.map_err(|r| *refused = Some(r)).ok()
}

/// The name of a bulk data entry starting the record (`PBAR*`, `DESVAR,…`, `GRID`); None for a
/// result row, which starts with a number (or is a `-CONT-` line).
fn bulk_card(data: &[u8]) -> Option<String> {
    let name: Vec<u8> = data
        .iter()
        .take(8)
        .take_while(|c| c.is_ascii_alphanumeric())
        .copied()
        .collect();
    let starts_with_letter = name.first().is_some_and(u8::is_ascii_alphabetic);
    starts_with_letter.then(|| String::from_utf8_lossy(&name).into_owned())
}

fn six(values: &[Number]) -> [Number; 6] {
    let mut out = [Number::ZERO; 6];
    for (slot, v) in out.iter_mut().zip(values) {
        *slot = *v;
    }
    out
}

/// Names bare XY curves in order from the curves of the run's f06.
fn name_curves(results: &mut FeResults, names: &FeResults) {
    if results.curves.len() != names.curves.len() {
        results.warnings.push(format!(
            "the punch file holds {} XY curve(s), the f06 given with --curves-from {}: named in order as far as they go",
            results.curves.len(),
            names.curves.len()
        ));
    }
    for (curve, named) in results.curves.iter_mut().zip(&names.curves) {
        curve.kind = named.kind.clone();
        curve.quantity = named.quantity.clone();
        curve.grid = named.grid;
        curve.component = named.component;
        curve.rms = named.rms;
        curve.zero_crossings_hz = named.zero_crossings_hz;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn punch_is_told_by_its_first_line() {
        assert!(looks_like_punch(
            "$TITLE   =                                                                     1"
        ));
        assert!(looks_like_punch(
            "         1                  1.000000E+00        6.225740E+02                   1"
        ));
        assert!(!looks_like_punch("1"));
        assert!(!looks_like_punch("  1213181734"));
    }
}
