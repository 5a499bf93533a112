//! Fortran-printed numbers and the whitespace-separated fields of a printed line.
//!
//! Nastran prints `1.8144+6` (exponent without the E), `1.0D-3` (double precision), `0.0`, and
//! when a negative number fills its field two numbers touch: `1.000000E+00-2.000000E+00`.
//! A sign that follows mantissa digits is read as the exponent; a sign after a complete
//! exponent starts the next number.

use nom::branch::alt;
use nom::character::complete::{char, digit0, digit1, satisfy};
use nom::combinator::{opt, value};
use nom::{IResult, Parser};

use super::decimal::{Number, table_decimal, table_decimal_prefix};

/// One number: `[sign] mantissa [exponent]`, where the exponent is `E|D [sign] digits` or a bare
/// `sign digits`. Returns the bytes it covers; `to_f64` turns them into a value.
pub fn fortran_number(input: &[u8]) -> IResult<&[u8], &[u8]> {
    let sign = || satisfy(|c| c == '+' || c == '-');
    let mantissa = alt((
        value((), (digit1, opt((char('.'), digit0)))),
        value((), (char('.'), digit1)),
    ));
    let exponent = alt((
        value(
            (),
            (
                satisfy(|c| matches!(c, 'E' | 'e' | 'D' | 'd')),
                opt(sign()),
                digit1,
            ),
        ),
        value((), (sign(), digit1)),
    ));
    // The covered text is measured from what is left (nom 8's `recognize` over these
    // sequences returned a shortened text).
    let (rest, _) = (opt(sign()), mantissa, opt(exponent)).parse(input)?;
    Ok((rest, &input[..input.len() - rest.len()]))
}

/// Where the blanks from byte `from` of `line` end. Printed tables are mostly blanks (a value
/// is right-justified in a 15-column field; NASTRAN-95 pads every line to 132 columns), so runs
/// of spaces are skipped eight bytes at a time before other whitespace is looked at byte by byte.
pub fn skip_blanks(line: &[u8], mut from: usize) -> usize {
    const SPACES: u64 = u64::from_ne_bytes([b' '; 8]);
    while let Some(word) = line.get(from..from + 8) {
        let word = u64::from_le_bytes(word.try_into().unwrap_or([0; 8]));
        let other = word ^ SPACES;
        if other != 0 {
            from += (other.trailing_zeros() / 8) as usize;
            break;
        }
        from += 8;
    }
    while line.get(from).is_some_and(u8::is_ascii_whitespace) {
        from += 1;
    }
    from
}

/// Where the blanks at the end of `line` start (see [`skip_blanks`]).
fn trailing_blanks(line: &[u8]) -> usize {
    const SPACES: u64 = u64::from_ne_bytes([b' '; 8]);
    let mut end = line.len();
    while end >= 8 {
        let word = u64::from_le_bytes(line[end - 8..end].try_into().unwrap_or([0; 8]));
        let other = word ^ SPACES;
        if other != 0 {
            end -= (other.leading_zeros() / 8) as usize;
            break;
        }
        end -= 8;
    }
    while end > 0 && line[end - 1].is_ascii_whitespace() {
        end -= 1;
    }
    end
}

/// `line` without the blanks at its end.
pub fn trim_end_blanks(line: &str) -> &str {
    line.get(..trailing_blanks(line.as_bytes())).unwrap_or(line)
}

/// The value of a [`fortran_number`] text, without allocating for any printed number.
pub fn to_f64(text: &[u8]) -> Option<f64> {
    // Common case first: table decimals, then what the standard library reads directly.
    if let Some(v) = table_decimal(text) {
        return Some(v);
    }
    let as_str = std::str::from_utf8(text).ok()?;
    if let Ok(v) = as_str.parse::<f64>() {
        return Some(v);
    }
    // Rewrite `D` to `E` and insert the missing `E` before a bare exponent sign, in a buffer
    // on the stack (a printed number is far shorter than it).
    let mut normal = [0u8; 64];
    let mut len = 0;
    for (i, &c) in text.iter().enumerate() {
        let bare_sign = matches!(c, b'+' | b'-') && i > 0 && text[i - 1].is_ascii_digit();
        let out: &[u8] = match c {
            b'D' | b'd' => b"E",
            b'+' if bare_sign => b"E+",
            b'-' if bare_sign => b"E-",
            _ => std::slice::from_ref(&text[i]),
        };
        normal.get_mut(len..len + out.len())?.copy_from_slice(out);
        len += out.len();
    }
    std::str::from_utf8(&normal[..len])
        .ok()?
        .parse::<f64>()
        .ok()
}

/// One number and its value at the start of `input` (the grammar of a printed value), with the
/// decimal it was printed as where that packs.
pub fn fortran_value(input: &[u8]) -> IResult<&[u8], Number> {
    // Most printed values are table decimals, read in one pass; the grammar reads the rest.
    if let Some((n, len)) = table_decimal_prefix(input) {
        return Ok((&input[len..], n));
    }
    let (rest, text) = fortran_number(input)?;
    match to_f64(text) {
        Some(v) => Ok((rest, Number::Double(v))),
        None => Err(nom::Err::Error(nom::error::Error::new(
            input,
            nom::error::ErrorKind::Float,
        ))),
    }
}

/// Reads one whole field as a number; `None` unless the field is exactly one number.
pub fn number(field: &str) -> Option<f64> {
    match fortran_value(field.as_bytes()) {
        Ok((b"", n)) => Some(n.value()),
        _ => None,
    }
}

/// Reads a whole field as a non-negative integer (grid, mode, subcase numbers).
pub fn integer(field: &str) -> Option<u32> {
    field.parse::<u32>().ok()
}

/// A printed field: byte offset in the line and its text.
#[derive(Debug, Clone, Copy)]
pub struct Field<'a> {
    pub start: usize,
    pub text: &'a str,
}

impl Field<'_> {
    /// The middle of the field, to place it under a column heading.
    pub fn centre(&self) -> usize {
        self.start + self.text.len() / 2
    }
}

/// The whitespace-separated fields of a line with their positions.
pub fn fields(line: &str) -> impl Iterator<Item = Field<'_>> {
    let bytes = line.as_bytes();
    let mut i = 0;
    std::iter::from_fn(move || {
        while i < bytes.len() && bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        if i >= bytes.len() {
            return None;
        }
        let start = i;
        while i < bytes.len() && !bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        // Whitespace is ASCII, so both ends are character boundaries.
        line.get(start..i).map(|text| Field { start, text })
    })
}

/// Why the grammar refused a row: the byte offset in the line where it stopped and what it
/// expected there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Refusal {
    pub offset: usize,
    pub expected: &'static str,
}

/// The records a grammar refused while its reader read on: how many, and the first few named
/// by line and column, for one warning at the end.
#[derive(Debug, Default)]
pub struct Refusals {
    count: u64,
    first: Vec<String>,
}

impl Refusals {
    const NAMED: usize = 5;

    /// Notes a refusal at 1-based `line` and `column`.
    pub fn note(&mut self, line: u64, column: usize, expected: &str) {
        self.count += 1;
        if self.first.len() < Self::NAMED {
            self.first
                .push(format!("line {line}, column {column}: expected {expected}"));
        }
    }

    /// `{count} {what} were skipped: line …, column …: expected …; and N more`, if any.
    pub fn warning(&self, what: &str) -> Option<String> {
        if self.count == 0 {
            return None;
        }
        let more = self.count - self.first.len() as u64;
        Some(format!(
            "{} {what} were skipped: {}{}",
            self.count,
            self.first.join("; "),
            if more > 0 {
                format!("; and {more} more")
            } else {
                String::new()
            }
        ))
    }
}

/// The grammar of printed numbers from byte `from` of `line`: fields separated by blanks, and
/// touching numbers split after the exponent. Each number goes to `take` with the offset of its
/// middle (to place it under a column heading); reading stops at the first text that is not a
/// number, or when `take` refuses one.
pub fn numbers(
    line: &[u8],
    from: usize,
    mut take: impl FnMut(usize, Number) -> Result<(), &'static str>,
) -> Result<(), Refusal> {
    let mut offset = from;
    loop {
        offset = skip_blanks(line, offset);
        let rest = line.get(offset..).unwrap_or_default();
        if rest.is_empty() {
            return Ok(());
        }
        let refuse = |expected| Refusal { offset, expected };
        let (after, value) = fortran_value(rest).map_err(|_| refuse("a number"))?;
        let len = rest.len() - after.len();
        take(offset + len / 2, value).map_err(refuse)?;
        offset += len;
    }
}

/// The numbers of one printed row with the offsets of their middles, held without allocating.
#[derive(Debug, Clone, Copy, Default)]
pub struct Row {
    items: [(usize, Number); Row::CAPACITY],
    len: usize,
}

impl Row {
    /// The eigenvalue table's seven numbers, and one more to tell a longer row.
    pub const CAPACITY: usize = 8;

    /// Reads the numbers of `line` from byte `from` (see [`numbers`]).
    pub fn read(&mut self, line: &[u8], from: usize) -> Result<(), Refusal> {
        self.len = 0;
        numbers(line, from, |centre, value| {
            let slot = self
                .items
                .get_mut(self.len)
                .ok_or("no more than eight numbers")?;
            *slot = (centre, value);
            self.len += 1;
            Ok(())
        })
    }

    /// (offset of the middle, number) of each number.
    pub fn items(&self) -> &[(usize, Number)] {
        &self.items[..self.len]
    }

    pub fn len(&self) -> usize {
        self.len
    }

    /// The values when the row holds exactly `N` numbers.
    pub fn exactly<const N: usize>(&self) -> Option<[f64; N]> {
        (self.len == N).then(|| std::array::from_fn(|i| self.items[i].1.value()))
    }
}

/// Every field of `line` read as numbers; `None` if any field is not numeric.
pub fn all_numbers(line: &str) -> Option<Vec<f64>> {
    let mut out = Vec::new();
    numbers(line.as_bytes(), 0, |_, n| {
        out.push(n.value());
        Ok(())
    })
    .ok()?;
    Some(out)
}

/// The number printed after `key` (`EIGENVALUE =  8.23E+06`), if any.
pub fn value_after(line: &str, key: &str) -> Option<f64> {
    let at = line.find(key)? + key.len();
    let rest = line.get(at..)?.trim_start();
    let end = rest
        .find(|c: char| c.is_ascii_whitespace() || c == ',' || c == ')')
        .unwrap_or(rest.len());
    number(rest.get(..end)?)
}

/// The integer printed after `key` (`POINT-ID =       6`), if any.
pub fn integer_after(line: &str, key: &str) -> Option<u32> {
    let at = line.find(key)? + key.len();
    let rest = line.get(at..)?.trim_start();
    let end = rest
        .find(|c: char| !c.is_ascii_digit())
        .unwrap_or(rest.len());
    integer(rest.get(..end)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_one_pass_read_is_the_grammar() {
        for text in [
            "-1.234567E+01 ",
            "1.000000E+00-2.500000E-01",
            "1.0-3-2.0-4",
            "1.8144+6",
            "4.12087860D+04",
            "1.0E5",
            "1.0E+1234",
            "1.0.5",
            ".5,",
            "7)",
            "123456789012345678.0",
        ] {
            let input = text.as_bytes();
            let grammar = fortran_number(input)
                .ok()
                .and_then(|(rest, text)| Some((rest, to_f64(text)?)));
            let fast = fortran_value(input).ok().map(|(rest, n)| (rest, n.value()));
            assert_eq!(fast, grammar, "{text}");
        }
    }

    #[test]
    fn fortran_forms() {
        assert_eq!(number("1.8144+6"), Some(1.8144e6));
        assert_eq!(number("1.0D-3"), Some(1.0e-3));
        assert_eq!(number("-1.5-03"), Some(-1.5e-3));
        assert_eq!(number("4.12087860D+04"), Some(41208.786));
        assert_eq!(number("0.0"), Some(0.0));
        assert_eq!(number(".5"), Some(0.5));
        assert_eq!(number("22.9204"), Some(22.9204));
        assert_eq!(number("7"), Some(7.0));
        assert_eq!(number("1.0E+00x"), None);
        assert_eq!(number("G"), None);
        assert_eq!(number("-"), None);
        assert_eq!(number("**"), None);
    }

    #[test]
    fn table_decimals_are_the_standard_parse() {
        let mut state = 0x2545_F491_4F6C_DD1D_u64;
        for _ in 0..200_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let mantissa = state % 10_000_000;
            let exponent = ((state >> 32) % 61) as i32 - 30;
            let sign = if state & 1 == 0 { "-" } else { "" };
            let text = format!(
                "{sign}{}.{:06}E{exponent:+03}",
                mantissa / 1_000_000,
                mantissa % 1_000_000
            );
            assert_eq!(to_f64(text.as_bytes()), text.parse::<f64>().ok(), "{text}");
        }
        for text in [
            "0.0",
            "22.9204",
            "-.5",
            "1.",
            "123456789012345678",
            "1234567890123456789012345.0",
            "1.0E+",
            "1.0E+1234",
            "1.0EE5",
        ] {
            let fast = table_decimal(text.as_bytes());
            assert!(fast.is_none() || fast == text.parse::<f64>().ok(), "{text}");
        }
    }

    #[test]
    fn blanks_skipped_and_cut_word_by_word_as_byte_by_byte() {
        for text in [
            "",
            " ",
            "x",
            "        ",
            "         1.0",
            "\t  \t 1.0  ",
            "1.0                                  ",
            "   a b        \r",
            "                 x                 ",
        ] {
            let bytes = text.as_bytes();
            for from in 0..=bytes.len() {
                let slow = from
                    + bytes[from..]
                        .iter()
                        .take_while(|b| b.is_ascii_whitespace())
                        .count();
                assert_eq!(skip_blanks(bytes, from), slow, "{text:?} from {from}");
            }
            assert_eq!(trim_end_blanks(text), text.trim_end(), "{text:?}");
        }
    }

    #[test]
    fn touching_fields_split_after_the_exponent() {
        let mut row = Row::default();
        assert!(row.read(b"          1.000000E+00-2.500000E-01", 0).is_ok());
        let values: Vec<f64> = row.items().iter().map(|(_, n)| n.value()).collect();
        assert_eq!(values, vec![1.0, -0.25]);
        assert_eq!(row.items()[1].0, 28);
        assert_eq!(all_numbers("1.0-3-2.0-4"), Some(vec![1.0e-3, -2.0e-4]));
        assert_eq!(
            row.read(b"  1.0  2.0x", 0),
            Err(Refusal {
                offset: 10,
                expected: "a number"
            })
        );
    }

    #[test]
    fn values_after_keys() {
        assert_eq!(
            value_after("      EIGENVALUE =  8.232777E+06", "EIGENVALUE ="),
            Some(8.232777e6)
        );
        assert_eq!(
            value_after(
                "  EIGENVALUE =  0.323741E+02    (CYCLIC FREQUENCY =  9.055634E-01 HZ)",
                "CYCLIC FREQUENCY ="
            ),
            Some(0.9055634)
        );
        assert_eq!(
            integer_after("      POINT-ID =       6", "POINT-ID ="),
            Some(6)
        );
    }
}
