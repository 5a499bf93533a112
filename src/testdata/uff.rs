//! Universal File Format datasets 58 (ASCII), 58b (binary) and 1858 (qualifiers), SPEC §14.
//!
//! A dataset runs from a `-1` line to the next. The reader keeps to the traps real files carry:
//! header lines ending in CR/LF, padded `-1` lines, Latin-1 or UTF-8 labels, fixed-width fields
//! that touch (with a whitespace fallback), a writer's padding after the last value, a 58b byte
//! count that does not match N × values per point × word size (pyuff ≤ 2.5.7), a CR/LF before the
//! closing `-1`, and data cut short — read as far as it goes, with a warning saying what is
//! missing. A header that cannot be read is an error naming its line.

use super::{Curve, MeasuredFile, Qualifiers};
use crate::error::{Error, Result};
use std::path::Path;

/// `dataset 55 (data at nodes)`: a dataset number with what the common ones hold.
fn dataset_name(number: &str) -> String {
    let what = match number {
        "15" => Some("nodes"),
        "55" => Some("data at nodes"),
        "82" => Some("trace lines"),
        "151" => Some("header"),
        "164" => Some("units"),
        "2411" => Some("nodes"),
        "2412" => Some("elements"),
        "2414" => Some("analysis data"),
        _ => None,
    };
    match (number, what) {
        ("", _) => "a dataset without a number".into(),
        (n, Some(what)) => format!("dataset {n} ({what})"),
        (n, None) => format!("dataset {n}"),
    }
}

/// True when the first non-blank line of `bytes` is a `-1` delimiter.
pub fn looks_like_uff(bytes: &[u8]) -> bool {
    lines(bytes)
        .map(|(_, l)| l)
        .find(|l| !l.iter().all(u8::is_ascii_whitespace))
        .is_some_and(is_delimiter)
}

/// Every dataset 58/58b/1858 of a UFF file; other dataset types are skipped with a warning.
pub fn parse(bytes: &[u8], file: &Path) -> Result<MeasuredFile> {
    let mut out = MeasuredFile::default();
    let mut reader = Reader {
        bytes,
        pos: 0,
        line: 0,
        file,
    };
    let mut pending: Option<Qualifiers> = None;
    // The other dataset types met, for the error when there is nothing to read.
    let mut skipped: Vec<String> = Vec::new();
    while let Some(start_line) = reader.next_delimiter() {
        let Some(id) = reader.next_line() else {
            out.warnings
                .push(format!("line {start_line}: a `-1` with nothing after it"));
            break;
        };
        let id_text = text(id);
        let kind = id_text.trim();
        let number: String = kind.chars().take_while(char::is_ascii_digit).collect();
        match number.as_str() {
            "58" => {
                let binary = kind[2..].trim_start().starts_with(['b', 'B']);
                let curve_line = reader.line;
                let mut curve = if binary {
                    reader.binary_58(&id_text, &mut out.warnings)?
                } else {
                    reader.ascii_58(&mut out.warnings)?
                };
                curve.record = out.curves.len() + 1;
                curve.line = curve_line;
                curve.qualifiers = pending.take();
                curve.finish();
                out.curves.push(curve);
            }
            "1858" => {
                if let Some(q) = pending.replace(reader.dataset_1858()?) {
                    out.qualifiers.push(q);
                }
            }
            _ => {
                out.warnings.push(format!(
                    "line {}: dataset {kind} skipped (only 58, 58b and 1858 are read)",
                    reader.line
                ));
                if !skipped.contains(&number) {
                    skipped.push(number);
                }
                reader.skip_to_delimiter();
            }
        }
    }
    out.qualifiers.extend(pending);
    if out.curves.is_empty() && out.qualifiers.is_empty() {
        let message = if skipped.is_empty() {
            "no dataset 58, 58b or 1858 found (a UFF dataset starts with a `    -1` line)".into()
        } else {
            let held: Vec<String> = skipped.iter().map(|n| dataset_name(n)).collect();
            format!(
                "a UFF without measured functions: it holds {}, and no dataset 58, 58b or 1858 \
                 (function at a node), which is what is read",
                held.join(", ")
            )
        };
        return Err(Error::Parse {
            file: file.to_path_buf(),
            message,
        });
    }
    Ok(out)
}

/// Lines of `bytes` with their 1-based numbers, without the LF and a CR before it.
fn lines(bytes: &[u8]) -> impl Iterator<Item = (usize, &[u8])> {
    bytes
        .split(|b| *b == b'\n')
        .map(|l| l.strip_suffix(b"\r").unwrap_or(l))
        .enumerate()
        .map(|(i, l)| (i + 1, l))
}

/// `-1` alone on a line, however padded.
fn is_delimiter(line: &[u8]) -> bool {
    line.trim_ascii() == b"-1"
}

/// Labels are UTF-8 or Latin-1 (`²` = 0xB2); every Latin-1 byte is its own code point.
fn text(bytes: &[u8]) -> String {
    match std::str::from_utf8(bytes) {
        Ok(s) => s.to_string(),
        Err(_) => bytes.iter().map(|&b| char::from(b)).collect(),
    }
}

/// Characters `from..to` of a line (fewer when the line is short).
fn field(line: &str, from: usize, to: usize) -> &str {
    let start = line.char_indices().nth(from).map_or(line.len(), |(i, _)| i);
    let end = line.char_indices().nth(to).map_or(line.len(), |(i, _)| i);
    &line[start..end]
}

/// A Fortran real: `1.0E+00`, `1.0e+00`, `1.0D+00`, `-.5`.
fn real(s: &str) -> Option<f64> {
    let s = s.trim();
    if s.is_empty() {
        return None;
    }
    s.replace(['D', 'd'], "E")
        .parse()
        .ok()
        .filter(|v: &f64| !v.is_nan() || s.contains("NaN"))
}

/// Fixed-width fields of `widths`, or whitespace-separated tokens when a fixed field does not read.
fn split_fixed(line: &str, widths: &[usize]) -> Vec<String> {
    let mut out = Vec::new();
    let mut at = 0;
    for w in widths {
        out.push(field(line, at, at + w).trim().to_string());
        at += w;
    }
    out
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
    /// Number of the last line read (1-based).
    line: usize,
    file: &'a Path,
}

impl<'a> Reader<'a> {
    fn error(&self, message: impl Into<String>) -> Error {
        Error::Parse {
            file: self.file.to_path_buf(),
            message: format!("line {}: {}", self.line, message.into()),
        }
    }

    /// The next line without its line end, or None at the end of the bytes.
    fn next_line(&mut self) -> Option<&'a [u8]> {
        if self.pos >= self.bytes.len() {
            return None;
        }
        let rest = &self.bytes[self.pos..];
        let len = rest.iter().position(|b| *b == b'\n');
        let line = &rest[..len.unwrap_or(rest.len())];
        self.pos += len.map_or(rest.len(), |n| n + 1);
        self.line += 1;
        Some(line.strip_suffix(b"\r").unwrap_or(line))
    }

    /// Moves past the next `-1` line and returns its number.
    fn next_delimiter(&mut self) -> Option<usize> {
        while let Some(line) = self.next_line() {
            if is_delimiter(line) {
                return Some(self.line);
            }
        }
        None
    }

    /// Skips a dataset's body up to and including its closing `-1`.
    fn skip_to_delimiter(&mut self) {
        let _ = self.next_delimiter();
    }

    /// The next header line of a dataset; a `-1` or the end of the file here is an error.
    fn header_line(&mut self, what: &str) -> Result<String> {
        match self.next_line() {
            Some(l) if !is_delimiter(l) => Ok(text(l)),
            _ => Err(self.error(format!("the dataset ends before {what}"))),
        }
    }

    /// Records 1–11 of a dataset 58: IDs, then records 6–11 into `curve`.
    fn header_58(&mut self) -> Result<Curve> {
        let mut curve = Curve::default();
        let mut ids = Vec::new();
        for i in 1..=5 {
            ids.push(
                self.header_line(&format!("record {i} (ID line {i})"))?
                    .trim_end()
                    .to_string(),
            );
        }
        curve.name = ids[0].clone();
        curve.ids = ids;
        let r6 = self.header_line("record 6 (function type and DOF)")?;
        let f = split_fixed(&r6, &[5, 10, 5, 10, 11, 10, 4, 11, 10, 4]);
        let int = |s: &str, what: &str, reader: &Self| -> Result<i64> {
            if s.is_empty() {
                return Ok(0);
            }
            s.parse().map_err(|_| {
                reader.error(format!(
                    "record 6: {what}: expected an integer, found `{s}`"
                ))
            })
        };
        curve.function_type = int(&f[0], "function type", self)?;
        curve.response_entity = f[4].clone();
        curve.response_node = int(&f[5], "response node", self)?;
        curve.response_direction = int(&f[6], "response direction", self)?;
        curve.reference_entity = f[7].clone();
        curve.reference_node = int(&f[8], "reference node", self)?;
        curve.reference_direction = int(&f[9], "reference direction", self)?;

        let r7 = self.header_line("record 7 (data form)")?;
        let mut f = split_fixed(&r7, &[10, 10, 10, 13, 13, 13]);
        if f.iter().any(|s| s.is_empty() || real(s).is_none()) {
            f = r7.split_whitespace().map(str::to_string).collect();
        }
        let number = |i: usize, what: &str| -> Result<f64> {
            f.get(i)
                .and_then(|s| real(s))
                .ok_or_else(|| self.error(format!("record 7: {what}: expected a number")))
        };
        let as_int = |v: f64, what: &str| -> Result<i64> {
            if v.fract() == 0.0 && v.abs() < 1e12 {
                Ok(v as i64)
            } else {
                Err(self.error(format!("record 7: {what}: expected an integer, found {v}")))
            }
        };
        curve.ordinate_data_type = as_int(number(0, "ordinate data type")?, "ordinate data type")?;
        let n = as_int(number(1, "number of points")?, "number of points")?;
        if !(0..=100_000_000).contains(&n) {
            return Err(self.error(format!("record 7: number of points {n} out of range")));
        }
        curve.points = n as usize;
        curve.even = match as_int(number(2, "abscissa spacing")?, "abscissa spacing")? {
            0 => false,
            1 => true,
            s => {
                return Err(self.error(format!(
                    "record 7: abscissa spacing: expected 0 (uneven) or 1 (even), found {s}"
                )));
            }
        };
        curve.abscissa_min = number(3, "abscissa minimum").unwrap_or(0.0);
        curve.abscissa_increment = number(4, "abscissa increment").unwrap_or(0.0);
        if !matches!(curve.ordinate_data_type, 2 | 4 | 5 | 6) {
            return Err(self.error(format!(
                "record 7: ordinate data type {}: expected 2 (real single), 4 (real double), 5 (complex single) or 6 (complex double)",
                curve.ordinate_data_type
            )));
        }
        let mut units = Vec::new();
        for (record, axis) in [
            (8, "abscissa"),
            (9, "ordinate numerator"),
            (10, "ordinate denominator"),
            (11, "z axis"),
        ] {
            let r = self.header_line(&format!("record {record} ({axis})"))?;
            let f = split_fixed(&r, &[10, 5, 5, 5, 21, 21]);
            units.push((f[0].parse::<i64>().unwrap_or(0), f[4].clone(), f[5].clone()));
        }
        curve.abscissa_type = units[0].0;
        curve.abscissa_unit = units[0].2.clone();
        curve.ordinate_type = units[1].0;
        curve.ordinate_label = units[1].1.clone();
        curve.ordinate_unit = units[1].2.clone();
        curve.denominator_unit = units[2].2.clone();
        Ok(curve)
    }

    /// An ASCII dataset 58: record 12 in the widths its data form implies.
    fn ascii_58(&mut self, warnings: &mut Vec<String>) -> Result<Curve> {
        let mut curve = self.header_58()?;
        let widths: &[usize] = match (curve.ordinate_data_type, curve.even) {
            (2 | 5, _) => &[13; 6],
            (4, true) | (6, true) => &[20; 4],
            (4, false) => &[13, 20, 13, 20],
            _ => &[13, 20, 20],
        };
        let wanted = curve.points * curve.words_per_point();
        // A corrupted N must not reserve gigabytes before the data says how much there is.
        let mut words = Vec::with_capacity(wanted.min(1 << 16));
        let mut closed = false;
        while let Some(line) = self.next_line() {
            if is_delimiter(line) {
                closed = true;
                break;
            }
            let line = text(line);
            let fixed: Vec<String> = split_fixed(&line, widths);
            let mut values: Vec<f64> = fixed
                .iter()
                .filter(|s| !s.is_empty())
                .filter_map(|s| real(s))
                .collect();
            if values.len() != fixed.iter().filter(|s| !s.is_empty()).count()
                || line.chars().count() > widths.iter().sum::<usize>() + 1
            {
                // Fields that did not slice cleanly: fall back to whitespace tokens.
                let tokens: Vec<&str> = line.split_whitespace().collect();
                values = Vec::new();
                for t in tokens {
                    match real(t) {
                        Some(v) => values.push(v),
                        None => {
                            return Err(
                                self.error(format!("record 12: expected a number, found `{t}`"))
                            );
                        }
                    }
                }
            }
            words.extend(values);
        }
        if !closed {
            warnings.push(format!(
                "record {} (`{}`): the file ends before the closing `-1`",
                "12", curve.name
            ));
        }
        if words.len() > wanted {
            // Writers pad the last line; anything past N points is not data.
            words.truncate(wanted);
        }
        curve.set_words(&words, warnings);
        Ok(curve)
    }

    /// A binary dataset 58b: the ID line's byte order, float format and byte count, the ASCII
    /// header, then exactly N × words per point × word size bytes.
    fn binary_58(&mut self, id: &str, warnings: &mut Vec<String>) -> Result<Curve> {
        // Format(I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12)
        let f = split_fixed(id, &[6, 1, 6, 6, 12, 12]);
        let byte_order = f[2].parse::<i64>().unwrap_or(1);
        if !matches!(byte_order, 1 | 2) {
            return Err(self.error(format!(
                "58b byte order: expected 1 (little endian) or 2 (big endian), found {byte_order}"
            )));
        }
        let float_format = f[3].parse::<i64>().unwrap_or(2);
        if float_format != 2 {
            return Err(self.error(format!(
                "58b floating-point format {float_format}: only 2 (IEEE 754) is read"
            )));
        }
        let header_lines = f[4].parse::<usize>().unwrap_or(11);
        let stated_bytes = f[5].parse::<usize>().ok();
        let mut curve = self.header_58()?;
        // Any further header lines a writer announced (records beyond 11).
        for _ in 11..header_lines.min(64) {
            self.header_line("the announced ASCII header lines")?;
        }
        let word = curve.word_size();
        let expected = curve.points * curve.words_per_point() * word;
        if let Some(stated) = stated_bytes
            && stated != expected
        {
            warnings.push(format!(
                "`{}`: the 58b header gives {stated} data bytes, but {} points of this data form take {expected}; read {expected}",
                curve.name, curve.points
            ));
        }
        let available = self.bytes.len() - self.pos;
        let take = expected.min(available);
        let block = &self.bytes[self.pos..self.pos + take];
        self.pos += take;
        self.line += block.iter().filter(|b| **b == b'\n').count();
        let words: Vec<f64> = block
            .chunks_exact(word)
            .map(|c| match (word, byte_order) {
                (4, 1) => f64::from(f32::from_le_bytes([c[0], c[1], c[2], c[3]])),
                (4, _) => f64::from(f32::from_be_bytes([c[0], c[1], c[2], c[3]])),
                (_, 1) => f64::from_le_bytes(std::array::from_fn(|i| c[i])),
                _ => f64::from_be_bytes(std::array::from_fn(|i| c[i])),
            })
            .collect();
        if take < expected {
            warnings.push(format!(
                "`{}`: the binary block is cut short ({take} of {expected} bytes)",
                curve.name
            ));
        } else {
            // The closing `-1`, possibly after a CR/LF some exporters put first.
            let rest = &self.bytes[self.pos..];
            let skip = rest
                .iter()
                .take_while(|b| matches!(b, b'\r' | b'\n'))
                .count();
            let after = &rest[skip..];
            let line_len = after
                .iter()
                .position(|b| *b == b'\n')
                .unwrap_or(after.len());
            if is_delimiter(
                after[..line_len]
                    .strip_suffix(b"\r")
                    .unwrap_or(&after[..line_len]),
            ) {
                self.line += rest[..skip].iter().filter(|b| **b == b'\n').count();
                self.pos += skip;
                let _ = self.next_line();
            } else {
                warnings.push(format!(
                    "`{}`: no closing `-1` after the {expected} data bytes",
                    curve.name
                ));
                self.skip_to_delimiter();
            }
        }
        curve.set_words(&words, warnings);
        Ok(curve)
    }

    /// Dataset 1858: the qualifiers of the dataset 58 that follows (window, normalisation).
    fn dataset_1858(&mut self) -> Result<Qualifiers> {
        let r1 = self.header_line("record 1 of dataset 1858")?;
        let r2 = self.header_line("record 2 of dataset 1858")?;
        let ints = |s: &str| -> Vec<i64> {
            s.split_whitespace()
                .map(|t| t.parse().unwrap_or(0))
                .collect()
        };
        let (r1, r2) = (ints(&r1), ints(&r2));
        let at = |v: &[i64], i: usize| v.get(i).copied().unwrap_or(0);
        let mut reals = Vec::new();
        let mut labels = Vec::new();
        while let Some(line) = self.next_line() {
            if is_delimiter(line) {
                break;
            }
            let line = text(line);
            if reals.len() < 15 {
                reals.extend(line.split_whitespace().filter_map(real));
            } else {
                labels.push(line.trim().to_string());
            }
        }
        Ok(Qualifiers {
            octave_format: at(&r1, 1),
            measurement_run: at(&r1, 2),
            weighting: at(&r2, 0),
            window: at(&r2, 1),
            amplitude_units: at(&r2, 2),
            normalization: at(&r2, 3),
            exponential_window_damping: reals.get(9).copied().unwrap_or(0.0),
            directions: labels.first().cloned().unwrap_or_default(),
        })
    }
}
