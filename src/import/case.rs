//! Executive and case control: the solution sequence, the bulk data sets the chosen subcase
//! selects (METHOD, SPC, DLOAD, RANDOM, FREQUENCY, SDAMPING), the title and the grids output is
//! asked for (DISPLACEMENT/VELOCITY/ACCELERATION sets and XY requests).

use super::cards::ControlLine;
use crate::error::{Error, Result};
use std::collections::BTreeMap;
use std::path::Path;

/// What the deck's case control asks of the bulk data, for one subcase.
#[derive(Debug, Default, Clone)]
pub struct CaseControl {
    pub sol: Option<String>,
    pub title: Option<String>,
    /// The subcase used, when the deck has subcases.
    pub subcase: Option<i64>,
    /// Every subcase id in deck order.
    pub subcases: Vec<i64>,
    /// Selections such as ("SPC", 1), ("DLOAD", 30).
    pub selections: BTreeMap<String, i64>,
    /// Grids output is requested for, in the order the requests name them; None for ALL.
    pub output_grids: Option<Vec<i64>>,
    /// Every output request of the subcase (with the global ones) as written.
    pub requests: Vec<String>,
}

impl CaseControl {
    pub fn set(&self, name: &str) -> Option<i64> {
        self.selections.get(name).copied()
    }
}

/// Selections read from case control, case-insensitive keys cut to their first four letters
/// (DISPLACEMENT = DISP, ACCELERATION = ACCE).
const SELECTIONS: [&str; 7] = ["METH", "SPC", "DLOA", "RAND", "FREQ", "SDAM", "MPC"];
const SELECTION_NAMES: [&str; 7] = [
    "METHOD",
    "SPC",
    "DLOAD",
    "RANDOM",
    "FREQUENCY",
    "SDAMPING",
    "MPC",
];
const OUTPUTS: [&str; 3] = ["DISP", "VELO", "ACCE"];
/// Output requests kept as what the run was asked for (first four letters).
const REQUESTS: [&str; 14] = [
    "DISP", "VELO", "ACCE", "SPCF", "MPCF", "FORC", "ELFO", "STRE", "ELST", "STRA", "ESE", "GPFO",
    "OLOA", "MEFF",
];

/// Reads executive and case control; `wanted` chooses a subcase (default: the first).
pub fn read(
    file: &Path,
    executive: &[ControlLine],
    case: &[ControlLine],
    wanted: Option<i64>,
) -> Result<CaseControl> {
    let mut out = CaseControl::default();
    for l in executive {
        let t = l.text.trim();
        if let Some(rest) = t.strip_prefix("SOL ") {
            out.sol = Some(rest.trim().to_string());
        }
    }
    // Global lines, then each subcase's lines.
    let mut blocks: Vec<(Option<i64>, Vec<&ControlLine>)> = vec![(None, Vec::new())];
    let lines = join_continued(case);
    for l in &lines {
        let t = l.text.trim();
        if let Some(rest) = t.strip_prefix("SUBCASE") {
            let id = rest.trim().parse::<i64>().map_err(|_| Error::Parse {
                file: file.to_path_buf(),
                message: format!(
                    "line {}: SUBCASE: expected an id, found \"{}\"",
                    l.line,
                    rest.trim()
                ),
            })?;
            out.subcases.push(id);
            blocks.push((Some(id), Vec::new()));
        } else if t.starts_with("OUTPUT(") || t.starts_with("OUTPUT ") || t == "OUTPUT" {
            // XY and plot packets apply to the whole deck.
            blocks.push((None, Vec::new()));
        } else if let Some(last) = blocks.last_mut() {
            last.1.push(l);
        }
    }
    let chosen = match wanted {
        Some(id) if !out.subcases.contains(&id) => {
            return Err(Error::import(
                file,
                format!("--subcase {id}: the deck's subcases are {:?}", out.subcases),
            ));
        }
        Some(id) => Some(id),
        None => out.subcases.first().copied(),
    };
    out.subcase = chosen;
    let mut sets: BTreeMap<i64, Option<Vec<i64>>> = BTreeMap::new();
    let mut requested: Vec<String> = Vec::new();
    let mut xy_grids: Vec<i64> = Vec::new();
    for (subcase, block) in &blocks {
        if subcase.is_some() && *subcase != chosen {
            continue;
        }
        for l in block {
            let t = l.text.trim();
            if let Some(title) = t.strip_prefix("TITLE") {
                if let Some(v) = title.trim_start().strip_prefix('=') {
                    out.title = Some(v.trim().to_string());
                }
                continue;
            }
            if t.starts_with("XYPRINT") || t.starts_with("XYPUNCH") || t.starts_with("XYPLOT") {
                xy_grids.extend(xy_request_grids(t));
                out.requests.push(t.to_string());
                continue;
            }
            if let Some(rest) = t.strip_prefix("SET ") {
                let (id, list) = rest.split_once('=').unwrap_or((rest, ""));
                if let Ok(id) = id.trim().parse::<i64>() {
                    sets.insert(id, set_members(list));
                }
                continue;
            }
            let Some((key, value)) = t.split_once('=') else {
                continue;
            };
            let key = key.split('(').next().unwrap_or("").trim();
            let short: String = key.chars().take(4).collect();
            if let Some(k) = SELECTIONS.iter().position(|s| *s == short)
                && let Ok(v) = value.trim().parse::<i64>()
            {
                out.selections.insert(SELECTION_NAMES[k].to_string(), v);
            }
            if OUTPUTS.contains(&short.as_str()) {
                requested.push(value.trim().to_string());
            }
            let word: String = key
                .chars()
                .take_while(|c| c.is_ascii_alphabetic())
                .collect();
            if REQUESTS.iter().any(|r| word.starts_with(r)) {
                out.requests.push(t.to_string());
            }
        }
    }
    let mut grids: Vec<i64> = Vec::new();
    let mut all = false;
    for r in &requested {
        match r.as_str() {
            "ALL" => all = true,
            "NONE" => {}
            id => match id.parse::<i64>().ok().and_then(|s| sets.get(&s)) {
                Some(Some(members)) => grids.extend(members),
                Some(None) => all = true,
                None => {}
            },
        }
    }
    grids.extend(xy_grids);
    let mut seen = std::collections::BTreeSet::new();
    grids.retain(|g| seen.insert(*g));
    out.output_grids = if all && grids.is_empty() {
        None
    } else {
        Some(grids)
    };
    Ok(out)
}

/// Case control continues a line that ends in a comma.
fn join_continued(lines: &[ControlLine]) -> Vec<ControlLine> {
    let mut out: Vec<ControlLine> = Vec::new();
    let mut open = false;
    for l in lines {
        match out.last_mut() {
            Some(last) if open => {
                last.text.push(' ');
                last.text.push_str(l.text.trim());
            }
            _ => out.push(l.clone()),
        }
        open = l.text.trim_end().ends_with(',');
    }
    out
}

/// `1, 301 THRU 305, 400`; None for ALL. Ranges longer than a million ids are cut there.
fn set_members(list: &str) -> Option<Vec<i64>> {
    if list.trim() == "ALL" {
        return None;
    }
    let mut out = Vec::new();
    let words: Vec<&str> = list
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|w| !w.is_empty())
        .collect();
    let mut k = 0;
    while k < words.len() {
        if let Ok(a) = words[k].parse::<i64>() {
            if words.get(k + 1) == Some(&"THRU")
                && let Some(Ok(b)) = words.get(k + 2).map(|w| w.parse::<i64>())
            {
                out.extend(a..=b.min(a.saturating_add(1_000_000)));
                k += 3;
                continue;
            }
            out.push(a);
        }
        k += 1;
    }
    Some(out)
}

/// The grids of an XY request: `XYPRINT ACCE PSDF / 2(T1) / 2(T2)` → [2, 2].
fn xy_request_grids(line: &str) -> Vec<i64> {
    line.split('/')
        .skip(1)
        .filter_map(|curve| curve.split('(').next()?.trim().parse::<i64>().ok())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(text: &str) -> Vec<ControlLine> {
        text.lines()
            .enumerate()
            .map(|(i, t)| ControlLine {
                text: t.to_string(),
                line: i + 1,
            })
            .collect()
    }

    #[test]
    fn subcase_selections_inherit_the_global_ones() {
        let case = lines(
            "TITLE = BOX\nSPC = 7\nSET 5 = 12, 20 THRU 22,\n  40\nSUBCASE 1\n METHOD = 3\n DISP = 5\nSUBCASE 2\n METHOD = 4\nOUTPUT(XYPLOT)\nXYPRINT ACCE PSDF / 50(T1) / 50(T2)\n",
        );
        let c = read(Path::new("d"), &[], &case, Some(2)).unwrap();
        assert_eq!((c.set("SPC"), c.set("METHOD")), (Some(7), Some(4)));
        assert_eq!(c.output_grids, Some(vec![50]));
        let c = read(Path::new("d"), &[], &case, None).unwrap();
        assert_eq!(c.set("METHOD"), Some(3));
        assert_eq!(c.output_grids, Some(vec![12, 20, 21, 22, 40, 50]));
        assert_eq!(c.title.as_deref(), Some("BOX"));
        assert!(read(Path::new("d"), &[], &case, Some(9)).is_err());
    }
}
