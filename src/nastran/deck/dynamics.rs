//! The bulk data of the analysis: the eigenvalue method, damping, frequencies, the ASD and the
//! base drive (large mass or enforced motion).

use super::*;
use crate::nastran::card::Conm2;

/// EIGR with Givens (all six roots of a 6-DOF problem, which EIGRL refuses in MYSTRAN), mass
/// normalised, over 0 to ten times the highest native frequency.
pub(super) fn eigr_givens(w: &mut CardWriter, deck: &Deck, roots: usize) -> Result<()> {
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

pub(super) fn upper_frequency(modes: &Modes) -> f64 {
    let top = modes.frequencies_hz().into_iter().fold(0.0, f64::max);
    // A round number well above the highest root, so round-off cannot push a root out.
    10f64.powf((top * 10.0).max(1.0).log10().ceil())
}

/// ζ of each native mode: the model's modal ratio plus its Rayleigh part α/(2ω) + βω/2 (the
/// native solution adds them the same way; Rayleigh damping is proportional, so exactly a ζ per
/// mode). The isolators' dampers are written separately, and so is structural damping, except
/// in a transient, where the native solution takes G as viscous ζ = G/2 at every mode and the
/// deck does the same.
pub(super) fn modal_zeta(deck: &Deck) -> Vec<f64> {
    let d = &deck.model.damping;
    let structural = match deck.options.analysis {
        Analysis::Shock => d.structural.unwrap_or(0.0) / 2.0,
        _ => 0.0,
    };
    deck.modes
        .modes
        .iter()
        .enumerate()
        .map(|(r, m)| d.zeta_at(r, m.angular_frequency) + structural)
        .collect()
}

/// TABDMP1 of modal damping: one flat value, or ζ at each native frequency. `type_field` is the
/// explicit TYPE (MSC: CRIT); `factor` turns ζ into the table's value (2 for g).
pub(super) fn damping_table(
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
pub(super) fn frequencies(w: &mut CardWriter, deck: &Deck) -> Result<Vec<f64>> {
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
pub(super) fn asd_breakpoints(e: &Excitation, grid: &[f64]) -> Result<Vec<(f64, f64)>> {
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

pub(super) fn tabrnd1(
    w: &mut CardWriter,
    axes: Option<(&str, &str)>,
    points: &[(f64, f64)],
) -> Result<()> {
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
pub(super) fn randps(w: &mut CardWriter) -> Result<()> {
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
pub(super) fn unit_load_table(w: &mut CardWriter, top: f64, axes: bool) -> Result<()> {
    tabled1(w, LOAD_TABLE, axes, [(0.0, 1.0), (top, 1.0)])
}

/// TABLED1 `id` through `points` (x, y); `axes` writes MSC's LINEAR LINEAR, blank (linear)
/// where a dialect reads no axis types.
pub(super) fn tabled1(
    w: &mut CardWriter,
    id: i64,
    axes: bool,
    points: impl IntoIterator<Item = (f64, f64)>,
) -> Result<()> {
    let mut f = vec![Field::Int(id)];
    if axes {
        f.extend([Field::from("LINEAR"), Field::from("LINEAR")]);
    } else {
        f.extend([Field::Blank, Field::Blank]);
    }
    f.extend(std::iter::repeat_n(Field::Blank, 5));
    for (x, y) in points {
        f.extend([Field::Real(x), Field::Real(y)]);
    }
    f.push("ENDT".into());
    w.card(&Card::new("TABLED1", f))
}

/// The large-mass base drive of a random deck: the large mass along the excitation, loaded by
/// RLOAD1 through the flat TABLED1. `rload_type` is MSC's explicit RLOAD1 TYPE.
pub(super) fn large_mass_drive(
    w: &mut CardWriter,
    deck: &Deck,
    e: &Excitation,
    rbe2: &'static str,
    rload_type: Option<&str>,
) -> Result<()> {
    large_mass(w, deck, &e.direction, rbe2)?;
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

/// GRID 400 in CORD2R 400 (x = drive direction `d`), free only along x, master of the base
/// grids, carrying 10⁶ × the body's mass, with DAREA = that mass so a unit load is a unit base
/// acceleration.
pub(super) fn large_mass(
    w: &mut CardWriter,
    deck: &Deck,
    d: &Vector3<f64>,
    rbe2: &'static str,
) -> Result<()> {
    let m = deck.model;
    let z = perpendicular(d);
    w.comment(&format!(
        "base drive: large mass {LARGE_MASS_FACTOR:e} x body mass on GRID {BASE_MASTER_GRID}, free only along the drive"
    ));
    cord2r(w, DRIVE_CORD, &m.body.cg, d, &z)?;
    grid(w, BASE_MASTER_GRID, &m.body.cg, DRIVE_CORD)?;
    let big = LARGE_MASS_FACTOR * m.body.mass;
    let conm2 = Conm2 {
        eid: LARGE_CONM2,
        grid: BASE_MASTER_GRID,
        cid: 0,
        mass: big,
        offset: [0.0; 3],
        inertia: [0.0; 6],
    };
    w.card(&conm2.card())?;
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
    ))
}

/// A unit vector perpendicular to `d`: the basic axis least aligned with it, orthogonalised.
pub(super) fn perpendicular(d: &Vector3<f64>) -> Vector3<f64> {
    let k = (0..3)
        .min_by(|&a, &b| d[a].abs().total_cmp(&d[b].abs()))
        .unwrap_or(0);
    let e = Vector3::ith(k, 1.0);
    (e - d * d.dot(&e)).normalize()
}
