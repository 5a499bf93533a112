//! Every value pyNastran 1.4.1 reads from an OP2 (tests/pynastran_op2.py's JSON) looked up in
//! what isoverify read from the same file.

use isoverify::nastran::results::{Curve, FeResults};

pub fn curve<'a>(
    r: &'a FeResults,
    kind: &str,
    quantity: &str,
    grid: u32,
    component: u32,
) -> &'a Curve {
    r.curves
        .iter()
        .find(|c| {
            c.kind == kind && c.quantity == quantity && c.grid == grid && c.component == component
        })
        .unwrap_or_else(|| panic!("no {kind} {quantity} curve at {grid}/{component}"))
}

fn quantity_of(kind: &str) -> &'static str {
    match kind {
        "displacements" => "DISPLACEMENT",
        "velocities" => "VELOCITY",
        "accelerations" => "ACCELERATION",
        "eigenvectors" => "EIGENVECTOR",
        other => panic!("{other}"),
    }
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap()
}

/// The same number: serde_json's default float parsing may miss the last bit of a decimal.
fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 4.0 * f64::EPSILON * b.abs()
}

fn same_row(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| same(*x, *y))
}

/// Every value pyNastran reads from the file, looked up in ours. Returns how many were compared.
pub fn compare_with_pynastran(r: &FeResults, py: &serde_json::Value) -> usize {
    let mut compared = 0;
    for e in py["eigenvalues"].as_array().unwrap() {
        let ours = r
            .eigenvalues
            .iter()
            .find(|x| i64::from(x.mode) == e["mode"].as_i64().unwrap())
            .unwrap();
        assert!(
            same_row(
                &[ours.eigenvalue, ours.frequency_hz, ours.generalized_mass],
                &[num(&e["eigenvalue"]), num(&e["cycles"]), num(&e["mass"])]
            ),
            "{ours:?} {e}"
        );
        compared += 1;
    }
    for res in py["results"].as_array().unwrap() {
        let kind = res["kind"].as_str().unwrap();
        let (statistic, family) = kind.split_once('.').unwrap_or(("", kind));
        let quantity = quantity_of(family);
        let nodes: Vec<u32> = res["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| n.as_u64().unwrap() as u32)
            .collect();
        if nodes.contains(&0) {
            // pyNastran 1.4.1 reads MSC's OVGRMS2/OAGRMS2 (node rows despite the 2) as SORT2, and
            // gets node 0: its random-table bugs (#295, #518, #854). Checked in
            // `old_msc_random_tables` instead.
            continue;
        }
        let x: Vec<f64> = res["x"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap_or(f64::NAN))
            .collect();
        let re = res["re"].as_array().unwrap();
        let im = res.get("im").map(|v| v.as_array().unwrap());
        let subcase = res["subcase"].as_u64().unwrap() as u32;
        for (k, at) in x.iter().enumerate() {
            for (n, &grid) in nodes.iter().enumerate() {
                let value = |a: &[serde_json::Value], c: usize| num(&a[k][n][c]);
                let re_row: Vec<f64> = (0..6).map(|c| value(re, c)).collect();
                match (statistic, im) {
                    ("", None) if family == "eigenvectors" => {
                        let v = r
                            .eigenvectors
                            .iter()
                            .find(|v| f64::from(v.mode) == *at)
                            .unwrap();
                        let p = v.points.iter().find(|p| p.grid == grid).unwrap();
                        assert!(same_row(&p.values, &re_row), "mode {at} grid {grid}");
                    }
                    ("", None) => {
                        let v = r
                            .real_vectors
                            .iter()
                            .find(|v| v.quantity == quantity && v.subcase == Some(subcase))
                            .unwrap();
                        let p = v.points.iter().find(|p| p.grid == grid).unwrap();
                        assert!(same_row(&p.values, &re_row), "{p:?} {re_row:?}");
                    }
                    ("", Some(im)) => {
                        let v = r
                            .complex_vectors
                            .iter()
                            .find(|v| {
                                v.quantity == quantity
                                    && v.grid == grid
                                    && (v.frequency_hz.is_some_and(|f| same(f, *at))
                                        || v.mode.map(f64::from) == Some(*at))
                                    && (v.subcase.unwrap_or(0) == subcase)
                            })
                            .unwrap_or_else(|| {
                                panic!("{quantity} {grid} at {at} subcase {subcase}")
                            });
                        for (c, &pr) in re_row.iter().enumerate() {
                            let pi = value(im, c);
                            // pyNastran turns magnitude/phase into real/imaginary in f32.
                            let tol = 1e-6 * pr.hypot(pi) + 1e-30;
                            assert!(
                                (v.re[c] - pr).abs() <= tol && (v.im[c] - pi).abs() <= tol,
                                "{quantity} {grid} {at} c{c}: {:?} {:?} vs {pr} {pi}",
                                v.re,
                                v.im
                            );
                        }
                    }
                    (s, _) => {
                        let curve_kind = match s {
                            "psd" | "rms" | "no" => "PSDF",
                            "crm" => "CRMS",
                            "ato" => "AUTO",
                            other => panic!("{other}"),
                        };
                        for (c, &py) in re_row.iter().enumerate() {
                            let ours = curve(r, curve_kind, quantity, grid, c as u32 + 1);
                            let (a, b) = match s {
                                "rms" => ([ours.rms.unwrap(), 0.0], [py, 0.0]),
                                "no" => ([ours.zero_crossings_hz.unwrap(), 0.0], [py, 0.0]),
                                _ => (ours.points.get(k).unwrap(), [*at, py]),
                            };
                            assert!(same_row(&a, &b), "{s} {quantity} {grid} c{c}: {a:?} {b:?}");
                        }
                    }
                }
                compared += 1;
            }
        }
    }
    compared
}
