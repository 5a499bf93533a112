//! Writing model files — an imported deck's, an optimised design's — as TOML whose numbers read
//! back to the very doubles written. Sections are written as text here; a file the user wrote
//! is edited with `toml_edit` by whoever splices these sections into it, so its comments, order
//! and layout survive.

use super::Isolator;
use nalgebra::Vector3;

/// A finite f64 as a TOML float that reads back to the same double (Rust's shortest round-trip
/// digits, with an exponent where that is shorter).
pub fn number(v: f64) -> String {
    format!("{v:?}")
}

/// A TOML string of `s`, escaped as TOML requires.
pub fn string(s: &str) -> String {
    toml_edit::Value::from(s).to_string()
}

pub fn vector(v: &Vector3<f64>) -> String {
    format!("[{}, {}, {}]", number(v.x), number(v.y), number(v.z))
}

/// `{ p = …, q = …, r = … }`, and `rp`, `rq`, `rr` after them when `rotational` is given.
fn pqr(v: [f64; 3], rotational: Option<[f64; 3]>) -> String {
    let mut s = format!(
        "{{ p = {}, q = {}, r = {}",
        number(v[0]),
        number(v[1]),
        number(v[2])
    );
    if let Some([rp, rq, rr]) = rotational {
        s += &format!(
            ", rp = {}, rq = {}, rr = {}",
            number(rp),
            number(rq),
            number(rr)
        );
    }
    s + " }"
}

/// One `[[isolator]]` table, its rates along p, q, r (and the rotational rates when it has any),
/// its dampers, rated load and allowed deflection where given; ends with a blank line.
pub fn isolator(iso: &Isolator) -> String {
    let axis = |k: usize| vector(&iso.axes.column(k).into_owned());
    let rotational = (iso.rotational != [0.0; 3]).then_some(iso.rotational);
    let mut s = format!(
        "[[isolator]]\nname = {}\nposition = {}\naxial = {}\nradial = {}\nstiffness = {}\n",
        string(&iso.name),
        vector(&iso.position),
        axis(0),
        axis(1),
        pqr(iso.stiffness, rotational)
    );
    let optional = [
        ("damping", iso.damping),
        ("rated_load", iso.rated_load),
        ("allowed_deflection", iso.allowed_deflection),
    ];
    for (key, value) in optional {
        if let Some(v) = value {
            s += &format!("{key} = {}\n", pqr(v, None));
        }
    }
    s + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_and_strings_read_back_as_written() {
        let values = [0.1, 1e-20, 4027.92, 0.05000000000000001, -2.5, 1.5e300];
        for v in values {
            let text = format!("x = {}", number(v));
            let back: toml::Table = toml::from_str(&text).unwrap();
            assert_eq!(back["x"].as_float(), Some(v), "{text}");
        }
        let awkward = "a \"quoted\" \\ name\twith\u{1} control";
        let back: toml::Table = toml::from_str(&format!("s = {}", string(awkward))).unwrap();
        assert_eq!(back["s"].as_str(), Some(awkward));
    }
}
