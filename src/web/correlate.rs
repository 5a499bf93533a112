//! A shaker test against the page's model: `isoverify correlate` on a test plan under the start
//! directory, answered with each channel's curves (test, the native analysis under the measured
//! input, the FE column) for the page's overlay plots.

use super::api::{answer, solve_model};
use super::files::inside;
use super::server::App;
use crate::app::correlate::{Correlated, correlate_model};
use crate::report::json::to_json;
use axum::Router;
use axum::extract::{Query, State};
use axum::response::Response;
use axum::routing::post;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

pub fn routes() -> Router<Arc<App>> {
    Router::new().route("/api/correlate", post(correlate))
}

#[derive(Deserialize)]
struct PlanQuery {
    /// The model's file name, as `?name=` elsewhere.
    name: Option<String>,
    /// The test plan, relative to the start directory.
    plan: String,
}

/// One channel's curves on the test's lines, in the channel's `curve_units`.
#[derive(Serialize)]
struct Curves<'a> {
    frequencies: &'a [f64],
    test: &'a [f64],
    analysis: &'a [f64],
    /// NaN (null) outside the FE grid; empty without FE results.
    fe: &'a [f64],
}

#[derive(Serialize)]
struct Answer<'a> {
    result: &'a Correlated,
    curves: Vec<Curves<'a>>,
}

async fn correlate(
    State(app): State<Arc<App>>,
    Query(q): Query<PlanQuery>,
    text: String,
) -> Response {
    answer(move || {
        let model = solve_model(&app, q.name.as_deref(), &text)?;
        let plan = app.root.join(inside(&app.root, &q.plan)?);
        let correlated = correlate_model(model, &plan, None)?;
        let curves = correlated
            .correlation
            .channels
            .iter()
            .map(|c| Curves {
                frequencies: &c.curves.frequencies,
                test: &c.curves.test,
                analysis: &c.curves.analysis,
                fe: &c.curves.fe,
            })
            .collect();
        Ok(to_json(&Answer {
            result: &correlated,
            curves,
        }))
    })
    .await
}
