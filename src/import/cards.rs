//! Reading a deck into its three parts: executive control, case control and bulk data cards.
//! Bulk data may be small field (8 columns), large field (`NAME*`, 16 columns, two physical
//! lines per logical line) or free field (commas), continued by a mark in field 1 (`+`, `*`) or
//! a blank field 1; `$` starts a comment; `INCLUDE 'file'` reads another file in place.

use crate::error::{Error, Result};
pub use crate::nastran::card::Card;
use crate::nastran::card::Field;
use std::path::Path;

/// Nested INCLUDEs beyond this depth are refused (a file that includes itself).
const MAX_INCLUDE_DEPTH: usize = 16;

/// A physical line of executive or case control, upper-cased, comment removed.
#[derive(Debug, Clone)]
pub struct ControlLine {
    pub text: String,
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
                    Some(card) => card.fields.extend(data.into_iter().map(Field::read)),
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
                self.deck
                    .bulk
                    .push(Card::read(name, data, file.to_path_buf(), line));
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
        let text = |k: usize| cards[0].text(k).into_owned();
        assert_eq!(
            (0..5).map(text).collect::<Vec<_>>(),
            ["9", "1", "123456", "2", "3"]
        );
        assert_eq!((8..10).map(text).collect::<Vec<_>>(), ["4", "5"]);
        assert!(cards[0].is_blank(5));
    }

    /// What the deck writer writes, the importer reads back field for field, defaults included:
    /// the typed cards are the one statement of each card's layout.
    #[test]
    fn typed_cards_read_back_what_the_deck_writer_wrote() {
        use crate::nastran::card::*;
        use crate::nastran::deck::field::{CardWriter, FieldWidth};
        let grid = Grid {
            id: 7,
            cp: None,
            x: [0.05, -1219.2, 76.2],
            cd: Some(3),
        };
        let cord = Cord2 {
            kind: CordKind::Cylindrical,
            cid: 3,
            rid: 0,
            a: [1.0, 2.0, 3.0],
            b: [1.0, 2.0, 4.5],
            c: [2.0, 2.0, 3.0],
        };
        let conm2 = Conm2 {
            eid: 2,
            grid: 7,
            cid: 0,
            mass: 0.004,
            offset: [0.0; 3],
            inertia: [1.5e3, -2.0, 1.25e3, 0.0, 3.0, 2.0e3],
        };
        let rbe2 = Rbe2 {
            eid: 9,
            independent: 7,
            components: 123456,
            dependents: (10..21).collect(),
        };
        let cbush = Cbush {
            eid: 11,
            pid: 11,
            ga: 20,
            gb: Some(10),
            orientation: Orientation::None,
            cid: Some(3),
            s: Cbush::S,
            ocid: Cbush::OCID,
        };
        let oriented = Cbush {
            orientation: Orientation::Vector([0.0, 1.0, 0.0]),
            cid: None,
            s: 0.25,
            ..cbush.clone()
        };
        let pbush = Pbush {
            pid: 11,
            k: Some([4027.92, 4027.92, 1.8144e6, 0.0, 0.0, 0.0]),
            b: None,
            ge: Some([0.06; 6]),
        };
        let celas2 = Celas2 {
            eid: 1001,
            k: 961703.8,
            g1: Some(10),
            c1: Some(1),
            g2: Some(20),
            c2: Some(1),
            ge: 0.0,
        };
        for width in [FieldWidth::Large, FieldWidth::Small] {
            let mut w = CardWriter::new(width);
            let cards = [
                grid.card(),
                cord.card(),
                conm2.card(),
                rbe2.card("RBE2"),
                cbush.card(),
                oriented.card(),
                pbush.card(),
                celas2.card(),
            ];
            for c in &cards {
                w.card(c).unwrap();
            }
            let read = bulk(&w.finish());
            assert_eq!(read.len(), cards.len());
            assert_eq!(Grid::read(&read[0]).unwrap(), grid, "{width:?}");
            assert_eq!(Cord2::read(&read[1]).unwrap(), cord);
            assert_eq!(Conm2::read(&read[2]).unwrap(), conm2);
            assert_eq!(Rbe2::read(&read[3]).unwrap(), rbe2);
            assert_eq!(Cbush::read(&read[4]).unwrap(), cbush);
            assert_eq!(Cbush::read(&read[5]).unwrap(), oriented);
            assert_eq!(Pbush::read(&read[6]).unwrap(), pbush);
            assert_eq!(Celas2::read(&read[7]).unwrap(), celas2);
        }
        // The defaults are the card's, not the writer's: a bare CBUSH takes PID = EID, S = 0.5.
        let bare = &bulk("CBUSH,5,,20,10,,,,3\n")[0];
        let bush = Cbush::read(bare).unwrap();
        assert_eq!(
            (bush.pid, bush.s, bush.ocid, bush.cid),
            (5, 0.5, -1, Some(3))
        );
        let e = Rbe2::read(&bulk("RBE2,9,1,123456,2,THRU,5\n")[0]).unwrap_err();
        assert!(
            e.to_string()
                .contains("field 6: expected a dependent grid id"),
            "{e}"
        );
    }
}
