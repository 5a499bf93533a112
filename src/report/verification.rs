//! The verification report (`report`, `check -o`, `verify`): what a certification reviewer
//! reads — provenance, the model, the paper's tables with differences, the verdict per
//! tolerance with its floor, and the plots — as one [`Document`].

use super::Report;
use super::document::{Block, Column, Document, Section, Table, figure, plots_section};
use super::number::{figures, pretty_unit, with_unit};
use super::plots::{Plot, psd_file_name};
use super::shock_verification;
use super::tables;
use super::title_block::TitleBlock;
use crate::compare::Verdict;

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
            .map(|&x| figures(x, 6))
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

/// One screen for the reviewer: the verdict, the worst value of each check kind against its
/// limit, every failure, and the plots that carry the most: the first frequency comparison and
/// the PSD with the largest difference.
fn summary(r: &Report) -> Section {
    let c = r.comparison;
    let worst = Table::new(
        vec![
            Column::text("check"),
            Column::number("count"),
            Column::number("failed"),
            Column::number("worst value"),
            Column::number("limit"),
            Column::text("where"),
        ],
        tables::worst_per_kind(c)
            .into_iter()
            .map(|k| {
                vec![
                    k.kind.into(),
                    k.checks.to_string(),
                    k.failed.to_string(),
                    with_unit(&tables::check_value(k.worst, 4), k.worst.unit),
                    with_unit(&tables::limit_text(k.worst), k.worst.unit),
                    k.worst.subject.clone(),
                ]
            })
            .collect(),
    )
    .captioned("The worst value of each kind of check against its limit".into());
    let mut blocks = vec![Block::Table(worst)];
    let failing = tables::failing_lines(c, "**", "**");
    if failing.is_empty() {
        blocks.push(Block::Paragraph("No check failed.".into()));
    } else {
        blocks.push(Block::Paragraph("Failing checks:".into()));
        blocks.push(Block::List(failing));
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
    blocks.extend(first_frequencies.into_iter().chain(worst).map(figure));
    Section::new("Summary", blocks)
}

fn provenance(r: &Report) -> Section {
    let (m, c) = (r.model, r.comparison);
    let mut rows = vec![
        [
            "isoverify".to_string(),
            format!(
                "{} (commit {})",
                env!("CARGO_PKG_VERSION"),
                env!("ISOVERIFY_GIT_COMMIT")
            ),
        ],
        ["command".into(), format!("`{}`", r.command)],
        [
            "model".into(),
            format!("`{}` sha256 `{}`", m.source.path.display(), m.source.sha256),
        ],
    ];
    for f in &c.fe_files {
        rows.push([
            "FE file".into(),
            format!(
                "`{}` sha256 `{}`; {} {}{}{}",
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
            ),
        ]);
    }
    let t = &c.tolerances;
    rows.push([
        "tolerances".into(),
        format!(
            "`{}`: frequency ≤ {} %, MAC ≥ {}, cross-orthogonality diagonal ≥ {} and off-diagonal ≤ {}, RMS ≤ {} %, PSD ≤ {} dB within {} dB of the curve's peak and per 1/3-octave band holding ≥ {} % of the mean square, generalised mass ±{}, mass properties ±{}",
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
        ),
    ]);
    let table = Table::new(
        vec![Column::text("item"), Column::text("value")],
        rows.into_iter().map(Vec::from).collect(),
    )
    .captioned("Provenance: the tool, the command, the inputs with their sha256".into());
    Section::new(PROVENANCE, vec![Block::Table(table)])
}

fn model(r: &Report) -> Section {
    let m = r.model;
    let u = &m.units;
    let b = &m.body;
    let mut blocks = vec![Block::Paragraph(format!(
        "Units {}, {}, {} (force {}). Body mass {} {}, CG {} {}, inertia at the CG [{}]: xx {}, yy {}, zz {}, xy {}, xz {}, yz {} (xy = ∫xy dm).",
        u.length_symbol(),
        u.mass.symbol(),
        u.time,
        u.force_symbol(),
        figures(b.mass, 6),
        u.mass.symbol(),
        vec3(b.cg.as_slice()),
        u.length_symbol(),
        pretty_unit(&u.inertia_symbol()),
        figures(b.inertia.xx, 6),
        figures(b.inertia.yy, 6),
        figures(b.inertia.zz, 6),
        figures(b.inertia.xy, 6),
        figures(b.inertia.xz, 6),
        figures(b.inertia.yz, 6)
    ))];
    let isolators = Table::new(
        vec![
            Column::text("isolator"),
            Column {
                unit: Some(u.length_symbol().to_string()),
                ..Column::text("elastic centre")
            },
            Column::text("p (axial)"),
            Column::text("q"),
            Column::text("r"),
            Column {
                unit: Some(u.stiffness_symbol().to_string()),
                ..Column::text("kp, kq, kr")
            },
            Column::text("cp, cq, cr"),
        ],
        m.isolators
            .iter()
            .map(|i| {
                let axis = |k: usize| vec3(i.axes.column(k).as_slice());
                vec![
                    i.name.clone(),
                    vec3(i.position.as_slice()),
                    axis(0),
                    axis(1),
                    axis(2),
                    vec3(&i.stiffness),
                    i.damping.map_or("–".into(), |d| vec3(&d)),
                ]
            })
            .collect(),
    )
    .captioned("Isolators: elastic centres, axes and stiffnesses".into());
    blocks.push(Block::Table(isolators));
    let d = &m.damping;
    blocks.push(Block::Paragraph(format!(
        "Damping: modal ratio {}, Rayleigh {}, structural {}.",
        d.modal_ratio
            .as_ref()
            .map_or("none".into(), |z| format!("{z:?}")),
        d.rayleigh
            .map_or("none".into(), |(a, b)| format!("α = {a}, β = {b}")),
        d.structural.map_or("none".into(), |g| format!("G = {g}"))
    )));
    for p in &m.points {
        blocks.push(Block::Paragraph(format!(
            "Response point `{}` at {} {}.",
            p.name,
            vec3(p.position.as_slice()),
            u.length_symbol()
        )));
    }
    for e in &m.excitations {
        let unit = match e.asd.unit {
            crate::model::AsdUnit::GSquaredPerHz => "g²/Hz".to_string(),
            crate::model::AsdUnit::ModelUnits => {
                format!("({})²/Hz", pretty_unit(&u.acceleration_symbol()))
            }
        };
        let breakpoints = e
            .asd
            .points
            .iter()
            .map(|[f, a]| format!("({} Hz, {} {unit})", figures(*f, 6), figures(*a, 6)))
            .collect::<Vec<_>>()
            .join(", ");
        blocks.push(Block::Paragraph(format!(
            "Excitation `{}`: base acceleration along {}, ASD breakpoints {breakpoints}, interpolated log-log.",
            e.name,
            vec3(e.direction.as_slice()),
        )));
    }
    Section::new(MODEL, blocks)
}

/// The model grid's too-few-lines warnings beside the RMS they qualify, with the grid RMS
/// against the converged integral for each curve it moves.
fn grid_density_note(r: &Report) -> Vec<Block> {
    let grid: Vec<String> = r
        .comparison
        .warnings
        .iter()
        .filter_map(|w| w.strip_prefix("the model's grid, on which the native RMS is taken: "))
        .map(|w| {
            w.trim_end_matches("; the grid-rule RMS cannot be trusted there, compare rms_exact")
                .to_string()
        })
        .collect();
    if grid.is_empty() {
        return Vec::new();
    }
    let moved = tables::grid_rms_lines(r.model, r.comparison);
    let mut text = format!(
        "**Warning (frequency grid):** the native RMS, the value the FE is compared with, is taken on the model's own grid, which is too coarse for the half-power bands of {} modes (below); the grid-rule RMS there departs from the converged integral (native exact)",
        grid.len()
    );
    if moved.is_empty() {
        text.push('.');
    } else {
        text += &format!(": {}.", moved.join("; "));
    }
    vec![Block::Note(text), Block::List(grid)]
}

/// The verification report of one comparison.
pub fn document(r: Report, title_block: TitleBlock) -> Document {
    let (m, c) = (r.model, r.comparison);
    let failed = c.checks.iter().filter(|k| !k.pass).count();
    let verdict = Block::Paragraph(format!(
        "**Verdict: {}** — {} checks, {} failed, tolerance set `{}`.",
        verdict_word(c.verdict),
        c.checks.len(),
        failed,
        c.tolerances.name
    ));
    let mut sections = vec![
        summary(&r),
        Section::new("Contents", vec![Block::Contents]),
        provenance(&r),
        model(&r),
    ];
    if !c.mode_sets.is_empty() {
        // The native solution's own warnings (a mechanism, a singular stiffness) qualify
        // every mode below them.
        let blocks = r
            .native
            .warnings
            .iter()
            .map(|w| Block::Note(format!("**Warning (native modes):** {w}")))
            .chain(
                c.mode_sets
                    .iter()
                    .flat_map(|set| tables::mode_set_blocks(set, r.native, c.tolerances.mac_min)),
            )
            .collect();
        sections.push(Section::new(MODES, blocks));
    }
    if !c.rms.is_empty() {
        let mut blocks = vec![Block::Table(tables::rms_table(m, c))];
        blocks.extend(grid_density_note(&r));
        let mut random = Section::new(RANDOM, blocks);
        let psd = std::iter::once(Block::Table(tables::psd_table(c)))
            .chain(tables::psd_round_off_note(c))
            .collect();
        random.subsections.push(Section::new("PSD curves", psd));
        sections.push(random);
    }
    sections.extend(shock_verification::shock_section(&r));
    sections.extend(shock_verification::sustained_section(m, c));
    sections.push(Section::new(
        CHECKS,
        vec![Block::Table(tables::checks_table(c))],
    ));
    if !c.warnings.is_empty() {
        sections.push(Section::new(
            WARNINGS,
            vec![Block::List(c.warnings.clone())],
        ));
    }
    // The shock figures stand in their own section.
    let rest: Vec<&Plot> = r
        .plots
        .iter()
        .filter(|p| !shock_verification::is_shock_plot(&p.file_name))
        .collect();
    if !rest.is_empty() {
        sections.push(plots_section(rest));
    }
    Document {
        title: format!("Verification report: {}", m.title),
        title_block: Some(title_block),
        blocks: vec![verdict],
        sections,
        plots: r.plots,
    }
}
