//! Transient output in OP2 (approach code 6): pyNastran's SOL 129 sample read as pyNastran 1.4.1
//! reads it, and files written here in both sorts, whole and cut.

use crate::common;
use crate::op2_writer;

use common::*;
use isoverify::nastran::results::{FeResults, ParseOptions, parse_file, parse_reader};
use op2_writer::{Op2Writer, W, real_row, table3};
use std::path::Path;

fn parse_bytes(bytes: &[u8]) -> isoverify::Result<FeResults> {
    parse_reader(bytes, Path::new("transient.op2"), &ParseOptions::default())
}

/// cbus129.op2: OUGV1, approach code 61 (transient, device 1), SORT1, float32. The figures are
/// pyNastran 1.4.1's `displacements[1]` (`_times` and `data[time, node, component]`) on the same
/// bytes, printed as f64: the f32 values widened exactly.
#[test]
fn realworld_cbus129_sol129_displacements_as_pynastran_reads_them() {
    let Some(dir) = skip::env_path(
        "ISOVERIFY_FE_CORPUS",
        "op2 transient test of realworld/pynastran/cbus129.op2",
        "point it at the shared fe-corpus folder, as `.ci/run` does",
    ) else {
        return;
    };
    let path = dir.join("realworld/pynastran/cbus129.op2");
    let r = parse_file(&path, &ParseOptions::default())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    assert_eq!(r.transient.len(), 1);
    let t = &r.transient[0];
    assert_eq!((t.quantity, t.subcase), ("DISPLACEMENT", Some(1)));
    assert_eq!(
        t.times,
        [
            0.0,
            0.10000000149011612,
            0.3499999940395355,
            1.9500000476837158,
            3.549999952316284,
            4.510000228881836
        ]
    );
    let grids: Vec<u32> = t.points.iter().map(|p| p.grid).collect();
    assert_eq!(grids, [12, 22, 32]);
    let g12 = t.point(12).unwrap();
    assert_eq!(g12.point_type, 'G');
    assert_eq!(
        g12.values[0],
        [
            0.0,
            0.0,
            0.014242120087146759,
            0.09520241618156433,
            -0.0158492773771286,
            -0.08530545234680176
        ]
    );
    // Grid 22 R3 at 1.95 s and grid 32 T2 at 4.51 s.
    assert_eq!(t.point(22).unwrap().values[5][3], 0.09128396958112717);
    assert_eq!(t.point(32).unwrap().values[1][5], -0.08530545234680176);
}

const TIMES: [f64; 4] = [0.0, 0.25, 0.5, 0.75];
const GRIDS: [i64; 2] = [10, 20];

/// Component `c` of `grid` at time `k`: numbers f32 holds exactly.
fn value(grid: i64, c: usize, k: usize) -> f64 {
    grid as f64 + 0.125 * c as f64 - 0.5 * k as f64
}

fn values(grid: i64, k: usize) -> [f64; 6] {
    std::array::from_fn(|c| value(grid, c, k))
}

/// An OAG1 written SORT2 (sort code 2 in the table code, one grid per block, rows of time,
/// grid type and six values), then an OUGV1 written SORT1 (one time per block, in word 5).
fn written() -> Vec<u8> {
    let mut w = Op2Writer::new(Vec::new(), false, 4);
    w.header("NX2019.2");
    w.begin_table("OAG1");
    for grid in GRIDS {
        w.block(&table3(
            61,
            2011,
            1,
            W::I(grid * 10 + 1),
            W::I(0),
            0,
            1,
            8,
            "SHOCK",
        ));
        let mut rows = Vec::new();
        for (k, time) in TIMES.into_iter().enumerate() {
            rows.extend([W::F(time), W::I(1)]);
            rows.extend(values(grid, k).map(W::F));
        }
        w.block(&rows);
    }
    w.end_table();
    w.begin_table("OUGV1");
    for (k, time) in TIMES.into_iter().enumerate() {
        w.block(&table3(61, 1, 1, W::F(time), W::I(0), 0, 1, 8, "SHOCK"));
        let mut rows = Vec::new();
        for grid in GRIDS {
            real_row(grid, 1, values(grid, k), &mut rows);
        }
        w.block(&rows);
    }
    w.end_table();
    w.finish();
    w.into_inner()
}

#[test]
fn op2_transient_sort2_and_sort1_tables() {
    let r = parse_bytes(&written()).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    let quantities: Vec<_> = r
        .transient
        .iter()
        .map(|t| (t.quantity, t.subcase))
        .collect();
    assert_eq!(
        quantities,
        [("ACCELERATION", Some(1)), ("DISPLACEMENT", Some(1))]
    );
    for t in &r.transient {
        assert_eq!(t.times, TIMES, "{}", t.quantity);
        assert_eq!(t.points.len(), 2, "{}", t.quantity);
        for grid in GRIDS {
            let p = t.point(grid as u32).unwrap();
            assert_eq!(p.point_type, 'G');
            for (c, history) in p.values.iter().enumerate() {
                let expected: Vec<f64> = (0..TIMES.len()).map(|k| value(grid, c, k)).collect();
                assert_eq!(
                    *history, expected,
                    "{} grid {grid} component {c}",
                    t.quantity
                );
            }
        }
    }
}

#[test]
fn op2_transient_cut_files_warn_and_never_panic() {
    let bytes = written();
    // Cut inside the SORT1 table: the SORT2 table before it is kept, with a warning.
    let r = parse_bytes(&bytes[..bytes.len() - 40]).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.transient[0].quantity, "ACCELERATION");
    assert_eq!(r.transient[0].points.len(), 2);
    assert!(
        r.warnings.iter().any(|w| w.contains("truncated")),
        "{:?}",
        r.warnings
    );
    // Every cut reads or fails with an error; none panics.
    for cut in (0..bytes.len()).step_by(3) {
        let _ = parse_bytes(&bytes[..cut]);
    }
}

#[test]
fn op2_transient_parse_json() {
    let dir = temp_dir("op2-transient-json");
    let file = dir.join("shock.op2");
    std::fs::write(&file, written()).unwrap();
    let out = isoverify(&["parse", file.to_str().unwrap(), "--json"]);
    assert_exit(&out, 0);
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let t = &v["transient"][1];
    assert_eq!(t["quantity"], "DISPLACEMENT");
    assert_eq!(t["times"], serde_json::json!(TIMES));
    assert_eq!(t["points"][1]["grid"], 20);
    assert_eq!(t["points"][1]["values"][2][3], value(20, 2, 3));
}

/// A SORT1 velocity table (OVG1, table code 10) whose second grid first appears at the second
/// time: its rows cannot sit under the table's times, so they are skipped with a warning and the
/// first grid's history is whole.
#[test]
fn op2_transient_rows_off_the_tables_times_are_skipped_with_a_warning() {
    let mut w = Op2Writer::new(Vec::new(), false, 4);
    w.header("NX2019.2");
    w.begin_table("OVG1");
    for (k, time) in TIMES.into_iter().enumerate() {
        w.block(&table3(61, 10, 1, W::F(time), W::I(0), 0, 1, 8, "SHOCK"));
        let mut rows = Vec::new();
        let grids = if k == 0 { &GRIDS[..1] } else { &GRIDS[..] };
        for &grid in grids {
            real_row(grid, 1, values(grid, k), &mut rows);
        }
        w.block(&rows);
    }
    w.end_table();
    w.finish();
    let r = parse_bytes(&w.into_inner()).unwrap_or_else(|e| panic!("{e}"));
    let t = &r.transient[0];
    assert_eq!((t.quantity, &t.times[..]), ("VELOCITY", &TIMES[..]));
    let expected: Vec<f64> = (0..TIMES.len()).map(|k| value(10, 0, k)).collect();
    assert_eq!(t.point(10).unwrap().values[0], expected);
    assert!(
        r.warnings
            .iter()
            .any(|w| w.starts_with("OVG1: 3 transient block(s)")),
        "{:?}",
        r.warnings
    );
}
