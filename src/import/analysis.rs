//! The analysis data the case control selects: the ground (SPC/SPC1/SPCADD), modal damping
//! (TABDMP1), the frequency grid (FREQ, FREQ1 to FREQ5) and the base excitation
//! (RANDPS + TABRND1, driven through RLOAD1/RLOAD2 by SPCD on the ground or DAREA on a large mass).

use super::cards::Card;
use super::case::CaseControl;
use super::geometry::Geometry;
use crate::error::{Error, Result};
use crate::model::file::number;
use nalgebra::Vector3;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Cards of `name` whose set id (field 2) is `sid`.
fn in_set<'a>(cards: &'a [Card], names: &[&str], sid: i64) -> Vec<&'a Card> {
    cards
        .iter()
        .filter(|c| {
            names.contains(&c.name.as_str()) && c.int_or_blank(0).ok().flatten() == Some(sid)
        })
        .collect()
}

/// Grids constrained in the selected SPC set (all SPC sets when case control selects none),
/// each with its constrained components as digits.
pub fn constraints(cards: &[Card], case: &CaseControl) -> Result<BTreeMap<i64, BTreeSet<u8>>> {
    let mut sets: BTreeSet<i64> = BTreeSet::new();
    match case.set("SPC") {
        Some(sid) => {
            let mut todo = vec![sid];
            while let Some(s) = todo.pop() {
                if !sets.insert(s) {
                    continue;
                }
                for add in in_set(cards, &["SPCADD"], s) {
                    for k in 1..add.fields.len() {
                        if let Some(id) = add.int_or_blank(k)? {
                            todo.push(id);
                        }
                    }
                }
            }
        }
        None => sets.extend(
            cards
                .iter()
                .filter(|c| c.name == "SPC" || c.name == "SPC1")
                .filter_map(|c| c.int_or_blank(0).ok().flatten()),
        ),
    }
    let mut out: BTreeMap<i64, BTreeSet<u8>> = BTreeMap::new();
    for sid in sets {
        for card in in_set(cards, &["SPC1"], sid) {
            let digits = components(card, 1)?;
            let mut k = 2;
            while k < card.fields.len() {
                if card.text(k + 1) == "THRU" {
                    let (a, b) = (card.int(k)?, card.int(k + 2)?);
                    if b.checked_sub(a)
                        .is_none_or(|d| !(0..=1_000_000).contains(&d))
                    {
                        return Err(card.error(format!("{a} THRU {b}: not an ascending range")));
                    }
                    for g in a..=b {
                        out.entry(g).or_default().extend(&digits);
                    }
                    k += 3;
                    continue;
                }
                if let Some(g) = card.int_or_blank(k)? {
                    out.entry(g).or_default().extend(&digits);
                }
                k += 1;
            }
        }
        for card in in_set(cards, &["SPC"], sid) {
            for at in [1, 4] {
                if let Some(g) = card.int_or_blank(at)? {
                    out.entry(g).or_default().extend(components(card, at + 1)?);
                }
            }
        }
    }
    Ok(out)
}

/// The grids with permanent constraints (GRID or GRDSET field 8, PS), each with its components
/// and the card that sets them.
pub fn permanent_constraints<'a>(
    geometry: &Geometry<'a>,
) -> Result<BTreeMap<i64, (BTreeSet<u8>, &'a Card)>> {
    let mut out = BTreeMap::new();
    for (g, card) in geometry.permanent_constraints() {
        if card.text(6) != "0" {
            out.insert(g, (components(card, 6)?, card));
        }
    }
    Ok(out)
}

/// A component field such as 123456 as its digits.
fn components(card: &Card, at: usize) -> Result<BTreeSet<u8>> {
    let text = card.text(at);
    let digits: BTreeSet<u8> = text.bytes().map(|b| b.wrapping_sub(b'0')).collect();
    if text.is_empty() || digits.iter().any(|d| !(1..=6).contains(d)) {
        return Err(card.error(format!(
            "field {}: expected components (digits 1 to 6), found \"{text}\"",
            at + 2
        )));
    }
    Ok(digits)
}

/// The ζ of a TABDMP1 at frequency f (linear between points, the ends held).
pub struct DampingTable {
    pub points: Vec<(f64, f64)>,
}

impl DampingTable {
    pub fn zeta_at(&self, f: f64) -> f64 {
        interpolate(&self.points, f)
    }

    pub fn is_flat(&self) -> bool {
        self.points.windows(2).all(|w| w[0].1 == w[1].1)
    }
}

fn interpolate(points: &[(f64, f64)], f: f64) -> f64 {
    let (first, last) = (points[0], points[points.len() - 1]);
    if f <= first.0 {
        return first.1;
    }
    for w in points.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        if f <= x1 {
            return if x1 > x0 {
                y0 + (y1 - y0) * (f - x0) / (x1 - x0)
            } else {
                y1
            };
        }
    }
    last.1
}

/// The (x, y) pairs of a TABLED1/TABRND1/TABDMP1 from field 10 on, up to ENDT.
fn table_points(card: &Card) -> Result<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut k = 8;
    while k < card.fields.len() && card.text(k) != "ENDT" {
        if card.text(k) == "SKIP" {
            k += 2;
            continue;
        }
        out.push((card.real(k)?, card.real(k + 1)?));
        k += 2;
    }
    if out.is_empty() {
        return Err(card.error("the table has no (x, y) pairs"));
    }
    if out.windows(2).any(|w| w[1].0 < w[0].0) {
        return Err(card.error("the table's x values decrease"));
    }
    Ok(out)
}

fn one_table<'a>(
    file: &Path,
    cards: &'a [Card],
    name: &str,
    id: i64,
    by: &str,
) -> Result<&'a Card> {
    let found = in_set(cards, &[name], id);
    match found.as_slice() {
        [one] => Ok(one),
        [] => Err(Error::import(
            file,
            format!("{by} refers to {name} {id}, which is not in the deck"),
        )),
        [_, second, ..] => Err(second.error(format!("duplicate {name} id {id}"))),
    }
}

/// TABDMP1 of the SDAMPING set as ζ: TYPE G (the default) is g = 2ζ, CRIT is ζ, Q is 1/(2ζ).
pub fn damping(file: &Path, cards: &[Card], case: &CaseControl) -> Result<Option<DampingTable>> {
    let Some(id) = case.set("SDAMPING") else {
        return Ok(None);
    };
    let card = one_table(file, cards, "TABDMP1", id, &format!("SDAMPING = {id}"))?;
    let kind = card.text(1);
    let points = table_points(card)?
        .into_iter()
        .map(|(f, v)| match kind.as_ref() {
            "" | "G" => Ok((f, v / 2.0)),
            "CRIT" => Ok((f, v)),
            "Q" if v > 0.0 => Ok((f, 1.0 / (2.0 * v))),
            _ => Err(card.error(format!(
                "TYPE \"{kind}\" with value {v}: expected G, CRIT or Q (> 0)"
            ))),
        })
        .collect::<Result<_>>()?;
    Ok(Some(DampingTable { points }))
}

/// Lowest and highest analysis frequency.
pub type Span = (f64, f64);

/// The FREQUENCY set as TOML inline tables of `[frequencies]`, and its span.
pub fn frequencies(
    file: &Path,
    cards: &[Card],
    case: &CaseControl,
) -> Result<(Vec<String>, Option<Span>)> {
    let Some(sid) = case.set("FREQUENCY") else {
        return Ok((Vec::new(), None));
    };
    let names = ["FREQ", "FREQ1", "FREQ2", "FREQ3", "FREQ4", "FREQ5"];
    let found = in_set(cards, &names, sid);
    if found.is_empty() {
        return Err(Error::import(
            file,
            format!("FREQUENCY = {sid} selects no FREQ card in the deck"),
        ));
    }
    let mut out = Vec::new();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for card in found {
        let (spec, a, b) = match card.name.as_str() {
            "FREQ" => {
                let values: Vec<f64> = (1..card.fields.len())
                    .filter(|&k| !card.text(k).is_empty())
                    .map(|k| card.real(k))
                    .collect::<Result<_>>()?;
                let list: Vec<String> = values.iter().map(|v| number(*v)).collect();
                let (a, b) = values
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                        (a.min(v), b.max(v))
                    });
                (format!("{{ list = [{}] }}", list.join(", ")), a, b)
            }
            "FREQ1" => {
                let (f1, df, n) = (
                    card.real(1)?,
                    card.real(2)?,
                    card.int_or_blank(3)?.unwrap_or(1),
                );
                let stop = f1 + df * n as f64;
                (
                    format!(
                        "{{ spacing = \"linear\", start = {}, stop = {}, step = {} }}",
                        number(f1),
                        number(stop),
                        number(df)
                    ),
                    f1,
                    stop,
                )
            }
            "FREQ2" => {
                let (f1, f2, n) = (
                    card.real(1)?,
                    card.real(2)?,
                    card.int_or_blank(3)?.unwrap_or(1),
                );
                (
                    format!(
                        "{{ spacing = \"log\", start = {}, stop = {}, points = {} }}",
                        number(f1),
                        number(f2),
                        n.saturating_add(1)
                    ),
                    f1,
                    f2,
                )
            }
            "FREQ4" => {
                let (f1, f2) = (card.real_or(1, 0.0)?, card.real(2)?);
                let (spread, nfm) = (card.real_or(3, 0.1)?, card.int_or_blank(4)?.unwrap_or(3));
                (
                    format!(
                        "{{ spacing = \"modal\", start = {}, stop = {}, spread = {}, points_per_mode = {nfm} }}",
                        number(f1),
                        number(f2),
                        number(spread)
                    ),
                    f1,
                    f2,
                )
            }
            "FREQ3" => {
                let f1 = card.real(1)?;
                let f2 = card.real_or(2, f1)?;
                let scale = match card.text(3).to_ascii_uppercase().as_str() {
                    "" | "LINEAR" => "linear",
                    "LOG" => "log",
                    other => {
                        return Err(card.error(format!(
                            "field 5 (TYPE): expected LINEAR or LOG, found {other}"
                        )));
                    }
                };
                let nef = card.int_or_blank(4)?.unwrap_or(10);
                let cluster = card.real_or(5, 1.0)?;
                (
                    format!(
                        "{{ spacing = \"between-modes\", start = {}, stop = {}, points = {nef}, cluster = {}, scale = \"{scale}\" }}",
                        number(f1),
                        number(f2),
                        number(cluster)
                    ),
                    f1,
                    f2,
                )
            }
            "FREQ5" => {
                let (f1, f2) = (card.real_or(1, 0.0)?, card.real(2)?);
                let fractions: Vec<String> = (3..card.fields.len())
                    .filter(|&k| !card.text(k).is_empty())
                    .map(|k| card.real(k).map(number))
                    .collect::<Result<_>>()?;
                (
                    format!(
                        "{{ spacing = \"fractions\", start = {}, stop = {}, fractions = [{}] }}",
                        number(f1),
                        number(f2),
                        fractions.join(", ")
                    ),
                    f1,
                    f2,
                )
            }
            other => {
                return Err(card.error(format!(
                    "{other} is not represented (the model's grids are FREQ and FREQ1 to FREQ5)"
                )));
            }
        };
        out.push(spec);
        lo = lo.min(a);
        hi = hi.max(b);
    }
    Ok((out, Some((lo, hi))))
}

/// A base excitation: its direction in basic and its ASD in (length/time²)²/Hz.
pub struct DeckExcitation {
    pub name: String,
    pub direction: Vector3<f64>,
    pub points: Vec<(f64, f64)>,
    pub linear_table: bool,
}

/// What the base is: its grids with their constraints, and the large mass if there is one.
pub struct Base<'a> {
    pub ground: &'a BTreeSet<i64>,
    pub large_mass: Option<(&'a BTreeSet<i64>, f64)>,
}

/// The random excitation of the chosen subcase: RANDPS (its scale X) on TABRND1, the load from
/// the DLOAD set's RLOAD1/RLOAD2 on SPCD (ground grids) or DAREA (the large mass).
pub fn excitation(
    file: &Path,
    cards: &[Card],
    case: &CaseControl,
    geometry: &mut Geometry,
    base: &Base,
) -> Result<Option<DeckExcitation>> {
    let Some(random) = case.set("RANDOM") else {
        return Ok(None);
    };
    let randps = in_set(cards, &["RANDPS"], random);
    let card = match randps.as_slice() {
        [one] => *one,
        [] => {
            return Err(Error::import(
                file,
                format!("RANDOM = {random} selects no RANDPS card"),
            ));
        }
        [_, second, ..] => {
            return Err(second.error(
                "a second RANDPS in the RANDOM set: only one excitation per subcase is represented",
            ));
        }
    };
    if card.real_or(4, 0.0)? != 0.0 {
        return Err(card.error("a complex (Y ≠ 0) PSD is not represented"));
    }
    let scale = card.real(3)?;
    let tid = card.int(5)?;
    let table = one_table(file, cards, "TABRND1", tid, &card.label())?;
    let linear_table = !(table.text(1) == "LOG" && table.text(2) == "LOG");
    let dload = case
        .set("DLOAD")
        .ok_or_else(|| card.error("the subcase selects no DLOAD, so the PSD drives nothing"))?;
    let rloads = in_set(cards, &["RLOAD1", "RLOAD2"], dload);
    let rload = match rloads.as_slice() {
        [one] => *one,
        [] => {
            return Err(Error::import(
                file,
                format!(
                    "DLOAD = {dload} selects no RLOAD1/RLOAD2 (DLOAD combinations are not represented)"
                ),
            ));
        }
        [_, second, ..] => {
            return Err(second.error("a second RLOAD in the DLOAD set is not represented"));
        }
    };
    let amplitude = match rload.int_or_blank(4)? {
        None => rload.real_or(4, 0.0)?,
        Some(tb) => {
            let t = table_points(one_table(file, cards, "TABLED1", tb, &rload.label())?)?;
            if t.windows(2).any(|w| w[0].1 != w[1].1) {
                return Err(rload.error(format!(
                    "TABLED1 {tb} is not flat: a frequency-shaped load is not represented (the PSD carries the shape)"
                )));
            }
            t[0].1
        }
    };
    let kind = rload.text(6);
    let excite = rload.int(1)?;
    // Each driven grid's motion (SPCD) or each load (DAREA), summed over its components.
    let mut per_grid: BTreeMap<i64, (Vector3<f64>, &Card)> = BTreeMap::new();
    for c in in_set(cards, &["SPCD", "DAREA"], excite) {
        let spcd = c.name == "SPCD";
        if spcd && !matches!(kind.as_ref(), "ACCE" | "A" | "3") {
            return Err(rload.error(format!(
                "TYPE \"{kind}\": SPCD is represented as enforced acceleration (TYPE ACCE) only"
            )));
        }
        for at in [1, 4] {
            let Some(g) = c.int_or_blank(at)? else {
                continue;
            };
            let value = c.real_or(at + 2, 0.0)?;
            let grid = geometry.grid(g, c)?;
            let (per_unit, on_base) = match (spcd, base.large_mass) {
                (true, _) => (1.0, base.ground.contains(&g)),
                (false, Some((grids, mass))) => (1.0 / mass, grids.contains(&g)),
                (false, None) => (1.0, false),
            };
            if !on_base {
                return Err(c.error(format!(
                    "GRID {g} is not {} — only a base drive is represented",
                    if spcd {
                        "a ground grid"
                    } else {
                        "on the large-mass base"
                    }
                )));
            }
            let entry = per_grid.entry(g).or_insert((Vector3::zeros(), c));
            for d in components(c, at + 1)? {
                if d > 3 {
                    return Err(c.error("a rotational base drive is not represented"));
                }
                entry.0 += grid.axes.column(usize::from(d - 1)) * value * per_unit;
            }
        }
    }
    let spcd = per_grid.values().any(|(_, c)| c.name == "SPCD");
    let mut drive: Option<Vector3<f64>> = None;
    for (g, (v, c)) in &per_grid {
        drive = match drive {
            // Every driven ground grid moves alike (the base is rigid).
            Some(d) if spcd && (d - v).norm() > 1e-9 * d.norm() => {
                return Err(c.error(format!(
                    "GRID {g} is driven along {v:?} but another base grid along {d:?}: a rigid base moves alike"
                )));
            }
            Some(d) if spcd => Some(d),
            Some(d) => Some(d + v),
            None => Some(*v),
        };
    }
    let direction = drive
        .ok_or_else(|| rload.error(format!("EXCITEID {excite}: no SPCD or DAREA of that id")))?
        * amplitude;
    let norm = direction.norm();
    if norm <= 0.0 || !norm.is_finite() {
        return Err(rload.error("the base drive has zero amplitude"));
    }
    let points = table_points(table)?
        .into_iter()
        .map(|(f, s)| (f, s * scale * norm * norm))
        .collect();
    Ok(Some(DeckExcitation {
        name: format!("randps-{random}"),
        direction: direction / norm,
        points,
        linear_table,
    }))
}
