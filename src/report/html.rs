//! A [`Document`] as one self-contained HTML page that prints as a document one signs: the
//! title block, figures and tables numbered and captioned, page numbers and a running header
//! on every A4 page. Inline text goes through the Markdown renderer and pulldown-cmark; the
//! sections' headings get their anchors here; the plots are embedded as data URIs so the page
//! opens from disk anywhere.

use super::document::{Block, Document, Render, Section};
use super::markdown::{anchor, block, heading, table_body};
use base64::Engine;
use pulldown_cmark::{CowStr, Event, HeadingLevel, Options, Parser, Tag};

pub struct Html;

/// Screen: readable tables (header band, zebra rows, tabular figures; the figures, which the
/// Markdown right-aligns, never wrap, the text does; a table wider than the window scrolls in its
/// own box, and a name in code cells is never broken). Print: A4 with page numbers; a page
/// never breaks after a heading or inside a figure or a table row, and is never forced to
/// break, so short sections share a page; a long table continues with its header repeated.
const STYLE: &str = "body{font-family:'DejaVu Sans',sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#111;line-height:1.35}\
h1{font-size:1.6em;border-bottom:3px solid #335;padding-bottom:.2em}h2{font-size:1.3em;border-bottom:1px solid #99a;margin-top:1.6em}\
table{border-collapse:collapse;margin:.4em 0;font-size:.85em}th,td{border:1px solid #bbc;padding:3px 7px;vertical-align:top}\
th{background:#dde3f0;text-align:left}tr:nth-child(even) td{background:#f5f6fa}\
td{font-variant-numeric:tabular-nums}td[style*=right]{white-space:nowrap}\
div.title-block table{width:100%;margin:0;font-size:.9em}div.title-block td{height:1.6em}\
figure{margin:1em 0}figcaption{font-size:.85em;font-style:italic;color:#334}figure.table figcaption{margin-bottom:.2em}\
img{max-width:100%;border:1px solid #ddd}code{font-size:.85em;word-break:break-all}\
@media screen{figure.table{overflow-x:auto}td code{word-break:normal;white-space:nowrap}}\
@page{size:A4;margin:16mm 12mm 14mm 12mm;@bottom-right{content:\"Page \" counter(page) \" of \" counter(pages);font:8pt 'DejaVu Sans',sans-serif}}\
@media print{body{max-width:none;margin:0;font-size:9pt}h1,h2,h3,figure.table figcaption{break-after:avoid}\
figure:not(.table),tr,img{break-inside:avoid}thead{display:table-header-group}table{font-size:7pt}td,th{padding:2px 4px}\
table{width:100%}img{max-height:72mm;width:auto}section.summary figure:not(.table){display:inline-block;width:49.5%;margin:0}\
section.summary img{max-height:none;width:100%}a{color:inherit;text-decoration:none}}";

impl Render for Html {
    fn extension(&self) -> &'static str {
        "html"
    }

    fn render(&self, d: &Document) -> String {
        let mut page = Page {
            d,
            body: to_html(&heading(1, &d.title), None),
            figures: 0,
            tables: 0,
        };
        for t in d.title_block.iter().flat_map(|b| b.tables()) {
            page.body += &format!(
                "<div class=\"title-block\">\n{}</div>\n",
                to_html(&table_body(&t), None)
            );
        }
        for b in &d.blocks {
            page.block(b, &d.sections);
        }
        for (i, section) in d.sections.iter().enumerate() {
            page.section(section, 2, &d.sections[i + 1..]);
        }
        let title = escape(&d.title);
        let header = d
            .title_block
            .as_ref()
            .map_or(d.title.clone(), |b| b.running_header(&d.title))
            .replace('\\', "\\\\")
            .replace('"', "\\\"")
            .replace('<', "\\3c ");
        let body = page.body;
        format!(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title}</title>\n<style>{STYLE}\
             @page{{@top-left{{content:\"{header}\";font:8pt 'DejaVu Sans',sans-serif;color:#445}}}}</style>\n</head>\n<body>\n{body}</body>\n</html>\n"
        )
    }
}

/// The page being written, with the figures and tables numbered so far.
struct Page<'a> {
    d: &'a Document,
    body: String,
    figures: usize,
    tables: usize,
}

impl Page<'_> {
    /// A section's heading, its blocks and its subsections; a top-level one in a `<section>`
    /// named for it, its heading with the id the contents list links to.
    fn section(&mut self, section: &Section, level: usize, following: &[Section]) {
        let id = (level == 2).then(|| anchor(&section.title));
        if let Some(id) = &id {
            self.body += &format!("<section class=\"{id}\">\n");
        }
        self.body += &to_html(&heading(level, &section.title), id.clone());
        for b in &section.blocks {
            self.block(b, following);
        }
        for sub in &section.subsections {
            self.section(sub, level + 1, &[]);
        }
        if id.is_some() {
            self.body += "</section>\n";
        }
    }

    /// A figure or a table in a numbered `<figure>` with its caption; any other block as
    /// Markdown renders it.
    fn block(&mut self, b: &Block, following: &[Section]) {
        match b {
            Block::Figure { file_name, caption } => {
                self.figures += 1;
                let src = self.d.plot(file_name).map_or(file_name.clone(), |p| {
                    let data = base64::engine::general_purpose::STANDARD.encode(&p.png);
                    format!("data:image/png;base64,{data}")
                });
                self.body += &format!(
                    "<figure>\n<img src=\"{src}\" alt=\"{}\">\n<figcaption>Figure {}: {}</figcaption>\n</figure>\n",
                    escape(caption).replace('"', "&quot;"),
                    self.figures,
                    escape(caption)
                );
            }
            Block::Table(t) => {
                self.tables += 1;
                let caption = t
                    .caption
                    .as_ref()
                    .map(|c| format!(": {}", inline(c)))
                    .unwrap_or_default();
                self.body += &format!(
                    "<figure class=\"table\">\n<figcaption>Table {}{caption}</figcaption>\n{}</figure>\n",
                    self.tables,
                    to_html(&table_body(t), None)
                );
            }
            other => self.body += &to_html(&block(other, following), None),
        }
    }
}

/// Inline Markdown (`code`, **bold**) as HTML, without the paragraph around it.
fn inline(text: &str) -> String {
    let mut html = String::new();
    let events = Parser::new(text).filter(|e| {
        !matches!(
            e,
            Event::Start(Tag::Paragraph) | Event::End(pulldown_cmark::TagEnd::Paragraph)
        )
    });
    pulldown_cmark::html::push_html(&mut html, events);
    html.trim_end().to_string()
}

/// One block's Markdown as HTML, a heading with `id`.
fn to_html(md: &str, id: Option<String>) -> String {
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
