//! Any bytes read as a UFF file: curves or an error, never a panic.
#![no_main]

use isoverify::testdata::uff::parse;
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(m) = parse(data, Path::new("fuzz.uff")) {
        for c in &m.curves {
            let _ = serde_json::to_string(&c.json());
        }
    }
});
