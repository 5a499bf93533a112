//! Any bytes read as a Nastran deck by `import`: a model or an error, never a panic.
#![no_main]

use isoverify::import::{Options, import};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let dir = std::env::temp_dir().join(format!("isoverify-fuzz-import-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    let deck = dir.join("deck.bdf");
    if std::fs::write(&deck, data).is_err() {
        return;
    }
    let options = Options {
        units: ["mm".into(), "Mg".into(), "s".into()],
        subcase: None,
    };
    let _ = import(&deck, &dir.join("model.toml"), &options);
});
