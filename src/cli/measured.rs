//! `isoverify parse FILE.uff [--json]`: measured curves (UFF 58/58b with 1858 qualifiers).

use super::{Outcome, to_json};
use crate::error::Result;
use crate::testdata::{CurveJson, Qualifiers, read_file};
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

#[derive(Serialize)]
struct Out<'a> {
    file: String,
    curves: Vec<CurveJson<'a>>,
    /// Datasets 1858 no dataset 58 followed.
    qualifiers: &'a [Qualifiers],
    warnings: &'a [String],
}

pub fn run(file: &Path, json: bool) -> Result<Outcome> {
    let m = read_file(file)?;
    let stdout = if json {
        to_json(&Out {
            file: file.display().to_string(),
            curves: m.curves.iter().map(|c| c.json()).collect(),
            qualifiers: &m.qualifiers,
            warnings: &m.warnings,
        })
    } else {
        let mut s = format!(
            "{}: {} curve(s)\n\n  record  function          node  dir   ref  dir  points  ordinate unit         RMS\n",
            file.display(),
            m.curves.len()
        );
        for c in &m.curves {
            let _ = writeln!(
                s,
                "  {:>6}  {:<16} {:>5} {:>4} {:>5} {:>4} {:>7}  {:<20} {}",
                c.record,
                c.function(),
                c.response_node,
                c.response_direction,
                c.reference_node,
                c.reference_direction,
                c.abscissa.len(),
                c.ordinate_unit,
                c.rms.map_or("-".into(), |r| format!("{r:.6e}"))
            );
        }
        if !m.qualifiers.is_empty() {
            let _ = writeln!(
                s,
                "\n  {} dataset(s) 1858 without a dataset 58 after them",
                m.qualifiers.len()
            );
        }
        s
    };
    Ok(Outcome::ok(stdout, m.warnings.clone()))
}
