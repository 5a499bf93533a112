//! Any bytes read as a punch file: results or an error, never a panic.
#![no_main]

use isoverify::nastran::results::{ParseOptions, parse_reader};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(results) = parse_reader(data, Path::new("fuzz.pch"), &ParseOptions::default()) {
        let _ = serde_json::to_string(&results);
    }
});
