//! The comparison as Markdown tables, in the form of the paper's Tables 6–8 with differences.
//! The same text serves the terminal and `report.md`.

use super::document::{Block, Column, Table};
use super::markdown;
use super::number::{figures, pretty_unit, round_off, sig, with_unit};
use super::shown;
use crate::compare::{Check, Comparison, ModeComparison, RmsDelta, Verdict, file_label};
use crate::model::Model;
use crate::solve::Modes;
use crate::solve::modal::DOF_NAMES;
use std::fmt::Write;

/// Fixed-point per cent with enough digits to show a 1e-5 % difference; never `-0.000000`.
fn pct(v: f64) -> String {
    let text = format!("{v:+.6}");
    if text[1..].chars().all(|c| c == '0' || c == '.') {
        "0".into()
    } else {
        text
    }
}

/// Paper Table 6: natural frequencies, FE vs native, with the difference and its floor.
pub fn frequency_table(c: &ModeComparison, mac_min: f64) -> Table {
    Table::new(
        vec![
            Column::number("native mode"),
            Column::number("FE mode"),
            Column::quantity("native", "Hz"),
            Column::quantity("FE", "Hz"),
            Column::quantity("difference", "%"),
            Column::quantity("floor", "%"),
            Column::number("MAC"),
            Column::number("subspace MAC"),
        ],
        c.pairs
            .iter()
            .map(|p| {
                vec![
                    p.native_mode.to_string(),
                    p.fe_mode.to_string(),
                    format!("{:.6}", p.native_hz),
                    format!("{:.6}", p.fe_hz),
                    pct(p.delta_pct),
                    format!("{:.1e}", p.frequency_floor_pct),
                    p.mac.map_or("–".into(), |m| {
                        if m < mac_min && p.subspace_mac.is_some() {
                            format!("{m:.6} †")
                        } else {
                            format!("{m:.6}")
                        }
                    }),
                    p.subspace_mac.map_or("–".into(), |m| format!("{m:.6}")),
                ]
            })
            .collect(),
    )
}

/// Paper Table 7: mass-normalised constituents at the CG, native beside FE, with differences.
/// FE signs are arbitrary, so each FE vector is shown with the sign that best matches.
pub fn constituent_table(c: &ModeComparison, native: &Modes) -> Table {
    let mut columns = vec![
        Column::number("mode"),
        Column::number("Hz"),
        Column::text("source"),
    ];
    columns.extend(DOF_NAMES.iter().map(|d| Column::number(d)));
    let mut rows = Vec::new();
    let row = |mode: String, hz: String, source: String, values: Vec<String>| {
        let mut r = vec![mode, hz, source];
        r.extend(values);
        r
    };
    for p in &c.pairs {
        let n = &native.modes[p.native_mode - 1];
        rows.push(row(
            n.number.to_string(),
            format!("{:.3}", n.frequency_hz),
            "native".into(),
            n.shape.iter().map(|&v| sig(v)).collect(),
        ));
        let Some(f) = p.fe_shape else { continue };
        let sign = if f.iter().zip(n.shape).map(|(a, b)| a * b).sum::<f64>() < 0.0 {
            -1.0
        } else {
            1.0
        };
        rows.push(row(
            String::new(),
            String::new(),
            format!("FE {}", p.fe_mode),
            f.iter().map(|&v| sig(sign * v)).collect(),
        ));
        if let Some(m) = p.subspace_mac {
            // Any basis of a repeated root is right; vector differences mean nothing there.
            // In the text column, so the numeric columns keep their width.
            rows.push(row(
                String::new(),
                String::new(),
                format!("repeated root: compared as a subspace, subspace MAC {m:.9}"),
                vec!["–".to_string(); 6],
            ));
        } else {
            rows.push(row(
                String::new(),
                String::new(),
                "difference".into(),
                f.iter()
                    .zip(n.shape)
                    .map(|(a, b)| sig(sign * a - b))
                    .collect(),
            ));
        }
    }
    Table::new(columns, rows)
}

/// The columns that name a response curve: excitation, point, quantity, component.
fn curve_columns() -> Vec<Column> {
    ["excitation", "point", "quantity", "component"]
        .into_iter()
        .map(Column::text)
        .collect()
}

fn curve_cells(
    excitation: &str,
    point: &str,
    quantity: crate::solve::random::Quantity,
    component: &str,
) -> Vec<String> {
    vec![
        excitation.into(),
        point.into(),
        quantity.name().into(),
        component.into(),
    ]
}

/// Paper Table 8: RMS FE vs native (on the model's grid, and integrated to convergence) with the
/// difference and its floor, in the user's units (g when the ASD is in g²/Hz); a component the
/// drive leaves at round-off is said as such, not printed as data.
pub fn rms_table(model: &Model, c: &Comparison) -> Table {
    let mut columns = curve_columns();
    columns.extend([
        Column::text("unit"),
        Column::number("native"),
        Column::number("native exact"),
        Column::number("FE"),
        Column::quantity("difference", "%"),
        Column::quantity("floor", "%"),
    ]);
    let rows = c.rms.iter().map(|r| {
        let shown = shown::amplitude(model, &r.excitation, r.quantity, &r.units);
        let value = |v: f64| match round_off_floor(c, r) {
            Some(floor) => round_off(floor * shown.scale, ""),
            None => figures(v * shown.scale, 6),
        };
        let mut row = curve_cells(&r.excitation, &r.point, r.quantity, &r.component);
        row.extend([
            match &shown.gravity {
                Some(g) => format!("g ({g})"),
                None => pretty_unit(&shown.unit),
            },
            value(r.native),
            value(r.native_exact),
            value(r.fe),
            pct(r.delta_pct),
            format!("{:.1e}", r.floor_pct),
        ]);
        row
    });
    Table::new(columns, rows.collect())
        .captioned("RMS response, native against FE (cf. the paper's Table 8)".into())
}

/// When the PSD comparison found `r`'s curve at round-off (below the dynamic range of the
/// point's largest component everywhere), the RMS it cannot exceed: the largest component's
/// native RMS times the range as an amplitude ratio.
fn round_off_floor(c: &Comparison, r: &RmsDelta) -> Option<f64> {
    let p = c.psd.iter().find(|p| {
        p.round_off
            && p.excitation == r.excitation
            && p.point == r.point
            && p.quantity == r.quantity
            && p.component == r.component
    })?;
    let largest = c
        .rms
        .iter()
        .filter(|o| o.excitation == r.excitation && o.point == r.point && o.quantity == r.quantity)
        .map(|o| o.native.abs())
        .fold(0.0, f64::max);
    Some(largest * 10f64.powf(-p.dynamic_range_db / 20.0))
}

/// The grid RMS beside the converged integral for each curve the model's grid misses by more
/// than its floor: what the grid-density warnings qualify.
pub fn grid_rms_lines(model: &Model, c: &Comparison) -> Vec<String> {
    c.rms
        .iter()
        .filter(|r| round_off_floor(c, r).is_none() && r.native_exact != 0.0)
        .filter_map(|r| {
            let off = 100.0 * (r.native / r.native_exact - 1.0);
            (off.abs() > r.floor_pct).then(|| {
                let shown = shown::amplitude(model, &r.excitation, r.quantity, &r.units);
                format!(
                    "{} {} {} under {}: {} on the grid against {} exact ({} %)",
                    r.point,
                    r.quantity.name(),
                    r.component,
                    r.excitation,
                    with_unit(&figures(r.native * shown.scale, 6), &shown.unit),
                    with_unit(&figures(r.native_exact * shown.scale, 6), &shown.unit),
                    super::number::signed(off, 3)
                )
            })
        })
        .collect()
}

/// Per curve: the dB difference over the frequencies within the dynamic range of its peak
/// (where, and how much of the curve lies below), the worst 1/3-octave band of mean square,
/// FRAC and the floor. A component at round-off is named as such: its RMS judges it.
pub fn psd_table(c: &Comparison) -> Table {
    let rows = c.psd.iter().map(|p| {
        let mut row = curve_cells(&p.excitation, &p.point, p.quantity, &p.component);
        if p.round_off {
            row.push("round-off".into());
            row.extend(std::iter::repeat_n("–".to_string(), 9));
        } else {
            row.extend([
                p.points.to_string(),
                format!("{:.1}", p.excluded_pct),
                format!("{:.2e}", p.max_db),
                format!("{:.1}", p.max_at_hz),
                format!("{:.2e}", p.rms_db),
                format!("{:.0}", p.band_hz),
                format!("{:.1}", p.band_share_pct),
                format!("{:+.2e}", p.band_db),
                format!("{:.9}", p.frac),
                format!("{:.1e}", p.floor_db),
            ]);
        }
        row
    });
    let mut columns = curve_columns();
    columns.extend([
        Column::number("points compared"),
        Column::quantity("below range", "%"),
        Column::quantity("max diff", "dB"),
        Column::quantity("at", "Hz"),
        Column::quantity("RMS diff", "dB"),
        Column::quantity("worst band", "Hz"),
        Column::quantity("band share", "%"),
        Column::quantity("band diff", "dB"),
        Column::number("FRAC"),
        Column::quantity("floor", "dB"),
    ]);
    Table::new(columns, rows.collect()).captioned("PSD curves, FE against native".into())
}

/// How a round-off curve in [`psd_table`] is read, when there is one.
pub fn psd_round_off_note(c: &Comparison) -> Option<Block> {
    c.psd.iter().find(|p| p.round_off).map(|p| {
        Block::Note(format!(
            "round-off: the curve lies below {} dB of the largest component at the point at every frequency (a component the drive leaves at round-off); its RMS check judges it.",
            p.dynamic_range_db
        ))
    })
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
                "{before}{}{after} {}: {} (limit {})",
                k.kind,
                k.subject,
                with_unit(&check_value(k, 6), k.unit),
                with_unit(&limit_text(k), k.unit)
            )
        })
        .collect()
}

/// A check's value to `n` figures; one below a millionth of the check's floor is round-off.
pub fn check_value(k: &Check, n: usize) -> String {
    match k.floor {
        Some(floor) if k.value != 0.0 && k.value.abs() < floor * 1e-6 => round_off(floor, ""),
        _ => figures(k.value, n),
    }
}

/// Every check with its limit and floor; failures first so a reviewer sees them.
pub fn checks_table(c: &Comparison) -> Table {
    let mut checks: Vec<&Check> = c.checks.iter().collect();
    checks.sort_by_key(|c| c.pass);
    Table::new(
        vec![
            Column::text("result"),
            Column::text("check"),
            Column::text("subject"),
            Column::number("value"),
            Column::number("limit"),
            Column::number("floor"),
            Column::text("unit"),
        ],
        checks
            .into_iter()
            .map(|k| {
                vec![
                    if k.pass { "pass" } else { "**FAIL**" }.into(),
                    k.kind.into(),
                    k.subject.clone(),
                    check_value(k, 6),
                    limit_text(k),
                    k.floor.map_or("–".into(), |f| format!("{f:.1e}")),
                    k.unit.into(),
                ]
            })
            .collect(),
    )
    .captioned(
        "Every check, its value beside its limit and the floor the FE data can resolve".into(),
    )
}

/// One FE file's modes: frequencies, shapes, repeated roots, left-out modes.
pub fn mode_set_blocks(set: &ModeComparison, native: &Modes, mac_min: f64) -> Vec<Block> {
    let label = file_label(&set.fe_file);
    let mut blocks = vec![Block::Table(
        frequency_table(set, mac_min)
            .captioned(format!("Natural frequencies, native against FE: {label}")),
    )];
    blocks.extend(repeated_root_note(set, mac_min));
    if set.pairs.iter().any(|p| p.fe_shape.is_some()) {
        blocks.push(Block::Table(constituent_table(set, native).captioned(
            format!("Mass-normalised mode shapes at the CG: {label}"),
        )));
    }
    for sub in &set.subspaces {
        blocks.push(Block::Paragraph(format!(
            "Repeated root: native modes {:?} and FE modes {:?} compared as subspaces: principal angles {} degrees, subspace MAC {:.9}.",
            sub.native_modes,
            sub.fe_modes,
            sub.principal_angles_deg
                .iter()
                .map(|a| format!("{a:.3e}"))
                .collect::<Vec<_>>()
                .join(", "),
            sub.mac
        )));
    }
    if !set.excluded_fe_modes.is_empty() {
        blocks.push(Block::Paragraph(format!(
            "FE modes {:?} are left out of the pairing ({}).",
            set.excluded_fe_modes,
            if set.large_mass {
                "near-zero frequency: the large-mass base drive's rigid-body mode"
            } else {
                "unpaired"
            }
        )));
    }
    blocks
}

/// What a MAC below its limit means on a repeated root (marked † in the frequency table): any
/// basis of the root is right, so its subspace check governs.
fn repeated_root_note(set: &ModeComparison, mac_min: f64) -> Option<Block> {
    let low: Vec<String> = set
        .pairs
        .iter()
        .filter(|p| p.subspace_mac.is_some() && p.mac.is_some_and(|m| m < mac_min))
        .map(|p| format!("{} (MAC {:.3})", p.native_mode, p.mac.unwrap_or(0.0)))
        .collect();
    if low.is_empty() {
        return None;
    }
    let governs = set
        .subspaces
        .iter()
        .map(|s| {
            format!(
                "native modes {:?} against FE modes {:?}: subspace MAC {:.6} ({} ≥ {mac_min})",
                s.native_modes,
                s.fe_modes,
                s.mac,
                if s.mac >= mac_min { "pass" } else { "FAIL" }
            )
        })
        .collect::<Vec<_>>()
        .join("; ");
    Some(Block::Note(format!(
        "† native modes {} lie on a repeated root: any basis of the root is right, so a MAC below {mac_min} between single vectors is no failure; the subspace check governs — {governs}.",
        low.join(", ")
    )))
}

/// Blocks as Markdown, one blank line apart.
fn text(blocks: &[Block]) -> String {
    blocks
        .iter()
        .map(|b| markdown::block(b, &[]))
        .collect::<Vec<_>>()
        .join("\n")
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
        let _ = writeln!(
            s,
            "\n{}",
            text(&mode_set_blocks(set, native, c.tolerances.mac_min))
        );
    }
    if !c.rms.is_empty() {
        let _ = writeln!(s, "\nRMS\n\n{}", markdown::table(&rms_table(model, c)));
        let psd: Vec<Block> = std::iter::once(Block::Table(psd_table(c)))
            .chain(psd_round_off_note(c))
            .collect();
        let _ = writeln!(s, "PSD curves\n\n{}", text(&psd));
    }
    let _ = writeln!(s, "\nChecks\n\n{}", markdown::table(&checks_table(c)));
    let _ = writeln!(s, "{}", verdict_line(c));
    s
}
