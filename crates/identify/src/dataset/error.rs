//! Errors of dataset reading and validation. Every message names the file and, where there is
//! one, the row (1-based line number of the file), the field and what was allowed.

use std::path::PathBuf;

/// A dataset that cannot be read or does not follow docs/measured-data.md.
#[derive(Debug, thiserror::Error)]
pub enum DatasetError {
    /// A file could not be opened or read.
    #[error("{path}: cannot read: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// The manifest is not valid TOML or has a field of the wrong type.
    #[error("{path}: {message}")]
    ManifestSyntax { path: PathBuf, message: String },
    /// A manifest field has a value outside its allowed range or set.
    #[error("{path}: {field}: {message}")]
    ManifestField {
        path: PathBuf,
        field: String,
        message: String,
    },
    /// A CSV header is malformed (missing required column, duplicated column).
    #[error("{path}: line 1 (header): {message}")]
    CsvHeader { path: PathBuf, message: String },
    /// A CSV cell is not a number, or a row has the wrong number of cells.
    #[error("{path}: line {line}, column `{column}`: {message}")]
    CsvCell {
        path: PathBuf,
        line: usize,
        column: String,
        message: String,
    },
    /// A record breaks a rule of its test kind (time not increasing, too short, ...).
    #[error("{path}: line {line}: {message}")]
    CsvRow {
        path: PathBuf,
        line: usize,
        message: String,
    },
    /// A record as a whole does not fit its test (too few samples or periods, missing channel).
    #[error("{path}: {message}")]
    Record { path: PathBuf, message: String },
}
