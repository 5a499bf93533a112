//! Writing curves as ASCII UFF dataset 58, so a test lab can load the analysis into its own
//! software. Real double ordinates (type 4): `4E20.12` on an even abscissa, `2(E13.5,E20.12)`
//! on an uneven one — the format gives an uneven abscissa only 6 significant digits, and x-min
//! and the increment of record 7 `E13.5` likewise; the ordinates keep 13.

use std::fmt::Write;

/// One function to write.
pub struct Record<'a> {
    /// ID line 1 (record 1), up to 80 characters.
    pub name: &'a str,
    /// ID line 4, a free description (the load case: the excitation).
    pub description: &'a str,
    /// UFF function type (9 PSD, 5 transmissibility, 1 time …).
    pub function_type: i64,
    /// Up to 10 characters.
    pub response_entity: &'a str,
    pub response_node: i64,
    pub response_direction: i64,
    /// Specific data type of the ordinate (12 acceleration, 11 velocity, 8 displacement,
    /// 13 force, 0 unknown).
    pub ordinate_type: i64,
    /// Axis label and units label (20 characters each).
    pub ordinate_label: &'a str,
    pub ordinate_unit: &'a str,
    pub frequencies: &'a [f64],
    pub values: &'a [f64],
}

/// Fortran `Ew.d`: `-1.23457E+02` right-aligned in `width`.
pub fn fortran_e(v: f64, digits: usize, width: usize) -> String {
    let s = format!("{v:.digits$E}");
    let (mantissa, exponent) = s.split_once('E').unwrap_or((&s, "0"));
    let e: i32 = exponent.parse().unwrap_or(0);
    let sign = if e < 0 { '-' } else { '+' };
    format!("{:>width$}", format!("{mantissa}E{sign}{:02}", e.abs()))
}

/// A label cut or padded to `n` characters.
fn fixed(s: &str, n: usize) -> String {
    let cut: String = s.chars().take(n).collect();
    format!("{cut:<n$}")
}

/// True when the abscissa is evenly spaced (to 1e-9 of the step).
fn is_even(x: &[f64]) -> bool {
    match x {
        [a, b, ..] => {
            let step = b - a;
            x.windows(2)
                .all(|w| ((w[1] - w[0]) - step).abs() <= 1e-9 * step.abs())
        }
        _ => true,
    }
}

/// The datasets, each `-1`, `58`, records 1–12, `-1`.
pub fn write_58(records: &[Record]) -> String {
    let mut s = String::new();
    for r in records {
        let even = is_even(r.frequencies);
        let (x0, dx) = match r.frequencies {
            [a, b, ..] if even => (*a, b - a),
            [a] => (*a, 0.0),
            _ => (0.0, 0.0),
        };
        let _ = writeln!(s, "    -1\n    58");
        for id in [r.name, "isoverify", "NONE", r.description, "NONE"] {
            let _ = writeln!(s, "{}", fixed(id, 80).trim_end());
        }
        let _ = writeln!(
            s,
            "{:>5}{:>10}{:>5}{:>10} {}{:>10}{:>4} {}{:>10}{:>4}",
            r.function_type,
            1,
            1,
            0,
            fixed(r.response_entity, 10),
            r.response_node,
            r.response_direction,
            fixed("NONE", 10),
            0,
            0
        );
        let _ = writeln!(
            s,
            "{:>10}{:>10}{:>10}{}{}{}",
            4,
            r.values.len(),
            u8::from(even),
            fortran_e(x0, 5, 13),
            fortran_e(dx, 5, 13),
            fortran_e(0.0, 5, 13)
        );
        for (kind, label, unit) in [
            (18, "Frequency", "Hz"),
            (r.ordinate_type, r.ordinate_label, r.ordinate_unit),
            (0, "NONE", "NONE"),
            (0, "NONE", "NONE"),
        ] {
            let _ = writeln!(
                s,
                "{kind:>10}{:>5}{:>5}{:>5} {} {}",
                0,
                0,
                0,
                fixed(label, 20),
                fixed(unit, 20)
            );
        }
        if even {
            for chunk in r.values.chunks(4) {
                let line: String = chunk.iter().map(|v| fortran_e(*v, 12, 20)).collect();
                let _ = writeln!(s, "{line}");
            }
        } else {
            let pairs: Vec<(f64, f64)> = r
                .frequencies
                .iter()
                .copied()
                .zip(r.values.iter().copied())
                .collect();
            for chunk in pairs.chunks(2) {
                let line: String = chunk
                    .iter()
                    .map(|(x, y)| fortran_e(*x, 5, 13) + &fortran_e(*y, 12, 20))
                    .collect();
                let _ = writeln!(s, "{line}");
            }
        }
        let _ = writeln!(s, "    -1");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fortran_fields() {
        assert_eq!(fortran_e(123.456, 5, 13), "  1.23456E+02");
        assert_eq!(fortran_e(-0.00125, 12, 20), " -1.250000000000E-03");
        assert_eq!(fortran_e(0.0, 5, 13), "  0.00000E+00");
    }

    #[test]
    fn reads_back_even_and_uneven() {
        let values = [1.234567890123e-3, -2.5e-9, 7.0];
        for frequencies in [[10.0, 11.0, 12.0], [10.0, 14.998, 2000.0]] {
            let text = write_58(&[Record {
                name: "cg/acceleration/T3",
                description: "flat-z",
                function_type: 9,
                response_entity: "cg",
                response_node: 1,
                response_direction: 3,
                ordinate_type: 12,
                ordinate_label: "acceleration",
                ordinate_unit: "(mm/s^2)^2/Hz",
                frequencies: &frequencies,
                values: &values,
            }]);
            let m = crate::testdata::uff::parse(text.as_bytes(), std::path::Path::new("w.uff"))
                .unwrap();
            let c = &m.curves[0];
            assert!(m.warnings.is_empty(), "{:?}", m.warnings);
            assert_eq!(c.abscissa, frequencies);
            assert_eq!(c.values, crate::testdata::Values::Real(values.to_vec()));
            assert_eq!(
                (c.function(), c.response_node, c.response_direction),
                ("psd".into(), 1, 3)
            );
        }
    }
}
