//! One shock solve of the 6-isolator bench model (benches/common): a 6 g 11 ms half-sine along
//! the bench's skewed direction, every output's history over the default window (the pulse plus
//! ten periods of mode 1) with its peaks refined between samples. "modal" is the proportional
//! damping path, "direct" the 6×6 system the dampers call for; "srs" adds the maximax SRS of the
//! input and of every translational acceleration (1/12 octave, 1 to 2000 Hz).

use criterion::{Criterion, criterion_group, criterion_main};
use isoverify::shock::solve_shock;
use isoverify::solve::solve_modes;
use std::hint::black_box;

mod common;
use common::model_with;

const SHOCK: &str = r#"
[[shock]]
name = "half-sine"
direction = [0.1, 0.2, 1.0]
pulse = { shape = "half-sine", peak = 6.0, unit = "g", duration_ms = 11.0 }
srs = { min_hz = 1000.0, max_hz = 1001.0 }
[[shock]]
name = "half-sine-srs"
direction = [0.1, 0.2, 1.0]
pulse = { shape = "half-sine", peak = 6.0, unit = "g", duration_ms = 11.0 }
"#;

fn bench(c: &mut Criterion) {
    for (name, dampers) in [("shock/modal", false), ("shock/direct", true)] {
        let model = model_with(dampers, SHOCK);
        let modes = solve_modes(&model).unwrap();
        c.bench_function(name, |b| {
            b.iter(|| solve_shock(black_box(&model), &modes, &model.shocks[0]).unwrap())
        });
    }
    let model = model_with(false, SHOCK);
    let modes = solve_modes(&model).unwrap();
    c.bench_function("shock/modal+srs", |b| {
        b.iter(|| solve_shock(black_box(&model), &modes, &model.shocks[1]).unwrap())
    });
}

// No plots: criterion's plotters backend draws its figures with a system font, and where none is
// installed (this build machine, CI images) it panics with FontError(FontUnavailable) after the
// measurements. The numbers and the saved baselines do not need the plots.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
