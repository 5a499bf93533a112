//! JSON output: every command's `--json` and the report's `comparison.json`.

use crate::compare::Comparison;
use crate::model::Model;
use serde::Serialize;

/// Pretty JSON with a trailing newline; serde_json writes floats in the shortest form that reads
/// back to the same double, so the text is byte-identical for identical inputs.
pub fn to_json<T: Serialize>(value: &T) -> String {
    let mut s =
        serde_json::to_string_pretty(value).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"));
    s.push('\n');
    s
}

/// As [`to_json`], written to `out` as it is produced.
pub fn write_json<T: Serialize>(out: &mut dyn std::io::Write, value: &T) -> std::io::Result<()> {
    serde_json::to_writer_pretty(&mut *out, value)?;
    out.write_all(b"\n")
}

#[derive(Serialize)]
pub struct ModelSummary<'a> {
    pub title: &'a str,
    pub file: String,
    pub sha256: &'a str,
}

/// Title, file and sha256 of the model, for the head of every JSON output.
pub fn summary(model: &Model) -> ModelSummary<'_> {
    ModelSummary {
        title: &model.title,
        file: model.source.path.display().to_string(),
        sha256: &model.source.sha256,
    }
}

/// The comparison with the model's summary at its head.
#[derive(Serialize)]
pub struct ComparisonJson<'a> {
    pub model: ModelSummary<'a>,
    #[serde(flatten)]
    pub comparison: &'a Comparison,
}
