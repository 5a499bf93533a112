//! `isoverify qualify`: runs the tool's own verification cases against its operational
//! requirements ([`crate::qualify::REQUIREMENTS`]) and writes the qualification evidence. The
//! cases' inputs are carried in the binary, so an installed tool runs them; they are written
//! into `DIR/cases/` first, so the evidence holds the exact inputs it judged.

use crate::app::compare::{CompareInputs, compare};
use crate::app::verify::{Solver, VerifyOptions, executable, verify};
use crate::compare::{Check, FeFile};
use crate::error::{Error, Result};
use crate::files::write_atomic;
use crate::model::Model;
use crate::qualify::closed_form::{
    AxisSpring, band_limited_rms, is_decoupled, miles, pure_mode_frequencies,
};
use crate::qualify::configuration::{Configuration, SolverConfiguration};
use crate::qualify::{CaseResult, Qualification, REQUIREMENTS, Requirement, Status, document};
use crate::solve::random::Quantity;
use crate::solve::{RandomSolution, solve_modes, solve_random};
use std::path::{Path, PathBuf};

/// The paper's case and its stored solver output, as committed in `fixtures/vane1958`.
const VANE_MODEL: &str = include_str!("../../fixtures/vane1958/model.toml");
const VANE_MYSTRAN_MODES: &[u8] =
    include_bytes!("../../fixtures/vane1958/mystran/model_mystran_modes.F06");
const VANE_NASTRAN95_MODES: &[u8] =
    include_bytes!("../../fixtures/vane1958/nastran95/model_nastran95_modes.out");

/// MYSTRAN 18's printed frequencies of the paper's case (SPEC §5), and half a unit of their last
/// printed digit.
const VANE_FREQUENCIES_HZ: [f64; 6] = [14.99768, 14.99768, 14.99768, 22.18948, 26.10931, 26.15875];
const VANE_FREQUENCY_DIGIT_HZ: f64 = 5e-6;

#[derive(Debug, Clone)]
pub struct QualifyOptions {
    /// Where the evidence and the cases' inputs go.
    pub output: PathBuf,
    /// Solvers for the round trips (TOR-8); none: those cases are not run.
    pub solvers: Vec<Solver>,
    /// The FE corpus (TOR-7); None: not run.
    pub corpus: Option<PathBuf>,
    /// A requirement not run fails the kit.
    pub require_all: bool,
    /// The command, as the evidence names it.
    pub command: String,
    /// The title block's `document.toml` (`--document FILE`); without it the block names the
    /// kit by the tool's version and leaves the signatures blank.
    pub document: Option<PathBuf>,
}

/// The kit's result and the files written; serialises to `qualification.json`.
#[derive(Debug)]
pub struct Qualified {
    pub qualification: Qualification,
    pub require_all: bool,
    pub written: Vec<PathBuf>,
}

impl serde::Serialize for Qualified {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        self.qualification.serialize(s)
    }
}

impl Qualified {
    /// 0 when every requirement that ran passed (and, under `require_all`, all ran), else 1.
    pub fn exit_code(&self) -> u8 {
        match self.qualification.status {
            Status::Pass => super::EXIT_OK,
            Status::NotRun if !self.require_all => super::EXIT_OK,
            _ => super::EXIT_OUT_OF_TOLERANCE,
        }
    }
}

pub fn qualify(options: &QualifyOptions) -> Result<Qualified> {
    // Read before anything runs or is written: a bad document.toml is exit 2 with nothing left.
    let title_block = document::title_block(options.document.as_deref())?;
    let cases = options.output.join("cases");
    let vane = Inputs::write(&cases)?;
    let mut solvers = Vec::new();
    let requirements = REQUIREMENTS
        .iter()
        .map(|tor| {
            let results = match tor.id {
                "TOR-1" => vec![pure_modes(tor.id, &vane)],
                "TOR-2" => vec![paper_frequencies(tor.id, &vane)],
                "TOR-3" => vec![band_limited_white_noise(tor.id, &vane)],
                "TOR-4" => paper_table_8(tor.id, &vane),
                "TOR-5" => vec![stored_results_pass(tor.id, &vane)],
                "TOR-6" => analyst_faults(tor.id, &vane, &cases),
                "TOR-7" => vec![corpus(tor.id, options.corpus.as_deref())],
                "TOR-8" => round_trips(tor.id, &vane, &cases, &options.solvers, &mut solvers),
                _ => Vec::new(),
            };
            Requirement::new(tor, results)
        })
        .collect();
    let qualification = Qualification::new(requirements, Configuration::of_this_build(solvers));
    let written = document::write(
        &options.output,
        &qualification,
        &options.command,
        title_block,
    )?;
    Ok(Qualified {
        qualification,
        require_all: options.require_all,
        written,
    })
}

/// The paper's case written out for the cases to read.
struct Inputs {
    model: PathBuf,
    mystran_modes: PathBuf,
    nastran95_modes: PathBuf,
}

impl Inputs {
    fn write(cases: &Path) -> Result<Inputs> {
        let dir = cases.join("vane1958");
        for sub in ["mystran", "nastran95"] {
            std::fs::create_dir_all(dir.join(sub)).map_err(|e| Error::io(&dir, e))?;
        }
        let inputs = Inputs {
            model: dir.join("model.toml"),
            mystran_modes: dir.join("mystran/model_mystran_modes.F06"),
            nastran95_modes: dir.join("nastran95/model_nastran95_modes.out"),
        };
        write_atomic(&inputs.model, VANE_MODEL.as_bytes())?;
        write_atomic(&inputs.mystran_modes, VANE_MYSTRAN_MODES)?;
        write_atomic(&inputs.nastran95_modes, VANE_NASTRAN95_MODES)?;
        Ok(inputs)
    }
}

/// TOR-1: the paper's case is decoupled (isolators in the CG plane, symmetric about it), so each
/// mode is pure and its frequency a closed form.
fn pure_modes(id: &'static str, vane: &Inputs) -> CaseResult {
    let name = "paper's case: six pure modes against sqrt(k/m)";
    let run = || -> Result<CaseResult> {
        let model = Model::load(&vane.model)?;
        let springs: Vec<AxisSpring> = model
            .isolators
            .iter()
            .map(|i| {
                let k = i.axes
                    * nalgebra::Matrix3::from_diagonal(&i.stiffness.into())
                    * i.axes.transpose();
                AxisSpring {
                    offset: (i.position - model.body.cg).into(),
                    k: [k[(0, 0)], k[(1, 1)], k[(2, 2)]],
                }
            })
            .collect();
        if !is_decoupled(&springs, 1e-12) {
            return Ok(CaseResult::failed(
                id,
                name,
                "the layout couples its modes".into(),
            ));
        }
        let inertia = model.body.inertia;
        let closed = pure_mode_frequencies(
            model.body.mass,
            [inertia.xx, inertia.yy, inertia.zz],
            &springs,
        );
        let native = solve_modes(&model)?.frequencies_hz();
        let worst = closed
            .iter()
            .zip(&native)
            .map(|(c, n)| (n / c - 1.0).abs())
            .fold(0.0, f64::max);
        Ok(CaseResult::judged(
            name,
            Check::at_most(id, name.into(), worst, 1e-9, "", None),
            format!(
                "closed form {} Hz; native {} Hz; largest relative difference {worst:.3e}",
                list(&closed),
                list(&native)
            ),
        ))
    };
    run().unwrap_or_else(|e| CaseResult::failed(id, name, e.to_string()))
}

/// TOR-2: against the printed figures of SPEC §5.
fn paper_frequencies(id: &'static str, vane: &Inputs) -> CaseResult {
    let name = "paper's case: frequencies as MYSTRAN 18 prints them";
    let run = || -> Result<CaseResult> {
        let native = solve_modes(&Model::load(&vane.model)?)?.frequencies_hz();
        let worst = VANE_FREQUENCIES_HZ
            .iter()
            .zip(&native)
            .map(|(p, n)| (n - p).abs())
            .fold(0.0, f64::max);
        Ok(CaseResult::judged(
            name,
            Check::at_most(id, name.into(), worst, VANE_FREQUENCY_DIGIT_HZ, "Hz", None),
            format!(
                "printed {} Hz; native {} Hz",
                list(&VANE_FREQUENCIES_HZ),
                list(&native)
            ),
        ))
    };
    run().unwrap_or_else(|e| CaseResult::failed(id, name, e.to_string()))
}

/// The paper's case and its random response.
fn paper_random(vane: &Inputs) -> Result<(Model, RandomSolution)> {
    let model = Model::load(&vane.model)?;
    let random = solve_random(&model, &solve_modes(&model)?)?;
    Ok((model, random))
}

/// The RMS at the CG along z of the paper's flat 0.01 g²/Hz drive: by the model's rule on its
/// grid, exact between the grid's ends, and those ends (Hz).
fn cg_z(
    model: &Model,
    random: &RandomSolution,
    quantity: Quantity,
) -> Result<(f64, f64, [f64; 2])> {
    let grid = &random.frequencies_hz;
    let ends = [grid[0], grid[grid.len() - 1]];
    random
        .responses
        .iter()
        .find(|r| r.point == "cg" && r.quantity == quantity && r.component == "T3")
        .map(|r| (r.rms, r.rms_exact, ends))
        .ok_or_else(|| Error::model(&model.source.path, "excitation", "no CG T3 response"))
}

/// TOR-3: the z mode is a pure SDOF, so the CG's absolute acceleration under a flat ASD between
/// the grid's ends is the closed-form band integral.
fn band_limited_white_noise(id: &'static str, vane: &Inputs) -> CaseResult {
    let name = "paper's case: exact CG z acceleration RMS against the band integral";
    let run = || -> Result<CaseResult> {
        let (model, random) = paper_random(vane)?;
        let (_, exact, [f1, f2]) = cg_z(&model, &random, Quantity::Acceleration)?;
        let g = model.units.gravity;
        let asd = 0.01 * g * g;
        let zeta = model.damping.modal_ratio_of(0);
        // The isolators' axial (p) axis is z: Σkp/m is the vertical mode's ω².
        let k: f64 = model.isolators.iter().map(|i| i.stiffness[0]).sum();
        let fn_hz = (k / model.body.mass).sqrt() / (2.0 * std::f64::consts::PI);
        let closed = band_limited_rms(asd, fn_hz, zeta, f1, f2);
        let delta = exact / closed - 1.0;
        Ok(CaseResult::judged(
            name,
            Check::at_most(id, name.into(), delta, 1e-9, "", None),
            format!(
                "f_n {fn_hz:.5} Hz, ζ {zeta}, {f1}–{f2} Hz: closed form {:.6} g, native exact {:.6} g \
                 (relative {delta:.2e}); Miles would give {:.4} g",
                closed / g,
                exact / g,
                miles(0.01, fn_hz, zeta)
            ),
        ))
    };
    run().unwrap_or_else(|e| CaseResult::failed(id, name, e.to_string()))
}

/// TOR-4: SPEC §5's grid figures, to half a unit of their last printed digit.
fn paper_table_8(id: &'static str, vane: &Inputs) -> Vec<CaseResult> {
    // Solved once for the three quantities.
    let paper = paper_random(vane);
    [
        (Quantity::Displacement, 1.77427, 5e-6, "mm"),
        (Quantity::Velocity, 159.586, 5e-4, "mm/s"),
        (Quantity::Acceleration, 14778.50, 5e-3, "mm/s^2"),
    ]
    .into_iter()
    .map(|(quantity, printed, digit, unit)| {
        let name = format!("paper's case: CG {} RMS on the 1 Hz grid", quantity.name());
        let run = |(model, random): &(Model, RandomSolution)| -> Result<CaseResult> {
            let (rms, _, _) = cg_z(model, random, quantity)?;
            Ok(CaseResult::judged(
                &name,
                Check::at_most(id, name.clone(), rms - printed, digit, unit, None),
                format!("printed {printed} {unit}; native {rms:.8} {unit}"),
            ))
        };
        match &paper {
            Ok(paper) => {
                run(paper).unwrap_or_else(|e| CaseResult::failed(id, &name, e.to_string()))
            }
            Err(e) => CaseResult::failed(id, &name, e.to_string()),
        }
    })
    .collect()
}

/// The failed checks of a comparison of `model` with `files`, their count, and the count of
/// those of `kind`.
fn failures(model: &Path, files: Vec<PathBuf>, kind: &str) -> Result<(usize, usize, usize)> {
    let c = compare(&CompareInputs {
        model: model.to_path_buf(),
        fe_files: files,
        tolerances: None,
        cg_grid: 1,
        excitation: None,
    })?;
    let checks = &c.comparison.checks;
    let failed = checks.iter().filter(|k| !k.pass);
    Ok((
        checks.len(),
        failed.clone().count(),
        failed.filter(|k| k.kind == kind).count(),
    ))
}

/// TOR-5: the stored MYSTRAN and NASTRAN-95 modes of the paper's case.
fn stored_results_pass(id: &'static str, vane: &Inputs) -> CaseResult {
    let name = "paper's case against its stored MYSTRAN and NASTRAN-95 modes";
    let files = vec![vane.mystran_modes.clone(), vane.nastran95_modes.clone()];
    match failures(&vane.model, files, "") {
        Ok((checks, failed, _)) => CaseResult::judged(
            name,
            Check::at_most(id, name.into(), failed as f64, 0.0, "", None),
            format!("{checks} checks, {failed} failed"),
        ),
        Err(e) => CaseResult::failed(id, name, e.to_string()),
    }
}

/// TOR-6: faults the comparison must catch.
fn analyst_faults(id: &'static str, vane: &Inputs, cases: &Path) -> Vec<CaseResult> {
    let stiffer = || -> Result<CaseResult> {
        let name = "isolators 2 % stiffer than the FE model's";
        let path = cases.join("fault-stiffer/model.toml");
        std::fs::create_dir_all(cases.join("fault-stiffer")).map_err(|e| Error::io(&path, e))?;
        let text = VANE_MODEL.replace("4027.92", &format!("{}", 4027.92 * 1.02));
        write_atomic(&path, text.as_bytes())?;
        let (_, failed, frequency) =
            failures(&path, vec![vane.mystran_modes.clone()], "frequency")?;
        Ok(CaseResult::judged(
            name,
            Check::at_least(id, name.into(), frequency as f64, 6.0, ""),
            format!("{failed} checks failed, {frequency} of them frequencies (of 6)"),
        ))
    };
    let truncated = || -> Result<CaseResult> {
        let name = "an f06 cut in half";
        let path = cases.join("fault-truncated/model_mystran_modes.F06");
        std::fs::create_dir_all(cases.join("fault-truncated")).map_err(|e| Error::io(&path, e))?;
        write_atomic(&path, &VANE_MYSTRAN_MODES[..VANE_MYSTRAN_MODES.len() / 2])?;
        let (_, failed, incomplete) = failures(&vane.model, vec![path], "fe-file-complete")?;
        Ok(CaseResult::judged(
            name,
            Check::at_least(id, name.into(), incomplete as f64, 1.0, ""),
            format!("{failed} checks failed, {incomplete} of them fe-file-complete"),
        ))
    };
    [
        ("isolators 2 % stiffer than the FE model's", stiffer()),
        ("an f06 cut in half", truncated()),
    ]
    .into_iter()
    .map(|(name, r)| r.unwrap_or_else(|e| CaseResult::failed(id, name, e.to_string())))
    .collect()
}

/// TOR-7: every result file of the corpus, each read or refused, none a panic.
fn corpus(id: &'static str, corpus: Option<&Path>) -> CaseResult {
    let name = "the FE corpus read without a panic";
    let Some(dir) = corpus.filter(|d| d.is_dir()) else {
        return CaseResult::not_run(
            name,
            "no FE corpus given (--corpus DIR or ISOVERIFY_FE_CORPUS)".into(),
        );
    };
    let mut files = Vec::new();
    result_files(dir, &mut files);
    files.sort();
    let (mut read, mut refused, mut panicked) = (0, 0, Vec::new());
    for file in &files {
        match std::panic::catch_unwind(|| FeFile::load(file)) {
            Ok(Ok(_)) => read += 1,
            Ok(Err(_)) => refused += 1,
            Err(_) => panicked.push(file.display().to_string()),
        }
    }
    CaseResult::judged(
        name,
        Check::at_most(id, name.into(), panicked.len() as f64, 0.0, "", None),
        format!(
            "{} files under {}: {read} read, {refused} refused with an error, {} panicked{}",
            files.len(),
            dir.display(),
            panicked.len(),
            if panicked.is_empty() {
                String::new()
            } else {
                format!(" ({})", panicked.join(", "))
            }
        ),
    )
}

/// f06, punch and OP2 files under `dir`, recursively.
fn result_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            result_files(&path, out);
        } else if path.extension().and_then(|e| e.to_str()).is_some_and(|e| {
            ["f06", "out", "pch", "op2"].contains(&e.to_ascii_lowercase().as_str())
        }) {
            out.push(path);
        }
    }
}

/// TOR-8: `verify` of the paper's case with each solver given.
fn round_trips(
    id: &'static str,
    vane: &Inputs,
    cases: &Path,
    given: &[Solver],
    solvers: &mut Vec<SolverConfiguration>,
) -> Vec<CaseResult> {
    if given.is_empty() {
        return vec![CaseResult::not_run(
            "verify of the paper's case with a solver",
            "no solver given (--solver mystran|nastran95)".into(),
        )];
    }
    given
        .iter()
        .map(|&solver| {
            let name = format!("verify of the paper's case with {}", solver.name());
            let options =
                VerifyOptions::defaults(vane.model.clone(), solver, cases.join(solver.name()));
            let exe = executable(solver, None);
            match verify(&options) {
                Ok(v) => {
                    let c = &v.compared.comparison;
                    let version = c.fe_files.iter().find_map(|f| f.version.clone());
                    solvers.push(SolverConfiguration::new(solver.name(), &exe, version));
                    let failed = c.checks.iter().filter(|k| !k.pass).count();
                    CaseResult::judged(
                        &name,
                        Check::at_most(id, name.clone(), failed as f64, 0.0, "", None),
                        format!("{} checks, {failed} failed", c.checks.len()),
                    )
                }
                Err(e) => {
                    solvers.push(SolverConfiguration::new(solver.name(), &exe, None));
                    CaseResult::failed(id, &name, e.to_string())
                }
            }
        })
        .collect()
}

fn list(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| format!("{v:.5}"))
        .collect::<Vec<_>>()
        .join(", ")
}
