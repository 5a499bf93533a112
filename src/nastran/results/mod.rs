//! Reading solver results: f06 (and NASTRAN-95's printed output) and punch files from
//! MSC, NX and Simcenter Nastran, MYSTRAN and NASTRAN-95, and MSC/NX OP2 files.
//!
//! Files are read line by line through a bounded buffer, so memory holds the results, never the
//! file; the results hold each table's values in contiguous arrays (`values.rs`). Each printed table has a small reader (eigenvalues, grid-point tables, XY curves,
//! grid point weight, messages); the f06 and punch modules route lines to them.

mod complex;
mod decimal;
mod detect;
mod eigen;
mod f06;
mod forces;
mod gpwg;
mod lines;
mod messages;
mod needle;
mod number;
pub mod op2;
mod punch;
mod table;
pub mod transient;
mod values;
mod xy;

use crate::error::{Error, Result};
use serde::Serialize;
use std::io::BufRead;
use std::path::{Path, PathBuf};

pub use super::solver::Solver;
pub use complex::{ComplexHeading, ComplexPoint, ComplexVectors};
pub use decimal::{Decimal, Decimals, Number};
pub use forces::{ElementForce, ElementForces};
pub use number::{fortran_number, number as parse_fortran_number};
pub use transient::{TransientPoint, TransientTable};
pub use values::{CurvePoints, PointTable, Reals, Rows};

#[derive(Debug, Default, Clone)]
pub struct ParseOptions {
    /// An f06 whose XY-output summaries name the bare XYPUNCH pairs of a punch file
    /// (NASTRAN-95 punches (x, y) rows without saying which curve they belong to).
    pub curves_from: Option<PathBuf>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum FileKind {
    #[serde(rename = "f06")]
    F06,
    #[serde(rename = "punch")]
    Punch,
    #[serde(rename = "op2")]
    Op2,
}

/// One row of the REAL EIGENVALUES table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Eigenvalue {
    pub mode: u32,
    pub extraction_order: u32,
    /// ω² in the model's units.
    pub eigenvalue: f64,
    pub radians: f64,
    pub frequency_hz: f64,
    pub generalized_mass: f64,
    pub generalized_stiffness: f64,
    /// The superelement whose table this row is in (MSC prints one table per superelement).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub superelement: Option<u32>,
}

/// T1, T2, T3, R1, R2, R3 at one grid (or scalar) point. Blank columns read as 0.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointValues {
    pub grid: u32,
    /// `G` grid, `S` scalar, `E` extra point; none when the table does not print it (MYSTRAN).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub point_type: Option<char>,
    /// MYSTRAN's COORD SYS column (the output system of the values).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coordinate_system: Option<u32>,
    pub values: [f64; 6],
}

/// A real mode shape.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Eigenvector {
    pub mode: u32,
    /// From the table heading, else from the eigenvalue table of the same mode.
    pub frequency_hz: Option<f64>,
    pub eigenvalue: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub subcase: Option<u32>,
    /// The part of the model the page heading names (NASTRAN-95 substructuring's `COMPONENT`):
    /// the same mode is printed once per part.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub part: Option<String>,
    /// One row per grid: a grid is never repeated in one vector.
    pub points: PointTable,
}

/// A real DISPLACEMENT / VELOCITY / ACCELERATION table (static or transient output).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RealVectors {
    pub quantity: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub subcase: Option<u32>,
    pub points: PointTable,
}

/// One complex result at one grid point: a frequency-response row, or a complex mode shape.
/// Magnitude/phase output is converted, so `re`/`im` always hold real and imaginary parts.
/// A file's are held as columns ([`ComplexVectors`]) and handed out as these.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComplexVector {
    /// `DISPLACEMENT`, `VELOCITY`, `ACCELERATION` or `EIGENVECTOR`.
    pub quantity: &'static str,
    /// How the solver printed it: `REAL/IMAGINARY` or `MAGNITUDE/PHASE`.
    pub printed_as: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub subcase: Option<u32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency_hz: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mode: Option<u32>,
    /// Complex eigenvalue (real, imaginary) of a complex mode.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eigenvalue: Option<[f64; 2]>,
    pub grid: u32,
    pub point_type: Option<char>,
    pub re: [f64; 6],
    pub im: [f64; 6],
}

/// An XY curve: PSD or autocorrelation with its summary (RMS, zero crossings), or bare pairs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Curve {
    /// `PSDF`, `AUTO`, `RESPONSE`, or `XY` when nothing says what the pairs are.
    pub kind: String,
    /// `DISPLACEMENT`, `VELOCITY`, `ACCELERATION`, … as printed; empty when unknown.
    pub quantity: String,
    pub grid: u32,
    /// 1..6 for T1..R3.
    pub component: u32,
    pub rms: Option<f64>,
    pub zero_crossings_hz: Option<f64>,
    /// (frequency, value) pairs.
    pub points: CurvePoints,
}

/// Mass, centre of gravity and inertia from the GRID POINT WEIGHT GENERATOR.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GridPointWeight {
    pub reference_point: Option<u32>,
    /// Mass along X (the value engineers quote; Y and Z are in `masses`).
    pub mass: f64,
    pub masses: [f64; 3],
    /// Centre of gravity in basic coordinates.
    pub cg: [f64; 3],
    /// MO: rigid-body mass matrix about the reference point.
    pub rigid_body_mass: Option<[[f64; 6]; 6]>,
    /// I(S): inertia about the CG, as printed.
    pub inertia_cg: Option<[[f64; 3]; 3]>,
    /// I(Q): principal inertias.
    pub principal_inertia: Option<[f64; 3]>,
    /// Q: principal directions.
    pub principal_axes: Option<[[f64; 3]; 3]>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "UPPERCASE")]
pub enum Severity {
    Fatal,
    /// NASTRAN-95's DMAP compiler: a possible error; the run goes on.
    #[serde(rename = "POTENTIALLY FATAL")]
    PotentiallyFatal,
    Warning,
    Information,
}

/// A solver message: `*** USER FATAL MESSAGE 3019 (MODULE)` and the text that follows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Message {
    pub severity: Severity,
    pub number: Option<u32>,
    /// `USER`, `SYSTEM`, `NASTRAN`, … when printed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub origin: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub module: Option<String>,
    pub text: String,
}

impl std::fmt::Display for Message {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let severity = match self.severity {
            Severity::Fatal => "FATAL",
            Severity::PotentiallyFatal => "POTENTIALLY FATAL",
            Severity::Warning => "WARNING",
            Severity::Information => "INFORMATION",
        };
        if let Some(origin) = &self.origin {
            write!(f, "{origin} ")?;
        }
        write!(f, "{severity} MESSAGE")?;
        if let Some(n) = self.number {
            write!(f, " {n}")?;
        }
        if !self.text.is_empty() {
            write!(f, ": {}", self.text)?;
        }
        Ok(())
    }
}

/// TITLE, SUBTITLE and LABEL of a run, where the file holds them (an OP2's table 3).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Heading {
    pub title: String,
    pub subtitle: String,
    pub label: String,
}

/// Everything read from one f06, punch or OP2 file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FeResults {
    pub solver: Solver,
    pub version: Option<String>,
    pub run_date: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub heading: Option<Heading>,
    pub kind: FileKind,
    pub eigenvalues: Vec<Eigenvalue>,
    pub eigenvectors: Vec<Eigenvector>,
    pub real_vectors: Vec<RealVectors>,
    pub curves: Vec<Curve>,
    pub complex_vectors: ComplexVectors,
    /// Spring forces (CELAS2, CBUSH) of a static run.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub element_forces: Vec<ElementForces>,
    /// SORT2 transient histories (TIME column), one table per quantity and subcase.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub transient: Vec<TransientTable>,
    pub grid_point_weight: Option<GridPointWeight>,
    pub messages: Vec<Message>,
    /// Why the output shows the run stopped: a FATAL message (not POTENTIALLY FATAL), a
    /// `JOB TERMINATED` line, or a POTENTIALLY FATAL message and no END OF JOB. Tables printed
    /// before that are not results.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stopped: Option<String>,
    /// Why the file is incomplete (it ends before the solver's end-of-job line, or inside an
    /// OP2 record or table): what was read is kept, but results may be missing.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub incomplete: Option<String>,
    /// The parser's own warnings (truncated file, unreadable rows, assumptions made).
    pub warnings: Vec<String>,
}

impl FeResults {
    fn new(solver: Solver, kind: FileKind) -> Self {
        FeResults {
            solver,
            version: None,
            run_date: None,
            heading: None,
            kind,
            eigenvalues: Vec::new(),
            eigenvectors: Vec::new(),
            real_vectors: Vec::new(),
            curves: Vec::new(),
            complex_vectors: ComplexVectors::default(),
            element_forces: Vec::new(),
            transient: Vec::new(),
            grid_point_weight: None,
            messages: Vec::new(),
            stopped: None,
            incomplete: None,
            warnings: Vec::new(),
        }
    }

    /// Whether the solver printed a FATAL message (POTENTIALLY FATAL ones are not); see
    /// [`FeResults::stopped`] for whether the run stopped.
    pub fn has_fatal(&self) -> bool {
        self.messages.iter().any(|m| m.severity == Severity::Fatal)
    }

    /// The first FATAL message, to name it in an error.
    pub fn first_fatal(&self) -> Option<&Message> {
        self.messages.iter().find(|m| m.severity == Severity::Fatal)
    }

    /// The index of the real-vector table that rows of `quantity` in `subcase` go to: the last
    /// one when they continue it (past a page break), else a new one.
    fn real_vectors_index(&mut self, quantity: &str, subcase: Option<u32>) -> usize {
        last_or_new(
            &mut self.real_vectors,
            |v| v.quantity == quantity && v.subcase == subcase,
            || RealVectors {
                quantity: quantity.to_string(),
                subcase,
                points: PointTable::default(),
            },
        )
    }

    /// As [`FeResults::real_vectors_index`], for element forces.
    fn element_forces_index(&mut self, element_type: &'static str, subcase: Option<u32>) -> usize {
        last_or_new(
            &mut self.element_forces,
            |f| f.element_type == element_type && f.subcase == subcase,
            || ElementForces {
                element_type,
                subcase,
                elements: Vec::new(),
            },
        )
    }
}

/// The index of the last table when `continues` it, else of a `new` one pushed.
fn last_or_new<T>(
    tables: &mut Vec<T>,
    continues: impl Fn(&T) -> bool,
    new: impl FnOnce() -> T,
) -> usize {
    if !tables.last().is_some_and(continues) {
        tables.push(new());
    }
    tables.len() - 1
}

/// Reads an f06, punch or OP2 file (the kind is told by its first bytes and extension).
pub fn parse_file(path: &Path, options: &ParseOptions) -> Result<FeResults> {
    let file = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
    parse_reader(
        std::io::BufReader::with_capacity(1 << 16, file),
        path,
        options,
    )
}

/// As [`parse_file`], from any buffered reader; `name` is used in messages and to tell a
/// punch file by its extension.
pub fn parse_reader<R: BufRead>(
    mut reader: R,
    name: &Path,
    options: &ParseOptions,
) -> Result<FeResults> {
    if op2::looks_like_op2(reader.fill_buf().map_err(|e| Error::io(name, e))?) {
        return op2::parse(reader, name);
    }
    let mut lines = lines::Lines::new(reader);
    let punch_by_name = name
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("pch") || e.eq_ignore_ascii_case("punch"));
    let io_error = |e: std::io::Error| Error::io(name, e);
    // The first line with text tells a punch file (`$TITLE`, or bare numeric rows) from an f06.
    let punch = punch_by_name
        || lines
            .peek_first_text()
            .map_err(io_error)?
            .is_some_and(punch::looks_like_punch);
    let results = if punch {
        let names = match &options.curves_from {
            Some(f06) => Some(parse_file(f06, &ParseOptions::default())?),
            None => None,
        };
        punch::parse(&mut lines, names.as_ref()).map_err(io_error)?
    } else {
        f06::parse(&mut lines).map_err(io_error)?
    };
    let Some(mut results) = results else {
        return Err(Error::Parse {
            file: name.to_path_buf(),
            message: "no Nastran banner, page header, message or result table found: not an f06 or punch file"
                .into(),
        });
    };
    if lines.clipped_lines > 0 {
        results.warnings.push(format!(
            "{} line(s) longer than {} bytes were cut to that length",
            lines.clipped_lines,
            lines::MAX_LINE
        ));
    }
    Ok(results)
}
