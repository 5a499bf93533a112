//! The one way a report prints a measured or computed number in a table.

/// Four significant figures, as the paper prints them: fixed point from 0.001 to 99999
/// (`14.99`, `0.001880`, `12346`), scientific outside (`1.060e-7`). Zero, and round-off below
/// 1e-12, is `0`; a value that is not a number is `-`.
pub fn sig(v: f64) -> String {
    if !v.is_finite() {
        return "-".into();
    }
    if v.abs() < 1e-12 {
        return "0".into();
    }
    let scientific = format!("{v:.3e}");
    // The exponent after rounding to four figures, so 9.99996 counts as 10.00.
    let exponent: i32 = scientific
        .rsplit('e')
        .next()
        .and_then(|e| e.parse().ok())
        .unwrap_or(0);
    if (-3..5).contains(&exponent) {
        let decimals = (3 - exponent).max(0) as usize;
        format!("{v:.decimals$}")
    } else {
        scientific
    }
}

#[cfg(test)]
mod tests {
    use super::sig;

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
}
