//! The tool's own qualification kit (`isoverify qualify`, SPEC §17): the tool operational
//! requirements (TOR-n, what isoverify claims), the verification cases that show each, and the
//! tool configuration index, for a DO-330-style tool qualification or a NASA-STD-7009
//! credibility review. The cases run in [`crate::app::qualify`]; this module holds what they
//! are judged against and how the evidence is written.

pub mod closed_form;
pub mod configuration;
pub mod document;

use crate::compare::Check;
use configuration::Configuration;
use serde::Serialize;

/// A case's or a requirement's outcome.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Needs a solver or the FE corpus that this run was not given.
    NotRun,
    Fail,
    Pass,
}

impl Status {
    /// Of several: fail if any failed, else not-run if any did not run, else pass. (A failure
    /// outranks a not-run in the verdict, not in the listing.)
    fn combined(all: impl Iterator<Item = Status> + Clone) -> Status {
        if all.clone().any(|s| s == Status::Fail) {
            Status::Fail
        } else if all.into_iter().any(|s| s == Status::NotRun) {
            Status::NotRun
        } else {
            Status::Pass
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Status::NotRun => "not-run",
            Status::Fail => "fail",
            Status::Pass => "pass",
        }
    }
}

/// One tool operational requirement: what the tool claims.
pub struct Tor {
    pub id: &'static str,
    pub text: &'static str,
}

/// The claims, in the order the traceability matrix lists them.
pub const REQUIREMENTS: [Tor; 8] = [
    Tor {
        id: "TOR-1",
        text: "Native natural frequencies of a decoupled rigid body on isolators equal the closed \
               form sqrt(k/m) of each pure mode to a relative 1e-9.",
    },
    Tor {
        id: "TOR-2",
        text: "On the paper's case (Vane 1958) the native frequencies equal MYSTRAN 18's printed \
               frequencies (SPEC §5) within half a unit of their last printed digit.",
    },
    Tor {
        id: "TOR-3",
        text: "The exact RMS of the absolute response to band-limited white noise equals the \
               closed-form integral of the transmissibility over the band to a relative 1e-9, \
               the exact integral's convergence tolerance (not Miles' estimate, which drops the \
               (1 + 4ζ²) factor and the band edges).",
    },
    Tor {
        id: "TOR-4",
        text: "On the paper's case the grid RMS of the CG response (trapezoid, 10–2000 Hz, 1 Hz) \
               reproduces SPEC §5's figures 1.77427 mm, 159.586 mm/s, 14778.50 mm/s² to their \
               printed digits.",
    },
    Tor {
        id: "TOR-5",
        text: "The paper's case passes `compare` against the stored MYSTRAN and NASTRAN-95 mode \
               results: every check within the identical-model tolerances.",
    },
    Tor {
        id: "TOR-6",
        text: "An analyst's fault fails `compare`: isolators 2 % stiffer than the FE model's fail \
               every frequency check, and an f06 cut short fails fe-file-complete.",
    },
    Tor {
        id: "TOR-7",
        text: "Every f06, punch and OP2 file of the FE corpus is read without a panic, and each \
               one either yields results or an error naming the file.",
    },
    Tor {
        id: "TOR-8",
        text: "A solver round trip passes: `verify` writes the paper's case as a deck, runs the \
               solver given, reads its output and passes every check.",
    },
];

/// One verification case's result: the check it made (value against limit; its kind is the
/// requirement's id), or why it did not run.
#[derive(Debug, Clone, Serialize)]
pub struct CaseResult {
    pub name: String,
    pub status: Status,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub check: Option<Check>,
    /// What the case did, or why it did not run.
    pub detail: String,
}

impl CaseResult {
    /// A case judged by `check`.
    pub fn judged(name: &str, check: Check, detail: String) -> Self {
        CaseResult {
            name: name.to_string(),
            status: if check.pass {
                Status::Pass
            } else {
                Status::Fail
            },
            check: Some(check),
            detail,
        }
    }

    /// A case that could not be made (requirement `id`): an error is a failure, recorded as a
    /// check that found 0 of the 1 result it needed.
    pub fn failed(id: &'static str, name: &str, detail: String) -> Self {
        CaseResult {
            name: name.to_string(),
            status: Status::Fail,
            check: Some(Check::at_least(
                id,
                format!("{name}: {detail}"),
                0.0,
                1.0,
                "",
            )),
            detail,
        }
    }

    pub fn not_run(name: &str, why: String) -> Self {
        CaseResult {
            name: name.to_string(),
            status: Status::NotRun,
            check: None,
            detail: why,
        }
    }
}

/// A requirement with its cases; it passes when every case does, and is not-run when any case
/// is.
#[derive(Debug, Clone, Serialize)]
pub struct Requirement {
    pub id: &'static str,
    pub text: &'static str,
    pub status: Status,
    pub cases: Vec<CaseResult>,
}

impl Requirement {
    pub fn new(tor: &Tor, cases: Vec<CaseResult>) -> Self {
        // A requirement no case shows is not shown: a failure.
        let status = if cases.is_empty() {
            Status::Fail
        } else {
            Status::combined(cases.iter().map(|c| c.status))
        };
        Requirement {
            id: tor.id,
            text: tor.text,
            status,
            cases,
        }
    }
}

/// The kit's result: `qualification.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Qualification {
    /// pass when every requirement passes; not-run when some could not run and none failed.
    pub status: Status,
    /// Not-run first, then failures, then passes (each in TOR order), so what a reviewer must
    /// act on comes first.
    pub requirements: Vec<Requirement>,
    pub configuration: Configuration,
}

impl Qualification {
    pub fn new(mut requirements: Vec<Requirement>, configuration: Configuration) -> Self {
        requirements.sort_by_key(|r| r.status);
        let status = Status::combined(requirements.iter().map(|r| r.status));
        Qualification {
            status,
            requirements,
            configuration,
        }
    }
}
