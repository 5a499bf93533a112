//! The uncertainty study and the optimisation as jobs: the same library calls as
//! `isoverify uncertainty` and `isoverify optimise`, their reports written into `isoverify-gui/`
//! of the start directory and served from there.

use super::api::{Named, answer, load, refusal, refusal_json, solve_model};
use super::document::{check_catalogues, model_name};
use super::jobs;
use super::server::App;
use crate::app::optimise::optimise as run_search;
use crate::app::uncertainty::{StudyOptions, study as run_study};
use crate::error::Result;
use crate::optimise::Problem;
use crate::report::json::to_json;
use crate::uncertainty::Study;
use axum::Router;
use axum::extract::{Query, State};
use axum::response::Response;
use axum::routing::post;
use serde::Serialize;
use std::path::Path;
use std::sync::Arc;

/// Where the uncertainty report goes, inside the start directory.
pub const UNCERTAINTY_DIR: &str = "isoverify-gui/uncertainty";

/// Where the optimisation writes its model and report, inside the start directory.
pub const OPTIMISE_DIR: &str = "isoverify-gui/optimise";

pub fn routes() -> Router<Arc<App>> {
    Router::new()
        .route("/api/uncertainty", post(uncertainty))
        .route("/api/optimise", post(optimise))
        .route("/api/sections", post(sections))
}

/// A problem of each study section, if it has one (`{optimise, uncertainty}`, each a refusal or
/// null), so that the page shows it in that section while the model itself still solves.
async fn sections(State(app): State<Arc<App>>, Query(q): Query<Named>, text: String) -> Response {
    answer(move || {
        let name = q.name.as_deref();
        let problem = |section: &str, check: &dyn Fn(&crate::model::Model) -> Result<()>| {
            let table: toml::Table = toml::from_str(&text).ok()?;
            table.get(section)?;
            let refused = match load(&app, name, &text) {
                Ok(model) => check(&model).err()?,
                // The section's own problem when the model loads without the study sections.
                Err(e) => {
                    solve_model(&app, name, &text).ok()?;
                    e
                }
            };
            serde_json::from_str::<serde_json::Value>(&refusal_json(&refused)).ok()
        };
        let optimise = problem("optimise", &|model| {
            let path = model_name(name)?;
            check_catalogues(&text, &path, &app.root)?;
            Problem::from_toml(&text, &path, model).map(|_| ())
        });
        let uncertainty = problem("uncertainty", &|model| Study::of(model).map(|_| ()));
        Ok(serde_json::json!({ "optimise": optimise, "uncertainty": uncertainty }).to_string())
    })
    .await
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
            .start(move |job| study_job(job, model, study, &dir)),
    )
}

fn study_job(
    job: &jobs::Job,
    model: crate::model::Model,
    study: Study,
    dir: &Path,
) -> Result<String> {
    let options = StudyOptions {
        threads: 0,
        output: Some(dir.to_path_buf()),
        samples_csv: None,
    };
    let studied = run_study(model, study, &options, &job.progress)?;
    Ok(to_json(&Studied {
        html: "/api/report/uncertainty/report.html",
        plots: plot_urls("uncertainty", &studied.written),
        result: studied,
    }))
}

async fn optimise(State(app): State<Arc<App>>, Query(q): Query<Named>, text: String) -> Response {
    let problem = load(&app, q.name.as_deref(), &text).and_then(|m| {
        let name = model_name(q.name.as_deref())?;
        check_catalogues(&text, &name, &app.root)?;
        Ok((Problem::from_toml(&text, &name, &m)?, m, name))
    });
    let (problem, model, name) = match problem {
        Ok(p) => p,
        Err(e) => return refusal(&e),
    };
    let dir = app.root.join(OPTIMISE_DIR);
    jobs::started(
        app.jobs
            .start(move |job| optimise_job(job, &name, &text, model, &problem, &dir)),
    )
}

/// `isoverify optimise --json` into `dir`: the answer is that result as `result`, with the
/// report's page and plots and the optimised model's text (for "apply").
fn optimise_job(
    job: &jobs::Job,
    name: &Path,
    text: &str,
    model: crate::model::Model,
    problem: &Problem,
    dir: &Path,
) -> Result<String> {
    let optimised = run_search(name, text, model, problem, dir, &job.progress)?;
    let written: Vec<std::path::PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| crate::error::Error::io(dir, e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    let mut plots = plot_urls("optimise", &written);
    plots.sort();
    #[derive(Serialize)]
    struct Optimised<'a> {
        result: &'a crate::app::optimise::Optimised,
        html: &'a str,
        plots: Vec<String>,
        model: &'a str,
    }
    Ok(to_json(&Optimised {
        result: &optimised,
        html: "/api/report/optimise/report.html",
        plots,
        model: &optimised.optimised_toml,
    }))
}
