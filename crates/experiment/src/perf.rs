//! `pneumetro perf`: runs the registered benchmarks one at a time, then measures the batch
//! speed-up from one to all cores on copies of the first benchmark.

use crate::batch::{CliValue, PlanError, execute_into};
use crate::registry::{Benchmark, Registry};
use crate::run::ResolvedRun;
use pneumetro_output::markdown::{Align, Table, sig};
use pneumetro_output::{OutputError, RunStatus};
use rayon::prelude::*;
use std::path::Path;
use std::time::Instant;

/// One benchmark's numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct PerfRow {
    /// Benchmark name.
    pub name: String,
    /// Simulated time, s.
    pub simulated_s: f64,
    /// Wall time of the run (scenario and its output files), s.
    pub wall_s: f64,
    /// Accepted integrator steps.
    pub steps: u64,
    /// Residual evaluations.
    pub residual_evaluations: u64,
    /// How the run ended.
    pub status: RunStatus,
}

impl PerfRow {
    /// Simulated seconds per wall second.
    pub fn real_time_factor(&self) -> f64 {
        self.simulated_s / self.wall_s
    }
}

/// Batch speed-up from one job to `jobs`.
#[derive(Clone, Debug, PartialEq)]
pub struct Speedup {
    /// Benchmark copied.
    pub benchmark: String,
    /// Runs in the batch.
    pub runs: usize,
    /// Jobs of the parallel batch.
    pub jobs: usize,
    /// Wall time with one job, s.
    pub wall_one_job_s: f64,
    /// Wall time with `jobs` jobs, s.
    pub wall_all_jobs_s: f64,
}

impl Speedup {
    /// wall(1 job) / wall(`jobs` jobs).
    pub fn factor(&self) -> f64 {
        self.wall_one_job_s / self.wall_all_jobs_s
    }
}

/// Why perf could not run.
#[derive(Debug, thiserror::Error)]
pub enum PerfError {
    /// A benchmark could not be resolved.
    #[error("benchmark `{name}`: {source}")]
    Plan {
        /// Benchmark.
        name: String,
        /// Why.
        source: PlanError,
    },
    /// Writing outputs failed.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// No benchmark matches.
    #[error("no registered benchmark matches `{0}`")]
    NoBenchmark(String),
}

/// The resolved run of a benchmark.
pub fn resolve(registry: &Registry, b: &Benchmark) -> Result<ResolvedRun, PerfError> {
    let values: Vec<CliValue> = b
        .parameters
        .iter()
        .map(|(k, v)| CliValue {
            option: format!("benchmark parameter {k}"),
            name: k.clone(),
            raw: v.clone(),
        })
        .collect();
    crate::batch::plan_single(registry, &b.scenario, b.vehicle.as_deref(), &values).map_err(
        |source| PerfError::Plan {
            name: b.name.clone(),
            source,
        },
    )
}

/// The benchmarks whose name contains `filter` (all when `None`).
pub fn select<'r>(
    registry: &'r Registry,
    filter: Option<&str>,
) -> Result<Vec<&'r Benchmark>, PerfError> {
    let v: Vec<&Benchmark> = registry
        .benchmarks()
        .iter()
        .filter(|b| filter.is_none_or(|f| b.name.contains(f) || b.scenario.contains(f)))
        .collect();
    if v.is_empty() {
        return Err(PerfError::NoBenchmark(filter.unwrap_or("").to_string()));
    }
    Ok(v)
}

/// Runs each benchmark once, one after the other, writing into `work_dir`.
pub fn run_benchmarks(
    registry: &Registry,
    benchmarks: &[&Benchmark],
    work_dir: &Path,
) -> Result<Vec<PerfRow>, PerfError> {
    let mut rows = Vec::new();
    for (i, b) in benchmarks.iter().enumerate() {
        let run = resolve(registry, b)?;
        let record = execute_into(registry, &run, &work_dir.join(format!("bench-{i}")))?;
        let solver = record.summary.solver().copied().unwrap_or_default();
        rows.push(PerfRow {
            name: b.name.clone(),
            simulated_s: solver.simulated_time_s,
            wall_s: record.wall_s,
            steps: solver.steps,
            residual_evaluations: solver.residual_evaluations,
            status: record.status,
        });
    }
    Ok(rows)
}

/// Runs `runs` copies of `benchmark` with one job, then with `jobs` jobs, and compares.
pub fn batch_speedup(
    registry: &Registry,
    benchmark: &Benchmark,
    runs: usize,
    jobs: usize,
    work_dir: &Path,
) -> Result<Speedup, PerfError> {
    let run = resolve(registry, benchmark)?;
    let timed = |j: usize| -> Result<f64, PerfError> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(j)
            .build()
            .map_err(|e| {
                PerfError::Output(OutputError::Io {
                    path: work_dir.to_path_buf(),
                    source: std::io::Error::other(e.to_string()),
                })
            })?;
        let start = Instant::now();
        let results: Vec<Result<_, OutputError>> = pool.install(|| {
            (0..runs)
                .into_par_iter()
                .with_max_len(1)
                .map(|i| execute_into(registry, &run, &work_dir.join(format!("jobs-{j}-copy-{i}"))))
                .collect()
        });
        let wall = start.elapsed().as_secs_f64();
        for r in results {
            r?;
        }
        Ok(wall)
    };
    let wall_one_job_s = timed(1)?;
    let wall_all_jobs_s = timed(jobs)?;
    Ok(Speedup {
        benchmark: benchmark.name.clone(),
        runs,
        jobs,
        wall_one_job_s,
        wall_all_jobs_s,
    })
}

/// The perf report: the benchmark table, then the speed-up line.
pub fn render(rows: &[PerfRow], speedup: Option<&Speedup>) -> String {
    let mut t = Table::new(&[
        "scenario",
        "simulated [s]",
        "wall [s]",
        "real-time factor",
        "steps",
        "residual evaluations",
        "status",
    ]);
    for c in 1..6 {
        t.align(c, Align::Right);
    }
    for r in rows {
        t.row(&[
            r.name.clone(),
            sig(r.simulated_s, 4),
            sig(r.wall_s, 3),
            sig(r.real_time_factor(), 3),
            r.steps.to_string(),
            r.residual_evaluations.to_string(),
            r.status.describe(),
        ]);
    }
    let mut s = t.render();
    if let Some(sp) = speedup {
        s.push_str(&format!(
            "\nbatch speed-up, {} runs of `{}`: 1 job {} s, {} jobs {} s: {}×\n",
            sp.runs,
            sp.benchmark,
            sig(sp.wall_one_job_s, 3),
            sp.jobs,
            sig(sp.wall_all_jobs_s, 3),
            sig(sp.factor(), 3)
        ));
    }
    s
}
