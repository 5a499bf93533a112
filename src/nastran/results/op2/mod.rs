//! Nastran OP2 (PARAM,POST,-1 with its header, or -2 without), 32- or 64-bit words, either
//! byte order, read as a stream of records (SPEC §15).
//!
//! The file header gives the solver and version; then each table is framed the same way
//! (`table.rs`), and the tables the result model holds are decoded as they pass: LAMA, the
//! OUG/OVG/OAG families (mode shapes, static, transient and complex vectors, random tables),
//! MSC's PSDF and the grid point weight (OGPWG).
//! Every other table is skipped. A file that stops making sense keeps what was read before,
//! with a warning; memory holds the results and one record, never the file.

mod gpwg;
mod lama;
mod random;
mod records;
mod table;
mod table3;
mod vectors;
mod words;

use super::{FeResults, FileKind, Heading, Solver};
use crate::error::{Error, Result};
use random::{RandomCurves, Statistic};
use records::{Records, Step, Stop};
use std::collections::BTreeMap;
use std::io::Read;
use std::path::Path;
use table::Table;
use table3::Table3;
use vectors::Skipped;

pub use words::Layout;

/// Whether a file starting with `head` is an OP2 (its first record a marker of 2 or 3).
pub fn looks_like_op2(head: &[u8]) -> bool {
    head.len() >= 12 && Layout::detect(head).is_some()
}

/// Reads an OP2 stream; `name` is used in messages.
pub fn parse<R: Read>(source: R, name: &Path) -> Result<FeResults> {
    let parse_error = |message: String| Error::Parse {
        file: name.to_path_buf(),
        message,
    };
    let stopped = |stop: Stop| match stop {
        Stop::Io(e) => Error::io(name, e),
        other => parse_error(format!("not a readable OP2: {other}")),
    };
    let mut records = Records::new(source).map_err(stopped)?.ok_or_else(|| {
        parse_error("not an OP2 file: it does not start with a 2 or 3 marker".into())
    })?;
    let mut out = FeResults::new(Solver::Msc, FileKind::Op2);
    file_header(&mut records, &mut out).map_err(stopped)?;
    let mut reader = Reader::default();
    let end = loop {
        match table::table_name(&mut records) {
            Ok(None) => break None,
            Ok(Some(table_name)) => {
                if !reader.tables.contains(&table_name) {
                    reader.tables.push(table_name.clone());
                }
                if let Err(stop) = reader.table(&table_name, &mut records, &mut out) {
                    break Some((stop, Some(table_name)));
                }
            }
            Err(stop) => break Some((stop, None)),
        }
    };
    let read_anything = !(out.eigenvalues.is_empty()
        && out.eigenvectors.is_empty()
        && out.real_vectors.is_empty()
        && out.complex_vectors.is_empty()
        && out.transient.is_empty()
        && out.grid_point_weight.is_none()
        && reader.curves_read == 0);
    if !read_anything && end.is_none() {
        out.warnings.push(format!(
            "no results: none of the file's tables ({}) holds eigenvalues, grid-point vectors, \
             transient histories, random response of grids or the grid point weight, which is what isoverify reads",
            reader.tables.join(", ")
        ));
    }
    reader.finish(&mut out);
    if let Some((stop, table_name)) = end {
        let place = table_name
            .map(|t| format!(" in table {t}"))
            .unwrap_or_default();
        match stop {
            Stop::Io(e) => return Err(Error::io(name, e)),
            _ if !read_anything => {
                return Err(parse_error(format!("{stop}{place}; no results before it")));
            }
            _ => {
                out.incomplete = Some(format!("{stop}{place}"));
                out.warnings
                    .push(format!("{stop}{place}: the results before it are kept"));
            }
        }
    }
    Ok(out)
}

/// POST,-1's header: `[3]` date (month, day, 2-digit year), `[7]` `NASTRAN FORT TAPE ID CODE - `,
/// then the version record (`NX10.1`; `XXXXXXXX` for MSC, which since 2014 adds the version's
/// digits, `XXXXXXXX20211   0   `, in a second block), then `[-1][0]`. POST,-2 has none.
fn file_header<R: Read>(records: &mut Records<R>, out: &mut FeResults) -> Step<()> {
    if records.peek_marker()? != Some(3) {
        out.warnings.push(
            "no OP2 header (PARAM,POST,-2): the solver is taken to be MSC, version unknown".into(),
        );
        return Ok(());
    }
    let date = records.single()?;
    let (a, b, year) = (date.int(0), date.int(1), date.int(2));
    records.single()?;
    let version = records.data()?;
    let version = version.text(0, version.len());
    let writer = Writer::of(&version, [a, b, year]);
    // Two-digit years come as (month, day, year); four-digit ones as (day, month, year).
    let (month, day, year) = if year > 2000 {
        (b, a, year)
    } else {
        (a, b, year + 2000)
    };
    if writer.solver != Solver::Mystran {
        out.run_date = super::detect::MONTHS
            .get(usize::try_from(month - 1).unwrap_or(usize::MAX))
            .map(|m| format!("{m} {day}, {year}"));
    }
    out.solver = writer.solver;
    out.version = writer.version;
    out.warnings.extend(writer.note);
    records.expect_marker(-1)?;
    records.expect_marker(0)
}

/// The program that wrote an OP2, from its header.
#[derive(Debug, PartialEq)]
struct Writer {
    solver: Solver,
    version: Option<String>,
    note: Option<String>,
}

impl Writer {
    /// `version` is the header's version text, `date` its three date words.
    fn of(version: &str, date: [i64; 3]) -> Writer {
        let writer = |solver, version: Option<&str>, note: Option<String>| Writer {
            solver,
            version: version.map(str::to_string),
            note,
        };
        if let Some(nx) = version.strip_prefix("NX") {
            return writer(Solver::Nx, Some(nx.trim()), None);
        }
        let Some(digits) = version.strip_prefix("XXXXXXXX") else {
            return writer(
                Solver::Unknown,
                Some(version).filter(|v| !v.is_empty()),
                Some(format!(
                    "the OP2 header names version {version:?}, which is neither MSC's nor NX's: \
                     the writing program is unknown"
                )),
            );
        };
        // MSC 2014 and later: the year and release, `20211` for 2021.1.
        let release: String = digits.chars().take_while(char::is_ascii_digit).collect();
        if release.len() == 5 {
            return writer(
                Solver::Msc,
                Some(&format!("{}.{}", &release[..4], &release[4..])),
                None,
            );
        }
        // MYSTRAN imitates MSC's header with a fixed date, 24 March 2021 (its OP2 writer's
        // constant), and no release digits, which MSC has written since 2014.
        if date == [3, 24, 21] {
            return writer(Solver::Mystran, None, None);
        }
        writer(Solver::Msc, None, None)
    }
}

/// What the tables read so far left to finish.
#[derive(Default)]
struct Reader {
    /// The names of the tables met, in file order.
    tables: Vec<String>,
    random: RandomCurves,
    curves_read: usize,
    skipped: BTreeMap<(String, Skipped), usize>,
}

impl Reader {
    fn table<R: Read>(
        &mut self,
        name: &str,
        records: &mut Records<R>,
        out: &mut FeResults,
    ) -> Step<()> {
        let mut table = table::open(records)?;
        let family = ["OUG", "OVG", "OAG", "BOUG"]
            .iter()
            .any(|p| name.starts_with(p));
        let sort2 = name.ends_with('2');
        let heading = if name == "LAMA" {
            blocks(&mut table, |_, data| lama::rows(data, &mut out.eigenvalues))
        } else if name == "OGPWG" {
            blocks(&mut table, |t3, data| {
                out.grid_point_weight =
                    gpwg::block(t3.word3, data).or(out.grid_point_weight.take());
            })
        } else if name == "PSDF" {
            blocks(&mut table, |t3, data| {
                random::psdf_block(t3, data, &mut out.curves);
                self.curves_read += 1;
            })
        } else if family {
            blocks(&mut table, |t3, data| match Statistic::of(name, t3) {
                Some(statistic) => {
                    self.random
                        .block(statistic, t3, data, sort2, &mut out.curves);
                    self.curves_read += 1;
                }
                None => {
                    if let Some(why) = vectors::block(t3, data, sort2, out) {
                        *self.skipped.entry((name.to_string(), why)).or_default() += 1;
                    }
                }
            })
        } else {
            table.skip().map(|_| None)
        }?;
        if out.heading.is_none() {
            out.heading = heading;
        }
        Ok(())
    }

    fn finish(self, out: &mut FeResults) {
        self.random.finish(&mut out.curves);
        vectors::set_frequencies(out);
        for ((table, why), n) in self.skipped {
            out.warnings.push(match why {
                Skipped::RealOfAnalysis(a) => format!(
                    "{table}: {n} block(s) of real rows from analysis code {a} (not statics, modes or transient) skipped"
                ),
                Skipped::Width(w) => {
                    format!("{table}: {n} block(s) of {w}-word rows (not 8 or 14) skipped")
                }
                Skipped::OffTime => format!(
                    "{table}: {n} transient block(s) with rows at a time their table does not \
                     hold at that place (a point missing at some times): those rows skipped"
                ),
            });
        }
    }
}

/// Calls `f` with each (table 3, table 4) pair of a results table; returns the first title,
/// subtitle and label.
fn blocks<R: Read>(
    table: &mut Table<'_, R>,
    mut f: impl FnMut(&Table3, words::Words),
) -> Step<Option<Heading>> {
    let mut header = None;
    let mut heading = None;
    while let Some((position, words)) = table.next()? {
        if position < 3 {
            continue;
        }
        if words.is_empty() {
            // An empty table 3 describes nothing: the block after it cannot be read.
            if position % 2 == 1 {
                header = None;
            }
            continue;
        }
        if position % 2 == 1 {
            if heading.is_none() {
                heading = Table3::heading(&words);
            }
            header = Some(Table3::read(&words));
        } else if let Some(t3) = &header {
            f(t3, words);
        }
    }
    Ok(heading)
}
