//! The kit's evidence: `qualification.md` and `.html` (the traceability matrix, each case's
//! detail, the configuration index), `qualification.json` and `junit.xml`.

use super::{Qualification, Status};
use crate::error::Result;
use crate::report::document::{Block, Column, Document, Section, Table};
use crate::report::json::to_json;
use crate::report::junit::{JUnit, Suite};
use crate::report::title_block::TitleBlock;
use crate::report::write_files;
use std::path::{Path, PathBuf};

/// Writes the four files into `dir`, all or none.
/// The kit's title block: `document` (a `document.toml`) when given, its id defaulting to
/// `isoverify-TQ-VERSION` so the printed kit always names what it qualifies.
pub fn title_block(document: Option<&Path>) -> Result<TitleBlock> {
    let mut block = TitleBlock::load(None, document)?;
    block
        .id
        .get_or_insert_with(|| format!("isoverify-TQ-{}", env!("CARGO_PKG_VERSION")));
    Ok(block)
}

pub fn write(
    dir: &Path,
    q: &Qualification,
    command: &str,
    title_block: TitleBlock,
) -> Result<Vec<PathBuf>> {
    let beside = vec![
        ("qualification.json".into(), to_json(q).into_bytes()),
        ("junit.xml".into(), junit(q, command).xml().into_bytes()),
    ];
    write_files(
        dir,
        document(q, command, title_block).files("qualification", beside),
    )
}

/// One suite per requirement, one case per verification case; a case that could not run is
/// `<skipped>` with the reason.
pub fn junit<'a>(q: &'a Qualification, command: &str) -> JUnit<'a> {
    let mut junit = JUnit::new(
        command,
        vec![(
            "binary.sha256",
            q.configuration.binary_sha256.clone().unwrap_or_default(),
        )],
    );
    for r in &q.requirements {
        let mut suite = Suite::new(
            r.id.to_string(),
            r.cases.iter().filter_map(|c| c.check.as_ref()).collect(),
        );
        suite.not_run = r
            .cases
            .iter()
            .filter(|c| c.status == Status::NotRun)
            .map(|c| (c.name.clone(), c.detail.clone()))
            .collect();
        junit.suites.push(suite);
    }
    junit
}

fn value(v: f64, unit: &str) -> String {
    if unit.is_empty() {
        format!("{v:.6e}")
    } else {
        format!("{v:.6e} {unit}")
    }
}

pub fn document(q: &Qualification, command: &str, title_block: TitleBlock) -> Document {
    let c = &q.configuration;
    let blocks = vec![
        Block::Paragraph(format!(
            "Status: **{}** ({} requirements: {} pass, {} fail, {} not run)",
            q.status.name().to_uppercase(),
            q.requirements.len(),
            count(q, Status::Pass),
            count(q, Status::Fail),
            count(q, Status::NotRun),
        )),
        Block::Paragraph(
            "Each tool operational requirement (TOR) states what the tool claims; each case is one \
             verification of it, with the value it found against its limit. A requirement that needs \
             a solver or the FE corpus this run was not given is *not run* and listed first."
                .into(),
        ),
    ];
    let rows = q.requirements.iter().flat_map(|r| {
        r.cases.iter().map(move |case| {
            let (found, limit) = case.check.as_ref().map_or_else(
                || ("—".to_string(), "—".to_string()),
                |k| {
                    let sign = if k.at_least { "≥" } else { "≤" };
                    (
                        value(k.value, k.unit),
                        format!("{sign} {}", value(k.limit, k.unit)),
                    )
                },
            );
            vec![
                r.id.to_string(),
                r.status.name().into(),
                case.name.clone(),
                case.status.name().into(),
                found,
                limit,
            ]
        })
    });
    let matrix = Table::new(
        vec![
            Column::text("requirement"),
            Column::text("status"),
            Column::text("case"),
            Column::text("result"),
            Column::number("value"),
            Column::number("limit"),
        ],
        rows.collect(),
    );
    let mut requirements = Section::new("Requirements and cases", Vec::new());
    requirements.subsections = q
        .requirements
        .iter()
        .map(|r| {
            let cases = r
                .cases
                .iter()
                .map(|case| {
                    format!(
                        "**{}** — {}: {}",
                        case.name,
                        case.status.name(),
                        case.detail
                    )
                })
                .collect();
            Section::new(
                format!("{} ({})", r.id, r.status.name()),
                vec![Block::Paragraph(r.text.to_string()), Block::List(cases)],
            )
        })
        .collect();
    let opt = |v: &Option<String>| v.clone().unwrap_or_else(|| "—".into());
    let mut rows = vec![
        ["isoverify version".into(), c.isoverify_version.to_string()],
        ["git commit".into(), c.git_commit.to_string()],
        ["build profile".into(), c.build_profile.to_string()],
        ["rustc".into(), c.rustc_version.to_string()],
        [
            "Cargo.lock sha256".into(),
            format!("`{}`", c.cargo_lock_sha256),
        ],
        ["executable".into(), opt(&c.binary_path)],
        [
            "executable sha256".into(),
            format!("`{}`", opt(&c.binary_sha256)),
        ],
        [
            "operating system".into(),
            format!("{} {} ({})", c.os, c.arch, opt(&c.os_release)),
        ],
    ];
    for solver in &c.solvers {
        rows.push([
            format!("solver {}", solver.name),
            format!(
                "{} (sha256 `{}`, version {})",
                solver.path,
                opt(&solver.sha256),
                opt(&solver.version)
            ),
        ]);
    }
    let configuration = Table::new(
        vec![Column::text("item"), Column::text("value")],
        rows.into_iter().map(Vec::from).collect(),
    );
    let sections = vec![
        Section::new("Traceability matrix", vec![Block::Table(matrix)]),
        requirements,
        Section::new(
            "Tool configuration index",
            vec![
                Block::Table(configuration),
                Block::Paragraph(format!("Produced by `{command}`.")),
            ],
        ),
    ];
    Document {
        title: format!("isoverify {} — tool qualification", c.isoverify_version),
        title_block: Some(title_block),
        blocks,
        sections,
        plots: Vec::new(),
    }
}

fn count(q: &Qualification, status: Status) -> usize {
    q.requirements.iter().filter(|r| r.status == status).count()
}

/// The kit's document as Markdown: what the command prints.
pub fn markdown(q: &Qualification, command: &str) -> String {
    document(q, command, title_block(None).unwrap_or_default()).markdown()
}
