//! Errors of the output writers: each names the file it concerns.

use std::path::PathBuf;

/// A failure to write or read an output file.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The file system refused an operation.
    #[error("{path}: {source}")]
    Io {
        /// File or directory concerned.
        path: PathBuf,
        /// Underlying error.
        source: std::io::Error,
    },
    /// The MCAP library refused an operation.
    #[error("{path}: MCAP: {source}")]
    Mcap {
        /// Log file concerned.
        path: PathBuf,
        /// Underlying error.
        source: mcap::McapError,
    },
    /// A log schema declaration is invalid (duplicate topic, bad field name, ...).
    #[error("log schema: {0}")]
    Schema(String),
    /// A record does not match its channel declaration.
    #[error("{path}: channel `{topic}`: {message}")]
    Record {
        /// Log or CSV file concerned.
        path: PathBuf,
        /// Channel topic or CSV name.
        topic: String,
        /// What is wrong.
        message: String,
    },
    /// A record was given after the writer was finished or after an earlier write failed.
    #[error("{path}: writer is closed ({reason})")]
    Closed {
        /// File concerned.
        path: PathBuf,
        /// Why it is closed.
        reason: String,
    },
    /// A plot could not be drawn.
    #[error("{path}: plot: {message}")]
    Plot {
        /// SVG file concerned.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// A JSON file could not be parsed or does not have the expected shape.
    #[error("{path}: {message}")]
    Parse {
        /// File concerned.
        path: PathBuf,
        /// What is wrong, with line and column where known.
        message: String,
    },
}

impl OutputError {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        OutputError::Io {
            path: path.into(),
            source,
        }
    }
}
