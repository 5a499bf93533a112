//! Axis labels a reviewer reads without thinking: nice values, an exact 0, integers on a count
//! axis, decades on a log axis. Plotters picks the tick positions; these format them.

/// A linear axis label. Plotters' ticks are sums of floating steps, so the zero tick arrives as
/// 6.8e-21: anything smaller than a millionth of the axis span is 0, and the rest is rounded to
/// four significant figures of the span and written without trailing zeros, in fixed point
/// below 100000 as the tables print numbers.
pub fn linear(value: f64, span: f64) -> String {
    let span = span.abs().max(f64::MIN_POSITIVE);
    if value.abs() < span * 1e-6 {
        return "0".into();
    }
    let quantum = 10f64.powf(span.log10().floor() - 3.0);
    let v = (value / quantum).round() * quantum;
    let magnitude = v.abs();
    if (1e-2..1e5).contains(&magnitude) && (1e-2..1e6).contains(&span) {
        let decimals = (3.0 - span.log10().floor()).clamp(0.0, 6.0) as usize;
        trim(&format!("{v:.decimals$}"))
    } else {
        let text = format!("{v:.3e}");
        match text.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim(mantissa)),
            None => text,
        }
    }
}

/// A label on an axis of whole numbers (mode pairs): the integer, and nothing between.
pub fn integer(value: f64) -> String {
    if (value - value.round()).abs() < 1e-9 {
        format!("{}", value.round() as i64)
    } else {
        String::new()
    }
}

/// A log axis label: each decade as 1e-6, nothing between.
pub fn decade(value: f64) -> String {
    if value <= 0.0 {
        return String::new();
    }
    let exponent = value.log10();
    if (exponent - exponent.round()).abs() < 1e-6 {
        format!("1e{}", exponent.round() as i64)
    } else {
        String::new()
    }
}

/// Decades between `low` and `high`, to ask plotters for one label each.
pub fn decades(low: f64, high: f64) -> usize {
    if low > 0.0 && high > low {
        (high.log10().floor() - low.log10().ceil()) as usize + 1
    } else {
        1
    }
}

/// The grid of a log axis from `low` to `high`: each decade (true) and, when the axis spans
/// few enough decades for them to stay apart, 2…9 times each decade (false) — the log minor
/// ticks, never plotters' linear subdivisions that crowd into dark bands.
pub fn log_grid(low: f64, high: f64) -> Vec<(f64, bool)> {
    if !(low > 0.0 && high > low) {
        return Vec::new();
    }
    let minor = high.log10() - low.log10() <= 8.0;
    let mut lines = Vec::new();
    for e in (low.log10().floor() as i32)..=(high.log10().ceil() as i32) {
        let decade = 10f64.powi(e);
        for k in 1..10 {
            let v = decade * k as f64;
            if (k == 1 || minor) && v >= low && v <= high {
                lines.push((v, k == 1));
            }
        }
    }
    lines
}

fn trim(number: &str) -> String {
    if number.contains('.') {
        number
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    } else {
        number.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_is_zero_and_values_are_short() {
        assert_eq!(linear(6.8e-21, 4e-5), "0");
        assert_eq!(linear(-6.9e-18, 2e-3), "0");
        assert_eq!(linear(2.0000000001e-5, 8e-5), "2e-5");
        assert_eq!(linear(-1.5e-5, 8e-5), "-1.5e-5");
        assert_eq!(linear(250.0, 600.0), "250");
        assert_eq!(linear(0.1 + 0.2, 1.0), "0.3");
        assert_eq!(linear(12.5, 40.0), "12.5");
    }

    #[test]
    fn integers_and_decades() {
        assert_eq!(integer(3.0000000000004), "3");
        assert_eq!(integer(2.5), "");
        assert_eq!(decade(1e-6), "1e-6");
        assert_eq!(decade(1.0000001e3), "1e3");
        assert_eq!(decade(3e-6), "");
        // 1e-16 … 1e-1.
        assert_eq!(decades(3e-17, 2e-1), 16);
        assert_eq!(decades(0.0, 1.0), 1);
    }

    #[test]
    fn log_grid_has_decades_and_minor_ticks() {
        let g = log_grid(10.0, 2000.0);
        assert_eq!(g.iter().filter(|l| l.1).count(), 3);
        assert_eq!(g.len(), 3 + 8 + 8 + 1);
        assert!(g.contains(&(2000.0, false)));
        // Sixteen decades: only the decades.
        assert!(log_grid(1e-17, 1.0).iter().all(|l| l.1));
    }
}
