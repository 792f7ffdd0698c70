//! `pneumetro`, the command line. This file only parses the arguments and dispatches; each
//! subcommand lives in its own module of `cli/`.

mod cli;

use cli::{batch, common, frf, identify, merge, modes, perf, rig, run, synth};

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
    Run(run::Args),
    Batch(batch::Args),
    Merge(merge::Args),
    Rig(rig::Args),
    Modes(modes::Args),
    Frf(frf::Args),
    Identify(identify::Args),
    Synth(synth::Args),
    Perf(perf::Args),
}

fn main() -> ExitCode {
    // Usage errors print clap's message and exit with 2; --help and --version exit with 0.
    let cli = Cli::parse();
    let g = &cli.global;
    let result = match cli.command {
        Command::Run(a) => run::run(a, g),
        Command::Batch(a) => batch::run(a, g),
        Command::Merge(a) => merge::run(a, g),
        Command::Rig(a) => rig::run(a, g),
        Command::Modes(a) => modes::run(a, g),
        Command::Frf(a) => frf::run(a, g),
        Command::Identify(a) => identify::run(a, g),
        Command::Synth(a) => synth::run(a, g),
        Command::Perf(a) => perf::run(a, g),
    };
    common::exit(result)
}
