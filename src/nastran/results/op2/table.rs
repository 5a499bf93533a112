//! Table framing. A table is its name record, `[-1]` and a 7-word header, then records each
//! behind three markers `[-k][1][x]` (k = 2, 3, …: the subtable name, then table 3 / table 4
//! pairs for results, columns for matrices); a `[0]` where the next record would start ends it.
//! One framing covers every table, so an unknown one is skipped without knowing what it holds.
//! A record may be empty — its three markers followed straight by the next record's (NX's
//! PCOMPT, the EFMASSS table of a MEFFMASS request, a zero matrix column): it is handed out as
//! no words and the table goes on.

use super::records::{Records, Step, Stop};
use super::words::Words;
use std::io::Read;

/// The next table's name; `None` at the closing `[0]` marker (whatever follows it is not read)
/// or at the end of the file between two tables (every table read was whole: nothing is
/// missing that the framing could tell, as in a file written by DMAP's OUTPUT2).
pub fn table_name<R: Read>(records: &mut Records<R>) -> Step<Option<String>> {
    if records.peek_marker()? == Some(0) || records.at_end()? {
        return Ok(None);
    }
    let words = records.data()?;
    // Names are 8 characters (two words); some writers add a date or a second copy after them.
    Ok(Some(words.text(0, 2)))
}

/// Reads a table's `[-1]` header record and returns a cursor over its records.
pub fn open<R: Read>(records: &mut Records<R>) -> Step<Table<'_, R>> {
    records.expect_marker(-1)?;
    records.data()?;
    Ok(Table {
        records,
        next: -2,
        done: false,
    })
}

/// The records of one table after its header.
pub struct Table<'a, R> {
    records: &'a mut Records<R>,
    next: i64,
    done: bool,
}

impl<R: Read> Table<'_, R> {
    /// The next record with its position (2 = the subtable name, 3 = the first table 3, …);
    /// `None` after the table's closing `[0]`.
    pub fn next(&mut self) -> Step<Option<(u32, Words<'_>)>> {
        if self.done {
            return Ok(None);
        }
        let at = self.records.offset();
        let k = self.records.marker()?;
        if k != self.next {
            return Err(Stop::Corrupt {
                at,
                what: format!("table marker {} expected, found {k}", self.next),
            });
        }
        self.records.expect_marker(1)?;
        self.records.marker()?;
        let position = (-k) as u32;
        self.next -= 1;
        match self.records.peek_marker()? {
            Some(0) => {
                self.records.marker()?;
                self.done = true;
                Ok(None)
            }
            // The next record's number: this one is empty.
            Some(m) if m == self.next => Ok(Some((position, self.records.empty()))),
            _ => Ok(Some((position, self.records.data()?))),
        }
    }

    /// Reads to the end of the table.
    pub fn skip(&mut self) -> Step<()> {
        while self.next()?.is_some() {}
        Ok(())
    }
}
