//! The kit's evidence: `qualification.md` and `.html` (the traceability matrix, each case's
//! detail, the configuration index), `qualification.json` and `junit.xml`.

use super::{Qualification, Status};
use crate::error::Result;
use crate::report::html::page;
use crate::report::json::to_json;
use crate::report::junit::{JUnit, Suite};
use crate::report::tables::markdown_table;
use crate::report::write_files;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Writes the four files into `dir`, all or none.
pub fn write(dir: &Path, q: &Qualification, command: &str) -> Result<Vec<PathBuf>> {
    let md = markdown(q, command);
    let html = page("isoverify tool qualification", &md, &[]);
    write_files(
        dir,
        vec![
            ("qualification.md".into(), md.into_bytes()),
            ("qualification.html".into(), html),
            ("qualification.json".into(), to_json(q).into_bytes()),
            ("junit.xml".into(), junit(q, command).xml().into_bytes()),
        ],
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

pub fn markdown(q: &Qualification, command: &str) -> String {
    let c = &q.configuration;
    let mut s = format!(
        "# isoverify {} — tool qualification\n\nStatus: **{}** ({} requirements: {} pass, {} fail, {} not run)\n\n",
        c.isoverify_version,
        q.status.name().to_uppercase(),
        q.requirements.len(),
        count(q, Status::Pass),
        count(q, Status::Fail),
        count(q, Status::NotRun),
    );
    s.push_str(
        "Each tool operational requirement (TOR) states what the tool claims; each case is one \
         verification of it, with the value it found against its limit. A requirement that needs \
         a solver or the FE corpus this run was not given is *not run* and listed first.\n\n",
    );
    s.push_str("## Traceability matrix\n\n");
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
            format!(
                "| {} | {} | {} | {} | {found} | {limit} |",
                r.id,
                r.status.name(),
                case.name,
                case.status.name(),
            )
        })
    });
    s.push_str(&markdown_table(
        "| requirement | status | case | result | value | limit |",
        "|---|---|---|---|---:|---:|",
        rows,
    ));
    s.push_str("\n## Requirements and cases\n\n");
    for r in &q.requirements {
        let _ = writeln!(s, "### {} ({})\n\n{}\n", r.id, r.status.name(), r.text);
        for case in &r.cases {
            let _ = writeln!(
                s,
                "- **{}** — {}: {}",
                case.name,
                case.status.name(),
                case.detail
            );
        }
        s.push('\n');
    }
    s.push_str("## Tool configuration index\n\n");
    let opt = |v: &Option<String>| v.clone().unwrap_or_else(|| "—".into());
    let mut rows = vec![
        format!("| isoverify version | {} |", c.isoverify_version),
        format!("| git commit | {} |", c.git_commit),
        format!("| build profile | {} |", c.build_profile),
        format!("| rustc | {} |", c.rustc_version),
        format!("| Cargo.lock sha256 | `{}` |", c.cargo_lock_sha256),
        format!("| executable | {} |", opt(&c.binary_path)),
        format!("| executable sha256 | `{}` |", opt(&c.binary_sha256)),
        format!(
            "| operating system | {} {} ({}) |",
            c.os,
            c.arch,
            opt(&c.os_release)
        ),
    ];
    for solver in &c.solvers {
        rows.push(format!(
            "| solver {} | {} (sha256 `{}`, version {}) |",
            solver.name,
            solver.path,
            opt(&solver.sha256),
            opt(&solver.version)
        ));
    }
    s.push_str(&markdown_table("| item | value |", "|---|---|", rows));
    let _ = writeln!(s, "\nProduced by `{command}`.");
    s
}

fn count(q: &Qualification, status: Status) -> usize {
    q.requirements.iter().filter(|r| r.status == status).count()
}
