//! The importer on damaged decks: random bytes, every truncation of the fixture decks, bytes
//! flipped at random and numbers replaced by extremes give a model or an error, never a panic.

use crate::common;

use isoverify::import::{Options, import};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{Rng, SeedableRng};

/// A number below `n`.
fn below(rng: &mut ChaCha8Rng, n: usize) -> usize {
    (rng.next_u64() % n as u64) as usize
}

fn options() -> Options {
    Options {
        units: ["mm".into(), "Mg".into(), "s".into()],
        subcase: None,
    }
}

fn survives(bytes: &[u8], dir: &std::path::Path) {
    let deck = dir.join("deck.bdf");
    std::fs::write(&deck, bytes).unwrap();
    let _ = import(&deck, &dir.join("model.toml"), &options());
}

fn decks() -> Vec<Vec<u8>> {
    ["box_four_mounts.bdf", "conm2_offsets.bdf", "random_box.bdf"]
        .iter()
        .map(|d| std::fs::read(common::fixture(&format!("import/{d}"))).unwrap())
        .collect()
}

#[test]
fn random_bytes_and_truncations() {
    let dir = common::temp_dir("import-robust-truncated");
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for _ in 0..200 {
        let n = below(&mut rng, 2000);
        let bytes: Vec<u8> = (0..n).map(|_| rng.next_u64() as u8).collect();
        survives(&bytes, &dir);
    }
    for deck in decks() {
        for cut in (0..deck.len()).step_by(7) {
            survives(&deck[..cut], &dir);
        }
    }
}

#[test]
fn flipped_bytes_and_extreme_numbers() {
    let dir = common::temp_dir("import-robust-flipped");
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let alphabet = b" ,*+$-.0123456789EDTHRU\t\n";
    for deck in decks() {
        for _ in 0..300 {
            let mut bytes = deck.clone();
            for _ in 0..1 + below(&mut rng, 5) {
                let at = below(&mut rng, bytes.len());
                bytes[at] = alphabet[below(&mut rng, alphabet.len())];
            }
            survives(&bytes, &dir);
        }
        let text = String::from_utf8(deck.clone()).unwrap();
        for extreme in [
            "1.+308",
            "-1.+308",
            "1.-320",
            "0.",
            "-0.",
            "99999999",
            "-99999999",
        ] {
            for target in ["0.004", "450.", "300.", "152.", "1.", "123456"] {
                survives(text.replace(target, extreme).as_bytes(), &dir);
            }
        }
    }
}
