//! The verification report: deterministic bytes, snapshots of what a reviewer reads, a browser
//! that renders it, and no partial report on bad input.

use crate::common;
use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;

const MYSTRAN_MODES: &str = "fixtures/vane1958/mystran/model_mystran_modes.F06";
const NASTRAN95_RANDOM: &str = "fixtures/vane1958/nastran95/model_nastran95_random_flat-z.out";
const MODEL: &str = "fixtures/vane1958/model.toml";

fn report(dir: &Path) -> std::process::Output {
    run_in_root(&[
        "report",
        MODEL,
        MYSTRAN_MODES,
        NASTRAN95_RANDOM,
        "-o",
        dir.to_str().unwrap(),
    ])
}

/// The build's commit changes with every commit; everything else in the report must not.
fn without_commit(text: &str) -> String {
    text.lines()
        .map(|l| {
            if l.starts_with("| isoverify |") {
                "| isoverify | [version and commit] |"
            } else {
                l
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
        .replace(env!("ISOVERIFY_GIT_COMMIT"), "[commit]")
}

fn files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    v.sort();
    v
}

#[test]
fn same_inputs_give_byte_identical_reports() {
    // The same directory twice: the command line (in the provenance) names it.
    let dir = temp_dir("report-twice");
    let mut runs = Vec::new();
    for _ in 0..2 {
        let out = report(&dir);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        runs.push(
            files(&dir)
                .iter()
                .map(|p| (p.clone(), std::fs::read(p).unwrap()))
                .collect::<Vec<_>>(),
        );
    }
    let names: Vec<String> = runs[0]
        .iter()
        .map(|(p, _)| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    for expected in [
        "report.md",
        "report.html",
        "comparison.json",
        "frequencies_model_mystran_modes.png",
        "mac_model_mystran_modes.png",
        "cross_orthogonality_model_mystran_modes.png",
        "frequencies_model_nastran95_random_flat-z.png",
        "psd_flat-z_cg_acceleration_T3.png",
    ] {
        assert!(
            names.iter().any(|n| n == expected),
            "{expected} missing from {names:?}"
        );
    }
    assert_eq!(runs[0].len(), runs[1].len());
    for ((p, a), (_, b)) in runs[0].iter().zip(&runs[1]) {
        assert!(a == b, "{} differs between runs", p.display());
    }
    let a = dir;
    // The PNGs are real images of the declared size.
    let png = image::open(a.join("mac_model_mystran_modes.png")).unwrap();
    assert_eq!((png.width(), png.height()), (960, 640));
}

#[test]
fn report_markdown_snapshot() {
    let dir = temp_dir("report-snap");
    assert_eq!(report(&dir).status.code(), Some(0));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    // The output directory differs per run; the command line names it.
    let md = md.replace(dir.to_str().unwrap(), "[DIR]");
    insta::assert_snapshot!("vane1958_report_md", without_commit(&md));
}

/// Numbers to 9 significant figures: the snapshot guards the comparison's content and layout,
/// not the last bits of a sum that an equivalent reordering may change (byte-identity of
/// repeated runs is tested above).
fn rounded(v: serde_json::Value) -> serde_json::Value {
    use serde_json::Value;
    match v {
        Value::Number(n) if n.is_f64() => {
            let x = n.as_f64().unwrap_or(0.0);
            let r: f64 = format!("{x:.8e}").parse().unwrap_or(x);
            serde_json::json!(r)
        }
        Value::Array(a) => Value::Array(a.into_iter().map(rounded).collect()),
        Value::Object(o) => Value::Object(o.into_iter().map(|(k, v)| (k, rounded(v))).collect()),
        other => other,
    }
}

#[test]
fn compare_json_snapshot() {
    let out = run_in_root(&["compare", MODEL, MYSTRAN_MODES, NASTRAN95_RANDOM, "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let text = serde_json::to_string_pretty(&rounded(v)).unwrap();
    insta::assert_snapshot!("vane1958_compare_json", text);
}

#[test]
fn bad_paths_leave_no_partial_report() {
    let dir = temp_dir("report-bad");
    let target = dir.join("out");
    let out = run_in_root(&[
        "report",
        MODEL,
        "/nonexistent/run.f06",
        "-o",
        target.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(!target.exists(), "nothing written on bad input");
    // An output path that is a file, not a directory.
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let out = run_in_root(&["report", MODEL, MYSTRAN_MODES, "-o", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("a-file"), "{}", stderr(&out));
}

/// Opens report.html in headless Chromium and checks that the page renders with its plots.
#[test]
fn report_renders_in_chromium() {
    let Some(chromium) = chromium() else {
        skip::skip(
            "report_renders_in_chromium",
            "no Chromium",
            "install Debian's chromium or set ISOVERIFY_CHROMIUM",
        );
        return;
    };
    let dir = temp_dir("report-browser");
    assert_eq!(report(&dir).status.code(), Some(0));
    let html = dir.join("report.html");
    let profile = dir.join("profile");
    let shot = dir.join("shot.png");
    let flags = CHROMIUM_FLAGS;
    let url = format!("file://{}", html.display());
    let dom = Command::new(&chromium)
        .args(flags)
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(["--dump-dom", &url])
        .output()
        .expect("run chromium");
    let dom = String::from_utf8_lossy(&dom.stdout);
    assert!(
        dom.contains("Verification report"),
        "the page rendered: {}",
        &dom[..dom.len().min(500)]
    );
    let images = dom.matches("<img src=\"data:image/png;base64,").count();
    let plots = files(&dir)
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .count();
    assert!(plots >= 7);
    // Every plot, and again in the summary the first frequency plot and the worst PSD.
    assert_eq!(images, plots + 2, "every plot embedded");
    let status = Command::new(&chromium)
        .args(flags)
        .arg(format!("--user-data-dir={}", profile.display()))
        .args([
            "--window-size=1200,9000",
            &format!("--screenshot={}", shot.display()),
            &url,
        ])
        .output()
        .expect("run chromium");
    assert!(
        shot.exists(),
        "no screenshot: {}",
        String::from_utf8_lossy(&status.stderr)
    );
    // The plots' pure blue (native curves, MAC cells) shows only if the images were drawn.
    let img = image::open(&shot).unwrap().to_rgb8();
    let blue = img
        .pixels()
        .filter(|p| p.0[0] < 60 && p.0[1] < 60 && p.0[2] > 200)
        .count();
    assert!(
        blue > 2000,
        "the screenshot shows the plots ({blue} blue pixels)"
    );
}

/// Into a log (stdout is a pipe here) `check` prints the summary: the verdict, one line per
/// check kind with its worst value and limit, the failing checks; `--full` prints the tables.
#[test]
fn check_summarises_into_a_log_and_prints_tables_with_full() {
    let case = fixture("vane1958").display().to_string();
    let out = isoverify(&["check", &case]);
    assert_exit(&out, 0);
    let text = stdout(&out);
    assert!(
        text.contains("verdict: PASS (87 checks, 0 failed)"),
        "{text}"
    );
    let kinds: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("check "))
        .skip(1)
        .take_while(|l| !l.is_empty())
        .map(|l| l.split_whitespace().next().unwrap_or(""))
        .collect();
    assert_eq!(
        kinds,
        [
            "frequency",
            "mac",
            "generalized-mass",
            "cross-orthogonality",
            "mass-properties",
            "fe-frequency-lines",
            "rms",
            "psd",
            "psd-band"
        ]
    );
    // The RMS row names the worst: NASTRAN-95's CG acceleration, −6.5e-4 % against ≤ 0.01 %.
    assert!(
        text.contains("-6.53786e-4       ≤ 0.01 %     flat-z: cg acceleration T3"),
        "{text}"
    );
    assert!(text.lines().count() < 20, "{text}");
    assert!(!text.contains("| native mode |"));
    let full = stdout(&isoverify(&["check", "--full", &case]));
    assert!(full.contains("| native mode | FE mode |"), "{full}");
    assert!(full.lines().count() > 100);
    let out = isoverify(&["check", "--summary", "--full", &case]);
    assert_exit(&out, 2);
}
