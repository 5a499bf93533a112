//! Verification against a real solver: writes the decks, runs the solver, stores its output as
//! a case (model, results, manifest), compares and reports. `isoverify verify`, the GUI's
//! `/api/verify`, `isoverify optimise --verify`.

use super::compare::Compared;
use crate::compare::case::{MANIFEST, MODEL, Manifest, StoredResult, relative};
use crate::compare::{FeFile, Request, Tolerances};
use crate::error::{Error, Result};
use crate::files::write_atomic;
use crate::model::{Model, sha256_hex};
pub use crate::nastran::Solver;
use crate::nastran::deck::field::FieldWidth;
use crate::nastran::deck::{Analysis, DeckOptions, save, write_decks};
use crate::nastran::run::{RunOutput, find_executable, run_msc, run_mystran, run_nastran95};
use crate::solve::{Modes, solve_modes};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// What to verify and how.
#[derive(Debug, Clone)]
pub struct VerifyOptions {
    /// The model file; copied into the case as `model.toml`.
    pub model: PathBuf,
    pub solver: Solver,
    /// The solver executable; None: the solver's environment variable, else its usual name.
    pub exe: Option<PathBuf>,
    /// NASTRAN-95 rigid formats; None: ISOVERIFY_NASTRAN95_RF, else ../rf beside the exe.
    pub rfdir: Option<PathBuf>,
    pub timeout: Duration,
    /// A tolerance file or preset name; None: identical-model.
    pub tolerances: Option<String>,
    /// The case directory to write.
    pub output: PathBuf,
}

impl VerifyOptions {
    /// The options `optimise --verify` and the GUI use: the solver found as `verify` finds it
    /// by default, 600 s, identical-model tolerances.
    pub fn defaults(model: PathBuf, solver: Solver, output: PathBuf) -> VerifyOptions {
        VerifyOptions {
            model,
            solver,
            exe: None,
            rfdir: None,
            timeout: Duration::from_secs(600),
            tolerances: None,
            output,
        }
    }
}

/// A verification: the comparison (its report written into `report_dir`) and verify's own
/// warnings; serialises as the comparison does.
#[derive(Debug)]
pub struct Verified {
    pub compared: Compared,
    pub report_dir: PathBuf,
    pub warnings: Vec<String>,
}

impl Verified {
    /// The native solution's, the comparison's, then verify's own warnings.
    pub fn warnings(&self) -> Vec<String> {
        let mut warnings = self.compared.warnings();
        warnings.extend(self.warnings.iter().cloned());
        warnings
    }
}

/// MYSTRAN has no frequency response; the other two do random as well.
fn does_random(solver: Solver) -> bool {
    solver != Solver::Mystran
}

/// The executable `verify` runs: `given`, else the solver's environment variable, else its
/// usual name on PATH.
pub fn executable(solver: Solver, given: Option<&Path>) -> PathBuf {
    if let Some(p) = given {
        return p.to_path_buf();
    }
    let (variable, default) = solver_variable(solver);
    std::env::var_os(variable)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(default))
}

/// The environment variable naming a solver's executable, and its usual name.
fn solver_variable(solver: Solver) -> (&'static str, &'static str) {
    match solver {
        Solver::Mystran => ("ISOVERIFY_MYSTRAN", "mystran"),
        Solver::Nastran95 => ("ISOVERIFY_NASTRAN95", "nastrn"),
        _ => ("ISOVERIFY_MSC", "nastran"),
    }
}

pub fn verify(args: &VerifyOptions) -> Result<Verified> {
    let solver = args.solver;
    let tolerances = Tolerances::resolve(args.tolerances.as_deref())?;
    let exe = executable(solver, args.exe.as_deref());
    if let Err(e) = find_executable(&exe) {
        return Err(Error::Solver(format!(
            "cannot start {solver} at {} ({e}): give its executable with --exe PATH or set {}",
            exe.display(),
            solver_variable(solver).0
        )));
    }
    let rfdir = args
        .rfdir
        .clone()
        .or_else(|| std::env::var_os("ISOVERIFY_NASTRAN95_RF").map(PathBuf::from));
    let timeout = args.timeout;
    let case = &args.output;

    // Validate before touching the case directory.
    Model::load(&args.model)?;
    std::fs::create_dir_all(case).map_err(|e| Error::io(case, e))?;
    let case_model = case.join(MODEL);
    let bytes = std::fs::read(&args.model).map_err(|e| Error::io(&args.model, e))?;
    if std::fs::read(&case_model).ok().as_deref() != Some(&bytes[..]) {
        write_atomic(&case_model, &bytes)?;
    }
    let model = Model::load(&case_model)?;
    let native = solve_modes(&model)?;
    let model_sha = sha256_hex(&bytes);
    let work = case.join(solver.name());

    // Verify's own warnings; the model's and the comparison's come with the outcome.
    let mut warnings = Vec::new();
    let mut stored = Vec::new();
    let mut files = Vec::new();
    let mut jobs: Vec<(Analysis, Option<String>)> = vec![(Analysis::Modes, None)];
    if does_random(solver) {
        if model.excitations.is_empty() || model.frequencies.is_empty() {
            warnings.push(
                "the model has no [[excitation]] or [frequencies]: random analysis skipped".into(),
            );
        } else {
            jobs.extend(
                model
                    .excitations
                    .iter()
                    .map(|e| (Analysis::Random, Some(e.name.clone()))),
            );
        }
    }
    for (analysis, excitation) in jobs {
        let output = run_job(
            &model,
            &native,
            solver,
            analysis,
            excitation.as_deref(),
            &work,
            &exe,
            rfdir.as_deref(),
            timeout,
        )?;
        let (results, mut file) = results_of(&output, analysis, &mut warnings)?;
        let result_bytes = std::fs::read(&results).map_err(|e| Error::io(&results, e))?;
        stored.push(StoredResult {
            file: relative(&results, case)?,
            sha256: sha256_hex(&result_bytes),
            model_sha256: model_sha.clone(),
            solver: solver.name().into(),
            analysis: analysis.name().into(),
            excitation: excitation.clone(),
        });
        file.excitation = excitation;
        files.push(file);
    }

    let mut manifest = Manifest::load_or_new(case)?;
    manifest.replace_solver(solver.name(), stored);
    write_atomic(&case.join(MANIFEST), manifest.text().as_bytes())?;

    let mut compared = Compared::of(model, native, Request::case(&files, tolerances))?;
    let command = format!(
        "isoverify verify {} --solver {}",
        args.model.display(),
        solver.name()
    );
    let report_dir = work.join("report");
    compared.write_report(&report_dir, &command)?;
    Ok(Verified {
        compared,
        report_dir,
        warnings,
    })
}

/// The results of a run: the OP2 when the solver wrote one that holds what the analysis
/// compares (eigenvalues, or PSD curves), else the printed output.
fn results_of(
    output: &RunOutput,
    analysis: Analysis,
    warnings: &mut Vec<String>,
) -> Result<(PathBuf, FeFile)> {
    if let Some(op2) = &output.op2 {
        let file = FeFile::load(op2)?;
        let holds = match analysis {
            Analysis::Modes => !file.results.eigenvalues.is_empty(),
            Analysis::Random => file.results.curves.iter().any(|c| c.kind == "PSDF"),
            Analysis::Static => !file.results.real_vectors.is_empty(),
        };
        if holds {
            return Ok((op2.clone(), file));
        }
        warnings.push(format!(
            "{} holds no {} results: {} read instead",
            op2.display(),
            analysis.name(),
            output.output.display()
        ));
    }
    Ok((output.output.clone(), FeFile::load(&output.output)?))
}

/// Writes one deck (a random deck holds one excitation) into `work`, runs the solver on it and
/// returns the output files.
#[allow(clippy::too_many_arguments)]
fn run_job(
    model: &Model,
    native: &Modes,
    solver: Solver,
    analysis: Analysis,
    excitation: Option<&str>,
    work: &Path,
    exe: &Path,
    rfdir: Option<&Path>,
    timeout: Duration,
) -> Result<RunOutput> {
    let mut single = model.clone();
    if let Some(name) = excitation {
        single.excitations.retain(|e| e.name == name);
    }
    let options = DeckOptions {
        analysis,
        width: FieldWidth::Large,
        base_drive: None,
    };
    let decks = write_decks(&single, native, solver, options)?;
    let paths = save(work, &decks)?;
    let deck = paths.first().ok_or_else(|| {
        Error::Unsupported(format!("the {} writer produced no deck", solver.name()))
    })?;
    match solver.dialect()? {
        Solver::Mystran => run_mystran(exe, deck, timeout),
        Solver::Nastran95 => run_nastran95(exe, rfdir, deck, timeout),
        _ => run_msc(exe, deck, timeout),
    }
}
