//! The one document every report builds (verification, uncertainty, correlation, optimisation,
//! shock, qualification): a title, sections of paragraphs, tables with units, figures with
//! captions and notes. One [`Render`] per output format turns it into bytes (`markdown.rs`,
//! `html.rs`), so a report never lays out Markdown or HTML itself.

use super::plots::Plot;
use super::title_block::TitleBlock;
use super::{html::Html, markdown::Markdown};

/// A report as its reader meets it. Inline text (paragraphs, cells, list items) is Markdown
/// inline syntax: `code`, **bold**.
pub struct Document {
    /// The document's title (the page title and its first heading).
    pub title: String,
    /// Who signs it, and its id and revision; None for text printed on the terminal.
    pub title_block: Option<TitleBlock>,
    /// What stands before the first section: the verdict, the command.
    pub blocks: Vec<Block>,
    pub sections: Vec<Section>,
    /// The PNGs the figures name, written beside the document and embedded in the HTML.
    pub plots: Vec<Plot>,
}

/// A titled part of the document; its subsections follow its own blocks.
pub struct Section {
    pub title: String,
    pub blocks: Vec<Block>,
    pub subsections: Vec<Section>,
}

pub enum Block {
    Paragraph(String),
    /// A remark on what is shown beside it (a warning, how round-off is read).
    Note(String),
    List(Vec<String>),
    Table(Table),
    /// A plot by its file name, with the caption that says what it shows.
    Figure {
        file_name: String,
        caption: String,
    },
    /// The list of the sections that follow this one, linked to their headings.
    Contents,
}

/// A table: columns with their units, rows of formatted cells, an optional caption above.
pub struct Table {
    pub caption: Option<String>,
    pub columns: Vec<Column>,
    pub rows: Vec<Vec<String>>,
}

pub struct Column {
    pub name: String,
    /// Shown in the heading as `name [unit]`.
    pub unit: Option<String>,
    /// Figures are right-aligned so their digits line up.
    pub numeric: bool,
}

impl Column {
    /// A text column.
    pub fn text(name: &str) -> Column {
        Column {
            name: name.into(),
            unit: None,
            numeric: false,
        }
    }

    /// A column of figures, without a unit.
    pub fn number(name: &str) -> Column {
        Column {
            numeric: true,
            ..Column::text(name)
        }
    }

    /// A column of figures in `unit`.
    pub fn quantity(name: &str, unit: &str) -> Column {
        Column {
            unit: Some(unit.into()),
            ..Column::number(name)
        }
    }

    /// The heading as printed.
    pub fn heading(&self) -> String {
        match &self.unit {
            Some(u) => format!("{} [{u}]", self.name),
            None => self.name.clone(),
        }
    }
}

impl Table {
    pub fn new(columns: Vec<Column>, rows: Vec<Vec<String>>) -> Table {
        Table {
            caption: None,
            columns,
            rows,
        }
    }

    pub fn captioned(mut self, caption: String) -> Table {
        self.caption = Some(caption);
        self
    }
}

impl Section {
    pub fn new(title: impl Into<String>, blocks: Vec<Block>) -> Section {
        Section {
            title: title.into(),
            blocks,
            subsections: Vec::new(),
        }
    }
}

/// A format a document is rendered to.
pub trait Render {
    /// The file name's ending: `md`, `html`.
    fn extension(&self) -> &'static str;
    fn render(&self, document: &Document) -> String;
}

/// The formats every report is written in.
pub const FORMATS: [&dyn Render; 2] = [&Markdown, &Html];

impl Document {
    /// `{stem}.md`, `{stem}.html`, the files that go `beside` them (the JSON), then the PNGs,
    /// named, in memory.
    pub fn files(&self, stem: &str, beside: Vec<(String, Vec<u8>)>) -> Vec<(String, Vec<u8>)> {
        let mut files: Vec<(String, Vec<u8>)> = FORMATS
            .iter()
            .map(|f| {
                (
                    format!("{stem}.{}", f.extension()),
                    f.render(self).into_bytes(),
                )
            })
            .collect();
        files.extend(beside);
        files.extend(
            self.plots
                .iter()
                .map(|p| (p.file_name.clone(), p.png.clone())),
        );
        files
    }

    /// The document as Markdown text.
    pub fn markdown(&self) -> String {
        Markdown.render(self)
    }

    /// The plot a figure names.
    pub fn plot(&self, file_name: &str) -> Option<&Plot> {
        self.plots.iter().find(|p| p.file_name == file_name)
    }
}

/// "Plots": every plot as a figure captioned with its title.
pub fn plots_section<'a>(plots: impl IntoIterator<Item = &'a Plot>) -> Section {
    Section::new("Plots", plots.into_iter().map(figure).collect())
}

/// A figure for a plot, captioned with the plot's title.
pub fn figure(p: &Plot) -> Block {
    Block::Figure {
        file_name: p.file_name.clone(),
        caption: p.title.clone(),
    }
}
