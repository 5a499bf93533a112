//! A [`Document`] as one self-contained HTML page: each block through the Markdown renderer and
//! pulldown-cmark, the sections' headings given their anchors, the plots embedded as data URIs
//! so the page opens from disk anywhere.

use super::document::{Document, Render, Section};
use super::markdown::{anchor, block, heading};
use base64::Engine;
use pulldown_cmark::{CowStr, Event, HeadingLevel, Options, Parser, Tag};

pub struct Html;

/// Screen: readable tables (header band, zebra rows, tabular figures; the figures, which the
/// Markdown right-aligns, never wrap, the text does). Print: A4, each top-level section on a new page, tables and plots never split.
const STYLE: &str = "body{font-family:'DejaVu Sans',sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#111;line-height:1.35}\
h1{font-size:1.6em;border-bottom:3px solid #335;padding-bottom:.2em}h2{font-size:1.3em;border-bottom:1px solid #99a;margin-top:1.6em}\
table{border-collapse:collapse;margin:1em 0;font-size:.85em}th,td{border:1px solid #bbc;padding:3px 7px;vertical-align:top}\
th{background:#dde3f0;text-align:left}tr:nth-child(even) td{background:#f5f6fa}\
td{font-variant-numeric:tabular-nums}td[style*=right]{white-space:nowrap}\
img{max-width:100%;border:1px solid #ddd}code{font-size:.85em;word-break:break-all}\
@page{size:A4;margin:14mm}\
@media print{body{max-width:none;margin:0;font-size:10pt}h2{page-break-before:always}h2#summary,h2#contents{page-break-before:avoid}\
table,img,figure{page-break-inside:avoid}table{font-size:7.5pt}img{max-height:120mm}a{color:inherit;text-decoration:none}}";

impl Render for Html {
    fn extension(&self) -> &'static str {
        "html"
    }

    fn render(&self, d: &Document) -> String {
        let mut body = to_html(d, &heading(1, &d.title), None);
        for b in &d.blocks {
            body.push_str(&to_html(d, &block(b, &d.sections), None));
        }
        for (i, section) in d.sections.iter().enumerate() {
            push_section(&mut body, d, section, 2, &d.sections[i + 1..]);
        }
        let title = escape(&d.title);
        format!(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n{body}</body>\n</html>\n"
        )
    }
}

/// A section's heading (a top-level one with the id the contents list links to), its blocks and
/// its subsections.
fn push_section(
    body: &mut String,
    d: &Document,
    section: &Section,
    level: usize,
    following: &[Section],
) {
    let id = (level == 2).then(|| anchor(&section.title));
    body.push_str(&to_html(d, &heading(level, &section.title), id));
    for b in &section.blocks {
        body.push_str(&to_html(d, &block(b, following), None));
    }
    for sub in &section.subsections {
        push_section(body, d, sub, level + 1, &[]);
    }
}

/// One block's Markdown as HTML: a heading gets `id`, an image naming one of the document's
/// plots gets the PNG as its source.
fn to_html(d: &Document, md: &str, id: Option<String>) -> String {
    let events = Parser::new_ext(md, Options::ENABLE_TABLES).map(|event| match event {
        Event::Start(Tag::Heading {
            level,
            id: None,
            classes,
            attrs,
        }) if id.is_some() && level == HeadingLevel::H2 => Event::Start(Tag::Heading {
            level,
            id: id.clone().map(CowStr::from),
            classes,
            attrs,
        }),
        Event::Start(Tag::Image {
            link_type,
            dest_url,
            title,
            id,
        }) => {
            let dest_url = match d.plot(&dest_url) {
                Some(p) => {
                    let data = base64::engine::general_purpose::STANDARD.encode(&p.png);
                    CowStr::from(format!("data:image/png;base64,{data}"))
                }
                None => dest_url,
            };
            Event::Start(Tag::Image {
                link_type,
                dest_url,
                title,
                id,
            })
        }
        other => other,
    });
    let mut html = String::new();
    pulldown_cmark::html::push_html(&mut html, events);
    html
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
