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

/// `[-]d.ddddddE±dd` as printed in tables, read exactly: when the digits form an integer
/// below 2^53 and the power of ten is at most 22, both are exact doubles and one
/// multiplication or division rounds once, which gives the same double as the standard
/// library's parser. Anything else returns `None` for that parser to read.
fn table_decimal(bytes: &[u8]) -> Option<f64> {
    table_decimal_prefix(bytes)
        .filter(|&(_, len)| len == bytes.len())
        .map(|(value, _)| value)
}

/// A table decimal at the start of `bytes`, read in one pass: its value and length. `None`
/// where [`fortran_number`] would read further (a Fortran exponent follows) or the value is
/// not exact this way, so the grammar and the standard library read it.
fn table_decimal_prefix(bytes: &[u8]) -> Option<(f64, usize)> {
    let (negative, mut i) = match bytes.first()? {
        b'-' => (true, 1),
        b'+' => (false, 1),
        _ => (false, 0),
    };
    if let Some((magnitude, len)) = bytes.get(i..).and_then(printed_e_format) {
        return Some((if negative { -magnitude } else { magnitude }, i + len));
    }
    // Digits before and after the point; more than 15 are not read this way (the wrapping
    // arithmetic only keeps a long run of digits from overflowing before that is seen).
    let mut digits: u64 = 0;
    let mut digit_run = |i: &mut usize| {
        let start = *i;
        while let Some(d) = bytes.get(*i).filter(|d| d.is_ascii_digit()) {
            digits = digits.wrapping_mul(10).wrapping_add(u64::from(d - b'0'));
            *i += 1;
        }
        *i - start
    };
    let whole_digits = digit_run(&mut i);
    let mut fraction_digits = 0;
    if bytes.get(i) == Some(&b'.') {
        i += 1;
        fraction_digits = digit_run(&mut i);
    }
    let count = whole_digits + fraction_digits;
    if count == 0 || count > 15 {
        return None;
    }
    let fraction_digits = fraction_digits as i32;
    let mut exponent: i32 = 0;
    match bytes.get(i) {
        Some(b'E' | b'e') => {
            let sign = match bytes.get(i + 1)? {
                b'-' => -1,
                b'+' => 1,
                _ => return None,
            };
            i += 2;
            let start = i;
            while let Some(d) = bytes.get(i).filter(|d| d.is_ascii_digit()) {
                exponent = exponent * 10 + i32::from(d - b'0');
                i += 1;
            }
            if i == start || i - start > 3 {
                return None;
            }
            exponent *= sign;
        }
        // A D exponent or a bare exponent sign: the Fortran forms.
        Some(b'D' | b'd' | b'+' | b'-') => return None,
        _ => {}
    }
    let value = exact_decimal(digits, exponent - fraction_digits)?;
    Some((if negative { -value } else { value }, i))
}

/// `digits × 10^power`, rounded once: exact when `digits` < 2^53 and |power| ≤ 22.
#[inline]
fn exact_decimal(digits: u64, power: i32) -> Option<f64> {
    const POWERS: [f64; 23] = [
        1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
        1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
    ];
    let magnitude = digits as f64;
    // Tables are full of zeros: no division for them.
    if digits == 0 {
        return Some(0.0);
    }
    Some(if power >= 0 {
        magnitude * *POWERS.get(power as usize)?
    } else {
        magnitude / *POWERS.get(power.unsigned_abs() as usize)?
    })
}

/// The unsigned `d.ddddddE±dd` every Nastran table prints (1P,E15.6): its magnitude and length,
/// read from fixed positions without a loop. `None` for any other form, which the general
/// reader takes.
fn printed_e_format(bytes: &[u8]) -> Option<(f64, usize)> {
    let (head, after) = bytes.split_first_chunk::<12>()?;
    let &[whole, b'.', _, _, _, _, _, _, b'E', sign, e1, e2] = head else {
        return None;
    };
    if after.first().is_some_and(u8::is_ascii_digit) {
        return None;
    }
    // `d.dddddd` as the eight digits `0ddddddd`: the point's byte takes the whole digit and
    // the first byte a leading zero.
    let word = u64::from_le_bytes([
        b'0', whole, head[2], head[3], head[4], head[5], head[6], head[7],
    ]);
    let digits = eight_digits(word)?;
    let digit = |d: u8| d.is_ascii_digit().then(|| i32::from(d - b'0'));
    let exponent = digit(e1)? * 10 + digit(e2)?;
    let exponent = match sign {
        b'+' => exponent,
        b'-' => -exponent,
        _ => return None,
    };
    Some((exact_decimal(digits, exponent - 6)?, 12))
}

/// The value of eight ASCII digits in a little-endian word (the first byte the most significant
/// digit), or `None` when a byte is not a digit: the bytes are combined in pairs, then fours,
/// then the two halves, a few multiplications instead of eight steps.
fn eight_digits(word: u64) -> Option<u64> {
    const HIGH: u64 = 0xF0F0_F0F0_F0F0_F0F0;
    const ZEROS: u64 = 0x3030_3030_3030_3030;
    const SIXES: u64 = 0x0606_0606_0606_0606;
    // Each byte is 0x30 + n with n ≤ 9 (n + 6 carries into the high nibble for n > 9).
    let value = word ^ ZEROS;
    if word & HIGH != ZEROS || (value + SIXES) & HIGH != 0 {
        return None;
    }
    let pairs = (value * 10 + (value >> 8)) & 0x00FF_00FF_00FF_00FF;
    let fours = (pairs * 100 + (pairs >> 16)) & 0x0000_FFFF_0000_FFFF;
    Some((fours * 10_000 + (fours >> 32)) & 0xFFFF_FFFF)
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

/// One number and its value at the start of `input` (the grammar of a printed value).
pub fn fortran_value(input: &[u8]) -> IResult<&[u8], f64> {
    // Most printed values are table decimals, read in one pass; the grammar reads the rest.
    if let Some((value, len)) = table_decimal_prefix(input) {
        return Ok((&input[len..], value));
    }
    let (rest, text) = fortran_number(input)?;
    match to_f64(text) {
        Some(v) => Ok((rest, v)),
        None => Err(nom::Err::Error(nom::error::Error::new(
            input,
            nom::error::ErrorKind::Float,
        ))),
    }
}

/// Reads one whole field as a number; `None` unless the field is exactly one number.
pub fn number(field: &str) -> Option<f64> {
    match fortran_value(field.as_bytes()) {
        Ok((b"", v)) => Some(v),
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
    mut take: impl FnMut(usize, f64) -> Result<(), &'static str>,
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
    items: [(usize, f64); Row::CAPACITY],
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

    /// (offset of the middle, value) of each number.
    pub fn items(&self) -> &[(usize, f64)] {
        &self.items[..self.len]
    }

    pub fn len(&self) -> usize {
        self.len
    }

    /// The values when the row holds exactly `N` numbers.
    pub fn exactly<const N: usize>(&self) -> Option<[f64; N]> {
        (self.len == N).then(|| std::array::from_fn(|i| self.items[i].1))
    }
}

/// Every field of `line` read as numbers; `None` if any field is not numeric.
pub fn all_numbers(line: &str) -> Option<Vec<f64>> {
    let mut out = Vec::new();
    numbers(line.as_bytes(), 0, |_, value| {
        out.push(value);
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
            assert_eq!(fortran_value(input).ok(), grammar, "{text}");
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
    fn eight_digits_at_once_as_one_by_one() {
        for text in [
            "00000000",
            "12345678",
            "99999999",
            "01000000",
            "00000009",
            "1234567/",
            "1234567:",
            "a2345678",
            " 2345678",
            "9999999\u{7f}",
        ] {
            let bytes: [u8; 8] = text.as_bytes().try_into().unwrap_or([0; 8]);
            let slow = text
                .parse::<u64>()
                .ok()
                .filter(|_| text.bytes().all(|b| b.is_ascii_digit()));
            assert_eq!(eight_digits(u64::from_le_bytes(bytes)), slow, "{text:?}");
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
        let values: Vec<f64> = row.items().iter().map(|(_, v)| *v).collect();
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
