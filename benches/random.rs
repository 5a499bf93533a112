//! One random solve of a 6-isolator model at 7941 frequencies (MIL-STD-810G jet, 15 to 2000 Hz in
//! 0.25 Hz steps) for 3 outputs: CG acceleration along the drive, a point's acceleration and an
//! isolator's deflection. "modal" is the proportional-damping path (modal ratio), "direct" the
//! complex 6×6 solve that isolator dampers call for. Each solve includes the ASD on the grid, the
//! PSDs, the grid-rule RMS and N0, and the converged rms_exact. "modal-grid" is the modal solve
//! without rms_exact — the ASD on the grid, the PSDs, the grid-rule RMS and N0 — which is what the
//! numpy figure of issue 3 (3.45 ms) measures.

use criterion::{Criterion, criterion_group, criterion_main};
use isoverify::model::Model;
use isoverify::solve::random::solve_random_grid;
use isoverify::solve::{Output, Quantity, outputs, solve_modes, solve_random_for};
use std::hint::black_box;

mod common;
use common::model;

fn three_outputs(model: &Model) -> Vec<Output> {
    let wanted = [
        ("cg", Quantity::Acceleration, "T3"),
        ("connector", Quantity::Acceleration, "T3"),
        ("isolator:I0", Quantity::Deflection, "p"),
    ];
    let all = outputs(model);
    wanted
        .iter()
        .map(|(p, q, c)| {
            all.iter()
                .find(|o| o.point == *p && o.quantity == *q && o.component == *c)
                .unwrap()
                .clone()
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    for (name, dampers) in [("random/modal", false), ("random/direct", true)] {
        let model = model(dampers);
        let modes = solve_modes(&model).unwrap();
        let grid = isoverify::model::frequency_grid(&model.frequencies, &modes.frequencies_hz());
        assert_eq!(grid.len(), 7941);
        let chosen = three_outputs(&model);
        let excitation = &model.excitations[0];
        c.bench_function(name, |b| {
            b.iter(|| {
                solve_random_for(
                    &model,
                    &modes,
                    excitation,
                    black_box(&grid),
                    model.rms_rule,
                    &chosen,
                )
                .unwrap()
            })
        });
        if !dampers {
            c.bench_function("random/modal-grid", |b| {
                b.iter(|| {
                    solve_random_grid(
                        &model,
                        &modes,
                        excitation,
                        black_box(&grid),
                        model.rms_rule,
                        &chosen,
                    )
                    .unwrap()
                })
            });
        }
    }
}

// No plots: criterion's plotting backend needs system fonts the build machines may lack.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
