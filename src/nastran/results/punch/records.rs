//! The punch grammar: nom parsers over the bytes of one record's data columns (1–72), one per
//! record kind. `$` headers are dispatched by their key through one table; a header whose key is
//! known but whose value is not readable, and a point or `-CONT-` record that stops short, come
//! back as a [`Refusal`] naming the byte where reading stopped and what was expected there.

use super::super::complex::Form;
use super::super::decimal::Number;
use super::super::number::{Refusal, fortran_value, numbers};
use nom::branch::alt;
use nom::bytes::complete::{tag, take_till1};
use nom::character::complete::{char, space0, space1, u32 as integer};
use nom::combinator::cut;
use nom::{IResult, Parser};

/// What a `$` header says.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Header<'a> {
    /// `$TITLE`, `$SUBTITLE`, `$LABEL`: not read.
    Title,
    /// `$REAL OUTPUT` (None), `$REAL-IMAGINARY OUTPUT`, `$MAGNITUDE-PHASE OUTPUT`.
    Form(Option<Form>),
    Subcase(Result<u32, Refusal>),
    /// `$EIGENVALUE = λ MODE = n` or `$EIGENVALUE = ( re, im) MODE = n`: ([re, im], mode).
    Eigenvalue(Result<([f64; 2], u32), Refusal>),
    Frequency(Result<f64, Refusal>),
    /// `$POINT ID = n`: the point of the SORT2 records that follow.
    Point(Result<u32, Refusal>),
    /// Any other header names a table (`$EIGENVECTOR`, `$SPCF`, …), blanks at its end cut.
    Table(&'a [u8]),
}

type Values<'a, T> = IResult<&'a [u8], T>;

/// Reads a whole `$` record whose key, this many bytes after the `$`, is known.
type ReadHeader = fn(&[u8], usize) -> Header<'_>;

/// The headers read by their key, in the order tried: the first whose key starts the text
/// after the `$` reads the record. Any other header names a table.
const HEADERS: [(&str, ReadHeader); 10] = [
    ("TITLE", |_, _| Header::Title),
    ("SUBTITLE", |_, _| Header::Title),
    ("LABEL", |_, _| Header::Title),
    ("REAL OUTPUT", |_, _| Header::Form(None)),
    ("REAL-IMAGINARY OUTPUT", |_, _| {
        Header::Form(Some(Form::RealImaginary))
    }),
    ("MAGNITUDE-PHASE OUTPUT", |_, _| {
        Header::Form(Some(Form::MagnitudePhase))
    }),
    ("SUBCASE ID", |data, key| {
        Header::Subcase(keyed(
            data,
            key,
            after_equals(integer),
            "`= n`, the subcase number",
        ))
    }),
    ("EIGENVALUE", |data, key| {
        Header::Eigenvalue(keyed(
            data,
            key,
            eigenvalue,
            "`= λ` or `= ( re, im)`, then `MODE = n`",
        ))
    }),
    ("FREQUENCY", |data, key| {
        Header::Frequency(keyed(
            data,
            key,
            after_equals(value),
            "`= f`, the frequency",
        ))
    }),
    ("POINT ID", |data, key| {
        Header::Point(keyed(
            data,
            key,
            after_equals(integer),
            "`= n`, the point's id",
        ))
    }),
];

/// Reads a `$` record; `data` starts with the `$`.
pub fn header(data: &[u8]) -> Header<'_> {
    let text = data.get(1..).unwrap_or_default();
    match HEADERS
        .iter()
        .find(|(key, _)| text.starts_with(key.as_bytes()))
    {
        Some((key, read)) => read(data, key.len()),
        None => Header::Table(text.trim_ascii_end()),
    }
}

/// What `read` makes of the text after the `key`-byte key, or where it stopped and what was
/// `expected`.
fn keyed<'a, T>(
    data: &'a [u8],
    key: usize,
    mut read: impl Parser<&'a [u8], Output = T, Error = nom::error::Error<&'a [u8]>>,
    expected: &'static str,
) -> Result<T, Refusal> {
    let after = data.get(1 + key..).unwrap_or_default();
    read.parse(after)
        .map(|(_, value)| value)
        .map_err(|e| refusal(data, stopped_at(e, after), expected))
}

/// The refusal of `data` where `left` is what was not read.
fn refusal(data: &[u8], left: &[u8], expected: &'static str) -> Refusal {
    Refusal {
        offset: data.len() - left.len(),
        expected,
    }
}

/// Where a parser stopped.
fn stopped_at<'a>(e: nom::Err<nom::error::Error<&'a [u8]>>, input: &'a [u8]) -> &'a [u8] {
    match e {
        nom::Err::Error(e) | nom::Err::Failure(e) => e.input,
        nom::Err::Incomplete(_) => input,
    }
}

/// ` = ` then what `then` reads.
fn after_equals<'a, T>(
    then: impl Parser<&'a [u8], Output = T, Error = nom::error::Error<&'a [u8]>>,
) -> impl Parser<&'a [u8], Output = T, Error = nom::error::Error<&'a [u8]>> {
    (space0, char('='), space0, then).map(|(_, _, _, value)| value)
}

/// A number that fills its field: a blank, `,`, `)` or the end follows it.
fn value(input: &[u8]) -> Values<'_, f64> {
    let (left, n) = fortran_value(input)?;
    match left.first() {
        Some(c) if !(c.is_ascii_whitespace() || matches!(c, b',' | b')')) => Err(nom::Err::Error(
            nom::error::Error::new(left, nom::error::ErrorKind::Verify),
        )),
        _ => Ok((left, n.value())),
    }
}

/// `= λ MODE = n` or `= ( re, im) MODE = n`, after `EIGENVALUE`.
fn eigenvalue(input: &[u8]) -> Values<'_, ([f64; 2], u32)> {
    // Past the `(` only the pair can follow: its refusal is where the pair stops.
    let pair = (
        char('('),
        cut((
            space0,
            value,
            space0,
            char(','),
            space0,
            value,
            space0,
            char(')'),
        )),
    )
        .map(|(_, (_, re, _, _, _, im, _, _))| [re, im]);
    let real = value.map(|re| [re, 0.0]);
    (
        after_equals(alt((pair, real))),
        space0,
        tag("MODE"),
        after_equals(integer),
    )
        .map(|(eigenvalue, _, _, mode)| (eigenvalue, mode))
        .parse(input)
}

/// The first record of a point: `id type values…`. Returns the id, the type's letter and the
/// values read onto `values`.
pub fn point(data: &[u8], values: &mut Vec<Number>) -> Result<(f64, char), Refusal> {
    let refusal = |left, expected| refusal(data, left, expected);
    let (left, (_, id, _)) = (space0, value, space1)
        .parse(data)
        .map_err(|e| refusal(stopped_at(e, data), "a point id, then blanks"))?;
    let (left, point_type) = take_till1(|c: u8| c.is_ascii_whitespace())
        .parse(left)
        .map_err(|e| refusal(stopped_at(e, left), "a point type"))?;
    // The type is one letter; a longer field is read by its first character.
    let point_type = std::str::from_utf8(point_type)
        .ok()
        .and_then(|t| t.chars().next())
        .ok_or_else(|| refusal(left, "a point type"))?;
    continuation_values(data, data.len() - left.len(), values)?;
    Ok((id, point_type))
}

/// The values of a record from byte `from` onto `values`, all or none: a `-CONT-` record's
/// after its six columns, a point's after its type.
pub fn continuation_values(
    data: &[u8],
    from: usize,
    values: &mut Vec<Number>,
) -> Result<(), Refusal> {
    let before = values.len();
    numbers(data, from, |_, n| {
        values.push(n);
        Ok(())
    })
    .inspect_err(|_| values.truncate(before))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_by_their_key() {
        assert_eq!(
            header(b"$EIGENVALUE = (  0.0000000E+00,  2.4578596E+02) MODE =     2"),
            Header::Eigenvalue(Ok(([0.0, 2.4578596E+02], 2)))
        );
        assert_eq!(
            header(b"$EIGENVALUE =  8.879894E+03  MODE =     1"),
            Header::Eigenvalue(Ok(([8.879894E+03, 0.0], 1)))
        );
        assert_eq!(header(b"$SUBCASE ID =           1"), Header::Subcase(Ok(1)));
        assert_eq!(
            header(b"$POINT ID =           1  IDENTIFIED BY FREQUENCY"),
            Header::Point(Ok(1))
        );
        assert_eq!(
            header(b"$FREQUENCY =   1.000000E+01"),
            Header::Frequency(Ok(10.0))
        );
        assert_eq!(
            header(b"$REAL-IMAGINARY OUTPUT"),
            Header::Form(Some(Form::RealImaginary))
        );
        assert_eq!(header(b"$TITLE   = ANY TEXT"), Header::Title);
        assert_eq!(header(b"$EIGENVECTOR      "), Header::Table(b"EIGENVECTOR"));
        assert_eq!(header(b"$"), Header::Table(b""));
    }

    #[test]
    fn a_malformed_header_names_where_it_stopped() {
        assert_eq!(
            header(b"$SUBCASE ID =  ONE"),
            Header::Subcase(Err(Refusal {
                offset: 15,
                expected: "`= n`, the subcase number"
            }))
        );
        let Header::Eigenvalue(Err(refusal)) = header(b"$EIGENVALUE = ( 1.0, 2.0  MODE = 1") else {
            panic!("an unclosed pair is refused");
        };
        assert_eq!(refusal.offset, 26);
    }

    #[test]
    fn points_and_continuations() {
        let mut values = Vec::new();
        let read = |values: &[Number]| values.iter().map(|n| n.value()).collect::<Vec<_>>();
        assert_eq!(
            point(
                b"         1       G      0.000000E+00      1.000000E+00      2.000000E+00",
                &mut values
            ),
            Ok((1.0, 'G'))
        );
        assert_eq!(read(&values), [0.0, 1.0, 2.0]);
        assert_eq!(
            continuation_values(b"-CONT-   3.0   4.0", 6, &mut values),
            Ok(())
        );
        assert_eq!(read(&values), [0.0, 1.0, 2.0, 3.0, 4.0]);
        assert_eq!(
            continuation_values(b"-CONT-   5.0   X", 6, &mut values).map_err(|r| r.offset),
            Err(15)
        );
        assert_eq!(values.len(), 5, "a refused record adds no values");
        assert_eq!(
            point(b"        G  1.0", &mut values).map_err(|r| r.offset),
            Err(8)
        );
        assert_eq!(point(b"     7", &mut values).map_err(|r| r.offset), Err(6));
    }
}
