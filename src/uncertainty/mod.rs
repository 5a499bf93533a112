//! Uncertainty of the native solution (SPEC §11): Monte Carlo statistics and Sobol sensitivity
//! of the frequencies, RMS responses and isolator deflections over tolerances on the model's own
//! numbers (the `[uncertainty]` section).
//!
//! Reproducibility: a run's random numbers are a function of (seed, run index) only — Monte
//! Carlo sample i takes stream i of a ChaCha8 generator seeded with the seed, a Sobol row takes
//! the scrambled Sobol point of its index — and every run writes its own slot of the results, so
//! any number of threads gives the same bits.

pub mod distribution;
pub mod evaluate;
pub mod schema;
pub mod sobol;
pub mod statistics;
pub mod targets;

pub use evaluate::{Evaluator, OutputKind, StudyOutput};
pub use schema::{Method, Study, UncertaintyFile};

use crate::error::{Error, Result};
use crate::model::Model;
use crate::progress::Progress;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{Rng, SeedableRng};
use rayon::prelude::*;
use statistics::{Probability, Summary};

/// The results of a study.
#[derive(Debug, Clone)]
pub struct Results {
    pub outputs: Vec<StudyOutput>,
    /// The Monte Carlo set (Sobol: the A and B runs), run by run: `draws[run][variable]` and
    /// `values[run][output]`, flat.
    pub draws: Vec<f64>,
    pub values: Vec<f64>,
    /// Runs evaluated in all (Sobol: N(k + 2)).
    pub runs: usize,
    pub summaries: Vec<Summary>,
    /// Per limit of the study: the probability of violating it.
    pub limits: Vec<Probability>,
    /// Sobol only: per output, per variable.
    pub sensitivity: Vec<Vec<sobol::Index>>,
}

/// Runs per progress-bar step.
const PROGRESS_STEP: usize = 64;

/// Runs the study on `threads` threads (0: rayon's default). `progress` counts the runs as they
/// finish (in any order); a cancel meanwhile (the GUI's) stops the study with
/// [`Error::Cancelled`] at its next block of runs.
pub fn run(
    model: &Model,
    study: &Study,
    threads: usize,
    progress: &dyn Progress,
) -> Result<Results> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::Numerics(format!("cannot start {threads} threads: {e}")))?;
    pool.install(|| run_here(model, study, progress))
}

/// The total number of runs of a study.
pub fn run_count(study: &Study) -> usize {
    match study.method {
        Method::MonteCarlo => study.samples,
        Method::Sobol => study.samples * (study.variables.len() + 2),
    }
}

fn run_here(model: &Model, study: &Study, progress: &dyn Progress) -> Result<Results> {
    let evaluator = Evaluator::new(model, study)?;
    let k = study.variables.len();
    if study.method == Method::Sobol && k > sobol::MAX_VARIABLES {
        return Err(Error::model(
            &model.source.path,
            "uncertainty.parameter",
            format!(
                "{k} independent variables; the Sobol design supports at most {}: share some \
                 (shared = true)",
                sobol::MAX_VARIABLES
            ),
        ));
    }
    let outputs = evaluator.output_count();
    let runs = run_count(study);
    progress.set_length(runs as u64);
    let mut draws = vec![0.0; runs * k];
    let mut values = vec![0.0; runs * outputs];
    draws
        .par_chunks_mut(k.max(1) * PROGRESS_STEP)
        .zip(values.par_chunks_mut(outputs * PROGRESS_STEP))
        .enumerate()
        .try_for_each_init(
            || (evaluator.workspace(), vec![0.0; 2 * k]),
            |(ws, u), (chunk, (x_chunk, out_chunk))| -> Result<()> {
                if progress.is_cancelled() {
                    return Err(Error::Cancelled);
                }
                for (i, (x, out)) in x_chunk
                    .chunks_mut(k.max(1))
                    .zip(out_chunk.chunks_mut(outputs))
                    .enumerate()
                {
                    let index = chunk * PROGRESS_STEP + i;
                    draw(study, index, u, x);
                    evaluator.evaluate(&x[..k], ws, out).map_err(|e| {
                        Error::Numerics(format!("run {index} ({}): {e}", describe(study, x)))
                    })?;
                }
                progress.inc(x_chunk.len().div_ceil(k.max(1)) as u64);
                Ok(())
            },
        )?;
    // The Monte Carlo set: every run, or the A and B runs of the Sobol rows.
    let (mc_draws, mc_values) = match study.method {
        Method::MonteCarlo => (draws, values),
        Method::Sobol => {
            let keep = |flat: &[f64], width: usize| -> Vec<f64> {
                flat.chunks(width * (k + 2))
                    .flat_map(|row| row[..2 * width].iter().copied())
                    .collect()
            };
            let sensitivity_input = values;
            let mc = (keep(&draws, k), keep(&sensitivity_input, outputs));
            return finish(study, evaluator, mc, runs, Some(&sensitivity_input));
        }
    };
    finish(study, evaluator, (mc_draws, mc_values), runs, None)
}

/// The variables' values of run `index` into x (k of them); `u` is room for a Sobol row's 2k
/// uniform numbers.
fn draw(study: &Study, index: usize, u: &mut [f64], x: &mut [f64]) {
    let k = study.variables.len();
    match study.method {
        Method::MonteCarlo => monte_carlo_sample(study, index, x),
        Method::Sobol => {
            let (row, slot) = (index / (k + 2), index % (k + 2));
            sobol::row_uniforms(row, k, study.seed, u);
            let (a, b): (Vec<f64>, Vec<f64>) = (0..k)
                .map(|i| {
                    let d = &study.variables[i].distribution;
                    (d.quantile(u[i]), d.quantile(u[k + i]))
                })
                .unzip();
            sobol::Run::of_slot(slot).point(&a, &b, &mut x[..k]);
        }
    }
}

/// Monte Carlo sample `index` into x (one value per variable): its uniforms from stream `index`
/// of a ChaCha8 generator seeded with the study's seed, each through its variable's quantile.
/// The optimiser's statistic goals draw their samples here too, so they see this study's numbers.
pub fn monte_carlo_sample(study: &Study, index: usize, x: &mut [f64]) {
    let mut rng = ChaCha8Rng::seed_from_u64(study.seed);
    rng.set_stream(index as u64);
    for (x, v) in x.iter_mut().zip(&study.variables) {
        // 53 random bits, centred in their cell: strictly inside (0, 1).
        let u = ((rng.next_u64() >> 11) as f64 + 0.5) * 0.5f64.powi(53);
        *x = v.distribution.quantile(u);
    }
}

fn describe(study: &Study, x: &[f64]) -> String {
    study
        .variables
        .iter()
        .zip(x)
        .map(|(v, x)| format!("{} = {x}", v.parameter))
        .collect::<Vec<_>>()
        .join(", ")
}

fn finish(
    study: &Study,
    evaluator: Evaluator,
    (draws, values): (Vec<f64>, Vec<f64>),
    runs: usize,
    sobol_runs: Option<&[f64]>,
) -> Result<Results> {
    let outputs = evaluator.output_count();
    let column =
        |flat: &[f64], o: usize| -> Vec<f64> { flat.chunks(outputs).map(|row| row[o]).collect() };
    let summaries: Vec<Summary> = (0..outputs)
        .into_par_iter()
        .map(|o| Summary::of(&column(&values, o)))
        .collect();
    let n = values.len() / outputs.max(1);
    let limits = study
        .limits
        .iter()
        .map(|l| {
            let o = evaluator
                .outputs
                .iter()
                .position(|s| s.name == l.output)
                .unwrap_or_default();
            let count = values
                .chunks(outputs)
                .filter(|row| {
                    l.below.is_some_and(|b| row[o] < b) || l.above.is_some_and(|a| row[o] > a)
                })
                .count();
            Probability::of(count, n)
        })
        .collect();
    let sensitivity = match sobol_runs {
        Some(all) => (0..outputs)
            .into_par_iter()
            .map(|o| sobol::indices(&column(all, o), study.variables.len(), study.seed))
            .collect(),
        None => Vec::new(),
    };
    Ok(Results {
        outputs: evaluator.outputs,
        draws,
        values,
        runs,
        summaries,
        limits,
        sensitivity,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::progress::Tally;
    use std::path::Path;

    fn study() -> (Model, Study) {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/vane1958-uncertainty/model.toml");
        let model = Model::load(&path).unwrap();
        let study = Study::of(&model).unwrap();
        (model, study)
    }

    /// The GUI's cancel from another thread: the study stops with `Cancelled` at the next
    /// block of runs, long before its end.
    #[test]
    fn a_cancel_stops_the_study() {
        let (model, mut study) = study();
        study.samples = 1_000_000;
        let progress = Tally::default();
        let outcome = std::thread::scope(|s| {
            s.spawn(|| {
                while progress.done() == 0 {
                    std::thread::yield_now();
                }
                progress.cancel();
            });
            run(&model, &study, 2, &progress)
        });
        assert!(matches!(outcome, Err(Error::Cancelled)), "{outcome:?}");
        assert!(progress.done() < 100_000, "ran {} runs", progress.done());
    }
}
