//! The verification report of the stored shock case: its "Shock pulses against FE" section
//! (per pulse and FE file the responses and SRS tables and two figures) and its "Sustained
//! loads against FE" section, the same bytes on every run; a case without shock or static runs
//! has neither.

use crate::common::{assert_exit, run_in_root, temp_dir};
use std::path::Path;

/// `check CASE -o DIR` from the project root; report.md and report.html.
fn check_report(case: &str, dir: &Path) -> (String, String) {
    let out = run_in_root(&["check", case, "-o", dir.to_str().unwrap()]);
    assert_exit(&out, 0);
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
    (read("report.md"), read("report.html"))
}

/// The Markdown table row that starts with `cells`.
fn row<'a>(md: &'a str, cells: &str) -> &'a str {
    md.lines()
        .find(|l| l.starts_with(cells))
        .unwrap_or_else(|| panic!("no row {cells}"))
}

/// The section of `md` from the heading `title` to the next heading of its level.
fn section<'a>(md: &'a str, title: &str) -> &'a str {
    let start = md
        .find(&format!("\n## {title}\n"))
        .unwrap_or_else(|| panic!("no section {title}"));
    let rest = &md[start + 1..];
    &rest[..rest[3..].find("\n## ").map_or(rest.len(), |n| n + 4)]
}

const TRAPEZOID_RUN: &str = "trapezoid-z_model_nastran95_shock_trapezoid-z";

#[test]
fn shock_case_report_shows_the_pulses_and_sustained_loads_against_fe() {
    let dir = temp_dir("shock-report");
    let (md, html) = check_report("fixtures/asymmetric-shock", &dir);
    let shock = section(&md, "Shock pulses against FE");
    let trapezoid = &shock[shock
        .find("### trapezoid-z: model_nastran95_shock_trapezoid-z.out")
        .unwrap()..];
    // The CG's z displacement relative to the base peaks at 0.58883 mm, the FE 0.036 % low.
    let z = row(
        trapezoid,
        "| cg | displacement | T3 | relative | mm | 0.58883 | 0.58861 | -0.03649",
    );
    assert!(z.contains("| 0.01234 | 0.01225 | -0.31"), "{z}");
    // NASTRAN-95's three-step load average lowers the end of the 5 ms rise by 1/60 of the
    // peak: the base input's history differs by 100/60 % = 1.6667 %; the plateau leaves its
    // time of peak unjudged.
    let base = row(
        trapezoid,
        "| base | acceleration | drive | absolute | mm/s² | 39227 | 39227 |",
    );
    assert!(base.contains("| not judged | 1.6667 |"), "{base}");
    // The input's SRS, worst at 912.3 Hz, within its floor.
    row(trapezoid, "| base | drive | -0.1788 | 912.3 | 0.2109 |");
    // The tabulated pulse: the base input's peak 1.1667 % low at the 4 ms corner.
    let table = &shock[shock
        .find("### table-y: model_nastran95_shock_table-y.out")
        .unwrap()..];
    row(
        table,
        "| base | acceleration | drive | absolute | mm/s² | 49033 | 48461 | -1.1667 |",
    );
    // The two figures of each run, in the shock section and not again under "Plots".
    for kind in ["time", "srs"] {
        for run in [TRAPEZOID_RUN, "table-y_model_nastran95_shock_table-y"] {
            let file = format!("shock_{kind}_{run}.png");
            assert_eq!(shock.matches(&format!("]({file})")).count(), 1, "{file}");
            assert_eq!(md.matches(&format!("]({file})")).count(), 1, "{file}");
            let png = std::fs::read(dir.join(&file)).unwrap();
            assert!(png.starts_with(b"\x89PNG"), "{file}");
        }
    }
    assert!(shock.contains(
        "*Figure 4: Shock trapezoid-z, model_nastran95_shock_trapezoid-z.out: the base input and the CG's largest response, the CG's absolute acceleration T3"
    ));
    // Sustained loads: both solvers print 371.914 N along p for base-front-left under 9 g
    // forward, judged on the largest isolator force of the load.
    let sustained = section(&md, "Sustained loads against FE");
    for file in ["model_mystran_static.F06", "model_nastran95_static.out"] {
        let at = sustained
            .find(&format!("### crash-forward: {file}"))
            .unwrap();
        row(
            &sustained[at..],
            "| base-front-left | force | p | N | 371.914 | 371.914 | 394.831 |",
        );
    }
    // The HTML carries the sections, every image first in a numbered figure.
    for title in ["Shock pulses against FE", "Sustained loads against FE"] {
        assert!(html.contains(&format!(">{title}</h2>")), "{title}");
    }
    let images = html.matches("<img ").count();
    assert_eq!(html.matches("<figure>\n<img ").count(), images);
    assert!(html.contains("<figcaption>Figure 5: Shock trapezoid-z"));

    // The same bytes, text and PNG, on a second run.
    let again = temp_dir("shock-report-again");
    check_report("fixtures/asymmetric-shock", &again);
    for entry in std::fs::read_dir(&dir).unwrap() {
        let name = entry.unwrap().file_name();
        assert_eq!(
            std::fs::read(dir.join(&name)).unwrap(),
            std::fs::read(again.join(&name)).unwrap(),
            "{name:?}"
        );
    }
}

#[test]
fn a_case_without_shock_or_static_runs_has_no_such_sections() {
    let dir = temp_dir("shock-report-none");
    let (md, html) = check_report("fixtures/vane1958", &dir);
    for text in [&md, &html] {
        assert!(!text.contains("Shock pulses against FE"));
        assert!(!text.contains("Sustained loads against FE"));
        assert!(!text.contains("shock_time_"));
    }
}
