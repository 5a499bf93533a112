//! Measured data from a shaker test: Universal File Format datasets 58/58b/1858 ([`uff`]) and the
//! CSV a shaker controller exports ([`csv`]), read into [`Curve`]s with their units, which
//! `units` turns into the model's. `write` goes the other way: native predictions as UFF 58.

pub mod csv;
pub mod uff;
pub mod units;
pub mod write;

use crate::error::{Error, Result};
use serde::Serialize;
use std::path::Path;

/// Real or complex ordinates (complex as `[re, im]`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Values {
    Real(Vec<f64>),
    Complex(Vec<[f64; 2]>),
}

impl Default for Values {
    fn default() -> Self {
        Values::Real(Vec::new())
    }
}

impl Values {
    pub fn len(&self) -> usize {
        match self {
            Values::Real(v) => v.len(),
            Values::Complex(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// |value| at each point (the real value itself for a real curve).
    pub fn magnitudes(&self) -> Vec<f64> {
        match self {
            Values::Real(v) => v.clone(),
            Values::Complex(v) => v.iter().map(|[re, im]| re.hypot(*im)).collect(),
        }
    }

    /// The real parts (a PSD stored as complex carries zero imaginary parts).
    pub fn real_parts(&self) -> Vec<f64> {
        match self {
            Values::Real(v) => v.clone(),
            Values::Complex(v) => v.iter().map(|c| c[0]).collect(),
        }
    }
}

/// Dataset 1858: how the function of the next dataset 58 was measured.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Qualifiers {
    /// 0 not octave, 1 full, 3 third, 12 twelfth octave.
    pub octave_format: i64,
    pub measurement_run: i64,
    /// 0 none, 1 A, 2 B, 3 C, 4 D weighting.
    pub weighting: i64,
    /// 0 none, 1 Hanning narrow, 2 Hanning broad, 3 flattop, 4 exponential, 5 impact, …
    pub window: i64,
    /// 0 unknown, 1 half-peak, 2 peak, 3 RMS.
    pub amplitude_units: i64,
    /// 0 unknown, 1 units², 2 units²/Hz (a PSD), 3 units²·s/Hz (an ESD).
    pub normalization: i64,
    pub exponential_window_damping: f64,
    /// Record 6: response and reference direction labels.
    pub directions: String,
}

/// One measured function: a UFF dataset 58 or a CSV column.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Curve {
    /// 1-based position in its file.
    pub record: usize,
    /// Line the curve's header starts on (UFF) or its CSV column number.
    pub line: usize,
    /// ID line 1 (UFF) or the column name (CSV).
    pub name: String,
    pub ids: Vec<String>,
    /// UFF function type: 1 time, 2 auto spectrum, 4 FRF, 5 transmissibility, 9 PSD, 12 spectrum …
    pub function_type: i64,
    pub response_entity: String,
    pub response_node: i64,
    /// ±1..±3 translations, ±4..±6 rotations, 0 scalar.
    pub response_direction: i64,
    pub reference_entity: String,
    pub reference_node: i64,
    pub reference_direction: i64,
    /// 2 real single, 4 real double, 5 complex single, 6 complex double.
    pub ordinate_data_type: i64,
    /// N of record 7.
    pub points: usize,
    pub even: bool,
    pub abscissa_min: f64,
    pub abscissa_increment: f64,
    /// Specific data type of the abscissa (17 time, 18 frequency).
    pub abscissa_type: i64,
    pub abscissa_unit: String,
    /// Specific data type of the ordinate (12 acceleration, 11 velocity, 8 displacement …).
    pub ordinate_type: i64,
    pub ordinate_label: String,
    pub ordinate_unit: String,
    pub denominator_unit: String,
    pub qualifiers: Option<Qualifiers>,
    /// Frequencies or times.
    pub abscissa: Vec<f64>,
    pub values: Values,
    /// sqrt(∫S df) by the trapezoid rule over the curve's own lines, for a PSD.
    pub rms: Option<f64>,
}

impl Curve {
    fn complex(&self) -> bool {
        matches!(self.ordinate_data_type, 5 | 6)
    }

    /// Words per point in record 12: x (uneven only), then re (and im).
    fn words_per_point(&self) -> usize {
        usize::from(!self.even) + if self.complex() { 2 } else { 1 }
    }

    fn word_size(&self) -> usize {
        if matches!(self.ordinate_data_type, 2 | 5) {
            4
        } else {
            8
        }
    }

    /// Splits record 12's words into abscissa and values; fewer than N points is a warning.
    fn set_words(&mut self, words: &[f64], warnings: &mut Vec<String>) {
        let per = self.words_per_point();
        let n = words.len() / per;
        if n < self.points {
            warnings.push(format!(
                "record {} `{}`: {n} of {} points read, the rest is missing",
                self.record.max(1),
                self.name,
                self.points
            ));
        }
        let points = words.chunks_exact(per);
        self.abscissa = if self.even {
            (0..n)
                .map(|i| self.abscissa_min + i as f64 * self.abscissa_increment)
                .collect()
        } else {
            points.clone().map(|p| p[0]).collect()
        };
        let first = usize::from(!self.even);
        self.values = if self.complex() {
            Values::Complex(points.map(|p| [p[first], p[first + 1]]).collect())
        } else {
            Values::Real(points.map(|p| p[first]).collect())
        };
    }

    /// A power spectral density: type 9, or an auto spectrum/spectrum normalised to units²/Hz
    /// (dataset 1858, or a `/Hz` units label when there is no 1858).
    pub fn is_psd(&self) -> bool {
        let per_hz = self
            .ordinate_unit
            .trim()
            .to_ascii_lowercase()
            .ends_with("/hz");
        match self.function_type {
            9 => true,
            2 | 12 => match &self.qualifiers {
                Some(q) if q.normalization != 0 => q.normalization == 2,
                _ => per_hz,
            },
            _ => false,
        }
    }

    pub fn is_time(&self) -> bool {
        self.function_type == 1 || self.abscissa_type == 17
    }

    /// The function's name as the JSON gives it.
    pub fn function(&self) -> String {
        if self.is_psd() {
            return "psd".into();
        }
        match self.function_type {
            0 => "general",
            1 => "time",
            2 => "auto_spectrum",
            3 => "cross_spectrum",
            4 => "frf",
            5 => "transmissibility",
            6 => "coherence",
            12 => "spectrum",
            t => return format!("type {t}"),
        }
        .into()
    }

    /// Derived figures once the data is in: the RMS of a PSD.
    fn finish(&mut self) {
        self.rms = self.is_psd().then(|| {
            crate::solve::random::trapezoid(&self.abscissa, &self.values.real_parts()).sqrt()
        });
    }
}

/// A curve as `parse --json` prints it.
#[derive(Serialize)]
pub struct CurveJson<'a> {
    record: usize,
    name: &'a str,
    function: String,
    function_type: i64,
    response_node: i64,
    response_direction: i64,
    reference_node: i64,
    reference_direction: i64,
    abscissa_unit: &'a str,
    ordinate_unit: &'a str,
    points: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    qualifiers: Option<&'a Qualifiers>,
    #[serde(skip_serializing_if = "Option::is_none")]
    frequencies: Option<&'a [f64]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    times: Option<&'a [f64]>,
    values: &'a Values,
    #[serde(skip_serializing_if = "Option::is_none")]
    rms: Option<f64>,
}

impl Curve {
    pub fn json(&self) -> CurveJson<'_> {
        let time = self.is_time();
        CurveJson {
            record: self.record,
            name: &self.name,
            function: self.function(),
            function_type: self.function_type,
            response_node: self.response_node,
            response_direction: self.response_direction,
            reference_node: self.reference_node,
            reference_direction: self.reference_direction,
            abscissa_unit: &self.abscissa_unit,
            ordinate_unit: &self.ordinate_unit,
            points: self.abscissa.len(),
            qualifiers: self.qualifiers.as_ref(),
            frequencies: (!time).then_some(&self.abscissa[..]),
            times: time.then_some(&self.abscissa[..]),
            values: &self.values,
            rms: self.rms,
        }
    }
}

/// Everything read from one measured-data file.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MeasuredFile {
    pub curves: Vec<Curve>,
    /// Datasets 1858 that no dataset 58 followed.
    pub qualifiers: Vec<Qualifiers>,
    /// What was skipped or is missing (truncated data, a wrong byte count …).
    pub warnings: Vec<String>,
}

/// True when `path` is a measured-data file this module reads: a `.uff`/`.unv` extension or
/// content that starts with a UFF `-1` line.
pub fn is_measured_file(path: &Path) -> bool {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    if matches!(ext.as_deref(), Some("uff" | "unv")) {
        return true;
    }
    // The first 4 KiB decide; a large f06 is not read whole just to be told apart.
    let mut head = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| std::io::Read::read_to_end(&mut std::io::Read::take(f, 4096), &mut head))
        .is_ok_and(|_| uff::looks_like_uff(&head))
}

/// Reads a UFF (by content) or a CSV file of measured curves.
pub fn read_file(path: &Path) -> Result<MeasuredFile> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    if uff::looks_like_uff(&bytes) {
        uff::parse(&bytes, path)
    } else {
        csv::parse(&bytes, path)
    }
}
