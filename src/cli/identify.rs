//! `pneumetro identify`: fit the rig model to measured data and diagnose what it misses
//! (the logic lives in `pneumetro-identify`).

use crate::cli::common::{CliError, Global};
use pneumetro_identify::dataset::Dataset;
use pneumetro_identify::report::write_report;
use pneumetro_identify::workflow::{IdentifyOptions, identify};
use std::path::PathBuf;

/// Fit the rig model to a measured dataset, diagnose discrepancies, extend the model
#[derive(clap::Args)]
#[command(
    long_about = "Fit the rig model to a measured dataset, test the fit, name the mechanism the model misses and measure the gain on held-out data.

Input: DATASET_DIR, a measured dataset (manifest and CSV files; format: docs/measured-data.md).
Outputs (in --out DIR): diagnosis.json (verdict, accepted mechanisms with parameters and 95 %
intervals, candidates, baseline fit, held-out gain) and report.md with plots."
)]
pub struct Args {
    /// Dataset directory
    dataset: PathBuf,
    /// Output directory
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Seed of the parametric bootstrap
    #[arg(long, value_name = "N", default_value_t = 20260)]
    seed: u64,
}

/// Runs the subcommand.
pub fn run(args: Args, g: &Global) -> Result<(), CliError> {
    let t0 = std::time::Instant::now();
    // A dataset that cannot be read is bad input (exit 2); the message names file and row.
    let ds = Dataset::load(&args.dataset).map_err(|e| CliError::BadInput(e.to_string()))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(g.jobs())
        .build()
        .map_err(|e| CliError::Failed(e.to_string()))?;
    let opts = IdentifyOptions {
        seed: args.seed,
        verbose: !g.quiet,
        ..Default::default()
    };
    let run = pool
        .install(|| identify(&ds, &opts))
        .map_err(|e| CliError::Failed(e.to_string()))?;
    let d = &run.diagnosis;
    write_report(
        &args.out,
        &ds,
        &run.reductions,
        d,
        run.baseline_fit(),
        run.final_fit(),
    )
    .map_err(|e| CliError::Failed(format!("{}: {e}", args.out.display())))?;
    println!("verdict: {}", d.verdict);
    for m in &d.accepted {
        println!("accepted: {}", m.mechanism);
    }
    if d.verdict == "ambiguous" {
        println!(
            "ambiguous between {} (separating test: {})",
            d.ambiguous_between.join(" and "),
            d.separating_test.clone().unwrap_or_default()
        );
    }
    println!("held-out error ratio: {:.3}", d.gain.heldout_error_ratio);
    println!(
        "wrote {}/diagnosis.json and report.md in {:.1} s ({} threads)",
        args.out.display(),
        t0.elapsed().as_secs_f64(),
        g.jobs()
    );
    Ok(())
}
