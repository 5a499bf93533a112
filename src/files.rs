//! Writing output files so that a reader never sees half of one: every command that writes a
//! deck, a manifest, a CSV or a report goes through [`write_atomic`].

use crate::error::{Error, Result};
use std::path::Path;

/// Writes `bytes` to a temporary name beside `path` and renames it into place; on failure the
/// temporary file is removed and `path` is left as it was.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path.parent().unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let temp = dir.join(format!(".{name}.tmp"));
    let result = std::fs::write(&temp, bytes)
        .map_err(|e| Error::io(&temp, e))
        .and_then(|()| std::fs::rename(&temp, path).map_err(|e| Error::io(path, e)));
    if result.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    result
}

/// CSV text of a header and its rows, written by `csv::Writer` so a field holding a comma or a
/// quote is quoted rather than splitting its column. A row of another width than the header is
/// an error, not a shifted table.
pub fn csv_text(header: &[String], rows: impl IntoIterator<Item = Vec<String>>) -> Result<String> {
    let failed = |e: &dyn std::fmt::Display| Error::Render(format!("writing CSV: {e}"));
    let mut writer = csv::Writer::from_writer(Vec::new());
    for record in std::iter::once(header.to_vec()).chain(rows) {
        writer.write_record(&record).map_err(|e| failed(&e))?;
    }
    let bytes = writer.into_inner().map_err(|e| failed(&e))?;
    // Every field is a Rust string, so the bytes are UTF-8.
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}
