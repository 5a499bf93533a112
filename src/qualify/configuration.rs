//! The tool configuration index: exactly which build ran the qualification, on what, with which
//! solvers — what a reviewer needs to say the evidence belongs to the tool in use.

use crate::model::sha256_hex;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The Cargo.lock the binary was built from: every dependency's exact version and checksum.
const CARGO_LOCK: &[u8] = include_bytes!("../../Cargo.lock");

#[derive(Debug, Clone, Serialize)]
pub struct Configuration {
    pub isoverify_version: &'static str,
    pub git_commit: &'static str,
    /// release or debug.
    pub build_profile: &'static str,
    pub rustc_version: &'static str,
    pub cargo_lock_sha256: String,
    /// The running executable and its sha256 (None when it cannot be read).
    pub binary_path: Option<String>,
    pub binary_sha256: Option<String>,
    pub os: &'static str,
    pub arch: &'static str,
    /// /etc/os-release's PRETTY_NAME, where there is one.
    pub os_release: Option<String>,
    pub solvers: Vec<SolverConfiguration>,
}

/// A solver executable a case ran.
#[derive(Debug, Clone, Serialize)]
pub struct SolverConfiguration {
    pub name: &'static str,
    pub path: String,
    pub sha256: Option<String>,
    /// As the solver printed it in its output.
    pub version: Option<String>,
}

impl SolverConfiguration {
    pub fn new(name: &'static str, path: &Path, version: Option<String>) -> Self {
        SolverConfiguration {
            name,
            path: on_path(path).display().to_string(),
            sha256: file_sha256(&on_path(path)),
            version,
        }
    }
}

/// A bare executable name as the shell would find it on PATH; any other path as given.
fn on_path(path: &Path) -> PathBuf {
    if path.components().count() != 1 {
        return path.to_path_buf();
    }
    std::env::var_os("PATH")
        .iter()
        .flat_map(std::env::split_paths)
        .map(|dir| dir.join(path))
        .find(|p| p.is_file())
        .unwrap_or_else(|| path.to_path_buf())
}

fn file_sha256(path: &Path) -> Option<String> {
    std::fs::read(path).ok().map(|b| sha256_hex(&b))
}

impl Configuration {
    /// The index of this process's build and machine; `solvers` as the cases found them.
    pub fn of_this_build(solvers: Vec<SolverConfiguration>) -> Self {
        let exe = std::env::current_exe().ok();
        Configuration {
            isoverify_version: env!("CARGO_PKG_VERSION"),
            git_commit: env!("ISOVERIFY_GIT_COMMIT"),
            build_profile: if cfg!(debug_assertions) {
                "debug"
            } else {
                "release"
            },
            rustc_version: env!("ISOVERIFY_RUSTC_VERSION"),
            cargo_lock_sha256: sha256_hex(CARGO_LOCK),
            binary_path: exe.as_ref().map(|p| p.display().to_string()),
            binary_sha256: exe.as_deref().and_then(file_sha256),
            os: std::env::consts::OS,
            arch: std::env::consts::ARCH,
            os_release: std::fs::read_to_string("/etc/os-release")
                .ok()
                .and_then(|t| {
                    t.lines().find_map(|l| {
                        l.strip_prefix("PRETTY_NAME=")
                            .map(|v| v.trim_matches('"').to_string())
                    })
                }),
            solvers,
        }
    }
}
