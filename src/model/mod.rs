//! The isolation-system model: a rigid body on resilient isolators, named response points on the
//! body, base excitations and the analysis frequency grid. [`Model::load`] reads a TOML file and
//! validates every section, so that a later stage never meets a model it cannot use.

mod builder;
mod excitation;
pub mod file;
mod frequencies;
pub mod schema;
mod shape;
mod shock;
mod units;

pub use excitation::{Asd, AsdUnit, Excitation, Extrapolation, MIL_STD_810G_JET, PROFILES};
pub use frequencies::{FrequencySpec, frequency_grid};
pub use shape::{Shape, ShapeKind};
pub use shock::{Pulse, PulseShape, Segment, Shock, SrsSpec, Sustained};
pub use units::{Length, Mass, Units};

use crate::error::{Error, Result};
use builder::Builder;
use nalgebra::{Matrix3, Vector3};
use schema::ModelFile;
use serde::Serialize;
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// Inertia at the CG in basic axes. `xy` is the product of inertia ∫xy dm; the tensor holds −xy.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Inertia {
    pub xx: f64,
    pub yy: f64,
    pub zz: f64,
    pub xy: f64,
    pub xz: f64,
    pub yz: f64,
}

impl Inertia {
    pub fn tensor(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.xx, -self.xy, -self.xz, //
            -self.xy, self.yy, -self.yz, //
            -self.xz, -self.yz, self.zz,
        )
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Body {
    pub mass: f64,
    pub cg: Vector3<f64>,
    pub inertia: Inertia,
    /// The solid the inertia was derived from, when the model gave one.
    #[serde(skip)]
    pub shape: Option<Shape>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Isolator {
    pub name: String,
    /// Elastic centre, basic axes.
    pub position: Vector3<f64>,
    /// Direction cosines λ: columns are the unit p (axial), q and r (radial) axes in basic axes.
    pub axes: Matrix3<f64>,
    /// kp, kq, kr.
    pub stiffness: [f64; 3],
    /// Rotational stiffness about p, q, r (torque per radian), zero where the model gives none.
    pub rotational: [f64; 3],
    /// Viscous dampers cp, cq, cr, if any.
    pub damping: Option<[f64; 3]>,
    /// Rated load along p, q, r (force), for margins.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rated_load: Option<[f64; 3]>,
    /// Allowed deflection (stroke) along p, q, r (length), for margins.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub allowed_deflection: Option<[f64; 3]>,
}

impl Isolator {
    /// Scales the rate along each chosen axis (p, q, r) by `factor`, and the rotational rate about
    /// that axis with it: one mount's rubber made stiffer or softer on that axis.
    pub fn scale_stiffness(&mut self, axes: [bool; 3], factor: f64) {
        for ((k, r), on) in self
            .stiffness
            .iter_mut()
            .zip(&mut self.rotational)
            .zip(axes)
        {
            if on {
                *k *= factor;
                *r *= factor;
            }
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Point {
    pub name: String,
    pub position: Vector3<f64>,
}

#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Damping {
    /// ζ, one value for every mode or one per mode (the last repeats for higher modes).
    pub modal_ratio: Option<Vec<f64>>,
    /// C = alpha·M + beta·K.
    pub rayleigh: Option<(f64, f64)>,
    /// Structural (hysteretic) damping G: K(1 + iG).
    pub structural: Option<f64>,
}

impl Damping {
    /// ζ of mode `index` (0-based) from the modal ratios, 0 where none are given.
    pub fn modal_ratio_of(&self, index: usize) -> f64 {
        match &self.modal_ratio {
            Some(z) => z[index.min(z.len() - 1)],
            None => 0.0,
        }
    }

    /// The damping law of mode `index` (0-based) at ω (rad/s), as a ratio of critical:
    /// ζ(ω) = ζ_r + α/(2ω) + βω/2, the modal ratio plus the Rayleigh part (proportional damping
    /// is diagonal in the modes). A rigid-body mode (ω = 0) keeps ζ_r alone.
    pub fn zeta_at(&self, index: usize, omega: f64) -> f64 {
        let (alpha, beta) = self.rayleigh.unwrap_or((0.0, 0.0));
        let rayleigh = if omega > 0.0 {
            alpha / (2.0 * omega) + beta * omega / 2.0
        } else {
            0.0
        };
        self.modal_ratio_of(index) + rayleigh
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RmsRule {
    /// Trapezoid rule over the analysis frequencies (Nastran's default, the paper's rule).
    Trapezoid,
    /// Exact integral of the PSD interpolated log-log between analysis frequencies
    /// (Nastran's PARAM,RMSINT,LOGLOG).
    Loglog,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Model {
    pub title: String,
    pub units: Units,
    pub body: Body,
    pub damping: Damping,
    pub isolators: Vec<Isolator>,
    pub points: Vec<Point>,
    pub excitations: Vec<Excitation>,
    /// Base acceleration pulses (`[[shock]]`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub shocks: Vec<Shock>,
    /// Sustained load factors on the body (`[[sustained]]`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub sustained: Vec<Sustained>,
    pub frequencies: Vec<FrequencySpec>,
    pub rms_rule: RmsRule,
    /// The `[uncertainty]` section as written, checked for unknown keys; `isoverify
    /// uncertainty` validates the rest.
    #[serde(skip)]
    pub uncertainty: Option<schema::uncertainty::UncertaintyFile>,
    /// Where the model came from, for provenance.
    pub source: Source,
    /// The numbering of the deck the model was imported from, which pairs that deck's FE output
    /// with the native solution; None for a model written by hand.
    pub numbering: Option<Numbering>,
}

/// An imported deck's ids: the body's grids, each isolator's grids, each point's grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Numbering {
    pub deck: String,
    pub sha256: String,
    pub grids: Vec<NumberedGrid>,
    pub isolators: Vec<NumberedIsolator>,
    pub points: Vec<NumberedPoint>,
    /// The deck's PARAM,WTMASS (1 without one).
    #[serde(skip_serializing_if = "is_one")]
    pub wtmass: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grdpnt: Option<u32>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub gpwg: Vec<GpwgPrint>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub requested: Option<Requested>,
    /// Where a solver's eigen solution of the deck departs from the QRG ([`deviations`]).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub solution_deviations: Vec<String>,
}

fn is_one(v: &f64) -> bool {
    *v == 1.0
}

/// The README "Known solver deviations" entries a check can name: where a solver's print or
/// solution departs from the QRG, each with the test run that shows it.
pub mod deviations {
    /// MYSTRAN 18's GPWG takes a CONM2's own I21/I31/I32 with the sign opposite to the QRG's
    /// (its eigen solution uses the QRG's).
    pub const MYSTRAN_GPWG_CONM2_PRODUCTS: &str = "mystran-gpwg-conm2-products";
    /// A GPWG leaves scalar masses (CMASS) out (MYSTRAN 18 measured; MSC/NX per their manuals).
    pub const GPWG_LEAVES_OUT_CMASS: &str = "gpwg-leaves-out-cmass";
    /// A GPWG sums the whole model: masses on fully constrained grids (and a large-mass base) too.
    pub const GPWG_COUNTS_GROUND_MASS: &str = "gpwg-counts-ground-mass";
    /// MYSTRAN 18's eigen solution of a CONM2 with an offset or CID ≠ 0 departs from the QRG by
    /// 0.1–0.6 % in frequency (SPEC §10).
    pub const MYSTRAN_CONM2_OFFSET: &str = "mystran-conm2-offset";
    /// MYSTRAN 18 puts a CMASS1/CMASS2 mass on component 1 of its grid whatever C1 says, and of
    /// several on one grid only the first counts.
    pub const MYSTRAN_CMASS_COMPONENT_1: &str = "mystran-cmass-component-1";

    /// The solution deviations of a solver ("mystran-…" entries are MYSTRAN's).
    pub fn of_solver<'a>(entries: &'a [String], solver: &str) -> Vec<&'a str> {
        entries
            .iter()
            .map(String::as_str)
            .filter(|e| e.strip_prefix(solver).is_some_and(|r| r.starts_with('-')))
            .collect()
    }
}

/// What a solver's grid point weight generator prints for the deck (deck units, before WTMASS).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GpwgPrint {
    pub solver: GpwgSolver,
    pub mass: f64,
    pub cg: Vector3<f64>,
    pub inertia: Inertia,
    /// Catalogue entries (README "Known solver deviations") that make it depart from the body.
    pub deviations: Vec<String>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum GpwgSolver {
    Mystran,
    /// MSC and NX Nastran.
    Nastran,
}

impl GpwgSolver {
    pub fn name(self) -> &'static str {
        match self {
            GpwgSolver::Mystran => "mystran",
            GpwgSolver::Nastran => "nastran",
        }
    }
}

/// What the deck's run was asked for: they change no physics, but tell a result never requested
/// from one missing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Requested {
    pub modes: Option<u32>,
    pub range_hz: Option<[f64; 2]>,
    pub outputs: Vec<String>,
}

/// A grid of the rigid body: its position and the axes (columns, basic) its output is printed in.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NumberedGrid {
    pub id: u32,
    pub position: Vector3<f64>,
    pub axes: Matrix3<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NumberedIsolator {
    pub name: String,
    pub body_grid: u32,
    pub ground_grid: Option<u32>,
    pub elements: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NumberedPoint {
    pub name: String,
    pub grid: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Source {
    pub path: PathBuf,
    /// sha256 of the model file's bytes, lower-case hex.
    pub sha256: String,
    /// The files the model names (CSV tables), as written: relative to the model's directory.
    #[serde(skip)]
    pub inputs: Vec<String>,
}

/// sha256 of bytes as lower-case hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

impl Model {
    /// Reads and validates a model file.
    pub fn load(path: &Path) -> Result<Model> {
        let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        let text = String::from_utf8(bytes.clone())
            .map_err(|e| Error::model(path, "(file)", format!("not UTF-8 text: {e}")))?;
        Self::from_toml(&text, path, sha256_hex(&bytes))
    }

    /// Parses and validates model text; `path` names the file in messages and anchors relative
    /// paths (CSV files).
    pub fn from_toml(text: &str, path: &Path, sha256: String) -> Result<Model> {
        let raw: ModelFile = toml::from_str(text).map_err(|e| toml_error(path, text, &e))?;
        Builder {
            file: path,
            inputs: Default::default(),
        }
        .build(raw, sha256)
    }

    /// Names of all response points: "cg" first, then the named points.
    pub fn response_point_names(&self) -> Vec<&str> {
        std::iter::once("cg")
            .chain(self.points.iter().map(|p| p.name.as_str()))
            .collect()
    }
}

fn toml_error(path: &Path, text: &str, e: &toml::de::Error) -> Error {
    // toml's message names the line, the column and the key but not the table the key sits in;
    // add the nearest table header above the error.
    let message = e.to_string();
    let mut key = match message.lines().next() {
        Some(first) if first.starts_with("TOML parse error at") => {
            first.trim_start_matches("TOML parse error at ").to_string()
        }
        _ => "(syntax)".to_string(),
    };
    if let Some(span) = e.span() {
        let before = text.get(..span.start).unwrap_or(text);
        if let Some(header) = before
            .lines()
            .rev()
            .map(str::trim)
            .find(|l| l.starts_with('['))
        {
            key = format!("{key} (in {header})");
        }
    }
    let body: Vec<&str> = message.lines().skip(1).collect();
    Error::model(path, key, body.join("\n").trim().to_string())
}
