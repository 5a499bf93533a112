//! The decoupling problem of SPEC §12 (four mounts at (±100, ±80, −40) mm, r = 0.4, tilt in
//! 0..30° about y, maximise the kinetic-energy fraction of the x mode): one design evaluation
//! (apply the tilt, solve the modes, measure) and the whole search (differential evolution and
//! the COBYLA polish). Evaluations per second = 1 / the first figure.

use criterion::{Criterion, criterion_group, criterion_main};
use isoverify::model::Model;
use isoverify::optimise::{Evaluator, Problem, apply_all, optimise};
use isoverify::progress::Tally;
use std::hint::black_box;

fn model_file() -> std::path::PathBuf {
    let mut text = String::from(
        "title = \"bench: decoupling tilt\"\n[units]\nlength = \"mm\"\nmass = \"Mg\"\ntime = \"s\"\n\
         [body]\nmass = 0.01\ncg = [0.0, 0.0, 0.0]\ninertia = { xx = 30.0, yy = 40.0, zz = 50.0 }\n",
    );
    for (name, sx, sy) in [
        ("A", 1.0, 1.0),
        ("B", 1.0, -1.0),
        ("C", -1.0, 1.0),
        ("D", -1.0, -1.0),
    ] {
        text.push_str(&format!(
            "[[isolator]]\nname = \"{name}\"\nposition = [{}, {}, -40.0]\naxial = [0.0, 0.0, 1.0]\n\
             stiffness = {{ axial = 100.0, radial = 40.0 }}\n",
            sx * 100.0,
            sy * 80.0
        ));
    }
    text.push_str(
        "[optimise]\nmax_evaluations = 600\n[[optimise.variable]]\nname = \"tilt\"\nkind = \"tilt\"\n\
         isolators = [\"C\", \"D\"]\nmirror = [\"A\", \"B\"]\naxis = [0.0, 1.0, 0.0]\nrange_deg = [0.0, 30.0]\n\
         [[optimise.objective]]\nkind = \"decoupling\"\ndof = \"x\"\n",
    );
    let path = std::env::temp_dir().join(format!(
        "isoverify-bench-optimise-{}.toml",
        std::process::id()
    ));
    std::fs::write(&path, text).expect("write the bench model");
    path
}

fn bench(c: &mut Criterion) {
    let path = model_file();
    let model = Model::load(&path).expect("bench model");
    let problem = Problem::load(&path, &model).expect("bench problem");
    let evaluator = Evaluator::new(&model, &problem).expect("evaluator");
    let mut group = c.benchmark_group("optimise");
    group.bench_function("decoupling-evaluation", |b| {
        b.iter(|| {
            let design = apply_all(&problem.variables, black_box(&[12.5]), &model);
            evaluator.evaluate_design(&design).expect("evaluation")
        })
    });
    group.sample_size(20);
    group.bench_function("decoupling-search", |b| {
        b.iter(|| optimise(&model, black_box(&problem), &Tally::default()).expect("search"))
    });
    group.finish();
    let _ = std::fs::remove_file(path);
}

criterion_group!(benches, bench);
criterion_main!(benches);
