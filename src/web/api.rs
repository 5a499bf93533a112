//! The JSON API. Each endpoint takes the model TOML as its body and is a thin call into the
//! application layer ([`crate::app`]): `/api/modes` and `/api/random` answer the same results
//! `modes --json` and `random --json` print. A model that does not validate is answered 422 with the loader's key,
//! so the page can show the message next to the field it names.

use super::document::{self, check_files, model_name};
use super::server::App;
use super::{jobs, studies};
use crate::app::decks::DeckRequest;
use crate::app::verify::{Solver, VerifyOptions};
use crate::error::{Error, Result};
use crate::model::{Model, PROFILES, ShapeKind, sha256_hex};
use crate::report::console::wrote_lines;
use crate::report::json::to_json;
use crate::report::tables::comparison_text;
use axum::extract::{Path as UrlPath, Query, State};
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Where `verify` keeps its case, inside the start directory.
const VERIFY_DIR: &str = "isoverify-gui/verify";

pub fn routes() -> Router<Arc<App>> {
    Router::new()
        .route("/api/catalogue", get(catalogue))
        .route("/api/document", post(to_document))
        .route("/api/toml", post(to_toml))
        .route("/api/save", post(save))
        .route("/api/model", post(model_view))
        .route("/api/modes", post(modes))
        .route("/api/random", post(random))
        .route("/api/psd", post(psd))
        .route("/api/deck", post(deck))
        .route("/api/verify", post(verify))
        .route("/api/report/{report}/{file}", get(report_file))
}

/// `?name=`: the model's file name, for messages and for the CSV files it names.
#[derive(Deserialize)]
pub struct Named {
    pub name: Option<String>,
}

/// Validates the model text as `Model::load` would a file of that name in the start directory.
pub fn load(app: &App, name: Option<&str>, text: &str) -> Result<Model> {
    let name = model_name(name)?;
    check_files(text, &name, &app.root)?;
    Model::from_toml(text, &name, sha256_hex(text.as_bytes()))
}

/// The model for the solve (modes, random response, decks): as [`load`], except that a problem
/// in `[optimise]` or `[uncertainty]` belongs to that section (`/api/sections` tells it) and does
/// not stop the solve.
pub fn solve_model(app: &App, name: Option<&str>, text: &str) -> Result<Model> {
    load(app, name, text).or_else(|e| {
        let Some(rest) = document::without_studies(text) else {
            return Err(e);
        };
        let path = model_name(name)?;
        check_files(&rest, &path, &app.root)?;
        Model::from_toml(&rest, &path, sha256_hex(text.as_bytes())).map_err(|_| e)
    })
}

/// Runs `work` off the async threads; answers its JSON text, or the error as 422 JSON.
pub async fn answer(work: impl FnOnce() -> Result<String> + Send + 'static) -> Response {
    match tokio::task::spawn_blocking(work).await {
        Ok(Ok(json)) => ([(header::CONTENT_TYPE, "application/json")], json).into_response(),
        Ok(Err(e)) => refusal(&e),
        Err(e) => (StatusCode::INTERNAL_SERVER_ERROR, e.to_string()).into_response(),
    }
}

#[derive(Serialize)]
struct Refusal<'a> {
    error: String,
    /// The model key the message is about (`body.mass`, `isolator.II.stiffness`), if any.
    key: Option<&'a str>,
    message: String,
}

pub fn refusal(e: &Error) -> Response {
    (
        StatusCode::UNPROCESSABLE_ENTITY,
        [(header::CONTENT_TYPE, "application/json")],
        refusal_json(e),
    )
        .into_response()
}

/// A refusal as JSON: `{error, key, message}`.
pub fn refusal_json(e: &Error) -> String {
    let (key, message) = match e {
        Error::Model { key, message, .. } => (Some(key.as_str()), message.clone()),
        other => (None, other.to_string()),
    };
    to_json(&Refusal {
        error: e.to_string(),
        key,
        message,
    })
}

/// The choices the form offers: the shapes with their dimensions, the named ASD profiles.
async fn catalogue() -> Response {
    #[derive(Serialize)]
    struct ShapeChoice {
        kind: &'static str,
        dimensions: usize,
        help: &'static str,
    }
    #[derive(Serialize)]
    struct Catalogue {
        shapes: Vec<ShapeChoice>,
        profiles: Vec<&'static str>,
    }
    Json(Catalogue {
        shapes: ShapeKind::ALL
            .iter()
            .map(|(kind, k, help)| ShapeChoice {
                kind,
                dimensions: k.dimension_count(),
                help,
            })
            .collect(),
        profiles: PROFILES.iter().map(|(name, _)| *name).collect(),
    })
    .into_response()
}

async fn to_document(Query(q): Query<Named>, text: String) -> Response {
    answer(move || document::to_json(&text, &model_name(q.name.as_deref())?)).await
}

async fn to_toml(json: String) -> Response {
    match document::to_toml(&json) {
        Ok(text) => ([(header::CONTENT_TYPE, "application/toml")], text).into_response(),
        Err(e) => refusal(&e),
    }
}

/// What the page saves: its document and the text it was opened from.
#[derive(Deserialize)]
struct SaveRequest {
    document: serde_json::Value,
    #[serde(default)]
    original: String,
}

/// The model file to download: the page's document written over the opened text, so the
/// user's comments and layout survive the edits.
async fn save(Query(q): Query<Named>, body: String) -> Response {
    let saved = serde_json::from_str::<SaveRequest>(&body)
        .map_err(|e| {
            Error::model(
                "(page)",
                "(save)",
                format!("expected {{document, original}}: {e}"),
            )
        })
        .and_then(|r| {
            let name = model_name(q.name.as_deref())?;
            document::to_saved_toml(&r.document.to_string(), &r.original, &name)
        });
    match saved {
        Ok(text) => ([(header::CONTENT_TYPE, "application/toml")], text).into_response(),
        Err(e) => refusal(&e),
    }
}

/// The validated model (isolator positions resolved, inertia computed) and the shape's
/// bounding box, for the 3-D view and the ASD plot.
async fn model_view(State(app): State<Arc<App>>, Query(q): Query<Named>, text: String) -> Response {
    answer(move || {
        let model = solve_model(&app, q.name.as_deref(), &text)?;
        #[derive(Serialize)]
        struct View<'a> {
            model: &'a Model,
            shape_bounds: Option<[[f64; 3]; 2]>,
        }
        let shape_bounds = model.body.shape.as_ref().map(|s| {
            let (lo, hi) = s.bounds();
            [lo.into(), hi.into()]
        });
        Ok(to_json(&View {
            model: &model,
            shape_bounds,
        }))
    })
    .await
}

async fn modes(State(app): State<Arc<App>>, Query(q): Query<Named>, text: String) -> Response {
    answer(move || {
        let model = solve_model(&app, q.name.as_deref(), &text)?;
        Ok(to_json(&crate::app::modes::modes(model)?))
    })
    .await
}

async fn random(State(app): State<Arc<App>>, Query(q): Query<Named>, text: String) -> Response {
    answer(move || {
        let model = solve_model(&app, q.name.as_deref(), &text)?;
        Ok(to_json(&crate::app::random::random(
            model,
            &Default::default(),
        )?))
    })
    .await
}

/// Every PSD curve on the analysis grid (what `random --psd-csv` writes), for the plots.
async fn psd(State(app): State<Arc<App>>, Query(q): Query<Named>, text: String) -> Response {
    answer(move || {
        let model = solve_model(&app, q.name.as_deref(), &text)?;
        Ok(to_json(
            &crate::app::random::random(model, &Default::default())?.curves(),
        ))
    })
    .await
}

#[derive(Deserialize)]
struct DeckQuery {
    name: Option<String>,
    dialect: String,
    analysis: String,
    #[serde(default)]
    small_field: bool,
    base_drive: Option<String>,
}

/// The decks `isoverify deck` would write, as text for the page to offer as downloads.
async fn deck(State(app): State<Arc<App>>, Query(q): Query<DeckQuery>, text: String) -> Response {
    answer(move || {
        let model = solve_model(&app, q.name.as_deref(), &text)?;
        let request = DeckRequest::from_names(
            &q.dialect,
            &q.analysis,
            q.small_field,
            q.base_drive.as_deref(),
        )?;
        Ok(to_json(&crate::app::decks::decks(&model, request)?))
    })
    .await
}

#[derive(Deserialize)]
struct VerifyQuery {
    name: Option<String>,
    solver: String,
    /// The solver executable; none: found as `isoverify verify` finds it.
    exe: Option<String>,
}

/// Starts `isoverify verify` on the model as a job, its case kept in `isoverify-gui/verify/` of
/// the start directory; the job answers the console report, the exit code and the report page.
async fn verify(
    State(app): State<Arc<App>>,
    Query(q): Query<VerifyQuery>,
    text: String,
) -> Response {
    if let Err(e) = load(&app, q.name.as_deref(), &text) {
        return refusal(&e);
    }
    let root = app.root.clone();
    jobs::started(app.jobs.start(move |_| {
        let solver = Solver::parse(&q.solver)?;
        let case = root.join(VERIFY_DIR);
        std::fs::create_dir_all(&case).map_err(|e| Error::io(&case, e))?;
        let model = case.join(crate::compare::case::MODEL);
        crate::files::write_atomic(&model, text.as_bytes())?;
        let options = VerifyOptions {
            exe: q.exe.filter(|e| !e.trim().is_empty()).map(PathBuf::from),
            ..VerifyOptions::defaults(model, solver, case)
        };
        let verified = crate::app::verify::verify(&options)?;
        let c = &verified.compared;
        let mut report = comparison_text(&c.model, &c.native, &c.comparison);
        report.push_str(&wrote_lines(&c.written));
        #[derive(Serialize)]
        struct Verified<'a> {
            exit: u8,
            report: &'a str,
            warnings: &'a [String],
            html: String,
        }
        Ok(to_json(&Verified {
            exit: c.exit_code(),
            report: &report,
            warnings: &verified.warnings(),
            html: format!("/api/report/verify-{}/report.html", solver.name()),
        }))
    }))
}

/// The directory of a report the GUI wrote, by the name its pages use.
fn report_dir(root: &Path, name: &str) -> Option<PathBuf> {
    let verify = root.join(VERIFY_DIR);
    match name {
        "verify-mystran" => Some(verify.join("mystran/report")),
        "verify-nastran95" => Some(verify.join("nastran95/report")),
        "uncertainty" => Some(root.join(studies::UNCERTAINTY_DIR)),
        "optimise" => Some(root.join(studies::OPTIMISE_DIR)),
        _ => None,
    }
}

/// A file of a report the GUI wrote (its HTML and plots), nothing else.
async fn report_file(
    State(app): State<Arc<App>>,
    UrlPath((report, file)): UrlPath<(String, String)>,
) -> Response {
    let plain = !file.starts_with('.')
        && file
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c));
    let Some(dir) = report_dir(&app.root, &report).filter(|_| plain) else {
        return StatusCode::NOT_FOUND.into_response();
    };
    let path = dir.join(&file);
    let kind = match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("png") => "image/png",
        Some("json") => "application/json",
        Some("md") => "text/markdown; charset=utf-8",
        _ => return StatusCode::NOT_FOUND.into_response(),
    };
    match tokio::fs::read(&path).await {
        Ok(bytes) => ([(header::CONTENT_TYPE, kind)], bytes).into_response(),
        Err(_) => StatusCode::NOT_FOUND.into_response(),
    }
}
