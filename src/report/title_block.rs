//! The document's title block: its id, revision, date and the prepared/checked/approved fields a
//! reviewer signs, read from `document.toml` in the case folder (or the file `--document`
//! names). No date unless the file gives one, so the same inputs still give the same bytes.

use super::document::{Column, Table};
use crate::error::{Error, Result};
use serde::Deserialize;
use std::path::Path;

/// The name looked for beside the model.
pub const FILE_NAME: &str = "document.toml";

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TitleBlock {
    pub id: Option<String>,
    pub revision: Option<String>,
    pub date: Option<String>,
    pub prepared: Option<String>,
    pub checked: Option<String>,
    pub approved: Option<String>,
}

impl TitleBlock {
    /// `explicit` when given (it must exist), else `document.toml` in `case_dir` when there is
    /// one, else an empty block to fill in by hand.
    pub fn load(case_dir: Option<&Path>, explicit: Option<&Path>) -> Result<TitleBlock> {
        let path = match (explicit, case_dir) {
            (Some(p), _) => p.to_path_buf(),
            (None, Some(dir)) if dir.join(FILE_NAME).is_file() => dir.join(FILE_NAME),
            _ => return Ok(TitleBlock::default()),
        };
        let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
        toml::from_str(&text).map_err(|e| {
            let line = e.span().map_or(1, |s| text[..s.start].matches('\n').count() + 1);
            Error::Parse {
                file: path.clone(),
                message: format!(
                    "line {line}: {} (a document.toml takes id, revision, date, prepared, checked and approved, each a string)",
                    e.message().trim()
                ),
            }
        })
    }

    /// The block the model's folder gives: `document.toml` beside `model_file`.
    pub fn beside(model_file: &Path, explicit: Option<&Path>) -> Result<TitleBlock> {
        TitleBlock::load(model_file.parent(), explicit)
    }

    /// What the running header of each printed page says.
    pub fn running_header(&self, title: &str) -> String {
        match (&self.id, &self.revision) {
            (Some(id), Some(rev)) => format!("{id} rev. {rev} — {title}"),
            (Some(id), None) => format!("{id} — {title}"),
            _ => title.to_string(),
        }
    }

    /// Two rows for the head of the document: what it is, then who signs it (blank to sign).
    pub fn tables(&self) -> [Table; 2] {
        let cell = |v: &Option<String>| v.clone().unwrap_or_default();
        let what = Table::new(
            ["document", "revision", "date", "tool"]
                .into_iter()
                .map(Column::text)
                .collect(),
            vec![vec![
                cell(&self.id),
                cell(&self.revision),
                cell(&self.date),
                format!(
                    "isoverify {} (commit {})",
                    env!("CARGO_PKG_VERSION"),
                    env!("ISOVERIFY_GIT_COMMIT")
                ),
            ]],
        );
        let who = Table::new(
            ["prepared", "checked", "approved"]
                .into_iter()
                .map(Column::text)
                .collect(),
            vec![vec![
                cell(&self.prepared),
                cell(&self.checked),
                cell(&self.approved),
            ]],
        );
        [what, who]
    }
}
