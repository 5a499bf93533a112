//! Comparison of FE results with the native solution. The native RMS is taken on the model's own
//! grid with its rule, and an FE run whose lines do not cover that grid fails
//! `fe-frequency-lines`, so a difference measures the model and the solvers, not a grid both
//! sides share; PSDs are compared point by point on the FE's lines. Every delta stands beside
//! its expected floor: what the FE file's printed digits, a large-mass base drive or a densified
//! ASD table can resolve.

pub mod case;
mod fe;
mod lines;
mod modes;
pub mod psd;
mod random;
mod shock;
mod statics;
mod tolerances;

pub use fe::{FeFile, fe_modes, load_files};
pub use modes::{FeMode, ModeComparison, ModePair, Subspace, compare_modes, mac, print_floor};
pub use random::{PsdDelta, RmsDelta};
pub(crate) use random::{component_of, quantity_of};
pub use shock::{BASE_INPUT, ShockDelta, SrsDelta, is_transient};
pub use statics::{StaticDelta, is_static};
pub use tolerances::Tolerances;
pub(crate) use tolerances::override_limits;

use crate::error::{Error, Result};
use crate::model::Model;
use crate::nastran::deck::{CG_GRID, LARGE_MASS_FACTOR};
use crate::solve::Modes;
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    Pass,
    Fail,
}

/// One acceptance test: a value against its limit, with the floor the data can resolve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// frequency, mac, pairing, cross-orthogonality, generalized-mass, rms, psd, mass-properties,
    /// static-deflection, static-force, shock-peak, shock-time, shock-history, shock-srs,
    /// fe-file-complete (the file ends early), fe-results (a result the run should print is
    /// missing), fe-frequency-lines (the FE lines miss some of the model's grid).
    pub kind: &'static str,
    pub subject: String,
    pub value: f64,
    /// The check passes when `value` is within `limit` (≤ for deltas, ≥ for MAC-like values).
    pub limit: f64,
    /// Unit of `value`, `limit` and `floor`, in ASCII: "%", "dB", or "" for a MAC, a ratio or a
    /// count.
    pub unit: &'static str,
    pub at_least: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub floor: Option<f64>,
    pub pass: bool,
    /// The README "Known solver deviations" entries the check allows for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub deviation: Option<String>,
    /// The FE file the check judges; None for a check over all of them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fe_file: Option<String>,
}

impl Check {
    /// |value| ≤ limit (a NaN value fails).
    pub(crate) fn at_most(
        kind: &'static str,
        subject: String,
        value: f64,
        limit: f64,
        unit: &'static str,
        floor: Option<f64>,
    ) -> Self {
        Check {
            kind,
            subject,
            value,
            limit,
            unit,
            at_least: false,
            floor,
            pass: value.abs() <= limit,
            deviation: None,
            fe_file: None,
        }
    }

    /// A result the FE files should hold and do not: a failed check by construction.
    fn missing(kind: &'static str, subject: String) -> Self {
        Check::at_least(kind, subject, 0.0, 1.0, "")
    }

    /// value ≥ limit (a NaN value fails).
    pub(crate) fn at_least(
        kind: &'static str,
        subject: String,
        value: f64,
        limit: f64,
        unit: &'static str,
    ) -> Self {
        Check {
            kind,
            subject,
            value,
            limit,
            unit,
            at_least: true,
            floor: None,
            pass: value >= limit,
            deviation: None,
            fe_file: None,
        }
    }

    /// The check judges this FE file.
    fn in_file(mut self, fe_file: &str) -> Self {
        self.fe_file = Some(fe_file.to_string());
        self
    }
}

/// Mass properties from the grid point weight generator against the model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MassProperties {
    pub fe_file: String,
    pub native_mass: f64,
    pub fe_mass: f64,
    /// The FE CG as printed: relative to the generator's reference point (the CG grid).
    pub fe_cg: [f64; 3],
    /// Inertia tensor about the CG (off-diagonal −∫xy dm), the model's and the FE's.
    pub native_inertia: [[f64; 3]; 3],
    pub fe_inertia: Option<[[f64; 3]; 3]>,
    /// What this solver's GPWG prints for the model's deck (before PARAM,WTMASS), which the FE
    /// print is checked against.
    pub expected_mass: f64,
    pub expected_inertia: [[f64; 3]; 3],
    /// README "Known solver deviations" entries by which the print departs from the solution.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub deviations: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    pub verdict: Verdict,
    pub tolerances: Tolerances,
    pub fe_files: Vec<FeFile>,
    /// Every paired mode of every FE file.
    pub modes: Vec<ModePair>,
    /// Per FE file with modes: subspaces, MAC and cross-orthogonality matrices.
    pub mode_sets: Vec<ModeComparison>,
    pub rms: Vec<RmsDelta>,
    pub psd: Vec<PsdDelta>,
    /// Sustained loads against static FE runs.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub statics: Vec<StaticDelta>,
    /// Shock pulses against transient FE runs: peaks, times, histories.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub shock: Vec<ShockDelta>,
    /// Maximax SRS of the FE histories against the native ones.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub shock_srs: Vec<SrsDelta>,
    pub mass_properties: Option<MassProperties>,
    pub checks: Vec<Check>,
    pub warnings: Vec<String>,
}

/// Inputs of a comparison besides the model and its modes.
pub struct Request<'a> {
    pub files: &'a [FeFile],
    pub tolerances: Tolerances,
    pub cg_grid: u32,
    /// The excitation of FE random results not tied to one (default: the model's first).
    pub excitation: Option<&'a str>,
}

impl<'a> Request<'a> {
    /// Files stored in a case: the CG on grid 1, each random result tied to its excitation.
    pub fn case(files: &'a [FeFile], tolerances: Tolerances) -> Self {
        Request {
            files,
            tolerances,
            cg_grid: CG_GRID as u32,
            excitation: None,
        }
    }
}

pub fn compare(model: &Model, native: &Modes, request: Request<'_>) -> Result<Comparison> {
    let Request {
        files,
        tolerances: tol,
        cg_grid,
        excitation,
    } = request;
    let mut warnings = Vec::new();
    let mut checks = Vec::new();

    for file in files {
        let label = file_label(&file.path.display().to_string());
        warnings.extend(
            file.results
                .warnings
                .iter()
                .map(|w| format!("{label}: {w}")),
        );
        if let Some(why) = &file.results.incomplete {
            let path = file.path.display().to_string();
            checks
                .push(Check::missing("fe-file-complete", format!("{label}: {why}")).in_file(&path));
        }
    }
    // A modes run (eigenvalues, no response curves: a random run prints its modal basis's
    // eigenvalues too) without mode shapes in any file: MAC and cross-orthogonality cannot be
    // checked.
    let modes_run = |f: &&FeFile| {
        !f.results.eigenvalues.is_empty()
            && f.results.curves.is_empty()
            && f.results.complex_vectors.is_empty()
            && f.results.transient.is_empty()
    };
    if files.iter().any(|f| modes_run(&f))
        && files.iter().all(|f| f.results.eigenvectors.is_empty())
    {
        if let Some(outputs) = shapes_never_requested(model) {
            // The analyst's deck asked for none: a result never requested is not a missing one.
            warnings.push(format!(
                "the deck's case control asks for no mode shapes ({outputs}): MAC and \
                 cross-orthogonality are not checked (add DISPLACEMENT = ALL, or a SET of the \
                 body grids, to check them)"
            ));
        } else {
            checks.push(Check::missing(
                "fe-results",
                "eigenvalues without eigenvectors: the FE files print no mode shapes, so MAC and \
                 cross-orthogonality cannot be checked"
                    .into(),
            ));
        }
    }

    let mut mode_sets = Vec::new();
    for file in files.iter().filter(|f| !f.results.eigenvalues.is_empty()) {
        let fe = fe_modes(model, file, cg_grid, &mut warnings);
        if !file.results.eigenvectors.is_empty() && fe.iter().all(|m| m.shape.is_none()) {
            return Err(Error::Mismatch(format!(
                "{}: the eigenvectors hold neither grid {cg_grid} nor any body grid of this model: the FE file does not match the model (say --cg-grid?)",
                file.path.display()
            )));
        }
        let mut set = compare_modes(native, &fe, &file.path.display().to_string());
        if set.large_mass {
            // The body's frequencies move by about m/(2·M_large) along the drive.
            for p in &mut set.pairs {
                p.frequency_floor_pct += 50.0 / LARGE_MASS_FACTOR;
            }
        }
        let first = checks.len();
        mode_checks(native, &set, &tol, &mut checks);
        fe::name_solution_deviations(model, file, &mut checks[first..], &mut warnings);
        mode_sets.push(set);
    }
    let large_mass = mode_sets.iter().any(|s| s.large_mass);

    let mass_properties = files.iter().find_map(|f| {
        f.results
            .grid_point_weight
            .as_ref()
            .map(|g| fe::mass_properties(model, f, g))
    });
    if let Some(mp) = &mass_properties {
        mass_checks(mp, &tol, &mut checks);
        if !mp.deviations.is_empty() {
            warnings.push(format!(
                "{}: its grid point weight print departs from the solver's own solution by known deviations ({}, README \"Known solver deviations\"); the mass properties are checked against the print that solver gives for this deck",
                mp.fe_file,
                mp.deviations.join(", ")
            ));
        }
    }

    let has_curves = files
        .iter()
        .any(|f| f.results.curves.iter().any(|c| c.kind == "PSDF"));
    let default_excitation = match excitation {
        Some(name) => Some(name.to_string()),
        None if files.iter().any(|f| {
            f.excitation.is_none() && f.results.curves.iter().any(|c| c.kind == "PSDF")
        }) =>
        {
            if model.excitations.len() > 1 {
                warnings.push(format!(
                    "the model has {} excitations; FE curves not tied to one are compared with the first, \"{}\" (say --excitation)",
                    model.excitations.len(),
                    model.excitations[0].name
                ));
            }
            model.excitations.first().map(|e| e.name.clone())
        }
        None => None,
    };
    let random::Curves {
        rms,
        psd,
        missing,
        lines,
    } = random::compare_curves(
        model,
        native,
        default_excitation.as_deref(),
        files,
        large_mass,
        &tol,
        &mut warnings,
    )?;
    // A response the deck asks for and the FE run did not print is a failure, not a shorter list.
    for point in missing {
        checks.push(Check::missing(
            "fe-results",
            format!(
                "{point}: the model asks a response of this point; the FE files print no PSD of it"
            ),
        ));
    }
    // The share of the model's lines in the excitation band with no FE line: none may be missing.
    for l in &lines {
        checks.push(
            Check::at_most(
                "fe-frequency-lines",
                format!(
                    "{}: {}: {}",
                    file_label(&l.fe_file),
                    l.excitation,
                    l.describe()
                ),
                l.uncovered_pct(),
                0.0,
                "%",
                None,
            )
            .in_file(&l.fe_file),
        );
    }
    for r in &rms {
        checks.push(
            Check::at_most(
                "rms",
                subject(&r.excitation, &r.point, r.quantity, &r.component),
                r.delta_pct,
                tol.rms_pct,
                "%",
                Some(r.floor_pct),
            )
            .in_file(&r.fe_file),
        );
    }
    // A curve at round-off is judged by its RMS check alone.
    for p in psd.iter().filter(|p| !p.round_off) {
        let subject = subject(&p.excitation, &p.point, p.quantity, &p.component);
        checks.push(
            Check::at_most(
                "psd",
                format!(
                    "{subject} (within {} dB of its peak; worst at {:.1} Hz)",
                    p.dynamic_range_db, p.max_at_hz
                ),
                p.max_db,
                tol.psd_db,
                "dB",
                Some(p.floor_db),
            )
            .in_file(&p.fe_file),
        );
        if p.bands > 0 {
            checks.push(Check::at_most(
                "psd-band",
                format!(
                    "{subject} (1/3-octave mean square; worst band {:.0} Hz, holding {:.1} % of it)",
                    p.band_hz, p.band_share_pct
                ),
                p.band_db,
                tol.psd_db,
                "dB",
                Some(p.floor_db),
            )
            .in_file(&p.fe_file));
        }
    }

    let (statics, missing) = statics::compare_static(model, files)?;
    for what in missing {
        checks.push(Check::missing("fe-results", what));
    }
    for d in &statics {
        let scale = match (d.quantity, d.component.starts_with('R')) {
            ("force", _) => "the largest isolator force",
            (_, true) => "its largest rotation",
            _ => "its largest translation",
        };
        checks.push(
            Check::at_most(
                if d.quantity == "force" {
                    "static-force"
                } else {
                    "static-deflection"
                },
                format!(
                    "{}: {}: {} {} {} (relative to {scale} of the load)",
                    file_label(&d.fe_file),
                    d.load,
                    d.at,
                    d.quantity,
                    d.component
                ),
                d.delta_pct,
                tol.static_pct,
                "%",
                Some(d.floor_pct),
            )
            .in_file(&d.fe_file),
        );
    }

    let shock::ShockComparison {
        deltas: shock,
        srs: shock_srs,
        missing,
    } = shock::compare_shock(model, native, files, &mut warnings)?;
    for what in missing {
        checks.push(Check::missing("fe-results", what));
    }
    shock_checks(&shock, &shock_srs, &tol, &mut checks);

    if has_curves && rms.is_empty() {
        return Err(Error::Mismatch(
            "no FE PSD curve belongs to a response grid of this model (CG grid 1, point grids 301…): the FE files do not match the model".into(),
        ));
    }
    let modes: Vec<ModePair> = mode_sets
        .iter()
        .flat_map(|s| s.pairs.iter().cloned())
        .collect();
    if modes.is_empty()
        && rms.is_empty()
        && mass_properties.is_none()
        && statics.is_empty()
        && shock.is_empty()
    {
        return Err(Error::Mismatch(
            "the FE files hold nothing this model is compared on: no eigenvalues, no PSD curves, no grid point weight, no static results of its [[sustained]] loads, no transient histories of its [[shock]] pulses".into(),
        ));
    }
    for c in checks
        .iter()
        .filter(|c| c.floor.is_some_and(|f| !c.at_least && f > c.limit))
    {
        warnings.push(format!(
            "{} {}: the tolerance {} is below what the FE data can resolve ({:.3e})",
            c.kind,
            c.subject,
            c.limit,
            c.floor.unwrap_or(0.0)
        ));
    }
    let verdict = if checks.iter().all(|c| c.pass) {
        Verdict::Pass
    } else {
        Verdict::Fail
    };
    Ok(Comparison {
        verdict,
        tolerances: tol,
        fe_files: files.to_vec(),
        modes,
        mode_sets,
        rms,
        psd,
        statics,
        shock,
        shock_srs,
        mass_properties,
        checks,
        warnings,
    })
}

/// Peak, time of peak (where judged), history and SRS of every shock response.
fn shock_checks(
    deltas: &[ShockDelta],
    srs: &[SrsDelta],
    tol: &Tolerances,
    checks: &mut Vec<Check>,
) {
    for d in deltas {
        let file = file_label(&d.fe_file);
        let subject = format!(
            "{file}: {}: {} {} {} ({})",
            d.shock, d.point, d.quantity, d.component, d.frame
        );
        checks.push(
            Check::at_most(
                "shock-peak",
                subject.clone(),
                d.peak_pct,
                tol.shock_peak_pct,
                "%",
                Some(d.peak_floor_pct),
            )
            .in_file(&d.fe_file),
        );
        if d.time_judged {
            checks.push(
                Check::at_most(
                    "shock-time",
                    format!("{subject} time of peak (% of the pulse duration)"),
                    d.time_pct,
                    tol.shock_time_pct,
                    "%",
                    Some(d.time_floor_pct),
                )
                .in_file(&d.fe_file),
            );
        }
        checks.push(
            Check::at_most(
                "shock-history",
                format!(
                    "{subject} history (relative to the peak; worst at {:.4} s)",
                    d.history_worst_at_s
                ),
                d.history_pct,
                tol.shock_history_pct,
                "%",
                Some(d.history_floor_pct),
            )
            .in_file(&d.fe_file),
        );
    }
    for s in srs {
        checks.push(
            Check::at_most(
                "shock-srs",
                format!(
                    "{}: {}: {} {} maximax SRS (worst at {:.1} Hz)",
                    file_label(&s.fe_file),
                    s.shock,
                    s.point,
                    s.component,
                    s.at_hz
                ),
                s.max_db,
                tol.shock_srs_db,
                "dB",
                Some(s.floor_db),
            )
            .in_file(&s.fe_file),
        );
    }
}

/// For an imported deck whose case control requests no displacement output (`DISPLACEMENT`,
/// `VECTOR` and their abbreviations, other than `= NONE`), the requests it does hold, to name
/// in a warning; None when shapes were requested or the model records no requests (a deck the
/// harness wrote asks for them).
fn shapes_never_requested(model: &Model) -> Option<String> {
    let requested = model.numbering.as_ref()?.requested.as_ref()?;
    let asks_shapes = requested.outputs.iter().any(|o| {
        let o = o.to_ascii_uppercase();
        let name = o.split(['(', '=']).next().unwrap_or("").trim();
        let value = o.rsplit('=').next().unwrap_or("").trim();
        (name.starts_with("DISP") || name.starts_with("VECT")) && value != "NONE"
    });
    if asks_shapes {
        return None;
    }
    Some(if requested.outputs.is_empty() {
        "no output requests".to_string()
    } else {
        requested.outputs.join(", ")
    })
}

/// Mass, and each of the six inertia terms relative to the largest moment, so that a sign slip
/// in a product of inertia (CONM2 I21 is +Ixy) shows even when the products are small.
fn mass_checks(mp: &MassProperties, tol: &Tolerances, checks: &mut Vec<Check>) {
    let file = file_label(&mp.fe_file);
    let deviation = (!mp.deviations.is_empty()).then(|| mp.deviations.join(", "));
    let first = checks.len();
    checks.push(Check::at_most(
        "mass-properties",
        format!("{file}: mass"),
        (mp.fe_mass - mp.expected_mass) / mp.expected_mass,
        tol.mass_properties,
        "",
        Some(print_floor(mp.fe_mass)),
    ));
    if let Some(fe) = mp.fe_inertia {
        let n = mp.expected_inertia;
        let scale = (0..3).map(|i| n[i][i].abs()).fold(0.0, f64::max);
        let names = ["xx", "yy", "zz", "xy", "xz", "yz"];
        let at = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];
        for (name, (i, j)) in names.iter().zip(at) {
            checks.push(Check::at_most(
                "mass-properties",
                format!("{file}: inertia tensor {name} (relative to the largest moment)"),
                (fe[i][j] - n[i][j]) / scale,
                tol.mass_properties,
                "",
                Some(print_floor(scale)),
            ));
        }
    }
    for c in &mut checks[first..] {
        c.deviation.clone_from(&deviation);
        c.fe_file = Some(mp.fe_file.clone());
    }
}

/// Frequency, MAC and generalised mass per pair, the subspace of each repeated root, and the
/// cross-orthogonality.
fn mode_checks(native: &Modes, set: &ModeComparison, tol: &Tolerances, checks: &mut Vec<Check>) {
    let file = file_label(&set.fe_file);
    let first = checks.len();
    for p in &set.pairs {
        let subject = format!(
            "{file}: native mode {} / FE mode {}",
            p.native_mode, p.fe_mode
        );
        checks.push(Check::at_most(
            "frequency",
            subject.clone(),
            p.delta_pct,
            tol.frequency_pct,
            "%",
            Some(p.frequency_floor_pct),
        ));
        if let Some(m) = p.effective_mac() {
            checks.push(Check::at_least("mac", subject.clone(), m, tol.mac_min, ""));
        }
        if let Some(g) = p.generalized_mass {
            checks.push(Check::at_most(
                "generalized-mass",
                subject,
                g - 1.0,
                tol.generalized_mass,
                "",
                Some(print_floor(g)),
            ));
        }
    }
    // A native mode the FE file does not have is a failure, not a silent omission.
    for m in native
        .modes
        .iter()
        .filter(|m| set.pairs.iter().all(|p| p.native_mode != m.number))
    {
        checks.push(Check::at_least(
            "pairing",
            format!(
                "{file}: native mode {} ({:.4} Hz) has no FE mode",
                m.number, m.frequency_hz
            ),
            0.0,
            1.0,
            "",
        ));
    }
    for s in &set.subspaces {
        checks.push(Check::at_least(
            "mac",
            format!(
                "{file}: repeated root, native modes {:?} / FE modes {:?} (subspace)",
                s.native_modes, s.fe_modes
            ),
            s.mac,
            tol.mac_min,
            "",
        ));
    }
    if let Some(x) = &set.cross_orthogonality {
        cross_orthogonality_checks(native, set, x, tol, &mut *checks);
    }
    for c in &mut checks[first..] {
        c.fe_file = Some(set.fe_file.clone());
    }
}

/// The file name alone, for check subjects.
pub fn file_label(path: &str) -> String {
    std::path::Path::new(path)
        .file_name()
        .map_or_else(|| path.to_string(), |n| n.to_string_lossy().into_owned())
}

fn subject(
    excitation: &str,
    point: &str,
    quantity: crate::solve::random::Quantity,
    component: &str,
) -> String {
    format!("{excitation}: {point} {} {component}", quantity.name())
}

/// Diagonal ≥ limit per mode and the largest off-diagonal ≤ limit, except inside a repeated
/// root, where any rotation of the basis is right: there the subspace cosine stands for the
/// diagonal and the block's off-diagonal terms are not tested.
fn cross_orthogonality_checks(
    native: &Modes,
    modes: &ModeComparison,
    x: &[Vec<f64>],
    tol: &Tolerances,
    checks: &mut Vec<Check>,
) {
    let file = file_label(&modes.fe_file);
    let mut off_diagonal: Option<(f64, String)> = None;
    for (a, pa) in modes.pairs.iter().enumerate() {
        let subject = format!(
            "{file}: native mode {} / FE mode {}",
            pa.native_mode, pa.fe_mode
        );
        match modes
            .subspaces
            .iter()
            .find(|s| s.native_modes.contains(&pa.native_mode))
        {
            Some(s) => checks.push(Check::at_least(
                "cross-orthogonality",
                format!("{subject} (repeated root: subspace cosine)"),
                s.mac.sqrt(),
                tol.cross_orthogonality_diagonal_min,
                "",
            )),
            None => checks.push(Check::at_least(
                "cross-orthogonality",
                subject,
                x[a][a].abs(),
                tol.cross_orthogonality_diagonal_min,
                "",
            )),
        }
        for (b, pb) in modes.pairs.iter().enumerate() {
            let same_root = native.modes[pa.native_mode - 1]
                .repeated_with
                .contains(&pb.native_mode);
            let v = x[a][b].abs();
            if a != b && !same_root && off_diagonal.as_ref().is_none_or(|(m, _)| v > *m) {
                off_diagonal = Some((
                    v,
                    format!(
                        "{file}: largest off-diagonal, native mode {} / FE mode {}",
                        pa.native_mode, pb.fe_mode
                    ),
                ));
            }
        }
    }
    if let Some((v, subject)) = off_diagonal {
        checks.push(Check::at_most(
            "cross-orthogonality",
            subject,
            v,
            tol.cross_orthogonality_off_diagonal_max,
            "",
            None,
        ));
    }
}
