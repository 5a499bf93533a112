//! `report.md`: what a certification reviewer reads — provenance, the model, the paper's tables
//! with differences, the verdict per tolerance with its floor, and the plots.

use super::plots::psd_file_name;
use super::{Report, ReportFormat, tables};
use crate::compare::Verdict;
use crate::error::Result;
use std::fmt::Write;

pub struct Markdown;

impl ReportFormat for Markdown {
    fn file_name(&self) -> &'static str {
        "report.md"
    }

    fn render(&self, r: &Report) -> Result<Vec<u8>> {
        Ok(markdown(r).into_bytes())
    }
}

fn verdict_word(v: Verdict) -> &'static str {
    match v {
        Verdict::Pass => "PASS",
        Verdict::Fail => "FAIL",
    }
}

fn vec3(v: &[f64]) -> String {
    format!(
        "({})",
        v.iter()
            .map(|x| format!("{x}"))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// The sections of the report, in order (their anchors are GitHub's and `report.html`'s).
const PROVENANCE: &str = "Provenance";
const MODEL: &str = "Model";
const MODES: &str = "Normal modes (cf. the paper's Tables 6 and 7)";
const RANDOM: &str = "Random response (cf. the paper's Table 8)";
const CHECKS: &str = "Checks";
const WARNINGS: &str = "Warnings";
const PLOTS: &str = "Plots";

/// A heading's anchor as GitHub and `report.html` make it: lower case, spaces to hyphens, other
/// punctuation dropped.
pub fn anchor(heading: &str) -> String {
    heading
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c.to_ascii_lowercase()),
            _ => None,
        })
        .collect()
}

/// One screen for the reviewer: the verdict, the worst value of each check kind against its
/// limit, every failure, and the plots that carry the most: the first frequency comparison and
/// the PSD with the largest difference.
fn summary(s: &mut String, r: &Report) {
    let c = r.comparison;
    let _ = writeln!(
        s,
        "## Summary\n\n| check | count | failed | worst value | limit | unit | where |\n|---|---:|---:|---:|---:|---|---|"
    );
    for k in tables::worst_per_kind(c) {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.3e} | {} | {} | {} |",
            k.kind,
            k.checks,
            k.failed,
            k.worst.value,
            tables::limit_text(k.worst),
            k.worst.unit,
            k.worst.subject
        );
    }
    let failing = tables::failing_lines(c, "- **", "**");
    if failing.is_empty() {
        let _ = writeln!(s, "\nNo check failed.\n");
    } else {
        let _ = writeln!(s, "\nFailing checks:\n\n{}\n", failing.join("\n"));
    }
    let worst_psd = c
        .psd
        .iter()
        .filter(|p| !p.round_off)
        .max_by(|a, b| a.max_db.total_cmp(&b.max_db))
        .map(psd_file_name);
    let first_frequencies = r
        .plots
        .iter()
        .find(|p| p.file_name.starts_with("frequencies_"));
    let worst = r
        .plots
        .iter()
        .find(|p| Some(&p.file_name) == worst_psd.as_ref());
    for p in first_frequencies.into_iter().chain(worst) {
        let _ = writeln!(s, "![{}]({})\n", p.title, p.file_name);
    }
}

/// The list of sections, linked.
fn contents(s: &mut String, c: &crate::compare::Comparison, plots: bool) {
    let _ = writeln!(s, "## Contents\n");
    let sections = [
        (PROVENANCE, true),
        (MODEL, true),
        (MODES, !c.mode_sets.is_empty()),
        (RANDOM, !c.rms.is_empty()),
        (CHECKS, true),
        (WARNINGS, !c.warnings.is_empty()),
        (PLOTS, plots),
    ];
    for (title, present) in sections {
        if present {
            let _ = writeln!(s, "- [{title}](#{})", anchor(title));
        }
    }
    let _ = writeln!(s);
}

pub fn markdown(r: &Report) -> String {
    let (m, c) = (r.model, r.comparison);
    let u = &m.units;
    let mut s = String::new();
    let _ = writeln!(s, "# Verification report: {}\n", m.title);
    let failed = c.checks.iter().filter(|k| !k.pass).count();
    let _ = writeln!(
        s,
        "**Verdict: {}** — {} checks, {} failed, tolerance set `{}`.\n",
        verdict_word(c.verdict),
        c.checks.len(),
        failed,
        c.tolerances.name
    );

    summary(&mut s, r);
    contents(&mut s, c, !r.plots.is_empty());
    let _ = writeln!(s, "## {PROVENANCE}\n\n| item | value |\n|---|---|");
    let _ = writeln!(
        s,
        "| isoverify | {} (commit {}) |",
        env!("CARGO_PKG_VERSION"),
        env!("ISOVERIFY_GIT_COMMIT")
    );
    let _ = writeln!(s, "| command | `{}` |", r.command);
    let _ = writeln!(
        s,
        "| model | `{}` sha256 `{}` |",
        m.source.path.display(),
        m.source.sha256
    );
    for f in &c.fe_files {
        let _ = writeln!(
            s,
            "| FE file | `{}` sha256 `{}`; {} {}{}{} |",
            f.path.display(),
            f.sha256,
            f.solver,
            f.version.as_deref().unwrap_or(""),
            f.run_date
                .as_deref()
                .map(|d| format!(", run {d}"))
                .unwrap_or_default(),
            f.excitation
                .as_deref()
                .map(|e| format!(", excitation {e}"))
                .unwrap_or_default()
        );
    }
    let t = &c.tolerances;
    let _ = writeln!(
        s,
        "| tolerances | `{}`: frequency ≤ {} %, MAC ≥ {}, cross-orthogonality diagonal ≥ {} and off-diagonal ≤ {}, RMS ≤ {} %, PSD ≤ {} dB within {} dB of the curve's peak and per 1/3-octave band holding ≥ {} % of the mean square, generalised mass ±{}, mass properties ±{} |\n",
        t.name,
        t.frequency_pct,
        t.mac_min,
        t.cross_orthogonality_diagonal_min,
        t.cross_orthogonality_off_diagonal_max,
        t.rms_pct,
        t.psd_db,
        t.psd_dynamic_range_db,
        t.psd_band_share * 100.0,
        t.generalized_mass,
        t.mass_properties
    );

    let _ = writeln!(s, "## {MODEL}\n");
    let b = &m.body;
    let _ = writeln!(
        s,
        "Units {}, {}, {} (force {}). Body mass {} {}, CG {} {}, inertia at the CG [{}]: xx {}, yy {}, zz {}, xy {}, xz {}, yz {} (xy = ∫xy dm).\n",
        u.length_symbol(),
        u.mass.symbol(),
        u.time,
        u.force_symbol(),
        b.mass,
        u.mass.symbol(),
        vec3(b.cg.as_slice()),
        u.length_symbol(),
        u.inertia_symbol(),
        b.inertia.xx,
        b.inertia.yy,
        b.inertia.zz,
        b.inertia.xy,
        b.inertia.xz,
        b.inertia.yz
    );
    let _ = writeln!(
        s,
        "| isolator | elastic centre [{}] | p (axial) | q | r | kp, kq, kr [{}] | cp, cq, cr |\n|---|---|---|---|---|---|---|",
        u.length_symbol(),
        u.stiffness_symbol()
    );
    for i in &m.isolators {
        let axis = |k: usize| vec3(i.axes.column(k).as_slice());
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} |",
            i.name,
            vec3(i.position.as_slice()),
            axis(0),
            axis(1),
            axis(2),
            vec3(&i.stiffness),
            i.damping.map_or("–".into(), |d| vec3(&d))
        );
    }
    let d = &m.damping;
    let _ = writeln!(
        s,
        "\nDamping: modal ratio {}, Rayleigh {}, structural {}.",
        d.modal_ratio
            .as_ref()
            .map_or("none".into(), |z| format!("{z:?}")),
        d.rayleigh
            .map_or("none".into(), |(a, b)| format!("α = {a}, β = {b}")),
        d.structural.map_or("none".into(), |g| format!("G = {g}"))
    );
    for p in &m.points {
        let _ = writeln!(
            s,
            "\nResponse point `{}` at {} {}.",
            p.name,
            vec3(p.position.as_slice()),
            u.length_symbol()
        );
    }
    for e in &m.excitations {
        let unit = match e.asd.unit {
            crate::model::AsdUnit::GSquaredPerHz => "g²/Hz",
            crate::model::AsdUnit::ModelUnits => "(length/s²)²/Hz",
        };
        let _ = writeln!(
            s,
            "\nExcitation `{}`: base acceleration along {}, ASD breakpoints (Hz, {unit}) {:?}, interpolated log-log.",
            e.name,
            vec3(e.direction.as_slice()),
            e.asd.points
        );
    }
    let _ = writeln!(s);

    if !c.mode_sets.is_empty() {
        let _ = writeln!(s, "## {MODES}");
        for set in &c.mode_sets {
            let _ = writeln!(s, "{}", tables::mode_set_text(set, r.native));
        }
    }
    if !c.rms.is_empty() {
        let _ = writeln!(s, "## {RANDOM}\n\n{}", tables::rms_table(c));
        let _ = writeln!(s, "### PSD curves\n\n{}", tables::psd_table(c));
    }
    let _ = writeln!(
        s,
        "## {CHECKS}\n\nEach value beside its limit and the floor the FE data can resolve.\n\n{}",
        tables::checks_table(c)
    );
    if !c.warnings.is_empty() {
        let _ = writeln!(s, "## {WARNINGS}\n");
        for w in &c.warnings {
            let _ = writeln!(s, "- {w}");
        }
        let _ = writeln!(s);
    }
    if !r.plots.is_empty() {
        let _ = writeln!(s, "## {PLOTS}\n");
        for p in &r.plots {
            let _ = writeln!(s, "### {}\n\n![{}]({})\n", p.title, p.title, p.file_name);
        }
    }
    s
}
