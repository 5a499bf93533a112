//! The optimisation (and shock) report: the outcome in sentences, titled tables and the plots,
//! as one [`Document`]. The command assembles the rows; this file lays them out.

use super::document::{self, Block, Column, Document, Section, plots_section};
use super::plots::Plot;
use super::title_block::TitleBlock;
use super::write_files;
use crate::error::Result;
use std::path::{Path, PathBuf};

/// A titled table of the report.
pub struct Table {
    pub title: String,
    /// A sentence above the table.
    pub note: String,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

pub struct OptimiseReport {
    /// What the report is of: "Optimisation", "Shock".
    pub kind: &'static str,
    pub title: String,
    pub command: String,
    pub model_file: String,
    pub model_sha256: String,
    /// The outcome in sentences: converged or not, unmet constraints, evaluations.
    pub summary: Vec<String>,
    pub tables: Vec<Table>,
    pub plots: Vec<Plot>,
    pub title_block: TitleBlock,
}

impl OptimiseReport {
    pub fn document(&self) -> Document {
        let mut sections: Vec<Section> = self
            .tables
            .iter()
            .map(|t| {
                let mut blocks = Vec::new();
                if !t.note.is_empty() {
                    blocks.push(Block::Paragraph(t.note.clone()));
                }
                let columns = t.header.iter().map(|h| Column::text(h)).collect();
                blocks.push(Block::Table(document::Table::new(columns, t.rows.clone())));
                Section::new(t.title.clone(), blocks)
            })
            .collect();
        sections.push(plots_section(&self.plots));
        let mut blocks = vec![Block::Paragraph(format!(
            "Command `{}` on `{}` (sha256 `{}`).",
            self.command, self.model_file, self.model_sha256
        ))];
        if !self.summary.is_empty() {
            blocks.push(Block::List(self.summary.clone()));
        }
        Document {
            title: format!("{} report: {}", self.kind, self.title),
            title_block: Some(self.title_block.clone()),
            blocks,
            sections,
            plots: self.plots.clone(),
        }
    }
}

/// Renders the report in memory, then writes report.md, report.html and the PNGs into `dir`.
pub fn write_optimise_report(dir: &Path, r: &OptimiseReport) -> Result<Vec<PathBuf>> {
    write_files(dir, r.document().files("report", Vec::new()))
}
