//! REAL EIGENVALUES rows and the headings of REAL EIGENVECTOR tables.
//!
//! All three solvers print the eigenvalue rows the same way — mode, extraction order,
//! eigenvalue, radians, cycles, generalized mass, generalized stiffness — under different
//! headings (MSC `MODE NO.`, MYSTRAN `MODE NUMBER`, NASTRAN-95 `RADIAN FREQUENCY`).
//! Eigenvector headings:
//! - MSC/NX/Simcenter: `EIGENVALUE = …` then `CYCLES = …   R E A L   E I G E N V E C T O R   N O .   1`
//! - NASTRAN-95: `EIGENVALUE = … (CYCLIC FREQUENCY = … HZ)` then `R E A L   E I G E N V E C T O R   N O .   1`
//! - MYSTRAN: `OUTPUT FOR EIGENVECTOR        1`, the title, then the block's own spaced heading
//!   (`E I G E N V E C T O R`, but also `S P C   F O R C E S`, `M P C   F O R C E S`, element
//!   forces and stresses of that mode); no frequency: it comes from the eigenvalue table.

use super::Eigenvalue;
use super::needle::Needle;
use super::number::{Row, integer_after, value_after};

pub static EIGENVALUE_HEADING: Needle = Needle::new("R E A L   E I G E N V A L U E S");
static EIGENVECTOR_HEADING: Needle = Needle::new("R E A L   E I G E N V E C T O R   N O .");
static MYSTRAN_EIGENVECTOR_HEADING: Needle = Needle::new("OUTPUT FOR EIGENVECTOR");

/// `mode order eigenvalue radians cycles mass stiffness`.
pub fn eigenvalue_row(body: &str, row: &mut Row) -> Option<Eigenvalue> {
    row.read(body.as_bytes(), 0).ok()?;
    let [mode, order, eigenvalue, radians, cycles, mass, stiffness] = row.exactly()?;
    let whole =
        |x: f64| (x >= 1.0 && x.fract() == 0.0 && x <= f64::from(u32::MAX)).then_some(x as u32);
    Some(Eigenvalue {
        mode: whole(mode)?,
        extraction_order: whole(order)?,
        eigenvalue,
        radians,
        frequency_hz: cycles,
        generalized_mass: mass,
        generalized_stiffness: stiffness,
        superelement: None,
    })
}

/// What an MSC, NX, Simcenter or NASTRAN-95 eigenvector heading says: the mode and, for MSC, the
/// frequency.
pub struct EigenvectorHeading {
    pub mode: u32,
    pub cycles: Option<f64>,
}

pub fn eigenvector_heading(body: &str) -> Option<EigenvectorHeading> {
    if EIGENVECTOR_HEADING.is_in(body) {
        return Some(EigenvectorHeading {
            mode: integer_after(body, EIGENVECTOR_HEADING.text)?,
            cycles: value_after(body, "CYCLES ="),
        });
    }
    None
}

/// MYSTRAN's `OUTPUT FOR EIGENVECTOR n`: the mode of the blocks that follow (eigenvector, SPC and
/// MPC forces, element forces, stresses).
pub fn mystran_output_for(body: &str) -> Option<u32> {
    MYSTRAN_EIGENVECTOR_HEADING
        .is_in(body)
        .then(|| integer_after(body, MYSTRAN_EIGENVECTOR_HEADING.text))
        .flatten()
}

/// The name of a heading printed with spaced letters (`S P C   F O R C E S` → `SPC FORCES`);
/// None for any other line.
pub fn spaced_heading(body: &str) -> Option<String> {
    let text = body.trim();
    let bytes = text.as_bytes();
    let spaced = bytes.len() >= 3
        && bytes.iter().enumerate().all(|(i, &c)| {
            if i % 2 == 1 {
                c == b' '
            } else {
                c.is_ascii_uppercase() || c == b' '
            }
        });
    spaced.then(|| {
        text.split("   ")
            .map(|word| word.replace(' ', ""))
            .filter(|word| !word.is_empty())
            .collect::<Vec<_>>()
            .join(" ")
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_of_the_three_layouts() {
        let msc = "        1         1        8.232777E+06        2.869282E+03        4.566603E+02        8.801022E-03        7.245685E+04";
        let row = eigenvalue_row(msc, &mut Row::default());
        assert_eq!(
            row.as_ref().map(|r| (r.mode, r.frequency_hz)),
            Some((1, 4.566603E+02))
        );
        let n95 = "        1         2        3.237408E+01        5.689823E+00        9.055634E-01        1.030220E+04        3.335242E+05             ";
        assert_eq!(
            eigenvalue_row(n95, &mut Row::default()).map(|r| r.extraction_order),
            Some(2)
        );
        assert!(
            eigenvalue_row("   MODE    EXTRACTION      EIGENVALUE", &mut Row::default()).is_none()
        );
        assert!(eigenvalue_row("   1   2   3", &mut Row::default()).is_none());
    }

    #[test]
    fn headings() {
        let msc = "         CYCLES =  4.566603E+02         R E A L   E I G E N V E C T O R   N O .          1";
        let h = eigenvector_heading(msc);
        assert_eq!(h.map(|h| (h.mode, h.cycles)), Some((1, Some(4.566603E+02))));
        assert_eq!(
            mystran_output_for("OUTPUT FOR EIGENVECTOR        4"),
            Some(4)
        );
        assert_eq!(
            spaced_heading("               E L E M E N T   E N G I N E E R I N G   F O R C E S"),
            Some("ELEMENT ENGINEERING FORCES".into())
        );
        assert_eq!(
            spaced_heading("   E I G E N V E C T O R  "),
            Some("EIGENVECTOR".into())
        );
        assert_eq!(spaced_heading(" VANE 1958: BOX"), None);
    }
}
