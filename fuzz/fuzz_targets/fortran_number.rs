//! The Fortran number grammar on any text: a value or a refusal, and a value only when the
//! grammar covered some of the text.
#![no_main]

use isoverify::nastran::results::{fortran_number, parse_fortran_number};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok((rest, number)) = fortran_number(text) {
            assert_eq!(number.len() + rest.len(), text.len());
        }
        let _ = parse_fortran_number(text);
    }
});
