//! A verification case on disk: the model, the FE results `verify` produced and a manifest of
//! their sha256, so that `check` can refuse results that no longer belong to the model.

use super::fe::FeFile;
use crate::error::{Error, Result};
use crate::model::sha256_hex;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

pub const MANIFEST: &str = "manifest.toml";
pub const MODEL: &str = "model.toml";
pub const TOLERANCES: &str = "tolerances.toml";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// The isoverify version that wrote the manifest.
    pub isoverify: String,
    #[serde(default, rename = "result")]
    pub results: Vec<StoredResult>,
}

/// One stored FE result file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StoredResult {
    /// Path relative to the case directory, with forward slashes.
    pub file: String,
    pub sha256: String,
    /// sha256 of the model the result was produced from.
    pub model_sha256: String,
    /// The solver option of `verify` that produced it: mystran, nastran95 or msc.
    pub solver: String,
    /// modes, random, static or shock.
    pub analysis: String,
    /// The excitation of a random result.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub excitation: Option<String>,
    /// The pulse of a shock result.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shock: Option<String>,
}

impl Manifest {
    pub fn load(case: &Path) -> Result<Manifest> {
        let path = case.join(MANIFEST);
        let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
        toml::from_str(&text).map_err(|e| Error::Parse {
            file: path.clone(),
            message: e.to_string().trim().to_string(),
        })
    }

    /// An empty manifest, or the one already in the case.
    pub fn load_or_new(case: &Path) -> Result<Manifest> {
        if case.join(MANIFEST).exists() {
            Self::load(case)
        } else {
            Ok(Manifest {
                isoverify: env!("CARGO_PKG_VERSION").into(),
                results: Vec::new(),
            })
        }
    }

    /// Replaces `solver`'s results of `analyses` with `results`, keeping the other solvers' and
    /// the other analyses' entries.
    pub fn replace(&mut self, solver: &str, analyses: &[&str], results: Vec<StoredResult>) {
        self.results
            .retain(|r| r.solver != solver || !analyses.contains(&r.analysis.as_str()));
        self.results.extend(results);
        self.results.sort_by(|a, b| a.file.cmp(&b.file));
        self.isoverify = env!("CARGO_PKG_VERSION").into();
    }

    pub fn text(&self) -> String {
        let body = toml::to_string(self).unwrap_or_default();
        format!(
            "# Written by `isoverify verify`. `isoverify check` refuses the case when the model or a\n\
             # result file no longer has the sha256 recorded here; run `verify` again to refresh it.\n{body}"
        )
    }

    /// Checks every sha256 and loads the result files; a stale entry is refused with what
    /// changed and how to refresh it.
    pub fn verified_files(&self, case: &Path) -> Result<Vec<FeFile>> {
        let model_path = case.join(MODEL);
        let model_bytes = std::fs::read(&model_path).map_err(|e| Error::io(&model_path, e))?;
        let model_sha = sha256_hex(&model_bytes);
        if self.results.is_empty() {
            return Err(stale(
                case,
                "the manifest lists no results".into(),
                "the solvers",
            ));
        }
        let mut files = Vec::new();
        for r in &self.results {
            if r.model_sha256 != model_sha {
                return Err(stale(
                    case,
                    format!(
                        "{} changed since {} was produced (sha256 {} now, {} then)",
                        model_path.display(),
                        r.file,
                        short(&model_sha),
                        short(&r.model_sha256)
                    ),
                    &r.solver,
                ));
            }
            let path = case.join(&r.file);
            let bytes = std::fs::read(&path).map_err(|e| Error::io(&path, e))?;
            let sha = sha256_hex(&bytes);
            if sha != r.sha256 {
                return Err(stale(
                    case,
                    format!(
                        "{} changed since the manifest was written (sha256 {} now, {} recorded)",
                        path.display(),
                        short(&sha),
                        short(&r.sha256)
                    ),
                    &r.solver,
                ));
            }
            let mut file = FeFile::load(&path)?;
            file.excitation = r.excitation.clone();
            file.shock = r.shock.clone();
            files.push(file);
        }
        Ok(files)
    }
}

fn short(sha: &str) -> &str {
    sha.get(..12).unwrap_or(sha)
}

fn stale(case: &Path, what: String, solver: &str) -> Error {
    let path = case.join(MANIFEST);
    Error::Parse {
        file: path,
        message: format!(
            "stale case: {what}. Refresh it with `isoverify verify {} --solver {solver} -o {}`",
            case.join(MODEL).display(),
            case.display()
        ),
    }
}

/// `path` relative to `base` with forward slashes, for a manifest that reads the same anywhere.
pub fn relative(path: &Path, base: &Path) -> Result<String> {
    let path = path.canonicalize().map_err(|e| Error::io(path, e))?;
    let base = base.canonicalize().map_err(|e| Error::io(base, e))?;
    let rel: PathBuf = path
        .strip_prefix(&base)
        .map_err(|_| {
            Error::Unsupported(format!(
                "{} is not inside {}",
                path.display(),
                base.display()
            ))
        })?
        .to_path_buf();
    Ok(rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect::<Vec<_>>()
        .join("/"))
}
