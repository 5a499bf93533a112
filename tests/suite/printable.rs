//! The report as a document one signs: the paper's case printed to A4 by headless Chromium fits
//! in ten pages, every image sits in a numbered `<figure>` with its caption, and the title block
//! comes from `--document` (or `document.toml` beside the model) with no date unless given.

use crate::common;
use common::*;

#[test]
fn paper_case_prints_to_at_most_ten_a4_pages_with_every_image_captioned() {
    let Some(chromium) = chromium() else {
        skip::skip(
            "paper_case_prints_to_at_most_ten_a4_pages_with_every_image_captioned",
            "no Chromium",
            "install Debian's chromium or set ISOVERIFY_CHROMIUM",
        );
        return;
    };
    let dir = temp_dir("printable");
    let out = run_in_root(&["check", "fixtures/vane1958", "-o", dir.to_str().unwrap()]);
    assert_exit(&out, 0);
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();

    // Every <img> is the first thing inside a <figure>, followed by its numbered caption.
    let images = html.matches("<img ").count();
    assert!(images >= 9, "the paper's case has its plots: {images}");
    assert_eq!(html.matches("<figure>\n<img ").count(), images);
    for (n, _) in html.match_indices("<figure>\n<img ") {
        let rest = &html[n..];
        let end = rest.find("</figure>").expect("figure closed");
        assert!(
            rest[..end].contains("<figcaption>Figure "),
            "a figure without its caption: {}",
            &rest[..200.min(end)]
        );
    }
    for n in 1..=images {
        assert!(
            html.contains(&format!("<figcaption>Figure {n}: ")),
            "Figure {n}"
        );
    }
    assert!(html.contains("<figcaption>Table 1"), "tables are numbered");

    let pages = crate::printable_reports::pdf_pages(&chromium, &dir.join("report.html"), &dir);
    assert!(
        (1..=10).contains(&pages),
        "{pages} A4 pages, want at most 10"
    );
}

#[test]
fn title_block_comes_from_the_document_file_with_no_date_unless_given() {
    let dir = temp_dir("title-block");
    let document = dir.join("doc.toml");
    std::fs::write(
        &document,
        "id = \"VR-1958-01\"\nrevision = \"B\"\nprepared = \"A. Analyst\"\n",
    )
    .unwrap();
    let report = dir.join("report");
    let out = run_in_root(&[
        "report",
        "fixtures/vane1958/model.toml",
        "fixtures/vane1958/mystran/model_mystran_modes.F06",
        "-o",
        report.to_str().unwrap(),
        "--document",
        document.to_str().unwrap(),
    ]);
    assert_exit(&out, 0);
    let md = std::fs::read_to_string(report.join("report.md")).unwrap();
    let version = env!("CARGO_PKG_VERSION");
    assert!(
        md.contains(&format!(
            "| VR-1958-01 | B | | isoverify {version} (commit "
        )),
        "{}",
        &md[..600.min(md.len())]
    );
    assert!(
        md.contains("| A. Analyst | | |"),
        "prepared, checked, approved"
    );
    let html = std::fs::read_to_string(report.join("report.html")).unwrap();
    assert!(html.contains("content:\"VR-1958-01 rev. B — Verification report"));

    // A field the title block does not have is bad input: exit 2, the file named, nothing written.
    std::fs::write(&document, "id = \"x\"\nauthor = \"someone\"\n").unwrap();
    let bad = dir.join("bad");
    let out = run_in_root(&[
        "report",
        "fixtures/vane1958/model.toml",
        "fixtures/vane1958/mystran/model_mystran_modes.F06",
        "-o",
        bad.to_str().unwrap(),
        "--document",
        document.to_str().unwrap(),
    ]);
    assert_exit(&out, 2);
    assert!(stderr(&out).contains("doc.toml"), "{}", stderr(&out));
    assert!(stderr(&out).contains("line 2"), "{}", stderr(&out));
    assert!(!bad.join("report.md").exists());
}
