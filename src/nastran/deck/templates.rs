//! The deck's text around the bulk data: the header comment, the executive and case control
//! from `bdf_templates/`, the output sets and XY requests, and the file name.

use super::*;

/// The base motion one deck holds: a random excitation or a shock pulse, by its name.
pub(super) struct BaseMotion<'a> {
    /// "excitation" or "shock", as the model's tables are named.
    pub kind: &'static str,
    pub name: &'a str,
    pub direction: Vector3<f64>,
}

impl<'a> BaseMotion<'a> {
    pub fn excitation(e: &'a Excitation) -> Self {
        BaseMotion {
            kind: "excitation",
            name: &e.name,
            direction: e.direction,
        }
    }

    pub fn shock(s: &'a Shock) -> Self {
        BaseMotion {
            kind: "shock",
            name: &s.name,
            direction: s.direction,
        }
    }
}

pub(super) fn header(deck: &Deck, motion: Option<&BaseMotion>) -> String {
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
    if let Some(b) = motion {
        let d = b.direction;
        w.comment(&format!(
            "{} \"{}\": base acceleration along ({}, {}, {})",
            b.kind, b.name, d.x, d.y, d.z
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
pub(super) fn render(template: &str, values: &[(&str, &str)]) -> Result<String> {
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
pub(super) fn title(text: &str) -> String {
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

pub(super) fn deck_file_name(deck: &Deck, motion: Option<&BaseMotion>, extension: &str) -> String {
    let stem = deck
        .model
        .source
        .path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("model");
    let (dialect, analysis) = (deck.dialect.name(), deck.options.analysis.name());
    match motion {
        None => format!("{stem}_{dialect}_{analysis}.{extension}"),
        Some(b) => format!("{stem}_{dialect}_{analysis}_{}.{extension}", b.name),
    }
}

/// Fills a dialect's template with the header, title, output requests, subcases and bulk data.
#[allow(clippy::too_many_arguments)]
pub(super) fn assemble(
    deck: &Deck,
    template: &str,
    motion: Option<&BaseMotion>,
    xy_verbs: &[&str],
    subcases: &str,
    bulk: String,
    extension: &str,
) -> Result<DeckFile> {
    let subtitle = motion
        .map(|b| title(&format!("base {} {}", b.kind, b.name)))
        .unwrap_or_default();
    let (header, title_line) = (header(deck, motion), title(&deck.model.title));
    let mut grids = response_grids(deck.model);
    if deck.options.analysis == Analysis::Shock {
        // The base's own motion, so relative motion is not a small difference of large
        // printed numbers taken from the body alone.
        grids.push(BASE_MASTER_GRID);
    }
    let (set, xy) = (output_set(&grids), xy_requests(deck.model, xy_verbs));
    let values = [
        ("HEADER", header.as_str()),
        ("TITLE", title_line.as_str()),
        ("SUBTITLE", subtitle.as_str()),
        ("OUTPUT_SET", set.as_str()),
        ("XY_REQUESTS", xy.as_str()),
        ("SUBCASES", subcases),
        ("BULK", bulk.as_str()),
    ];
    let text = render(template, &values)?;
    Ok(DeckFile {
        file_name: deck_file_name(deck, motion, extension),
        text,
    })
}

/// `SET 1 = 1, 301, …` for the response grids.
pub(super) fn output_set(grids: &[i64]) -> String {
    let ids: Vec<String> = grids.iter().map(|g| g.to_string()).collect();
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
pub(super) fn xy_requests(model: &Model, verbs: &[&str]) -> String {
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
