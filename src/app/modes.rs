//! Natural frequencies and mode shapes: `isoverify modes`, the GUI's `/api/modes`.

use crate::error::Result;
use crate::model::Model;
use crate::solve::{Modes, solve_modes};
use serde::Serialize;

/// The modal solution of a model; serialises to what `modes --json` prints.
#[derive(Debug, Serialize)]
pub struct ModalSolution {
    #[serde(serialize_with = "super::model_summary")]
    pub model: Model,
    #[serde(flatten)]
    pub modes: Modes,
}

pub fn modes(model: Model) -> Result<ModalSolution> {
    let modes = solve_modes(&model)?;
    Ok(ModalSolution { model, modes })
}
