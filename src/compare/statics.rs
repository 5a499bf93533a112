//! Sustained loads against a static FE run (SOL 101, NASTRAN-95 rigid format 1, MYSTRAN): the
//! deflection of the CG and of every named point, and the force along p, q, r of every isolator,
//! subcase k + 1 being the model's sustained load k (as the deck writes them). Each value is
//! judged relative to the largest of its kind in the same load and place — a point's largest
//! translation, the CG's largest rotation, the largest isolator force — so a component the load
//! leaves near zero is not a ratio of round-off; the floor is half a unit in the FE's last
//! printed digit on that scale.

use super::modes::print_floor;
use super::{FeFile, file_label};
use crate::error::Result;
use crate::model::Model;
use crate::nastran::deck::{CG_GRID, bush_id, celas2_id, point_grid};
use crate::nastran::results::FeResults;
use crate::shock::solve_sustained;
use serde::Serialize;

/// One static value, the model's and the FE's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StaticDelta {
    /// The sustained load.
    pub load: String,
    /// `deflection` (of the CG or a point, basic axes) or `force` (of an isolator, along p, q, r).
    pub quantity: &'static str,
    /// "cg", a point's name, or an isolator's.
    pub at: String,
    /// T1..R3, or p, q, r.
    pub component: &'static str,
    pub native: f64,
    pub fe: f64,
    /// The largest |native| of this kind in the same load and place.
    pub scale: f64,
    /// 100·(fe − native)/scale.
    pub delta_pct: f64,
    pub floor_pct: f64,
    pub fe_file: String,
}

/// Whether a file holds a static run: displacements or spring forces without eigenvalues.
pub fn is_static(results: &FeResults) -> bool {
    results.eigenvalues.is_empty()
        && (!results.element_forces.is_empty()
            || results
                .real_vectors
                .iter()
                .any(|v| v.quantity == "DISPLACEMENT"))
}

/// The deltas of every static file, and what the model asks that a file does not print.
pub fn compare_static(model: &Model, files: &[FeFile]) -> Result<(Vec<StaticDelta>, Vec<String>)> {
    let mut deltas = Vec::new();
    let mut missing = Vec::new();
    for file in files.iter().filter(|f| is_static(&f.results)) {
        let label = file_label(&file.path.display().to_string());
        let fe_file = file.path.display().to_string();
        for (k, load) in model.sustained.iter().enumerate() {
            let native = solve_sustained(model, load)?;
            let subcase = Some(k as u32 + 1);
            let mut group = Vec::new();
            // Deflections: the CG's six, each point's three translations.
            let grids = std::iter::once(CG_GRID)
                .chain((0..model.points.len()).map(point_grid))
                .zip(&native.points);
            for (grid, point) in grids {
                let fe = file
                    .results
                    .real_vectors
                    .iter()
                    .filter(|v| v.quantity == "DISPLACEMENT" && v.subcase == subcase)
                    .flat_map(|v| v.points.iter())
                    .find(|p| i64::from(p.grid) == grid)
                    .map(|p| p.values);
                let Some(fe) = fe else {
                    missing.push(format!(
                        "{label}: {}: no displacement of grid {grid} ({}) in subcase {}",
                        load.name,
                        point.point,
                        k + 1
                    ));
                    continue;
                };
                let n = point.displacement.len().min(6);
                let names = ["T1", "T2", "T3", "R1", "R2", "R3"];
                for range in [0..n.min(3), 3..n] {
                    group.extend(range.map(|c| {
                        (
                            "deflection",
                            point.point.clone(),
                            names[c],
                            point.displacement[c],
                            fe[c],
                        )
                    }));
                    push_group(&mut deltas, &mut group, &load.name, &fe_file);
                }
            }
            // Isolator forces along p, q, r.
            for (i, iso) in model.isolators.iter().enumerate() {
                let n = &native.isolators[i].force;
                for (a, (component, value)) in
                    [("p", n.p), ("q", n.q), ("r", n.r)].into_iter().enumerate()
                {
                    match spring_force(&file.results, subcase, i, a) {
                        Some(fe) => group.push(("force", iso.name.clone(), component, value, fe)),
                        None => missing.push(format!(
                            "{label}: {}: no spring force of isolator \"{}\" along {component} in subcase {}",
                            load.name,
                            iso.name,
                            k + 1
                        )),
                    }
                }
            }
            push_group(&mut deltas, &mut group, &load.name, &fe_file);
        }
    }
    Ok((deltas, missing))
}

/// The FE force of isolator `i` along axis `a` (0, 1, 2 = p, q, r): its CELAS2 (NASTRAN-95) or
/// its CBUSH's force along the element axis (the CBUSH's CID is the isolator's CORD2R).
fn spring_force(results: &FeResults, subcase: Option<u32>, i: usize, a: usize) -> Option<f64> {
    results
        .element_forces
        .iter()
        .filter(|f| f.subcase == subcase)
        .find_map(|f| {
            let (id, value) = match f.element_type {
                "CELAS2" => (celas2_id(i, a), 0),
                _ => (bush_id(i), a),
            };
            f.elements
                .iter()
                .find(|e| i64::from(e.element) == id)
                .and_then(|e| e.values.get(value).copied())
        })
}

type Entry = (&'static str, String, &'static str, f64, f64);

/// Turns a group of (quantity, at, component, native, fe) into deltas on the group's scale.
fn push_group(out: &mut Vec<StaticDelta>, group: &mut Vec<Entry>, load: &str, fe_file: &str) {
    let scale = group.iter().map(|e| e.3.abs()).fold(0.0, f64::max);
    for (quantity, at, component, native, fe) in group.drain(..) {
        let (delta_pct, floor_pct) = if scale > 0.0 {
            (
                100.0 * (fe - native) / scale,
                100.0 * print_floor(fe) * fe.abs() / scale,
            )
        } else {
            (if fe == 0.0 { 0.0 } else { f64::INFINITY }, 0.0)
        };
        out.push(StaticDelta {
            load: load.to_string(),
            quantity,
            at,
            component,
            native,
            fe,
            scale,
            delta_pct,
            floor_pct,
            fe_file: fe_file.to_string(),
        });
    }
}
