//! `pneumetro perf`: the benchmark table and the batch speed-up.

use crate::cli::common::{CliError, Global};
use pneumetro_experiment::Registry;
use pneumetro_experiment::perf::{PerfError, batch_speedup, render, run_benchmarks, select};
use std::path::PathBuf;

/// Run the registered benchmarks and print their speed
#[derive(clap::Args)]
#[command(
    long_about = "Run the registered benchmarks one after the other on one core, then a batch of copies of the first one with 1 job and with all cores (or --jobs).

Output (stdout): one table with, per benchmark, the simulated time (s), the wall time (s, run
and its output files), the real-time factor (simulated s per wall s), the integrator steps and
the residual evaluations; then the batch speed-up (wall time with 1 job / with N jobs).
Run it on an otherwise idle machine."
)]
pub struct Args {
    /// Only benchmarks whose name or scenario contains this text
    #[arg(long, value_name = "TEXT")]
    filter: Option<String>,
    /// Runs in the speed-up batch (default: 2 per job, at least 4)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    runs: Option<u16>,
    /// Skip the speed-up measurement
    #[arg(long)]
    no_speedup: bool,
    /// Keep the runs' files in this directory (default: a temporary directory, removed)
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
}

fn failed(e: PerfError) -> CliError {
    match e {
        PerfError::Plan { source, .. } if source.exit_code() == 2 => {
            CliError::BadInput(source.to_string())
        }
        PerfError::NoBenchmark(_) => CliError::BadInput(e.to_string()),
        other => CliError::Failed(other.to_string()),
    }
}

/// Runs the subcommand.
pub fn run(args: Args, g: &Global) -> Result<(), CliError> {
    let registry = Registry::builtin();
    let benchmarks = select(&registry, args.filter.as_deref()).map_err(failed)?;
    let (work, temporary) = match &args.out {
        Some(d) => (d.clone(), false),
        None => (
            std::env::temp_dir().join(format!("pneumetro-perf-{}", std::process::id())),
            true,
        ),
    };
    let result = (|| {
        let rows = run_benchmarks(&registry, &benchmarks, &work).map_err(failed)?;
        let speedup = if args.no_speedup {
            None
        } else {
            let jobs = g.jobs();
            let runs = args.runs.map(usize::from).unwrap_or((2 * jobs).max(4));
            Some(batch_speedup(&registry, benchmarks[0], runs, jobs, &work).map_err(failed)?)
        };
        print!("{}", render(&rows, speedup.as_ref()));
        if rows.iter().any(|r| r.status.is_failed()) {
            return Err(CliError::Failed("a benchmark run failed".into()));
        }
        Ok(())
    })();
    if temporary {
        let _ = std::fs::remove_dir_all(&work);
    }
    result
}
