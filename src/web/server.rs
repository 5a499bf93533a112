//! Binding, the per-launch token and the router.

use super::{api, assets, auth, correlate, files, import, jobs, studies};
use crate::error::{Error, Result};
use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::middleware;
use std::io::Write;
use std::net::{IpAddr, SocketAddr};
use std::path::PathBuf;
use std::sync::Arc;

/// Largest request body: a model file, or a deck to import.
pub const BODY_LIMIT: usize = 4 << 20;

pub struct Options {
    pub bind: IpAddr,
    /// 0 for any free port.
    pub port: u16,
    /// Open the page in the default browser once listening.
    pub open: bool,
    /// The only directory the server reads from (CSV files a model names) or writes to.
    pub root: PathBuf,
}

/// What every handler may use.
pub struct App {
    pub guard: auth::Guard,
    pub root: PathBuf,
    pub jobs: jobs::Jobs,
}

/// Serves until the process is stopped. The first stdout line is the URL with the token.
pub fn serve(options: Options) -> Result<()> {
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .map_err(|e| Error::Server(format!("cannot start its runtime: {e}")))?;
    runtime.block_on(run(options))
}

async fn run(options: Options) -> Result<()> {
    let address = SocketAddr::new(options.bind, options.port);
    let listener = tokio::net::TcpListener::bind(address)
        .await
        .map_err(|e| Error::Server(format!("cannot listen on {address}: {e}")))?;
    let bound = listener
        .local_addr()
        .map_err(|e| Error::Server(format!("cannot listen on {address}: {e}")))?;
    let guard = auth::Guard::new(bound)?;
    let url = format!("http://{}/?token={}", guard.url_host(), guard.token());
    let root = options
        .root
        .canonicalize()
        .map_err(|e| Error::io(&options.root, e))?;
    println!("{url}");
    let _ = std::io::stdout().flush();
    if options.open {
        // A missing browser is not a reason to stop serving: the URL is on stdout.
        if let Err(e) = open::that_detached(&url) {
            eprintln!("warning: could not open a browser ({e}); open {url}");
        }
    }
    let app = Arc::new(App {
        guard,
        root,
        jobs: jobs::Jobs::default(),
    });
    let router = Router::new()
        .merge(assets::routes())
        .merge(api::routes())
        .merge(jobs::routes())
        .merge(studies::routes())
        .merge(import::routes())
        .merge(files::routes())
        .merge(correlate::routes())
        .layer(middleware::from_fn_with_state(app.clone(), auth::check))
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
        .with_state(app);
    axum::serve(listener, router)
        .await
        .map_err(|e| Error::Server(format!("stopped: {e}")))
}
