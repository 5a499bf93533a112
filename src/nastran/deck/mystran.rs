//! MYSTRAN 18: normal modes and statics (SOL 101, a GRAV subcase per sustained load); no frequency
//! response and no transient, EIGR with Givens (its EIGRL refuses a
//! 6-DOF problem), CBUSH/PBUSH K (it does not read PBUSH B), RBE2, CONM2.

use super::field::CardWriter;
use super::{
    Analysis, Deck, DeckFile, DeckWriter, body_and_isolators, bushes, eigr_givens,
    grid_point_weight, modes_deck, static_deck,
};
use crate::error::{Error, Result};

pub const MODES_TEMPLATE: &str = include_str!("../../../bdf_templates/mystran_modes.bdf");
pub const STATIC_TEMPLATE: &str = include_str!("../../../bdf_templates/mystran_static.bdf");

pub struct Mystran;

impl DeckWriter for Mystran {
    fn write(&self, deck: &Deck) -> Result<Vec<DeckFile>> {
        let m = deck.model;
        if deck.options.analysis == Analysis::Shock {
            return Err(Error::Unsupported(
                "MYSTRAN has no transient solution, so no shock analysis; use --dialect msc or nastran95".into(),
            ));
        }
        if deck.options.analysis == Analysis::Random {
            return Err(Error::Unsupported(
                "MYSTRAN has no frequency response, so no random analysis; use --dialect msc or nastran95".into(),
            ));
        }
        if deck.options.analysis == Analysis::Static {
            // Dampers carry no static load, so a deck without PBUSH B is the same model here.
            let mut w = CardWriter::new(deck.options.width);
            body_and_isolators(&mut w, m, false, "RBE2")?;
            bushes(&mut w, m, false, None)?;
            return static_deck(deck, w, STATIC_TEMPLATE, "bdf");
        }
        if deck.options.base_drive.is_some() {
            return Err(Error::Unsupported(
                "--base-drive applies to random decks only".into(),
            ));
        }
        if let Some(iso) = m.isolators.iter().find(|i| i.damping.is_some()) {
            return Err(Error::Unsupported(format!(
                "isolator \"{}\" has viscous dampers, and MYSTRAN does not read PBUSH B; \
                 a MYSTRAN deck without them would be a different model (use --dialect msc or nastran95)",
                iso.name
            )));
        }
        let mut w = CardWriter::new(deck.options.width);
        grid_point_weight(&mut w)?;
        body_and_isolators(&mut w, m, false, "RBE2")?;
        bushes(&mut w, m, false, None)?;
        modes_deck(deck, w, |w| eigr_givens(w, deck, 6), MODES_TEMPLATE, "bdf")
    }
}
