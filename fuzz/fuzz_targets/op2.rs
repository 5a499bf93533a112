//! Any bytes read as an OP2 (the first four made a 32-bit little-endian marker, so the bytes
//! reach the record and table readers): results or an error, never a panic.
#![no_main]

use isoverify::nastran::results::{ParseOptions, parse_reader};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let mut bytes = vec![4, 0, 0, 0, 3, 0, 0, 0, 4, 0, 0, 0];
    bytes.extend_from_slice(data);
    if let Ok(results) = parse_reader(&bytes[..], Path::new("fuzz.op2"), &ParseOptions::default()) {
        let _ = serde_json::to_string(&results);
    }
});
