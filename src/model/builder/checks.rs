//! The checks on single values that every part of the model file goes through, each naming the
//! key it refuses.

use super::Builder;
use crate::error::{Error, Result};
use nalgebra::Vector3;
use std::path::{Path, PathBuf};

/// A two-column CSV table as read: its path and its rows, each with its line.
pub(super) struct PairsTable {
    pub path: PathBuf,
    pub rows: Vec<(usize, [f64; 2])>,
}

impl Builder<'_> {
    pub(super) fn err(&self, key: impl Into<String>, message: impl Into<String>) -> Error {
        Error::model(self.file, key, message)
    }

    pub(super) fn finite(&self, key: &str, v: f64) -> Result<f64> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(key, format!("expected a finite number, found {v}")))
        }
    }

    /// An optional key: absent stays None, given must be > 0.
    pub(super) fn optional_positive(&self, key: &str, v: Option<f64>) -> Result<Option<f64>> {
        v.map(|v| self.positive(key, v)).transpose()
    }

    pub(super) fn positive(&self, key: &str, v: f64) -> Result<f64> {
        let v = self.finite(key, v)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("expected a number > 0, found {v}")))
        }
    }

    pub(super) fn non_negative(&self, key: &str, v: f64) -> Result<f64> {
        let v = self.finite(key, v)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("expected a number ≥ 0, found {v}")))
        }
    }

    pub(super) fn vector(&self, key: &str, v: [f64; 3]) -> Result<Vector3<f64>> {
        for (i, c) in v.iter().enumerate() {
            self.finite(&format!("{key}[{i}]"), *c)?;
        }
        Ok(Vector3::from(v))
    }

    pub(super) fn unit_vector(&self, key: &str, v: [f64; 3]) -> Result<Vector3<f64>> {
        let v = self.vector(key, v)?;
        let n = v.norm();
        if n <= f64::MIN_POSITIVE || !n.is_finite() {
            return Err(self.err(key, "expected a direction, found a zero-length vector"));
        }
        Ok(v / n)
    }

    /// A file the model names (a CSV table), relative to the model file; recorded as an input.
    pub(super) fn relative(&self, name: &str) -> PathBuf {
        self.inputs.borrow_mut().push(name.to_string());
        self.file.parent().unwrap_or(Path::new(".")).join(name)
    }

    /// The rows of a two-column CSV table the model names (`#` comments, a header line of words
    /// allowed before the first row), each with its line; a row that is not two finite numbers is
    /// refused naming the file, its line and `expected` ("time in s, acceleration").
    pub(super) fn pairs_csv(&self, key: &str, name: &str, expected: &str) -> Result<PairsTable> {
        let path = self.relative(name);
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_path(&path)
            .map_err(|e| self.err(key, format!("cannot read {}: {e}", path.display())))?;
        let mut rows = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| self.err(key, format!("{}: {e}", path.display())))?;
            let line = record.position().map_or(0, |p| p.line() as usize);
            let pair: Vec<Option<f64>> = record.iter().map(|s| s.parse::<f64>().ok()).collect();
            match pair.as_slice() {
                [Some(a), Some(b)] if a.is_finite() && b.is_finite() => rows.push((line, [*a, *b])),
                [None, None] if rows.is_empty() => {}
                _ => {
                    return Err(Error::model(
                        &path,
                        format!("line {line}"),
                        format!("expected two finite numbers: {expected}"),
                    ));
                }
            }
        }
        Ok(PairsTable { path, rows })
    }

    pub(super) fn name(&self, key: &str, name: &str) -> Result<String> {
        let ok = !name.is_empty()
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c));
        if ok {
            Ok(name.to_string())
        } else {
            Err(self.err(
                key,
                format!("expected a name of letters, digits, '-', '_' or '.', found \"{name}\""),
            ))
        }
    }
}
