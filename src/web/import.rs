//! Import by upload: the deck the page uploads is kept in `isoverify-gui/import/` of the start
//! directory and read by the same library call as `isoverify import`; the answer is the model
//! TOML (for the page to load) and the import summary (`import --json`).

use super::api::answer;
use super::document::model_name;
use super::server::App;
use crate::app::import::{Options, Summary, import};
use crate::error::{Error, Result};
use crate::files::write_atomic;
use axum::Router;
use axum::body::Bytes;
use axum::extract::{Query, State};
use axum::response::Response;
use axum::routing::post;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Where uploaded decks are kept, inside the start directory.
const IMPORT_DIR: &str = "isoverify-gui/import";

pub fn routes() -> Router<Arc<App>> {
    Router::new().route("/api/import", post(upload))
}

#[derive(Deserialize)]
struct ImportQuery {
    /// The deck's file name as uploaded.
    name: String,
    /// LENGTH,MASS,TIME as `--units` takes them.
    units: String,
    subcase: Option<i64>,
}

#[derive(Serialize)]
struct Imported<'a> {
    /// The model's name for the page: the deck's, as `.toml`, in the start directory.
    name: String,
    toml: &'a str,
    summary: &'a Summary,
}

async fn upload(
    State(app): State<Arc<App>>,
    Query(q): Query<ImportQuery>,
    deck: Bytes,
) -> Response {
    let work = move || -> Result<String> {
        let file = model_name(Some(&q.name))?;
        let Some(file) = file.file_name().map(PathBuf::from) else {
            return Err(Error::model(&q.name, "(name)", "expected a deck file name"));
        };
        let options = Options {
            units: Options::parse_units(&q.units)?,
            subcase: q.subcase,
        };
        // Relative to the start directory, the server's working directory, as the CLI names it.
        let kept = Path::new(IMPORT_DIR).join(&file);
        let dir = app.root.join(IMPORT_DIR);
        std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
        write_atomic(&app.root.join(&kept), &deck)?;
        let name = file.with_extension("toml");
        let imported = import(&kept, &name, &options)?;
        Ok(crate::report::json::to_json(&Imported {
            name: name.display().to_string(),
            toml: &imported.toml,
            summary: &imported.summary,
        }))
    };
    answer(work).await
}
