//! An analyst's Nastran deck read into a model file: `isoverify import`, the GUI's
//! `/api/import`. The result's `summary` is what `import --json` prints.

use crate::error::Result;
use crate::files::write_atomic;
pub use crate::import::{Imported, Options, Summary};
use std::path::Path;

/// Reads `deck` into the text of a model file that will live at `output` (its relative paths
/// are written relative to it), without writing it.
pub fn import(deck: &Path, output: &Path, options: &Options) -> Result<Imported> {
    crate::import::import(deck, output, options)
}

/// As [`import`], the model file written to `output`.
pub fn import_into(deck: &Path, output: &Path, options: &Options) -> Result<Imported> {
    let imported = import(deck, output, options)?;
    write_atomic(output, imported.toml.as_bytes())?;
    Ok(imported)
}
