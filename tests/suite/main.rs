//! Every integration test in one binary, so the crate and its dependencies (axum, tokio,
//! plotters…) are linked once instead of once per test file. Each file is the module of one
//! subject; `cargo test --release --test suite compare::` runs one of them. The skip summary
//! stays its own target, `zz_skip_summary`, which cargo runs after this one.

mod common;
mod deck_common;
mod op2_stand_in;
#[path = "common/op2_writer.rs"]
mod op2_writer;
#[cfg(feature = "web")]
mod web_server;

mod compare;
mod correlate;
mod correlate_pairing;
mod deck_fixtures;
mod deck_msc;
mod deck_mystran;
mod deck_nastran95;
mod deck_run;
mod f06_large_shape;
mod frequency_lines;
mod golden;
mod import_cards;
mod import_decks;
mod import_pynastran;
mod import_robustness;
mod import_rotational;
mod import_roundtrip;
mod junit;
mod model_validation;
mod modes;
mod op2;
mod op2_transient;
mod optimise;
mod optimise_input;
mod parse_cli;
mod parse_corpus;
mod parse_robustness;
mod printable;
mod printable_reports;
mod psd_checks;
mod qualify;
mod random_cli;
mod random_damping;
mod random_reference;
mod realworld_results;
mod report;
mod shock;
mod shock_report;
mod shock_verify;
mod static_loads;
mod uff;
mod uncertainty;
mod uncertainty_report;
mod verify;
mod verify_op2;
mod web_api;
mod web_browser;
mod web_workflows;
