//! Which solver wrote an f06, its version and the run date, from the banner and page headers.
//!
//! - MSC: banner box `M S C . N a s t r a n` (2005) or `M S C   N a s t r a n` (2018 on) /
//!   `Version 2005.1.0`; page header `MSC.NASTRAN`, `MSC Nastran  7/23/18`.
//! - NX: `Welcome to NX Nastran`, box `VERSION -  8.5 MP1`; page header `NX NASTRAN`.
//! - Simcenter: box `Simcenter Nastran 2019.2`; page header `SIMCENTER NASTRAN`.
//! - MYSTRAN: `MYSTRAN Version 18.0.0 …` and `>> MYSTRAN BEGIN  : 12/13/2026 at 18:17:34.821`.
//! - NASTRAN-95: `SYSTEM RELEASE -  1995 ED.`; page header `/ 95 SUN SOLARIS NASTRAN / MAY 17, 95 / PAGE`.
//!
//! A page header starts with the user's TITLE, which may name any program (Femap's default
//! title for an MSC run says "Simcenter Nastran"): only the program field is read — after the
//! date for MSC, NX and Simcenter, between the last two `/` before the date for NASTRAN-95.

use super::Solver;

/// Lines at the head of the file that may hold the banner.
const BANNER_LINES: u64 = 2000;

#[derive(Debug, Default)]
pub struct Banner {
    pub solver: Option<Solver>,
    pub version: Option<String>,
    pub run_date: Option<String>,
}

impl Banner {
    /// Looks at one line (`cc` is its carriage-control column, `body` the rest).
    pub fn observe(&mut self, line_no: u64, cc: u8, body: &str) {
        if cc == b'1' && body.contains("PAGE") {
            if self.solver.is_none() || self.run_date.is_none() {
                self.page_header(body);
            }
            return;
        }
        if line_no > BANNER_LINES
            || (self.solver.is_some() && self.version.is_some() && self.run_date.is_some())
        {
            return;
        }
        let text = body.trim();
        if let Some(rest) = text.strip_prefix("MYSTRAN Version") {
            self.solver = Some(Solver::Mystran);
            self.version = rest.split_whitespace().next().map(str::to_string);
        } else if let Some(rest) = text.strip_prefix(">> MYSTRAN BEGIN") {
            // `: 12/13/2026 at 18:17:34.821 The input file is …`: date and time only.
            let mut words = rest
                .trim_start_matches([' ', ':'])
                .split_whitespace()
                .filter(|w| *w != "at");
            if let (Some(date), Some(time)) = (words.next(), words.next()) {
                self.run_date = Some(format!("{date} {time}"));
            }
        } else if text.starts_with("* *") {
            self.banner_box(text.trim_matches(|c| c == '*' || c == ' '));
        } else if text.contains("Welcome to NX Nastran") {
            self.solver.get_or_insert(Solver::Nx);
        } else if let Some(rest) = text.strip_prefix("SYSTEM RELEASE -") {
            self.solver = Some(Solver::Nastran95);
            self.version = Some(rest.trim().to_string());
        }
    }

    /// One line inside the `* * … * *` box of an MSC, NX or Simcenter banner.
    fn banner_box(&mut self, inner: &str) {
        if let Some(rest) = inner.strip_prefix("Simcenter Nastran") {
            self.solver = Some(Solver::Simcenter);
            self.version = Some(rest.trim().to_string());
        } else if matches!(
            inner.replace(' ', "").as_str(),
            "MSC.Nastran" | "MSCNastran"
        ) {
            self.solver = Some(Solver::Msc);
        } else if let Some(rest) = inner
            .strip_prefix("Version ")
            .or_else(|| inner.strip_prefix("VERSION -"))
        {
            self.version.get_or_insert_with(|| rest.trim().to_string());
        }
    }

    fn page_header(&mut self, body: &str) {
        let Some((program, slashed)) = program_field(body) else {
            return;
        };
        let upper = program.to_ascii_uppercase();
        let solver = if upper.contains("SIMCENTER NASTRAN") {
            Solver::Simcenter
        } else if upper.contains("NX NASTRAN") {
            Solver::Nx
        } else if upper.contains("MSC.NASTRAN") || upper.contains("MSC NASTRAN") {
            Solver::Msc
        } else if slashed && upper.contains("NASTRAN") {
            Solver::Nastran95
        } else {
            return;
        };
        self.solver.get_or_insert(solver);
        if solver == Solver::Nastran95 && self.version.is_none() {
            // `/    95 SUN SOLARIS NASTRAN    /`: the release and platform.
            self.version = Some(program.trim().to_string()).filter(|s| !s.is_empty());
        }
        if self.run_date.is_none() {
            self.run_date = date_in(body).map(|(date, _)| date);
        }
    }
}

/// The program field of a page header, and whether it is NASTRAN-95's `/ … /` form: the text
/// after the date up to `PAGE` (MSC, NX, Simcenter), else the text between the last two `/`
/// before the date. Never the title at the left of the line.
fn program_field(body: &str) -> Option<(&str, bool)> {
    let (_, (date_start, date_end)) = date_in(body)?;
    let after = body[date_end..].split("PAGE").next().unwrap_or("");
    if after.to_ascii_uppercase().contains("NASTRAN") {
        return Some((after, false));
    }
    let before = body[..date_start].trim_end().strip_suffix('/')?;
    let (_, program) = before.rsplit_once('/')?;
    Some((program, true))
}

pub(super) const MONTHS: [&str; 12] = [
    "JANUARY",
    "FEBRUARY",
    "MARCH",
    "APRIL",
    "MAY",
    "JUNE",
    "JULY",
    "AUGUST",
    "SEPTEMBER",
    "OCTOBER",
    "NOVEMBER",
    "DECEMBER",
];

fn is_month(word: &str) -> bool {
    MONTHS
        .iter()
        .any(|m| *m == word || (word.len() == 3 && m.starts_with(word)))
}

/// The last `MONTH day, year` in a page header (the title may come first), with the byte range
/// it spans.
fn date_in(body: &str) -> Option<(String, (usize, usize))> {
    let words: Vec<(usize, &str)> = body
        .split(|c: char| c.is_ascii_whitespace() || c == '/')
        .scan(0, |at, w| {
            let start = *at;
            *at += w.len() + 1;
            Some((start, w))
        })
        .filter(|(_, w)| !w.is_empty())
        .collect();
    let at = (0..words.len().saturating_sub(2))
        .rev()
        .find(|&i| is_month(words[i].1) && words[i + 1].1.ends_with(','))?;
    let (start, month) = words[at];
    let (end, year) = words[at + 2];
    Some((
        format!("{month} {} {year}", words[at + 1].1),
        (start, end + year.len()),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_program_field_not_the_title() {
        let msc = "    SIMCENTER NASTRAN STATIC ANALYSIS SET                                JUNE   7, 2021  MSC Nastran 12/18/18   PAGE     1";
        let mut banner = Banner::default();
        banner.page_header(msc);
        assert_eq!(banner.solver, Some(Solver::Msc));
        let n95 =
            "     NX NASTRAN CHECK   /    95 SUN SOLARIS NASTRAN    / MAY 17, 95 / PAGE    23";
        let mut banner = Banner::default();
        banner.page_header(n95);
        assert_eq!(
            (banner.solver, banner.version.as_deref()),
            (Some(Solver::Nastran95), Some("95 SUN SOLARIS NASTRAN"))
        );
        let mut banner = Banner::default();
        banner
            .page_header("    MSC NASTRAN DECK        JUNE   7, 2021  SOMETHING ELSE   PAGE     1");
        assert_eq!(banner.solver, None);
    }

    #[test]
    fn page_header_dates() {
        assert_eq!(
            date_in(
                "    SIMPLE BEAM EXAMPLE          SEPTEMBER   3, 2021  SIMCENTER NASTRAN  5/ 9/19   PAGE     3"
            )
            .map(|(date, _)| date),
            Some("SEPTEMBER 3, 2021".into())
        );
        assert_eq!(
            date_in(
                "     VIBRATIONS OF A 10 BY 20 PLATE   /    95 SUN SOLARIS NASTRAN    / MAY 17, 95 / PAGE    23"
            )
            .map(|(date, _)| date),
            Some("MAY 17, 95".into())
        );
    }
}
