//! Nastran input decks of a model, one writer per dialect. Executive and case control come from
//! the templates in `bdf_templates/` (embedded in the binary); the bulk data is written by the
//! shared pieces below, so every dialect numbers the model the same way:
//!
//! | id            | what                                                                  |
//! |---------------|-----------------------------------------------------------------------|
//! | GRID 1        | the CG; carries CONM2 1 (the body)                                    |
//! | GRID 100+i    | isolator i's elastic centre on the body, RBE2 3 dependent on grid 1   |
//! | GRID 200+i    | isolator i's base side, coincident with 100+i                         |
//! | CORD2R i      | isolator i's axes: x = p (axial), y = q, z = r (radial)               |
//! | GRID 300+j    | named point j, RBE2 3 dependent on grid 1                             |
//! | GRID 400      | large-mass base drive: master of the base grids (RBE2 4), CONM2 2     |
//! | CORD2R 400    | the drive system: x = the excitation direction                        |
//! | CBUSH 100+i   | isolator i, base -> body grid in CORD2R i, PBUSH 100+i (MSC, MYSTRAN)  |
//! | CELAS2 1000+10i+a | isolator i along (a = 1, 2, 3) or about (4, 5, 6) p, q, r (NASTRAN-95) |
//!
//! i and j count from 1 in model order. Set ids: SPC 1, METHOD 10, FREQUENCY 20, DLOAD 30,
//! SDAMPING 40, RANDOM 50 (the templates refer to them); the base drive's SPCD or DAREA is set 31,
//! its TABLED1 32, the ASD's TABRND1 51.

pub mod field;
mod msc;
mod mystran;
mod nastran95;

use crate::error::{Error, Result};
use crate::files::write_atomic;
use crate::model::{Excitation, Model, frequency_grid};
use crate::solve::Modes;
use field::{Card, CardWriter, Field, FieldWidth};
use nalgebra::Vector3;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dialect {
    Msc,
    Mystran,
    Nastran95,
}

impl Dialect {
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "msc" => Ok(Dialect::Msc),
            "mystran" => Ok(Dialect::Mystran),
            "nastran95" => Ok(Dialect::Nastran95),
            other => Err(Error::Unsupported(format!(
                "unknown dialect \"{other}\"; expected msc, mystran or nastran95"
            ))),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Dialect::Msc => "msc",
            Dialect::Mystran => "mystran",
            Dialect::Nastran95 => "nastran95",
        }
    }

    fn writer(self) -> &'static dyn DeckWriter {
        match self {
            Dialect::Msc => &msc::Msc,
            Dialect::Mystran => &mystran::Mystran,
            Dialect::Nastran95 => &nastran95::Nastran95,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Analysis {
    Modes,
    Random,
}

impl Analysis {
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "modes" => Ok(Analysis::Modes),
            "random" => Ok(Analysis::Random),
            other => Err(Error::Unsupported(format!(
                "unknown analysis \"{other}\"; expected modes or random"
            ))),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Analysis::Modes => "modes",
            Analysis::Random => "random",
        }
    }
}

/// How the base acceleration enters a random deck.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseDrive {
    /// Enforced motion: SPCD on the base grids, RLOAD2 TYPE=ACCE.
    Spcd,
    /// A mass of [`LARGE_MASS_FACTOR`] × the body's on a base master grid, loaded by DAREA.
    LargeMass,
}

impl BaseDrive {
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "spcd" => Ok(BaseDrive::Spcd),
            "large-mass" => Ok(BaseDrive::LargeMass),
            other => Err(Error::Unsupported(format!(
                "unknown base drive \"{other}\"; expected spcd or large-mass"
            ))),
        }
    }
}

/// The large mass is this many times the body's: it perturbs the response by about 1/factor.
pub const LARGE_MASS_FACTOR: f64 = 1e6;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DeckOptions {
    pub analysis: Analysis,
    pub width: FieldWidth,
    /// None: the dialect's default (SPCD for MSC, large mass for NASTRAN-95).
    pub base_drive: Option<BaseDrive>,
}

/// One deck: its file name (no directory) and its text.
#[derive(Debug, Clone, PartialEq)]
pub struct DeckFile {
    pub file_name: String,
    pub text: String,
}

/// What a dialect does: refuse what it cannot express, or write its decks. A new dialect is one
/// new file implementing this and one line in [`Dialect::writer`].
trait DeckWriter {
    fn write(&self, deck: &Deck) -> Result<Vec<DeckFile>>;
}

/// Everything a dialect's writer needs: the model, its native modes (for the eigenvalue range and
/// per-mode damping) and the options.
pub struct Deck<'a> {
    pub model: &'a Model,
    pub modes: &'a Modes,
    pub options: DeckOptions,
    pub dialect: Dialect,
}

/// Writes the decks of `model` for `dialect`; one per excitation for a random analysis.
pub fn write_decks(
    model: &Model,
    modes: &Modes,
    dialect: Dialect,
    options: DeckOptions,
) -> Result<Vec<DeckFile>> {
    if model.isolators.len() > MAX_PER_KIND || model.points.len() > MAX_PER_KIND {
        return Err(Error::Unsupported(format!(
            "the deck numbering holds at most {MAX_PER_KIND} isolators and {MAX_PER_KIND} points; the model has {} and {}",
            model.isolators.len(),
            model.points.len()
        )));
    }
    let deck = Deck {
        model,
        modes,
        options,
        dialect,
    };
    dialect.writer().write(&deck)
}

/// Writes each deck into `dir` through a temporary file and a rename, so an error never leaves
/// a half-written deck; returns the paths written.
pub fn save(dir: &Path, decks: &[DeckFile]) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let mut written = Vec::new();
    for d in decks {
        let path = dir.join(&d.file_name);
        write_atomic(&path, d.text.as_bytes())?;
        written.push(path);
    }
    Ok(written)
}

// ----- numbering -----------------------------------------------------------------------------

const MAX_PER_KIND: usize = 99;
pub const CG_GRID: i64 = 1;
pub const BASE_MASTER_GRID: i64 = 400;
const DRIVE_CORD: i64 = 400;
const BODY_CONM2: i64 = 1;
const LARGE_CONM2: i64 = 2;
const BODY_RBE2: i64 = 3;
const BASE_RBE2: i64 = 4;
pub const SPC_SET: i64 = 1;
pub const METHOD_SET: i64 = 10;
pub const FREQUENCY_SET: i64 = 20;
pub const DLOAD_SET: i64 = 30;
const EXCITE_SET: i64 = 31;
const LOAD_TABLE: i64 = 32;
pub const SDAMPING_SET: i64 = 40;
pub const RANDOM_SET: i64 = 50;
const PSD_TABLE: i64 = 51;

/// Isolator `i` (0-based, model order) → its ids.
pub fn body_grid(i: usize) -> i64 {
    101 + i as i64
}
pub fn base_grid(i: usize) -> i64 {
    201 + i as i64
}
pub fn isolator_cord(i: usize) -> i64 {
    1 + i as i64
}
fn bush_id(i: usize) -> i64 {
    101 + i as i64
}
/// Spring (CELAS2) of isolator `i` on component `a` (0, 1, 2 along p, q, r; 3, 4, 5 about them).
fn celas2_id(i: usize, a: usize) -> i64 {
    1000 + 10 * (i as i64 + 1) + a as i64 + 1
}
/// Named point `j` (0-based) → its grid.
pub fn point_grid(j: usize) -> i64 {
    301 + j as i64
}

/// The grid a response point ("cg" or a point name) is written on.
pub fn response_grid(model: &Model, point: &str) -> Option<i64> {
    if point == "cg" {
        return Some(CG_GRID);
    }
    model
        .points
        .iter()
        .position(|p| p.name == point)
        .map(point_grid)
}

/// CG grid then the named points: the grids every deck asks responses for.
fn response_grids(model: &Model) -> Vec<i64> {
    std::iter::once(CG_GRID)
        .chain((0..model.points.len()).map(point_grid))
        .collect()
}

// ----- header and templates ------------------------------------------------------------------

fn header(deck: &Deck, excitation: Option<&Excitation>) -> String {
    let m = deck.model;
    let mut w = CardWriter::new(deck.options.width);
    w.comment(&format!(
        "written by isoverify {} ({} {} deck)",
        env!("CARGO_PKG_VERSION"),
        deck.dialect.name(),
        deck.options.analysis.name()
    ));
    w.comment(&format!("model: {}", m.source.path.display()));
    w.comment(&format!("model sha256: {}", m.source.sha256));
    w.comment(&format!(
        "units: {}, {}, {}; forces in {}",
        m.units.length_symbol(),
        m.units.mass.symbol(),
        m.units.time,
        m.units.force_symbol()
    ));
    if let Some(e) = excitation {
        let d = e.direction;
        w.comment(&format!(
            "excitation \"{}\": base acceleration along ({}, {}, {})",
            e.name, d.x, d.y, d.z
        ));
    }
    for line in [
        "numbering (i, j count isolators and points from 1 in model order):",
        "  GRID 1 = CG with CONM2 1; RBE2 3 ties GRIDs 100+i and 300+j rigidly to it",
        "  isolator i: GRID 100+i body side, 200+i base side; CORD2R i axes p, q, r",
        "  CBUSH/PBUSH 100+i; CELAS2 1000+10i+a along axis a = 1, 2, 3 (p, q, r)",
        "  point j: GRID 300+j; large mass: GRID 400 in CORD2R 400 (x = drive), CONM2 2",
    ] {
        w.comment(line);
    }
    for (i, iso) in m.isolators.iter().enumerate() {
        w.comment(&format!("  isolator {}: \"{}\"", i + 1, iso.name));
    }
    for (j, p) in m.points.iter().enumerate() {
        w.comment(&format!("  point {}: \"{}\"", j + 1, p.name));
    }
    w.finish()
}

/// Fills `{{NAME}}` placeholders; a placeholder left over is a bug in the template.
fn render(template: &str, values: &[(&str, &str)]) -> Result<String> {
    let mut text = template.to_string();
    for (name, value) in values {
        text = text.replace(&format!("{{{{{name}}}}}"), value);
    }
    if let Some(at) = text.find("{{") {
        let rest: String = text[at..].chars().take(40).collect();
        return Err(Error::Unsupported(format!(
            "template placeholder without a value: {rest}"
        )));
    }
    Ok(text)
}

/// A case-control title: printable ASCII, at most 64 characters (the solvers print 72).
fn title(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_ascii_graphic() || c == ' ' {
                c
            } else {
                '?'
            }
        })
        .take(64)
        .collect()
}

fn deck_file_name(deck: &Deck, excitation: Option<&Excitation>, extension: &str) -> String {
    let stem = deck
        .model
        .source
        .path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("model");
    match excitation {
        None => format!(
            "{stem}_{}_{}.{extension}",
            deck.dialect.name(),
            deck.options.analysis.name()
        ),
        Some(e) => format!(
            "{stem}_{}_random_{}.{extension}",
            deck.dialect.name(),
            e.name
        ),
    }
}

/// Fills a dialect's template with the header, title, output requests and bulk data.
fn assemble(
    deck: &Deck,
    template: &str,
    excitation: Option<&Excitation>,
    xy_verbs: &[&str],
    bulk: String,
    extension: &str,
) -> Result<DeckFile> {
    let subtitle = excitation
        .map(|e| title(&format!("base excitation {}", e.name)))
        .unwrap_or_default();
    let (header, title_line) = (header(deck, excitation), title(&deck.model.title));
    let (set, xy) = (output_set(deck.model), xy_requests(deck.model, xy_verbs));
    let values = [
        ("HEADER", header.as_str()),
        ("TITLE", title_line.as_str()),
        ("SUBTITLE", subtitle.as_str()),
        ("OUTPUT_SET", set.as_str()),
        ("XY_REQUESTS", xy.as_str()),
        ("BULK", bulk.as_str()),
    ];
    let text = render(template, &values)?;
    Ok(DeckFile {
        file_name: deck_file_name(deck, excitation, extension),
        text,
    })
}

/// `SET 1 = 1, 301, …` for the response grids.
fn output_set(model: &Model) -> String {
    let ids: Vec<String> = response_grids(model)
        .iter()
        .map(|g| g.to_string())
        .collect();
    // Case control continues a line that ends in a comma; keep each within 72 columns.
    let mut text = String::from("SET 1 =");
    let mut line_len = text.len() + 2;
    for (k, id) in ids.iter().enumerate() {
        let piece = if k + 1 < ids.len() {
            format!(" {id},")
        } else {
            format!(" {id}")
        };
        if line_len + piece.len() > 72 {
            text.push_str("\n   ");
            line_len = 5;
        }
        text.push_str(&piece);
        line_len += piece.len();
    }
    text
}

/// XY requests, one line per quantity and point with T1–T3 (NASTRAN-95 fails on anything more
/// compact, SPEC §6). `verbs` is the line's command, e.g. `XYPRINT,XYPUNCH`.
fn xy_requests(model: &Model, verbs: &[&str]) -> String {
    let mut out = String::new();
    for verb in verbs {
        for quantity in ["DISP", "VELO", "ACCE"] {
            for g in response_grids(model) {
                out.push_str(&format!(
                    "  {verb} {quantity} PSDF / {g}(T1) / {g}(T2) / {g}(T3)\n"
                ));
            }
        }
    }
    out
}

// ----- shared bulk data ----------------------------------------------------------------------

fn vector_fields(v: &Vector3<f64>) -> [Field; 3] {
    [Field::Real(v.x), Field::Real(v.y), Field::Real(v.z)]
}

/// CORD2R `id` with origin `origin`, x axis `x` and z axis `z` (unit, perpendicular).
fn cord2r(
    w: &mut CardWriter,
    id: i64,
    origin: &Vector3<f64>,
    x: &Vector3<f64>,
    z: &Vector3<f64>,
) -> Result<()> {
    // A = origin, B on the z axis, C in the x-z plane. B and C sit as far from A as A is from
    // the basic origin, so rounding the coordinates tilts the axes no more than it moves A.
    let reach = origin.amax().max(1.0);
    let b = origin + z * reach;
    let c = origin + x * reach;
    let mut f = vec![Field::Int(id), Field::Int(0)];
    f.extend(vector_fields(origin));
    f.extend(vector_fields(&b));
    f.extend(vector_fields(&c));
    w.card(&Card::new("CORD2R", f))
}

/// The geometry every deck shares: CORD2R per isolator, the CG grid, body and base grids, point
/// grids, the body's CONM2 and the RBE2 that makes the body rigid. `isolator_cd` puts the
/// isolator grids in their CORD2R (NASTRAN-95 orients its scalar springs that way).
fn body_and_isolators(
    w: &mut CardWriter,
    model: &Model,
    isolator_cd: bool,
    rbe2: &'static str,
) -> Result<()> {
    w.comment("isolator axes: CORD2R i, x = p (axial), y = q, z = r");
    for (i, iso) in model.isolators.iter().enumerate() {
        let (p, r) = (
            iso.axes.column(0).into_owned(),
            iso.axes.column(2).into_owned(),
        );
        cord2r(w, isolator_cord(i), &iso.position, &p, &r)?;
    }
    w.comment("grids: CG, isolator body sides, isolator base sides, named points");
    grid(w, CG_GRID, &model.body.cg, 0)?;
    for (i, iso) in model.isolators.iter().enumerate() {
        let cd = if isolator_cd { isolator_cord(i) } else { 0 };
        grid(w, body_grid(i), &iso.position, cd)?;
    }
    for (i, iso) in model.isolators.iter().enumerate() {
        let cd = if isolator_cd { isolator_cord(i) } else { 0 };
        grid(w, base_grid(i), &iso.position, cd)?;
    }
    for (j, p) in model.points.iter().enumerate() {
        grid(w, point_grid(j), &p.position, 0)?;
    }
    let b = &model.body;
    let i = &b.inertia;
    w.comment("body: I21, I31, I32 are +Ixy, +Ixz, +Iyz (Nastran puts -I21 off the diagonal)");
    w.card(&Card::new(
        "CONM2",
        vec![
            Field::Int(BODY_CONM2),
            Field::Int(CG_GRID),
            Field::Int(0),
            Field::Real(b.mass),
            Field::Real(0.0),
            Field::Real(0.0),
            Field::Real(0.0),
            Field::Blank,
            Field::Real(i.xx),
            Field::Real(i.xy),
            Field::Real(i.yy),
            Field::Real(i.xz),
            Field::Real(i.yz),
            Field::Real(i.zz),
        ],
    ))?;
    let mut dependents: Vec<i64> = (0..model.isolators.len()).map(body_grid).collect();
    dependents.extend((0..model.points.len()).map(point_grid));
    rigid(w, rbe2, BODY_RBE2, CG_GRID, &dependents)
}

fn grid(w: &mut CardWriter, id: i64, at: &Vector3<f64>, cd: i64) -> Result<()> {
    let mut f = vec![Field::Int(id), Field::Blank];
    f.extend(vector_fields(at));
    f.push(if cd == 0 {
        Field::Blank
    } else {
        Field::Int(cd)
    });
    w.card(&Card::new("GRID", f))
}

fn rigid(
    w: &mut CardWriter,
    name: &'static str,
    id: i64,
    master: i64,
    dependents: &[i64],
) -> Result<()> {
    let mut f = vec![Field::Int(id), Field::Int(master), Field::Int(123456)];
    f.extend(dependents.iter().map(|&g| Field::Int(g)));
    w.card(&Card::new(name, f))
}

fn base_grids(model: &Model) -> Vec<i64> {
    (0..model.isolators.len()).map(base_grid).collect()
}

/// What every modes deck ends with: the base grids fixed, the eigenvalue method, the template.
fn modes_deck(
    deck: &Deck,
    mut w: CardWriter,
    method: impl FnOnce(&mut CardWriter) -> Result<()>,
    template: &str,
    extension: &str,
) -> Result<Vec<DeckFile>> {
    spc1(&mut w, 123456, &base_grids(deck.model))?;
    method(&mut w)?;
    Ok(vec![assemble(
        deck,
        template,
        None,
        &[],
        w.finish(),
        extension,
    )?])
}

/// PARAM,GRDPNT,1: the grid point weight generator prints the deck's mass, CG and inertia about
/// the CG grid, which the comparison checks against the model.
fn grid_point_weight(w: &mut CardWriter) -> Result<()> {
    w.card(&Card::new(
        "PARAM",
        vec!["GRDPNT".into(), Field::Int(CG_GRID)],
    ))
}

fn spc1(w: &mut CardWriter, components: i64, grids: &[i64]) -> Result<()> {
    let mut f = vec![Field::Int(SPC_SET), Field::Int(components)];
    f.extend(grids.iter().map(|&g| Field::Int(g)));
    w.card(&Card::new("SPC1", f))
}

/// CBUSH from base to body grid in the isolator's CORD2R, and its PBUSH: K1–K3 = kp, kq, kr,
/// K4–K6 = the rotational stiffness about p, q, r (SPEC §2), B for viscous dampers, GE for
/// structural damping.
fn bushes(w: &mut CardWriter, model: &Model, dampers: bool, structural: Option<f64>) -> Result<()> {
    w.comment("isolators: CBUSH base -> body in CORD2R i; PBUSH K1..K3 = kp, kq, kr");
    for (i, iso) in model.isolators.iter().enumerate() {
        let mut f = vec![
            Field::Int(bush_id(i)),
            Field::Int(bush_id(i)),
            Field::Int(base_grid(i)),
            Field::Int(body_grid(i)),
        ];
        f.extend([
            Field::Blank,
            Field::Blank,
            Field::Blank,
            Field::Int(isolator_cord(i)),
        ]);
        w.card(&Card::new("CBUSH", f))?;
        let ([kp, kq, kr], [krp, krq, krr]) = (iso.stiffness, iso.rotational);
        let mut f = vec![Field::Int(bush_id(i)), "K".into()];
        f.extend([kp, kq, kr, krp, krq, krr].map(Field::Real));
        if let (true, Some([cp, cq, cr])) = (dampers, iso.damping) {
            f.extend([Field::Blank, "B".into()]);
            f.extend([cp, cq, cr, 0.0, 0.0, 0.0].map(Field::Real));
        }
        if let Some(g) = structural {
            // All six written: no reader has to guess whether GE1 alone applies to every axis.
            f.extend([Field::Blank, "GE".into()]);
            f.extend([g; 6].map(Field::Real));
        }
        w.card(&Card::new("PBUSH", f))?;
    }
    Ok(())
}

/// EIGR with Givens (all six roots of a 6-DOF problem, which EIGRL refuses in MYSTRAN), mass
/// normalised, over 0 to ten times the highest native frequency.
fn eigr_givens(w: &mut CardWriter, deck: &Deck, roots: usize) -> Result<()> {
    let f = vec![
        Field::Int(METHOD_SET),
        "GIV".into(),
        Field::Real(0.0),
        Field::Real(upper_frequency(deck.modes)),
        Field::Blank,
        Field::Int(roots as i64),
        Field::Blank,
        Field::Blank,
        "MASS".into(),
    ];
    w.card(&Card::new("EIGR", f))
}

fn upper_frequency(modes: &Modes) -> f64 {
    let top = modes.frequencies_hz().into_iter().fold(0.0, f64::max);
    // A round number well above the highest root, so round-off cannot push a root out.
    10f64.powf((top * 10.0).max(1.0).log10().ceil())
}

/// ζ of each native mode: the model's modal ratio plus its Rayleigh part α/(2ω) + βω/2 (the
/// native solution adds them the same way; Rayleigh damping is proportional, so exactly a ζ per
/// mode). Structural damping and the isolators' dampers are written separately.
fn modal_zeta(deck: &Deck) -> Vec<f64> {
    let d = &deck.model.damping;
    let (alpha, beta) = d.rayleigh.unwrap_or((0.0, 0.0));
    deck.modes
        .modes
        .iter()
        .enumerate()
        .map(|(r, m)| {
            let w = m.angular_frequency;
            let rayleigh = if w > 0.0 {
                alpha / (2.0 * w) + beta * w / 2.0
            } else {
                0.0
            };
            d.modal_ratio_of(r) + rayleigh
        })
        .collect()
}

/// TABDMP1 of modal damping: one flat value, or ζ at each native frequency. `type_field` is the
/// explicit TYPE (MSC: CRIT); `factor` turns ζ into the table's value (2 for g).
fn damping_table(
    w: &mut CardWriter,
    deck: &Deck,
    type_field: Option<&str>,
    factor: f64,
) -> Result<()> {
    let zeta = modal_zeta(deck);
    let freqs = deck.modes.frequencies_hz();
    let flat = zeta.windows(2).all(|p| p[0] == p[1]);
    let top = upper_frequency(deck.modes) * 10.0;
    let mut points: Vec<(f64, f64)> = Vec::new();
    if flat {
        let z = zeta.first().copied().unwrap_or(0.0);
        points.extend([(0.0, z), (top, z)]);
    } else {
        for (r, (&f, &z)) in freqs.iter().zip(&zeta).enumerate() {
            // A repeated root has one frequency; the table cannot give its modes different ζ.
            if let Some(&(pf, pz)) = points.last()
                && (f - pf).abs() <= 1e-6 * f
            {
                if pz != z {
                    return Err(Error::Unsupported(format!(
                        "modes {r} and {} share a repeated root at {f:.6} Hz but have different \
                         damping; a TABDMP1 cannot tell them apart",
                        r + 1
                    )));
                }
                continue;
            }
            points.push((f, z));
        }
        let (first, last) = (zeta[0], zeta[zeta.len() - 1]);
        points.insert(0, (0.0, first));
        points.push((top, last));
    }
    w.comment(&match type_field {
        Some(t) => format!("modal damping: TABDMP1 TYPE {t} (values are zeta)"),
        None => format!(
            "modal damping: TABDMP1 values g = {factor} zeta, applied as viscous modal damping"
        ),
    });
    let mut f = vec![
        Field::Int(SDAMPING_SET),
        type_field.map_or(Field::Blank, Field::from),
    ];
    f.extend(std::iter::repeat_n(Field::Blank, 6));
    for (x, z) in points {
        f.extend([Field::Real(x), Field::Real(factor * z)]);
    }
    f.push("ENDT".into());
    w.card(&Card::new("TABDMP1", f))
}

/// The analysis frequencies: FREQ1 for one evenly spaced piece, otherwise every value in FREQ.
fn frequencies(w: &mut CardWriter, deck: &Deck) -> Result<Vec<f64>> {
    let m = deck.model;
    let grid = frequency_grid(&m.frequencies, &deck.modes.frequencies_hz());
    if grid.is_empty() {
        return Err(Error::Unsupported(
            "a random deck needs the model's [frequencies]".into(),
        ));
    }
    match m.frequencies.as_slice() {
        [crate::model::FrequencySpec::Linear { start, step, .. }] => {
            let n = grid.len() as i64 - 1;
            w.card(&Card::new(
                "FREQ1",
                vec![
                    Field::Int(FREQUENCY_SET),
                    Field::Real(*start),
                    Field::Real(*step),
                    Field::Int(n),
                ],
            ))?;
        }
        _ => {
            let mut f = vec![Field::Int(FREQUENCY_SET)];
            f.extend(grid.iter().map(|&x| Field::Real(x)));
            w.card(&Card::new("FREQ", f))?;
        }
    }
    Ok(grid)
}

/// The excitation's ASD in the deck's units ((length/s²)²/Hz) as breakpoints covering `grid`:
/// the model's breakpoints inside the grid's span plus the levels at its ends, so log-log
/// interpolation of this table equals the model's profile (extrapolated as the model says).
fn asd_breakpoints(e: &Excitation, grid: &[f64]) -> Result<Vec<(f64, f64)>> {
    let (lo, hi) = (grid[0], grid[grid.len() - 1]);
    let level = |f: f64| {
        e.asd.level_model_units(f).ok_or_else(|| {
            Error::Unsupported(format!(
                "excitation \"{}\": no ASD level at {f} Hz (outside the table)",
                e.name
            ))
        })
    };
    let mut points = vec![(lo, level(lo)?)];
    for &[f, _] in &e.asd.points {
        if f > lo && f < hi {
            points.push((f, level(f)?));
        }
    }
    if hi > lo {
        points.push((hi, level(hi)?));
    }
    Ok(points)
}

fn tabrnd1(w: &mut CardWriter, axes: Option<(&str, &str)>, points: &[(f64, f64)]) -> Result<()> {
    let mut f = vec![Field::Int(PSD_TABLE)];
    match axes {
        Some((x, y)) => f.extend([Field::from(x), Field::from(y)]),
        None => f.extend([Field::Blank, Field::Blank]),
    }
    f.extend(std::iter::repeat_n(Field::Blank, 5));
    for &(x, y) in points {
        f.extend([Field::Real(x), Field::Real(y)]);
    }
    f.push("ENDT".into());
    w.card(&Card::new("TABRND1", f))
}

/// RANDPS: subcase 1 with itself, factor 1 (the table already holds the deck's units).
fn randps(w: &mut CardWriter) -> Result<()> {
    w.card(&Card::new(
        "RANDPS",
        vec![
            Field::Int(RANDOM_SET),
            Field::Int(1),
            Field::Int(1),
            Field::Real(1.0),
            Field::Real(0.0),
            Field::Int(PSD_TABLE),
        ],
    ))
}

/// A TABLED1 of 1.0 over every frequency: the load's shape is flat, the PSD does the rest.
fn unit_load_table(w: &mut CardWriter, top: f64, axes: bool) -> Result<()> {
    let mut f = vec![Field::Int(LOAD_TABLE)];
    if axes {
        f.extend([Field::from("LINEAR"), Field::from("LINEAR")]);
    } else {
        f.extend([Field::Blank, Field::Blank]);
    }
    f.extend(std::iter::repeat_n(Field::Blank, 5));
    f.extend([0.0, 1.0, top, 1.0].map(Field::Real));
    f.push("ENDT".into());
    w.card(&Card::new("TABLED1", f))
}

/// The large-mass base drive: GRID 400 in CORD2R 400 (x = drive direction), free only along x,
/// master of the base grids, carrying 10⁶ × the body's mass, with DAREA = that mass so a unit
/// load is a unit base acceleration. `rload_type` is MSC's explicit RLOAD1 TYPE.
fn large_mass_drive(
    w: &mut CardWriter,
    deck: &Deck,
    e: &Excitation,
    rbe2: &'static str,
    rload_type: Option<&str>,
) -> Result<()> {
    let m = deck.model;
    let d = e.direction;
    let z = perpendicular(&d);
    w.comment(&format!(
        "base drive: large mass {LARGE_MASS_FACTOR:e} x body mass on GRID {BASE_MASTER_GRID}, free only along the drive"
    ));
    cord2r(w, DRIVE_CORD, &m.body.cg, &d, &z)?;
    let mut f = vec![Field::Int(BASE_MASTER_GRID), Field::Blank];
    f.extend(vector_fields(&m.body.cg));
    f.push(Field::Int(DRIVE_CORD));
    w.card(&Card::new("GRID", f))?;
    let big = LARGE_MASS_FACTOR * m.body.mass;
    w.card(&Card::new(
        "CONM2",
        vec![
            Field::Int(LARGE_CONM2),
            Field::Int(BASE_MASTER_GRID),
            Field::Int(0),
            Field::Real(big),
        ],
    ))?;
    rigid(w, rbe2, BASE_RBE2, BASE_MASTER_GRID, &base_grids(m))?;
    spc1(w, 23456, &[BASE_MASTER_GRID])?;
    w.card(&Card::new(
        "DAREA",
        vec![
            Field::Int(EXCITE_SET),
            Field::Int(BASE_MASTER_GRID),
            Field::Int(1),
            Field::Real(big),
        ],
    ))?;
    let mut f = vec![
        Field::Int(DLOAD_SET),
        Field::Int(EXCITE_SET),
        Field::Blank,
        Field::Blank,
        Field::Int(LOAD_TABLE),
    ];
    if let Some(t) = rload_type {
        f.extend([Field::Blank, Field::from(t)]);
    }
    w.card(&Card::new("RLOAD1", f))
}

/// A unit vector perpendicular to `d`: the basic axis least aligned with it, orthogonalised.
fn perpendicular(d: &Vector3<f64>) -> Vector3<f64> {
    let k = (0..3)
        .min_by(|&a, &b| d[a].abs().total_cmp(&d[b].abs()))
        .unwrap_or(0);
    let e = Vector3::ith(k, 1.0);
    (e - d * d.dot(&e)).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_template_placeholder_is_known() {
        for t in [
            msc::MODES_TEMPLATE,
            msc::RANDOM_TEMPLATE,
            mystran::MODES_TEMPLATE,
            nastran95::MODES_TEMPLATE,
            nastran95::RANDOM_TEMPLATE,
        ] {
            let values = [
                ("HEADER", ""),
                ("TITLE", ""),
                ("SUBTITLE", ""),
                ("OUTPUT_SET", ""),
                ("XY_REQUESTS", ""),
                ("BULK", ""),
            ];
            render(t, &values).unwrap();
        }
        assert!(render("{{NOPE}}", &[]).is_err());
    }

    #[test]
    fn templates_select_the_sets_the_bulk_data_defines() {
        let modes = [
            msc::MODES_TEMPLATE,
            mystran::MODES_TEMPLATE,
            nastran95::MODES_TEMPLATE,
        ];
        let random = [msc::RANDOM_TEMPLATE, nastran95::RANDOM_TEMPLATE];
        for t in modes.iter().chain(&random) {
            assert!(t.contains(&format!("\nMETHOD = {METHOD_SET}\n")), "{t}");
            assert!(t.contains(&format!("\nSPC = {SPC_SET}\n")), "{t}");
        }
        for t in random {
            for (name, id) in [
                ("FREQUENCY", FREQUENCY_SET),
                ("DLOAD", DLOAD_SET),
                ("SDAMPING", SDAMPING_SET),
                ("RANDOM", RANDOM_SET),
            ] {
                assert!(t.contains(&format!("{name} = {id}\n")), "{name} in {t}");
            }
        }
    }

    #[test]
    fn perpendicular_is_perpendicular() {
        for d in [
            Vector3::x(),
            Vector3::z(),
            Vector3::new(1.0, 0.5, 0.25).normalize(),
        ] {
            let z = perpendicular(&d);
            assert!(d.dot(&z).abs() < 1e-15 && (z.norm() - 1.0).abs() < 1e-15);
        }
    }
}
