//! Fixed-format bulk data cards: 8-character small field or 16-character large field, with
//! explicit continuation markers that name their parent (field 10 of a line and field 1 of its
//! continuation carry the same mark, which NASTRAN-95 insists on).
//!
//! Real numbers are written with the fewest significant digits that read back to the same double
//! (Rust's shortest round-trip digits). When those digits do not fit the field, the value is
//! rounded to the most digits that do: in 16 columns that keeps at least 10 significant digits
//! (relative error < 5e-10, reached only by negative values beyond 1e±100; a value of engineering
//! size (1e-3 to 1e6) keeps 12 or more); in 8 columns a value that would move by more than 1e-7 is refused.

use crate::error::{Error, Result};
use crate::nastran::card::parse_real;
pub use crate::nastran::card::{Card, Field};

/// The largest relative change `--small-field` accepts when it rounds a number.
pub const SMALL_FIELD_TOLERANCE: f64 = 1e-7;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldWidth {
    /// 8 columns, 8 data fields per line.
    Small,
    /// 16 columns, 4 data fields per physical line (`NAME*`).
    Large,
}

impl FieldWidth {
    fn columns(self) -> usize {
        match self {
            FieldWidth::Small => 8,
            FieldWidth::Large => 16,
        }
    }
}

/// Writes cards one after another, numbering continuation markers so each is unique in the deck.
#[derive(Debug)]
pub struct CardWriter {
    width: FieldWidth,
    next_mark: usize,
    text: String,
}

impl CardWriter {
    pub fn new(width: FieldWidth) -> Self {
        CardWriter {
            width,
            next_mark: 1,
            text: String::new(),
        }
    }

    /// `$` comment lines, wrapped at spaces (or cut) so no line passes column 80, which is all a
    /// fixed-format reader looks at.
    pub fn comment(&mut self, text: &str) {
        let mut line = String::from("$");
        for word in text.split(' ') {
            if line.len() > 1 && line.len() + 1 + word.len() > 80 {
                self.text.push_str(&line);
                self.text.push('\n');
                line = String::from("$  ");
            }
            let mut rest = word;
            while line.len() + 1 + rest.len() > 80 {
                let room = 80 - line.len() - 1;
                let cut = (1..=room)
                    .rev()
                    .find(|&i| rest.is_char_boundary(i))
                    .unwrap_or(rest.len());
                line.push(' ');
                line.push_str(&rest[..cut]);
                self.text.push_str(&line);
                self.text.push('\n');
                line = String::from("$  ");
                rest = &rest[cut..];
            }
            line.push(' ');
            line.push_str(rest);
        }
        self.text.push_str(line.trim_end());
        self.text.push('\n');
    }

    pub fn card(&mut self, card: &Card) -> Result<()> {
        let cols = self.width.columns();
        let mut fields = Vec::with_capacity(card.fields.len());
        for f in &card.fields {
            fields.push(format_field(f, cols, &card.name)?);
        }
        // Trailing blanks carry no information; dropping them avoids empty continuation lines.
        while fields.last().is_some_and(|f| f.is_empty()) {
            fields.pop();
        }
        // A logical line holds 8 data fields; in large field it is two physical lines of 4, and
        // every physical line after the first is a continuation with its own marker.
        let (slots, first, lead) = match self.width {
            FieldWidth::Small => (8, card.name.to_string(), '+'),
            FieldWidth::Large => (4, format!("{}*", card.name), '*'),
        };
        let mut lines: Vec<&[String]> = if fields.is_empty() {
            vec![&[]]
        } else {
            fields.chunks(slots).collect()
        };
        // A large-field logical line is always two physical lines; NASTRAN-95 refuses a lone half.
        if self.width == FieldWidth::Large && lines.len() % 2 == 1 {
            lines.push(&[]);
        }
        let mut incoming = first;
        for (i, line) in lines.iter().enumerate() {
            let outgoing = (i + 1 < lines.len()).then(|| self.mark(lead));
            self.physical_line(&incoming, line, slots, outgoing.as_deref());
            if let Some(m) = outgoing {
                incoming = m;
            }
        }
        Ok(())
    }

    fn mark(&mut self, lead: char) -> String {
        let m = format!("{lead}{}", self.next_mark);
        self.next_mark += 1;
        m
    }

    fn physical_line(&mut self, first: &str, fields: &[String], slots: usize, mark: Option<&str>) {
        let cols = self.width.columns();
        let mut line = format!("{first:<8}");
        for f in fields {
            line.push_str(&format!("{f:>cols$}"));
        }
        if let Some(m) = mark {
            for _ in fields.len()..slots {
                line.push_str(&" ".repeat(cols));
            }
            line.push_str(m);
        }
        self.text.push_str(line.trim_end());
        self.text.push('\n');
    }

    /// Raw text (executive and case control from templates).
    pub fn raw(&mut self, text: &str) {
        self.text.push_str(text);
    }

    pub fn finish(self) -> String {
        self.text
    }
}

fn format_field(field: &Field, cols: usize, card: &str) -> Result<String> {
    match field {
        Field::Blank => Ok(String::new()),
        Field::Int(v) => {
            let s = v.to_string();
            if s.len() > cols {
                return Err(Error::Unsupported(format!(
                    "{card}: the integer {v} does not fit a {cols}-column field"
                )));
            }
            Ok(s)
        }
        Field::Text(s) => {
            if s.len() > 8 {
                return Err(Error::Unsupported(format!(
                    "{card}: \"{s}\" is longer than 8 characters"
                )));
            }
            Ok(s.clone())
        }
        Field::Real(v) => {
            let s = format_real(*v, cols).ok_or_else(|| {
                Error::Unsupported(format!("{card}: {v} cannot be written in {cols} columns"))
            })?;
            let back = parse_real(&s).unwrap_or(f64::NAN);
            let error = if *v == 0.0 {
                back.abs()
            } else {
                ((back - v) / v).abs()
            };
            if cols == 8 && error > SMALL_FIELD_TOLERANCE {
                return Err(Error::Unsupported(format!(
                    "{card}: {v} becomes {s} in an 8-column field (relative change {error:.1e} > {SMALL_FIELD_TOLERANCE:e}); \
                     write large field (drop --small-field)"
                )));
            }
            Ok(s)
        }
    }
}

/// The shortest text of at most `cols` characters for `v`: exact (shortest round-trip digits)
/// when they fit, otherwise rounded to the most significant digits that fit. None for a
/// non-finite value or one whose exponent alone overflows the field.
pub fn format_real(v: f64, cols: usize) -> Option<String> {
    if !v.is_finite() {
        return None;
    }
    if v == 0.0 {
        return Some("0.0".to_string());
    }
    // Shortest round-trip digits first, then fewer and fewer.
    let shortest = format!("{v:e}");
    let exact_digits = shortest
        .split('e')
        .next()
        .map_or(17, |m| m.chars().filter(|c| c.is_ascii_digit()).count());
    for digits in (1..=exact_digits).rev() {
        let sci = format!("{:.*e}", digits - 1, v);
        let (mantissa, exponent) = sci.split_once('e')?;
        let exponent: i32 = exponent.parse().ok()?;
        let negative = mantissa.starts_with('-');
        let digit_string: String = mantissa.chars().filter(|c| c.is_ascii_digit()).collect();
        let digit_string = digit_string.trim_end_matches('0');
        let digit_string = if digit_string.is_empty() {
            "0"
        } else {
            digit_string
        };
        let best = [
            fixed(negative, digit_string, exponent),
            exponential(negative, digit_string, exponent),
        ]
        .into_iter()
        .flatten()
        .min_by_key(|s| s.len())?;
        if best.len() <= cols {
            // Rounding up the largest doubles would read back as infinity.
            return parse_real(&best).filter(|b| b.is_finite()).map(|_| best);
        }
    }
    None
}

/// Digits d1 d2 … with value 0.d1d2… × 10^(exponent+1), as plain decimal with a decimal point
/// (`12.5`, `.00125`, `1250.`).
fn fixed(negative: bool, digits: &str, exponent: i32) -> Option<String> {
    if !(-20..=20).contains(&exponent) {
        return None;
    }
    let sign = if negative { "-" } else { "" };
    let n = digits.len() as i32;
    let body = if exponent < 0 {
        format!(".{}{digits}", "0".repeat((-exponent - 1) as usize))
    } else if exponent + 1 >= n {
        format!("{digits}{}.", "0".repeat((exponent + 1 - n) as usize))
    } else {
        let (a, b) = digits.split_at((exponent + 1) as usize);
        format!("{a}.{b}")
    };
    Some(format!("{sign}{body}"))
}

/// Nastran's exponent form without the E (`1.25-3`, `-4.+12`), which every dialect reads.
fn exponential(negative: bool, digits: &str, exponent: i32) -> Option<String> {
    let sign = if negative { "-" } else { "" };
    let (lead, rest) = digits.split_at(1);
    let exp_sign = if exponent < 0 { '-' } else { '+' };
    Some(format!("{sign}{lead}.{rest}{exp_sign}{}", exponent.abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn values() -> Vec<f64> {
        let mut v = vec![
            1.0,
            -1.0,
            0.5,
            4027.92,
            138906.2888,
            1.8144e6,
            9806.65,
            961703.842225,
            0.887412,
            1e-30,
            -1e-30,
            1.234e-300,
            5e-324,
            f64::MIN_POSITIVE,
            1.79e308,
            -1.79e308,
            1e300,
            123456789012.0,
            0.1 + 0.2,
            std::f64::consts::PI,
            -std::f64::consts::E * 1e-7,
            1.0 / 3.0,
            2.0 / 3.0 * 1e15,
        ];
        // A deterministic spread of awkward doubles: every exponent, all 17 digits in use.
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..20_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let mantissa = 1.0 + (x >> 11) as f64 / (1u64 << 53) as f64;
            let exponent = ((x % 600) as i32) - 300;
            let sign = if x & 1 == 0 { 1.0 } else { -1.0 };
            v.push(sign * mantissa * 10f64.powi(exponent));
        }
        v
    }

    #[test]
    fn large_field_reads_back_exactly_or_within_5e_10() {
        let mut exact = 0;
        for v in values() {
            let s = format_real(v, 16).unwrap();
            assert!(s.len() <= 16, "{v} -> {s}");
            let back = parse_real(&s).unwrap();
            let shortest = format!("{v:e}");
            let digits = shortest
                .split('e')
                .next()
                .unwrap()
                .chars()
                .filter(|c| c.is_ascii_digit())
                .count();
            if back == v {
                exact += 1;
            } else {
                // Only a value whose shortest form needs more than 10 digits may be rounded.
                assert!(digits > 10, "{v} -> {s} -> {back}");
                let error = ((back - v) / v).abs();
                assert!(error < 5e-10, "{v} -> {s} -> {back}");
                if (1e-3..1e6).contains(&v.abs()) {
                    assert!(error < 5e-12, "{v} -> {s} -> {back}");
                }
            }
        }
        assert!(exact > 20);
        assert_eq!(format_real(f64::MAX, 16), None);
        assert_eq!(format_real(f64::NAN, 16), None);
    }

    #[test]
    fn short_values_round_trip_in_both_widths() {
        for v in [
            1.0, -1.0, 0.5, 4027.92, 1219.2, -76.2, 0.05, 1e-30, -2.5e12, 0.0, 9806.65,
        ] {
            for cols in [8, 16] {
                let s = format_real(v, cols).unwrap();
                assert_eq!(parse_real(&s), Some(v), "{v} in {cols}: {s}");
            }
        }
        assert_eq!(format_real(1219.2, 16).unwrap(), "1219.2");
        assert_eq!(format_real(1.8144e6, 8).unwrap(), "1814400.");
        assert_eq!(format_real(1e-30, 8).unwrap(), "1.-30");
        assert_eq!(format_real(-0.00125, 16).unwrap(), "-.00125");
    }

    #[test]
    fn small_field_refuses_what_it_cannot_hold() {
        let card = Card::new(
            "GRID",
            vec![Field::Int(1), Field::Blank, Field::Real(1.23456789e-6)],
        );
        let mut w = CardWriter::new(FieldWidth::Small);
        let e = w.card(&card).unwrap_err().to_string();
        assert!(e.contains("8-column") && e.contains("large field"), "{e}");
        // 138906.2888 → 138906.3 moves it by 8e-8: accepted.
        let card = Card::new("CONM2", vec![Field::Real(138906.2888)]);
        assert!(CardWriter::new(FieldWidth::Small).card(&card).is_ok());
    }

    #[test]
    fn comments_stay_within_80_columns() {
        let mut w = CardWriter::new(FieldWidth::Large);
        w.comment(&format!(
            "model: /a/very/long/path/{}/model.toml and more words",
            "x".repeat(150)
        ));
        w.comment("short");
        let text = w.finish();
        assert!(
            text.lines().all(|l| l.starts_with('$') && l.len() <= 80),
            "{text}"
        );
        assert!(text.ends_with("$ short\n"));
        assert!(text.replace("\n$   ", "").contains(&"x".repeat(150)));
    }

    #[test]
    fn continuations_name_their_parent() {
        let fields: Vec<Field> = (1..=10).map(Field::Int).collect();
        let mut w = CardWriter::new(FieldWidth::Small);
        w.card(&Card::new("TEST", fields.clone())).unwrap();
        let text = w.finish();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 2);
        assert_eq!(&lines[0][72..], "+1");
        assert!(lines[1].starts_with("+1      "));
        assert_eq!(lines[0].len(), 74);

        let mut w = CardWriter::new(FieldWidth::Large);
        w.card(&Card::new("TEST", fields)).unwrap();
        let text = w.finish();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 4);
        assert!(lines[0].starts_with("TEST*   "));
        assert_eq!(&lines[0][72..], "*1");
        assert!(lines[1].starts_with("*1      "));
        assert_eq!(&lines[1][72..], "*2");
        assert!(lines[2].starts_with("*2      "));
        assert_eq!(&lines[2][8..24], format!("{:>16}", 9));
        assert_eq!(&lines[2][72..], "*3");
        assert_eq!(lines[3], "*3");
    }
}
