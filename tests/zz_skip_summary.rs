//! The last test target of `cargo test` (targets run in name order): prints the tests this run
//! skipped and how to enable them, then clears the log. A plain `main` (`harness = false` in
//! Cargo.toml), so cargo shows what it prints.

#[allow(dead_code)]
#[path = "suite/common/skip.rs"]
mod skip;

fn main() {
    let log = skip::log_path();
    let Ok(text) = std::fs::read_to_string(&log) else {
        println!("No test skipped.");
        return;
    };
    let _ = std::fs::remove_file(&log);
    let lines: Vec<&str> = text.lines().collect();
    // A test that lacks two things logs two lines; count the tests.
    let mut tests: Vec<&str> = lines
        .iter()
        .filter_map(|l| l.strip_prefix("SKIPPED ")?.split(": ").next())
        .collect();
    tests.sort_unstable();
    tests.dedup();
    println!(
        "\n{} test(s) SKIPPED — they did not run (CI sets {}=1, under which a skip fails):",
        tests.len(),
        skip::REQUIRE_ALL
    );
    for line in lines {
        println!("  {line}");
    }
}
