//! The uncertainty study (and, once it lands, the optimisation) as jobs: the same library calls
//! as `isoverify uncertainty`, their reports written into `isoverify-gui/` of the start
//! directory and served from there.

use super::api::{Named, load, refusal};
use super::jobs;
use super::server::App;
use crate::cli;
use crate::error::Result;
use crate::uncertainty::{self, Study};
use axum::Router;
use axum::extract::{Query, State};
use axum::response::Response;
use axum::routing::post;
use serde::Serialize;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::Ordering;

/// Where the uncertainty report goes, inside the start directory.
pub const UNCERTAINTY_DIR: &str = "isoverify-gui/uncertainty";

pub fn routes() -> Router<Arc<App>> {
    Router::new().route("/api/uncertainty", post(uncertainty))
}

/// What a finished study answers: `uncertainty --json`, and the report's pages and plots.
#[derive(Serialize)]
struct Studied<'a, T: Serialize> {
    result: T,
    html: &'a str,
    plots: Vec<String>,
}

/// Report files as the page addresses them (`/api/report/NAME/FILE`), the plots only.
fn plot_urls(report: &str, written: &[std::path::PathBuf]) -> Vec<String> {
    written
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .filter_map(|p| p.file_name().and_then(|n| n.to_str()))
        .map(|n| format!("/api/report/{report}/{n}"))
        .collect()
}

async fn uncertainty(
    State(app): State<Arc<App>>,
    Query(q): Query<Named>,
    text: String,
) -> Response {
    let study = load(&app, q.name.as_deref(), &text).and_then(|m| Ok((Study::of(&m)?, m)));
    let (study, model) = match study {
        Ok(s) => s,
        Err(e) => return refusal(&e),
    };
    let dir = app.root.join(UNCERTAINTY_DIR);
    jobs::started(
        app.jobs
            .start(move |job| study_job(job, &model, &study, &dir)),
    )
}

fn study_job(
    job: &jobs::Job,
    model: &crate::model::Model,
    study: &Study,
    dir: &Path,
) -> Result<String> {
    job.total
        .store(uncertainty::run_count(study) as u64, Ordering::Relaxed);
    let results = uncertainty::run(model, study, 0, &|n| {
        job.done.fetch_add(n, Ordering::Relaxed);
    })?;
    let written = crate::report::uncertainty::write(dir, model, study, &results)?;
    Ok(cli::to_json(&Studied {
        result: cli::uncertainty::json(model, study, &results),
        html: "/api/report/uncertainty/report.html",
        plots: plot_urls("uncertainty", &written),
    }))
}
