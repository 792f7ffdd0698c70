//! `pneumetro`, the command line. This file only parses the arguments and dispatches; each
//! subcommand lives in its own `cmd_*.rs` module.

mod cmd_batch;
mod cmd_frf;
mod cmd_identify;
mod cmd_merge;
mod cmd_modes;
mod cmd_perf;
mod cmd_rig;
mod cmd_run;
mod cmd_synth;
mod common;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Simulator of metro cars with pneumatic secondary suspensions: one monolithic DAE
/// (multibody, wheel/rail contact and every pneumatic state) integrated by an implicit BDF.
#[derive(Parser)]
#[command(name = "pneumetro", version, after_help = common::EXIT_CODES)]
struct Cli {
    #[command(flatten)]
    global: common::Global,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    Run(cmd_run::Args),
    Batch(cmd_batch::Args),
    Merge(cmd_merge::Args),
    Rig(cmd_rig::Args),
    Modes(cmd_modes::Args),
    Frf(cmd_frf::Args),
    Identify(cmd_identify::Args),
    Synth(cmd_synth::Args),
    Perf(cmd_perf::Args),
}

fn main() -> ExitCode {
    // Usage errors print clap's message and exit with 2; --help and --version exit with 0.
    let cli = Cli::parse();
    let g = &cli.global;
    let result = match cli.command {
        Command::Run(a) => cmd_run::run(a, g),
        Command::Batch(a) => cmd_batch::run(a, g),
        Command::Merge(a) => cmd_merge::run(a, g),
        Command::Rig(a) => cmd_rig::run(a, g),
        Command::Modes(a) => cmd_modes::run(a, g),
        Command::Frf(a) => cmd_frf::run(a, g),
        Command::Identify(a) => cmd_identify::run(a, g),
        Command::Synth(a) => cmd_synth::run(a, g),
        Command::Perf(a) => cmd_perf::run(a, g),
    };
    common::exit(result)
}
