//! Shock and crash loads on the model (`isoverify shock`): every `[[shock]]` pulse's transient
//! response and SRS, every `[[sustained]]` load factor's static deflections and forces, and the
//! isolators' margins against `rated_load` and `allowed_deflection`. Exit code 1 when a margin
//! is negative. `report` writes report.md, report.html and the PNGs into a directory.

use crate::error::{Error, Result};
use crate::model::Model;
use crate::report::optimise::write_optimise_report;
use crate::report::shock::{ShockReportInput, shock_report};
use crate::shock::{Margin, ShockSolution, SustainedSolution, solve_shock, solve_sustained};
use crate::solve::random::transfer::modal_damping;
use crate::solve::{Modes, solve_modes};
use serde::{Serialize, Serializer};
use std::path::PathBuf;

#[derive(Debug, Default, Clone)]
pub struct ShockOptions {
    /// Write the report (Markdown, HTML, PNG) into this directory.
    pub report: Option<PathBuf>,
    /// The command line, for the report's provenance.
    pub command: String,
}

#[derive(Debug)]
pub struct ShockResult {
    pub model: Model,
    pub modes: Modes,
    pub modal_damping_ratio: [f64; 6],
    pub notes: Vec<String>,
    pub shocks: Vec<ShockSolution>,
    pub sustained: Vec<SustainedSolution>,
    pub written: Vec<PathBuf>,
}

pub fn shock(model: Model, options: &ShockOptions) -> Result<ShockResult> {
    if model.shocks.is_empty() && model.sustained.is_empty() {
        return Err(Error::model(
            &model.source.path,
            "shock",
            "missing: the shock command needs at least one [[shock]] or [[sustained]]",
        ));
    }
    let modes = solve_modes(&model)?;
    let mut notes = Vec::new();
    if let Some(g) = model.damping.structural {
        notes.push(format!(
            "structural damping G = {g} is taken as viscous ζ = G/2 = {} at each mode in the transient; forces are k·δ (+ c·δ̇ of the dampers)",
            g / 2.0
        ));
    }
    if model.isolators.iter().any(|i| i.damping.is_some()) {
        notes.push(
            "the isolators' viscous dampers make the damping non-proportional: the 6×6 system is integrated directly".into(),
        );
    }
    let shocks = model
        .shocks
        .iter()
        .map(|s| solve_shock(&model, &modes, s))
        .collect::<Result<Vec<_>>>()?;
    let sustained = model
        .sustained
        .iter()
        .map(|s| solve_sustained(&model, s))
        .collect::<Result<Vec<_>>>()?;
    let mut result = ShockResult {
        modal_damping_ratio: modal_damping(&model, &modes),
        model,
        modes,
        notes,
        shocks,
        sustained,
        written: Vec::new(),
    };
    if let Some(dir) = &options.report {
        let report = shock_report(&result.report_input(), &options.command)?;
        result.written = write_optimise_report(dir, &report)?;
    }
    Ok(result)
}

impl ShockResult {
    /// Every margin, the shocks' then the sustained loads'.
    pub fn margins(&self) -> impl Iterator<Item = &Margin> {
        self.shocks
            .iter()
            .flat_map(|s| &s.margins)
            .chain(self.sustained.iter().flat_map(|s| &s.margins))
    }

    /// 1 when a margin is negative, else 0.
    pub fn exit_code(&self) -> u8 {
        if self.margins().any(Margin::is_negative) {
            super::EXIT_OUT_OF_TOLERANCE
        } else {
            super::EXIT_OK
        }
    }

    /// What the console text and the report lay out.
    pub fn report_input(&self) -> ShockReportInput<'_> {
        ShockReportInput {
            model: &self.model,
            notes: &self.notes,
            shocks: &self.shocks,
            sustained: &self.sustained,
        }
    }

    pub fn warnings(&self) -> Vec<String> {
        self.modes.warnings.clone()
    }
}

impl Serialize for ShockResult {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        Out {
            model: crate::report::json::summary(&self.model),
            modal_damping_ratio: &self.modal_damping_ratio,
            notes: &self.notes,
            shocks: &self.shocks,
            sustained: &self.sustained,
            negative_margins: self.margins().filter(|m| m.is_negative()).count(),
            warnings: &self.modes.warnings,
        }
        .serialize(s)
    }
}

#[derive(Serialize)]
struct Out<'a> {
    model: crate::report::json::ModelSummary<'a>,
    modal_damping_ratio: &'a [f64; 6],
    notes: &'a [String],
    shocks: &'a [ShockSolution],
    sustained: &'a [SustainedSolution],
    negative_margins: usize,
    warnings: &'a [String],
}
