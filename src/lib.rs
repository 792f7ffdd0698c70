//! pneumetro: a monolithic simulator of metro railway cars with pneumatic (air-spring)
//! secondary suspensions. The carbody, bogie frames, anti-roll bar and wheelsets
//! (relative-coordinate multibody), the wheel/rail contact and every pneumatic state of the
//! suspension circuit form one differential-algebraic system (Docquier, Eq. 1.3), integrated by
//! an implicit BDF.
//!
//! This crate is the library behind the `pneumetro` command line. Load a vehicle, choose an
//! experiment, set its parameters (typed fields or by name, checked against their ranges), run
//! it, read its metrics and channels by name, and, if you want, write the same run directory as
//! `pneumetro run`:
//!
//! ```
//! use pneumetro::experiments::{Dqq, DqqParams, ValveSet};
//! use pneumetro::{Experiment, Parameters, Vehicle};
//!
//! let car = Vehicle::load("vehicles/metro_reference.toml")?;
//! // the thesis test (50 mm lift from 5 s to 10 s) without valves
//! let mut params = DqqParams {
//!     valves: ValveSet::None,
//!     ..Default::default()
//! };
//! params.set("t_end_s", 12.0)?.set("heat_transfer_w_per_k", 10.0)?;
//! let run = Dqq.run(&car, &params)?;
//! let dqq_max = run.metric("dqq_max").unwrap();
//! assert!(dqq_max > 0.05 && dqq_max < 0.6, "ΔQ/Q max {dqq_max}");
//! let q = run.channel("wheelset_front_1.right.q_n").unwrap(); // N, one value per sample
//! assert_eq!(q.len(), run.recording.len());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! [`experiments`] lists what can be run; [`run_named`] runs one by name with parameters as
//! the command line takes them. Each experiment's parameters, units, ranges and defaults are
//! those of `pneumetro run --list`.

use std::path::Path;

pub use pneumetro_experiment::batch::RunRecord;
pub use pneumetro_experiment::contract::{
    Channel, Channels, Experiment, ExperimentError, Failure, NoInput, Outcome, Parameters,
    Prepared, Recording, RigInput as Rig, Run, Sink, VehicleInput as Vehicle,
};
pub use pneumetro_experiment::solver::SolverSettings;
pub use pneumetro_experiment::{InputError, RawValue, Registry, RunError};
pub use pneumetro_output::Summary;

/// The experiments of this build, with their typed parameters.
pub mod experiments {
    pub use pneumetro_experiment::experiments::dqq::{Dqq, DqqParams, RigRamp, ValveSet};
    pub use pneumetro_experiment::experiments::leak::failure_cases::Failure as LeakFailure;
    pub use pneumetro_experiment::experiments::leak::{Leak, LeakOutcome, LeakParams};
    pub use pneumetro_experiment::experiments::loading::{Loading, LoadingParams};
}

/// The workspace crates, for what the facade does not re-export.
pub mod crates {
    pub use pneumetro_comfort as comfort;
    pub use pneumetro_experiment as experiment;
    pub use pneumetro_identify as identify;
    pub use pneumetro_output as output;
    pub use pneumetro_pneumatic as pneumatic;
    pub use pneumetro_vehicle as vehicle;
}

/// Every experiment of this build, by name.
pub fn registry() -> Registry {
    Registry::builtin()
}

/// Runs the experiment `name` on the vehicle (or rig) file `input` into the run directory
/// `dir`, with `parameters` by name as `pneumetro run NAME --set NAME=VALUE` takes them
/// (the others keep their defaults). Bad input is an `Err`; a simulation that fails returns
/// its record, with the failure in `status` and what it computed in `summary`.
pub fn run_named(
    name: &str,
    input: Option<&Path>,
    parameters: &[(&str, RawValue)],
    dir: &Path,
) -> Result<RunRecord, RunError> {
    use pneumetro_experiment::batch::{CliValue, execute_into, plan_single};
    let registry = registry();
    let values: Vec<CliValue> = parameters
        .iter()
        .map(|(n, v)| CliValue {
            option: format!("{n} = {}", v.shown()),
            name: n.to_string(),
            raw: v.clone(),
        })
        .collect();
    let run = plan_single(&registry, name, input, &values)?;
    let record = execute_into(&registry, &run, dir)?;
    if record.bad_input {
        let why = record.status.reason().unwrap_or("bad input").to_string();
        return Err(RunError::Input(InputError::invalid(None, name, why)));
    }
    Ok(record)
}
