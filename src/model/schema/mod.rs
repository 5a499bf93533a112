//! The model file as written by the user, the studies' sections included: every table refuses
//! unknown keys, so a misspelt key is an error naming the key rather than a silently ignored
//! setting, and every key has a type here. Conversion into the validated
//! [`crate::model::Model`] happens in `model/mod.rs`; the optimisation and uncertainty
//! studies validate their sections from [`optimise`] and [`uncertainty`]. This module depends
//! on no study.

pub mod optimise;
pub mod uncertainty;

use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelFile {
    pub title: String,
    /// Free text about the job (the GUI's job description): accepted and kept in the file, read
    /// by no calculation.
    #[serde(default)]
    #[allow(dead_code)]
    pub description: Option<String>,
    pub units: UnitsFile,
    pub body: BodyFile,
    #[serde(default)]
    pub damping: Option<DampingFile>,
    #[serde(default)]
    pub isolator: Vec<IsolatorFile>,
    /// CSV file with further isolators, relative to the model file.
    #[serde(default)]
    pub isolators: Option<String>,
    #[serde(default)]
    pub point: Vec<PointFile>,
    #[serde(default)]
    pub excitation: Vec<ExcitationFile>,
    #[serde(default)]
    pub shock: Vec<ShockFile>,
    #[serde(default)]
    pub sustained: Vec<SustainedFile>,
    #[serde(default)]
    pub frequencies: Option<OneOrMany<FrequenciesFile>>,
    #[serde(default)]
    pub random: Option<RandomFile>,
    /// The numbering of the deck the model was imported from.
    #[serde(default)]
    pub numbering: Option<NumberingFile>,
    /// Checked here so a misspelt key fails `Model::load`; read by the optimisation study.
    #[serde(default, rename = "optimise")]
    pub _optimise: Option<optimise::OptimiseFile>,
    /// Checked for unknown keys here; validated and used by `isoverify uncertainty`.
    #[serde(default)]
    pub uncertainty: Option<uncertainty::UncertaintyFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitsFile {
    pub length: String,
    pub mass: String,
    pub time: String,
    #[serde(default)]
    pub gravity: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyFile {
    pub mass: f64,
    pub cg: CgFile,
    #[serde(default)]
    pub inertia: Option<InertiaFile>,
    #[serde(default)]
    pub shape: Option<ShapeFile>,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum CgFile {
    At([f64; 3]),
    Named(String),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InertiaFile {
    pub xx: f64,
    pub yy: f64,
    pub zz: f64,
    #[serde(default)]
    pub xy: f64,
    #[serde(default)]
    pub xz: f64,
    #[serde(default)]
    pub yz: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeFile {
    pub kind: String,
    #[serde(default)]
    pub dimensions: Vec<f64>,
    #[serde(default)]
    pub origin: Option<[f64; 3]>,
    /// Axis of an axisymmetric shape or of a pyramid's height: "x", "y" or "z" (default).
    #[serde(default)]
    pub axis: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DampingFile {
    #[serde(default)]
    pub modal_ratio: Option<OneOrMany<f64>>,
    #[serde(default)]
    pub rayleigh: Option<RayleighFile>,
    #[serde(default)]
    pub structural: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RayleighFile {
    pub alpha: f64,
    pub beta: f64,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(untagged)]
pub enum OneOrMany<T> {
    One(T),
    Many(Vec<T>),
}

impl<T> OneOrMany<T> {
    pub fn into_vec(self) -> Vec<T> {
        match self {
            OneOrMany::One(v) => vec![v],
            OneOrMany::Many(v) => v,
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IsolatorFile {
    pub name: String,
    /// Elastic centre in basic axes; or give `natural` instead.
    #[serde(default)]
    pub position: Option<[f64; 3]>,
    /// Elastic centre in the shape's natural coordinates [ξ, η, ζ]: −1 and +1 are the faces of
    /// the shape's bounding box along x, y and z (beyond ±1 for a bracket outside it).
    #[serde(default)]
    pub natural: Option<[f64; 3]>,
    pub axial: [f64; 3],
    #[serde(default)]
    pub radial: Option<[f64; 3]>,
    pub stiffness: StiffnessFile,
    #[serde(default)]
    pub damping: Option<PqrFile>,
    /// The isolator's rated load along p, q, r (force units of the model), for margins.
    #[serde(default)]
    pub rated_load: Option<PqrFile>,
    /// The stroke the isolator allows along p, q, r (length units of the model), for margins.
    #[serde(default)]
    pub allowed_deflection: Option<PqrFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StiffnessFile {
    #[serde(default)]
    pub axial: Option<f64>,
    #[serde(default)]
    pub radial: Option<f64>,
    #[serde(default)]
    pub p: Option<f64>,
    #[serde(default)]
    pub q: Option<f64>,
    #[serde(default)]
    pub r: Option<f64>,
    /// Rotational stiffness about p, q and r (torque per radian; CBUSH K4–K6).
    #[serde(default)]
    pub rp: Option<f64>,
    #[serde(default)]
    pub rq: Option<f64>,
    #[serde(default)]
    pub rr: Option<f64>,
}

/// One value per isolator axis p, q, r (dampers, rated loads, allowed deflections).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PqrFile {
    pub p: f64,
    pub q: f64,
    pub r: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointFile {
    pub name: String,
    pub position: [f64; 3],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExcitationFile {
    pub name: String,
    pub direction: [f64; 3],
    pub asd: AsdFile,
    #[serde(default)]
    pub duration_s: Option<f64>,
}

/// A base acceleration pulse along a direction (SPEC §16).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShockFile {
    pub name: String,
    pub direction: [f64; 3],
    pub pulse: PulseFile,
    /// Response time after t = 0 (default: the pulse plus ten periods of mode 1).
    #[serde(default)]
    pub window_s: Option<f64>,
    #[serde(default)]
    pub srs: Option<SrsFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PulseFile {
    /// "half-sine", "terminal-peak-sawtooth", "initial-peak-sawtooth", "trapezoid" or "table".
    pub shape: String,
    #[serde(default)]
    pub peak: Option<f64>,
    /// "g" (default) or "accel" (length/time² in the model's units).
    #[serde(default)]
    pub unit: Option<String>,
    #[serde(default)]
    pub duration_ms: Option<f64>,
    /// Trapezoid: the rise and the fall inside `duration_ms`.
    #[serde(default)]
    pub rise_ms: Option<f64>,
    #[serde(default)]
    pub fall_ms: Option<f64>,
    /// Table: CSV of time in s and acceleration in `unit`, relative to the model file.
    #[serde(default)]
    pub file: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SrsFile {
    #[serde(default)]
    pub q: Option<f64>,
    #[serde(default)]
    pub octave_fraction: Option<u32>,
    #[serde(default)]
    pub min_hz: Option<f64>,
    #[serde(default)]
    pub max_hz: Option<f64>,
}

/// A sustained load factor on the body (crash safety).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SustainedFile {
    pub name: String,
    pub acceleration: LoadFactorFile,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadFactorFile {
    /// "g" (default) or "accel".
    #[serde(default)]
    pub unit: Option<String>,
    /// The inertia load on the body along the model's x, y, z.
    pub value: [f64; 3],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AsdFile {
    /// "g2/Hz" (default) or "accel2/Hz": (length/time²)²/Hz in the model's units.
    #[serde(default)]
    pub unit: Option<String>,
    #[serde(default)]
    pub points: Option<Vec<[f64; 2]>>,
    #[serde(default)]
    pub csv: Option<String>,
    #[serde(default)]
    pub profile: Option<String>,
    /// What to do outside the table: "error" (default), "hold" (constant end level) or "slope"
    /// (continue the end segment's log-log slope).
    #[serde(default)]
    pub extrapolate: Option<String>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct FrequenciesFile {
    #[serde(default)]
    pub spacing: Option<String>,
    #[serde(default)]
    pub start: Option<f64>,
    #[serde(default)]
    pub stop: Option<f64>,
    #[serde(default)]
    pub step: Option<f64>,
    #[serde(default)]
    pub points: Option<u32>,
    #[serde(default)]
    pub list: Option<Vec<f64>>,
    /// Modal spacing: fractional half-width of the cluster around each mode (FREQ4 FSPD).
    #[serde(default)]
    pub spread: Option<f64>,
    /// Modal spacing: points in each cluster (FREQ4 NFM; an even count is raised by one, as
    /// Nastran does, so that the mode itself is a line).
    #[serde(default)]
    pub points_per_mode: Option<u32>,
    /// Fractions spacing: the multiples of each natural frequency (FREQ5 FRi).
    #[serde(default)]
    pub fractions: Option<Vec<f64>>,
    /// Between-modes spacing: > 1 draws the values towards each subrange's ends (FREQ3 CLUSTER).
    #[serde(default)]
    pub cluster: Option<f64>,
    /// Between-modes spacing: "linear" (default) or "log" (FREQ3 TYPE).
    #[serde(default)]
    pub scale: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomFile {
    /// "trapezoid" (default, Nastran's and the paper's rule) or "loglog" (PARAM,RMSINT,LOGLOG).
    #[serde(default)]
    pub rms_rule: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NumberingFile {
    /// The deck the model was imported from, as given to `import`.
    pub deck: String,
    pub sha256: String,
    /// The grids of the rigid body, with the axes their displacements are printed in.
    #[serde(default)]
    pub grid: Vec<NumberedGridFile>,
    #[serde(default)]
    pub isolator: Vec<NumberedIsolatorFile>,
    #[serde(default)]
    pub point: Vec<NumberedPointFile>,
    /// PARAM,WTMASS of the deck (default 1): a GPWG prints the mass before it.
    #[serde(default)]
    pub wtmass: Option<f64>,
    /// PARAM,GRDPNT of the deck: a GPWG print about this grid is the deck's (one about another
    /// is of a deck the harness wrote from the model).
    #[serde(default)]
    pub grdpnt: Option<u32>,
    /// What a solver's grid point weight generator prints for the deck where that departs from
    /// the body divided by WTMASS.
    #[serde(default)]
    pub gpwg: Vec<GpwgFile>,
    /// What the deck's run was asked for (EIGR/EIGRL, output requests).
    #[serde(default)]
    pub requested: Option<RequestedFile>,
    /// README "Known solver deviations" entries by which a solver's eigen solution of the deck
    /// departs from the QRG.
    #[serde(default)]
    pub solution_deviations: Vec<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GpwgFile {
    /// "mystran" or "nastran" (MSC/NX).
    pub solver: String,
    pub mass: f64,
    /// The CG in basic.
    pub cg: [f64; 3],
    /// About the CG, as the body's inertia is written (xy = ∫xy dm).
    pub inertia: InertiaFile,
    /// README "Known solver deviations": why the print departs from the solution.
    #[serde(default)]
    pub deviations: Vec<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RequestedFile {
    /// The eigenvalue method's number of roots (EIGR ND, EIGRL ND).
    #[serde(default)]
    pub modes: Option<u32>,
    /// Its frequency range in Hz (EIGR F1, F2; EIGRL V1, V2).
    #[serde(default)]
    pub range: Option<[f64; 2]>,
    /// The case control's output requests as written, e.g. "DISPLACEMENT(PRINT) = 11".
    #[serde(default)]
    pub outputs: Vec<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NumberedGridFile {
    pub id: u32,
    pub position: [f64; 3],
    /// The x, y, z axes of the grid's displacement system in basic axes (default: basic).
    #[serde(default)]
    pub axes: Option<[[f64; 3]; 3]>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NumberedIsolatorFile {
    pub name: String,
    pub body_grid: u32,
    /// Absent when the deck grounds the isolator directly (a blank G2).
    #[serde(default)]
    pub ground_grid: Option<u32>,
    /// The deck's elements that make up the isolator, e.g. "CBUSH 7".
    #[serde(default)]
    pub elements: Vec<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NumberedPointFile {
    pub name: String,
    pub grid: u32,
}
