//! One error type for the whole harness. Every variant says where (file, key, line) and what was
//! expected, because the user's next step is to open that file and fix that place.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A model file that does not parse or does not validate.
    #[error("{file}: {key}: {message}")]
    Model {
        file: PathBuf,
        key: String,
        message: String,
    },
    /// A file that cannot be read or written.
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A solver output or deck that cannot be understood.
    #[error("{file}: {message}")]
    Parse { file: PathBuf, message: String },
    /// The numerics refused (singular mass matrix and the like).
    #[error("{0}")]
    Numerics(String),
    /// A deck the import reads but cannot turn into a model of a rigid body on isolators.
    #[error("{file}: {message}")]
    Import { file: PathBuf, message: String },
    /// A command-line option (or its GUI field) whose value cannot be used.
    #[error("{option}: {message}")]
    Argument { option: String, message: String },
    /// The GUI's web server could not start or stopped (an address in use, no random source).
    #[error("web server: {0}")]
    Server(String),
    /// A request the chosen dialect, solver or command cannot honour.
    #[error("{0}")]
    Unsupported(String),
    /// FE results that do not belong to the model they are compared with, or hold nothing it
    /// can be compared on.
    #[error("{0}")]
    Mismatch(String),
    /// A plot or report that could not be rendered.
    #[error("rendering the report: {0}")]
    Render(String),
    /// An external solver that failed to run or finished with a fatal message.
    #[error("{0}")]
    Solver(String),
    /// A long run stopped on request (the GUI's cancel) before its end.
    #[error("cancelled")]
    Cancelled,
}

impl Error {
    pub fn model(
        file: impl Into<PathBuf>,
        key: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        Error::Model {
            file: file.into(),
            key: key.into(),
            message: message.into(),
        }
    }

    pub fn import(file: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Error::Import {
            file: file.into(),
            message: message.into(),
        }
    }

    pub fn argument(option: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Argument {
            option: option.into(),
            message: message.into(),
        }
    }

    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }
}

pub type Result<T> = std::result::Result<T, Error>;
