//! The optimisation (and shock) report: `report.md` and a self-contained `report.html` (plots embedded),
//! with the PNGs beside them. The command assembles the rows; this file lays them out.

use super::plots::Plot;
use crate::error::{Error, Result};
use crate::files::write_atomic;
use base64::Engine;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A titled table of the report.
pub struct Table {
    pub title: String,
    /// A sentence above the table.
    pub note: String,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

pub struct OptimiseReport {
    /// What the report is of: "Optimisation", "Shock".
    pub kind: &'static str,
    pub title: String,
    pub command: String,
    pub model_file: String,
    pub model_sha256: String,
    /// The outcome in sentences: converged or not, unmet constraints, evaluations.
    pub summary: Vec<String>,
    pub tables: Vec<Table>,
    pub plots: Vec<Plot>,
}

fn markdown(r: &OptimiseReport) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# {} report: {}\n", r.kind, r.title);
    let _ = writeln!(
        md,
        "Command `{}` on `{}` (sha256 `{}`).\n",
        r.command, r.model_file, r.model_sha256
    );
    for s in &r.summary {
        let _ = writeln!(md, "- {s}");
    }
    md.push('\n');
    for t in &r.tables {
        let _ = writeln!(md, "## {}\n", t.title);
        if !t.note.is_empty() {
            let _ = writeln!(md, "{}\n", t.note);
        }
        let _ = writeln!(md, "| {} |", t.header.join(" | "));
        let _ = writeln!(md, "|{}", "---|".repeat(t.header.len()));
        for row in &t.rows {
            let _ = writeln!(md, "| {} |", row.join(" | "));
        }
        md.push('\n');
    }
    md.push_str("## Plots\n\n");
    for p in &r.plots {
        let _ = writeln!(md, "### {}\n\n![{}]({})\n", p.title, p.title, p.file_name);
    }
    md
}

fn html(r: &OptimiseReport, md: &str) -> String {
    let mut body = String::new();
    let options = pulldown_cmark::Options::ENABLE_TABLES;
    pulldown_cmark::html::push_html(&mut body, pulldown_cmark::Parser::new_ext(md, options));
    for p in &r.plots {
        let data = base64::engine::general_purpose::STANDARD.encode(&p.png);
        body = body.replace(
            &format!("src=\"{}\"", p.file_name),
            &format!("src=\"data:image/png;base64,{data}\""),
        );
    }
    let title = r
        .title
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;");
    let kind = r.kind;
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{kind} report: {title}</title>\n<style>body{{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#111}}table{{border-collapse:collapse;margin:1em 0;font-size:0.9em}}th,td{{border:1px solid #bbb;padding:2px 6px}}th{{background:#eef}}td{{font-variant-numeric:tabular-nums}}img{{max-width:100%;border:1px solid #ddd}}code{{font-size:0.85em;word-break:break-all}}</style>\n</head>\n<body>\n{body}</body>\n</html>\n"
    )
}

/// Renders the report in memory, then writes report.md, report.html and the PNGs into `dir`.
pub fn write_optimise_report(dir: &Path, r: &OptimiseReport) -> Result<Vec<PathBuf>> {
    let md = markdown(r);
    let mut files: Vec<(String, Vec<u8>)> = vec![
        ("report.html".into(), html(r, &md).into_bytes()),
        ("report.md".into(), md.into_bytes()),
    ];
    files.extend(r.plots.iter().map(|p| (p.file_name.clone(), p.png.clone())));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let mut written = Vec::new();
    for (name, bytes) in files {
        let path = dir.join(name);
        write_atomic(&path, &bytes)?;
        written.push(path);
    }
    Ok(written)
}
