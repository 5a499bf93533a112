//! The ids every dialect gives the model's grids, coordinate systems, elements and sets (the
//! table in `mod.rs`).

use super::*;

pub(super) const MAX_PER_KIND: usize = 99;
pub const CG_GRID: i64 = 1;
pub const BASE_MASTER_GRID: i64 = 400;
pub(super) const DRIVE_CORD: i64 = 400;
pub(super) const BODY_CONM2: i64 = 1;
pub(super) const LARGE_CONM2: i64 = 2;
pub(super) const BODY_RBE2: i64 = 3;
pub(super) const BASE_RBE2: i64 = 4;
pub const SPC_SET: i64 = 1;
pub const METHOD_SET: i64 = 10;
pub const FREQUENCY_SET: i64 = 20;
pub const DLOAD_SET: i64 = 30;
pub(super) const EXCITE_SET: i64 = 31;
pub(super) const LOAD_TABLE: i64 = 32;
pub const SDAMPING_SET: i64 = 40;
pub const RANDOM_SET: i64 = 50;
pub(super) const PSD_TABLE: i64 = 51;
pub(super) const SUSTAINED_LOAD_SET: i64 = 101;
pub const TSTEP_SET: i64 = 60;
pub(super) const PULSE_TABLE: i64 = 61;
/// NASTRAN-95's transfer functions that carry the isolators' dampers (TFL).
pub const TF_SET: i64 = 70;

/// Isolator `i` (0-based, model order) → its ids.
pub fn body_grid(i: usize) -> i64 {
    101 + i as i64
}
pub fn base_grid(i: usize) -> i64 {
    201 + i as i64
}
pub fn isolator_cord(i: usize) -> i64 {
    1 + i as i64
}
pub fn bush_id(i: usize) -> i64 {
    101 + i as i64
}
/// Spring (CELAS2) of isolator `i` on component `a` (0, 1, 2 along p, q, r; 3, 4, 5 about them).
pub fn celas2_id(i: usize, a: usize) -> i64 {
    1000 + 10 * (i as i64 + 1) + a as i64 + 1
}
/// Named point `j` (0-based) → its grid.
pub fn point_grid(j: usize) -> i64 {
    301 + j as i64
}

/// The grid a response point ("cg" or a point name) is written on.
pub fn response_grid(model: &Model, point: &str) -> Option<i64> {
    if point == "cg" {
        return Some(CG_GRID);
    }
    model
        .points
        .iter()
        .position(|p| p.name == point)
        .map(point_grid)
}

/// CG grid then the named points: the grids every deck asks responses for.
pub(super) fn response_grids(model: &Model) -> Vec<i64> {
    std::iter::once(CG_GRID)
        .chain((0..model.points.len()).map(point_grid))
        .collect()
}
