//! The stand-in for an MSC/NX Nastran run that `tests/verify_op2.rs` hands to `verify`: the
//! decks' requests, the native solution there, OP2s written from it in the tables and 32-bit
//! reals (f32) Nastran writes, and a script that copies each run its OP2.

use crate::common::*;
use crate::op2_writer::{Op2Writer, W, real_row, table3};
use isoverify::model::Model;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const TITLE: &str = "VANE 1958";
const COMPONENTS: [&str; 6] = ["T1", "T2", "T3", "R1", "R2", "R3"];

/// A stand-in `nastran` in `dir`: it prints an f06 with no results beside the deck and copies
/// the OP2 of the first `(pattern, op2)` whose shell pattern matches the deck's name.
pub fn stand_in_nastran(dir: &Path, op2_by_deck: &[(&str, &Path)]) -> PathBuf {
    let mut script = String::from(
        "#!/bin/sh\nstem=$(basename \"$1\" .bdf)\nprintf '1    MSC.NASTRAN JOB   DECEMBER 29, 2015  MSC.NASTRAN  6/17/05   PAGE     1\\n' > \"$stem.f06\"\ncase \"$stem\" in\n",
    );
    for (pattern, op2) in op2_by_deck {
        script += &format!("  {pattern}) cp '{}' \"$stem.op2\" ;;\n", op2.display());
    }
    script += "esac\n";
    let path = dir.join("nastran.sh");
    write_script(&path, &script);
    path
}

/// The native modes (`isoverify modes --json`).
pub fn native_modes(model: &Path) -> Vec<Value> {
    let out = isoverify(&["modes", model.to_str().unwrap(), "--json"]);
    assert_exit(&out, 0);
    let native: Value = serde_json::from_str(&stdout(&out)).unwrap();
    native["modes"].as_array().unwrap().clone()
}

/// LAMA, as SOL 103 and SOL 111 write it: (mode, extraction order, eigenvalue, radians, cycles,
/// generalised mass and stiffness) per mode.
fn lama(w: &mut Op2Writer<Vec<u8>>, modes: &[Value]) {
    w.begin_table("LAMA");
    w.block(&table3(21, 6, 0, W::I(0), W::I(0), 0, 0, 7, TITLE));
    let mut rows = Vec::new();
    for (i, m) in modes.iter().enumerate() {
        let f = |k: &str| W::F(m[k].as_f64().unwrap());
        rows.extend([W::I(i as i64 + 1), W::I(i as i64 + 1), f("eigenvalue")]);
        rows.extend([
            f("angular_frequency"),
            f("frequency_hz"),
            f("generalized_mass"),
        ]);
        rows.push(f("generalized_stiffness"));
    }
    w.block(&rows);
    w.end_table();
}

/// The modes run's OP2: LAMA and the CG's mode shapes in OUGV1.
pub fn modes_op2(modes: &[Value]) -> Vec<u8> {
    let mut w = Op2Writer::new(Vec::new(), false, 4);
    w.header("XXXXXXXX");
    lama(&mut w, modes);
    w.begin_table("OUGV1");
    for (i, m) in modes.iter().enumerate() {
        let eigenvalue = W::F(m["eigenvalue"].as_f64().unwrap());
        w.block(&table3(
            21,
            7,
            1,
            W::I(i as i64 + 1),
            eigenvalue,
            0,
            1,
            8,
            TITLE,
        ));
        let shape: Vec<f64> = m["shape"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let mut row = Vec::new();
        real_row(1, 1, std::array::from_fn(|c| shape[c]), &mut row);
        w.block(&row);
    }
    w.end_table();
    w.finish();
    w.into_inner()
}

/// What a random deck asks for: the FREQ1 frequencies, and the XY requests as (quantity as the
/// OP2 and the native solution name it, grid, component).
pub struct Requests {
    pub frequencies: Vec<f64>,
    pub curves: Vec<(&'static str, u32, u32)>,
}

fn requests_of(deck: &str) -> Requests {
    let bulk = &deck[deck.find("BEGIN BULK").unwrap()..];
    let frequency_cards: Vec<&str> = bulk.lines().filter(|l| l.starts_with("FREQ")).collect();
    assert_eq!(frequency_cards.len(), 1, "{frequency_cards:?}");
    // FREQ1* in large field: SID, F1, DF, NDF in 16 columns each.
    let card = frequency_cards[0];
    assert!(card.starts_with("FREQ1*"), "{card}");
    let field = |i: usize| card[8 + 16 * i..24 + 16 * i].trim();
    let (f1, df): (f64, f64) = (field(1).parse().unwrap(), field(2).parse().unwrap());
    let ndf: usize = field(3).parse().unwrap();
    let frequencies = (0..=ndf).map(|k| f1 + df * k as f64).collect();

    let mut curves = Vec::new();
    for line in deck.lines().map(str::trim) {
        let Some(rest) = line.strip_prefix("XYPRINT ") else {
            continue;
        };
        let mut parts = rest.split('/').map(str::trim);
        let head: Vec<&str> = parts.next().unwrap().split_whitespace().collect();
        assert_eq!(head[1], "PSDF", "{line}");
        let quantity = match head[0] {
            "DISP" => "displacement",
            "VELO" => "velocity",
            "ACCE" => "acceleration",
            other => panic!("XY request for {other}"),
        };
        for item in parts {
            let (grid, component) = item.trim_end_matches(')').split_once("(T").unwrap();
            curves.push((quantity, grid.parse().unwrap(), component.parse().unwrap()));
        }
    }
    Requests {
        frequencies,
        curves,
    }
}

/// The response point of a grid of the harness's numbering: GRID 1 the CG, 300+j point j.
pub fn point_of(model: &Model, grid: u32) -> String {
    match grid {
        1 => "cg".into(),
        _ => model.points[grid as usize - 301].name.clone(),
    }
}

/// The native random response (`isoverify random`): PSD curves from `--psd-csv` by
/// "point/quantity/component" with their units, the frequencies, and RMS values from `--json`.
#[derive(Clone)]
pub struct NativeRandom {
    pub frequencies: Vec<f64>,
    pub psd: BTreeMap<String, (String, Vec<f64>)>,
    pub rms: BTreeMap<String, f64>,
}

fn native_random(model: &Path, dir: &Path, excitation: &str) -> NativeRandom {
    let csv_dir = dir.join("native-psd");
    let out = isoverify(&[
        "random",
        model.to_str().unwrap(),
        "--json",
        "--psd-csv",
        csv_dir.to_str().unwrap(),
    ]);
    assert_exit(&out, 0);
    let json: Value = serde_json::from_str(&stdout(&out)).unwrap();
    let rms = json["responses"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["excitation"] == excitation)
        .map(|r| {
            let key = format!(
                "{}/{}/{}",
                r["point"].as_str().unwrap(),
                r["quantity"].as_str().unwrap(),
                r["component"].as_str().unwrap()
            );
            (key, r["rms"].as_f64().unwrap())
        })
        .collect();
    let csv = std::fs::read_to_string(csv_dir.join(format!("{excitation}.csv"))).unwrap();
    let mut lines = csv.lines();
    // Columns "point/quantity/component [units]" after the frequency.
    let columns: Vec<(String, String)> = lines
        .next()
        .unwrap()
        .split(',')
        .skip(1)
        .map(|c| {
            let (key, units) = c.split_once(" [").unwrap();
            (key.to_string(), units.trim_end_matches(']').to_string())
        })
        .collect();
    let mut frequencies = Vec::new();
    let mut values = vec![Vec::new(); columns.len()];
    for line in lines {
        let mut cells = line.split(',').map(|c| c.parse::<f64>().unwrap());
        frequencies.push(cells.next().unwrap());
        for (column, v) in values.iter_mut().zip(cells) {
            column.push(v);
        }
    }
    let psd = columns
        .into_iter()
        .zip(values)
        .map(|((key, units), v)| (key, (units, v)))
        .collect();
    NativeRandom {
        frequencies,
        psd,
        rms,
    }
}

/// The table code of a quantity: 1 displacement, 10 velocity, 11 acceleration.
fn quantity_code(quantity: &str) -> i64 {
    match quantity {
        "displacement" => 1,
        "velocity" => 10,
        _ => 11,
    }
}

/// NX's random table codes of a quantity: sort code 4 (SORT1, random), PSD 6xx, RMS 8xx.
fn nx_random_code(statistic: i64, quantity: &str) -> i64 {
    4000 + statistic * 100 + quantity_code(quantity)
}

/// The random run's OP2 as NX writes it: LAMA, then OUGPSD1 with one block per quantity and
/// frequency (a row per requested grid, all six components), then OUGRMS1 with one block per
/// quantity.
pub fn random_op2(run: &RandomRun, native: &NativeRandom) -> Vec<u8> {
    let RandomRun {
        model,
        modes,
        requests,
        ..
    } = run;
    let mut w = Op2Writer::new(Vec::new(), false, 4);
    w.header("NX10.1");
    lama(&mut w, modes);
    let mut quantities: Vec<&str> = requests.curves.iter().map(|c| c.0).collect();
    quantities.dedup();
    let mut grids: Vec<u32> = requests.curves.iter().map(|c| c.1).collect();
    grids.sort();
    grids.dedup();
    let key = |grid: u32, quantity: &str, c: usize| {
        // A point of the rigid body turns with it: the native solution gives its translations,
        // the CG its rotations.
        let point = if c < 3 {
            point_of(model, grid)
        } else {
            "cg".into()
        };
        format!("{point}/{quantity}/{}", COMPONENTS[c])
    };
    w.begin_table("OUGPSD1");
    for &quantity in &quantities {
        for (k, &f) in requests.frequencies.iter().enumerate() {
            let code = nx_random_code(6, quantity);
            w.block(&table3(50, code, 1, W::F(f), W::I(0), 0, 1, 8, TITLE));
            let mut rows = Vec::new();
            for &grid in &grids {
                let values = std::array::from_fn(|c| native.psd[&key(grid, quantity, c)].1[k]);
                real_row(grid as i64, 1, values, &mut rows);
            }
            w.block(&rows);
        }
    }
    w.end_table();
    w.begin_table("OUGRMS1");
    for &quantity in &quantities {
        let code = nx_random_code(8, quantity);
        w.block(&table3(50, code, 1, W::F(0.0), W::I(0), 0, 1, 8, TITLE));
        let mut rows = Vec::new();
        for &grid in &grids {
            let values = std::array::from_fn(|c| native.rms[&key(grid, quantity, c)]);
            real_row(grid as i64, 1, values, &mut rows);
        }
        w.block(&rows);
    }
    w.end_table();
    w.finish();
    w.into_inner()
}

/// The random run's OP2 as MSC writes the deck's XY requests with PARAM,POST,-1: LAMA, then the
/// PSDF table, one block per requested curve (word 5 the grid, word 6 the component, word 8 its
/// RMS) holding (frequency, PSD) pairs.
pub fn psdf_op2(run: &RandomRun, native: &NativeRandom) -> Vec<u8> {
    let mut w = Op2Writer::new(Vec::new(), false, 4);
    w.header("XXXXXXXX");
    lama(&mut w, &run.modes);
    w.begin_table("PSDF");
    for &(quantity, grid, component) in &run.requests.curves {
        let key = format!(
            "{}/{quantity}/{}",
            point_of(&run.model, grid),
            COMPONENTS[component as usize - 1]
        );
        // Sort code 2 (SORT2): 2011 for acceleration, as pyNastran reads MSC's.
        let code = 2000 + quantity_code(quantity);
        let word5 = W::I(grid as i64 * 10);
        let mut t3 = table3(50, code, 0, word5, W::I(component as i64), 0, 1, 2, TITLE);
        t3[7] = W::F(native.rms[&key]);
        w.block(&t3);
        let pairs: Vec<W> = run
            .requests
            .frequencies
            .iter()
            .zip(&native.psd[&key].1)
            .flat_map(|(&f, &v)| [W::F(f), W::F(v)])
            .collect();
        w.block(&pairs);
    }
    w.end_table();
    w.finish();
    w.into_inner()
}

/// One random run to stand in for: its deck, what the deck asks for, the native solution there,
/// and where the stand-in finds its OP2.
pub struct RandomRun {
    pub model: Model,
    pub modes: Vec<Value>,
    pub excitation: String,
    pub deck: String,
    pub requests: Requests,
    pub native: NativeRandom,
    pub op2: PathBuf,
}

/// Writes the random decks of `model` (`isoverify deck`), the modes run's OP2 and each random
/// run's OP2 from the native solution at its deck's frequencies and grids, and a stand-in
/// `nastran` that hands each run its OP2.
pub fn random_runs(dir: &Path, model: &Path) -> (Vec<RandomRun>, PathBuf) {
    let deck_dir = dir.join("deck");
    let out = isoverify(&[
        "deck",
        model.to_str().unwrap(),
        "--dialect",
        "msc",
        "--analysis",
        "random",
        "-o",
        deck_dir.to_str().unwrap(),
    ]);
    assert_exit(&out, 0);
    let modes = native_modes(model);
    let modes_path = dir.join("modes.op2");
    std::fs::write(&modes_path, modes_op2(&modes)).unwrap();
    let loaded = Model::load(model).unwrap();
    let runs: Vec<RandomRun> = loaded
        .excitations
        .iter()
        .map(|e| {
            let name = format!("model_msc_random_{}.bdf", e.name);
            let deck = std::fs::read_to_string(deck_dir.join(&name)).unwrap();
            assert!(
                deck.contains("PARAM*              POST              -1"),
                "{deck}"
            );
            let requests = requests_of(&deck);
            let native = native_random(model, dir, &e.name);
            assert_eq!(native.frequencies, requests.frequencies, "{name}");
            let run = RandomRun {
                model: loaded.clone(),
                modes: modes.clone(),
                excitation: e.name.clone(),
                deck,
                requests,
                native,
                op2: dir.join(format!("random_{}.op2", e.name)),
            };
            std::fs::write(&run.op2, random_op2(&run, &run.native)).unwrap();
            run
        })
        .collect();
    let patterns: Vec<String> = runs
        .iter()
        .map(|r| format!("*_random_{}", r.excitation))
        .collect();
    let mut op2_by_deck = vec![("*_modes", modes_path.as_path())];
    op2_by_deck.extend(
        patterns
            .iter()
            .zip(&runs)
            .map(|(p, r)| (p.as_str(), r.op2.as_path())),
    );
    let stand_in = stand_in_nastran(dir, &op2_by_deck);
    (runs, stand_in)
}
