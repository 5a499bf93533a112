//! Sustained loads (SPEC §16): one static subcase per `[[sustained]]` load, each a GRAV card
//! (every dialect reads GRAV; MYSTRAN and NASTRAN-95 read no ACCEL, and NASTRAN-95 combines
//! loads only through LOAD, so each subcase selects its own GRAV). The base grids are fixed by
//! SPC and there is no large mass: GRAV loads every mass in the deck, and only the body's is
//! wanted. GRAV's A·N is the inertia load per unit mass, which is the model's load factor (its
//! sign convention: 9 g forward pushes the body forward), so N is the load factor itself with
//! A = 1 and nothing is rounded to a unit vector.

use super::*;

/// The static subcase of sustained load `k` (0-based): subcase k + 1 selecting GRAV 101 + k.
pub fn sustained_load_set(k: usize) -> i64 {
    SUSTAINED_LOAD_SET + k as i64
}

/// The sustained loads' GRAV cards, after the structure and the base SPC.
pub(super) fn static_deck(
    deck: &Deck,
    mut w: CardWriter,
    template: &str,
    extension: &str,
) -> Result<Vec<DeckFile>> {
    let m = deck.model;
    if deck.options.base_drive.is_some() {
        return Err(Error::Unsupported(
            "--base-drive applies to random decks only".into(),
        ));
    }
    if m.sustained.is_empty() {
        return Err(Error::Unsupported(
            "a static deck needs at least one [[sustained]] load".into(),
        ));
    }
    if m.sustained.len() > MAX_PER_KIND {
        return Err(Error::Unsupported(format!(
            "the deck numbering holds at most {MAX_PER_KIND} sustained loads; the model has {}",
            m.sustained.len()
        )));
    }
    spc1(&mut w, 123456, &base_grids(m))?;
    w.comment("sustained loads: GRAV 101+k, A = 1, N = the load factor in length/s^2");
    let mut subcases = String::new();
    for (k, load) in m.sustained.iter().enumerate() {
        if load.acceleration.norm() == 0.0 {
            return Err(Error::Unsupported(format!(
                "sustained \"{}\": a zero load factor has no GRAV direction",
                load.name
            )));
        }
        let mut f = vec![
            Field::Int(sustained_load_set(k)),
            Field::Int(0),
            Field::Real(1.0),
        ];
        f.extend(vector_fields(&load.acceleration));
        w.card(&Card::new("GRAV", f))?;
        subcases.push_str(&format!(
            "SUBCASE {}\n  LABEL = {}\n  LOAD = {}\n",
            k + 1,
            title(&load.name),
            sustained_load_set(k)
        ));
    }
    Ok(vec![assemble(
        deck,
        template,
        None,
        &[],
        &subcases,
        w.finish(),
        extension,
    )?])
}
