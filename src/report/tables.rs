//! The comparison as Markdown tables, in the form of the paper's Tables 6–8 with differences.
//! The same text serves the terminal and `report.md`.

use crate::compare::{Check, Comparison, ModeComparison, Verdict, file_label};
use crate::model::Model;
use crate::solve::Modes;
use crate::solve::modal::DOF_NAMES;
use std::fmt::Write;

/// Fixed-point per cent with enough digits to show a 1e-5 % difference.
fn pct(v: f64) -> String {
    format!("{v:+.6}")
}

/// A Markdown table: the header row, the alignment row, then one line per row.
pub fn markdown_table(header: &str, align: &str, rows: impl IntoIterator<Item = String>) -> String {
    let mut s = format!("{header}\n{align}\n");
    for row in rows {
        s.push_str(&row);
        s.push('\n');
    }
    s
}

/// Paper Table 6: natural frequencies, FE vs native, with the difference and its floor.
pub fn frequency_table(c: &ModeComparison) -> String {
    markdown_table(
        "| native mode | FE mode | native [Hz] | FE [Hz] | difference [%] | floor [%] | MAC | subspace MAC |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|",
        c.pairs.iter().map(|p| {
            format!(
                "| {} | {} | {:.6} | {:.6} | {} | {:.1e} | {} | {} |",
                p.native_mode,
                p.fe_mode,
                p.native_hz,
                p.fe_hz,
                pct(p.delta_pct),
                p.frequency_floor_pct,
                p.mac.map_or("–".into(), |m| format!("{m:.6}")),
                p.subspace_mac.map_or("–".into(), |m| format!("{m:.6}")),
            )
        }),
    )
}

/// Paper Table 7: mass-normalised constituents at the CG, native beside FE, with differences.
/// FE signs are arbitrary, so each FE vector is shown with the sign that best matches.
pub fn constituent_table(c: &ModeComparison, native: &Modes) -> String {
    let mut s = String::new();
    let _ = write!(s, "| mode | Hz | source |");
    for d in DOF_NAMES {
        let _ = write!(s, " {d} |");
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "|---:|---:|---|{}", "---:|".repeat(6));
    for p in &c.pairs {
        let n = &native.modes[p.native_mode - 1];
        let fe = p.fe_shape;
        let _ = write!(s, "| {} | {:.3} | native |", n.number, n.frequency_hz);
        for v in n.shape {
            let _ = write!(s, " {} |", sig(v));
        }
        let _ = writeln!(s);
        if let Some(f) = fe {
            let sign = if f.iter().zip(n.shape).map(|(a, b)| a * b).sum::<f64>() < 0.0 {
                -1.0
            } else {
                1.0
            };
            let _ = write!(s, "| | | FE {} |", p.fe_mode);
            for v in f {
                let _ = write!(s, " {} |", sig(sign * v));
            }
            let _ = writeln!(s);
            if let Some(m) = p.subspace_mac {
                // Any basis of a repeated root is right; vector differences mean nothing there.
                // In the text column, so the numeric columns keep their width.
                let _ = writeln!(
                    s,
                    "| | | repeated root: compared as a subspace, subspace MAC {m:.9} | – | – | – | – | – | – |"
                );
            } else {
                let _ = write!(s, "| | | difference |");
                for (a, b) in f.iter().zip(n.shape) {
                    let _ = write!(s, " {} |", sig(sign * a - b));
                }
                let _ = writeln!(s);
            }
        }
    }
    s
}

/// Four significant figures like the paper, zero printed as 0.
fn sig(v: f64) -> String {
    if v.abs() < 1e-12 {
        "0".into()
    } else {
        format!("{v:.4e}")
    }
}

/// Paper Table 8: RMS FE vs native (on the model's grid, and integrated to convergence) with the
/// difference and its floor.
pub fn rms_table(c: &Comparison) -> String {
    markdown_table(
        "| excitation | point | quantity | component | units | native | native exact | FE | difference [%] | floor [%] |",
        "|---|---|---|---|---|---:|---:|---:|---:|---:|",
        c.rms.iter().map(|r| {
            format!(
                "| {} | {} | {} | {} | {} | {:.7e} | {:.7e} | {:.7e} | {} | {:.1e} |",
                r.excitation,
                r.point,
                r.quantity.name(),
                r.component,
                r.units,
                r.native,
                r.native_exact,
                r.fe,
                pct(r.delta_pct),
                r.floor_pct
            )
        }),
    )
}

/// Per curve: the dB difference over the frequencies within the dynamic range of its peak
/// (where, and how much of the curve lies below), the worst 1/3-octave band of mean square,
/// FRAC and the floor. A component at round-off is named as such: its RMS judges it.
pub fn psd_table(c: &Comparison) -> String {
    let rows = c.psd.iter().map(|p| {
        let curve = format!(
            "| {} | {} | {} | {} |",
            p.excitation,
            p.point,
            p.quantity.name(),
            p.component,
        );
        if p.round_off {
            return format!("{curve} round-off |{}", " – |".repeat(9));
        }
        format!(
            "{curve} {} | {:.1} | {:.2e} | {:.1} | {:.2e} | {:.0} | {:.1} | {:+.2e} | {:.9} | {:.1e} |",
            p.points,
            p.excluded_pct,
            p.max_db,
            p.max_at_hz,
            p.rms_db,
            p.band_hz,
            p.band_share_pct,
            p.band_db,
            p.frac,
            p.floor_db
        )
    });
    let mut s = markdown_table(
        "| excitation | point | quantity | component | points compared | below range [%] | max diff [dB] | at [Hz] | RMS diff [dB] | worst band [Hz] | band share [%] | band diff [dB] | FRAC | floor [dB] |",
        "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
        rows,
    );
    if let Some(p) = c.psd.iter().find(|p| p.round_off) {
        let _ = writeln!(
            s,
            "\nround-off: the curve lies below {} dB of the largest component at the point at every frequency (a component the drive leaves at round-off); its RMS check judges it.",
            p.dynamic_range_db
        );
    }
    s
}

/// The checks of one kind: how many, how many failed, and the one nearest its limit.
pub struct KindSummary<'a> {
    pub kind: &'static str,
    pub checks: usize,
    pub failed: usize,
    pub worst: &'a Check,
}

/// One row per check kind, in the order the kinds first appear: the value that comes nearest to
/// (or furthest past) its limit — the largest |value| of a ≤ check, the smallest of a ≥ check.
pub fn worst_per_kind(c: &Comparison) -> Vec<KindSummary<'_>> {
    let mut out: Vec<KindSummary> = Vec::new();
    for k in &c.checks {
        let closer = |w: &Check| {
            if k.at_least {
                k.value < w.value
            } else {
                k.value.abs() > w.value.abs()
            }
        };
        match out.iter_mut().find(|s| s.kind == k.kind) {
            Some(s) => {
                s.checks += 1;
                s.failed += usize::from(!k.pass);
                // A failure outranks a pass when choosing what to show.
                if (!k.pass && s.worst.pass) || (k.pass == s.worst.pass && closer(s.worst)) {
                    s.worst = k;
                }
            }
            None => out.push(KindSummary {
                kind: k.kind,
                checks: 1,
                failed: usize::from(!k.pass),
                worst: k,
            }),
        }
    }
    out
}

/// The verdict line: `verdict: PASS (91 checks, 0 failed)`.
pub fn verdict_line(c: &Comparison) -> String {
    format!(
        "verdict: {} ({} checks, {} failed)",
        match c.verdict {
            Verdict::Pass => "PASS",
            Verdict::Fail => "FAIL",
        },
        c.checks.len(),
        c.checks.iter().filter(|k| !k.pass).count()
    )
}

/// The limit as written in tables: `≤ 0.01`, `≥ 0.9999`.
pub fn limit_text(k: &Check) -> String {
    format!("{} {}", if k.at_least { "≥" } else { "≤" }, k.limit)
}

/// One line per failing check: `{before}kind{after} subject: value (limit …)`, the kind set off
/// as the format wants it (`  FAIL kind` on the terminal, `- **kind**` in Markdown).
pub fn failing_lines(c: &Comparison, before: &str, after: &str) -> Vec<String> {
    c.checks
        .iter()
        .filter(|k| !k.pass)
        .map(|k| {
            format!(
                "{before}{}{after} {}: {:.6e} (limit {})",
                k.kind,
                k.subject,
                k.value,
                limit_text(k)
            )
        })
        .collect()
}

/// Every check with its limit and floor; failures first so a reviewer sees them.
pub fn checks_table(c: &Comparison) -> String {
    let mut checks: Vec<&Check> = c.checks.iter().collect();
    checks.sort_by_key(|c| c.pass);
    markdown_table(
        "| result | check | subject | value | limit | floor |",
        "|---|---|---|---:|---:|---:|",
        checks.into_iter().map(|k| {
            format!(
                "| {} | {} | {} | {:.6e} | {} | {} |",
                if k.pass { "pass" } else { "**FAIL**" },
                k.kind,
                k.subject,
                k.value,
                limit_text(k),
                k.floor.map_or("–".into(), |f| format!("{f:.1e}")),
            )
        }),
    )
}

/// One FE file's modes: frequencies, shapes, repeated roots, left-out modes.
pub fn mode_set_text(set: &ModeComparison, native: &Modes) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\nNatural frequencies: {}\n\n{}",
        file_label(&set.fe_file),
        frequency_table(set)
    );
    if set.pairs.iter().any(|p| p.fe_shape.is_some()) {
        let _ = writeln!(
            s,
            "Mode shapes at the CG: {}\n\n{}",
            file_label(&set.fe_file),
            constituent_table(set, native)
        );
    }
    for sub in &set.subspaces {
        let _ = writeln!(
            s,
            "Repeated root: native modes {:?} and FE modes {:?} compared as subspaces: principal angles {} degrees, subspace MAC {:.9}.\n",
            sub.native_modes,
            sub.fe_modes,
            sub.principal_angles_deg
                .iter()
                .map(|a| format!("{a:.3e}"))
                .collect::<Vec<_>>()
                .join(", "),
            sub.mac
        );
    }
    if !set.excluded_fe_modes.is_empty() {
        let _ = writeln!(
            s,
            "FE modes {:?} are left out of the pairing ({}).\n",
            set.excluded_fe_modes,
            if set.large_mass {
                "near-zero frequency: the large-mass base drive's rigid-body mode"
            } else {
                "unpaired"
            }
        );
    }
    s
}

/// The whole comparison for the terminal.
pub fn comparison_text(model: &Model, native: &Modes, c: &Comparison) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{}", model.title);
    let _ = writeln!(s, "tolerances: {}", c.tolerances.name);
    for f in &c.fe_files {
        let _ = writeln!(
            s,
            "FE file: {} ({} {}{})",
            f.path.display(),
            f.solver,
            f.version.as_deref().unwrap_or(""),
            f.run_date
                .as_deref()
                .map(|d| format!(", run {d}"))
                .unwrap_or_default()
        );
    }
    for set in &c.mode_sets {
        let _ = writeln!(s, "{}", mode_set_text(set, native));
    }
    if !c.rms.is_empty() {
        let _ = writeln!(s, "\nRMS\n\n{}", rms_table(c));
        let _ = writeln!(s, "PSD curves\n\n{}", psd_table(c));
    }
    let _ = writeln!(s, "\nChecks\n\n{}", checks_table(c));
    let _ = writeln!(s, "{}", verdict_line(c));
    s
}
