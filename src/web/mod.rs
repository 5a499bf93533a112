//! `isoverify serve`: the seed's GUI (SPEC §13) as a local web application over the same
//! library. The page holds the model as the TOML document the CLI reads; every calculation is
//! a call into the library through a small JSON API, so the browser never computes a result of
//! its own.
//!
//! - `server`: binding, the per-launch token, the router;
//! - `auth`: token, Host (DNS rebinding) and body-size checks on every request;
//! - `api`: the endpoints, each a thin call into a use case of [`crate::app`];
//! - `document`: the model file as a JSON document for the page, and back to TOML;
//! - `jobs`: long runs, followed through server-sent events and cancellable;
//! - `studies`: the uncertainty study and the optimisation as jobs, their reports served;
//! - `numbers`: the document's integers and floats as the model's schema reads them;
//! - `files`: the model files and decks under the start directory, opened by path;
//! - `correlate`: a shaker test plan against the page's model, its curves for the overlays;
//! - `import`: a Nastran deck uploaded or named by path and imported as a model;
//! - `assets`: the page itself, embedded in the binary.

mod api;
mod assets;
mod auth;
mod correlate;
mod document;
mod files;
mod import;
mod jobs;
mod numbers;
mod server;
mod studies;

pub use server::{Options, serve};
