//! Complex output: each point prints two lines, the first with the id, type and real parts (or
//! magnitudes), the second with the imaginary parts (or phases in degrees).
//!
//! SORT1 tables (`POINT ID.` column) hold one frequency (`FREQUENCY = …`) or complex mode
//! (`COMPLEX EIGENVALUE = re, im`) per table; SORT2 tables (`FREQUENCY` column) hold one point
//! (`POINT-ID = …`) per table.

use super::needle::Needle;
use super::number::{fields, number};

/// How a complex table is printed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    RealImaginary,
    MagnitudePhase,
}

impl Form {
    /// `(REAL/IMAGINARY)` or `(MAGNITUDE/PHASE)` under the heading.
    pub fn from_line(body: &str) -> Option<Form> {
        let text = body.trim();
        if text.starts_with("(REAL/IMAGINARY)") {
            Some(Form::RealImaginary)
        } else if text.starts_with("(MAGNITUDE/PHASE)") {
            Some(Form::MagnitudePhase)
        } else {
            None
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Form::RealImaginary => "REAL/IMAGINARY",
            Form::MagnitudePhase => "MAGNITUDE/PHASE",
        }
    }

    /// The two printed lines as (real parts, imaginary parts).
    pub fn re_im(self, first: [f64; 6], second: [f64; 6]) -> ([f64; 6], [f64; 6]) {
        match self {
            Form::RealImaginary => (first, second),
            Form::MagnitudePhase => {
                let mut re = [0.0; 6];
                let mut im = [0.0; 6];
                for i in 0..6 {
                    let phase = second[i].to_radians();
                    re[i] = first[i] * phase.cos();
                    im[i] = first[i] * phase.sin();
                }
                (re, im)
            }
        }
    }
}

/// `COMPLEX EIGENVALUE =  0.000000E+00, -4.633926E-01`.
pub fn complex_eigenvalue(body: &str) -> Option<[f64; 2]> {
    static KEY: Needle = Needle::new("COMPLEX EIGENVALUE =");
    let (_, rest) = KEY.split_once(body)?;
    let mut parts = fields(rest).map(|f| f.text.trim_end_matches(','));
    let re = number(parts.next()?)?;
    let im = number(parts.next()?)?;
    Some([re, im])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magnitude_phase_becomes_real_imaginary() {
        let (re, im) = Form::MagnitudePhase.re_im(
            [2.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            [90.0, 0.0, 180.0, 0.0, 0.0, 0.0],
        );
        assert!(re[0].abs() < 1e-15 && (im[0] - 2.0).abs() < 1e-15);
        assert!((re[2] + 1.0).abs() < 1e-15 && im[2].abs() < 1e-15);
        assert_eq!(
            complex_eigenvalue("      COMPLEX EIGENVALUE =  0.000000E+00, -4.633926E-01"),
            Some([0.0, -4.633926E-01])
        );
    }
}
