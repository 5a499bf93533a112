//! The uncertainty report: the files it writes, the same bytes twice, and a page that renders
//! in headless Chromium with its histograms and tornado charts.

use crate::common;
use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;

const SOBOL: &str = r#"
[uncertainty]
samples = 256
seed = 4
method = "sobol"
outputs = ["frequency.mode.1", "rms.flat-z.cg.acceleration.T3"]
[[uncertainty.parameter]]
target = "isolator.*.stiffness"
distribution = "uniform"
tolerance = 0.15
[[uncertainty.parameter]]
target = "damping.modal_ratio"
distribution = "lognormal"
cov = 0.2
[[uncertainty.limit]]
output = "frequency.mode.1"
below = 14.0
"#;

/// Writes the paper's model with `section` appended into `dir` and runs `uncertainty` on it
/// into `dir/report`.
fn run_study(dir: &Path, section: &str) {
    let model = dir.join("model.toml");
    std::fs::write(&model, format!("{}\n{section}", vane_text())).unwrap();
    let out = isoverify(&[
        "uncertainty",
        model.to_str().unwrap(),
        "-o",
        dir.join("report").to_str().unwrap(),
    ]);
    assert_exit(&out, 0);
}

fn report(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    run_study(dir, SOBOL);
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir.join("report"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap();
            (p, bytes)
        })
        .collect()
}

#[test]
fn report_has_tables_histograms_and_tornados_and_the_same_bytes_twice() {
    let dir = temp_dir("uncertainty-report");
    let first = report(&dir);
    let names: Vec<String> = first
        .iter()
        .map(|(p, _)| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "histogram_frequency_mode_1.png",
            "histogram_rms_flat-z_cg_acceleration_T3.png",
            "report.html",
            "report.md",
            "tornado_frequency_mode_1.png",
            "tornado_rms_flat-z_cg_acceleration_T3.png",
        ]
    );
    assert_eq!(first, report(&dir), "byte-identical on a second run");
    let md = String::from_utf8(first[3].1.clone()).unwrap();
    for expected in [
        "## Exceedance",
        "| `frequency.mode.1` | below 14 |",
        "## Sobol indices",
        "| `rms.flat-z.cg.acceleration.T3` | `damping.modal_ratio` |",
        "truncated at ±4σ",
    ] {
        assert!(md.contains(expected), "report.md lacks {expected}:\n{md}");
    }
}

/// Opens report.html in headless Chromium: the page renders, every plot is embedded and drawn.
#[test]
fn report_renders_in_chromium() {
    let Some(chromium) = chromium() else {
        skip::skip(
            "uncertainty report_renders_in_chromium",
            "no Chromium",
            "install Debian's chromium or set ISOVERIFY_CHROMIUM",
        );
        return;
    };
    let dir = temp_dir("uncertainty-browser");
    let files = report(&dir);
    let html = dir.join("report/report.html");
    let flags = CHROMIUM_FLAGS;
    let profile = format!("--user-data-dir={}", dir.join("profile").display());
    let url = format!("file://{}", html.display());
    let dom = Command::new(&chromium)
        .args(flags)
        .arg(&profile)
        .args(["--dump-dom", &url])
        .output()
        .expect("run chromium");
    let dom = String::from_utf8_lossy(&dom.stdout);
    assert!(
        dom.contains("Uncertainty: Vane 1958"),
        "{}",
        &dom[..dom.len().min(500)]
    );
    let plots = files
        .iter()
        .filter(|(p, _)| p.extension().is_some_and(|e| e == "png"))
        .count();
    assert_eq!(plots, 4);
    assert_eq!(
        dom.matches("<img src=\"data:image/png;base64,").count(),
        plots
    );
    let shot = dir.join("shot.png");
    let status = Command::new(&chromium)
        .args(flags)
        .arg(&profile)
        .args([
            "--window-size=1200,4000",
            &format!("--screenshot={}", shot.display()),
            &url,
        ])
        .output()
        .expect("run chromium");
    assert!(shot.exists(), "{}", String::from_utf8_lossy(&status.stderr));
    // The histograms' and tornados' blue bars show only if the images were drawn.
    let img = image::open(&shot).unwrap().to_rgb8();
    let blue = img
        .pixels()
        .filter(|p| p.0[2] > 200 && p.0[0] < 140 && p.0[1] < 140)
        .count();
    assert!(
        blue > 20_000,
        "the screenshot shows the plots ({blue} blue pixels)"
    );
}

/// The paper's box is symmetric about its CG plane, so under z an isolator's r force is zero
/// whatever the mounts' scatter: the solver's 1e-12 N beside a 6668 N p force is round-off and
/// said so. A rotation keeps its own unit (rad/s², not g: the ASD's g²/Hz is linear).
#[test]
fn round_off_outputs_are_said_to_be_and_rotations_keep_their_units() {
    let dir = temp_dir("uncertainty-round-off");
    run_study(
        &dir,
        "[uncertainty]\nsamples = 64\nseed = 3\noutputs = [\"rms.flat-z.isolator:I.force.p\", \
         \"rms.flat-z.isolator:I.force.r\", \"rms.flat-z.cg.acceleration.R1\"]\n\
         [[uncertainty.parameter]]\ntarget = \"isolator.*.stiffness\"\ndistribution = \"uniform\"\n\
         tolerance = 0.15\n",
    );
    let md = std::fs::read_to_string(dir.join("report/report.md")).unwrap();
    let row = |name: &str| {
        md.lines()
            .find(|l| l.starts_with(&format!("| `{name}` |")))
            .unwrap_or_else(|| panic!("no row {name}:\n{md}"))
            .to_string()
    };
    assert!(
        row("rms.flat-z.isolator:I.force.r")
            .starts_with("| `rms.flat-z.isolator:I.force.r` | N | round-off (< "),
        "{md}"
    );
    let p = row("rms.flat-z.isolator:I.force.p");
    assert!(
        p.starts_with("| `rms.flat-z.isolator:I.force.p` | N | 6668 |"),
        "{p}"
    );
    assert!(
        row("rms.flat-z.cg.acceleration.R1")
            .starts_with("| `rms.flat-z.cg.acceleration.R1` | rad/s² |"),
        "{md}"
    );
}
