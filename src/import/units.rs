//! `--units`: the model's unit names from the user's, with aliases (t and tonne for Mg, slinch
//! for lbf-s2/in, lbm for a deck whose PARAM,WTMASS makes it lbf-s2/in).

use super::Options;
use crate::error::{Error, Result};
use crate::model::Length;
use std::path::Path;

/// `--units` mass names and the model unit each stands for ("lbm" only with PARAM,WTMASS).
const MASS_ALIASES: [(&str, &str); 8] = [
    ("Mg", "Mg"),
    ("t", "Mg"),
    ("tonne", "Mg"),
    ("kg", "kg"),
    ("g", "g"),
    ("lbf-s2/in", "lbf-s2/in"),
    ("slinch", "lbf-s2/in"),
    ("lbm", "lbm"),
];

/// 1 lbm in lbf·s²/in: 1/386.0886 (standard gravity in in/s²), the usual WTMASS 0.00259.
const LBM_IN_SLINCH: f64 = 0.0254 / 9.80665;

impl Options {
    /// `LENGTH,MASS,TIME`, e.g. `in,lbf-s2/in,s`; the mass aliases become the model's names.
    pub fn parse_units(text: &str) -> Result<[String; 3]> {
        let parts: Vec<&str> = text.split(',').map(str::trim).collect();
        let bad = |m: String| Error::argument(format!("--units {text}"), m);
        let [length, mass, time] = parts[..] else {
            return Err(bad("expected LENGTH,MASS,TIME, e.g. mm,Mg,s".into()));
        };
        if Length::parse(length).is_none() {
            return Err(bad(format!("length \"{length}\": expected mm, m or in")));
        }
        let Some((_, model)) = MASS_ALIASES.iter().find(|(name, _)| *name == mass) else {
            let names: Vec<&str> = MASS_ALIASES.iter().map(|(n, _)| *n).collect();
            return Err(bad(format!(
                "mass \"{mass}\": expected one of {} (t and tonne are Mg, slinch is lbf-s2/in, lbm needs PARAM,WTMASS)",
                names.join(", ")
            )));
        };
        if time != "s" {
            return Err(bad(format!("time \"{time}\": expected s")));
        }
        Ok([length.into(), (*model).into(), time.into()])
    }
}

/// The model's units: a deck whose mass cards are in lbm is in lbf·s²/in once WTMASS ≈ 1/386.09
/// has scaled them.
pub fn model_units(deck: &Path, units: &[String; 3], wtmass: f64) -> Result<[String; 3]> {
    if units[1] != "lbm" {
        return Ok(units.clone());
    }
    if units[0] != "in" || (wtmass / LBM_IN_SLINCH - 1.0).abs() > 1e-2 {
        return Err(Error::import(
            deck,
            format!(
                "--units {},lbm,{}: a deck in lbm is consistent only in inches with PARAM,WTMASS ≈ {:.6} (1/386.09, lbm to lbf-s2/in); the deck's WTMASS is {}",
                units[0],
                units[2],
                LBM_IN_SLINCH,
                crate::model::file::number(wtmass)
            ),
        ));
    }
    Ok([units[0].clone(), "lbf-s2/in".into(), units[2].clone()])
}
