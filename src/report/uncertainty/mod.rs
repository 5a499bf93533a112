//! The uncertainty report: `report.md` and `report.html` with the statistics, the exceedance
//! table, histograms of the key outputs and, for a Sobol study, tornado charts of the total
//! indices.

mod document;
mod plots;

use crate::error::Result;
use crate::model::Model;
use crate::report::shown::Shown;
use crate::report::title_block::TitleBlock;
use crate::uncertainty::{Results, Study};
use std::path::{Path, PathBuf};

/// Histograms drawn at most: the key outputs (those with limits first), not all of them.
const MAX_HISTOGRAMS: usize = 12;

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

/// How an output is shown, as [`crate::report::shown::named`] says.
fn output_unit(model: &Model, name: &str) -> Shown {
    match crate::solve::NamedResult::resolve(model, name) {
        Ok(result) => crate::report::shown::named(model, &result),
        // `frequency.tracked.N`: the nominal mode N followed by MAC, a frequency all the same.
        Err(_) if name.starts_with("frequency.") => Shown::plain("Hz"),
        Err(_) => Shown::plain(""),
    }
}

/// Renders everything in memory, then writes it into `dir`; returns the files written.
pub fn write(dir: &Path, model: &Model, study: &Study, results: &Results) -> Result<Vec<PathBuf>> {
    let key_outputs = key_outputs(study, results);
    let units: Vec<Shown> = results
        .outputs
        .iter()
        .map(|o| output_unit(model, &o.name))
        .collect();
    let plots = plots::plots(study, results, &key_outputs, &units)?;
    let title_block = TitleBlock::beside(&model.source.path, None)?;
    let document = document::document(
        model,
        study,
        results,
        &key_outputs,
        &units,
        plots,
        title_block,
    );
    super::write_files(dir, document.files("report", Vec::new()))
}
