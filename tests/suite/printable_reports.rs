//! Every report besides the paper's verification report (correlation, shock, optimisation,
//! uncertainty, the shock case's verification report, qualification) prints as a document:
//! each image inside a numbered `<figure>` with its caption, tables numbered, the title block
//! filled, and a bounded A4 page count when headless Chromium prints it (measured: 3, 6, 3, 9,
//! 17 and 2 pages).

use crate::common;
use common::*;
use std::path::Path;
use std::process::Command;

/// Each `<img>` is the first thing in a `<figure>` with its `Figure n:` caption.
fn assert_figures_captioned(html: &str, what: &str) {
    let images = html.matches("<img ").count();
    assert_eq!(
        html.matches("<figure>\n<img ").count(),
        images,
        "{what}: an image outside a figure"
    );
    for n in 1..=images {
        assert!(
            html.contains(&format!("<figcaption>Figure {n}: ")),
            "{what}: Figure {n}"
        );
    }
    assert!(
        html.contains("<div class=\"title-block\">"),
        "{what}: title block"
    );
}

/// The A4 pages Chromium prints `html` to.
pub(crate) fn pdf_pages(chromium: &Path, html: &Path, dir: &Path) -> usize {
    let pdf = dir.join("print.pdf");
    let out = Command::new(chromium)
        .args(CHROMIUM_FLAGS)
        .arg(format!("--user-data-dir={}", dir.join("profile").display()))
        .arg(format!("--print-to-pdf={}", pdf.display()))
        .arg("--no-pdf-header-footer")
        .arg(format!("file://{}", html.display()))
        .output()
        .expect("run chromium");
    let bytes = std::fs::read(&pdf)
        .unwrap_or_else(|e| panic!("no PDF ({e}): {}", String::from_utf8_lossy(&out.stderr)));
    let text = String::from_utf8_lossy(&bytes);
    text.match_indices("/Type /Page")
        .filter(|(i, _)| !text[i + 11..].starts_with('s'))
        .count()
}

#[test]
fn every_report_prints_with_its_figures_captioned_in_bounded_pages() {
    let Some(chromium) = chromium() else {
        skip::skip(
            "every_report_prints_with_its_figures_captioned_in_bounded_pages",
            "no Chromium",
            "install Debian's chromium or set ISOVERIFY_CHROMIUM",
        );
        return;
    };
    let root = temp_dir("printable-reports");
    let out = |name: &str| root.join(name).to_str().unwrap().to_string();
    // (command, the HTML it writes, at most this many pages, at least this many images)
    let cases: [(Vec<String>, &str, usize, usize); 6] = [
        (
            vec![
                "correlate".into(),
                "fixtures/vane1958/model.toml".into(),
                "fixtures/shaker-test/plan.toml".into(),
                "-o".into(),
                out("correlate"),
            ],
            "correlate/correlation.html",
            4,
            2,
        ),
        (
            vec![
                "shock".into(),
                "fixtures/vane1958-shock/model.toml".into(),
                "-o".into(),
                out("shock"),
            ],
            "shock/report.html",
            7,
            4,
        ),
        (
            vec![
                "optimise".into(),
                "fixtures/vane1958-optimise/model.toml".into(),
                "-o".into(),
                out("optimise"),
            ],
            "optimise/report.html",
            4,
            4,
        ),
        (
            vec![
                "uncertainty".into(),
                "fixtures/vane1958-uncertainty/model.toml".into(),
                "-o".into(),
                out("uncertainty"),
            ],
            "uncertainty/report.html",
            10,
            12,
        ),
        // The verification report of the stored shock case: its four shock figures among the
        // rest, and the 312 checks' table.
        (
            vec![
                "check".into(),
                "fixtures/asymmetric-shock".into(),
                "-o".into(),
                out("shock-check"),
            ],
            "shock-check/report.html",
            18,
            7,
        ),
        (
            vec!["qualify".into(), "-o".into(), out("qualify")],
            "qualify/qualification.html",
            3,
            0,
        ),
    ];
    for (args, html, max_pages, min_images) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let result = run_in_root(&args);
        assert!(
            matches!(result.status.code(), Some(0 | 1)),
            "{args:?}: {}",
            stderr(&result)
        );
        let path = root.join(html);
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            text.matches("<img ").count() >= min_images,
            "{html}: its plots"
        );
        assert_figures_captioned(&text, html);
        assert!(
            text.contains("<figcaption>Table 1"),
            "{html}: tables numbered"
        );
        let pages = pdf_pages(&chromium, &path, &root);
        assert!(
            (1..=max_pages).contains(&pages),
            "{html}: {pages} A4 pages, want at most {max_pages}"
        );
    }
    // The qualification kit names itself in its title block.
    let kit = std::fs::read_to_string(root.join("qualify/qualification.html")).unwrap();
    assert!(kit.contains("isoverify-TQ-"), "the kit's document id");
}
