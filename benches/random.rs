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
use std::path::Path;

fn model(dampers: bool) -> Model {
    let mut text = String::from(
        r#"title = "bench: six isolators"
[units]
length = "mm"
mass = "Mg"
time = "s"
[body]
mass = 0.02
cg = [150.0, 100.0, 80.0]
inertia = { xx = 90.0, yy = 140.0, zz = 180.0, xy = 3.0, xz = -4.0, yz = 2.0 }
[damping]
modal_ratio = 0.05
[[point]]
name = "connector"
position = [300.0, 100.0, 160.0]
[[excitation]]
name = "jet-z"
direction = [0.1, 0.2, 1.0]
asd = { profile = "MIL-STD-810G-jet" }
[frequencies]
start = 15.0
stop = 2000.0
step = 0.25
"#,
    );
    let positions = [
        [0.0, 0.0, 0.0],
        [300.0, 0.0, 10.0],
        [0.0, 200.0, 5.0],
        [300.0, 200.0, 0.0],
        [150.0, 0.0, 20.0],
        [150.0, 200.0, 15.0],
    ];
    for (i, p) in positions.iter().enumerate() {
        let k = 600.0 + 40.0 * i as f64;
        text.push_str(&format!(
            "[[isolator]]\nname = \"I{i}\"\nposition = [{}, {}, {}]\naxial = [0.1, -0.2, 1.0]\nradial = [1.0, 0.0, -0.1]\nstiffness = {{ p = {k}, q = {}, r = {} }}\n",
            p[0],
            p[1],
            p[2],
            0.5 * k,
            0.4 * k
        ));
        if dampers {
            text.push_str(&format!(
                "damping = {{ p = {}, q = {}, r = {} }}\n",
                0.03 * k / 100.0,
                0.02 * k / 100.0,
                0.01 * k / 100.0
            ));
        }
    }
    Model::from_toml(&text, Path::new("bench.toml"), String::new()).unwrap()
}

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
