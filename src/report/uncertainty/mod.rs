//! The uncertainty report: `report.md` and `report.html` (one format a file, behind one trait)
//! with the statistics, the exceedance table, histograms of the key outputs and, for a Sobol
//! study, tornado charts of the total indices.

mod markdown;
mod plots;

use super::html::page;
use super::plots::Plot;
use crate::error::Result;
use crate::model::Model;
use crate::uncertainty::{Results, Study};
use std::path::{Path, PathBuf};

/// Histograms drawn at most: the key outputs (those with limits first), not all of them.
const MAX_HISTOGRAMS: usize = 12;

/// Everything a format renders.
pub struct Section<'a> {
    pub model: &'a Model,
    pub study: &'a Study,
    pub results: &'a Results,
    /// Indices of the outputs that get a histogram, in order.
    pub key_outputs: Vec<usize>,
    pub plots: Vec<Plot>,
}

trait SectionFormat {
    fn file_name(&self) -> &'static str;
    fn render(&self, section: &Section) -> Vec<u8>;
}

struct Markdown;
struct Html;

impl SectionFormat for Markdown {
    fn file_name(&self) -> &'static str {
        "report.md"
    }
    fn render(&self, s: &Section) -> Vec<u8> {
        markdown::markdown(s).into_bytes()
    }
}

impl SectionFormat for Html {
    fn file_name(&self) -> &'static str {
        "report.html"
    }
    fn render(&self, s: &Section) -> Vec<u8> {
        let title = format!("Uncertainty: {}", s.model.title);
        page(&title, &markdown::markdown(s), &s.plots)
    }
}

/// The outputs named by a limit, then the others in order, up to [`MAX_HISTOGRAMS`].
fn key_outputs(study: &Study, results: &Results) -> Vec<usize> {
    let named = |name: &str| results.outputs.iter().position(|o| o.name == name);
    let mut keys: Vec<usize> = Vec::new();
    for i in study
        .limits
        .iter()
        .filter_map(|l| named(&l.output))
        .chain(0..results.outputs.len())
    {
        if !keys.contains(&i) && keys.len() < MAX_HISTOGRAMS {
            keys.push(i);
        }
    }
    keys
}

/// Renders everything in memory, then writes it into `dir`; returns the files written.
pub fn write(dir: &Path, model: &Model, study: &Study, results: &Results) -> Result<Vec<PathBuf>> {
    let key_outputs = key_outputs(study, results);
    let plots = plots::plots(study, results, &key_outputs)?;
    let section = Section {
        model,
        study,
        results,
        key_outputs,
        plots,
    };
    let formats: [&dyn SectionFormat; 2] = [&Markdown, &Html];
    let mut files: Vec<(String, Vec<u8>)> = formats
        .iter()
        .map(|f| (f.file_name().to_string(), f.render(&section)))
        .collect();
    files.extend(
        section
            .plots
            .iter()
            .map(|p| (p.file_name.clone(), p.png.clone())),
    );
    super::write_files(dir, files)
}
