//! A mode shape of 50 000 grids read whole (issue 21): a row finds its grid in the shape by a
//! map, not by a search of the shape, which made four such modes take about ten seconds. The
//! file is built here in the MSC layout, a page header and the repeated heading every 50 rows,
//! and ends each mode with a second row for every tenth grid (rotations only), which must land
//! on the grid's first row wherever in the shape it is.

use isoverify::nastran::results::{ParseOptions, parse_reader};
use std::fmt::Write;
use std::path::Path;

const GRIDS: u32 = 50_000;
const MODES: u32 = 4;
const ROWS_PER_PAGE: u32 = 50;

/// Fortran's `1PE15.6`: `1.234500E+04`.
fn e15(v: f64) -> String {
    let rust = format!("{v:.6E}");
    let (mantissa, exponent) = rust.split_once('E').unwrap_or((&rust, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    format!("{:>15}", format!("{mantissa}E{exponent:+03}"))
}

fn row(s: &mut String, grid: u32, values: [f64; 6]) {
    let _ = write!(s, "{grid:>14}      G    ");
    for v in values {
        s.push_str(&e15(v));
    }
    s.push('\n');
}

fn translations(mode: u32, grid: u32) -> [f64; 6] {
    let g = f64::from(grid);
    [g, -g, f64::from(mode) * g, 0.0, 0.0, 0.0]
}

fn rotations(grid: u32) -> [f64; 6] {
    let g = f64::from(grid);
    [0.0, 0.0, 0.0, g + 0.5, -g - 0.5, 1.0]
}

fn synthetic_f06() -> String {
    let mut s = String::new();
    let mut page = 0;
    for mode in 1..=MODES {
        for grid in 1..=GRIDS {
            if (grid - 1) % ROWS_PER_PAGE == 0 {
                page += 1;
                let _ = writeln!(
                    s,
                    "1    LARGE SHAPE                                                          DECEMBER  29, 2015  MSC.NASTRAN  6/17/05   PAGE {page:>5}"
                );
                s.push_str("0                                                                                                            SUBCASE 1\n");
                let _ = writeln!(
                    s,
                    "      EIGENVALUE =  {}",
                    e15(f64::from(mode * mode)).trim()
                );
                let _ = writeln!(
                    s,
                    "          CYCLES =  {}         R E A L   E I G E N V E C T O R   N O . {mode:>10}",
                    e15(f64::from(mode)).trim()
                );
                s.push_str(" \n      POINT ID.   TYPE          T1             T2             T3             R1             R2             R3\n");
            }
            row(&mut s, grid, translations(mode, grid));
        }
        // Same page, no new heading: the rotations of every tenth grid, printed apart.
        for grid in (10..=GRIDS).step_by(10) {
            row(&mut s, grid, rotations(grid));
        }
    }
    s.push_str("1                                        * * * END OF JOB * * *\n");
    s
}

#[test]
fn a_mode_shape_of_fifty_thousand_grids_merges_rows_printed_apart() {
    let text = synthetic_f06();
    let r = match parse_reader(
        text.as_bytes(),
        Path::new("large_shape.f06"),
        &ParseOptions::default(),
    ) {
        Ok(r) => r,
        Err(e) => panic!("large_shape.f06: {e}"),
    };
    assert_eq!(r.eigenvectors.len(), MODES as usize, "{:?}", r.warnings);
    for (vector, mode) in r.eigenvectors.iter().zip(1..) {
        assert_eq!(vector.mode, mode);
        assert_eq!(vector.frequency_hz, Some(f64::from(mode)));
        assert_eq!(vector.points.len(), GRIDS as usize);
        for (point, grid) in vector.points.iter().zip(1..) {
            assert_eq!(point.grid, grid);
            let mut expected = translations(mode, grid);
            if grid % 10 == 0 {
                for (e, r) in expected.iter_mut().zip(rotations(grid)) {
                    *e += r;
                }
            }
            assert_eq!(point.values, expected, "mode {mode} grid {grid}");
        }
    }
    assert!(
        !r.warnings.iter().any(|w| w.contains("already printed")),
        "{:?}",
        r.warnings
    );
}
