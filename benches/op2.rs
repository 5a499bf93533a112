//! OP2 reading speed on a synthetic file of about 520 MB written by the test-only writer:
//! 100 000 grids × 100 real modes (LAMA and OUGV1), and a long NX-style random SORT2 table
//! (OUGPSD2, acceleration PSD of 5 000 grids at 1 200 frequencies) with its OUGRMS1. The file
//! is read from the page cache (it was just written) and stays at the printed path so that
//! pyNastran's `read_op2` can be timed on the same bytes. Also times the largest sample file,
//! `fe-corpus/op2/random_test_nx.op2` (3.2 MB). Reports GB/s.
//!
//! Measured on the 2-core machine while another build ran (load 4.4), before and after the
//! compact result model (values contiguous, f32 kept, grids shared by the modes): the library
//! read 259 ms (1.99 GB/s) before, 187 ms (2.76 GB/s) after; `isoverify parse FILE > /dev/null`
//! 0.78–0.87 s and 1.2 GB peak before, 0.37–0.38 s and 415 MB after; `parse --json` 19.8 s and
//! 6.6 GB before, 18.4 s and 415 MB after (streamed); pyNastran 1.4.1 `read_op2` 2.85 s, 468 MB.
//! The corpus file: 1.01 GiB/s before, 0.94 GiB/s after.
//!
//! Issue #21's third round (one bounds check per row, a long record read no further than its
//! end), same machine, load 3.6–9.5 (two other builders), before and after beside each other:
//! the library read 148.7 ms (3.23 GiB/s) once at load 3.6, and 212–221 ms (2.17–2.26 GiB/s)
//! before and after at load 5–9.5: the spread is the load's, no change was measurable.
//! `isoverify parse FILE > /dev/null`, 7 runs each, alternating: 0.28 s CPU (user + sys),
//! 0.43 s wall, 415 MB peak, before and after alike; `--json` 415 MB peak.
//! pyNastran 1.4.1 in the same minute: `read_op2` 2.85–2.99 s wall, 1.9 s CPU (after a 0.8 s
//! import); the whole process 3.8–4.1 s wall, 2.5–2.6 s CPU, 468 MB. The command is 6.8× faster
//! than `read_op2` (CPU or wall) and 9× than the process. perf of the command: 35 % the kernel
//! zeroing and faulting in the 408 MB of results, 13 % its copy of the file into the read
//! buffer, 25 % decoding (bound by the stores to fresh pages), 3 % freeing at exit.
//!
//! Issue #21's fourth round (a long mode shape's values written in two halves on rayon's
//! threads, table 3's text read only until a table has its heading, `parse` not freeing its
//! results at exit), same machine, the other core busy with another build most of the time
//! (load 1.5–4), before and after alternating, `perf stat -r 7`: at load 1.5, 313–335 ms CPU and
//! 0.33–0.36 s wall before, 281–300 ms CPU and 0.29–0.31 s wall after, 103 200 minor faults
//! and 416–418 MB peak both; pyNastran 1.4.1 `read_op2` in the same minute 2.11 s wall, so the
//! command is 7× faster (not yet the 10× the issue asks). At load 3.2: 346–352 ms CPU and
//! 0.40 s before, 285–297 ms and 0.34–0.35 s after, `read_op2` 2.24 s (6.5×). At load 3.5–4
//! the gain shrinks to nothing (medians of 21 alternating runs: 0.45 s before, 0.47 s after):
//! the second half waits for a core. The exit free alone, at load 4: 325 ms CPU without it,
//! 342 ms with it. The library (this bench), after, at load 3–3.7: 210–239 ms (2.0–2.3 GiB/s);
//! no quiet minute came to measure it against the 3.28 GiB/s it read quiet before.
//! Tried and dropped: reading on a second thread in batches of whole records while decoding
//! (either way round) cost 45 % more CPU, likely because the batches in flight (5 × up to
//! 4 MB) fall out of the caches between the core that copies them in and the one that reads
//! them, where one reused buffer stays warm; decoding on the spawned thread also puts the
//! results in a glibc thread arena, which grows by one `mprotect` per page (35 000 calls), and
//! reading on it needs `Send` readers (`parse_reader`'s bound). Huge pages on a mode shape's
//! values (2.4 MB, mapped at any alignment) would rarely hold an aligned 2 MB page. A 256 KB
//! read buffer: no change.
//! Then on a quiet minute (load 0.6–1.5, after the other build ended): the two halves gained
//! nothing through the command (0.29–0.31 s wall with and without them, alternating) and cost
//! the library read 38 % (this bench: 203 ms, 2.37 GiB/s, with them; 149 ms, 3.22 GiB/s,
//! without; in its steady state calloc must clear reused memory before the halves write it), so
//! they were taken out again; the lazy table-3 text and the exit without freeing stay. The
//! command then: 0.28–0.34 s wall, 0.30 s CPU, 416 MB peak, against `read_op2` 2.0–2.18 s in
//! the same minutes: 6.4–7.3× (the issue asks 10×). The library before this round, quiet:
//! 146 ms (3.28 GiB/s).
//! Tried and dropped after that: a global allocator mapping blocks of 2 MiB and more at 2 MiB
//! boundaries with `MADV_HUGEPAGE` (THP is in `madvise` mode here). Run after run it cut the
//! faults from 103 000 to 38 500 and the command from 0.29 to 0.25 s wall (median of 11, 416 MB
//! peak either way), but a run after a pause of a few seconds took 0.39–0.50 s against 0.32–0.36 s
//! for the system allocator: on this virtual machine fresh huge pages are slow to come by. A
//! growing vector on huge pages also holds its unused capacity (the mode-shape f06: 43 -> 60 MB).

#[path = "../tests/suite/common/op2_writer.rs"]
mod op2_writer;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use isoverify::nastran::results::{ParseOptions, parse_file};
use op2_writer::{Op2Writer, W, table3};
use std::hint::black_box;
use std::io::BufWriter;
use std::path::Path;

const GRIDS: i64 = 100_000;
const MODES: i64 = 100;
const RANDOM_GRIDS: i64 = 5_000;
const FREQUENCIES: i64 = 1_200;

fn write_synthetic(path: &Path) -> std::io::Result<u64> {
    let file = std::fs::File::create(path)?;
    let mut w = Op2Writer::new(BufWriter::with_capacity(1 << 20, file), false, 4);
    w.header("NX2019.2");
    let frequency = |mode: i64| 5.0 * mode as f64;
    let lambda = |mode: i64| (frequency(mode) * std::f64::consts::TAU).powi(2);
    w.begin_table("LAMA");
    w.block(&table3(21, 6, 0, W::I(0), W::I(0), 0, 0, 7, "SYNTHETIC"));
    let mut rows = Vec::new();
    for m in 1..=MODES {
        let l = lambda(m);
        rows.extend([
            W::I(m),
            W::I(m),
            W::F(l),
            W::F(l.sqrt()),
            W::F(frequency(m)),
        ]);
        rows.extend([W::F(1.0), W::F(l)]);
    }
    w.block(&rows);
    w.end_table();
    let mut bytes = Vec::new();
    w.begin_table("OUGV1");
    for m in 1..=MODES {
        w.block(&table3(
            21,
            7,
            1,
            W::I(m),
            W::F(lambda(m)),
            0,
            1,
            8,
            "SYNTHETIC",
        ));
        bytes.clear();
        for g in 1..=GRIDS {
            let x = g as f64 / GRIDS as f64;
            let mut row = vec![W::I(g * 10), W::I(1)];
            row.extend((0..6).map(|c| W::F(((x + c as f64) * m as f64).sin())));
            w.encode(&row, &mut bytes);
        }
        w.block_bytes(&bytes);
    }
    w.end_table();
    w.begin_table("OUGPSD2");
    for g in 1..=RANDOM_GRIDS {
        w.block(&table3(
            50,
            6611,
            1,
            W::I(g * 10),
            W::I(0),
            0,
            1,
            8,
            "SYNTHETIC",
        ));
        bytes.clear();
        for k in 0..FREQUENCIES {
            let f = 10.0 + k as f64;
            let mut row = vec![W::F(f), W::I(1)];
            row.extend((0..6).map(|c| W::F(1e-3 * (1.0 + c as f64) / (1.0 + f * 1e-2))));
            w.encode(&row, &mut bytes);
        }
        w.block_bytes(&bytes);
    }
    w.end_table();
    w.begin_table("OUGRMS1");
    w.block(&table3(50, 4811, 1, W::I(0), W::I(0), 0, 1, 8, "SYNTHETIC"));
    bytes.clear();
    for g in 1..=RANDOM_GRIDS {
        let mut row = vec![W::I(g * 10), W::I(1)];
        row.extend((0..6).map(|c| W::F(1.0 + c as f64)));
        w.encode(&row, &mut bytes);
    }
    w.block_bytes(&bytes);
    w.end_table();
    w.finish();
    drop(w);
    Ok(std::fs::metadata(path)?.len())
}

fn bench(c: &mut Criterion) {
    let path = std::env::temp_dir().join("isoverify-bench-synthetic.op2");
    let size = match write_synthetic(&path) {
        Ok(n) => n,
        Err(e) => {
            eprintln!("cannot write {}: {e}", path.display());
            return;
        }
    };
    eprintln!(
        "synthetic OP2: {} ({:.1} MB); compare: time python -c \"from pyNastran.op2.op2 import read_op2; read_op2('{}')\"",
        path.display(),
        size as f64 / 1e6,
        path.display()
    );
    let mut group = c.benchmark_group("op2");
    group.sample_size(10);
    group.throughput(Throughput::Bytes(size));
    group.bench_function("modes_100k_grids_100_modes_and_sort2_psd_page_cache", |b| {
        b.iter(|| {
            let r = parse_file(&path, &ParseOptions::default());
            black_box(
                r.map(|r| r.eigenvectors.len() + r.curves.len())
                    .unwrap_or(0),
            )
        })
    });
    group.finish();
    // The largest sample file, when the corpus is at hand.
    let Some(corpus) = std::env::var_os("ISOVERIFY_FE_CORPUS") else {
        eprintln!("ISOVERIFY_FE_CORPUS unset: the corpus file is not timed");
        return;
    };
    let sample = Path::new(&corpus).join("op2/random_test_nx.op2");
    let Ok(size) = std::fs::metadata(&sample).map(|m| m.len()) else {
        eprintln!("{} missing", sample.display());
        return;
    };
    let mut group = c.benchmark_group("op2");
    group.throughput(Throughput::Bytes(size));
    group.bench_function("random_test_nx_page_cache", |b| {
        b.iter(|| {
            let r = parse_file(&sample, &ParseOptions::default());
            black_box(r.map(|r| r.curves.len()).unwrap_or(0))
        })
    });
    group.finish();
}

// No plots, as in benches/parse.rs.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
