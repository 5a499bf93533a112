//! Complex output: each point prints two lines, the first with the id, type and real parts (or
//! magnitudes), the second with the imaginary parts (or phases in degrees).
//!
//! SORT1 tables (`POINT ID.` column) hold one frequency (`FREQUENCY = …`) or complex mode
//! (`COMPLEX EIGENVALUE = re, im`) per table; SORT2 tables (`FREQUENCY` column) hold one point
//! (`POINT-ID = …`) per table.

use super::ComplexVector;
use super::decimal::Number;
use super::needle::Needle;
use super::number::{fields, number};
use super::values::{Reals, Rows, row_table};

/// How a complex table is printed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    RealImaginary,
    MagnitudePhase,
}

impl Form {
    /// `(REAL/IMAGINARY)` or `(MAGNITUDE/PHASE)` under the heading.
    pub fn from_line(body: &str) -> Option<Form> {
        let text = body.trim();
        if text.starts_with("(REAL/IMAGINARY)") {
            Some(Form::RealImaginary)
        } else if text.starts_with("(MAGNITUDE/PHASE)") {
            Some(Form::MagnitudePhase)
        } else {
            None
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Form::RealImaginary => "REAL/IMAGINARY",
            Form::MagnitudePhase => "MAGNITUDE/PHASE",
        }
    }

    /// The two printed lines as (real parts, imaginary parts).
    pub fn re_im(self, first: [Number; 6], second: [Number; 6]) -> ([Number; 6], [Number; 6]) {
        match self {
            Form::RealImaginary => (first, second),
            Form::MagnitudePhase => {
                let mut re = [Number::ZERO; 6];
                let mut im = [Number::ZERO; 6];
                for i in 0..6 {
                    let phase = second[i].value().to_radians();
                    re[i] = Number::Double(first[i].value() * phase.cos());
                    im[i] = Number::Double(first[i].value() * phase.sin());
                }
                (re, im)
            }
        }
    }
}

/// `COMPLEX EIGENVALUE =  0.000000E+00, -4.633926E-01`.
pub fn complex_eigenvalue(body: &str) -> Option<[f64; 2]> {
    static KEY: Needle = Needle::new("COMPLEX EIGENVALUE =");
    let (_, rest) = KEY.split_once(body)?;
    let mut parts = fields(rest).map(|f| f.text.trim_end_matches(','));
    let re = number(parts.next()?)?;
    let im = number(parts.next()?)?;
    Some([re, im])
}

/// What the points of one complex table share. Two are equal when their eigenvalues are equal
/// bit for bit: a point prints the eigenvalue of its run, and `-0.0` must not join a run of `0.0`.
#[derive(Debug, Clone, Copy)]
pub struct ComplexHeading {
    /// `DISPLACEMENT`, `VELOCITY`, `ACCELERATION` or `EIGENVECTOR`.
    pub quantity: &'static str,
    pub form: Form,
    pub subcase: Option<u32>,
    pub mode: Option<u32>,
    /// Complex eigenvalue (real, imaginary) of a complex mode.
    pub eigenvalue: Option<[f64; 2]>,
}

impl ComplexHeading {
    const NONE: ComplexHeading = ComplexHeading {
        quantity: "",
        form: Form::RealImaginary,
        subcase: None,
        mode: None,
        eigenvalue: None,
    };
}

impl PartialEq for ComplexHeading {
    fn eq(&self, other: &ComplexHeading) -> bool {
        let bits = |e: Option<[f64; 2]>| e.map(|pair| pair.map(f64::to_bits));
        // The quantities are static names: one name is nearly always one pointer.
        let quantity =
            std::ptr::eq(self.quantity, other.quantity) || self.quantity == other.quantity;
        quantity
            && self.form == other.form
            && self.subcase == other.subcase
            && self.mode == other.mode
            && bits(self.eigenvalue) == bits(other.eigenvalue)
    }
}

/// The frequency of a complex mode, |Im λ| / 2π, where a table prints its eigenvalue and no
/// frequency.
pub fn eigenvalue_frequency(eigenvalue: Option<[f64; 2]>) -> Option<f64> {
    eigenvalue.map(|[_, im]| im.abs() / std::f64::consts::TAU)
}

/// One point of a complex table, as a reader hands it over.
#[derive(Debug, Clone, Copy)]
pub struct ComplexPoint {
    pub grid: u32,
    pub point_type: Option<char>,
    pub frequency_hz: Option<Number>,
    pub re: [Number; 6],
    pub im: [Number; 6],
}

/// The complex results of a file, as columns: each point's grid, type, frequency and twelve
/// values in arrays (printed decimals kept as such, see [`Reals`]), and the heading a run of
/// points shares once per run. Read and serialised point by point as [`ComplexVector`]s, so
/// the JSON is what a list of them gave; 160 000 points take 10 MB instead of 31.
#[derive(Debug, Clone, Default)]
pub struct ComplexVectors {
    runs: Vec<Run>,
    grids: Vec<u32>,
    point_types: Vec<Option<char>>,
    /// 0 for the points of a run without a frequency.
    frequencies: Reals,
    /// T1..R3 of point `i` at `6 i .. 6 i + 6`.
    re: Reals,
    im: Reals,
}

/// The points from `start` to the next run's start share `heading`.
#[derive(Debug, Clone)]
struct Run {
    start: usize,
    heading: ComplexHeading,
    has_frequency: bool,
}

impl ComplexVectors {
    pub fn len(&self) -> usize {
        self.grids.len()
    }

    pub fn is_empty(&self) -> bool {
        self.grids.is_empty()
    }

    pub fn push(&mut self, heading: &ComplexHeading, point: ComplexPoint) {
        let has_frequency = point.frequency_hz.is_some();
        let same = self
            .runs
            .last()
            .is_some_and(|r| r.has_frequency == has_frequency && r.heading == *heading);
        if !same {
            self.runs.push(Run {
                start: self.grids.len(),
                heading: *heading,
                has_frequency,
            });
        }
        self.grids.push(point.grid);
        self.point_types.push(point.point_type);
        self.frequencies
            .push_number(point.frequency_hz.unwrap_or(Number::ZERO));
        self.re.extend_numbers(&point.re);
        self.im.extend_numbers(&point.im);
    }

    pub fn get(&self, i: usize) -> Option<ComplexVector> {
        (i < self.len()).then(|| self.row(i))
    }

    /// Point `i` (within `len`).
    fn row(&self, i: usize) -> ComplexVector {
        let run = self
            .runs
            .partition_point(|r| r.start <= i)
            .saturating_sub(1);
        // Every point is in a run; a point past the end reads as one without a heading.
        let (heading, has_frequency) = self
            .runs
            .get(run)
            .map_or((ComplexHeading::NONE, false), |r| {
                (r.heading, r.has_frequency)
            });
        ComplexVector {
            quantity: heading.quantity,
            printed_as: heading.form.name(),
            subcase: heading.subcase,
            frequency_hz: has_frequency.then(|| self.frequencies.get(i)),
            mode: heading.mode,
            eigenvalue: heading.eigenvalue,
            grid: self.grids.get(i).copied().unwrap_or(0),
            point_type: self.point_types.get(i).copied().flatten(),
            re: std::array::from_fn(|c| self.re.get(6 * i + c)),
            im: std::array::from_fn(|c| self.im.get(6 * i + c)),
        }
    }

    pub fn iter(&self) -> Rows<'_, ComplexVectors> {
        Rows::of(self)
    }
}

row_table!(ComplexVectors, ComplexVector);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magnitude_phase_becomes_real_imaginary() {
        let (re, im) = Form::MagnitudePhase.re_im(
            [2.0, 0.0, 1.0, 0.0, 0.0, 0.0].map(Number::Double),
            [90.0, 0.0, 180.0, 0.0, 0.0, 0.0].map(Number::Double),
        );
        let (re, im) = (re.map(|n| n.value()), im.map(|n| n.value()));
        assert!(re[0].abs() < 1e-15 && (im[0] - 2.0).abs() < 1e-15);
        assert!((re[2] + 1.0).abs() < 1e-15 && im[2].abs() < 1e-15);
        assert_eq!(
            complex_eigenvalue("      COMPLEX EIGENVALUE =  0.000000E+00, -4.633926E-01"),
            Some([0.0, -4.633926E-01])
        );
    }
}
