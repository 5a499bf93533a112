//! Measured curves as a shaker controller exports them: a header row naming a frequency column
//! and value columns with their units in brackets — `Frequency [Hz],Control [g²/Hz],Ch2 [g²/Hz]`
//! or `(…)` — then one row per line. Each value column becomes one curve: a PSD when its unit is
//! per Hz, a transmissibility when it is a ratio, a spectrum otherwise. The harness's own
//! `random --psd-csv` files read the same way.

use super::{Curve, MeasuredFile, Values};
use crate::error::{Error, Result};
use std::path::Path;

/// "Control [g^2/Hz]" → ("Control", "g^2/Hz"); a name without a unit gives "".
fn name_and_unit(header: &str) -> (String, String) {
    let h = header.trim();
    for (open, close) in [('[', ']'), ('(', ')')] {
        if h.ends_with(close)
            && let Some(at) = h.find(open)
        {
            return (
                h[..at].trim().to_string(),
                h[at + 1..h.len() - 1].trim().to_string(),
            );
        }
    }
    (h.to_string(), String::new())
}

pub fn parse(bytes: &[u8], file: &Path) -> Result<MeasuredFile> {
    let error = |message: String| Error::Parse {
        file: file.to_path_buf(),
        message,
    };
    let text = match std::str::from_utf8(bytes) {
        Ok(s) => s.to_string(),
        Err(_) => bytes.iter().map(|&b| char::from(b)).collect(),
    };
    let mut reader = ::csv::ReaderBuilder::new()
        .flexible(true)
        .trim(::csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| error(format!("line 1: {e}")))?
        .clone();
    let columns: Vec<(String, String)> = headers.iter().map(name_and_unit).collect();
    let frequency = columns
        .iter()
        .position(|(n, u)| {
            let n = n.to_ascii_lowercase();
            n.starts_with("freq") || n == "frequency_hz" || (n.is_empty() && u == "Hz")
        })
        .ok_or_else(|| {
            error(
                "line 1: expected a header naming a frequency column (`Frequency [Hz]`) and value columns with units"
                    .into(),
            )
        })?;
    if columns.len() < 2 {
        return Err(error(
            "line 1: expected at least one value column beside the frequency".into(),
        ));
    }
    let mut data: Vec<Vec<f64>> = vec![Vec::new(); columns.len()];
    for (row, record) in reader.records().enumerate() {
        let line = row + 2;
        let record = record.map_err(|e| error(format!("line {line}: {e}")))?;
        if record.iter().all(str::is_empty) {
            continue;
        }
        if record.len() != columns.len() {
            return Err(error(format!(
                "line {line}: expected {} values, found {}",
                columns.len(),
                record.len()
            )));
        }
        for (i, cell) in record.iter().enumerate() {
            let v: f64 = cell.parse().map_err(|_| {
                error(format!(
                    "line {line}, column `{}`: expected a number, found `{cell}`",
                    headers.get(i).unwrap_or("")
                ))
            })?;
            data[i].push(v);
        }
    }
    let frequencies = data[frequency].clone();
    let (_, abscissa_unit) = &columns[frequency];
    let mut out = MeasuredFile::default();
    for (i, (name, unit)) in columns.iter().enumerate() {
        if i == frequency {
            continue;
        }
        let lower = unit.to_ascii_lowercase();
        let function_type = if lower.ends_with("/hz") {
            9
        } else if super::units::is_ratio(unit) {
            5
        } else {
            12
        };
        let mut curve = Curve {
            record: out.curves.len() + 1,
            line: i + 1,
            name: name.clone(),
            function_type,
            ordinate_data_type: 4,
            points: frequencies.len(),
            abscissa_type: 18,
            abscissa_unit: if abscissa_unit.is_empty() {
                "Hz".into()
            } else {
                abscissa_unit.clone()
            },
            ordinate_unit: unit.clone(),
            abscissa: frequencies.clone(),
            values: Values::Real(std::mem::take(&mut data[i])),
            ..Curve::default()
        };
        curve.finish();
        out.curves.push(curve);
    }
    Ok(out)
}
