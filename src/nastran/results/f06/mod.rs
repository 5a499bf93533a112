//! The f06 reader: one pass over the lines, routing each to the table it belongs to.
//!
//! Column 1 of MSC, NX, Simcenter and NASTRAN-95 output is Fortran carriage control: `1` starts
//! a page (its header names solver and date), `0` a double space, `+` an overprint. A page break
//! ends the table being read; when the next page repeats the table heading (same mode, same
//! point), reading continues into the same result. MYSTRAN prints no carriage control and no
//! pages; its tables end at their footers (`------`, `MAX* :`) or at `>> LINK … END`.
//! Rows are only read after a table's heading, so numeric lines elsewhere are never taken.

mod headings;

use super::complex::{Form, eigenvalue_frequency};
use super::detect::Banner;
use super::eigen::eigenvalue_row;
use super::lines::Lines;
use super::number::{Refusals, Row, trim_end_blanks};
use super::table::{Columns, GridRow, NotARow, grid_row, values_of_point, values_row};
use super::transient;
use super::xy::{SUMMARY_HEADING, Summary, data_heading, data_row, push_curve};
use super::{
    ComplexHeading, ComplexPoint, ComplexVectors, Eigenvalue, Eigenvector, FeResults, FileKind,
    Number, PointTable, Severity, Solver, forces, gpwg, messages,
};
use headings::is_end_of_job;
use std::collections::{BTreeMap, HashMap};
use std::io::{self, BufRead};

/// The table rows are being read into.
enum Table {
    None,
    Eigenvalues,
    /// Index into `eigenvectors`; whether the heading continued that vector and no row has
    /// been read under it yet.
    Eigenvector(usize, bool),
    /// Index into `real_vectors`.
    RealVectors(usize),
    /// Index into `element_forces`.
    ElementForces(usize),
    Complex(ComplexTable),
    /// Index into `curves`.
    XyData(usize),
    XySummary(Summary),
    Gpwg(Box<gpwg::Reader>),
    /// A SORT2 transient table's point.
    Transient(transient::Cursor),
}

/// Context of a complex table: what the heading and the lines above it said.
struct ComplexTable {
    quantity: &'static str,
    form: Form,
    /// SORT2: the table's point; rows are frequencies.
    point: Option<u32>,
    frequency_hz: Option<f64>,
    mode: Option<u32>,
    eigenvalue: Option<[f64; 2]>,
    /// First line of a point, waiting for its second line.
    first: Option<GridRow>,
}

struct Reader {
    results: FeResults,
    banner: Banner,
    table: Table,
    /// Whether the current table has had a row (lines before the first row are headings).
    rows_started: bool,
    columns: Columns,
    row: Row,
    /// The line being read, and the width of its carriage control (to name columns).
    line_no: u64,
    cc_width: usize,
    /// Rows that start as grid rows but that the grammar refuses: how many, and the first
    /// few named by line and column.
    /// Grid rows the table grammar refused.
    malformed: Refusals,
    subcase: Option<u32>,
    /// `SUPERELEMENT n` at the right of the page header's subtitle line.
    superelement: Option<u32>,
    /// `COMPONENT name` at the right of this page's title line.
    part: Option<String>,
    /// `EIGENVALUE =`, `CYCLIC FREQUENCY =` above a real eigenvector heading.
    eigenvalue_above: Option<f64>,
    frequency_above: Option<f64>,
    /// `POINT-ID =`, `FREQUENCY =`, `COMPLEX EIGENVALUE =` above a complex heading.
    point_above: Option<u32>,
    complex_eigenvalue_above: Option<[f64; 2]>,
    /// A message whose text is on the next line (index into `messages`).
    message_text_below: Option<usize>,
    end_of_job: bool,
    /// A `JOB TERMINATED` line.
    terminated: Option<String>,
    /// Eigenvector rows of a grid already in the vector, that disagree with the first row.
    repeated_grid_rows: u64,
    /// Where each grid of the mode shape being read sits in its points.
    shape_grids: ShapeGrids,
    mystran_layout: bool,
    /// The mode of MYSTRAN's last `OUTPUT FOR EIGENVECTOR n`, until its block's heading.
    mystran_mode_above: Option<u32>,
    /// MYSTRAN blocks under `OUTPUT FOR EIGENVECTOR` that are not mode shapes, by heading.
    mystran_blocks_skipped: BTreeMap<String, u32>,
    unpaired_complex_rows: u64,
    gpwg_count: u32,
    /// MYSTRAN's `E L E M E N T   E N G I N E E R I N G   F O R C E S`, until its type line.
    mystran_forces_above: bool,
}

pub fn parse<R: BufRead>(lines: &mut Lines<R>) -> io::Result<Option<FeResults>> {
    let mut reader = Reader {
        results: FeResults::new(Solver::Msc, FileKind::F06),
        banner: Banner::default(),
        table: Table::None,
        rows_started: false,
        columns: Columns::default(),
        row: Row::default(),
        line_no: 0,
        cc_width: 0,
        malformed: Refusals::default(),
        subcase: None,
        superelement: None,
        part: None,
        eigenvalue_above: None,
        frequency_above: None,
        point_above: None,
        complex_eigenvalue_above: None,
        message_text_below: None,
        end_of_job: false,
        terminated: None,
        repeated_grid_rows: 0,
        shape_grids: ShapeGrids::default(),
        mystran_layout: false,
        mystran_mode_above: None,
        mystran_blocks_skipped: BTreeMap::new(),
        unpaired_complex_rows: 0,
        gpwg_count: 0,
        mystran_forces_above: false,
    };
    // Warnings name lines as an editor numbers them, blank lines before the first text too.
    let mut line_no = lines.leading_blank_lines;
    while let Some(line) = lines.next_line()? {
        line_no += 1;
        reader.line(line_no, line);
    }
    Ok(reader.finish())
}

impl Reader {
    fn line(&mut self, line_no: u64, line: &str) {
        // Carriage control is one ASCII byte; anything else (or an empty line) has none.
        let (cc, body) = match line.as_bytes().first() {
            Some(&c) if c.is_ascii() => (c, line.get(1..).unwrap_or("")),
            _ => (b' ', line),
        };
        self.line_no = line_no;
        self.cc_width = line.len() - body.len();
        // NASTRAN-95 pads every line to 132 columns: what follows the text is dropped once here
        // rather than by each recogniser (a grid row keeps it, so a refusal's column is the
        // printed one).
        let row_body = body;
        let body = trim_end_blanks(body);
        self.banner.observe(line_no, cc, body);
        if cc == b'1' {
            self.end_table();
            self.end_of_job |= is_end_of_job(body);
            // What a page said above its headings does not carry to the next page.
            self.part = None;
            self.eigenvalue_above = None;
            self.frequency_above = None;
            self.point_above = None;
            self.complex_eigenvalue_above = None;
            return;
        }
        // An overprint line (`+`, NASTRAN-95's manual reference) is not the message's text.
        if cc != b'+'
            && let Some(index) = self.message_text_below.take()
            && let Some(text) = messages::continuation(body)
            && messages::message(cc, body).is_none()
            && let Some(message) = self.results.messages.get_mut(index)
        {
            message.text = text;
            return;
        }
        if self.table_row(row_body) {
            return;
        }
        self.outside_rows(cc, body);
    }

    /// Offers the line to the current table; true when it was taken.
    fn table_row(&mut self, body: &str) -> bool {
        // MYSTRAN has no pages: its `>> LINK … END` lines close whatever table was open. (No
        // row starts so, so rows are read before this is looked at.)
        let link_line = |body: &str| body.trim_start().starts_with(">>");
        if matches!(self.table, Table::XySummary(_) | Table::Gpwg(_)) && link_line(body) {
            self.end_table();
            return false;
        }
        let taken = match &mut self.table {
            Table::None => return false,
            Table::Eigenvalues => match eigenvalue_row(body, &mut self.row) {
                Some(row) => {
                    self.results.eigenvalues.push(Eigenvalue {
                        superelement: self.superelement,
                        ..row
                    });
                    true
                }
                None => false,
            },
            Table::Eigenvector(index, continued) => {
                match grid_row(body, &self.columns, &mut self.row) {
                    Ok(row) => {
                        // A continued heading whose first grid the vector already holds prints
                        // the mode again (another part, or a repeat): a vector of its own.
                        if std::mem::take(continued)
                            && let Some(vector) = self.results.eigenvectors.get(*index)
                            && row.points().any(|(grid, _)| {
                                self.shape_grids
                                    .of(*index, &vector.points)
                                    .contains_key(&grid)
                            })
                        {
                            let again = Eigenvector {
                                points: PointTable::default(),
                                ..vector.clone()
                            };
                            self.results.eigenvectors.push(again);
                            *index = self.results.eigenvectors.len() - 1;
                        }
                        match self.results.eigenvectors.get_mut(*index) {
                            Some(vector) => {
                                let grids = self.shape_grids.of(*index, &vector.points);
                                self.repeated_grid_rows +=
                                    push_shape_points(&row, &mut vector.points, grids);
                                true
                            }
                            None => false,
                        }
                    }
                    Err(not_a_row) => self.malformed(not_a_row),
                }
            }
            Table::RealVectors(index) => {
                let index = *index;
                match grid_row(body, &self.columns, &mut self.row) {
                    Ok(row) => match self.results.real_vectors.get_mut(index) {
                        Some(vectors) => {
                            push_points(&row, &mut vectors.points);
                            true
                        }
                        None => false,
                    },
                    Err(not_a_row) => self.malformed(not_a_row),
                }
            }
            Table::ElementForces(index) => {
                let index = *index;
                let table = self.results.element_forces.get_mut(index);
                match table.and_then(|t| Some((forces::row(t.element_type, body)?, t))) {
                    Some((elements, table)) => {
                        table.elements.extend(elements);
                        true
                    }
                    None => false,
                }
            }
            Table::Complex(table) => {
                if table.first.is_some() {
                    match values_row(body, &self.columns, &mut self.row) {
                        Some(second) => {
                            if let Some(first) = table.first.take() {
                                push_complex(
                                    table,
                                    &first,
                                    second,
                                    self.subcase,
                                    &mut self.results.complex_vectors,
                                );
                            }
                            true
                        }
                        None => false,
                    }
                } else {
                    match grid_row(body, &self.columns, &mut self.row) {
                        Ok(first) => {
                            table.first = Some(first);
                            true
                        }
                        Err(not_a_row) => self.malformed(not_a_row),
                    }
                }
            }
            Table::XyData(index) => {
                let index = *index;
                match (
                    data_row(body, &mut self.row),
                    self.results.curves.get_mut(index),
                ) {
                    (Some(pair), Some(curve)) => {
                        curve.points.push_numbers(pair);
                        true
                    }
                    _ => false,
                }
            }
            Table::XySummary(summary) => {
                let body = trim_end_blanks(body);
                // A summary without a curve name line ends where the printed data starts.
                if data_heading(body).is_some() || SUMMARY_HEADING.is_in(body) {
                    self.end_table();
                    return false;
                }
                if let Some(curve) = summary.line(body) {
                    push_curve(&mut self.results.curves, curve);
                    self.end_table();
                }
                // Summary lines that are not read (plot limits, titles) belong to it too.
                return true;
            }
            Table::Transient(cursor) => match cursor.row(&mut self.results.transient, body) {
                Ok(()) => true,
                Err(transient::RowError::NotARow) => false,
                Err(transient::RowError::Time { expected, found }) => {
                    self.results.warnings.push(format!(
                        "line {}: a transient row at time {found} where the table's other points have {expected}: skipped",
                        self.line_no
                    ));
                    true
                }
            },
            Table::Gpwg(reader) => {
                reader.line(body);
                if reader.done() {
                    self.end_table();
                }
                return true;
            }
        };
        if taken {
            self.rows_started = true;
            return true;
        }
        let body = trim_end_blanks(body);
        if link_line(body) {
            self.end_table();
            return false;
        }
        let text = body.trim();
        if let Some(columns) = Columns::from_heading(body) {
            self.columns = columns;
            return true;
        }
        if let Table::Complex(table) = &mut self.table
            && let Some(form) = Form::from_line(body)
        {
            table.form = form;
            return true;
        }
        // A table ends at the first line after its rows that is not a row; before the first
        // row, lines are headings (MYSTRAN's title, NASTRAN-95's message box) and are passed on.
        let ends_table = self.rows_started && !text.is_empty();
        if ends_table {
            self.end_table();
        }
        false
    }

    /// A line the grid-row grammar refused: a malformed row is warned of and skipped (the table
    /// reads on); any other line is not taken.
    fn malformed(&mut self, not_a_row: NotARow) -> bool {
        let NotARow::Malformed(refusal) = not_a_row else {
            return false;
        };
        self.malformed.note(
            self.line_no,
            refusal.offset + self.cc_width + 1,
            refusal.expected,
        );
        true
    }

    fn start_table(&mut self, table: Table) {
        self.end_table();
        self.table = table;
        self.rows_started = false;
        self.columns = Columns::default();
    }

    fn end_table(&mut self) {
        match std::mem::replace(&mut self.table, Table::None) {
            Table::Complex(table) if table.first.is_some() => self.unpaired_complex_rows += 1,
            Table::Gpwg(reader) if self.results.grid_point_weight.is_none() => {
                self.results.grid_point_weight = reader.finish();
            }
            _ => {}
        }
        self.rows_started = false;
    }

    fn finish(mut self) -> Option<FeResults> {
        self.end_table();
        let r = &mut self.results;
        let found_anything = !r.eigenvalues.is_empty()
            || !r.eigenvectors.is_empty()
            || !r.real_vectors.is_empty()
            || !r.element_forces.is_empty()
            || !r.curves.is_empty()
            || !r.complex_vectors.is_empty()
            || r.grid_point_weight.is_some()
            || !r.messages.is_empty();
        if self.banner.solver.is_none() && !found_anything {
            return None;
        }
        r.solver = match self.banner.solver {
            Some(solver) => solver,
            None if self.mystran_layout => Solver::Mystran,
            None => {
                r.warnings.push(
                    "unknown solver: no banner or page header names MSC, NX, Simcenter, MYSTRAN \
                     or NASTRAN-95 (tables read as MSC prints them)"
                        .into(),
                );
                Solver::Unknown
            }
        };
        r.version = self.banner.version;
        r.run_date = self.banner.run_date;
        // MYSTRAN's eigenvector headings carry no frequency: take it from the eigenvalue table.
        for vector in &mut r.eigenvectors {
            if let Some(row) = r.eigenvalues.iter().find(|e| e.mode == vector.mode) {
                vector.frequency_hz.get_or_insert(row.frequency_hz);
                vector.eigenvalue.get_or_insert(row.eigenvalue);
            }
        }
        if self.unpaired_complex_rows > 0 {
            r.warnings.push(format!(
                "{} complex row(s) without their second (imaginary or phase) line were dropped",
                self.unpaired_complex_rows
            ));
        }
        if !self.mystran_blocks_skipped.is_empty() {
            let blocks: Vec<String> = self
                .mystran_blocks_skipped
                .iter()
                .map(|(name, n)| format!("{name} ({n})"))
                .collect();
            r.warnings.push(format!(
                "MYSTRAN printed {} under its OUTPUT FOR EIGENVECTOR headings: per-mode forces and \
                 stresses, not mode shapes, so not read",
                blocks.join(", ")
            ));
        }
        r.warnings.extend(
            self.malformed
                .warning("grid row(s) the table grammar refuses"),
        );
        if self.repeated_grid_rows > 0 {
            r.warnings.push(format!(
                "{} eigenvector row(s) of a grid already printed in the same vector, with \
                 different values, were dropped (the first row stands)",
                self.repeated_grid_rows
            ));
        }
        let potentially_fatal = r
            .messages
            .iter()
            .find(|m| m.severity == Severity::PotentiallyFatal);
        r.stopped = match (r.first_fatal(), self.terminated, potentially_fatal) {
            (Some(fatal), _, _) => Some(fatal.to_string()),
            (None, Some(line), _) => Some(line),
            (None, None, Some(message)) if !self.end_of_job => {
                Some(format!("{message}, and no END OF JOB"))
            }
            _ => None,
        };
        if !self.end_of_job {
            r.incomplete = Some("the file ends before the solver's end-of-job line".into());
            r.warnings.push(
                "the file ends before the solver's end-of-job line: it is truncated or the run was cut short, \
                 so results may be partial"
                    .into(),
            );
        }
        Some(self.results)
    }
}

fn push_points(row: &GridRow, out: &mut PointTable) {
    for (grid, column) in row.points() {
        let values = values_of_point(&row.values, column);
        out.push_numbers(grid, row.point_type(), row.coordinate_system(), values);
    }
}

/// Adds a row to a mode shape. A grid already in it takes the row's components when the two
/// rows print no component both (NASTRAN-95 substructuring splits a grid's degrees of freedom
/// over two rows); otherwise the first row stands. Returns the rows not taken.
fn push_shape_points(row: &GridRow, out: &mut PointTable, grids: &mut HashMap<u32, usize>) -> u64 {
    let mut rejected = 0;
    for (grid, column) in row.points() {
        let numbers = values_of_point(&row.values, column);
        match grids
            .get(&grid)
            .and_then(|&i| Some((i, out.get(i)?.values)))
        {
            None => {
                grids.insert(grid, out.len());
                out.push_numbers(grid, row.point_type(), row.coordinate_system(), numbers);
            }
            Some((i, first)) => {
                let values = numbers.map(Number::value);
                let overlap = (0..6).any(|c| first[c] != 0.0 && values[c] != 0.0);
                if overlap {
                    rejected += 1;
                } else {
                    out.set_values(i, std::array::from_fn(|c| first[c] + values[c]));
                }
            }
        }
    }
    rejected
}

fn push_complex(
    table: &ComplexTable,
    first: &GridRow,
    second: [Number; 6],
    subcase: Option<u32>,
    out: &mut ComplexVectors,
) {
    let heading = ComplexHeading {
        quantity: table.quantity,
        form: table.form,
        subcase,
        mode: table.mode,
        eigenvalue: table.eigenvalue,
    };
    let eigenvalue_frequency = eigenvalue_frequency(table.eigenvalue).map(Number::Double);
    let mut record = |grid: u32, column: Option<usize>, frequency_hz: Option<f64>| {
        let (re, im) = table.form.re_im(
            values_of_point(&first.values, column),
            values_of_point(&second, column),
        );
        let point = ComplexPoint {
            grid,
            point_type: first.point_type(),
            frequency_hz: frequency_hz.map(Number::Double).or(eigenvalue_frequency),
            re,
            im,
        };
        out.push(&heading, point);
    };
    match table.point {
        // SORT2 rows start with the frequency of the table's point.
        Some(point) => record(point, None, Some(first.id)),
        // SORT1 rows start with the point.
        None if first.grid().is_some() => {
            for (grid, column) in first.points() {
                record(grid, column, table.frequency_hz);
            }
        }
        None => {}
    }
}

/// The grid -> position map of one mode shape, so a row finds its grid in constant time
/// instead of by a search of the whole shape (which made a shape quadratic in its grids).
/// Kept for the vector last read; rebuilt when rows go to another vector.
#[derive(Default)]
struct ShapeGrids {
    vector: Option<usize>,
    positions: HashMap<u32, usize>,
}

impl ShapeGrids {
    fn of(&mut self, vector: usize, points: &PointTable) -> &mut HashMap<u32, usize> {
        if self.vector != Some(vector) || self.positions.len() != points.len() {
            self.vector = Some(vector);
            self.positions.clear();
            // The first point of a grid is the one rows add to.
            for (i, &grid) in points.grids().iter().enumerate().rev() {
                self.positions.insert(grid, i);
            }
        }
        &mut self.positions
    }
}
