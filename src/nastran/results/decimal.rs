//! Table decimals: the `-d.ddddddE±dd` nearly every printed value is, read exactly in one pass,
//! and kept as printed. A value is its digits and power of ten, packed in 32 bits
//! ([`Decimal`]), so a table of them ([`Decimals`]) holds half the bytes of its doubles and
//! gives back the very doubles the reader read: the text analogue of keeping an OP2's `f32`.

use std::num::NonZeroU32;

/// The largest power of ten that is an exact double (10^22 = 2^22 × 5^22, and 5^22 < 2^53): the
/// reach of the one-rounding read.
const MAX_POWER: i32 = 22;

/// `± digits × 10^power`, as a number's text spells it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Digits {
    negative: bool,
    digits: u64,
    power: i32,
}

impl Digits {
    /// The double nearest the decimal, when one rounding gives it: `digits` < 2^53 and
    /// |power| ≤ 22 make both exact doubles, and one multiplication or division rounds once,
    /// which is the standard library's (correctly rounded) parse.
    #[inline]
    fn value(self) -> Option<f64> {
        const POWERS: [f64; MAX_POWER as usize + 1] = [
            1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
        ];
        if self.digits >= 1 << 53 {
            return None;
        }
        let magnitude = self.digits as f64;
        let power = *POWERS.get(self.power.unsigned_abs() as usize)?;
        // Tables are full of zeros: no division for them.
        let magnitude = if self.digits == 0 {
            0.0
        } else if self.power >= 0 {
            magnitude * power
        } else {
            magnitude / power
        };
        Some(if self.negative { -magnitude } else { magnitude })
    }
}

/// A value read from a file: the decimal it was printed as when that packs into a
/// [`Decimal`], turned into a double only when asked (most are stored, not looked at), or a
/// double (a computed value, a longer decimal, a Fortran form the standard library reads).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Number {
    Printed(Decimal),
    Double(f64),
}

impl Number {
    /// A blank column: 0, which packs.
    pub const ZERO: Number = Number::Printed(Decimal::ZERO);

    /// The value, exactly as the text reads.
    #[inline]
    pub fn value(self) -> f64 {
        match self {
            Number::Printed(d) => d.value(),
            Number::Double(x) => x,
        }
    }
}

impl Default for Number {
    fn default() -> Self {
        Number::ZERO
    }
}

/// A decimal of fewer than 2^24 digits (every 7-digit mantissa) and a power of ten within ±22,
/// packed: the sign in bit 31, power + 23 in bits 24 to 30 (1 to 45, so never zero), the
/// digits in bits 0 to 23. Its value is the double its text reads as.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Decimal(NonZeroU32);

impl Decimal {
    const DIGIT_BITS: u32 = 24;
    const DIGIT_MASK: u32 = (1 << Decimal::DIGIT_BITS) - 1;
    const POWER_BIAS: i32 = 23;
    const ZERO: Decimal = match NonZeroU32::new((Decimal::POWER_BIAS as u32) << Decimal::DIGIT_BITS)
    {
        Some(bits) => Decimal(bits),
        None => panic!("the biased power is never 0"),
    };

    fn new(d: Digits) -> Option<Decimal> {
        if d.digits > u64::from(Decimal::DIGIT_MASK) || d.power.abs() > MAX_POWER {
            return None;
        }
        let power = (d.power + Decimal::POWER_BIAS) as u32;
        let bits = (u32::from(d.negative) << 31) | (power << Decimal::DIGIT_BITS) | d.digits as u32;
        NonZeroU32::new(bits).map(Decimal)
    }

    fn digits(self) -> Digits {
        let bits = self.0.get();
        Digits {
            negative: bits >> 31 == 1,
            digits: u64::from(bits & Decimal::DIGIT_MASK),
            power: ((bits >> Decimal::DIGIT_BITS) & 0x7F) as i32 - Decimal::POWER_BIAS,
        }
    }

    /// The double the decimal's text reads as.
    #[inline]
    pub fn value(self) -> f64 {
        // In range by construction, so the exact path always applies.
        self.digits().value().unwrap_or(0.0)
    }
}

/// A column of values kept as [`Decimal`]s, with the values that are not one (a computed
/// value, a decimal of more digits or a power of ten beyond ±22) beside them as doubles: such
/// a value's slot holds its index there, marked by the power field's unused 127.
#[derive(Debug, Clone, Default)]
pub struct Decimals {
    slots: Vec<u32>,
    wide: Vec<f64>,
}

impl Decimals {
    const WIDE: u32 = 0x7F << Decimal::DIGIT_BITS;

    /// Where in `wide` the value of a slot marked wide is.
    fn wide_index(slot: u32) -> Option<usize> {
        (slot & Decimals::WIDE == Decimals::WIDE).then_some((slot & Decimal::DIGIT_MASK) as usize)
    }

    pub fn len(&self) -> usize {
        self.slots.len()
    }

    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }

    #[inline]
    pub fn get(&self, i: usize) -> Option<f64> {
        let slot = *self.slots.get(i)?;
        match Decimals::wide_index(slot) {
            Some(index) => self.wide.get(index).copied(),
            None => NonZeroU32::new(slot).map(|bits| Decimal(bits).value()),
        }
    }

    /// Appends `n`; `false` (nothing appended) when the column takes no more wide values.
    #[inline(always)]
    #[must_use]
    pub fn push(&mut self, n: Number) -> bool {
        match n {
            Number::Printed(d) => self.slots.push(d.0.get()),
            Number::Double(x) => match self.wide_slot(x) {
                Some(slot) => self.slots.push(slot),
                None => return false,
            },
        }
        true
    }

    /// Appends `numbers` when every one is a printed decimal (the common row); `false`, with
    /// nothing appended, otherwise.
    #[inline]
    #[must_use]
    pub fn extend_printed(&mut self, numbers: &[Number]) -> bool {
        let all_printed = numbers.iter().all(|n| matches!(n, Number::Printed(_)));
        if all_printed {
            self.slots.extend(numbers.iter().filter_map(|n| match n {
                Number::Printed(d) => Some(d.0.get()),
                Number::Double(_) => None,
            }));
        }
        all_printed
    }

    /// Sets value `i` (within `len`) to `x`; `false` when the column can hold no more wide values.
    #[must_use]
    pub fn set(&mut self, i: usize, x: f64) -> bool {
        match self.wide_slot(x) {
            Some(slot) => {
                if let Some(s) = self.slots.get_mut(i) {
                    *s = slot;
                }
                true
            }
            None => false,
        }
    }

    /// Appends `other`'s values; `false` (nothing appended) when the wide values would not fit.
    #[must_use]
    pub fn extend_from(&mut self, other: &Decimals) -> bool {
        let base = self.wide.len();
        if base + other.wide.len() > Decimal::DIGIT_MASK as usize {
            return false;
        }
        self.slots.extend(
            other
                .slots
                .iter()
                .map(|&slot| match Decimals::wide_index(slot) {
                    Some(index) => Decimals::WIDE | (index + base) as u32,
                    None => slot,
                }),
        );
        self.wide.extend_from_slice(&other.wide);
        true
    }

    /// Whether the two hold the same values bit for bit, stored alike (a cheap test).
    pub fn stored_alike(&self, other: &Decimals) -> bool {
        self.slots == other.slots && same_bits(&self.wide, &other.wide)
    }

    /// A slot for a wide value; `None` once more than half the values would be wide (a slot
    /// and a double, 12 bytes, where a column of doubles takes 8) or the index would not fit.
    fn wide_slot(&mut self, x: f64) -> Option<u32> {
        let mostly_wide = self.wide.len() >= 64 && 2 * self.wide.len() >= self.slots.len();
        let index = u32::try_from(self.wide.len())
            .ok()
            .filter(|&i| i <= Decimal::DIGIT_MASK && !mostly_wide)?;
        self.wide.push(x);
        Some(Decimals::WIDE | index)
    }
}

/// Whether two columns hold the same values bit for bit (`-0.0` is not `0.0`: they print apart).
pub fn same_bits<T: Copy + Into<f64>>(a: &[T], b: &[T]) -> bool {
    let bits = |x: T| x.into().to_bits();
    a.len() == b.len() && a.iter().zip(b).all(|(&x, &y)| bits(x) == bits(y))
}

/// `[-]d.ddddddE±dd` as printed in tables, read exactly (see [`table_decimal_prefix`]);
/// `None` unless `bytes` is exactly one such number.
pub fn table_decimal(bytes: &[u8]) -> Option<f64> {
    table_decimal_prefix(bytes)
        .filter(|&(_, len)| len == bytes.len())
        .map(|(n, _)| n.value())
}

/// A table decimal at the start of `bytes`, read in one pass: the number (a packed decimal, or
/// the double it reads as exactly, see [`Digits::value`]) and its length. `None` where
/// [`fortran_number`](super::number::fortran_number) would read further (a Fortran exponent
/// follows) or the value is not exact this way, so the grammar and the standard library read it.
#[inline]
pub fn table_decimal_prefix(bytes: &[u8]) -> Option<(Number, usize)> {
    let (digits, len) = digits_prefix(bytes)?;
    let n = match Decimal::new(digits) {
        Some(d) => Number::Printed(d),
        None => Number::Double(digits.value()?),
    };
    Some((n, len))
}

#[inline]
fn digits_prefix(bytes: &[u8]) -> Option<(Digits, usize)> {
    let (negative, mut i) = match bytes.first()? {
        b'-' => (true, 1),
        b'+' => (false, 1),
        _ => (false, 0),
    };
    if let Some((digits, power, len)) = bytes.get(i..).and_then(printed_e_format) {
        let digits = Digits {
            negative,
            digits,
            power,
        };
        return Some((digits, i + len));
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
            // `E-3`, `E+03`, or `E3` as Rust and C print it.
            let (sign, letters) = match bytes.get(i + 1)? {
                b'-' => (-1, 2),
                b'+' => (1, 2),
                d if d.is_ascii_digit() => (1, 1),
                _ => return None,
            };
            i += letters;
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
    let digits = Digits {
        negative,
        digits,
        power: exponent - fraction_digits,
    };
    Some((digits, i))
}

/// The unsigned `d.ddddddE±dd` every Nastran table prints (1P,E15.6): its digits, power of ten
/// and length, read from fixed positions without a loop. `None` for any other form, which the
/// general reader takes.
#[inline]
fn printed_e_format(bytes: &[u8]) -> Option<(u64, i32, usize)> {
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
    Some((digits, exponent - 6, 12))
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Random `±d.ddddddE±ee` over `exponents` (centred on 0).
    fn printed_decimals(count: usize, exponents: u64) -> impl Iterator<Item = String> {
        let mut state = 0x2545_F491_4F6C_DD1D_u64;
        (0..count).map(move |_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let mantissa = state % 10_000_000;
            let exponent = ((state >> 32) % exponents) as i32 - (exponents / 2) as i32;
            let sign = if state & 1 == 0 { "-" } else { "" };
            format!(
                "{sign}{}.{:06}E{exponent:+03}",
                mantissa / 1_000_000,
                mantissa % 1_000_000
            )
        })
    }

    #[test]
    fn a_packed_decimal_gives_back_the_double_read_bit_for_bit() {
        let mut column = Decimals::default();
        let mut read = Vec::new();
        for text in
            printed_decimals(100_000, 61).chain(["-0.0", "0.0", "22.9204", "7"].map(String::from))
        {
            let Some((n, _)) = table_decimal_prefix(text.as_bytes()) else {
                continue;
            };
            // Every 7-digit mantissa within ±16 of E packs; beyond, the double is kept.
            let power = text
                .split_once('E')
                .and_then(|(_, e)| e.parse::<i32>().ok());
            if power.is_some_and(|e| e.abs() <= 16) {
                assert!(matches!(n, Number::Printed(_)), "{text}");
            }
            let standard = text.parse::<f64>().unwrap_or(f64::NAN);
            assert_eq!(n.value().to_bits(), standard.to_bits(), "{text}");
            assert!(column.push(n));
            read.push(n.value());
        }
        assert!(column.push(Number::Double(std::f64::consts::PI)));
        read.push(std::f64::consts::PI);
        let mut twice = column.clone();
        assert!(twice.extend_from(&column));
        assert!(twice.set(1, 0.25));
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        let back: Vec<f64> = (0..column.len()).filter_map(|i| column.get(i)).collect();
        assert_eq!(bits(&back), bits(&read));
        let mut expected = [read.clone(), read].concat();
        expected[1] = 0.25;
        let back: Vec<f64> = (0..twice.len()).filter_map(|i| twice.get(i)).collect();
        assert_eq!(bits(&back), bits(&expected));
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
}
