//! The one way a report prints a measured or computed number in a table.

/// Four significant figures, as the paper prints them: fixed point from 0.001 to 99999
/// (`14.99`, `0.001880`, `12346`), scientific outside (`1.060e-7`). Zero, and round-off below
/// 1e-12, is `0`; a value that is not a number is `-`.
pub fn sig(v: f64) -> String {
    if v.abs() < 1e-12 {
        return if v.is_nan() { "-".into() } else { "0".into() };
    }
    figures(v, 4)
}

/// `n` significant figures (at least one), fixed point while the exponent lies in −3..5,
/// scientific outside; never `-0`: a value that rounds to zero is `0`. Not a number is `-`.
pub fn figures(v: f64, n: usize) -> String {
    if !v.is_finite() {
        return "-".into();
    }
    if v == 0.0 {
        return "0".into();
    }
    let n = n.max(1);
    let scientific = format!("{v:.*e}", n - 1);
    // The exponent after rounding to n figures, so 9.99996 counts as 10.00.
    let exponent: i32 = scientific
        .rsplit('e')
        .next()
        .and_then(|e| e.parse().ok())
        .unwrap_or(0);
    if (-3..5).contains(&exponent) {
        let decimals = (n as i32 - 1 - exponent).max(0) as usize;
        format!("{v:.decimals$}")
    } else {
        scientific
    }
}

/// A signed difference in per cent to `n` figures: `+1.293e-5`, `-0.1690`, `0`.
pub fn signed(v: f64, n: usize) -> String {
    let text = figures(v, n);
    if v > 0.0 && text != "0" {
        format!("+{text}")
    } else {
        text
    }
}

/// A value that is round-off beside `floor` (what the data can resolve), said as such instead
/// of printed as data: `round-off (< 0.001774 mm)`.
pub fn round_off(floor: f64, unit: &str) -> String {
    // Four figures however small: `sig` would print a floor below 1e-12 as 0.
    if unit.is_empty() {
        format!("round-off (< {})", figures(floor, 4))
    } else {
        format!("round-off (< {} {unit})", figures(floor, 4))
    }
}

/// A number with its unit, `unit` in ASCII (`mm/s^2`) shown as a reader writes it (`mm/s²`).
pub fn with_unit(value: &str, unit: &str) -> String {
    if unit.is_empty() {
        value.to_string()
    } else if unit == "%" {
        format!("{value} %")
    } else {
        format!("{value} {}", pretty_unit(unit))
    }
}

/// A unit in caret notation as printed: `^2` → `²`, `^3` → `³`, `^-1` → `⁻¹`; `*` → `·`.
pub fn pretty_unit(unit: &str) -> String {
    let mut out = String::with_capacity(unit.len());
    let mut chars = unit.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '^' => {
                while let Some(&d) = chars.peek() {
                    let sup = match d {
                        '-' => '⁻',
                        '0' => '⁰',
                        '1' => '¹',
                        '2' => '²',
                        '3' => '³',
                        '4' => '⁴',
                        '5' => '⁵',
                        '6' => '⁶',
                        '7' => '⁷',
                        '8' => '⁸',
                        '9' => '⁹',
                        _ => break,
                    };
                    out.push(sup);
                    chars.next();
                }
            }
            '*' => out.push('·'),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_figures_fixed_in_range_scientific_outside() {
        assert_eq!(sig(14.99224), "14.99");
        assert_eq!(sig(0.0018802), "0.001880");
        assert_eq!(sig(-0.74239), "-0.7424");
        assert_eq!(sig(12345.6), "12346");
        assert_eq!(sig(9.99996), "10.00");
        assert_eq!(sig(123456.0), "1.235e5");
        assert_eq!(sig(1.0601e-7), "1.060e-7");
        assert_eq!(sig(-6.969e-12), "-6.969e-12");
        assert_eq!(sig(-1e-13), "0");
        assert_eq!(sig(0.0), "0");
        assert_eq!(sig(f64::NAN), "-");
    }

    #[test]
    fn no_negative_zero_and_no_sixteen_digits() {
        assert_eq!(figures(-0.0, 6), "0");
        assert_eq!(figures(35.59992335577539, 6), "35.5999");
        assert_eq!(figures(1.4998, 6), "1.49980");
        assert_eq!(figures(0.036561721, 6), "0.0365617");
        assert_eq!(figures(-2.818581e-68, 4), "-2.819e-68");
        assert_eq!(signed(1.292645e-5, 4), "+1.293e-5");
        assert_eq!(signed(-0.000169, 4), "-1.690e-4");
        assert_eq!(signed(0.0, 4), "0");
    }

    #[test]
    fn units_read_as_written_by_hand() {
        assert_eq!(pretty_unit("(mm/s^2)^2/Hz"), "(mm/s²)²/Hz");
        assert_eq!(pretty_unit("Mg*mm^2"), "Mg·mm²");
        assert_eq!(pretty_unit("g^2/Hz"), "g²/Hz");
        assert_eq!(with_unit("0.001", "%"), "0.001 %");
        assert_eq!(with_unit("1.507", "g"), "1.507 g");
        assert_eq!(round_off(1.774e-3, "mm"), "round-off (< 0.001774 mm)");
    }
}
