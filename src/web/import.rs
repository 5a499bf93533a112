//! Import by upload or by path: the deck the page uploads is kept in `isoverify-gui/import/` of
//! the start directory, a deck named by its path is read where it lies (so that its INCLUDEs
//! resolve); either is read by the same library call as `isoverify import`. The answer is the
//! model TOML (for the page to load) and the import summary (`import --json`).

use super::api::answer;
use super::document::model_name;
use super::files::inside;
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
    Router::new()
        .route("/api/import", post(upload))
        .route("/api/import-path", post(by_path))
}

#[derive(Deserialize)]
struct ImportQuery {
    /// The deck's file name as uploaded.
    name: String,
    /// LENGTH,MASS,TIME as `--units` takes them.
    units: String,
    subcase: Option<i64>,
}

#[derive(Deserialize)]
struct PathQuery {
    /// The deck's path relative to the start directory.
    path: String,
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
        // Relative to the start directory, the server's working directory, as the CLI names it.
        let kept = Path::new(IMPORT_DIR).join(&file);
        let dir = app.root.join(IMPORT_DIR);
        std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
        write_atomic(&app.root.join(&kept), &deck)?;
        imported(&kept, file.with_extension("toml"), &q.units, q.subcase)
    };
    answer(work).await
}

async fn by_path(State(app): State<Arc<App>>, Query(q): Query<PathQuery>) -> Response {
    answer(move || {
        let deck = inside(&app.root, &q.path)?;
        let name = deck.with_extension("toml");
        imported(&deck, name, &q.units, q.subcase)
    })
    .await
}

/// `isoverify import DECK -o NAME --units UNITS --json`, its model kept in memory as `NAME`.
fn imported(deck: &Path, name: PathBuf, units: &str, subcase: Option<i64>) -> Result<String> {
    let options = Options {
        units: Options::parse_units(units)?,
        subcase,
    };
    let imported = import(deck, &name, &options)?;
    Ok(crate::report::json::to_json(&Imported {
        name: name.display().to_string(),
        toml: &imported.toml,
        summary: &imported.summary,
    }))
}
