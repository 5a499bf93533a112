//! `report.html`: the Markdown report rendered to one self-contained page, the plots embedded as
//! data URIs so it opens from disk anywhere.

use super::{Report, ReportFormat, markdown::markdown, plots::Plot};
use crate::error::Result;
use base64::Engine;

pub struct Html;

const STYLE: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#111}\
table{border-collapse:collapse;margin:1em 0;font-size:0.9em}th,td{border:1px solid #bbb;padding:2px 6px}\
th{background:#eef}td{font-variant-numeric:tabular-nums}img{max-width:100%;border:1px solid #ddd}\
code{font-size:0.85em;word-break:break-all}";

impl ReportFormat for Html {
    fn file_name(&self) -> &'static str {
        "report.html"
    }

    fn render(&self, r: &Report) -> Result<Vec<u8>> {
        Ok(page(
            &format!("Verification report: {}", r.model.title),
            &markdown(r),
            &r.plots,
        ))
    }
}

/// Markdown as one self-contained HTML page, the plots it names embedded as data URIs.
pub fn page(title: &str, md: &str, plots: &[Plot]) -> Vec<u8> {
    let mut body = String::new();
    let options = pulldown_cmark::Options::ENABLE_TABLES;
    pulldown_cmark::html::push_html(&mut body, pulldown_cmark::Parser::new_ext(md, options));
    for p in plots {
        let data = base64::engine::general_purpose::STANDARD.encode(&p.png);
        body = body.replace(
            &format!("src=\"{}\"", p.file_name),
            &format!("src=\"data:image/png;base64,{data}\""),
        );
    }
    let title = html_escape(title);
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n{body}</body>\n</html>\n"
    )
    .into_bytes()
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
