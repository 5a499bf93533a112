//! JUnit XML of the checks, as GitLab and Jenkins read it (SPEC §17): one `<testsuite>` per FE
//! file or measured channel, one `<testcase>` per check, a `<failure>` with value, limit and unit
//! for each failed one. No wall-clock time is written (`time="0"`), so the same inputs give the
//! same bytes.

use crate::compare::{Check, Comparison};
use crate::error::Result;
use crate::files::write_atomic;
use crate::model::Model;
use std::fmt::Write;
use std::path::Path;

/// The suite of checks that no single FE file owns (a response no file prints).
const ALL_FILES: &str = "all FE files";

/// The checks of one FE file or channel, and the cases that could not run (name, why).
pub struct Suite<'a> {
    pub name: String,
    pub checks: Vec<&'a Check>,
    pub not_run: Vec<(String, String)>,
}

impl<'a> Suite<'a> {
    pub fn new(name: String, checks: Vec<&'a Check>) -> Self {
        Suite {
            name,
            checks,
            not_run: Vec::new(),
        }
    }
}

/// A JUnit document: the run's provenance as properties, then its suites.
pub struct JUnit<'a> {
    /// The command, as `<testsuites name>`.
    pub name: String,
    pub properties: Vec<(&'static str, String)>,
    pub suites: Vec<Suite<'a>>,
}

impl<'a> JUnit<'a> {
    /// A document with no suites yet, its properties the tool's version and commit, then
    /// `more`.
    pub fn new(name: &str, more: Vec<(&'static str, String)>) -> Self {
        let mut properties = vec![
            ("isoverify.version", env!("CARGO_PKG_VERSION").to_string()),
            ("isoverify.commit", env!("ISOVERIFY_GIT_COMMIT").to_string()),
        ];
        properties.extend(more);
        JUnit {
            name: name.to_string(),
            properties,
            suites: Vec::new(),
        }
    }

    /// A document for checks of `model`: its path and sha256 among the properties.
    pub fn of_model(name: &str, model: &Model) -> Self {
        JUnit::new(
            name,
            vec![
                ("model.path", model.source.path.display().to_string()),
                ("model.sha256", model.source.sha256.clone()),
            ],
        )
    }

    /// A comparison's checks, one suite per FE file in the order given, then the checks over
    /// all of them.
    pub fn of_comparison(name: &str, model: &Model, comparison: &'a Comparison) -> Self {
        let mut junit = JUnit::of_model(name, model);
        for file in &comparison.fe_files {
            let path = file.path.display().to_string();
            let checks = comparison
                .checks
                .iter()
                .filter(|c| c.fe_file.as_deref() == Some(path.as_str()))
                .collect();
            junit.suites.push(Suite::new(path, checks));
        }
        let unowned: Vec<&Check> = comparison
            .checks
            .iter()
            .filter(|c| c.fe_file.is_none())
            .collect();
        if !unowned.is_empty() {
            junit
                .suites
                .push(Suite::new(ALL_FILES.to_string(), unowned));
        }
        junit
    }

    pub fn xml(&self) -> String {
        let count = |f: &dyn Fn(&Check) -> bool| -> usize {
            self.suites
                .iter()
                .map(|s| s.checks.iter().filter(|c| f(c)).count())
                .sum()
        };
        let not_run: usize = self.suites.iter().map(|s| s.not_run.len()).sum();
        let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        let _ = writeln!(
            x,
            "<testsuites name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"{not_run}\" time=\"0\">",
            escape(&self.name),
            count(&|_| true) + not_run,
            count(&|c| !c.pass)
        );
        for suite in &self.suites {
            let failures = suite.checks.iter().filter(|c| !c.pass).count();
            let _ = writeln!(
                x,
                "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{failures}\" errors=\"0\" skipped=\"{}\" time=\"0\">",
                escape(&suite.name),
                suite.checks.len() + suite.not_run.len(),
                suite.not_run.len()
            );
            x.push_str("    <properties>\n");
            for (name, value) in &self.properties {
                let _ = writeln!(
                    x,
                    "      <property name=\"{name}\" value=\"{}\"/>",
                    escape(value)
                );
            }
            x.push_str("    </properties>\n");
            for check in &suite.checks {
                let name = escape(&format!("{}: {}", check.kind, check.subject));
                let classname = escape(&suite.name);
                if check.pass {
                    let _ = writeln!(
                        x,
                        "    <testcase classname=\"{classname}\" name=\"{name}\" time=\"0\"/>"
                    );
                } else {
                    let _ = writeln!(
                        x,
                        "    <testcase classname=\"{classname}\" name=\"{name}\" time=\"0\">\n      <failure message=\"{}\" type=\"{}\">{}</failure>\n    </testcase>",
                        escape(&failure_message(check)),
                        escape(check.kind),
                        escape(&failure_text(check))
                    );
                }
            }
            for (name, why) in &suite.not_run {
                let _ = writeln!(
                    x,
                    "    <testcase classname=\"{}\" name=\"{}\" time=\"0\">\n      <skipped message=\"{}\"/>\n    </testcase>",
                    escape(&suite.name),
                    escape(name),
                    escape(why)
                );
            }
            x.push_str("  </testsuite>\n");
        }
        x.push_str("</testsuites>\n");
        x
    }

    /// Writes the document to `path` whole or not at all.
    pub fn write(&self, path: &Path) -> Result<()> {
        write_atomic(path, self.xml().as_bytes())
    }
}

/// "value 2.5 % exceeds the limit 1 %", "value 0.85 is below the minimum 0.9".
fn failure_message(c: &Check) -> String {
    let unit = |v: f64| {
        if c.unit.is_empty() {
            format!("{v}")
        } else {
            format!("{v} {}", c.unit)
        }
    };
    if c.at_least {
        format!(
            "value {} is below the minimum {}",
            unit(c.value),
            unit(c.limit)
        )
    } else {
        format!(
            "value {} exceeds the limit {} (in magnitude)",
            unit(c.value),
            unit(c.limit)
        )
    }
}

/// The message, the floor the data can resolve and the deviations the check allows for.
fn failure_text(c: &Check) -> String {
    let mut text = format!("{}: {}", c.subject, failure_message(c));
    if let Some(floor) = c.floor {
        let _ = write!(text, "; the data resolve {floor} {}", c.unit);
    }
    if let Some(deviation) = &c.deviation {
        let _ = write!(text, "; allows for the known solver deviations {deviation}");
    }
    text
}

/// XML text or attribute value: the five reserved characters as entities, and the control
/// characters XML 1.0 cannot carry (all below U+0020 but tab, newline and carriage return) as
/// U+FFFD, so a subject quoting a damaged FE file still gives a well-formed document.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' | '\n' | '\r' => out.push(ch),
            c if (c as u32) < 0x20 || c == '\u{FFFE}' || c == '\u{FFFF}' => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reserved_and_control_characters_are_escaped() {
        assert_eq!(
            escape("a<b & \"c\" 'd'>\u{1}\te"),
            "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;\u{FFFD}\te"
        );
    }

    #[test]
    fn a_failure_names_value_limit_and_unit() {
        let c = Check::at_most("frequency", "mode 1".into(), 2.5, 1.0, "%", Some(0.01));
        assert_eq!(
            failure_message(&c),
            "value 2.5 % exceeds the limit 1 % (in magnitude)"
        );
        assert_eq!(
            failure_text(&c),
            "mode 1: value 2.5 % exceeds the limit 1 % (in magnitude); the data resolve 0.01 %"
        );
        let m = Check::at_least("mac", "mode 2".into(), 0.85, 0.9, "");
        assert_eq!(failure_message(&m), "value 0.85 is below the minimum 0.9");
    }
}
