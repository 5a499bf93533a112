//! Words: the byte order and word size of a file ([`Layout`]), a record seen as words
//! ([`Words`]), and decoders fixed per layout ([`Word`], [`per_layout!`]) for the row loops.

use crate::nastran::results::values::Real;

/// Byte order and word size of a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    pub big_endian: bool,
    /// 4 or 8 bytes.
    pub word: usize,
}

impl Layout {
    /// The layout of a file that starts with these bytes (a one-word record holding 2 or 3).
    pub fn detect(head: &[u8]) -> Option<Layout> {
        let first: [u8; 4] = head.get(..4)?.try_into().ok()?;
        let layout = [false, true].into_iter().find_map(|big_endian| {
            let n = if big_endian {
                i32::from_be_bytes(first)
            } else {
                i32::from_le_bytes(first)
            };
            matches!(n, 4 | 8).then_some(Layout {
                big_endian,
                word: n as usize,
            })
        })?;
        // When the head is long enough, the marker must be POST -1's 3 or POST -2's 2.
        match head.get(4..4 + layout.word) {
            Some(w) if !matches!(layout.int(w), 2 | 3) => None,
            _ => Some(layout),
        }
    }

    #[inline]
    fn u32_at(self, b: &[u8]) -> u32 {
        let w = [b[0], b[1], b[2], b[3]];
        if self.big_endian {
            u32::from_be_bytes(w)
        } else {
            u32::from_le_bytes(w)
        }
    }

    #[inline]
    fn u64_at(self, b: &[u8]) -> u64 {
        let w = [b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]];
        if self.big_endian {
            u64::from_be_bytes(w)
        } else {
            u64::from_le_bytes(w)
        }
    }

    /// The record length word (always int32).
    pub fn length(self, b: &[u8]) -> i32 {
        self.u32_at(b) as i32
    }

    /// An integer word (`b` holds at least one word).
    #[inline]
    pub fn int(self, b: &[u8]) -> i64 {
        if self.word == 8 {
            self.u64_at(b) as i64
        } else {
            i64::from(self.u32_at(b) as i32)
        }
    }

    /// A real word.
    #[inline]
    pub fn real(self, b: &[u8]) -> f64 {
        if self.word == 8 {
            f64::from_bits(self.u64_at(b))
        } else {
            f64::from(f32::from_bits(self.u32_at(b)))
        }
    }

    /// Text words: 4 characters per word in 32-bit files; in 64-bit files each 8-byte word holds
    /// 4 characters and 4 blanks (NX) or 8 characters (MSC).
    pub fn text(self, b: &[u8]) -> String {
        let mut s = String::with_capacity(b.len());
        for w in b.chunks_exact(self.word) {
            let chars = if self.word == 8 && w[4..].iter().all(|&c| c == b' ') {
                &w[..4]
            } else {
                w
            };
            s.extend(chars.iter().map(|&c| {
                if c.is_ascii_graphic() || c == b' ' {
                    c as char
                } else {
                    ' '
                }
            }));
        }
        s.trim().to_string()
    }
}

/// A word view of a record.
#[derive(Clone, Copy)]
pub struct Words<'a> {
    pub bytes: &'a [u8],
    pub layout: Layout,
}

impl<'a> Words<'a> {
    #[inline]
    pub fn len(&self) -> usize {
        self.bytes.len() / self.layout.word
    }

    #[inline]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Word `i` (0-based) as an integer; 0 past the end.
    #[inline]
    pub fn int(&self, i: usize) -> i64 {
        let w = self.layout.word;
        self.bytes
            .get(i * w..(i + 1) * w)
            .map_or(0, |b| self.layout.int(b))
    }

    /// Word `i` (0-based) as a real; 0 past the end.
    #[inline]
    pub fn real(&self, i: usize) -> f64 {
        let w = self.layout.word;
        self.bytes
            .get(i * w..(i + 1) * w)
            .map_or(0.0, |b| self.layout.real(b))
    }

    /// `N` reals from word `from` (0-based); zeros past the end. (The row loops that hold most of
    /// a file decode through [`Row`] instead.)
    pub fn reals<const N: usize>(&self, from: usize) -> [f64; N] {
        std::array::from_fn(|i| self.real(from + i))
    }

    /// Words `from..to` (0-based) as text.
    pub fn text(&self, from: usize, to: usize) -> String {
        let w = self.layout.word;
        let end = (to * w).min(self.bytes.len());
        let start = (from * w).min(end);
        self.layout.text(&self.bytes[start..end])
    }

    /// Consecutive rows of `width` words; a partial last row is left out.
    #[inline]
    pub fn rows(&self, width: usize) -> impl Iterator<Item = Words<'a>> + use<'a> {
        let layout = self.layout;
        self.bytes
            .chunks_exact(width.max(1) * layout.word)
            .map(move |bytes| Words { bytes, layout })
    }

    /// Consecutive rows of `width` words decoded by `W` (which must be this record's layout,
    /// as [`per_layout!`] picks it); a partial last row is left out.
    #[inline]
    pub fn rows_as<W: Word>(
        &self,
        width: usize,
    ) -> impl ExactSizeIterator<Item = Row<'a, W>> + Clone + use<'a, W> {
        self.bytes
            .chunks_exact(width.max(1) * W::SIZE)
            .map(|bytes| Row {
                bytes,
                word: std::marker::PhantomData,
            })
    }
}

/// A word decoder fixed at compile time. The loops over the rows that hold nearly all of a
/// file's bytes (mode shapes, random curves) are compiled once per layout through
/// [`per_layout!`], with no test of word size or byte order per word.
pub trait Word {
    const SIZE: usize;
    /// The real type of the file's words (`f32` in 32-bit files), kept as it is.
    type Real: Real;
    /// The integer in the first word of `b`; 0 when `b` is shorter.
    fn int(b: &[u8]) -> i64;
    /// The real in the first word of `b`; 0 when `b` is shorter.
    fn real(b: &[u8]) -> f64;
    /// As [`Word::real`], in the file's own precision.
    fn real_word(b: &[u8]) -> Self::Real;
}

macro_rules! word {
    ($name:ident, $size:literal, $int:ty, $real:ty, $from:ident) => {
        pub struct $name;
        impl Word for $name {
            const SIZE: usize = $size;
            type Real = $real;
            #[inline(always)]
            fn int(b: &[u8]) -> i64 {
                b.first_chunk::<$size>()
                    .map_or(0, |w| <$int>::$from(*w) as i64)
            }
            #[inline(always)]
            fn real(b: &[u8]) -> f64 {
                Self::real_word(b).into()
            }
            #[inline(always)]
            fn real_word(b: &[u8]) -> $real {
                b.first_chunk::<$size>().map_or(0.0, |w| <$real>::$from(*w))
            }
        }
    };
}

word!(Le32, 4, i32, f32, from_le_bytes);
word!(Be32, 4, i32, f32, from_be_bytes);
word!(Le64, 8, i64, f64, from_le_bytes);
word!(Be64, 8, i64, f64, from_be_bytes);

/// Evaluates `$body` with `$w` naming the [`Word`] decoder of `$layout`.
macro_rules! per_layout {
    ($layout:expr, $w:ident => $body:expr) => {{
        use $crate::nastran::results::op2::words as r;
        match ($layout.word, $layout.big_endian) {
            (8, false) => {
                type $w = r::Le64;
                $body
            }
            (8, true) => {
                type $w = r::Be64;
                $body
            }
            (_, false) => {
                type $w = r::Le32;
                $body
            }
            (_, true) => {
                type $w = r::Be32;
                $body
            }
        }
    }};
}
pub(crate) use per_layout;

/// One row of a record, decoded by `W`.
#[derive(Clone, Copy)]
pub struct Row<'a, W> {
    bytes: &'a [u8],
    word: std::marker::PhantomData<W>,
}

impl<W: Word> Row<'_, W> {
    /// Word `i` (0-based) as an integer; 0 past the end.
    #[inline(always)]
    pub fn int(&self, i: usize) -> i64 {
        W::int(self.bytes.get(i * W::SIZE..).unwrap_or_default())
    }

    /// Word `i` (0-based) as a real; 0 past the end.
    #[inline(always)]
    pub fn real(&self, i: usize) -> f64 {
        W::real(self.bytes.get(i * W::SIZE..).unwrap_or_default())
    }

    /// Word `i` (0-based) as a real in the file's precision; 0 past the end.
    #[inline(always)]
    pub fn real_word(&self, i: usize) -> W::Real {
        W::real_word(self.bytes.get(i * W::SIZE..).unwrap_or_default())
    }

    /// `N` reals from word `from` (0-based) in the file's precision; zeros past the end.
    #[inline(always)]
    pub fn real_words<const N: usize>(&self, from: usize) -> [W::Real; N] {
        // One bounds check for the N words, so the compiler can load them at once.
        match self.bytes.get(from * W::SIZE..(from + N) * W::SIZE) {
            Some(b) => std::array::from_fn(|i| W::real_word(&b[i * W::SIZE..])),
            None => std::array::from_fn(|i| self.real_word(from + i)),
        }
    }

    /// `N` reals from word `from` (0-based).
    #[inline(always)]
    pub fn reals<const N: usize>(&self, from: usize) -> [f64; N] {
        self.real_words::<N>(from).map(Into::into)
    }
}
