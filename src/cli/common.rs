//! What every subcommand shares: global options, errors and exit codes.

use pneumetro_experiment::batch::{PlanError, ProgressMode};
use pneumetro_experiment::{InputError, RunError};
use pneumetro_output::OutputError;
use std::process::ExitCode;

/// Shown at the end of `pneumetro --help`.
pub const EXIT_CODES: &str = "Exit codes:\n  0  every run completed\n  1  a run failed, or what it needs is not available in this build\n  2  bad input: command line, TOML syntax, unknown field, value out of range, missing file";

/// Options valid with every subcommand.
#[derive(clap::Args)]
pub struct Global {
    /// No progress bar and no per-run lines on stderr (errors and the final result are still printed)
    #[arg(short, long, global = true)]
    pub quiet: bool,
    /// Runs in parallel (default: all cores)
    #[arg(short, long, global = true, value_name = "N", value_parser = clap::value_parser!(u16).range(1..=4096))]
    pub jobs: Option<u16>,
}

impl Global {
    /// Jobs to use: `--jobs`, or all cores.
    pub fn jobs(&self) -> usize {
        self.jobs.map(usize::from).unwrap_or_else(|| {
            std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1)
        })
    }

    /// Progress display: a bar on a terminal, plain lines otherwise, nothing with `--quiet`.
    pub fn progress(&self) -> ProgressMode {
        ProgressMode::detect(self.quiet)
    }
}

/// Why a command did not succeed, with its exit code.
#[derive(Debug)]
pub enum CliError {
    /// Exit code 2.
    BadInput(String),
    /// Exit code 1.
    Failed(String),
}

impl CliError {
    /// "not available in this build: …" (exit code 1).
    pub fn not_available(what_is_missing: &str) -> Self {
        CliError::Failed(format!("not available in this build: {what_is_missing}"))
    }
}

impl From<InputError> for CliError {
    fn from(e: InputError) -> Self {
        CliError::BadInput(e.to_string())
    }
}

impl From<PlanError> for CliError {
    fn from(e: PlanError) -> Self {
        match e {
            PlanError::Input(i) => CliError::BadInput(i.to_string()),
            other => CliError::Failed(other.to_string()),
        }
    }
}

impl From<RunError> for CliError {
    fn from(e: RunError) -> Self {
        match e.exit_code() {
            2 => CliError::BadInput(e.to_string()),
            _ => CliError::Failed(e.to_string()),
        }
    }
}

impl From<OutputError> for CliError {
    fn from(e: OutputError) -> Self {
        CliError::Failed(e.to_string())
    }
}

/// Prints the error (if any) and gives the exit code.
pub fn exit(result: Result<(), CliError>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::BadInput(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(2)
        }
        Err(CliError::Failed(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(1)
        }
    }
}
