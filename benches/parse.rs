//! Parsing speed on a synthetic MSC-layout f06: 50 000 grids × 20 modes of REAL EIGENVECTOR
//! tables (about 120 MB), with a page header and the repeated table heading every 50 rows as
//! MSC prints them. Reports MB/s from memory and from a file on disk; the file stays at the
//! printed path so `grep -c` can be timed on the same bytes.
//!
//! With `ISOVERIFY_FE_CORPUS` set, also two corpus files repeated into the temp directory (never
//! into the repo): NASTRAN-95's random run `nastran95/vane1958_random.out` x 80 (106 MB) and MSC's
//! `msc/fsi.pch` x 860 (105 MB), each read by the library and by the command
//! `isoverify parse FILE > /dev/null` beside `wc -l FILE` in the same run, with the ratio printed.
//! Issue 21, measured with `/usr/bin/time` on 2 cores at load 7 (wall time is about twice the CPU
//! time there, so CPU is quoted): the f06 took 0.28 s user + 0.04 s system, 57 MB peak RSS before
//! this second round (hyperfine at load 1: 321 ms wall, 19.6x `wc -l`); after it 0.17 s +
//! 0.04 s (about 500 MB/s), 44 MB; this bench at load 7: 322 ms wall, 13.5x `wc -l`. The punch
//! then 0.17 s + 0.04 s, 64 MB; this bench at load 7: 306 ms, 12.9x `wc -l`.
//! Third round (f06 and punch grammars), CPU time (user + system, `perf stat` task-clock, mean of
//! 9 runs) of `isoverify parse FILE > /dev/null` beside `wc -l FILE` in the same run, 2 shared
//! cores at load 3.0 to 3.2; old = main before the round, new = after:
//! - f06 (106 MB): old 0.244 s (435 MB/s, 18.4x `wc -l` at 0.013 s), new 0.212 s (501 MB/s,
//!   16.0x), 43 MB peak RSS both;
//! - punch (105 MB): old 0.228 s (462 MB/s, 13.4x `wc -l` at 0.017 s), new 0.168 s (627 MB/s,
//!   9.9x), 62 MB both.
//!
//! This bench's own wall times of the new reader at load 4 to 5: 308 ms, 20.5x `wc -l` and
//! 243 ms, 16.5x (wall is inflated by the other builders there; `wc -l` is too short to be).
//! The goals (1 GB/s, 5x `wc -l`, 20 MB) are not met. The f06's time (perf, new): reading
//! numbers about 30% (each of about 3.5 M values read exactly into an `f64`), the per-line dispatch
//! to the open table 14%, finding and handing out lines 12%, the kernel's copy from the page cache
//! 6%, page faults of the growing results 5%, heading searches 5%; the punch's is in numbers and
//! lines most. The memory is the results': a complex point is about 190 bytes (twelve `f64` and
//! its names, subcase, frequency, mode and eigenvalue), 160 000 of them in the f06 (31 MB) and
//! 309 600 in the punch (59 MB); the read buffer is 64 KB.
//!
//! The synthetic mode shapes: a row's grid was found by a search of the whole shape (about 53 s
//! per parse); by a grid map 1.30 s from memory, 1.46 s from the file (92 / 82 MiB/s, load 7
//! on 2 cores; `isoverify parse` of the file 0.62 s CPU, 71 MB peak RSS); after the third round
//! 0.99 s and 1.03 s (121 / 116 MiB/s, load 4 to 5).
//!
//! Fourth round (printed decimals kept packed, complex results as columns, a curve's frequencies
//! shared with the curve before when the same), `perf stat` task-clock of `isoverify parse FILE >
//! /dev/null`, minimum of 11 alternating runs at load 0.8 (old = main before the round), peak
//! RSS by `/usr/bin/time` (KiB):
//! - f06 (106 MB): old 237 ms, new 239 ms (440 MB/s; `wc -l` 17.6 ms, 13.6x); 44 952 -> 19 856 KiB;
//! - punch (105 MB): old 188 ms, new 191 ms (550 MB/s; `wc -l` 19.3 ms, 9.9x); 63 300 -> 26 388 KiB;
//! - the synthetic mode shapes (126 MB): old 641 ms, new 456 ms; 63 980 -> 41 056 KiB.
//!
//! The f06's memory now: 160 000 complex points of 60 bytes (grid, type, frequency, twelve
//! packed values) 9.6 MB, 480 000 curve points 2.6 MB (two of three frequency columns shared),
//! and what `parse` of a one-line file takes, 5.5–7.9 MiB from run to run (the binary's pages
//! the kernel maps around each fault vary): the f06's peak was 19.4–21.2 MiB over the session,
//! so the 20 MB is met only on some runs; what the results add is 15.5 MiB (was 39).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use isoverify::nastran::results::{ParseOptions, parse_file, parse_reader};
use std::fmt::Write;
use std::hint::black_box;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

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
    repeated_corpus_files(c);
}

/// A corpus file repeated `copies` times into the temp directory (never into the repo).
fn repeated(relative: &str, copies: usize) -> Option<(std::path::PathBuf, u64)> {
    let Some(corpus) = std::env::var_os("ISOVERIFY_FE_CORPUS") else {
        eprintln!("ISOVERIFY_FE_CORPUS not set: the repeated {relative} bench is skipped");
        return None;
    };
    let source = Path::new(&corpus).join(relative);
    let one = std::fs::read(&source)
        .map_err(|e| eprintln!("cannot read {}: {e}", source.display()))
        .ok()?;
    let name = relative.replace(['/', '.'], "-");
    let path = std::env::temp_dir().join(format!("isoverify-bench-{name}-x{copies}"));
    let path = path.with_extension(Path::new(relative).extension()?);
    std::fs::write(&path, one.repeat(copies))
        .map_err(|e| eprintln!("cannot write {}: {e}", path.display()))
        .ok()?;
    let size = (one.len() * copies) as u64;
    eprintln!("{}: {:.1} MB", path.display(), size as f64 / 1e6);
    Some((path, size))
}

/// The corpus' NASTRAN-95 random run (`nastran95/vane1958_random.out`, 1.3 MB: complex SORT2
/// acceleration and PSD curves) repeated to about 106 MB, and an MSC punch (`msc/fsi.pch`)
/// repeated to about 105 MB: read by the library, and by the command beside `wc -l`.
fn repeated_corpus_files(c: &mut Criterion) {
    for (relative, copies) in [("nastran95/vane1958_random.out", 80), ("msc/fsi.pch", 860)] {
        let Some((path, size)) = repeated(relative, copies) else {
            continue;
        };
        let mut group = c.benchmark_group("parse");
        group.sample_size(10);
        group.throughput(Throughput::Bytes(size));
        group.bench_function(format!("{relative}_x{copies}_file"), |b| {
            b.iter(|| {
                let r = parse_file(&path, &ParseOptions::default());
                black_box(r.map(|r| r.curves.len()).unwrap_or(0))
            })
        });
        group.finish();
        command_beside_wc(c, &format!("{relative}_x{copies}"), &path, size);
    }
}

/// `isoverify parse FILE > /dev/null` and `wc -l FILE` timed in the same run, as the issue
/// states its goal (at most 5x `wc -l`, which touches every byte once), with the ratio printed.
fn command_beside_wc(c: &mut Criterion, name: &str, path: &Path, size: u64) {
    let run = |program: &str, args: &[&std::ffi::OsStr]| {
        let started = Instant::now();
        let status = Command::new(program)
            .args(args)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status();
        let ok = status.is_ok_and(|s| s.success());
        (ok, started.elapsed())
    };
    let isoverify = env!("CARGO_BIN_EXE_isoverify");
    let parse = || run(isoverify, &["parse".as_ref(), path.as_os_str()]);
    let wc = || run("wc", &["-l".as_ref(), path.as_os_str()]);
    if !parse().0 || !wc().0 {
        eprintln!("`isoverify parse` or `wc -l` failed on {}", path.display());
        return;
    }
    let mut group = c.benchmark_group("command");
    group.sample_size(10);
    group.throughput(Throughput::Bytes(size));
    group.bench_function(format!("isoverify_parse_{name}"), |b| b.iter(parse));
    group.bench_function(format!("wc_l_{name}"), |b| b.iter(wc));
    group.finish();
    // Interleaved runs, so both see the same load; the fastest of each is the least disturbed.
    let (mut ours, mut floor) = (Duration::MAX, Duration::MAX);
    for _ in 0..10 {
        ours = ours.min(parse().1);
        floor = floor.min(wc().1);
    }
    eprintln!(
        "{name}: isoverify parse {:.0} ms ({:.0} MB/s), wc -l {:.0} ms: {:.1}x wc -l",
        ours.as_secs_f64() * 1e3,
        size as f64 / 1e6 / ours.as_secs_f64(),
        floor.as_secs_f64() * 1e3,
        ours.as_secs_f64() / floor.as_secs_f64()
    );
}

// No plots: criterion's plotters backend panics on text once the crate's own plotters
// features (ab_glyph) are unified in, and the MB/s figure is what this bench is for.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
