//! The model file as the page holds it: the TOML document as JSON, and back. The page edits the
//! document, never a model of its own; every result comes from the TOML it turns back into.

use crate::error::{Error, Result};
use std::path::{Component, Path, PathBuf};

/// The TOML text as a JSON object (key order kept).
pub fn to_json(text: &str, name: &Path) -> Result<String> {
    let table: toml::Table =
        toml::from_str(text).map_err(|e| Error::model(name, "(syntax)", e.to_string()))?;
    serde_json::to_string(&table).map_err(|e| Error::model(name, "(document)", e.to_string()))
}

/// A JSON object (as [`to_json`] gives, after the page's edits) as TOML text.
pub fn to_toml(json: &str) -> Result<String> {
    toml::to_string(&document_table(json)?)
        .map_err(|e| Error::model("(page)", "(document)", e.to_string()))
}

/// The page's document saved over the text it was opened from (`original`, empty for a new
/// model): the user's comments, order and layout kept wherever the values did not change.
pub fn to_saved_toml(json: &str, original: &str, name: &Path) -> Result<String> {
    let table = document_table(json)?;
    if original.trim().is_empty() {
        return toml::to_string(&table)
            .map_err(|e| Error::model(name, "(document)", e.to_string()));
    }
    crate::model::file::edit(original, &table, name)
}

/// The page's JSON document as TOML values, each number typed as the model schema has it.
fn document_table(json: &str) -> Result<toml::Table> {
    let mut value: toml::Value = serde_json::from_str(json)
        .map_err(|e| Error::model("(page)", "(document)", format!("not a model document: {e}")))?;
    super::numbers::type_by_schema(&mut value);
    match value {
        toml::Value::Table(table) => Ok(table),
        _ => Err(Error::model(
            "(page)",
            "(document)",
            "expected a JSON object",
        )),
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

/// Refuses a model whose own CSV files (`isolators`, `excitation.*.asd.csv`) lie outside
/// `root`, the directory the server was started in (and its working directory).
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
    all_inside(named, name, root)
}

/// As [`check_files`] for the optimisation's catalogues (`optimise.variable.*.catalogue`): a
/// problem of the `[optimise]` section, not of the model.
pub fn check_catalogues(text: &str, name: &Path, root: &Path) -> Result<()> {
    let Ok(table) = toml::from_str::<toml::Table>(text) else {
        return Ok(());
    };
    let variables = table
        .get("optimise")
        .and_then(|o| o.get("variable"))
        .and_then(|v| v.as_array());
    let mut named: Vec<(String, &str)> = Vec::new();
    for v in variables.into_iter().flatten() {
        let label = v.get("name").and_then(|v| v.as_str()).unwrap_or("?");
        if let Some(csv) = v.get("catalogue").and_then(|v| v.as_str()) {
            named.push((format!("optimise.variable.{label}.catalogue"), csv));
        }
    }
    all_inside(named, name, root)
}

/// Each `(key, file)`, relative to the model's folder, resolves to a file inside `root`.
fn all_inside(named: Vec<(String, &str)>, name: &Path, root: &Path) -> Result<()> {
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

/// The model text without its study sections (`[optimise]`, `[uncertainty]`), if it has any.
pub fn without_studies(text: &str) -> Option<String> {
    let mut table: toml::Table = toml::from_str(text).ok()?;
    let optimise = table.remove("optimise");
    let uncertainty = table.remove("uncertainty");
    if optimise.is_none() && uncertainty.is_none() {
        return None;
    }
    toml::to_string(&table).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_their_kind() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/vane1958/model.toml");
        let text = &(std::fs::read_to_string(path).unwrap()
            + "[optimise]\n[[optimise.constraint]]\nkind = \"band\"\nmodes = [1, 2]\nat_least_hz = 15.0\n");
        let edited = through_the_browser(text);
        assert!(edited.contains("\"start\":10,"), "{edited}");
    }

    /// The model as the page sends it back: JSON with whole floats written as JavaScript's
    /// JSON.stringify writes them (10.0 as 10), which must come back to the same TOML.
    fn through_the_browser(text: &str) -> String {
        let json = to_json(text, Path::new("m.toml")).unwrap();
        let edited = json
            .replace(".0,", ",")
            .replace(".0]", "]")
            .replace(".0}", "}");
        let back: toml::Table = toml::from_str(&to_toml(&edited).unwrap()).unwrap();
        let original: toml::Table = toml::from_str(text).unwrap();
        assert_eq!(back, original);
        edited
    }

    /// The imported fixture's `[numbering]` (grid ids are `u32`) and the uncertainty and
    /// optimisation counts come back as integers, its floats as floats: the schema types them.
    #[test]
    fn the_schema_types_every_number() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/fixtures/import/box_four_mounts.toml"
        );
        let text = std::fs::read_to_string(path).unwrap()
            + "[uncertainty]\nsamples = 20\n[optimise]\nmax_evaluations = 50\n\
               [[optimise.constraint]]\nkind = \"band\"\nmodes = [1, 2]\nat_least_hz = 20.0\n";
        let edited = through_the_browser(&text);
        assert!(edited.contains("\"id\":5001"), "{edited}");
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
        assert!(check_files(text, Path::new("m.toml"), &root).is_ok());
        let err = check_catalogues(text, Path::new("m.toml"), &root).unwrap_err();
        assert!(
            err.to_string().contains("optimise.variable.?.catalogue"),
            "{err}"
        );
    }
}
