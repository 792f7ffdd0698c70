//! `pneumetro merge`: joins the tables of a batch's shares.

use crate::cli::common::{CliError, Global};
use pneumetro_experiment::batch::merge;
use std::path::PathBuf;

/// Join the batch tables of several shards into one table
#[derive(clap::Args)]
#[command(
    long_about = "Join the batch tables of the shares of one batch (pneumetro batch --shard I/N) into one table.

Inputs: DIRS, the --out directories of the shares (each holding batch-shard-I-of-N.json, or
batch.json); one directory may hold several shares' tables.
Outputs (in --out DIR): batch.json, batch.csv, batch.md with every run in batch order.
Tables from different batch files are refused (exit 2); runs that no share holds are listed
and the exit code is 1 (the partial table is still written)."
)]
pub struct Args {
    /// Directories holding the shares' tables
    #[arg(required = true, value_name = "DIRS")]
    dirs: Vec<PathBuf>,
    /// Where to write the merged table
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

/// Runs the subcommand.
pub fn run(args: Args, _g: &Global) -> Result<(), CliError> {
    let merged = merge(&args.dirs)?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::Failed(format!("--out {}: {e}", args.out.display())))?;
    let files = merged.table.write(&args.out)?;
    let (ok, partial, failed) = merged.table.counts();
    println!(
        "merged {} tables of `{}`: {} of {} runs: {ok} ok, {partial} partial, {failed} failed; table: {}",
        merged.inputs.len(),
        merged.table.name,
        merged.table.rows.len(),
        merged.table.total_runs,
        files
            .iter()
            .find(|p| p.extension().is_some_and(|e| e == "md"))
            .map(|p| p.display().to_string())
            .unwrap_or_default()
    );
    if merged.missing.is_empty() {
        Ok(())
    } else {
        let list: Vec<String> = merged.missing.iter().map(usize::to_string).collect();
        Err(CliError::Failed(format!(
            "{} runs are in no table (indices {}): a share has not finished or its directory was not given",
            merged.missing.len(),
            list.join(", ")
        )))
    }
}
