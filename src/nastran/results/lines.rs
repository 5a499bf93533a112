//! Line-by-line reading with a bounded buffer: CR/LF and LF line ends, invalid UTF-8 replaced,
//! over-long lines cut (a multi-GB file without newlines must not become one String). A line
//! that lies whole in the reader's buffer is handed out from it, found with memchr and not
//! copied; only a line across the buffer's end is gathered into a line buffer. Printed output
//! is ASCII, which is checked faster than UTF-8 is validated.

use std::io::{self, BufRead};

/// Longest line kept; printed output is 132 columns, punch 80.
pub const MAX_LINE: usize = 64 * 1024;

pub struct Lines<R> {
    reader: R,
    buf: Vec<u8>,
    /// A line read ahead by `peek_first_text`, handed out again by the first `next_line`.
    pending: Option<Vec<u8>>,
    /// Bytes of the reader's buffer handed out as the last line, consumed at the next read.
    handed_out: usize,
    pub clipped_lines: u64,
    /// Blank lines `peek_first_text` passed over: the first line handed out is this many + 1.
    pub leading_blank_lines: u64,
}

impl<R: BufRead> Lines<R> {
    pub fn new(reader: R) -> Self {
        Lines {
            reader,
            buf: Vec::with_capacity(256),
            pending: None,
            handed_out: 0,
            clipped_lines: 0,
            leading_blank_lines: 0,
        }
    }

    /// The next line without its line end, or `None` at the end of the input.
    pub fn next_line(&mut self) -> io::Result<Option<&str>> {
        self.reader.consume(std::mem::take(&mut self.handed_out));
        if let Some(line) = self.pending.take() {
            self.buf = line;
        } else if let Some(end) = first_line_end(self.reader.fill_buf()?) {
            self.handed_out = end + 1;
            // The buffer is not read again before `consume`, so this is the same bytes.
            let available = self.reader.fill_buf()?;
            let line = available[..end]
                .strip_suffix(b"\r")
                .unwrap_or(&available[..end]);
            if line.is_ascii() {
                // SAFETY: ASCII is UTF-8.
                return Ok(Some(unsafe { std::str::from_utf8_unchecked(line) }));
            }
            if let Ok(text) = std::str::from_utf8(line) {
                return Ok(Some(text));
            }
            self.buf.clear();
            self.buf.extend_from_slice(line);
        } else if !self.read_raw()? {
            return Ok(None);
        }
        if std::str::from_utf8(&self.buf).is_err() {
            self.buf = String::from_utf8_lossy(&self.buf).into_owned().into_bytes();
        }
        Ok(std::str::from_utf8(&self.buf).ok())
    }

    /// Reads ahead to the first line that is not blank and returns it; every line read stays
    /// available to `next_line` except leading blank lines, which no reader needs.
    pub fn peek_first_text(&mut self) -> io::Result<Option<&str>> {
        self.reader.consume(std::mem::take(&mut self.handed_out));
        loop {
            if !self.read_raw()? {
                return Ok(None);
            }
            if self.buf.iter().any(|b| !b.is_ascii_whitespace()) {
                if std::str::from_utf8(&self.buf).is_err() {
                    self.buf = String::from_utf8_lossy(&self.buf).into_owned().into_bytes();
                }
                self.pending = Some(self.buf.clone());
                return Ok(std::str::from_utf8(&self.buf).ok());
            }
            self.leading_blank_lines += 1;
        }
    }

    /// Fills `buf` with the next raw line; false at the end of the input.
    fn read_raw(&mut self) -> io::Result<bool> {
        self.buf.clear();
        // `take` bounds the line; the standard library finds the newline quickly.
        let read =
            io::Read::take(&mut self.reader, MAX_LINE as u64).read_until(b'\n', &mut self.buf)?;
        if read == 0 {
            return Ok(false);
        }
        if self.buf.last() == Some(&b'\n') {
            self.buf.pop();
        } else if self.buf.len() >= MAX_LINE {
            // Skip the rest of an over-long line, a bounded piece at a time.
            self.clipped_lines += 1;
            let mut rest = Vec::new();
            loop {
                rest.clear();
                let n = io::Read::take(&mut self.reader, MAX_LINE as u64)
                    .read_until(b'\n', &mut rest)?;
                if n == 0 || rest.last() == Some(&b'\n') {
                    break;
                }
            }
        }
        if self.buf.last() == Some(&b'\r') {
            self.buf.pop();
        }
        Ok(true)
    }
}

/// Where the first line of `available` ends, when it is shorter than [`MAX_LINE`] with its
/// line end (a longer one is cut by `read_raw`).
fn first_line_end(available: &[u8]) -> Option<usize> {
    memchr::memchr(b'\n', available.get(..MAX_LINE).unwrap_or(available))
        .filter(|&end| end < MAX_LINE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crlf_lf_and_a_last_line_without_end() {
        let mut lines = Lines::new(&b"a\r\nb\n\nc"[..]);
        let mut seen = Vec::new();
        while let Some(line) = lines.next_line().unwrap_or(None) {
            seen.push(line.to_string());
        }
        assert_eq!(seen, ["a", "b", "", "c"]);
    }

    #[test]
    fn peek_keeps_the_first_line_with_text() {
        let mut lines = Lines::new(&b"\n  \n$TITLE\nnext\n"[..]);
        assert_eq!(lines.peek_first_text().unwrap_or(None), Some("$TITLE"));
        assert_eq!(lines.next_line().unwrap_or(None), Some("$TITLE"));
        assert_eq!(lines.next_line().unwrap_or(None), Some("next"));
        assert_eq!(lines.next_line().unwrap_or(None), None);
    }

    #[test]
    fn long_lines_are_cut_and_counted() {
        let mut text = vec![b'x'; MAX_LINE + 10];
        text.extend_from_slice(b"\nend\n");
        let mut lines = Lines::new(&text[..]);
        assert_eq!(
            lines.next_line().unwrap_or(None).map(str::len),
            Some(MAX_LINE)
        );
        assert_eq!(lines.next_line().unwrap_or(None), Some("end"));
        assert_eq!(lines.clipped_lines, 1);
    }
}
