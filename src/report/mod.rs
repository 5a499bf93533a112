//! Rendering results for people: console tables and the reports. Every report builds one
//! [`document::Document`], which one renderer per format writes (`markdown.rs`, `html.rs`).

pub mod console;
pub mod document;
mod html;
pub mod json;
pub mod junit;
mod markdown;
pub mod number;
pub mod optimise;
pub mod optimise_plots;
pub mod plots;
pub mod shock;
mod shock_verification;
pub mod shown;
pub mod tables;
pub(crate) mod ticks;
pub mod title_block;
pub mod uncertainty;
mod verification;

use crate::compare::Comparison;
use crate::error::{Error, Result};
use crate::files::write_atomic;
use crate::model::Model;
use crate::solve::Modes;
use json::{ComparisonJson, summary, to_json};
use plots::Plot;
use std::path::{Path, PathBuf};

/// Everything the verification report shows.
pub struct Report<'a> {
    pub model: &'a Model,
    pub native: &'a Modes,
    pub comparison: &'a Comparison,
    /// The command line that produced the report, for provenance.
    pub command: &'a str,
    pub plots: Vec<Plot>,
}

/// Renders the verification report (`report.md`, `report.html`, `comparison.json`, the plots),
/// its title block from `document` or the case folder's `document.toml`, in memory, then writes it into `dir`; returns the files written. An error before writing
/// leaves nothing behind, and an error while writing removes what this call wrote.
pub fn write_report(
    dir: &Path,
    model: &Model,
    native: &Modes,
    comparison: &Comparison,
    command: &str,
    document: Option<&Path>,
) -> Result<Vec<PathBuf>> {
    let json = to_json(&ComparisonJson {
        model: summary(model),
        comparison,
    });
    let report = Report {
        model,
        native,
        comparison,
        command,
        plots: plots::plots(model, native, comparison)?,
    };
    let title_block = title_block::TitleBlock::beside(&model.source.path, document)?;
    let document = verification::document(report, title_block);
    let files = document.files(
        "report",
        vec![("comparison.json".into(), json.into_bytes())],
    );
    write_files(dir, files)
}

/// Writes named files into `dir` (created if needed), each atomically; an error while writing
/// removes what this call wrote. Returns the paths written.
pub(crate) fn write_files(dir: &Path, files: Vec<(String, Vec<u8>)>) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let mut written = Vec::new();
    for (name, bytes) in files {
        let path = dir.join(name);
        if let Err(e) = write_atomic(&path, &bytes) {
            for w in &written {
                let _ = std::fs::remove_file(w);
            }
            return Err(e);
        }
        written.push(path);
    }
    Ok(written)
}
