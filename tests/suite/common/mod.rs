//! Helpers shared by the integration tests: fixture paths, temporary model files, running the
//! binary.
#![allow(dead_code)]

pub mod command;
pub mod op2_pynastran;
pub mod skip;

use std::path::{Path, PathBuf};
use std::process::Output;

pub fn fixture(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .join(rel)
}

/// The text of a fixture file.
pub fn fixture_text(rel: &str) -> String {
    std::fs::read_to_string(fixture(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

pub fn vane_text() -> String {
    std::fs::read_to_string(fixture("vane1958/model.toml")).expect("vane1958 fixture")
}

/// A fresh directory under the system temp dir, unique per test name.
pub fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("isoverify-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Writes `text` as `model.toml` in a fresh temp dir and returns its path.
pub fn temp_model(name: &str, text: &str) -> PathBuf {
    let path = temp_dir(name).join("model.toml");
    std::fs::write(&path, text).expect("write model");
    path
}

/// What tests/pynastran_op2.py (pyNastran 1.4.1 under `ISOVERIFY_PYTHON`) prints for `op2`;
/// None, recorded as a skip, without it.
pub fn pynastran(op2: &Path) -> Option<serde_json::Value> {
    let python = skip::env_path(
        "ISOVERIFY_PYTHON",
        &format!("pyNastran reading {}", op2.display()),
        "a Python with pyNastran; `.ci/run` installs it",
    )?;
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/pynastran_op2.py");
    let out = command::run_ok(std::process::Command::new(python).arg(script).arg(op2));
    Some(serde_json::from_slice(&out.stdout).unwrap())
}

/// `isoverify ARGS` run in the crate's root, so fixture paths are relative and no output names
/// the machine.
pub fn run_in_root(args: &[&str]) -> Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_isoverify"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run isoverify")
}

pub fn isoverify(args: &[&str]) -> Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_isoverify"))
        .args(args)
        .output()
        .expect("run isoverify")
}

/// `isoverify verify MODEL --solver SOLVER [--analysis ANALYSIS] --exe EXE -o CASE`.
pub fn verify(
    model: &Path,
    solver: &str,
    analysis: Option<&str>,
    exe: &Path,
    case: &Path,
) -> Output {
    let mut args = vec!["verify", model.to_str().unwrap(), "--solver", solver];
    if let Some(analysis) = analysis {
        args.extend(["--analysis", analysis]);
    }
    args.extend(["--exe", exe.to_str().unwrap(), "-o", case.to_str().unwrap()]);
    isoverify(&args)
}

/// `isoverify verify MODEL --solver msc --exe EXE -o CASE`.
pub fn verify_msc(model: &Path, exe: &Path, case: &Path) -> Output {
    verify(model, "msc", None, exe, case)
}

/// Writes an executable shell script: a stand-in for a solver.
pub fn write_script(path: &Path, text: &str) {
    use std::os::unix::fs::PermissionsExt;
    std::fs::write(path, text).expect("write script");
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o755)).expect("chmod");
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `isoverify correlate MODEL PLAN --json EXTRA…`: the process and its JSON (Null when stdout
/// is no JSON).
pub fn correlate_json(model: &Path, plan: &Path, extra: &[&str]) -> (Output, serde_json::Value) {
    let mut args = vec![
        "correlate",
        model.to_str().expect("utf-8 path"),
        plan.to_str().expect("utf-8 path"),
        "--json",
    ];
    args.extend(extra);
    let out = isoverify(&args);
    let json = serde_json::from_str(&stdout(&out)).unwrap_or(serde_json::Value::Null);
    (out, json)
}

/// Relative difference |a − b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Asserts the exit code, showing both streams when it is not the expected one.
pub fn assert_exit(out: &Output, code: i32) {
    assert_eq!(
        out.status.code(),
        Some(code),
        "stdout:\n{}\nstderr:\n{}",
        stdout(out),
        stderr(out)
    );
}

/// Headless Chromium: `ISOVERIFY_CHROMIUM`, else Debian's usual paths; None when absent (the
/// caller prints SKIPPED).
pub fn chromium() -> Option<PathBuf> {
    std::env::var_os("ISOVERIFY_CHROMIUM")
        .map(PathBuf::from)
        .or_else(|| {
            ["/usr/bin/chromium", "/usr/bin/chromium-browser"]
                .iter()
                .map(PathBuf::from)
                .find(|p| p.exists())
        })
}

/// Chromium's flags for a quiet headless run in a container.
pub const CHROMIUM_FLAGS: [&str; 8] = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--hide-scrollbars",
];

/// The GUI's first optimisation problem (`optimisation.js`'s example) as TOML: one stiffness
/// scale on the paper's four isolators for a 20 Hz first mode, every mode above 10 Hz.
pub const GUI_EXAMPLE_OPTIMISE: &str = "[optimise]\nmax_evaluations = 100\nseed = 1\n\
     [[optimise.variable]]\nname = \"scale\"\nkind = \"stiffness\"\nisolators = [\"I\", \"II\", \"III\", \"IV\"]\nrange = [0.5, 2.0]\n\
     [[optimise.objective]]\nkind = \"frequency\"\nmode = 1\ntarget_hz = 20.0\n\
     [[optimise.constraint]]\nkind = \"band\"\nmodes = \"all\"\nat_least_hz = 10.0\n";
