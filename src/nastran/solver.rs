//! The Nastran solvers isoverify knows: the three it writes decks for and runs (MSC/NX, MYSTRAN,
//! NASTRAN-95), and the programs a results file can name as its writer (NX and Simcenter write
//! MSC-dialect decks' results; `Unknown` when nothing in the file says).

use crate::error::{Error, Result};
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
pub enum Solver {
    #[serde(rename = "MSC")]
    #[value(name = "msc")]
    Msc,
    #[serde(rename = "NX")]
    #[value(skip)]
    Nx,
    #[value(skip)]
    Simcenter,
    #[serde(rename = "MYSTRAN")]
    #[value(name = "mystran")]
    Mystran,
    #[serde(rename = "NASTRAN-95")]
    #[value(name = "nastran95")]
    Nastran95,
    /// Neither a banner, a page header nor an OP2 header names one of the above.
    #[serde(rename = "unknown")]
    #[value(skip)]
    Unknown,
}

impl Solver {
    /// The solver by the name the CLI and the GUI take (`msc`, `mystran`, `nastran95`).
    pub fn parse(name: &str) -> Result<Self> {
        choice("solver", name)
    }

    /// The lower-case name used in file names, case directories and manifests.
    pub fn name(self) -> &'static str {
        match self {
            Solver::Msc => "msc",
            Solver::Nx => "nx",
            Solver::Simcenter => "simcenter",
            Solver::Mystran => "mystran",
            Solver::Nastran95 => "nastran95",
            Solver::Unknown => "unknown",
        }
    }

    /// The deck dialect: NX and Simcenter read MSC's; an unknown writer has none.
    pub fn dialect(self) -> Result<Solver> {
        match self {
            Solver::Msc | Solver::Nx | Solver::Simcenter => Ok(Solver::Msc),
            Solver::Mystran | Solver::Nastran95 => Ok(self),
            Solver::Unknown => Err(Error::Unsupported(
                "no deck dialect for an unknown solver; expected msc, mystran or nastran95".into(),
            )),
        }
    }
}

/// A choice by its CLI name, for callers that take it as text (the GUI's query); an unknown name
/// is an argument error with the names there are:
/// `solver: unknown solver "x"; expected msc, mystran or nastran95`.
pub fn choice<T: clap::ValueEnum>(what: &str, name: &str) -> Result<T> {
    T::from_str(name, false).map_err(|_| {
        let names: Vec<String> = T::value_variants()
            .iter()
            .filter_map(|v| v.to_possible_value())
            .map(|p| p.get_name().to_string())
            .collect();
        let expected = match names.split_last() {
            Some((last, [])) => last.clone(),
            Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
            None => String::new(),
        };
        Error::argument(
            what,
            format!("unknown {what} \"{name}\"; expected {expected}"),
        )
    })
}

impl std::fmt::Display for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Solver::Msc => "MSC",
            Solver::Nx => "NX",
            Solver::Simcenter => "Simcenter",
            Solver::Mystran => "MYSTRAN",
            Solver::Nastran95 => "NASTRAN-95",
            Solver::Unknown => "unknown solver",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_writers_are_not_choices() {
        for s in [Solver::Msc, Solver::Mystran, Solver::Nastran95] {
            assert_eq!(Solver::parse(s.name()).unwrap(), s);
        }
        for name in ["nx", "simcenter", "unknown", "abaqus"] {
            let e = Solver::parse(name).unwrap_err().to_string();
            assert!(
                e.contains(&format!(
                    "unknown solver \"{name}\"; expected msc, mystran or nastran95"
                )),
                "{e}"
            );
        }
        assert_eq!(Solver::Nx.dialect().unwrap(), Solver::Msc);
        assert!(Solver::Unknown.dialect().is_err());
    }
}
