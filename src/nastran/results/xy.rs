//! XY output: the `X Y - O U T P U T   S U M M A R Y` of each curve and its printed data.
//!
//! ```text
//!      ROOT MEAN SQUARE VALUE =   1.919461E+01
//!       FREQUENCY OF ZERO CROSSINGS (N ZERO) =   2.101793E+00
//!       POWER-SPECTRAL-DENSITY-FUNCTION (PSDF)
//!       DISPLACEMENT    CURVE        1( 3)
//! …
//!      DISPLACEMENT    CURVE   ID =        1     COMPONENT =  3     WHOLE FRAME
//!                            PRINT NUMBER          X-VALUE              Y-VALUE              CARD NUMBER
//!                                   1             1.000000E+00         6.225740E+02
//! ```

use super::decimal::Number;
use super::needle::Needle;
use super::number::{Row, integer_after, value_after};
use super::{Curve, CurvePoints};

pub static SUMMARY_HEADING: Needle = Needle::new("X Y - O U T P U T   S U M M A R Y");
static CURVE: Needle = Needle::new(" CURVE ");

/// What the summary says before it names the curve.
#[derive(Debug, Default)]
pub struct Summary {
    pub rms: Option<f64>,
    pub zero_crossings_hz: Option<f64>,
    pub kind: Option<String>,
}

impl Summary {
    /// Takes one summary line; returns the curve once its name line arrives.
    pub fn line(&mut self, body: &str) -> Option<Curve> {
        let text = body.trim();
        if let Some(v) = value_after(text, "ROOT MEAN SQUARE VALUE =") {
            self.rms = Some(v);
        } else if let Some(v) = value_after(text, "FREQUENCY OF ZERO CROSSINGS (N ZERO) =") {
            self.zero_crossings_hz = Some(v);
        } else if text.starts_with("POWER-SPECTRAL-DENSITY-FUNCTION") {
            self.kind = Some("PSDF".into());
        } else if text.starts_with("AUTOCORRELATION") {
            self.kind = Some("AUTO".into());
        } else if text.starts_with("RESPONSE") {
            self.kind = Some("RESPONSE".into());
        } else if let Some((quantity, grid, component)) = curve_name(text) {
            return Some(Curve {
                kind: self.kind.take().unwrap_or_else(|| "XY".into()),
                quantity,
                grid,
                component,
                rms: self.rms.take(),
                zero_crossings_hz: self.zero_crossings_hz.take(),
                points: CurvePoints::default(),
            });
        }
        None
    }
}

/// `DISPLACEMENT    CURVE        6( 3)` → (quantity, grid, component). A curve on half a
/// frame prints `6(--, 3)` or `6( 3,--)`.
fn curve_name(text: &str) -> Option<(String, u32, u32)> {
    let (quantity, rest) = CURVE.split_once(text)?;
    let (grid, component) = rest.trim().split_once('(')?;
    let component = component.trim().strip_suffix(')')?;
    let component = component.trim_matches(|c: char| c == '-' || c == ',' || c == ' ');
    Some((
        quantity.trim().to_string(),
        grid.trim().parse().ok()?,
        component.parse().ok()?,
    ))
}

/// `DISPLACEMENT    CURVE   ID =        6     COMPONENT =  3     WHOLE FRAME`.
pub fn data_heading(body: &str) -> Option<(String, u32, u32)> {
    let (quantity, _) = CURVE.split_once(body)?;
    let grid = integer_after(body, "ID =")?;
    let component = integer_after(body, "COMPONENT =")?;
    Some((quantity.trim().to_string(), grid, component))
}

/// Adds `curve` to `curves`. The curve before it is complete now: when its frequencies are those
/// of the curve before that (the PSDs of one run are printed at the same frequencies), it holds
/// them once, so their memory is given back as the file is read.
pub fn push_curve(curves: &mut Vec<Curve>, curve: Curve) {
    if let [.., earlier, last] = &mut curves[..] {
        last.points.share_frequencies_of(&earlier.points);
    }
    curves.push(curve);
}

/// `print-number  x  y  [card-number]` → (x, y).
pub fn data_row(body: &str, row: &mut Row) -> Option<[Number; 2]> {
    row.read(body.as_bytes(), 0).ok()?;
    match *row.items() {
        [(_, n), (_, x), (_, y)] | [(_, n), (_, x), (_, y), _] if n.value().fract() == 0.0 => {
            Some([x, y])
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_then_data() {
        let mut s = Summary::default();
        let lines = [
            "     ROOT MEAN SQUARE VALUE =   1.522970E+04",
            "      FREQUENCY OF ZERO CROSSINGS (N ZERO) =   1.564012E+01",
            "      POWER-SPECTRAL-DENSITY-FUNCTION (PSDF)",
        ];
        for l in lines {
            assert!(s.line(l).is_none());
        }
        let curve = s.line("      ACCELERATION    CURVE        1( 3)");
        assert_eq!(
            curve.map(|c| (
                c.kind,
                c.quantity,
                c.grid,
                c.component,
                c.rms,
                c.zero_crossings_hz
            )),
            Some((
                "PSDF".into(),
                "ACCELERATION".into(),
                1,
                3,
                Some(1.522970E+04),
                Some(1.564012E+01)
            ))
        );
        assert!(
            s.line("     CURVE  TITLE = POWER SPECTRAL DENSITY OF POINT 6  DISPLACEMENT")
                .is_none()
        );
        // Frequency response on the lower half of a frame.
        assert!(s.line("      RESPONSE").is_none());
        let curve = s.line("      VELOCITY        CURVE       12(--, 5)");
        assert_eq!(
            curve.map(|c| (c.kind, c.grid, c.component, c.rms)),
            Some(("RESPONSE".into(), 12, 5, None))
        );
        assert_eq!(
            curve_name("ACCELERATION    CURVE        1( 3,--)").map(|c| c.2),
            Some(3)
        );
        let heading =
            "    ACCELERATION    CURVE   ID =        1     COMPONENT =  3     WHOLE FRAME";
        assert_eq!(data_heading(heading), Some(("ACCELERATION".into(), 1, 3)));
        assert_eq!(
            data_row(
                "                                  2             2.000000E+00         3.997454E+01",
                &mut Row::default()
            )
            .map(|pair| pair.map(|n| n.value())),
            Some([2.0, 39.97454])
        );
        assert_eq!(
            data_row("  PRINT NUMBER   X-VALUE", &mut Row::default()),
            None
        );
    }
}
