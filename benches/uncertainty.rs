//! One uncertainty sample of the 6-isolator, 7941-frequency model of `benches/random.rs` with its
//! 3 outputs (CG and connector acceleration along z, isolator I0's deflection): the draws applied
//! to a copy of the model, the matrices, the modes and the grid-rule RMS. Then a 2000-sample
//! study on 1 and on 2 threads: the samples per second the note reports are 2000 over its time.

use criterion::{Criterion, criterion_group, criterion_main};
use isoverify::progress::Tally;
use isoverify::uncertainty::{self, Evaluator, Study};
use std::hint::black_box;

mod common;

const SECTION: &str = r#"
[uncertainty]
samples = 2000
seed = 5
outputs = ["rms.jet-z.cg.acceleration.T3", "rms.jet-z.connector.acceleration.T3", "rms.jet-z.isolator:I0.deflection.p"]
[[uncertainty.parameter]]
target = "isolator.*.stiffness"
distribution = "normal"
cov = 0.1
"#;

fn bench(c: &mut Criterion) {
    let model = common::model_with(false, SECTION);
    let study = Study::of(&model).unwrap();
    let evaluator = Evaluator::new(&model, &study).unwrap();
    let mut ws = evaluator.workspace();
    let x = [1.05, 0.97, 1.1, 0.92, 1.0, 1.03];
    let mut out = [0.0; 3];
    c.bench_function("uncertainty/sample", |b| {
        b.iter(|| {
            evaluator
                .evaluate(black_box(&x), &mut ws, &mut out)
                .unwrap()
        })
    });
    let mut group = c.benchmark_group("uncertainty/study-2000");
    group.sample_size(10);
    for threads in [1, 2] {
        group.bench_function(format!("threads-{threads}"), |b| {
            b.iter(|| uncertainty::run(&model, &study, threads, &Tally::default()).unwrap())
        });
    }
    group.finish();
}

// No plots: criterion's plotting backend needs system fonts the build machines may lack.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
