//! Spring forces of a static run, one table per element type and subcase:
//! - NASTRAN-95: `F O R C E S   I N   S C A L A R   S P R I N G S   ( C E L A S 2 )`, rows of up
//!   to four (element, force) pairs;
//! - MYSTRAN: `E L E M E N T   E N G I N E E R I N G   F O R C E S` then
//!   `F O R   E L E M E N T   T Y P E   B U S H`, rows of element, three forces, three moments
//!   in the element's system (the CBUSH's CID);
//! - MSC/NX: `F O R C E S   I N   B U S H   E L E M E N T S   ( C B U S H )`, the same row.

use super::needle::Needle;
use super::number::all_numbers;
use serde::Serialize;

static CELAS2_HEADING: Needle =
    Needle::new("F O R C E S   I N   S C A L A R   S P R I N G S        ( C E L A S 2 )");
static CBUSH_HEADING: Needle = Needle::new("F O R C E S   I N   B U S H   E L E M E N T S");
static MYSTRAN_FORCES_HEADING: Needle =
    Needle::new("E L E M E N T   E N G I N E E R I N G   F O R C E S");
static MYSTRAN_BUSH_HEADING: Needle = Needle::new("F O R   E L E M E N T   T Y P E   B U S H");

/// The forces of one element type in one subcase.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ElementForces {
    /// `CELAS2` or `CBUSH`.
    pub element_type: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub subcase: Option<u32>,
    pub elements: Vec<ElementForce>,
}

/// One element's force (CELAS2) or its forces and moments along the element axes (CBUSH).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ElementForce {
    pub element: u32,
    pub values: Vec<f64>,
}

/// The element type an MSC or NASTRAN-95 force heading names.
pub fn heading(body: &str) -> Option<&'static str> {
    if CELAS2_HEADING.is_in(body) {
        Some("CELAS2")
    } else if CBUSH_HEADING.is_in(body) {
        Some("CBUSH")
    } else {
        None
    }
}

/// MYSTRAN's heading above its per-type force tables.
pub fn is_mystran_forces_heading(body: &str) -> bool {
    MYSTRAN_FORCES_HEADING.is_in(body)
}

/// MYSTRAN's per-type line under [`is_mystran_forces_heading`]: only BUSH is read.
pub fn mystran_type(body: &str) -> Option<&'static str> {
    MYSTRAN_BUSH_HEADING.is_in(body).then_some("CBUSH")
}

/// The elements of one row of an `element_type` table; None for a line that is not a row.
pub fn row(element_type: &str, body: &str) -> Option<Vec<ElementForce>> {
    let numbers = all_numbers(body)?;
    let id =
        |x: f64| (x >= 1.0 && x.fract() == 0.0 && x <= f64::from(u32::MAX)).then_some(x as u32);
    match element_type {
        "CELAS2" if !numbers.is_empty() && numbers.len() % 2 == 0 => numbers
            .chunks(2)
            .map(|pair| {
                Some(ElementForce {
                    element: id(pair[0])?,
                    values: vec![pair[1]],
                })
            })
            .collect(),
        "CBUSH" if numbers.len() == 7 => Some(vec![ElementForce {
            element: id(numbers[0])?,
            values: numbers[1..].to_vec(),
        }]),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_of_both_layouts() {
        // NASTRAN-95 1.0 (fixtures/asymmetric-shock/nastran95), MYSTRAN 18.
        let n95 = "         1011      3.719142E+02           1012     -3.893225E+01           1013     -1.647276E+02";
        let r = row("CELAS2", n95).unwrap();
        assert_eq!(r.len(), 3);
        assert_eq!((r[1].element, r[1].values[0]), (1012, -3.893225E+01));
        let my = "                     102 -3.948313E+02  3.894811E+01 -1.920966E+02  0.000000E+00  0.000000E+00  0.000000E+00";
        let r = row("CBUSH", my).unwrap();
        assert_eq!((r[0].element, r[0].values[2]), (102, -1.920966E+02));
        assert!(
            row(
                "CBUSH",
                "                MAX* :    3.719142E+02  1.431011E+02"
            )
            .is_none()
        );
        assert!(row("CELAS2", "        ID.                              ID.").is_none());
        assert!(row("CELAS2", "         1.5      3.0").is_none());
    }
}
