//! Rendering results for people: console tables and the verification report. Report formats
//! follow one small trait, one file each, chosen by [`Format`], so a new format is one new file.

pub mod console;
pub(crate) mod html;
pub mod json;
pub mod junit;
mod markdown;
pub mod optimise;
pub mod optimise_plots;
pub mod plots;
pub mod shock;
pub mod tables;
mod ticks;
pub mod uncertainty;

use crate::compare::Comparison;
use crate::error::{Error, Result};
use crate::files::write_atomic;
use crate::model::Model;
use crate::solve::Modes;
use plots::Plot;
use std::path::{Path, PathBuf};

/// Everything a report format renders.
pub struct Report<'a> {
    pub model: &'a Model,
    pub native: &'a Modes,
    pub comparison: &'a Comparison,
    /// The command line that produced the report, for provenance.
    pub command: &'a str,
    pub plots: Vec<Plot>,
}

trait ReportFormat {
    fn file_name(&self) -> &'static str;
    fn render(&self, report: &Report) -> Result<Vec<u8>>;
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Markdown,
    Html,
    Json,
}

impl Format {
    pub const ALL: [Format; 3] = [Format::Markdown, Format::Html, Format::Json];

    fn writer(self) -> &'static dyn ReportFormat {
        match self {
            Format::Markdown => &markdown::Markdown,
            Format::Html => &html::Html,
            Format::Json => &json::Json,
        }
    }
}

/// Renders every format and plot in memory, then writes them into `dir`; returns the files
/// written. An error before writing leaves nothing behind, and an error while writing removes
/// what this call wrote.
pub fn write_report(
    dir: &Path,
    model: &Model,
    native: &Modes,
    comparison: &Comparison,
    command: &str,
) -> Result<Vec<PathBuf>> {
    let report = Report {
        model,
        native,
        comparison,
        command,
        plots: plots::plots(model, native, comparison)?,
    };
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    for format in Format::ALL {
        let w = format.writer();
        files.push((w.file_name().to_string(), w.render(&report)?));
    }
    files.extend(
        report
            .plots
            .iter()
            .map(|p| (p.file_name.clone(), p.png.clone())),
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
