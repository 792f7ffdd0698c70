//! `pneumetro rig`: the air-spring rig (thesis chapters 2–3). Argument parsing only; the logic is
//! `pneumetro_pneumatic::rig::command`.

use crate::cli::common::{CliError, Global};
use pneumetro_pneumatic::flow::enthalpy::EntryTemperature;
use pneumetro_pneumatic::rig::{self, RigCommand, RigError};
use std::path::PathBuf;

/// Air-spring rig tests: sine dwells (dynamic stiffness), steps, quasi-static cycles
#[derive(clap::Args)]
#[command(
    long_about = "Air-spring rig tests on a bellows–pipe–tank rig (thesis chapters 2 and 3).

Inputs:
  RIG                     rig TOML file (e.g. vehicles/rigs/thesis_ch2_benchmark.toml)
  --test sine|step|quasi-static
  --model MODEL[,MODEL]   equivalent-mechanical, oscillating-mass, incompressible-differential,
                          incompressible-algebraic, iso6358, fanno-algebraic, fanno-differential,
                          discretised, or all
  --amplitude-m A[,A]     imposed displacement amplitude, m (step: final displacement, signed)
  --heat-transfer-w-per-k H   equivalent heat-transfer coefficient h_eq of both chambers, W/K
  --frequencies F         Hz: a comma-separated list, or START:STOP:COUNT log-spaced
  --line NAME             line configuration of the rig file (e.g. long, short of the chapter-3 bench)
Outputs (in --out DIR): dynamic_stiffness.csv (model, amplitude_m, frequency_hz,
kdyn_n_per_m, phase_deg, damping_coefficient), with K_dyn and the phase from the first harmonic
of the steady periods and the damping coefficient D_z in N·s/m from the area of the force–
displacement ellipse (thesis Fig. 2.2); dwell_details.csv (convergence, simulated and wall time,
integrator work) and SVG plots of K_dyn, phase and damping vs frequency; time histories (CSV,
SVG) for step and quasi-static tests."
)]
pub struct Args {
    /// Rig TOML file
    rig: PathBuf,
    /// Test: sine, step or quasi-static
    #[arg(long, value_name = "TEST")]
    test: String,
    /// Model name(s), comma-separated, or `all`
    #[arg(long, value_name = "MODEL")]
    model: Option<String>,
    /// Displacement amplitude(s), m, comma-separated
    #[arg(long, value_name = "A", allow_hyphen_values = true)]
    amplitude_m: Option<String>,
    /// Heat-transfer coefficient h_eq of both chambers, W/K (replaces the rig file's)
    #[arg(long, value_name = "H")]
    heat_transfer_w_per_k: Option<f64>,
    /// Frequencies, Hz: list or START:STOP:COUNT (log-spaced)
    #[arg(long, value_name = "F")]
    frequencies: Option<String>,
    /// Line configuration of the rig
    #[arg(long, value_name = "NAME")]
    line: Option<String>,
    /// Temperature of air entering a chamber: upstream, receiver or ambient (thesis §2.5.1)
    #[arg(long, value_name = "HYPOTHESIS")]
    entry_temperature: Option<String>,
    /// Cells of the discretised pipe
    #[arg(long, value_name = "N")]
    cells: Option<usize>,
    /// Step / quasi-static: simulated duration, s
    #[arg(long, value_name = "S")]
    duration_s: Option<f64>,
    /// Quasi-static: mean ramp speed, m/s
    #[arg(long, value_name = "V", default_value_t = 2e-4)]
    speed_m_per_s: f64,
    /// Quasi-static: hold at each end, s
    #[arg(long, value_name = "S", default_value_t = 100.0)]
    hold_s: f64,
    /// Relative tolerance of the integrator
    #[arg(long, value_name = "RTOL", default_value_t = 1e-6)]
    rtol: f64,
    /// Output directory
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

fn cli_error(e: RigError) -> CliError {
    if e.is_bad_input() {
        CliError::BadInput(e.to_string())
    } else {
        CliError::Failed(e.to_string())
    }
}

/// Runs the subcommand.
pub fn run(args: Args, g: &Global) -> Result<(), CliError> {
    let test = args.test.parse().map_err(cli_error)?;
    let models = rig::parse_models(args.model.as_deref().ok_or_else(|| {
        CliError::BadInput("--model is required (a model name, a list, or all)".into())
    })?)
    .map_err(cli_error)?;
    let amplitudes = rig::parse_amplitudes(
        args.amplitude_m
            .as_deref()
            .ok_or_else(|| CliError::BadInput("--amplitude-m is required".into()))?,
    )
    .map_err(cli_error)?;
    let mut cmd = RigCommand::new(args.rig, test, models, amplitudes, args.out);
    cmd.heat_transfer_w_per_k = args.heat_transfer_w_per_k;
    if let Some(f) = &args.frequencies {
        cmd.frequencies_hz = rig::parse_frequencies(f).map_err(cli_error)?;
    }
    cmd.line = args.line;
    cmd.entry_temperature = match args.entry_temperature.as_deref() {
        None => None,
        Some("upstream") => Some(EntryTemperature::Upstream),
        Some("receiver") => Some(EntryTemperature::Receiver),
        Some("ambient") => Some(EntryTemperature::Ambient),
        Some(other) => {
            return Err(CliError::BadInput(format!(
                "--entry-temperature `{other}`: expected upstream, receiver or ambient"
            )));
        }
    };
    cmd.cells = args.cells;
    cmd.duration_s = args.duration_s;
    cmd.speed_m_per_s = args.speed_m_per_s;
    cmd.hold_s = args.hold_s;
    if !(args.rtol > 0.0 && args.rtol < 1.0) {
        return Err(CliError::BadInput(format!(
            "--rtol {}: must be in (0, 1)",
            args.rtol
        )));
    }
    cmd.solve.rtol = args.rtol;
    cmd.solve.atol_fraction = args.rtol;
    let quiet = g.quiet;
    let report = rig::run(&cmd, &mut |line| {
        if !quiet {
            eprintln!("{line}");
        }
    })
    .map_err(cli_error)?;
    if !quiet {
        eprintln!(
            "{:.1} s simulated in {:.2} s ({:.0}× real time)",
            report.simulated_s,
            report.wall_s,
            report.simulated_s / report.wall_s.max(1e-9)
        );
    }
    for f in &report.files {
        println!("{}", f.display());
    }
    Ok(())
}
