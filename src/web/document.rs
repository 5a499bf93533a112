//! The model file as the page holds it: the TOML document as JSON, and back. The page edits the
//! document, never a model of its own; every result comes from the TOML it turns back into.

use crate::error::{Error, Result};
use std::path::{Component, Path, PathBuf};

/// Keys whose values the model reads as integers (counts, seeds, mode numbers; an array of them
/// too); every other number in a document is a float, even when JSON (and so JavaScript) wrote
/// it without a decimal point. A new integer key in the schema belongs here.
const INTEGER_KEYS: [&str; 9] = [
    "points",
    "points_per_mode",
    "samples",
    "seed",
    "max_evaluations",
    "population",
    "pareto_points",
    "mode",
    "modes",
];

/// The TOML text as a JSON object (key order kept).
pub fn to_json(text: &str, name: &Path) -> Result<String> {
    let table: toml::Table =
        toml::from_str(text).map_err(|e| Error::model(name, "(syntax)", e.to_string()))?;
    serde_json::to_string(&table).map_err(|e| Error::model(name, "(document)", e.to_string()))
}

/// A JSON object (as [`to_json`] gives, after the page's edits) as TOML text.
pub fn to_toml(json: &str) -> Result<String> {
    let mut value: toml::Value = serde_json::from_str(json)
        .map_err(|e| Error::model("(page)", "(document)", format!("not a model document: {e}")))?;
    floats_except_counts(&mut value, None);
    let toml::Value::Table(table) = value else {
        return Err(Error::model(
            "(page)",
            "(document)",
            "expected a JSON object",
        ));
    };
    toml::to_string(&table).map_err(|e| Error::model("(page)", "(document)", e.to_string()))
}

fn floats_except_counts(value: &mut toml::Value, key: Option<&str>) {
    match value {
        toml::Value::Integer(i) if !key.is_some_and(|k| INTEGER_KEYS.contains(&k)) => {
            *value = toml::Value::Float(*i as f64);
        }
        toml::Value::Array(items) => {
            // Numbers right inside the array share its key (`modes = [1, 2]`); deeper ones do
            // not (ASD `points = [[f, S], …]` are floats).
            for item in items {
                let inner = if item.is_array() { None } else { key };
                floats_except_counts(item, inner);
            }
        }
        toml::Value::Table(table) => {
            for (k, v) in table.iter_mut() {
                floats_except_counts(v, Some(k));
            }
        }
        _ => {}
    }
}

/// The model's name as the page gives it (the uploaded file's name, or a path relative to the
/// directory the server was started in): relative, without `..`, so that the CSV files it names
/// resolve inside that directory.
pub fn model_name(name: Option<&str>) -> Result<PathBuf> {
    let name = Path::new(name.unwrap_or("model.toml"));
    if name.as_os_str().is_empty() || !name.components().all(|c| matches!(c, Component::Normal(_)))
    {
        return Err(Error::model(
            name,
            "(name)",
            "expected a file name relative to the directory `isoverify serve` was started in",
        ));
    }
    Ok(name.to_path_buf())
}

/// Refuses a model whose CSV files (`isolators`, `excitation.*.asd.csv`,
/// `optimise.variable.*.catalogue`) lie outside `root`, the
/// directory the server was started in (and its working directory).
pub fn check_files(text: &str, name: &Path, root: &Path) -> Result<()> {
    let Ok(table) = toml::from_str::<toml::Table>(text) else {
        return Ok(()); // the model loader reports the syntax error with its line
    };
    let mut named: Vec<(String, &str)> = Vec::new();
    if let Some(csv) = table.get("isolators").and_then(|v| v.as_str()) {
        named.push(("isolators".into(), csv));
    }
    for e in table
        .get("excitation")
        .and_then(|v| v.as_array())
        .into_iter()
        .flatten()
    {
        let label = e.get("name").and_then(|v| v.as_str()).unwrap_or("?");
        if let Some(csv) = e
            .get("asd")
            .and_then(|a| a.get("csv"))
            .and_then(|v| v.as_str())
        {
            named.push((format!("excitation.{label}.asd.csv"), csv));
        }
    }
    let variables = table
        .get("optimise")
        .and_then(|o| o.get("variable"))
        .and_then(|v| v.as_array());
    for v in variables.into_iter().flatten() {
        let label = v.get("name").and_then(|v| v.as_str()).unwrap_or("?");
        if let Some(csv) = v.get("catalogue").and_then(|v| v.as_str()) {
            named.push((format!("optimise.variable.{label}.catalogue"), csv));
        }
    }
    let base = root.join(name.parent().unwrap_or(Path::new("")));
    for (key, file) in named {
        let inside = base
            .join(file)
            .canonicalize()
            .is_ok_and(|p| p.starts_with(root));
        if !inside {
            return Err(Error::model(
                name,
                key,
                format!(
                    "\"{file}\" is not a file inside {}, the directory `isoverify serve` was started in",
                    root.display()
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_their_kind() {
        let text = "title = \"t\"\n[frequencies]\nstart = 10.0\npoints = 50\n\
                    [[excitation]]\nasd = { points = [[1.0, 0.5], [2.0, 0.5]] }\n\
                    [[optimise.constraint]]\nmodes = [1, 2]\nat_least_hz = 15.0\n";
        let json = to_json(text, Path::new("m.toml")).unwrap();
        // What JavaScript's JSON.stringify writes back for 10.0.
        let edited = json
            .replace(".0,", ",")
            .replace(".0]", "]")
            .replace(".0}", "}");
        assert!(edited.contains("[[1,0.5],[2,0.5]]"), "{edited}");
        let back: toml::Table = toml::from_str(&to_toml(&edited).unwrap()).unwrap();
        let original: toml::Table = toml::from_str(text).unwrap();
        assert_eq!(back, original);
    }

    #[test]
    fn names_stay_inside_the_start_directory() {
        assert!(model_name(Some("a/b.toml")).is_ok());
        assert!(model_name(Some("../b.toml")).is_err());
        assert!(model_name(Some("/etc/b.toml")).is_err());
        let root = std::env::temp_dir().canonicalize().unwrap();
        let text = "[[excitation]]\nname = \"z\"\nasd = { csv = \"../../../etc/passwd\" }\n";
        let err = check_files(text, Path::new("m.toml"), &root).unwrap_err();
        assert!(err.to_string().contains("excitation.z.asd.csv"), "{err}");
        let text = "[optimise]\n[[optimise.variable]]\nkind = \"catalogue\"\ncatalogue = \"/etc/passwd\"\n";
        let err = check_files(text, Path::new("m.toml"), &root).unwrap_err();
        assert!(
            err.to_string().contains("optimise.variable.?.catalogue"),
            "{err}"
        );
    }
}
