//! `pneumetro synth`: synthetic measured datasets for testing the identification (the
//! generator lives in `pneumetro-identify`).

use crate::cli::common::{CliError, Global};
use pneumetro_identify::synth::{
    EFFECTS, Protocol, ProtocolOptions, SynthError, write_dataset_sized,
};
use std::path::PathBuf;

/// Generate a synthetic measured dataset with one hidden mechanism (or none)
#[derive(clap::Args)]
#[command(
    long_about = "Generate a synthetic measured dataset in the measured-data format (docs/measured-data.md): the bench protocol (quasi-static cycles, steps, sine dwells 0.5–20 Hz at two amplitudes, several line configurations) with realistic artefacts and exactly one hidden mechanism, or none.

Inputs: --effect NAME (a mechanism name, `fixture_resonance` for an effect outside the library,
or `none`), --seed N, --protocol bench|ci (ci: fewer frequencies, shorter slow tests),
--size X (factor on the hidden effect's magnitude, > 0; 1 is the clear size of the tests,
smaller values give near-threshold or confusable effects).
Outputs (in --out DIR): the dataset (manifest and CSV files) and, in a separate file that the
identifier never reads, the truth (truth.json)."
)]
pub struct Args {
    /// Hidden mechanism (or `none`)
    #[arg(long, value_name = "NAME")]
    effect: String,
    /// Seed of the random draws
    #[arg(long, value_name = "N")]
    seed: u64,
    /// Output directory
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Test protocol: bench or ci
    #[arg(long, value_name = "NAME", default_value = "bench")]
    protocol: String,
    /// Factor on the hidden effect's magnitude (> 0)
    #[arg(long, value_name = "X", default_value_t = 1.0)]
    size: f64,
}

/// Runs the subcommand.
pub fn run(args: Args, g: &Global) -> Result<(), CliError> {
    let opts = match args.protocol.as_str() {
        "bench" => ProtocolOptions::bench(),
        "ci" => ProtocolOptions::ci(),
        other => {
            return Err(CliError::BadInput(format!(
                "--protocol {other}: allowed values are bench, ci"
            )));
        }
    };
    if !EFFECTS.contains(&args.effect.as_str()) {
        return Err(CliError::BadInput(format!(
            "--effect {}: allowed values are {}",
            args.effect,
            EFFECTS.join(", ")
        )));
    }
    if !(args.size.is_finite() && args.size > 0.0) {
        return Err(CliError::BadInput(format!(
            "--size {}: must be a finite number > 0",
            args.size
        )));
    }
    let t0 = std::time::Instant::now();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(g.jobs())
        .build()
        .map_err(|e| CliError::Failed(e.to_string()))?;
    let truth = pool
        .install(|| {
            write_dataset_sized(
                &args.effect,
                args.seed,
                args.size,
                &Protocol::new(&opts),
                &args.out,
            )
        })
        .map_err(|e| match e {
            SynthError::UnknownEffect(_) | SynthError::EffectSize(_) => {
                CliError::BadInput(e.to_string())
            }
            other => CliError::Failed(other.to_string()),
        })?;
    println!(
        "wrote {} ({} protocol, effect {} × {}, seed {}) in {:.1} s; truth in {}/truth.json",
        args.out.display(),
        opts.name,
        truth.effect,
        truth.effect_size,
        args.seed,
        t0.elapsed().as_secs_f64(),
        args.out.display()
    );
    Ok(())
}
