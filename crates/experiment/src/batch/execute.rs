//! Runs a batch: the selected share, in parallel, resuming from what is already complete.

use super::plan::BatchPlan;
use super::progress::{Progress, ProgressMode};
use super::run_dir::{RunRecord, execute_into, remove_stale_temps, run_dir, verify};
use super::shard::Shard;
use super::table::{BatchRow, BatchTable};
use crate::registry::Registry;
use crate::run::ResolvedRun;
use pneumetro_output::{OutputError, RunStatus};
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Folder of the run directories inside a batch output directory.
pub const RUNS_DIR: &str = "runs";

/// How to run a batch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BatchOptions {
    /// Runs in parallel (a local thread pool of this size).
    pub jobs: usize,
    /// Share of the batch to run.
    pub shard: Shard,
    /// Progress display.
    pub progress: ProgressMode,
    /// Run again the runs recorded as failed (by default a verified failure is kept, like a
    /// verified success, since the same configuration fails the same way).
    pub retry_failed: bool,
}

impl Default for BatchOptions {
    fn default() -> Self {
        BatchOptions {
            jobs: 1,
            shard: Shard::ALL,
            progress: ProgressMode::Quiet,
            retry_failed: false,
        }
    }
}

/// What a batch did.
#[derive(Clone, Debug, PartialEq)]
pub struct BatchOutcome {
    /// The table of the share that ran.
    pub table: BatchTable,
    /// Runs executed now.
    pub ran: usize,
    /// Runs skipped because complete and verified.
    pub skipped: usize,
    /// Table files written.
    pub table_files: Vec<PathBuf>,
    /// Wall time, s.
    pub wall_s: f64,
}

impl BatchOutcome {
    /// Runs of the share that failed.
    pub fn failed(&self) -> usize {
        self.table.counts().2
    }
}

enum Done {
    Skipped(RunRecord),
    Ran(RunRecord),
}

fn outcome_line(
    run: &ResolvedRun,
    record: &RunRecord,
    how: &str,
    labels: &[String],
    dir: &str,
) -> String {
    let status = match &record.status {
        RunStatus::Ok => "ok".to_string(),
        other => other.describe(),
    };
    format!(
        "{how:<4} {:>8} s  {}  {status}  -> {dir}",
        pneumetro_output::markdown::sig(record.wall_s, 3),
        run.label(labels)
    )
}

/// Runs the share `options.shard` of `plan` into `out_dir` (`runs/<dir>` per run, then the batch
/// table). A run that fails is recorded as failed and the batch goes on; only an error of the
/// batch's own files (the output directory) stops it.
pub fn run_batch(
    registry: &Registry,
    plan: &BatchPlan,
    out_dir: &Path,
    options: &BatchOptions,
) -> Result<BatchOutcome, OutputError> {
    let start = Instant::now();
    let runs_dir = out_dir.join(RUNS_DIR);
    std::fs::create_dir_all(&runs_dir).map_err(|e| OutputError::Io {
        path: runs_dir.clone(),
        source: e,
    })?;
    let selected: Vec<&ResolvedRun> = plan
        .runs
        .iter()
        .filter(|r| options.shard.contains(r.index))
        .collect();
    let labels = label_parameters(&plan.runs);
    let names: std::collections::BTreeSet<String> = selected.iter().map(|r| r.dir_name()).collect();
    remove_stale_temps(&runs_dir, &names);
    let progress = Progress::new(options.progress, selected.len());
    if !options.shard.is_all() {
        progress.note(&format!(
            "share {} of `{}`: {} of {} runs",
            options.shard,
            plan.name,
            selected.len(),
            plan.runs.len()
        ));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.jobs.max(1))
        .build()
        .map_err(|e| OutputError::Io {
            path: out_dir.to_path_buf(),
            source: std::io::Error::other(e.to_string()),
        })?;
    let results: Vec<Result<Done, OutputError>> = pool.install(|| {
        selected
            .par_iter()
            .with_max_len(1)
            .map(|run| {
                let dir = run_dir(&runs_dir, run);
                let rel = format!("{RUNS_DIR}/{}", run.dir_name());
                if dir.exists() {
                    match verify(&dir, run) {
                        Ok(record) if !(options.retry_failed && record.status.is_failed()) => {
                            progress.finished(&outcome_line(run, &record, "done", &labels, &rel));
                            return Ok(Done::Skipped(record));
                        }
                        Ok(_) => {}
                        Err(why) => progress.note(&format!(
                            "{rel}: incomplete or changed ({why}); running it again"
                        )),
                    }
                }
                let record = execute_into(registry, run, &dir)?;
                progress.finished(&outcome_line(run, &record, "ran", &labels, &rel));
                Ok(Done::Ran(record))
            })
            .collect()
    });
    progress.finish();
    let mut rows = Vec::with_capacity(selected.len());
    let (mut ran, mut skipped) = (0, 0);
    for (run, result) in selected.iter().zip(results) {
        let record = match result? {
            Done::Ran(r) => {
                ran += 1;
                r
            }
            Done::Skipped(r) => {
                skipped += 1;
                r
            }
        };
        rows.push(BatchRow {
            index: run.index,
            group: run.group.clone(),
            scenario: run.scenario.clone(),
            vehicle: run.vehicle.as_ref().map(|v| v.name()),
            parameters: run
                .parameters
                .iter()
                .map(|(k, v)| (k.clone(), v.canonical()))
                .collect(),
            dir: format!("{RUNS_DIR}/{}", run.dir_name()),
            config_hash: run.config_hash().to_string(),
            status: record.status,
            summary: record.summary,
            references: plan.references.get(&run.index).cloned().unwrap_or_default(),
        });
    }
    let table = BatchTable {
        name: plan.name.clone(),
        batch_sha256: plan.source_sha256.clone(),
        shard: options.shard,
        total_runs: plan.runs.len(),
        rows,
    };
    let table_files = table.write(out_dir)?;
    Ok(BatchOutcome {
        table,
        ran,
        skipped,
        table_files,
        wall_s: start.elapsed().as_secs_f64(),
    })
}

/// Parameters worth showing in progress lines: those whose value differs between runs.
fn label_parameters(runs: &[ResolvedRun]) -> Vec<String> {
    let mut names: Vec<String> = runs
        .iter()
        .flat_map(|r| r.parameters.keys().cloned())
        .collect();
    names.sort();
    names.dedup();
    names
        .into_iter()
        .filter(|n| {
            let first = runs.first().and_then(|r| r.parameters.get(n));
            runs.iter().any(|r| r.parameters.get(n) != first)
        })
        .collect()
}
