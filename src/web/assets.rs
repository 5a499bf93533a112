//! The page: HTML, CSS and plain JavaScript of our own, embedded in the binary so the GUI works
//! offline and nothing is fetched from elsewhere at run time.

use super::server::App;
use axum::Router;
use axum::extract::State;
use axum::http::header;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use std::sync::Arc;

const INDEX: &str = include_str!("assets/index.html");
const STYLE: &str = include_str!("assets/style.css");
/// The page's scripts, one per job: the model form, results, plots, the 3-D view, the study
/// sections and their editor, the test and FE overlays.
const SCRIPTS: [(&str, &str); 9] = [
    ("/app.js", include_str!("assets/app.js")),
    ("/form.js", include_str!("assets/form.js")),
    ("/results.js", include_str!("assets/results.js")),
    ("/plot.js", include_str!("assets/plot.js")),
    ("/view3d.js", include_str!("assets/view3d.js")),
    ("/sections.js", include_str!("assets/sections.js")),
    ("/studies.js", include_str!("assets/studies.js")),
    ("/optimisation.js", include_str!("assets/optimisation.js")),
    ("/overlay.js", include_str!("assets/overlay.js")),
];

pub fn routes() -> Router<Arc<App>> {
    let mut router = Router::new()
        .route("/", get(index))
        .route("/style.css", get(|| async { text("text/css", STYLE) }));
    for (path, source) in SCRIPTS {
        router = router.route(
            path,
            get(move || async move { text("text/javascript", source) }),
        );
    }
    router
}

/// The page, with the token's cookie so that the page's own requests carry it.
async fn index(State(app): State<Arc<App>>) -> Response {
    (
        [
            (header::SET_COOKIE, app.guard.cookie()),
            (header::CONTENT_TYPE, "text/html; charset=utf-8".into()),
            // Scripts and styles from this server only: nothing from elsewhere, no inline code.
            (
                header::CONTENT_SECURITY_POLICY,
                "default-src 'self'; img-src 'self' data: blob:; frame-ancestors 'none'".into(),
            ),
        ],
        INDEX,
    )
        .into_response()
}

fn text(kind: &'static str, body: &'static str) -> Response {
    ([(header::CONTENT_TYPE, kind)], body).into_response()
}
