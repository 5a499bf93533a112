//! MSC/NX decks: pyNastran (an independent reader) reads every generated deck with
//! cross-referencing and finds the model's mass, CG and inertia tensor, products included; the
//! cards the SOL 111 deck needs carry their types explicitly. Plus what every dialect promises:
//! the same bytes for the same model, and a refusal rather than a deck that means something else.

use crate::deck_common;

use deck_common::*;
use isoverify::model::Model;
use isoverify::nastran::Solver;
use isoverify::nastran::deck::field::FieldWidth;
use isoverify::nastran::deck::{Analysis, BaseDrive, DeckOptions, write_decks};
use isoverify::solve::solve_modes;
use std::path::Path;
use std::process::Command;

fn options(analysis: Analysis, base_drive: Option<BaseDrive>) -> DeckOptions {
    DeckOptions {
        analysis,
        width: FieldWidth::Large,
        base_drive,
    }
}

fn decks_text(
    model: &Model,
    dialect: Solver,
    options: DeckOptions,
) -> isoverify::Result<Vec<String>> {
    let modes = solve_modes(model).unwrap();
    Ok(write_decks(model, &modes, dialect, options)?
        .into_iter()
        .map(|d| d.text)
        .collect())
}

/// What tests/pynastran_mass.py prints for `deck`.
fn pynastran_json(python: &Path, deck: &Path) -> serde_json::Value {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/pynastran_mass.py");
    let out = command::run_ok(Command::new(python).arg(&script).arg(deck));
    let stdout = String::from_utf8_lossy(&out.stdout);
    serde_json::from_str(stdout.lines().last().unwrap_or("")).unwrap()
}

fn pynastran_reads(case: &str) {
    let test = format!("pyNastran mass properties {case}");
    let Some(python) = solver("ISOVERIFY_PYTHON", &test) else {
        return;
    };
    let model = fixture(case);
    let mut checked = 0;
    for (name, analysis, drive) in [
        ("modes", Analysis::Modes, None),
        ("random-spcd", Analysis::Random, Some(BaseDrive::Spcd)),
        (
            "random-large-mass",
            Analysis::Random,
            Some(BaseDrive::LargeMass),
        ),
    ] {
        let dir = scratch(&format!("msc-{case}-{name}"));
        for deck in write(&model, Solver::Msc, analysis, drive, &dir) {
            let json = pynastran_json(&python, &deck);
            let number = |v: &serde_json::Value| v.as_f64().unwrap();
            let b = &model.body;
            let mass = number(&json["mass"]);
            assert!(
                ((mass - b.mass) / b.mass).abs() < 1e-12,
                "{test}: mass {mass} vs {}",
                b.mass
            );
            let scale = b.cg.amax().max(1.0);
            for k in 0..3 {
                let c = number(&json["cg"][k]);
                assert!(
                    (c - b.cg[k]).abs() < 1e-12 * scale,
                    "{test}: cg[{k}] {c} vs {}",
                    b.cg[k]
                );
            }
            let tensor = b.inertia.tensor();
            let largest = tensor.amax();
            for i in 0..3 {
                for j in 0..3 {
                    let t = number(&json["tensor"][i][j]);
                    assert!(
                        (t - tensor[(i, j)]).abs() < 1e-12 * largest,
                        "{test} {}: inertia[{i}][{j}] {t} vs {}",
                        deck.display(),
                        tensor[(i, j)]
                    );
                }
            }
            let total = number(&json["total_mass"]);
            let expected = match drive {
                Some(BaseDrive::LargeMass) => {
                    b.mass * (1.0 + isoverify::nastran::deck::LARGE_MASS_FACTOR)
                }
                _ => b.mass,
            };
            assert!(
                ((total - expected) / expected).abs() < 1e-12,
                "{test}: total mass {total} vs {expected}"
            );
            checked += 1;
        }
    }
    eprintln!("{test}: {checked} decks read, mass properties equal the model's");
}

#[test]
fn pynastran_reads_vane1958() {
    pynastran_reads("vane1958");
}

#[test]
fn pynastran_reads_inclined() {
    pynastran_reads("inclined");
}

/// Viscous dampers (PBUSH B) and structural damping (PBUSH GE) land in the fields pyNastran
/// reads them from.
#[test]
fn pynastran_reads_dampers_and_structural_damping() {
    let test = "pyNastran PBUSH B and GE";
    let Some(python) = solver("ISOVERIFY_PYTHON", test) else {
        return;
    };
    let mut model = fixture("inclined");
    for (i, iso) in model.isolators.iter_mut().enumerate() {
        iso.damping = Some([0.08, [0.05, 0.06, 0.07, 0.03][i % 4], 0.04]);
    }
    model.damping.structural = Some(0.06);
    let dir = scratch("msc-damped");
    let decks = write(&model, Solver::Msc, Analysis::Random, None, &dir);
    let json = pynastran_json(&python, &decks[0]);
    for (i, iso) in model.isolators.iter().enumerate() {
        let p = &json["pbush"][(101 + i).to_string()];
        let values = |key: &str| -> Vec<f64> {
            p[key]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect()
        };
        assert_eq!(values("k")[..3], iso.stiffness, "{test}: isolator {i} K");
        assert_eq!(
            values("b")[..3],
            iso.damping.unwrap(),
            "{test}: isolator {i} B"
        );
        assert_eq!(values("ge"), vec![0.06; 6], "{test}: isolator {i} GE");
    }
    eprintln!(
        "{test}: K, B and GE of {} isolators read back",
        model.isolators.len()
    );
}

#[test]
fn random_deck_writes_every_type_explicitly() {
    let model = fixture("inclined");
    let decks = decks_text(&model, Solver::Msc, options(Analysis::Random, None)).unwrap();
    assert_eq!(decks.len(), model.excitations.len());
    let text = &decks[0];
    for needle in [
        "SOL 111", "TABDMP1*", "CRIT", "RLOAD2*", "ACCE", "TABRND1*", "LOG", "SPCD*", "RANDPS*",
    ] {
        assert!(text.contains(needle), "missing {needle}");
    }
    for q in ["DISP", "VELO", "ACCE"] {
        for g in [1, 301, 302] {
            for verb in ["XYPRINT", "XYPUNCH"] {
                let line = format!("{verb} {q} PSDF / {g}(T1) / {g}(T2) / {g}(T3)");
                assert!(text.contains(&line), "missing {line}");
            }
        }
    }
    let large = decks_text(
        &model,
        Solver::Msc,
        options(Analysis::Random, Some(BaseDrive::LargeMass)),
    )
    .unwrap();
    assert!(
        large[0].contains("DAREA*") && large[0].contains("RLOAD1*") && !large[0].contains("SPCD")
    );
}

#[test]
fn same_model_same_bytes() {
    for case in ["vane1958", "inclined"] {
        let model = fixture(case);
        for dialect in [Solver::Msc, Solver::Mystran, Solver::Nastran95] {
            for analysis in [Analysis::Modes, Analysis::Random] {
                let a = decks_text(&model, dialect, options(analysis, None));
                let b = decks_text(&model, dialect, options(analysis, None));
                match (a, b) {
                    (Ok(a), Ok(b)) => assert_eq!(a, b),
                    (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string()),
                    _ => panic!("{case}: one run wrote, the other refused"),
                }
            }
        }
    }
}

/// Fixed-format readers look at 80 columns only: no line of any deck may pass them, even with
/// many response points (a long SET list) and long names.
#[test]
fn every_line_fits_80_columns() {
    let mut crowded = fixture("inclined");
    let template = crowded.points[0].clone();
    for j in 0..60 {
        let mut p = template.clone();
        p.name = format!("a-rather-long-response-point-name-number-{j}");
        p.position.x += j as f64;
        crowded.points.push(p);
    }
    crowded.excitations[0].name =
        "a-very-long-excitation-name-that-goes-on-and-on-and-on-and-on".into();
    for model in [fixture("vane1958"), fixture("inclined"), crowded] {
        for dialect in [Solver::Msc, Solver::Mystran, Solver::Nastran95] {
            for analysis in [Analysis::Modes, Analysis::Random] {
                let Ok(decks) = decks_text(&model, dialect, options(analysis, None)) else {
                    continue;
                };
                for text in decks {
                    for line in text.lines() {
                        assert!(line.len() <= 80, "{} columns: {line}", line.len());
                    }
                }
            }
        }
    }
}

#[test]
fn header_records_version_sha_and_numbering() {
    let model = fixture("vane1958");
    let text = &decks_text(&model, Solver::Msc, options(Analysis::Modes, None)).unwrap()[0];
    assert!(text.contains(&format!("isoverify {}", env!("CARGO_PKG_VERSION"))));
    assert!(text.contains(&model.source.sha256));
    assert!(text.contains("GRID 100+i body side"));
    // Written to fit: no header line is wrapped.
    assert!(
        !text
            .lines()
            .any(|l| l.trim() == "$   r" || l.trim() == "$   r)" || l.trim() == "$   CONM2 2")
    );
}

#[test]
fn refusals_name_what_the_dialect_cannot_express() {
    let model = fixture("vane1958");
    let e = decks_text(&model, Solver::Mystran, options(Analysis::Random, None)).unwrap_err();
    assert!(e.to_string().contains("no random analysis"), "{e}");
    let mut damped = model.clone();
    damped.isolators[0].damping = Some([1.0, 1.0, 1.0]);
    let e = decks_text(&damped, Solver::Mystran, options(Analysis::Modes, None)).unwrap_err();
    assert!(e.to_string().contains("PBUSH B"), "{e}");
    let e = decks_text(
        &model,
        Solver::Nastran95,
        options(Analysis::Random, Some(BaseDrive::Spcd)),
    )
    .unwrap_err();
    assert!(e.to_string().contains("large mass"), "{e}");
    // The inclined isolators' axes need more than 8 columns.
    let inclined = fixture("inclined");
    let small = DeckOptions {
        width: FieldWidth::Small,
        ..options(Analysis::Modes, None)
    };
    let e = decks_text(&inclined, Solver::Msc, small).unwrap_err();
    assert!(e.to_string().contains("8-column"), "{e}");
    // The paper's inertia needs 10 digits (343754.0462 would move by 1.3e-7); rounded to 7 it fits.
    let e = decks_text(&model, Solver::Mystran, small).unwrap_err();
    assert!(e.to_string().contains("343754.0462"), "{e}");
    let mut rounded = model.clone();
    rounded.body.inertia.xx = 138906.3;
    rounded.body.inertia.yy = 282885.0;
    rounded.body.inertia.zz = 343754.0;
    assert!(decks_text(&rounded, Solver::Mystran, small).is_ok());
}

#[test]
fn command_prints_every_path_and_writes_nothing_on_refusal() {
    let exe = env!("CARGO_BIN_EXE_isoverify");
    let model = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/inclined/model.toml");
    let dir = scratch("cli");
    let out = command::run_ok(
        Command::new(exe)
            .args([
                "deck",
                model.to_str().unwrap(),
                "--dialect",
                "nastran95",
                "--analysis",
                "random",
                "-o",
            ])
            .arg(&dir),
    );
    let printed: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(String::from)
        .collect();
    assert_eq!(printed.len(), 2);
    for p in &printed {
        assert!(Path::new(p).is_file(), "{p}");
    }
    let refused = scratch("cli-refused");
    let out = Command::new(exe)
        .args([
            "deck",
            model.to_str().unwrap(),
            "--dialect",
            "mystran",
            "--analysis",
            "random",
            "-o",
        ])
        .arg(&refused)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("MYSTRAN"));
    assert_eq!(std::fs::read_dir(&refused).unwrap().count(), 0);
}
