//! Importing an existing Nastran deck of a rigid body on isolators into the harness's model,
//! keeping the deck's numbering so that its FE output pairs with the native solution.
//!
//! The deck is read with QRG semantics (SPEC §10): [`cards`] reads the three field formats,
//! `case` the case control, `geometry` the grids and coordinate systems, `body` the rigid
//! body and its mass, `isolators` the springs and dampers to ground, `analysis` damping,
//! frequencies and the excitation. What cannot be represented is refused with the card, its id
//! and its line; nothing is written then.

mod analysis;
mod body;
pub mod cards;
mod case;
mod geometry;
mod isolators;
mod mass;
mod params;
mod prints;
mod toml;
mod units;

use crate::error::{Error, Result};
use crate::model::{Inertia, Model, sha256_hex};
use crate::solve::solve_modes;
use cards::Card;
use geometry::Geometry;
use isolators::{DeckIsolator, Ends};
use nalgebra::{Matrix3, Vector3};
use serde::Serialize;
use std::collections::BTreeSet;
use std::path::Path;

/// Cards of flexible structure: a model of a rigid body on isolators cannot hold them.
const FLEXIBLE: [&str; 27] = [
    "CBAR", "CBEAM", "CBEND", "CROD", "CONROD", "CTUBE", "CSHEAR", "CQUAD4", "CQUAD8", "CQUADR",
    "CQUAD", "CTRIA3", "CTRIA6", "CTRIAR", "CTRIAX6", "CHEXA", "CPENTA", "CTETRA", "CPYRAM",
    "CGAP", "CVISC", "CWELD", "CFAST", "CELAS3", "CELAS4", "CDAMP3", "CDAMP4",
];

/// Cards that change stiffness, mass or constraints in ways a rigid body on isolators cannot
/// hold, and why.
const CHANGES_THE_ANSWER: [(&str, &str); 9] = [
    (
        "DMIG",
        "direct matrix input adds to stiffness, mass or damping",
    ),
    ("GENEL", "a general element adds stiffness"),
    ("RBE1", "a rigid element on some DOF only"),
    ("RSPLINE", "an interpolating constraint"),
    ("RROD", "a rigid element on one DOF"),
    ("RTRPLT", "a rigid triangle on some DOF"),
    ("CDAMP5", "a heat-transfer damper"),
    ("CBUSH1D", "a one-dimensional bush with its own properties"),
    ("CBUSH2D", "a two-dimensional bush with its own properties"),
];

/// The element families whose ids the solvers check for duplicates within the family: a CONM2
/// may share its id with a CELAS2 or CBUSH, or an RBE2 with a CBUSH (MSC, NX and MYSTRAN 18
/// accept both; MYSTRAN refuses two CBUSH of one id — tests/import_cards.rs runs it).
const ELEMENT_FAMILIES: [(&str, &[&str]); 3] = [
    (
        "structural",
        &["CBUSH", "CELAS1", "CELAS2", "CDAMP1", "CDAMP2"],
    ),
    (
        "mass",
        &["CONM1", "CONM2", "CMASS1", "CMASS2", "CMASS3", "CMASS4"],
    ),
    ("rigid", &["RBE2", "CRBE2", "RBAR", "RBE3"]),
];

/// Cards the import reads (the others are listed as ignored).
const READ: [&str; 40] = [
    "EIGR", "EIGRL", "GRID", "GRDSET", "CORD1R", "CORD1C", "CORD1S", "CORD2R", "CORD2C", "CORD2S",
    "RBE2", "CRBE2", "RBAR", "CONM1", "CONM2", "CMASS1", "CMASS2", "PMASS", "CBUSH", "PBUSH",
    "CELAS1", "CELAS2", "PELAS", "CDAMP1", "CDAMP2", "PDAMP", "SPC", "SPC1", "SPCADD", "SPCD",
    "DAREA", "RLOAD1", "RLOAD2", "TABLED1", "TABDMP1", "TABRND1", "RANDPS", "FREQ", "FREQ1",
    "FREQ2",
];

#[derive(Debug, Clone)]
pub struct Options {
    /// length, mass, time names of the model's units.
    pub units: [String; 3],
    pub subcase: Option<i64>,
}

/// An isolator of the assembled model: its name and what the deck defines.
pub struct NamedIsolator {
    pub name: String,
    pub deck: DeckIsolator,
}

pub struct PointOnBody {
    pub name: String,
    pub grid: i64,
    pub position: Vector3<f64>,
}

pub struct BodyGrid {
    pub id: i64,
    pub position: Vector3<f64>,
    pub axes: Matrix3<f64>,
}

pub struct ExcitationOut {
    pub name: String,
    pub direction: Vector3<f64>,
    pub points: Vec<(f64, f64)>,
    pub hold: bool,
}

/// Everything the model file is written from.
pub struct Assembled {
    pub deck_name: String,
    pub sha256: String,
    pub title: String,
    pub units: [String; 3],
    pub mass: f64,
    pub cg: Vector3<f64>,
    pub inertia: Inertia,
    pub structural: Option<f64>,
    pub isolators: Vec<NamedIsolator>,
    pub points: Vec<PointOnBody>,
    pub excitations: Vec<ExcitationOut>,
    pub frequencies: Vec<String>,
    pub grids: Vec<BodyGrid>,
    pub notes: Vec<String>,
    pub wtmass: f64,
    pub gpwg: Vec<crate::model::GpwgPrint>,
    pub requested: Option<crate::model::Requested>,
    pub solution_deviations: Vec<String>,
    /// PARAM,RMSINT,LOGLOG.
    pub rms_loglog: bool,
    /// PARAM,GRDPNT: the reference grid of the deck's GPWG print.
    pub grdpnt: Option<u32>,
}

/// What `import` reports.
#[derive(Debug, Serialize)]
pub struct Summary {
    pub deck: String,
    pub sha256: String,
    pub sol: Option<String>,
    pub subcase: Option<i64>,
    pub mass: f64,
    pub cg: [f64; 3],
    pub inertia: Inertia,
    pub isolators: Vec<String>,
    pub points: Vec<String>,
    pub excitations: Vec<String>,
    pub notes: Vec<String>,
}

/// The imported model: its TOML text (validated), the model it loads as, and the summary.
pub struct Imported {
    pub toml: String,
    pub model: Model,
    pub summary: Summary,
}

/// Reads `deck` into a model file that will live at `output`.
pub fn import(deck: &Path, output: &Path, options: &Options) -> Result<Imported> {
    let bytes = std::fs::read(deck).map_err(|e| Error::io(deck, e))?;
    let sha256 = sha256_hex(&bytes);
    let text = cards::read_deck(deck)?;
    let case = case::read(deck, &text.executive, &text.case_control, options.subcase)?;
    let mut notes = Vec::new();
    if case.subcases.len() > 1 {
        notes.push(format!(
            "the deck has subcases {:?}; subcase {} is used (--subcase N chooses)",
            case.subcases,
            case.subcase.unwrap_or(0)
        ));
    }
    let cards = &text.bulk;
    refuse_unrepresented(cards)?;
    if let Some(sid) = case.set("MPC") {
        return Err(Error::import(
            deck,
            format!("MPC = {sid}: multipoint constraints are not represented"),
        ));
    }
    let wtmass = params::wtmass(cards, &mut notes)?;
    let units = units::model_units(deck, &options.units, wtmass)?;
    let mut geometry = Geometry::new(cards)?;
    let mut constraints = analysis::constraints(cards, &case)?;
    let permanent = analysis::permanent_constraints(&geometry)?;
    for (g, (c, _)) in &permanent {
        constraints.entry(*g).or_default().extend(c);
    }
    let fixed: BTreeSet<i64> = constraints
        .iter()
        .filter(|(_, c)| c.len() == 6)
        .map(|(g, _)| *g)
        .collect();
    let groups = body::rigid_groups(cards, &mut geometry, &fixed, wtmass)?;
    let (grounded, moving): (Vec<&body::Group>, Vec<&body::Group>) = groups
        .iter()
        .partition(|g| g.grids.iter().any(|x| fixed.contains(x)));
    for g in grounded.iter().filter(|g| !g.elements.is_empty()) {
        notes.push(format!(
            "{} on grids {:?}, constrained in all six DOF: ground, not part of the body (a GPWG print counts it)",
            g.elements.join(", "),
            g.grids
        ));
    }
    let (body, large) = body_and_base(deck, cards, &moving)?;
    let (mass, cg, inertia) =
        mass::mass_properties(&body.mass, &body.reference).ok_or_else(|| {
            cards[body.first_general.or(body.first_mass).unwrap_or(0)].error(
                "the body's mass matrix is not that of a rigid body (translational mass not the same along x, y and z, or a coupling that is no lever arm — a CMASS on some components only, a general CONM1); the model holds mass, CG and inertia",
            )
        })?;
    for g in &body.grids {
        if let Some((c, card)) = permanent.get(g) {
            return Err(card.error(format!(
                "GRID {g} of the rigid body has permanent constraints PS = {} ({} field 8): the solver removes those DOF from the body, while the model's body is free in all six",
                digits(c),
                card.name
            )));
        }
        if let Some(c) = constraints.get(g) {
            return Err(Error::import(
                deck,
                format!(
                    "GRID {g} of the rigid body is constrained (SPC components {}); a body on isolators is free",
                    digits(c)
                ),
            ));
        }
    }
    params::check(cards, if large.is_some() { 7 } else { 6 }, &mut notes)?;
    let mut ground = fixed;
    if let Some(l) = large {
        ground.extend(&l.grids);
    }
    let ends = Ends {
        body: &body.grids,
        ground: &ground,
    };
    let deck_isolators = isolators::isolators(cards, &mut geometry, &ends, &mut notes)?;
    if deck_isolators.is_empty() {
        return Err(Error::import(
            deck,
            "no isolator (CBUSH, CELAS1/2, CDAMP1/2) joins the body to ground",
        ));
    }
    let structural = structural_damping(deck, cards, &deck_isolators)?;
    let isolators = name_isolators(deck_isolators);
    let (frequencies, span) = analysis::frequencies(deck, cards, &case)?;
    let base = analysis::Base {
        ground: &ground,
        large_mass: large.map(|l| (&l.grids, l.total_mass())),
    };
    let excitations = match analysis::excitation(deck, cards, &case, &mut geometry, &base)? {
        None => Vec::new(),
        Some(e) => {
            if e.linear_table {
                notes.push(format!(
                    "excitation {}: the TABRND1 interpolates linearly; the model interpolates its breakpoints log-log",
                    e.name
                ));
            }
            let (f0, f1) = (e.points[0].0, e.points[e.points.len() - 1].0);
            let hold = span.is_some_and(|(lo, hi)| lo < f0 || hi > f1);
            if hold {
                notes.push(format!(
                    "excitation {}: the frequency grid passes the ASD table's ends ({f0} to {f1} Hz); its end levels are held",
                    e.name
                ));
            }
            vec![ExcitationOut {
                name: e.name,
                direction: e.direction,
                points: e.points,
                hold,
            }]
        }
    };
    let points = points(&case, &body.grids, &mut geometry, &cg, cards, &mut notes)?;
    let mut grids = Vec::new();
    for &id in &body.grids {
        let g = geometry.grid(id, &cards[0])?;
        grids.push(BodyGrid {
            id,
            position: g.position,
            axes: g.axes,
        });
    }
    note_ignored(cards, &ends, &geometry, &isolators, &mut notes);
    let grdpnt = params::grdpnt(cards)?;
    // Without PARAM,GRDPNT the solvers print no GPWG.
    let gpwg = match grdpnt {
        Some(_) => prints::gpwg(&groups, body, wtmass, cards),
        None => Vec::new(),
    };
    let requested = prints::requested(cards, &case)?;
    let solution_deviations = prints::solution_deviations(body, cards)?;
    let rms_loglog = params::rms_loglog(cards)?;
    let assembled = Assembled {
        deck_name: deck.display().to_string(),
        sha256,
        title: case.title.clone().unwrap_or_else(|| {
            deck.file_stem()
                .map_or("imported deck".into(), |s| s.to_string_lossy().into_owned())
        }),
        units,
        mass,
        cg,
        inertia,
        structural,
        isolators,
        points,
        excitations,
        frequencies,
        grids,
        notes,
        wtmass,
        gpwg,
        requested,
        solution_deviations,
        rms_loglog,
        grdpnt,
    };
    let table = analysis::damping(deck, cards, &case)?;
    let first = toml::write(&assembled, None);
    let (toml_text, model) = match table {
        None => load(first, output, deck)?,
        Some(t) if t.is_flat() => load(
            toml::write(&assembled, Some(&[t.points[0].1])),
            output,
            deck,
        )?,
        Some(t) => {
            // ζ of each mode from the table at the model's own frequencies.
            let (_, undamped) = load(first, output, deck)?;
            let modes = solve_modes(&undamped)?;
            let zeta: Vec<f64> = modes
                .frequencies_hz()
                .iter()
                .map(|&f| t.zeta_at(f))
                .collect();
            load(toml::write(&assembled, Some(&zeta)), output, deck)?
        }
    };
    let summary = Summary {
        deck: assembled.deck_name.clone(),
        sha256: assembled.sha256.clone(),
        sol: case.sol.clone(),
        subcase: case.subcase,
        mass,
        cg: [cg.x, cg.y, cg.z],
        inertia,
        isolators: assembled
            .isolators
            .iter()
            .map(|i| {
                format!(
                    "{} (GRID {}: {})",
                    i.name,
                    i.deck.body_grid,
                    i.deck.elements.join(", ")
                )
            })
            .collect(),
        points: assembled.points.iter().map(|p| p.name.clone()).collect(),
        excitations: assembled
            .excitations
            .iter()
            .map(|e| e.name.clone())
            .collect(),
        notes: assembled.notes,
    };
    Ok(Imported {
        toml: toml_text,
        model,
        summary,
    })
}

/// Validates the written text as a model file; a failure here is the import's, so it names the deck.
fn load(text: String, output: &Path, deck: &Path) -> Result<(String, Model)> {
    let model = Model::from_toml(&text, output, sha256_hex(text.as_bytes())).map_err(|e| {
        // The model file is not written when it does not validate: name the deck, not it.
        let why = match e {
            Error::Model { key, message, .. } => format!("{key}: {message}"),
            other => other.to_string(),
        };
        Error::import(
            deck,
            format!("the model imported from it does not validate (nothing written): {why}"),
        )
    })?;
    Ok((text, model))
}

fn refuse_unrepresented(cards: &[Card]) -> Result<()> {
    let mut element_ids = std::collections::BTreeMap::new();
    for card in cards {
        let name = card.name.as_str();
        if FLEXIBLE.contains(&name) {
            return Err(card.error(format!(
                "{name} is a flexible element; only a rigid body on isolators is represented (RBE2/RBAR, CONM2/CONM1, CBUSH, CELAS1/2, CDAMP1/2)"
            )));
        }
        if let Some((_, why)) = CHANGES_THE_ANSWER.iter().find(|(n, _)| *n == name) {
            return Err(card.error(format!("{name} is not represented: {why}")));
        }
        if matches!(name, "PBUSHT" | "PELAST" | "PDAMPT" | "PBUSH1D" | "PBUSH2D") {
            return Err(card.error(format!(
                "{name}: frequency-dependent or nonlinear isolator properties are not represented"
            )));
        }
        if let Some((family, _)) = ELEMENT_FAMILIES
            .iter()
            .find(|(_, names)| names.contains(&name))
        {
            let id = card.id()?;
            if let Some(first) = element_ids.insert((*family, id), card) {
                return Err(card.error(format!(
                    "duplicate {family} element id {id} (also {} at line {})",
                    first.name,
                    first.line().unwrap_or(0)
                )));
            }
        }
    }
    Ok(())
}

/// The body (the one rigid group with mass besides a large-mass base) and the base group.
fn body_and_base<'a>(
    deck: &Path,
    cards: &[Card],
    groups: &[&'a body::Group],
) -> Result<(&'a body::Group, Option<&'a body::Group>)> {
    let mut massive: Vec<&body::Group> = groups
        .iter()
        .copied()
        .filter(|g| g.total_mass() > 0.0)
        .collect();
    massive.sort_by(|a, b| b.total_mass().total_cmp(&a.total_mass()));
    let large = match massive.as_slice() {
        [big, next, ..] if big.total_mass() >= body::LARGE_MASS_RATIO * next.total_mass() => {
            Some(massive.remove(0))
        }
        _ => None,
    };
    match massive.as_slice() {
        [] => Err(Error::import(
            deck,
            "a body without mass: no CONM2, CONM1 or CMASS1/2 with mass > 0 on a grid that moves",
        )),
        [body] => Ok((body, large)),
        [first, second, ..] => {
            let card = &cards[second.first_mass.unwrap_or(0)];
            Err(card.error(format!(
                "two bodies not tied together: this mass is on grids {:?}, the body's ({}) on {:?}; tie them with RBE2/RBAR or model one body per deck",
                second.grids,
                first.elements.join(", "),
                first.grids
            )))
        }
    }
}

/// Components as the deck writes them, e.g. 123.
fn digits(c: &BTreeSet<u8>) -> String {
    c.iter().map(|d| char::from(b'0' + d)).collect()
}

/// The structural damping G: PARAM,G, or one GE shared by every isolator.
fn structural_damping(
    deck: &Path,
    cards: &[Card],
    isolators: &[DeckIsolator],
) -> Result<Option<f64>> {
    let mut param = None;
    for card in cards
        .iter()
        .filter(|c| c.name == "PARAM" && c.text(0) == "G")
    {
        param = Some(card.real(1)?);
    }
    let ge: BTreeSet<u64> = isolators
        .iter()
        .map(|i| i.structural.unwrap_or(0.0).to_bits())
        .collect();
    let ge: Vec<f64> = ge.into_iter().map(f64::from_bits).collect();
    match (param, ge.as_slice()) {
        (p, [g]) if *g == 0.0 => Ok(p),
        (None, [g]) => Ok(Some(*g)),
        (Some(p), [g]) if p == *g => Ok(Some(p)),
        _ => Err(Error::import(
            deck,
            format!(
                "the isolators carry structural damping GE {ge:?}{}; the model holds one G for the whole system",
                param.map_or(String::new(), |p| format!(" and PARAM,G is {p}"))
            ),
        )),
    }
}

fn name_isolators(deck: Vec<DeckIsolator>) -> Vec<NamedIsolator> {
    deck.into_iter()
        .map(|i| NamedIsolator {
            name: i.elements[0].replace(' ', "-").to_ascii_lowercase(),
            deck: i,
        })
        .collect()
}

/// The body grids the case control asks output for, as named points (a grid at the CG is the
/// model's own "cg").
fn points(
    case: &case::CaseControl,
    body: &BTreeSet<i64>,
    geometry: &mut Geometry,
    cg: &Vector3<f64>,
    cards: &[Card],
    notes: &mut Vec<String>,
) -> Result<Vec<PointOnBody>> {
    let Some(requested) = &case.output_grids else {
        notes.push(
            "output is requested for ALL grids: no response points taken (name the grids in a SET)"
                .into(),
        );
        return Ok(Vec::new());
    };
    let mut out = Vec::new();
    let mut elsewhere = Vec::new();
    for &g in requested {
        if !body.contains(&g) {
            elsewhere.push(g);
            continue;
        }
        let position = geometry.grid(g, &cards[0])?.position;
        if (position - cg).norm() <= 1e-9 * cg.norm().max(1.0) {
            notes.push(format!(
                "GRID {g} is at the CG: its response is the model's \"cg\""
            ));
            continue;
        }
        out.push(PointOnBody {
            name: format!("g{g}"),
            grid: g,
            position,
        });
    }
    if !elsewhere.is_empty() {
        notes.push(format!(
            "output requested for grids off the body (not response points): {elsewhere:?}"
        ));
    }
    Ok(out)
}

/// Notes on what the model leaves out: cards not read, and grids on neither body nor ground.
fn note_ignored(
    cards: &[Card],
    ends: &Ends,
    geometry: &Geometry,
    isolators: &[NamedIsolator],
    notes: &mut Vec<String>,
) {
    let mut ignored: std::collections::BTreeMap<&str, usize> = Default::default();
    for c in cards {
        if !READ.contains(&c.name.as_str())
            && !matches!(c.name.as_str(), "FREQ3" | "FREQ4" | "FREQ5" | "PARAM")
        {
            *ignored.entry(c.name.as_str()).or_default() += 1;
        }
    }
    if let Some(n) = ignored.get("RBE3") {
        notes.push(format!(
            "{n} RBE3 ignored: an RBE3 carries no stiffness or mass (it interpolates motion)"
        ));
    }
    let rest: Vec<String> = ignored
        .iter()
        .filter(|(n, _)| **n != "RBE3")
        .map(|(n, k)| format!("{n} ({k})"))
        .collect();
    if !rest.is_empty() {
        notes.push(format!("cards not used by the model: {}", rest.join(", ")));
    }
    let used: BTreeSet<i64> = isolators
        .iter()
        .filter_map(|i| i.deck.ground_grid)
        .collect();
    let loose: Vec<i64> = geometry
        .grid_ids()
        .filter(|g| !ends.body.contains(g) && !ends.ground.contains(g) && !used.contains(g))
        .collect();
    if !loose.is_empty() {
        notes.push(format!(
            "grids on neither the body nor ground carry no stiffness or mass and are ignored: {loose:?}"
        ));
    }
}
