//! The deck numbering a model may carry: which Nastran grid stands for which isolator and point.

use super::Builder;
use crate::error::Result;
use crate::model::schema::NumberingFile;
use crate::model::*;

impl Builder<'_> {
    /// The deck numbering: every isolator and point it names must be the model's, and a grid's
    /// axes must be orthonormal.
    pub(super) fn numbering(
        &self,
        n: NumberingFile,
        isolators: &[Isolator],
        points: &[Point],
    ) -> Result<Numbering> {
        let mut grids = Vec::new();
        for g in &n.grid {
            let key = format!("numbering.grid.{}", g.id);
            let position = self.vector(&format!("{key}.position"), g.position)?;
            let axes = match g.axes {
                None => Matrix3::identity(),
                Some(rows) => {
                    let columns = rows.map(Vector3::from);
                    let axes = Matrix3::from_columns(&columns);
                    let error = (axes.transpose() * axes - Matrix3::identity()).amax();
                    if error.is_nan() || error > 1e-9 {
                        return Err(self.err(
                            format!("{key}.axes"),
                            format!("expected three orthonormal axes; |AᵀA − I| = {error:.3e}"),
                        ));
                    }
                    axes
                }
            };
            grids.push(NumberedGrid {
                id: g.id,
                position,
                axes,
            });
        }
        for i in &n.isolator {
            if !isolators.iter().any(|m| m.name == i.name) {
                return Err(self.err(
                    "numbering.isolator.name",
                    format!("\"{}\" is not an isolator of the model", i.name),
                ));
            }
        }
        for p in &n.point {
            if !points.iter().any(|m| m.name == p.name) {
                return Err(self.err(
                    "numbering.point.name",
                    format!("\"{}\" is not a point of the model", p.name),
                ));
            }
        }
        let wtmass = n.wtmass.unwrap_or(1.0);
        if !(wtmass > 0.0 && wtmass.is_finite()) {
            return Err(self.err("numbering.wtmass", format!("expected > 0, found {wtmass}")));
        }
        let mut gpwg = Vec::new();
        for g in n.gpwg {
            let solver = match g.solver.as_str() {
                "mystran" => GpwgSolver::Mystran,
                "nastran" => GpwgSolver::Nastran,
                other => {
                    return Err(self.err(
                        "numbering.gpwg.solver",
                        format!("expected \"mystran\" or \"nastran\", found \"{other}\""),
                    ));
                }
            };
            let i = g.inertia;
            gpwg.push(GpwgPrint {
                solver,
                mass: g.mass,
                cg: self.vector("numbering.gpwg.cg", g.cg)?,
                inertia: Inertia {
                    xx: i.xx,
                    yy: i.yy,
                    zz: i.zz,
                    xy: i.xy,
                    xz: i.xz,
                    yz: i.yz,
                },
                deviations: g.deviations,
            });
        }
        let requested = n.requested.map(|r| Requested {
            modes: r.modes,
            range_hz: r.range,
            outputs: r.outputs,
        });
        Ok(Numbering {
            grdpnt: n.grdpnt,
            solution_deviations: n.solution_deviations,
            wtmass,
            gpwg,
            requested,
            deck: n.deck,
            sha256: n.sha256,
            grids,
            isolators: n
                .isolator
                .into_iter()
                .map(|i| NumberedIsolator {
                    name: i.name,
                    body_grid: i.body_grid,
                    ground_grid: i.ground_grid,
                    elements: i.elements,
                })
                .collect(),
            points: n
                .point
                .into_iter()
                .map(|p| NumberedPoint {
                    name: p.name,
                    grid: p.grid,
                })
                .collect(),
        })
    }
}
