//! A minimal OP2 writer for tests and the bench: the file header, tables framed as Nastran
//! frames them, table-3 headers, rows; either byte order, 32- or 64-bit words, records split
//! into blocks on request.
#![allow(dead_code)]

use std::io::Write;

/// One word: an integer, a real, or 4 characters of text.
#[derive(Debug, Clone, Copy)]
pub enum W {
    I(i64),
    F(f64),
    T([u8; 4]),
}

/// Text as words of 4 characters, blank padded.
pub fn text(s: &str, words: usize) -> Vec<W> {
    let mut bytes = s.as_bytes().to_vec();
    bytes.resize(words * 4, b' ');
    bytes
        .chunks(4)
        .map(|c| W::T([c[0], c[1], c[2], c[3]]))
        .collect()
}

pub struct Op2Writer<O: Write> {
    out: O,
    pub big_endian: bool,
    pub word: usize,
    next: i64,
    /// Split every data record into blocks of at most this many words (0: never).
    pub split_words: usize,
}

impl<O: Write> Op2Writer<O> {
    pub fn new(out: O, big_endian: bool, word: usize) -> Self {
        Op2Writer {
            out,
            big_endian,
            word,
            next: 0,
            split_words: 0,
        }
    }

    pub fn into_inner(self) -> O {
        self.out
    }

    fn int32(&self, v: i32) -> [u8; 4] {
        if self.big_endian {
            v.to_be_bytes()
        } else {
            v.to_le_bytes()
        }
    }

    pub fn encode(&self, words: &[W], bytes: &mut Vec<u8>) {
        for w in words {
            match (*w, self.word) {
                (W::I(v), 4) => bytes.extend_from_slice(&self.int32(v as i32)),
                (W::I(v), _) => bytes.extend_from_slice(&if self.big_endian {
                    v.to_be_bytes()
                } else {
                    v.to_le_bytes()
                }),
                (W::F(v), 4) => {
                    let b = (v as f32).to_bits() as i32;
                    bytes.extend_from_slice(&self.int32(b))
                }
                (W::F(v), _) => bytes.extend_from_slice(&if self.big_endian {
                    v.to_bits().to_be_bytes()
                } else {
                    v.to_bits().to_le_bytes()
                }),
                (W::T(t), 4) => bytes.extend_from_slice(&t),
                // NX's 64-bit text: 4 characters and 4 blanks a word.
                (W::T(t), _) => {
                    bytes.extend_from_slice(&t);
                    bytes.extend_from_slice(b"    ");
                }
            }
        }
    }

    pub fn record(&mut self, payload: &[u8]) {
        let n = self.int32(payload.len() as i32);
        self.out.write_all(&n).unwrap();
        self.out.write_all(payload).unwrap();
        self.out.write_all(&n).unwrap();
    }

    pub fn marker(&mut self, m: i64) {
        let mut b = Vec::new();
        self.encode(&[W::I(m)], &mut b);
        self.record(&b);
    }

    /// A data record of already encoded words, split into blocks when asked.
    pub fn data_bytes(&mut self, bytes: &[u8]) {
        let block = if self.split_words == 0 {
            bytes.len().max(1)
        } else {
            self.split_words * self.word
        };
        for part in bytes.chunks(block) {
            self.marker((part.len() / self.word) as i64);
            self.record(part);
        }
    }

    pub fn data(&mut self, words: &[W]) {
        let mut b = Vec::new();
        self.encode(words, &mut b);
        self.data_bytes(&b);
    }

    /// POST,-1's header with a version such as `NX10.1` or `XXXXXXXX`.
    pub fn header(&mut self, version: &str) {
        self.header_dated(version, [4, 10, 13]);
    }

    /// POST,-1's header with a version of any length and a date (month, day, 2-digit year).
    pub fn header_dated(&mut self, version: &str, date: [i64; 3]) {
        for (count, words) in [
            (3, date.map(W::I).to_vec()),
            (7, text("NASTRAN FORT TAPE ID CODE - ", 7)),
            (
                version.len().div_ceil(4) as i64,
                text(version, version.len().div_ceil(4)),
            ),
        ] {
            self.marker(count);
            let mut b = Vec::new();
            self.encode(&words, &mut b);
            self.record(&b);
        }
        self.marker(-1);
        self.marker(0);
    }

    pub fn begin_table(&mut self, name: &str) {
        self.data(&text(name, 2));
        self.marker(-1);
        self.data(&[
            W::I(101),
            W::I(0),
            W::I(0),
            W::I(0),
            W::I(0),
            W::I(0),
            W::I(0),
        ]);
        self.next = -2;
        self.block(&text(name, 2));
    }

    /// The next record of the open table (table 3, table 4, …).
    pub fn block(&mut self, words: &[W]) {
        let mut b = Vec::new();
        self.encode(words, &mut b);
        self.block_bytes(&b);
    }

    pub fn block_bytes(&mut self, bytes: &[u8]) {
        for m in [self.next, 1, 0] {
            self.marker(m);
        }
        self.next -= 1;
        self.data_bytes(bytes);
    }

    pub fn end_table(&mut self) {
        for m in [self.next, 1, 0, 0] {
            self.marker(m);
        }
    }

    pub fn finish(&mut self) {
        self.marker(0);
        self.out.flush().unwrap();
    }
}

/// A 146-word table 3: approach code, table code (sort·1000 + code), subcase, words 5–7,
/// random code, format code, words per row, and a title.
#[allow(clippy::too_many_arguments)]
pub fn table3(
    approach: i64,
    table_code: i64,
    subcase: i64,
    word5: W,
    word6: W,
    random_code: i64,
    format_code: i64,
    num_wide: i64,
    title: &str,
) -> Vec<W> {
    let mut w = vec![W::I(0); 50];
    w[0] = W::I(approach);
    w[1] = W::I(table_code);
    w[3] = W::I(subcase);
    w[4] = word5;
    w[5] = word6;
    w[7] = W::I(random_code);
    w[8] = W::I(format_code);
    w[9] = W::I(num_wide);
    w.extend(text(title, 32));
    w.extend(text("", 64));
    w
}

/// A real row: node·10 + device, grid type, six values.
pub fn real_row(node: i64, grid_type: i64, values: [f64; 6], out: &mut Vec<W>) {
    out.push(W::I(node * 10));
    out.push(W::I(grid_type));
    out.extend(values.map(W::F));
}
