//! What the comparison needs from parsed FE files: mode frequencies and CG shapes (fitted from
//! the body's RBE2 grids when the CG grid is not printed), and mass properties.

use super::modes::FeMode;
use super::{Check, MassProperties};
use crate::error::{Error, Result};
use crate::model::deviations::MYSTRAN_GPWG_CONM2_PRODUCTS;
use crate::model::{GpwgSolver, Model, sha256_hex};
use crate::nastran::deck::{CG_GRID, body_grid, point_grid};
use crate::nastran::results::{
    FeResults, GridPointWeight, ParseOptions, PointTable, PointValues, Solver, parse_file,
};
use crate::solve::rigid_transfer;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// A parsed FE file with its provenance.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FeFile {
    pub path: PathBuf,
    pub sha256: String,
    pub solver: Solver,
    pub version: Option<String>,
    pub run_date: Option<String>,
    /// The model's excitation a random run belongs to, when known (from a case manifest).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub excitation: Option<String>,
    /// The model's shock a transient run belongs to, when known (from a case manifest).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shock: Option<String>,
    #[serde(skip)]
    pub results: FeResults,
}

impl FeFile {
    /// Reads and parses a file; a file whose output shows the run stopped is refused.
    pub fn load(path: &Path) -> Result<FeFile> {
        let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        let results = parse_file(path, &ParseOptions::default())?;
        if let Some(why) = &results.stopped {
            return Err(Error::Parse {
                file: path.to_path_buf(),
                message: format!("the solver stopped: {why}"),
            });
        }
        Ok(FeFile {
            path: path.to_path_buf(),
            sha256: sha256_hex(&bytes),
            solver: results.solver,
            version: results.version.clone(),
            run_date: results.run_date.clone(),
            excitation: None,
            shock: None,
            results,
        })
    }
}

/// The FE modes of one file, with CG shapes where it prints eigenvectors. A model imported from a
/// deck fits the CG motion to that deck's body grids (its numbering); any other model reads it
/// from `cg_grid` or fits it to the harness's numbering.
pub fn fe_modes(
    model: &Model,
    file: &FeFile,
    cg_grid: u32,
    warnings: &mut Vec<String>,
) -> Vec<FeMode> {
    let mut fitted = false;
    let modes = file
        .results
        .eigenvalues
        .iter()
        .map(|e| {
            let shape = file
                .results
                .eigenvectors
                .iter()
                .find(|ev| ev.mode == e.mode)
                .and_then(|vector| {
                    let cg = &model.body.cg;
                    // The imported deck's own grids first; a deck the harness wrote from the
                    // model prints none of them and has its CG grid.
                    let deck = imported_grids(model);
                    if let Some(x) = fit_rigid_motion(&deck, cg, &vector.points) {
                        return Some(x);
                    }
                    match vector.points.iter().find(|p| p.grid == cg_grid) {
                        Some(p) => Some(p.values),
                        None => {
                            fitted = true;
                            let grids = harness_grids(model, file.solver);
                            fit_rigid_motion(&grids, cg, &vector.points)
                        }
                    }
                });
            FeMode {
                mode: e.mode as usize,
                frequency_hz: e.frequency_hz,
                shape,
                generalized_mass: Some(e.generalized_mass),
            }
        })
        .collect();
    if fitted {
        warnings.push(format!(
            "{}: grid {cg_grid} is not in the eigenvector output; the CG motion was fitted (least squares) to the body's RBE2 grids",
            file.path.display()
        ));
    }
    modes
}

/// A grid rigidly tied to the CG: id, position, and the axes its output is printed in.
type BodyGrid = (u32, Vector3<f64>, Matrix3<f64>);

/// The body grids of the deck the model was imported from (none for a model written by hand).
fn imported_grids(model: &Model) -> Vec<BodyGrid> {
    model.numbering.as_ref().map_or(Vec::new(), |n| {
        n.grids.iter().map(|g| (g.id, g.position, g.axes)).collect()
    })
}

/// The grids the harness's decks tie rigidly to the CG: isolator body grids, named points, the
/// CG grid.
fn harness_grids(model: &Model, solver: Solver) -> Vec<BodyGrid> {
    let mut known: Vec<BodyGrid> = model
        .isolators
        .iter()
        .enumerate()
        .map(|(i, iso)| {
            // NASTRAN-95's body grids carry the isolator's CORD2R as their output system.
            let axes = if solver == Solver::Nastran95 {
                iso.axes
            } else {
                Matrix3::identity()
            };
            (body_grid(i) as u32, iso.position, axes)
        })
        .collect();
    known.extend(
        model
            .points
            .iter()
            .enumerate()
            .map(|(j, p)| (point_grid(j) as u32, p.position, Matrix3::identity())),
    );
    known.push((CG_GRID as u32, model.body.cg, Matrix3::identity()));
    known
}

/// Least-squares CG motion X from the six components of the body grids the file prints: each
/// grid moves by [B; 0 I]·X. None unless at least two of `known` are printed.
fn fit_rigid_motion(
    known: &[BodyGrid],
    cg: &Vector3<f64>,
    points: &PointTable,
) -> Option<[f64; 6]> {
    let rows: Vec<(PointValues, &BodyGrid)> = points
        .iter()
        .filter_map(|p| known.iter().find(|k| k.0 == p.grid).map(|k| (p, k)))
        .collect();
    // One grid is enough: its rotations are the body's, its translations then give the CG's
    // (a body that is one grid carrying the CONM2 and the CBUSH).
    if rows.is_empty() {
        return None;
    }
    let n = rows.len() * 6;
    let mut a = DMatrix::zeros(n, 6);
    let mut b = DVector::zeros(n);
    for (r, (p, (_, position, axes))) in rows.iter().enumerate() {
        // Values are in the grid's output axes: basic = axes · values.
        let t = axes * Vector3::new(p.values[0], p.values[1], p.values[2]);
        let rot = axes * Vector3::new(p.values[3], p.values[4], p.values[5]);
        let transfer = rigid_transfer(position, cg);
        for k in 0..3 {
            for c in 0..6 {
                a[(6 * r + k, c)] = transfer[(k, c)];
            }
            a[(6 * r + 3 + k, 3 + k)] = 1.0;
            b[6 * r + k] = t[k];
            b[6 * r + 3 + k] = rot[k];
        }
    }
    let x = a.svd(true, true).solve(&b, 1e-12).ok()?;
    Some(std::array::from_fn(|i| x[i]))
}

/// The GPWG print against what that solver's GPWG prints for the deck it ran. A print about the
/// imported deck's own GRDPNT is that deck's: its recorded print (`numbering.gpwg`: MYSTRAN's
/// CONM2 products, masses on ground, scalar masses left out), else the body divided by WTMASS —
/// a GPWG prints the mass before WTMASS. Any other print is of a deck the harness wrote: one
/// CONM2 at the CG, whose products MYSTRAN 18 prints with the opposite sign (README "Known
/// solver deviations").
pub fn mass_properties(model: &Model, file: &FeFile, g: &GridPointWeight) -> MassProperties {
    let b = &model.body;
    let kind = match file.solver {
        Solver::Mystran => Some(GpwgSolver::Mystran),
        Solver::Msc | Solver::Nx | Solver::Simcenter => Some(GpwgSolver::Nastran),
        // NASTRAN-95 has no recorded print; an unknown program is held to the QRG's definition.
        Solver::Nastran95 | Solver::Unknown => None,
    };
    let deck = model
        .numbering
        .as_ref()
        .filter(|n| n.grdpnt.is_some() && n.grdpnt == Some(g.reference_point.unwrap_or(0)));
    let recorded = deck.and_then(|n| n.gpwg.iter().find(|p| Some(p.solver) == kind));
    let (expected_mass, expected, deviations) = match (deck, recorded) {
        (_, Some(p)) => (p.mass, p.inertia.tensor(), p.deviations.clone()),
        (Some(n), None) => (b.mass / n.wtmass, b.inertia.tensor() / n.wtmass, Vec::new()),
        (None, None) => {
            let mut tensor = b.inertia.tensor();
            let mut deviations = Vec::new();
            let products = Matrix3::from_fn(|r, c| if r == c { 0.0 } else { tensor[(r, c)] });
            if kind == Some(GpwgSolver::Mystran) && products.amax() > 0.0 {
                tensor -= products * 2.0;
                deviations.push(MYSTRAN_GPWG_CONM2_PRODUCTS.to_string());
            }
            (b.mass, tensor, deviations)
        }
    };
    let n = b.inertia.tensor();
    MassProperties {
        fe_file: file.path.display().to_string(),
        native_mass: b.mass,
        fe_mass: g.mass,
        fe_cg: g.cg,
        native_inertia: std::array::from_fn(|r| std::array::from_fn(|c| n[(r, c)])),
        fe_inertia: g.inertia_cg,
        expected_mass,
        expected_inertia: std::array::from_fn(|r| std::array::from_fn(|c| expected[(r, c)])),
        deviations,
    }
}

/// A solver whose eigen solution of the model's deck departs from the QRG (a known deviation the
/// import recorded): its failing mode checks name the deviation, and a warning says so. They
/// still fail — the solver did not solve the deck the QRG defines.
pub fn name_solution_deviations(
    model: &Model,
    file: &FeFile,
    checks: &mut [Check],
    warnings: &mut Vec<String>,
) {
    let solver = match file.solver {
        Solver::Mystran => "mystran",
        _ => return,
    };
    let Some(n) = &model.numbering else { return };
    let entries = crate::model::deviations::of_solver(&n.solution_deviations, solver);
    if entries.is_empty() {
        return;
    }
    let named = entries.join(", ");
    for c in checks.iter_mut().filter(|c| !c.pass) {
        c.deviation = Some(named.clone());
    }
    warnings.push(format!(
        "{}: {} solves this deck's mass differently from the QRG ({named}, README \"Known solver deviations\"); its mode checks are against the QRG and a failure is that deviation",
        file.path.display(),
        file.solver
    ));
}

/// Reads several FE files, naming the one that fails.
pub fn load_files(paths: &[PathBuf]) -> Result<Vec<FeFile>> {
    paths.iter().map(|p| FeFile::load(p)).collect()
}
