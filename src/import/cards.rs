//! Reading a deck into its three parts: executive control, case control and bulk data cards.
//! Bulk data may be small field (8 columns), large field (`NAME*`, 16 columns, two physical
//! lines per logical line) or free field (commas), continued by a mark in field 1 (`+`, `*`) or
//! a blank field 1; `$` starts a comment; `INCLUDE 'file'` reads another file in place.

use crate::error::{Error, Result};
use crate::nastran::deck::field::parse_real;
use std::path::{Path, PathBuf};

/// Nested INCLUDEs beyond this depth are refused (a file that includes itself).
const MAX_INCLUDE_DEPTH: usize = 16;

/// A physical line of executive or case control, upper-cased, comment removed.
#[derive(Debug, Clone)]
pub struct ControlLine {
    pub text: String,
    pub line: usize,
}

/// One logical bulk data card: its name and its data fields 2, 3, … (8 per logical line), each
/// trimmed and upper-cased; `line` is where the card starts in `file`.
#[derive(Debug, Clone)]
pub struct Card {
    pub name: String,
    pub fields: Vec<String>,
    pub file: PathBuf,
    pub line: usize,
}

#[derive(Debug, Default)]
pub struct DeckText {
    pub executive: Vec<ControlLine>,
    pub case_control: Vec<ControlLine>,
    pub bulk: Vec<Card>,
}

#[derive(Clone, Copy, PartialEq)]
enum Section {
    Executive,
    CaseControl,
    Bulk,
    Done,
}

/// Reads a deck and the files it includes. A file without `BEGIN BULK` is all bulk data.
pub fn read_deck(path: &Path) -> Result<DeckText> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let text = String::from_utf8_lossy(&bytes);
    let has_bulk_marker = text.lines().any(|l| {
        l.trim_start()
            .to_ascii_uppercase()
            .starts_with("BEGIN BULK")
    });
    let mut reader = Reader {
        deck: DeckText::default(),
        section: if has_bulk_marker {
            Section::Executive
        } else {
            Section::Bulk
        },
    };
    reader.read(path, &text, 0)?;
    Ok(reader.deck)
}

struct Reader {
    deck: DeckText,
    section: Section,
}

impl Reader {
    fn read(&mut self, file: &Path, text: &str, depth: usize) -> Result<()> {
        for (index, raw) in text.lines().enumerate() {
            let line = index + 1;
            let upper = raw.trim_start().to_ascii_uppercase();
            if upper.starts_with("INCLUDE") {
                self.include(file, raw, line, depth)?;
                continue;
            }
            match self.section {
                Section::Done => break,
                Section::Executive | Section::CaseControl => {
                    let text = strip_comment(&upper).trim_end().to_string();
                    if self.section == Section::Executive && text.trim() == "CEND" {
                        self.section = Section::CaseControl;
                    } else if text.trim_start().starts_with("BEGIN BULK") {
                        self.section = Section::Bulk;
                    } else if !text.trim().is_empty() {
                        let target = if self.section == Section::Executive {
                            &mut self.deck.executive
                        } else {
                            &mut self.deck.case_control
                        };
                        target.push(ControlLine { text, line });
                    }
                }
                Section::Bulk => {
                    if upper.starts_with("ENDDATA") {
                        self.section = Section::Done;
                    } else {
                        self.bulk_line(file, raw, line)?;
                    }
                }
            }
        }
        Ok(())
    }

    fn include(&mut self, file: &Path, raw: &str, line: usize, depth: usize) -> Result<()> {
        let err = |m: String| Error::Parse {
            file: file.to_path_buf(),
            message: format!("line {line}: INCLUDE: {m}"),
        };
        let rest = raw.trim_start()[7..].trim();
        let name = rest.trim_matches(|c| c == '\'' || c == '"').trim();
        if name.is_empty() || !rest.starts_with('\'') && !rest.starts_with('"') {
            return Err(err(format!(
                "expected a quoted file name on the same line, found \"{rest}\""
            )));
        }
        if depth >= MAX_INCLUDE_DEPTH {
            return Err(err(format!(
                "more than {MAX_INCLUDE_DEPTH} nested INCLUDEs (does a file include itself?)"
            )));
        }
        let path = file.parent().unwrap_or(Path::new(".")).join(name);
        let bytes = std::fs::read(&path).map_err(|e| err(format!("{}: {e}", path.display())))?;
        self.read(&path, &String::from_utf8_lossy(&bytes), depth + 1)
    }

    fn bulk_line(&mut self, file: &Path, raw: &str, line: usize) -> Result<()> {
        let text = expand_tabs(strip_comment(raw));
        if text.trim().is_empty() {
            return Ok(());
        }
        for (first, data) in physical_lines(&text) {
            let continuation = first.is_empty() || first.starts_with('+') || first.starts_with('*');
            if continuation {
                match self.deck.bulk.last_mut() {
                    Some(card) => card.fields.extend(data),
                    None => {
                        return Err(Error::Parse {
                            file: file.to_path_buf(),
                            message: format!(
                                "line {line}: a continuation (field 1 \"{first}\") with no card before it"
                            ),
                        });
                    }
                }
            } else {
                let name = first.trim_end_matches('*').to_string();
                self.deck.bulk.push(Card {
                    name,
                    fields: data,
                    file: file.to_path_buf(),
                    line,
                });
            }
        }
        Ok(())
    }
}

/// A physical bulk line as (field 1, data fields): free field splits at commas into groups of
/// ten fields (a free line's data past field 9 continues as if on the next line); fixed format
/// cuts 8 or 16 columns.
fn physical_lines(text: &str) -> Vec<(String, Vec<String>)> {
    let head: String = text.chars().take(10).collect();
    if head.contains(',') {
        let all: Vec<String> = text.split(',').map(clean).collect();
        let large = all.first().is_some_and(|f| f.ends_with('*'));
        let per_line = if large { 4 } else { 8 };
        return all
            .chunks(per_line + 2)
            .map(|chunk| {
                let mut data: Vec<String> = chunk.iter().skip(1).take(per_line).cloned().collect();
                data.resize(per_line, String::new());
                (chunk[0].clone(), data)
            })
            .collect();
    }
    let chars: Vec<char> = text.chars().collect();
    let cut = |a: usize, b: usize| -> String {
        clean(
            &chars[a.min(chars.len())..b.min(chars.len())]
                .iter()
                .collect::<String>(),
        )
    };
    let first = cut(0, 8);
    // `NAME*` opens a large-field card and `*mark` continues one.
    let large = first.ends_with('*') || first.starts_with('*');
    let (width, count) = if large { (16, 4) } else { (8, 8) };
    let data = (0..count)
        .map(|k| cut(8 + k * width, 8 + (k + 1) * width))
        .collect();
    vec![(first, data)]
}

fn clean(field: &str) -> String {
    field.trim().to_ascii_uppercase()
}

fn strip_comment(line: &str) -> &str {
    line.split('$').next().unwrap_or("")
}

fn expand_tabs(line: &str) -> String {
    let mut out = String::with_capacity(line.len());
    for c in line.chars() {
        if c == '\t' {
            let pad = 8 - out.chars().count() % 8;
            out.extend(std::iter::repeat_n(' ', pad));
        } else {
            out.push(c);
        }
    }
    out
}

impl Card {
    /// The card's id (field 2) for messages, or its name alone.
    pub fn label(&self) -> String {
        match self.fields.first().filter(|f| !f.is_empty()) {
            Some(id) => format!("{} {id}", self.name),
            None => self.name.clone(),
        }
    }

    /// An error naming the file, the line and the card.
    pub fn error(&self, message: impl std::fmt::Display) -> Error {
        Error::Parse {
            file: self.file.clone(),
            message: format!("line {}: {}: {message}", self.line, self.label()),
        }
    }

    /// Data field `index` (0 = field 2), blank when the card is shorter.
    pub fn text(&self, index: usize) -> &str {
        self.fields.get(index).map_or("", String::as_str)
    }

    fn field_error(&self, index: usize, expected: &str) -> Error {
        self.error(format!(
            "field {}: expected {expected}, found \"{}\"",
            index + 2,
            self.text(index)
        ))
    }

    /// An integer field; None when blank.
    pub fn int_or_blank(&self, index: usize) -> Result<Option<i64>> {
        let t = self.text(index);
        if t.is_empty() {
            return Ok(None);
        }
        t.parse::<i64>()
            .map(Some)
            .map_err(|_| self.field_error(index, "an integer"))
    }

    pub fn int(&self, index: usize) -> Result<i64> {
        self.int_or_blank(index)?
            .ok_or_else(|| self.field_error(index, "an integer"))
    }

    /// A real field (integers accepted); None when blank.
    pub fn real_or_blank(&self, index: usize) -> Result<Option<f64>> {
        let t = self.text(index);
        if t.is_empty() {
            return Ok(None);
        }
        match parse_real(t) {
            Some(v) if v.is_finite() => Ok(Some(v)),
            _ => Err(self.field_error(index, "a real number")),
        }
    }

    pub fn real(&self, index: usize) -> Result<f64> {
        self.real_or_blank(index)?
            .ok_or_else(|| self.field_error(index, "a real number"))
    }

    pub fn real_or(&self, index: usize, default: f64) -> Result<f64> {
        Ok(self.real_or_blank(index)?.unwrap_or(default))
    }

    /// The card's id (field 2) as a positive integer.
    pub fn id(&self) -> Result<i64> {
        match self.int(0)? {
            id if id > 0 => Ok(id),
            _ => Err(self.field_error(0, "a positive id")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bulk(text: &str) -> Vec<Card> {
        let dir = std::env::temp_dir().join(format!("isoverify-cards-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(format!("{}.bdf", text.len()));
        std::fs::write(&path, text).unwrap();
        read_deck(&path).unwrap().bulk
    }

    #[test]
    fn the_three_field_formats_give_the_same_card() {
        let fixed = |fields: &[&str], width: usize| -> String {
            let mut line = format!("{:<8}", fields[0]);
            for f in &fields[1..] {
                line.push_str(&format!("{f:<width$}"));
            }
            line + "\n"
        };
        let small = fixed(
            &[
                "CONM2", "2", "5002", "", "0.004", "1.0", "2.0", "3.0", "", "+A",
            ],
            8,
        ) + &fixed(&["+A", "1.5+3", "0.0", "2.0"], 8);
        let large = fixed(&["CONM2*", "2", "5002", "", "0.004", "*A"], 16)
            + &fixed(&["*A", "1.0", "2.0", "3.0", "", "*B"], 16)
            + &fixed(&["*B", "1.5+3", "0.0", "2.0"], 16);
        let free = "conm2,2,5002,,0.004,1.0,2.0,3.0,,+A\n+A,1.5+3,0.0,2.0\n".to_string();
        for text in [small, large, free] {
            let cards = bulk(&text);
            assert_eq!(cards.len(), 1, "{text}");
            let c = &cards[0];
            assert_eq!(c.name, "CONM2");
            assert_eq!(c.int(1).unwrap(), 5002);
            assert_eq!(c.real(3).unwrap(), 0.004);
            assert_eq!(c.real(6).unwrap(), 3.0);
            assert_eq!(c.real(8).unwrap(), 1500.0, "{text}: {:?}", c.fields);
            assert_eq!(c.real(10).unwrap(), 2.0);
        }
    }

    #[test]
    fn blank_field_one_continues_and_tabs_expand() {
        let cards = bulk("$ comment\nRBE2\t9\t1\t123456\t2\t3\n\t4\t5 $ trailing\n");
        assert_eq!(cards.len(), 1);
        assert_eq!(cards[0].fields[..5], ["9", "1", "123456", "2", "3"]);
        assert_eq!(cards[0].fields[8..10], ["4", "5"]);
    }
}
