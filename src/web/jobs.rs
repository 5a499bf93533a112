//! Long runs (verify, and the studies) as jobs: the POST that starts one answers its id at once;
//! the page follows it through server-sent events (`progress`, then `done`, `refused` or
//! `cancelled`) and may cancel it. A cancelled job's answer is dropped; the studies count their
//! work into the job's [`Tally`] and stop early on its cancel, a solver run (verify) runs out
//! on its worker thread.

use super::api::refusal_json;
use super::server::App;
use crate::error::Result;
use crate::progress::{Progress, Tally};
use axum::Router;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use std::collections::HashMap;
use std::convert::Infallible;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// How often a running job reports its progress.
const TICK: Duration = Duration::from_millis(200);

#[derive(Default)]
pub struct Jobs {
    next: AtomicU64,
    running: Mutex<HashMap<u64, Arc<Job>>>,
}

/// One run: its progress (work done of total; total 0 when unknown) and, once over, its answer.
#[derive(Default)]
pub struct Job {
    pub progress: Tally,
    answer: Mutex<Option<Result<String>>>,
}

impl Jobs {
    /// Starts `work` on a worker thread; returns the job's id.
    pub fn start(&self, work: impl FnOnce(&Job) -> Result<String> + Send + 'static) -> u64 {
        let id = self.next.fetch_add(1, Ordering::Relaxed) + 1;
        let job = Arc::new(Job::default());
        self.lock().insert(id, job.clone());
        tokio::task::spawn_blocking(move || {
            let answer = work(&job);
            if let Ok(mut slot) = job.answer.lock() {
                *slot = Some(answer);
            }
        });
        id
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<u64, Arc<Job>>> {
        // A worker that panicked while holding the lock leaves the map usable.
        self.running.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn get(&self, id: u64) -> Option<Arc<Job>> {
        self.lock().get(&id).cloned()
    }
}

pub fn routes() -> Router<Arc<App>> {
    Router::new()
        .route("/api/jobs/{id}/events", get(events))
        .route("/api/jobs/{id}/cancel", post(cancel))
}

/// The id of a started job, as the starting POST answers it.
pub fn started(id: u64) -> Response {
    axum::Json(serde_json::json!({ "job": id })).into_response()
}

async fn cancel(State(app): State<Arc<App>>, Path(id): Path<u64>) -> Response {
    match app.jobs.get(id) {
        Some(job) => {
            job.progress.cancel();
            StatusCode::NO_CONTENT.into_response()
        }
        None => StatusCode::NOT_FOUND.into_response(),
    }
}

async fn events(State(app): State<Arc<App>>, Path(id): Path<u64>) -> Response {
    let Some(job) = app.jobs.get(id) else {
        return StatusCode::NOT_FOUND.into_response();
    };
    let stream = futures_util::stream::unfold(Some(job), move |job| {
        let app = app.clone();
        async move {
            let job = job?;
            let last = |event: Event| {
                app.jobs.lock().remove(&id);
                Some((Ok::<_, Infallible>(event), None))
            };
            if job.progress.is_cancelled() {
                return last(Event::default().event("cancelled").data("cancelled"));
            }
            let answer = job.answer.lock().ok().and_then(|mut a| a.take());
            match answer {
                Some(Ok(json)) => last(Event::default().event("done").data(json)),
                Some(Err(e)) => last(Event::default().event("refused").data(refusal_json(&e))),
                None => {
                    tokio::time::sleep(TICK).await;
                    let progress = serde_json::json!({
                        "done": job.progress.done(),
                        "total": job.progress.total(),
                    });
                    Some((
                        Ok(Event::default()
                            .event("progress")
                            .data(progress.to_string())),
                        Some(job),
                    ))
                }
            }
        }
    });
    Sse::new(stream)
        .keep_alive(KeepAlive::default())
        .into_response()
}
