//! A [`Document`] as Markdown (GitHub's dialect: pipe tables, heading anchors), blocks one blank
//! line apart.

use super::document::{Block, Document, Render, Section, Table};

pub struct Markdown;

impl Render for Markdown {
    fn extension(&self) -> &'static str {
        "md"
    }

    fn render(&self, d: &Document) -> String {
        let mut s = format!("# {}\n", d.title);
        for t in d.title_block.iter().flat_map(|b| b.tables()) {
            s.push('\n');
            s.push_str(&table(&t));
        }
        let mut numbers = Numbers::default();
        for b in &d.blocks {
            s.push('\n');
            s.push_str(&numbers.block(b, &d.sections));
        }
        for (i, section) in d.sections.iter().enumerate() {
            numbers.section(&mut s, section, 2, &d.sections[i + 1..]);
        }
        s
    }
}

/// The figures and tables numbered so far, as `report.html` numbers them.
#[derive(Default)]
struct Numbers {
    figures: usize,
    tables: usize,
}

impl Numbers {
    /// A section's heading, blocks and subsections; `following` are the sections after it,
    /// which a contents list links to.
    fn section(&mut self, s: &mut String, section: &Section, level: usize, following: &[Section]) {
        s.push('\n');
        s.push_str(&heading(level, &section.title));
        for b in &section.blocks {
            s.push('\n');
            s.push_str(&self.block(b, following));
        }
        for sub in &section.subsections {
            self.section(s, sub, level + 1, &[]);
        }
    }

    /// A block, a figure or a table with its number before its caption.
    fn block(&mut self, b: &Block, following: &[Section]) -> String {
        match b {
            Block::Figure { file_name, caption } => {
                self.figures += 1;
                format!(
                    "![{caption}]({file_name})\n\n*Figure {}: {caption}*\n",
                    self.figures
                )
            }
            Block::Table(t) => {
                self.tables += 1;
                let caption = t
                    .caption
                    .as_ref()
                    .map(|c| format!(": {c}"))
                    .unwrap_or_default();
                format!("Table {}{caption}\n\n{}", self.tables, table_body(t))
            }
            other => block(other, following),
        }
    }
}

pub(super) fn heading(level: usize, title: &str) -> String {
    format!("{} {title}\n", "#".repeat(level))
}

/// One block, ending in a newline.
pub(super) fn block(b: &Block, following: &[Section]) -> String {
    match b {
        Block::Paragraph(text) | Block::Note(text) => format!("{text}\n"),
        Block::List(items) => items.iter().map(|i| format!("- {i}\n")).collect(),
        Block::Table(t) => table(t),
        Block::Figure { file_name, caption } => format!("![{caption}]({file_name})\n"),
        Block::Contents => following
            .iter()
            .map(|s| format!("- [{}](#{})\n", s.title, anchor(&s.title)))
            .collect(),
    }
}

/// A pipe table: the caption as a paragraph above, then [`table_body`].
pub fn table(t: &Table) -> String {
    let caption = t
        .caption
        .as_ref()
        .map(|c| format!("{c}\n\n"))
        .unwrap_or_default();
    caption + &table_body(t)
}

/// The headings, the alignment row, the rows.
pub(super) fn table_body(t: &Table) -> String {
    let mut s = row(t.columns.iter().map(|c| c.heading()));
    s.push('|');
    for c in &t.columns {
        s.push_str(if c.numeric { "---:|" } else { "---|" });
    }
    s.push('\n');
    for r in &t.rows {
        s.push_str(&row(r.iter().cloned()));
    }
    s
}

/// `| a | b |`, an empty cell as `| |`.
fn row(cells: impl Iterator<Item = String>) -> String {
    let mut s = String::from("|");
    for c in cells {
        if c.is_empty() {
            s.push_str(" |");
        } else {
            s.push_str(&format!(" {c} |"));
        }
    }
    s.push('\n');
    s
}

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
