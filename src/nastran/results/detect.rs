//! Which solver wrote an f06, its version and the run date, from the banner and page headers.
//!
//! - MSC: banner box `M S C . N a s t r a n` / `Version 2005.1.0`; page header `MSC.NASTRAN`.
//! - NX: `Welcome to NX Nastran`, box `VERSION -  8.5 MP1`; page header `NX NASTRAN`.
//! - Simcenter: box `Simcenter Nastran 2019.2`; page header `SIMCENTER NASTRAN`.
//! - MYSTRAN: `MYSTRAN Version 18.0.0 …` and `>> MYSTRAN BEGIN  : 12/13/2026 at 18:17:34.821`.
//! - NASTRAN-95: `SYSTEM RELEASE -  1995 ED.`; page header `/ 95 SUN SOLARIS NASTRAN / MAY 17, 95 / PAGE`.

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
        } else if inner == "M S C . N a s t r a n" {
            self.solver = Some(Solver::Msc);
        } else if let Some(rest) = inner
            .strip_prefix("Version ")
            .or_else(|| inner.strip_prefix("VERSION -"))
        {
            self.version.get_or_insert_with(|| rest.trim().to_string());
        }
    }

    fn page_header(&mut self, body: &str) {
        let solver = if body.contains("SIMCENTER NASTRAN") {
            Solver::Simcenter
        } else if body.contains("NX NASTRAN") {
            Solver::Nx
        } else if body.contains("MSC.NASTRAN") || body.contains("MSC NASTRAN") {
            Solver::Msc
        } else if body.contains("NASTRAN") && body.matches('/').count() >= 3 {
            Solver::Nastran95
        } else {
            return;
        };
        self.solver.get_or_insert(solver);
        if solver == Solver::Nastran95 && self.version.is_none() {
            // `/    95 SUN SOLARIS NASTRAN    /`: the release and platform.
            self.version = body
                .split('/')
                .nth(1)
                .map(|s| s.trim().to_string())
                .filter(|s| !s.is_empty());
        }
        if self.run_date.is_none() {
            self.run_date = date_in(body);
        }
    }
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

/// The last `MONTH day, year` in a page header (the title may come first).
fn date_in(body: &str) -> Option<String> {
    let words: Vec<&str> = body
        .split(|c: char| c.is_ascii_whitespace() || c == '/')
        .filter(|w| !w.is_empty())
        .collect();
    let at = (0..words.len().saturating_sub(2))
        .rev()
        .find(|&i| is_month(words[i]) && words[i + 1].ends_with(','))?;
    Some(format!("{} {} {}", words[at], words[at + 1], words[at + 2]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn page_header_dates() {
        assert_eq!(
            date_in(
                "    SIMPLE BEAM EXAMPLE          SEPTEMBER   3, 2021  SIMCENTER NASTRAN  5/ 9/19   PAGE     3"
            ),
            Some("SEPTEMBER 3, 2021".into())
        );
        assert_eq!(
            date_in(
                "     VIBRATIONS OF A 10 BY 20 PLATE   /    95 SUN SOLARIS NASTRAN    / MAY 17, 95 / PAGE    23"
            ),
            Some("MAY 17, 95".into())
        );
    }
}
