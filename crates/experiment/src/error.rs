//! Errors: bad input (exit code 2) and run failures (exit code 1).

use pneumetro_output::{OutputError, RunStatus, Summary};
use std::path::PathBuf;

/// Bad input: names the file, the field and what is allowed. The command line exits with 2.
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    /// The TOML does not parse or does not fit the schema (unknown field, wrong type).
    #[error("{}:{line}:{column}: {}{message}", file.display(), field.as_ref().map(|f| format!("`{f}`: ")).unwrap_or_default())]
    Toml {
        /// File.
        file: PathBuf,
        /// Line, from 1.
        line: usize,
        /// Column, from 1.
        column: usize,
        /// Dotted path of the field, where known (`group[0].sweep.speed_m_per_s`).
        field: Option<String>,
        /// What is wrong.
        message: String,
    },
    /// A value is outside its allowed range or set.
    #[error("{}{field}: {message}", file.as_ref().map(|f| format!("{}: ", f.display())).unwrap_or_default())]
    Value {
        /// File, when the value came from one.
        file: Option<PathBuf>,
        /// Where in the file (`group[0].sweep.speed_m_per_s`) or the option (`--set`).
        field: String,
        /// The value, the allowed range and what the parameter is.
        message: String,
    },
    /// A file named by the input does not exist or cannot be read.
    #[error("{}{field}: cannot read `{}`: {reason}", referenced_from.as_ref().map(|f| format!("{}: ", f.display())).unwrap_or_default(), path.display())]
    MissingFile {
        /// Path as resolved.
        path: PathBuf,
        /// File that names it.
        referenced_from: Option<PathBuf>,
        /// Field or option that names it.
        field: String,
        /// The system's reason.
        reason: String,
    },
    /// A scenario name is not known.
    #[error("{}unknown scenario `{name}`; known scenarios: {}", file.as_ref().map(|f| format!("{}: ", f.display())).unwrap_or_default(), known.join(", "))]
    UnknownScenario {
        /// File that names it.
        file: Option<PathBuf>,
        /// The name.
        name: String,
        /// Every registered or planned name.
        known: Vec<String>,
    },
    /// Any other inconsistency of the input.
    #[error("{}{field}: {message}", file.as_ref().map(|f| format!("{}: ", f.display())).unwrap_or_default())]
    Invalid {
        /// File, if any.
        file: Option<PathBuf>,
        /// Field or option concerned.
        field: String,
        /// What is wrong.
        message: String,
    },
}

/// Why a run did not complete.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// Bad input found by the scenario itself (exit code 2).
    #[error(transparent)]
    Input(#[from] InputError),
    /// What the run needs is not in this build (exit code 1).
    #[error("not available in this build: {0}")]
    NotAvailable(String),
    /// The simulation failed (exit code 1); logs written so far are kept.
    #[error("{}", self.status().describe())]
    Failed {
        /// What failed.
        reason: String,
        /// Simulated time reached, s.
        time_reached_s: Option<f64>,
        /// Smallest step tried, s.
        smallest_step_s: Option<f64>,
        /// Unknowns with the largest weighted error, largest first.
        largest_error_variables: Vec<String>,
        /// Metrics computed up to the failure, written to `summary.json`.
        partial_summary: Option<Box<Summary>>,
    },
    /// Writing an output failed (exit code 1).
    #[error(transparent)]
    Output(#[from] OutputError),
}

impl RunError {
    /// A failure with a reason only.
    pub fn failed(reason: impl Into<String>) -> Self {
        RunError::Failed {
            reason: reason.into(),
            time_reached_s: None,
            smallest_step_s: None,
            largest_error_variables: Vec::new(),
            partial_summary: None,
        }
    }

    /// A solver failure at `time_reached_s` with the smallest step tried and the worst unknowns.
    pub fn solver(
        reason: impl Into<String>,
        time_reached_s: f64,
        smallest_step_s: f64,
        largest_error_variables: Vec<String>,
    ) -> Self {
        RunError::Failed {
            reason: reason.into(),
            time_reached_s: Some(time_reached_s),
            smallest_step_s: Some(smallest_step_s),
            largest_error_variables,
            partial_summary: None,
        }
    }

    /// The same failure with the metrics computed up to it.
    pub fn with_partial_summary(mut self, summary: Summary) -> Self {
        if let RunError::Failed {
            partial_summary, ..
        } = &mut self
        {
            *partial_summary = Some(Box::new(summary));
        }
        self
    }

    /// The status record of a run that ended with this error.
    pub fn status(&self) -> RunStatus {
        match self {
            RunError::Failed {
                reason,
                time_reached_s,
                smallest_step_s,
                largest_error_variables,
                ..
            } => RunStatus::Failed {
                reason: reason.clone(),
                time_reached_s: *time_reached_s,
                smallest_step_s: *smallest_step_s,
                largest_error_variables: largest_error_variables.clone(),
            },
            RunError::Input(e) => RunStatus::failed(format!("bad input: {e}")),
            other => RunStatus::failed(other.to_string()),
        }
    }

    /// Exit code of the command line: 2 for bad input, 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        match self {
            RunError::Input(_) => 2,
            _ => 1,
        }
    }
}

impl InputError {
    /// An [`InputError::Invalid`].
    pub fn invalid(
        file: Option<PathBuf>,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        InputError::Invalid {
            file,
            field: field.into(),
            message: message.into(),
        }
    }
}
