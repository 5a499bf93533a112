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
use crate::nastran::deck::{Analysis, DeckFile, DeckOptions, save, write_decks};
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
    /// One analysis; None: every analysis the model asks for that the solver can do.
    pub analysis: Option<Analysis>,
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
            analysis: None,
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

/// Why `solver` cannot do `analysis`, if it cannot: MYSTRAN has no frequency response and no
/// transient solution.
fn cannot(solver: Solver, analysis: Analysis) -> Option<String> {
    match (solver, analysis) {
        (Solver::Mystran, Analysis::Random) => Some("MYSTRAN has no frequency response".into()),
        (Solver::Mystran, Analysis::Shock) => Some("MYSTRAN has no transient solution".into()),
        _ => None,
    }
}

/// Why the model asks nothing of `analysis`, if it does not.
fn not_asked(model: &Model, analysis: Analysis) -> Option<String> {
    match analysis {
        Analysis::Modes => None,
        Analysis::Random => (model.excitations.is_empty() || model.frequencies.is_empty())
            .then(|| "the model has no [[excitation]] or [frequencies]".into()),
        Analysis::Static => model
            .sustained
            .is_empty()
            .then(|| "the model has no [[sustained]] load".into()),
        Analysis::Shock => model
            .shocks
            .is_empty()
            .then(|| "the model has no [[shock]]".into()),
    }
}

/// One run: the analysis and, for random, the excitation; for shock, the pulse.
type Job = (Analysis, Option<String>);

/// The runs of a verification — one deck per analysis, a random deck per excitation, a shock
/// deck per pulse — and a
/// warning for each analysis skipped. An analysis asked for by name that cannot run is an error.
fn plan(model: &Model, solver: Solver, asked: Option<Analysis>) -> Result<(Vec<Job>, Vec<String>)> {
    let analyses = match asked {
        Some(a) => vec![a],
        None => vec![
            Analysis::Modes,
            Analysis::Random,
            Analysis::Static,
            Analysis::Shock,
        ],
    };
    let mut jobs = Vec::new();
    let mut skipped = Vec::new();
    for analysis in analyses {
        if let Some(why) = cannot(solver, analysis).or_else(|| not_asked(model, analysis)) {
            if asked.is_some() {
                return Err(Error::Unsupported(format!(
                    "--analysis {}: {why}",
                    analysis.name()
                )));
            }
            skipped.push(format!("{} analysis skipped: {why}", analysis.name()));
            continue;
        }
        match analysis {
            Analysis::Random => jobs.extend(
                model
                    .excitations
                    .iter()
                    .map(|e| (Analysis::Random, Some(e.name.clone()))),
            ),
            Analysis::Shock => jobs.extend(
                model
                    .shocks
                    .iter()
                    .map(|s| (Analysis::Shock, Some(s.name.clone()))),
            ),
            _ => jobs.push((analysis, None)),
        }
    }
    Ok((jobs, skipped))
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

/// The solver's executable (see [`executable`]), refused unless it can be started: the error
/// names `--exe` and the environment variable, before anything is written.
pub fn locate(solver: Solver, given: Option<&Path>) -> Result<PathBuf> {
    let exe = executable(solver, given);
    match find_executable(&exe) {
        Ok(_) => Ok(exe),
        Err(e) => Err(Error::Solver(format!(
            "cannot start {solver} at {} ({e}): give its executable with --exe PATH or set {}",
            exe.display(),
            solver_variable(solver).0
        ))),
    }
}

/// The environment variable naming a solver's executable, and its usual name.
fn solver_variable(solver: Solver) -> (&'static str, &'static str) {
    match solver {
        Solver::Mystran => ("ISOVERIFY_MYSTRAN", "mystran"),
        Solver::Nastran95 => ("ISOVERIFY_NASTRAN95", "nastrn"),
        _ => ("ISOVERIFY_MSC", "nastran"),
    }
}

/// The command line that runs this verification, for the report's provenance.
pub fn command(args: &VerifyOptions) -> String {
    let mut command = format!(
        "isoverify verify {} --solver {}",
        args.model.display(),
        args.solver.name()
    );
    if let Some(a) = args.analysis {
        command.push_str(&format!(" --analysis {}", a.name()));
    }
    command
}

pub fn verify(args: &VerifyOptions) -> Result<Verified> {
    let solver = args.solver;
    let tolerances = Tolerances::resolve(args.tolerances.as_deref())?;
    let exe = locate(solver, args.exe.as_deref())?;
    let rfdir = args
        .rfdir
        .clone()
        .or_else(|| std::env::var_os("ISOVERIFY_NASTRAN95_RF").map(PathBuf::from));
    let timeout = args.timeout;
    let case = &args.output;

    // Validate before touching the case directory.
    let given = Model::load(&args.model)?;
    let (jobs, skipped) = plan(&given, solver, args.analysis)?;
    std::fs::create_dir_all(case).map_err(|e| Error::io(case, e))?;
    let case_model = case.join(MODEL);
    let bytes = std::fs::read(&args.model).map_err(|e| Error::io(&args.model, e))?;
    copy_if_changed(&bytes, &case_model)?;
    // The files the model names (CSV tables) go beside it, so the case reads on its own.
    let model_dir = args.model.parent().unwrap_or(Path::new("."));
    for name in &given.source.inputs {
        let inside = Path::new(name)
            .components()
            .all(|c| matches!(c, std::path::Component::Normal(_)));
        if !inside {
            return Err(Error::Unsupported(format!(
                "{}: the model names \"{name}\", which a case directory cannot hold beside its model.toml \
                 (name files beside the model or below its directory)",
                args.model.display()
            )));
        }
        let from = model_dir.join(name);
        let input = std::fs::read(&from).map_err(|e| Error::io(&from, e))?;
        let to = case.join(name);
        if let Some(dir) = to.parent() {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        }
        copy_if_changed(&input, &to)?;
    }
    let model = Model::load(&case_model)?;
    let native = solve_modes(&model)?;
    let model_sha = sha256_hex(&bytes);
    let work = case.join(solver.name());

    // Verify's own warnings; the model's and the comparison's come with the outcome.
    let mut warnings = skipped;
    let mut stored = Vec::new();
    let mut files = Vec::new();
    // Every deck is written before any run; a deck the solver's dialect refuses (MYSTRAN reads
    // no viscous dampers) skips its analysis unless that analysis was asked for by name.
    let mut runs = Vec::new();
    for (analysis, excitation) in jobs {
        match job_decks(&model, &native, solver, analysis, excitation.as_deref()) {
            Ok(decks) => runs.push((analysis, excitation, decks)),
            Err(Error::Unsupported(why)) if args.analysis.is_none() => {
                warnings.push(format!("{} analysis skipped: {why}", analysis.name()));
            }
            Err(e) => return Err(e),
        }
    }
    if runs.is_empty() {
        return Err(Error::Unsupported(format!(
            "nothing to verify with {solver}: {}",
            warnings.join("; ")
        )));
    }
    let mut analyses: Vec<&str> = runs.iter().map(|(a, _, _)| a.name()).collect();
    analyses.dedup();
    for (analysis, name, decks) in runs {
        let output = run_deck(solver, &decks, &work, &exe, rfdir.as_deref(), timeout)?;
        let (results, mut file) = results_of(&output, analysis, &mut warnings)?;
        let result_bytes = std::fs::read(&results).map_err(|e| Error::io(&results, e))?;
        let (excitation, shock) = match analysis {
            Analysis::Shock => (None, name),
            _ => (name, None),
        };
        stored.push(StoredResult {
            file: relative(&results, case)?,
            sha256: sha256_hex(&result_bytes),
            model_sha256: model_sha.clone(),
            solver: solver.name().into(),
            analysis: analysis.name().into(),
            excitation: excitation.clone(),
            shock: shock.clone(),
        });
        file.excitation = excitation;
        file.shock = shock;
        files.push(file);
    }

    let mut manifest = Manifest::load_or_new(case)?;
    manifest.replace(solver.name(), &analyses, stored);
    write_atomic(&case.join(MANIFEST), manifest.text().as_bytes())?;

    let mut compared = Compared::of(model, native, Request::case(&files, tolerances))?;
    let command = command(args);
    let report_dir = work.join("report");
    compared.write_report(&report_dir, &command)?;
    Ok(Verified {
        compared,
        report_dir,
        warnings,
    })
}

/// Writes `bytes` to `to` unless it already holds them.
fn copy_if_changed(bytes: &[u8], to: &Path) -> Result<()> {
    if std::fs::read(to).ok().as_deref() != Some(bytes) {
        write_atomic(to, bytes)?;
    }
    Ok(())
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
            Analysis::Shock => !file.results.transient.is_empty(),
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

/// The deck of one run (a random deck holds one excitation, a shock deck one pulse), in memory.
fn job_decks(
    model: &Model,
    native: &Modes,
    solver: Solver,
    analysis: Analysis,
    name: Option<&str>,
) -> Result<Vec<DeckFile>> {
    let mut single = model.clone();
    if let Some(name) = name {
        match analysis {
            Analysis::Shock => single.shocks.retain(|s| s.name == name),
            _ => single.excitations.retain(|e| e.name == name),
        }
    }
    let options = DeckOptions {
        analysis,
        width: FieldWidth::Large,
        base_drive: None,
    };
    write_decks(&single, native, solver, options)
}

/// Writes a run's deck into `work`, runs the solver on it and returns the output files.
fn run_deck(
    solver: Solver,
    decks: &[DeckFile],
    work: &Path,
    exe: &Path,
    rfdir: Option<&Path>,
    timeout: Duration,
) -> Result<RunOutput> {
    let paths = save(work, decks)?;
    let deck = paths.first().ok_or_else(|| {
        Error::Unsupported(format!("the {} writer produced no deck", solver.name()))
    })?;
    match solver.dialect()? {
        Solver::Mystran => run_mystran(exe, deck, timeout),
        Solver::Nastran95 => run_nastran95(exe, rfdir, deck, timeout),
        _ => run_msc(exe, deck, timeout),
    }
}
