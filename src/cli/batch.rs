//! `pneumetro batch`: a batch file of scenarios × vehicles × sweeps, in parallel.

use crate::cli::common::{CliError, Global};
use pneumetro_experiment::Registry;
use pneumetro_experiment::batch::{BatchOptions, RUNS_DIR, Shard, load_batch, run_batch};
use std::path::PathBuf;

/// Run a batch of scenarios × vehicles × parameter sweeps in parallel
#[derive(clap::Args)]
#[command(
    long_about = "Run a batch of scenarios × vehicles × parameter sweeps, in parallel.

Input: a batch file (TOML; paths relative to it):
    name = \"heat transfer in curve\"
    [[group]]
    scenarios = [\"curve\"]
    vehicles = [\"../vehicles/metro_reference.toml\"]
    combine = \"product\"            # or \"zip\"
    [group.set]                     # shared values, SI units
    t_end_s = 60
    [group.sweep]                   # lists of values
    heat_transfer_w_per_k = [0, 1, 10, 1e4]
Without BATCH, runs the default study crates/experiment/batches/default_study.toml (thesis\nchapter 4 on the reference car: loading, ΔQ/Q, leak sweep) into results/default_study/.

Outputs (in --out DIR):
  runs/<scenario>-<vehicle>-<hash>/   one directory per run, named by the SHA-256 of its
                                      resolved configuration, written atomically
  batch.json, batch.csv, batch.md     the batch table: one row per run, its parameters,
                                      status (with the failure reason) and metrics
  (with --shard I/N: batch-shard-I-of-N.* instead)

Running the same batch again skips every run already complete and verified (done.json holds
the configuration hash and the SHA-256 of every file), so an interrupted batch resumes. A run
that fails is marked failed in the table and the batch goes on; the exit code is then 1.
Progress goes to stderr: a bar with ETA on a terminal, one line per finished run otherwise."
)]
pub struct Args {
    /// Batch file (TOML); without it, the default study
    batch: Option<PathBuf>,
    /// Output directory (default: results/<batch file name without .toml>)
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Run only share I of N of the batch (1 ≤ I ≤ N), e.g. --shard ${SLURM_ARRAY_TASK_ID}/16
    #[arg(long, value_name = "I/N")]
    shard: Option<Shard>,
    /// Run again the runs recorded as failed (by default they are kept, like completed runs)
    #[arg(long)]
    retry_failed: bool,
    /// List the runs (directory and parameters) without running them
    #[arg(long)]
    dry_run: bool,
}

/// What the default study needs and this build lacks.
const DEFAULT_STUDY_MISSING: &str = "the default study (thesis chapter 4: ΔQ/Q, curve, loading, comfort and leak scenarios on the reference car and its morphologies) needs the physics scenarios dqq, curve, loading, comfort and leak, which need the full-car model (crates/vehicle assembling crates/multibody, crates/wheelrail and crates/pneumatic) with crates/track and crates/comfort; run a batch file instead: pneumetro batch FILE.toml";

/// Runs the subcommand.
pub fn run(args: Args, g: &Global) -> Result<(), CliError> {
    let registry = Registry::builtin();
    let (batch, default_out) = match (args.batch, registry.default_study()) {
        (Some(b), _) => (b, None),
        (None, Some(study)) => {
            // the study's batch file is named from the repository root; from elsewhere, the
            // copy in the source tree this binary was built from
            let file = if study.batch_file.exists() {
                study.batch_file.clone()
            } else {
                std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&study.batch_file)
            };
            (file, Some(study.out_dir.clone()))
        }
        (None, None) => return Err(CliError::not_available(DEFAULT_STUDY_MISSING)),
    };
    let plan = load_batch(&batch, &registry)?;
    let out = args.out.or(default_out).unwrap_or_else(|| {
        PathBuf::from("results").join(
            batch
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "batch".into()),
        )
    });
    let shard = args.shard.unwrap_or(Shard::ALL);
    if args.dry_run {
        for r in plan.runs.iter().filter(|r| shard.contains(r.index)) {
            let params: Vec<String> = r.parameters.keys().cloned().collect();
            println!(
                "{:>4}  {RUNS_DIR}/{}  {}",
                r.index,
                r.dir_name(),
                r.label(&params)
            );
        }
        return Ok(());
    }
    let options = BatchOptions {
        jobs: g.jobs(),
        shard,
        progress: g.progress(),
        retry_failed: args.retry_failed,
    };
    let o = run_batch(&registry, &plan, &out, &options)?;
    let (ok, partial, failed) = o.table.counts();
    let table = o
        .table_files
        .iter()
        .find(|p| p.extension().is_some_and(|e| e == "md"))
        .map(|p| p.display().to_string())
        .unwrap_or_default();
    let dup = if plan.duplicates > 0 {
        format!(" ({} duplicate configurations dropped)", plan.duplicates)
    } else {
        String::new()
    };
    println!(
        "batch `{}`{}: {} runs{dup} ({} run now, {} already complete): {ok} ok, {partial} partial, {failed} failed in {:.1} s; table: {table}",
        plan.name,
        if shard.is_all() {
            String::new()
        } else {
            format!(" share {shard}")
        },
        o.table.rows.len(),
        o.ran,
        o.skipped,
        o.wall_s,
    );
    if failed > 0 {
        Err(CliError::Failed(format!(
            "{failed} of {} runs failed; reasons in {table}",
            o.table.rows.len()
        )))
    } else {
        Ok(())
    }
}
