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
