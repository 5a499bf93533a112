//! Fortran unformatted records, `[int32 n][n bytes][int32 n]`, streamed through one buffer.
//!
//! The first record tells the layout: its length read as little- or big-endian int32 is 4 for
//! 32-bit words or 8 for 64-bit words (int64 and f64 payload). A record that fits the buffer is
//! handed out in place; a longer one grows the buffer only as its bytes actually arrive, up to
//! [`MAX_RECORD`], so no allocation is ever sized by a length the file claims.

use super::words::{Layout, Words};
use std::io::Read;

/// The largest record (or block of a split record) accepted. Nastran writes blocks far smaller;
/// a larger claim is a damaged length word.
pub const MAX_RECORD: usize = 1 << 28;

/// Bytes read from the source at a time.
const CHUNK: usize = 1 << 20;

/// Why a file stopped being readable.
#[derive(Debug)]
pub enum Stop {
    /// The file ends inside a record (or table).
    Truncated {
        at: u64,
    },
    /// The bytes do not follow the record structure.
    Corrupt {
        at: u64,
        what: String,
    },
    Io(std::io::Error),
}

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stop::Truncated { at } => write!(f, "the file is truncated at byte {at}"),
            Stop::Corrupt { at, what } => write!(f, "byte {at}: {what}"),
            Stop::Io(e) => write!(f, "{e}"),
        }
    }
}

pub type Step<T> = std::result::Result<T, Stop>;

/// The records of one file, in order.
pub struct Records<R> {
    source: R,
    pub layout: Layout,
    buf: Vec<u8>,
    /// The unread bytes are `buf[start..end]`.
    start: usize,
    end: usize,
    /// File offset of `buf[start]`.
    offset: u64,
    eof: bool,
    /// A split record put together.
    joined: Vec<u8>,
}

impl<R: Read> Records<R> {
    /// Opens the stream; `None` when it does not start like an OP2.
    pub fn new(source: R) -> Step<Option<Records<R>>> {
        let mut records = Records {
            source,
            layout: Layout {
                big_endian: false,
                word: 4,
            },
            buf: vec![0; CHUNK],
            start: 0,
            end: 0,
            offset: 0,
            eof: false,
            joined: Vec::new(),
        };
        records.fill(16)?;
        match Layout::detect(&records.buf[..records.end]) {
            Some(layout) => {
                records.layout = layout;
                Ok(Some(records))
            }
            None => Ok(None),
        }
    }

    /// Byte offset of the next record.
    pub fn offset(&self) -> u64 {
        self.offset
    }

    /// Reads until `n` unread bytes are buffered or the file ends; the buffer grows only as
    /// bytes arrive.
    fn fill(&mut self, n: usize) -> Step<()> {
        if self.end - self.start >= n || self.eof {
            return Ok(());
        }
        self.buf.copy_within(self.start..self.end, 0);
        self.end -= self.start;
        self.start = 0;
        // A chunk at a time, but no further than a longer record: what is read past the
        // record is moved to the front by the next fill.
        let want = n.max(CHUNK);
        while self.end < n && !self.eof {
            if self.end == self.buf.len() {
                let grown = (self.buf.len() * 2).min(want);
                self.buf.resize(grown, 0);
            }
            let to = self.buf.len().min(want);
            match self.source.read(&mut self.buf[self.end..to]) {
                Ok(0) => self.eof = true,
                Ok(k) => self.end += k,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) => return Err(Stop::Io(e)),
            }
        }
        Ok(())
    }

    /// The length of the next record, without reading it; `None` at a clean end of file.
    fn next_length(&mut self) -> Step<Option<usize>> {
        self.fill(4)?;
        match self.end - self.start {
            0 => return Ok(None),
            1..4 => return Err(Stop::Truncated { at: self.offset }),
            _ => {}
        }
        let n = self.layout.length(&self.buf[self.start..]);
        if n < 0 || n as usize > MAX_RECORD {
            return Err(Stop::Corrupt {
                at: self.offset,
                what: format!("a record length of {n} bytes (expected 0 to {MAX_RECORD})"),
            });
        }
        Ok(Some(n as usize))
    }

    /// The next record's payload; `None` at a clean end of file.
    pub fn record(&mut self) -> Step<Option<&[u8]>> {
        let Some(n) = self.next_length()? else {
            return Ok(None);
        };
        self.fill(n + 8)?;
        if self.end - self.start < n + 8 {
            return Err(Stop::Truncated {
                at: self.offset + (self.end - self.start) as u64,
            });
        }
        let at = self.start;
        let trailer = self.layout.length(&self.buf[at + 4 + n..]);
        if trailer as usize != n {
            return Err(Stop::Corrupt {
                at: self.offset,
                what: format!("a record of {n} bytes closed by a length of {trailer}"),
            });
        }
        self.start += n + 8;
        self.offset += (n + 8) as u64;
        Ok(Some(&self.buf[at + 4..at + 4 + n]))
    }

    /// The value of the next record when it is a marker (a one-word record), without reading
    /// it; `None` at the end of the file or when the next record is data.
    pub fn peek_marker(&mut self) -> Step<Option<i64>> {
        let w = self.layout.word;
        if self.next_length()? != Some(w) {
            return Ok(None);
        }
        self.fill(w + 8)?;
        if self.end - self.start < w + 8 {
            return Err(Stop::Truncated {
                at: self.offset + (self.end - self.start) as u64,
            });
        }
        Ok(Some(self.layout.int(&self.buf[self.start + 4..])))
    }

    /// Whether every byte has been read.
    pub fn at_end(&mut self) -> Step<bool> {
        Ok(self.next_length()?.is_none())
    }

    /// A marker record; the end of the file here is a truncation.
    pub fn marker(&mut self) -> Step<i64> {
        let at = self.offset;
        let w = self.layout.word;
        let layout = self.layout;
        match self.record()? {
            Some(r) if r.len() == w => Ok(layout.int(r)),
            Some(r) => Err(Stop::Corrupt {
                at,
                what: format!("a marker expected, found a {}-byte record", r.len()),
            }),
            None => Err(Stop::Truncated { at }),
        }
    }

    /// A marker that must have the value `expected`.
    pub fn expect_marker(&mut self, expected: i64) -> Step<()> {
        let at = self.offset;
        match self.marker()? {
            m if m == expected => Ok(()),
            m => Err(Stop::Corrupt {
                at,
                what: format!("marker {expected} expected, found {m}"),
            }),
        }
    }

    /// A word-count marker and the one record it announces (the file header, whose records
    /// follow one another with nothing between them, cannot be split).
    pub fn single(&mut self) -> Step<Words<'_>> {
        let at = self.offset;
        self.marker()?;
        let layout = self.layout;
        let bytes = self.record()?.ok_or(Stop::Truncated { at })?;
        Ok(Words { bytes, layout })
    }

    /// An empty record (three markers with no data behind them).
    pub fn empty(&self) -> Words<'_> {
        Words {
            bytes: &[],
            layout: self.layout,
        }
    }

    /// A data record: its word-count marker, the first block, and any further blocks (each
    /// behind a positive marker of its own) joined to it.
    pub fn data(&mut self) -> Step<Words<'_>> {
        let at = self.offset;
        let words = self.marker()?;
        if words <= 0 {
            return Err(Stop::Corrupt {
                at,
                what: format!("a word count expected, found marker {words}"),
            });
        }
        let layout = self.layout;
        let n = self.next_length()?.ok_or(Stop::Truncated { at })?;
        // The block and the marker behind it in the buffer together, so peeking at the marker
        // cannot move the block.
        self.fill(n + 16 + layout.word)?;
        let block = self.start + 4..self.start + 4 + n;
        self.record()?;
        if !matches!(self.peek_marker()?, Some(m) if m > 0) {
            // The common case: one block, handed out in place.
            return Ok(Words {
                bytes: &self.buf[block],
                layout,
            });
        }
        let mut joined = std::mem::take(&mut self.joined);
        joined.clear();
        joined.extend_from_slice(&self.buf[block]);
        while matches!(self.peek_marker()?, Some(m) if m > 0) {
            self.marker()?;
            let at = self.offset;
            let block = self.record()?.ok_or(Stop::Truncated { at })?;
            if joined.len() + block.len() > MAX_RECORD {
                return Err(Stop::Corrupt {
                    at,
                    what: format!("a split record longer than {MAX_RECORD} bytes"),
                });
            }
            joined.extend_from_slice(block);
        }
        self.joined = joined;
        Ok(Words {
            bytes: &self.joined,
            layout,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(out: &mut Vec<u8>, payload: &[u8]) {
        let n = (payload.len() as i32).to_le_bytes();
        out.extend_from_slice(&n);
        out.extend_from_slice(payload);
        out.extend_from_slice(&n);
    }

    #[test]
    fn layouts_from_the_first_marker() {
        let le32 = [4, 0, 0, 0, 3, 0, 0, 0, 4, 0, 0, 0];
        let be32 = [0, 0, 0, 4, 0, 0, 0, 2, 0, 0, 0, 4];
        let le64 = [8, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0];
        assert_eq!(
            Layout::detect(&le32),
            Some(Layout {
                big_endian: false,
                word: 4
            })
        );
        assert_eq!(
            Layout::detect(&be32),
            Some(Layout {
                big_endian: true,
                word: 4
            })
        );
        assert_eq!(Layout::detect(&le64).map(|l| l.word), Some(8));
        assert_eq!(Layout::detect(b"1   MSC.NASTRAN"), None);
        assert_eq!(Layout::detect(&[4, 0, 0, 0, 9, 0, 0, 0]), None);
    }

    #[test]
    fn split_records_are_joined_and_markers_peeked() {
        let mut f = Vec::new();
        record(&mut f, &2i32.to_le_bytes());
        record(&mut f, &2i32.to_le_bytes());
        record(&mut f, &[1, 0, 0, 0]);
        record(&mut f, &1i32.to_le_bytes());
        record(&mut f, &[2, 0, 0, 0]);
        record(&mut f, &(-3i32).to_le_bytes());
        let Ok(Some(mut r)) = Records::new(&f[..]) else {
            panic!("not detected")
        };
        assert_eq!(r.marker().ok(), Some(2));
        let words = r.data().ok().map(|w| (w.len(), w.int(0), w.int(1)));
        assert_eq!(words, Some((2, 1, 2)));
        assert_eq!(r.peek_marker().ok(), Some(Some(-3)));
        assert_eq!(r.marker().ok(), Some(-3));
        assert!(matches!(r.record(), Ok(None)));
    }

    #[test]
    fn a_huge_claimed_length_is_refused_without_allocating() {
        let mut f = Vec::new();
        record(&mut f, &3i32.to_le_bytes());
        f.extend_from_slice(&i32::MAX.to_le_bytes());
        let Ok(Some(mut r)) = Records::new(&f[..]) else {
            panic!("not detected")
        };
        assert_eq!(r.marker().ok(), Some(3));
        assert!(matches!(r.record(), Err(Stop::Corrupt { .. })));
        let mut g = Vec::new();
        record(&mut g, &3i32.to_le_bytes());
        g.extend_from_slice(&1000i32.to_le_bytes());
        g.extend_from_slice(&[0; 10]);
        let Ok(Some(mut r)) = Records::new(&g[..]) else {
            panic!("not detected")
        };
        assert_eq!(r.marker().ok(), Some(3));
        assert!(matches!(r.record(), Err(Stop::Truncated { .. })));
        assert!(r.buf.len() <= CHUNK);
    }
}
