//! Parsing speed on a synthetic MSC-layout f06: 50 000 grids × 20 modes of REAL EIGENVECTOR
//! tables (about 120 MB), with a page header and the repeated table heading every 50 rows as
//! MSC prints them. Reports MB/s from memory and from a file on disk; the file stays at the
//! printed path so `grep -c` can be timed on the same bytes.
//!
//! With `ISOVERIFY_FE_CORPUS` set, also a real NASTRAN-95 random run's output
//! (`nastran95/vane1958_random.out`, 1.3 MB: complex SORT2 acceleration and PSD curves)
//! repeated 80 times into a 106 MB file in the temp directory, never in the repo. Time the
//! command on it beside `wc -l` on the same file, as the goal is stated:
//! `hyperfine 'wc -l FILE' 'isoverify parse FILE > /dev/null'`.
//! Issue 21, one hyperfine run (10 runs each, 2 cores at load 11, so wall time is about twice
//! the CPU time): old reader 1.30 s wall / 0.62 s CPU (82 / 171 MB/s), new 0.73 s / 0.36 s
//! (145 / 293 MB/s), `wc -l` 0.061 s / 0.031 s: 12x `wc -l` (was 21x). Peak RSS 56 MB both
//! (the results: the compact model of issue 21's third part is not done). A 105 MB punch
//! (`msc/fsi.pch` x 860): old 1.07 s / 0.49 s, new 0.59 s / 0.38 s, `wc -l` 0.057 s.
//! The synthetic mode shapes: a row's grid was found by a search of the whole shape (about 53 s
//! per parse); by a grid map now 1.30 s from memory, 1.46 s from the file (92 / 82 MiB/s, load 7
//! on 2 cores; `isoverify parse` of the file 0.62 s CPU, 71 MB peak RSS).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use isoverify::nastran::results::{ParseOptions, parse_file, parse_reader};
use std::fmt::Write;
use std::hint::black_box;
use std::path::Path;

const GRIDS: u32 = 50_000;
const MODES: u32 = 20;
const ROWS_PER_PAGE: u32 = 50;

fn synthetic_f06() -> String {
    let mut s = String::with_capacity(130 * (GRIDS * MODES) as usize);
    let mut page = 1;
    let mut page_header = |s: &mut String| {
        let _ = writeln!(
            s,
            "1    SYNTHETIC ISOLATED BOX                                                DECEMBER  29, 2015  MSC.NASTRAN  6/17/05   PAGE {page:>5}"
        );
        s.push_str("0                                                                                                            SUBCASE 1\n");
        page += 1;
    };
    page_header(&mut s);
    s.push_str("                                              R E A L   E I G E N V A L U E S\n");
    for mode in 1..=MODES {
        let lambda = (f64::from(mode) * 10.0 * std::f64::consts::TAU).powi(2);
        let _ = writeln!(
            s,
            "{mode:>9}{mode:>10}        {lambda:.6E}        {:.6E}        {:.6E}        1.000000E+00        {lambda:.6E}",
            lambda.sqrt(),
            f64::from(mode) * 10.0
        );
    }
    for mode in 1..=MODES {
        let lambda = (f64::from(mode) * 10.0 * std::f64::consts::TAU).powi(2);
        for grid in 1..=GRIDS {
            if (grid - 1) % ROWS_PER_PAGE == 0 {
                page_header(&mut s);
                let _ = writeln!(s, "      EIGENVALUE =  {lambda:.6E}");
                let _ = writeln!(
                    s,
                    "          CYCLES =  {:.6E}         R E A L   E I G E N V E C T O R   N O . {mode:>10}",
                    f64::from(mode) * 10.0
                );
                s.push_str(" \n      POINT ID.   TYPE          T1             T2             T3             R1             R2             R3\n");
            }
            let x = f64::from(grid) / f64::from(GRIDS);
            let _ = write!(s, "{grid:>14}      G    ");
            for c in 0..6 {
                let v = ((x + f64::from(c)) * f64::from(mode)).sin() * 10f64.powi(c - 3);
                let _ = write!(s, "{v:>15.6E}");
            }
            s.push('\n');
        }
    }
    s.push_str("1                                        * * * END OF JOB * * *\n");
    s
}

fn bench(c: &mut Criterion) {
    let text = synthetic_f06();
    let path = std::env::temp_dir().join("isoverify-bench-synthetic.f06");
    if let Err(e) = std::fs::write(&path, &text) {
        eprintln!("cannot write {}: {e}", path.display());
        return;
    }
    eprintln!(
        "synthetic f06: {} ({:.1} MB); compare: time grep -c G {}",
        path.display(),
        text.len() as f64 / 1e6,
        path.display()
    );
    let mut group = c.benchmark_group("parse");
    group.sample_size(10);
    group.throughput(Throughput::Bytes(text.len() as u64));
    group.bench_function("msc_eigenvectors_50k_grids_20_modes_memory", |b| {
        b.iter(|| {
            let r = parse_reader(
                text.as_bytes(),
                Path::new("synthetic.f06"),
                &ParseOptions::default(),
            );
            black_box(r.map(|r| r.eigenvectors.len()).unwrap_or(0))
        })
    });
    group.bench_function("msc_eigenvectors_50k_grids_20_modes_file", |b| {
        b.iter(|| {
            let r = parse_file(&path, &ParseOptions::default());
            black_box(r.map(|r| r.eigenvectors.len()).unwrap_or(0))
        })
    });
    group.finish();
    vane_random_repeated(c);
}

/// The corpus' NASTRAN-95 random run repeated to about 100 MB, parsed from the file.
fn vane_random_repeated(c: &mut Criterion) {
    const COPIES: usize = 80;
    let Some(corpus) = std::env::var_os("ISOVERIFY_FE_CORPUS") else {
        eprintln!("ISOVERIFY_FE_CORPUS not set: the repeated NASTRAN-95 f06 bench is skipped");
        return;
    };
    let source = Path::new(&corpus).join("nastran95/vane1958_random.out");
    let one = match std::fs::read(&source) {
        Ok(bytes) => bytes,
        Err(e) => {
            eprintln!("cannot read {}: {e}", source.display());
            return;
        }
    };
    let path = std::env::temp_dir().join("isoverify-bench-vane1958-random-x80.f06");
    if let Err(e) = std::fs::write(&path, one.repeat(COPIES)) {
        eprintln!("cannot write {}: {e}", path.display());
        return;
    }
    eprintln!(
        "repeated f06: {} ({:.1} MB); compare: hyperfine 'wc -l {0}' 'isoverify parse {0} > /dev/null'",
        path.display(),
        (one.len() * COPIES) as f64 / 1e6,
    );
    let mut group = c.benchmark_group("parse");
    group.sample_size(10);
    group.throughput(Throughput::Bytes((one.len() * COPIES) as u64));
    group.bench_function("nastran95_vane1958_random_x80_file", |b| {
        b.iter(|| {
            let r = parse_file(&path, &ParseOptions::default());
            black_box(r.map(|r| r.curves.len()).unwrap_or(0))
        })
    });
    group.finish();
}

// No plots: criterion's plotters backend panics on text once the crate's own plotters
// features (ab_glyph) are unified in, and the MB/s figure is what this bench is for.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
