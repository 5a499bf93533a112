//! Open by path: the model files and the Nastran decks under the start directory, listed for the
//! page, read by their path relative to it (so that the files a model names resolve against its
//! own folder, as the CLI resolves them), and never a file outside it.

use super::api::{answer, refusal};
use super::document::model_name;
use super::server::App;
use crate::error::{Error, Result};
use axum::Router;
use axum::extract::{Query, State};
use axum::http::header;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Folders never listed: build output, version control, the GUI's own output.
const SKIPPED: [&str; 4] = ["target", "node_modules", "__pycache__", "isoverify-gui"];
/// How deep the listing goes, and how many files it lists at most.
const DEPTH: usize = 12;
const MOST: usize = 2000;
/// Deck files by their extension (case aside); one without `BEGIN BULK` (an INCLUDE) is not listed.
const DECKS: [&str; 5] = ["bdf", "dat", "nas", "bulk", "blk"];

pub fn routes() -> Router<Arc<App>> {
    Router::new()
        .route("/api/files", get(list))
        .route("/api/file", get(read))
}

#[derive(Serialize, Default)]
struct Listing {
    /// Model files (TOML with a `[body]`), relative to the start directory, sorted.
    models: Vec<String>,
    /// Nastran decks (`BEGIN BULK`), likewise.
    decks: Vec<String>,
    /// Shaker test plans (TOML with `[[channel]]`), likewise.
    plans: Vec<String>,
}

async fn list(State(app): State<Arc<App>>) -> Response {
    answer(move || {
        let mut listing = Listing::default();
        walk(&app.root, &app.root, 0, &mut listing);
        listing.models.sort();
        listing.decks.sort();
        listing.plans.sort();
        Ok(crate::report::json::to_json(&listing))
    })
    .await
}

/// A folder that is a Python virtual environment, hidden (`.git`, `.venv`) or skipped.
fn skipped(dir: &Path) -> bool {
    let name = dir.file_name().and_then(|n| n.to_str()).unwrap_or("");
    name.starts_with('.') || SKIPPED.contains(&name) || dir.join("pyvenv.cfg").is_file()
}

fn walk(root: &Path, dir: &Path, depth: usize, listing: &mut Listing) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for path in entries {
        if listing.models.len() + listing.decks.len() + listing.plans.len() >= MOST {
            return;
        }
        // Symbolic links are not followed: they could lead outside the start directory.
        let Ok(kind) = std::fs::symlink_metadata(&path).map(|m| m.file_type()) else {
            continue;
        };
        if kind.is_dir() {
            if depth < DEPTH && !skipped(&path) {
                walk(root, &path, depth + 1, listing);
            }
            continue;
        }
        if !kind.is_file() {
            continue;
        }
        let Some(relative) = path
            .strip_prefix(root)
            .ok()
            .and_then(|p| p.to_str())
            .map(str::to_string)
        else {
            continue;
        };
        let extension = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .unwrap_or_default();
        if extension == "toml" {
            match toml_kind(&path) {
                Some(TomlKind::Model) => listing.models.push(relative),
                Some(TomlKind::Plan) => listing.plans.push(relative),
                None => {}
            }
        } else if DECKS.contains(&extension.as_str()) && is_deck(&path) {
            listing.decks.push(relative);
        }
    }
}

enum TomlKind {
    Model,
    Plan,
}

/// A model file is TOML whose top level has a `[body]` table, a test plan one with
/// `[[channel]]` tables; Cargo.toml and tolerance files are neither.
fn toml_kind(path: &Path) -> Option<TomlKind> {
    let table = toml::from_str::<toml::Table>(&std::fs::read_to_string(path).ok()?).ok()?;
    if table.get("body").is_some_and(|b| b.is_table()) {
        Some(TomlKind::Model)
    } else if table.get("channel").is_some_and(|c| c.is_array()) {
        Some(TomlKind::Plan)
    } else {
        None
    }
}

fn is_deck(path: &Path) -> bool {
    std::fs::read(path)
        .map(|b| {
            String::from_utf8_lossy(&b)
                .to_ascii_uppercase()
                .contains("BEGIN BULK")
        })
        .unwrap_or(false)
}

#[derive(Deserialize)]
struct FileQuery {
    path: String,
}

/// A file under the start directory by its relative path: `path` as given, checked to stay
/// inside (no `..`, no absolute path, no link out of it).
pub fn inside(root: &Path, path: &str) -> Result<PathBuf> {
    let relative = model_name(Some(path))?;
    let full = root
        .join(&relative)
        .canonicalize()
        .map_err(|e| Error::io(&relative, e))?;
    if !full.starts_with(root) || !full.is_file() {
        return Err(Error::model(
            &relative,
            "(path)",
            format!("expected a file inside {}", root.display()),
        ));
    }
    Ok(relative)
}

/// The text of a model file by its path; the page then names the model by that path.
async fn read(State(app): State<Arc<App>>, Query(q): Query<FileQuery>) -> Response {
    let relative = match inside(&app.root, &q.path) {
        Ok(p) => p,
        Err(e) => return refusal(&e),
    };
    match tokio::fs::read_to_string(app.root.join(&relative)).await {
        Ok(text) => ([(header::CONTENT_TYPE, "application/toml")], text).into_response(),
        Err(e) => refusal(&Error::io(&relative, e)),
    }
}
