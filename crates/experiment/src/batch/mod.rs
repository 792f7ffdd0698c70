//! The batch runner: batch files expanded into runs, each run in a directory named by the hash
//! of its configuration, written atomically, verified on resume, run in parallel, shared out
//! to cluster jobs with `--shard I/N`, and shard tables merged.

mod execute;
mod file;
mod plan;
mod progress;
mod run_dir;
mod shard;
mod table;

pub use execute::{BatchOptions, BatchOutcome, RUNS_DIR, run_batch};
pub use file::{BatchFile, Combine, GroupSpec, ReferenceSpec, ScenarioFile};
pub use plan::{BatchPlan, CliValue, PlanError, Reference, load_batch, plan_batch, plan_single};
pub use progress::{Progress, ProgressMode};
pub use run_dir::{
    CONFIG_FILE, DONE_FILE, RunBody, RunRecord, STATUS_FILE, SUMMARY_FILE, execute_into,
    execute_with, verify,
};
pub use shard::Shard;
pub use table::{BatchRow, BatchTable, Merged, merge, table_files};
