//! Writing model files — an imported deck's, an optimised design's, the GUI's edited one — as
//! TOML whose numbers read back to the very doubles written. Sections are written as text here;
//! a file the user wrote is edited with `toml_edit` (by [`edit`], or by whoever splices these
//! sections into it), so its comments, order and layout survive.

use super::Isolator;
use crate::error::{Error, Result};
use nalgebra::Vector3;
use std::path::Path;
use toml_edit::{DocumentMut, Item, Table, Value};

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

/// The user's model file `original` edited to hold `values`: a key whose value is unchanged keeps
/// its text, comments and place; a changed value is rewritten where it stood, under the key's
/// comments; keys `values` lacks are removed and keys it adds are appended to their table.
pub fn edit(original: &str, values: &toml::Table, path: &Path) -> Result<String> {
    let mut doc: DocumentMut = original
        .parse()
        .map_err(|e: toml_edit::TomlError| Error::model(path, "(file)", e.message()))?;
    let written =
        toml::to_string(values).map_err(|e| Error::model(path, "(document)", e.to_string()))?;
    let new: DocumentMut = written
        .parse()
        .map_err(|e: toml_edit::TomlError| Error::model(path, "(document)", e.message()))?;
    merge_table(doc.as_table_mut(), new.as_table());
    Ok(doc.to_string())
}

fn merge_table(old: &mut Table, new: &Table) {
    let gone: Vec<String> = old
        .iter()
        .map(|(k, _)| k.to_string())
        .filter(|k| !new.contains_key(k))
        .collect();
    for key in gone {
        old.remove(&key);
    }
    for (key, item) in new.iter() {
        match old.get_mut(key) {
            Some(existing) => merge_item(existing, item),
            None => {
                old.insert(key, item.clone());
            }
        }
    }
}

fn merge_item(old: &mut Item, new: &Item) {
    match (old, new) {
        (Item::Table(o), Item::Table(n)) => merge_table(o, n),
        (Item::ArrayOfTables(o), Item::ArrayOfTables(n)) => {
            while o.len() > n.len() {
                o.remove(o.len() - 1);
            }
            for (i, table) in n.iter().enumerate() {
                match o.get_mut(i) {
                    Some(existing) => merge_table(existing, table),
                    None => o.push(table.clone()),
                }
            }
        }
        (Item::Value(o), Item::Value(n)) => merge_value(o, n),
        // A table written as an inline table (or the other way round) keeps the user's form.
        (Item::Value(o @ Value::InlineTable(_)), Item::Table(n)) => {
            merge_value(o, &Value::InlineTable(n.clone().into_inline_table()));
        }
        (o, n) => *o = n.clone(),
    }
}

fn merge_value(old: &mut Value, new: &Value) {
    if same_value(old, new) {
        return;
    }
    match (&mut *old, new) {
        (Value::InlineTable(o), Value::InlineTable(n)) => {
            let mut table = o.clone().into_table();
            merge_table(&mut table, &n.clone().into_table());
            let decor = o.decor().clone();
            *o = table.into_inline_table();
            *o.decor_mut() = decor;
        }
        _ => {
            let decor = old.decor().clone();
            *old = new.clone();
            *old.decor_mut() = decor;
        }
    }
}

/// Equal as TOML values (1.0 and 1.00 alike), whatever their text.
fn same_value(a: &Value, b: &Value) -> bool {
    let parse = |v: &Value| toml::from_str::<toml::Table>(&format!("v = {}", v.to_string().trim()));
    matches!((parse(a), parse(b)), (Ok(x), Ok(y)) if x == y)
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

    #[test]
    fn an_edit_keeps_the_users_comments_and_layout() {
        let original = "# the job\ntitle = \"box\" # its name\n\n[body]\nmass = 1.0\ncg = [0.0, 0.0, 0.0]\n\n# mounts\n[[isolator]]\nname = \"a\"\nstiffness = { p = 1.0, q = 2.0, r = 3.0 } # N/mm\n\n[[isolator]]\nname = \"b\"\n";
        let path = Path::new("m.toml");
        let mut values: toml::Table = toml::from_str(original).unwrap();
        // Unchanged values give the file back as it was, to the byte.
        assert_eq!(edit(original, &values, path).unwrap(), original);
        values["body"]["mass"] = toml::Value::Float(2.5);
        values["isolator"].as_array_mut().unwrap()[0]["stiffness"]["q"] = toml::Value::Float(4.0);
        values["isolator"].as_array_mut().unwrap().pop();
        values.insert(
            "damping".into(),
            toml::from_str("modal_ratio = 0.05").unwrap(),
        );
        let edited = edit(original, &values, path).unwrap();
        assert_eq!(
            toml::from_str::<toml::Table>(&edited).unwrap(),
            values,
            "{edited}"
        );
        for kept in [
            "# the job\n",
            "# its name\n",
            "# mounts\n",
            "r = 3.0 } # N/mm\n",
        ] {
            assert!(edited.contains(kept), "{kept:?} lost:\n{edited}");
        }
        assert!(
            edited.contains("mass = 2.5\n") && !edited.contains("\"b\""),
            "{edited}"
        );
    }
}
