//! pneumetro-experiment: the scenarios a user runs and the batch runner around them.
//!
//! A scenario implements [`ScenarioRunner`] (resolved configuration in, files in its output
//! directory and a [`Summary`](pneumetro_output::Summary) out) and is added to the
//! [`Registry`]. Everything else — batch files, sweeps, run hashes, resume, parallel runs,
//! shards, merging, progress — is the runner's job ([`batch`]).
//!
//! A physics scenario in outline (register it in [`Registry::builtin`], which replaces the
//! planned entry of the same name):
//!
//! ```
//! use pneumetro_output::log::{ChannelSpec, LogSchema};
//! use pneumetro_output::{RunStatus, SolverTotals, Summary};
//! use pneumetro_experiment::params::known;
//! use pneumetro_experiment::{
//!     OutputDir, ParamDefault, ParameterSpec, Registry, ResolvedRun, RunError, ScenarioRunner,
//! };
//!
//! struct Curve;
//!
//! impl ScenarioRunner for Curve {
//!     fn name(&self) -> &'static str {
//!         "curve"
//!     }
//!     fn description(&self) -> &'static str {
//!         "curve negotiation at constant speed (thesis §4.2.2)"
//!     }
//!     fn parameters(&self) -> Vec<ParameterSpec> {
//!         vec![
//!             known::SPEED_M_PER_S.with_default(ParamDefault::Number(10.0)),
//!             known::HEAT_TRANSFER_W_PER_K.with_default(ParamDefault::Number(0.0)),
//!         ]
//!     }
//!     fn run(&self, run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError> {
//!         let _speed_m_per_s = run.number("speed_m_per_s")?;
//!         let _vehicle = run.vehicle_file()?; // path and SHA-256 of the vehicle TOML
//!         let mut schema = LogSchema::new();
//!         let carbody = schema.add_channel(
//!             ChannelSpec::new("/carbody", "carbody motion").field("roll_rad", "rad", "roll angle"),
//!         )?;
//!         let _solver = schema.add_solver_stats()?;
//!         let mut log = run.create_log(out, &schema)?; // out/log.mcap, run metadata, vehicle
//!         for i in 0..=600 {
//!             let t = i as f64 * 0.1;
//!             log.log(t, carbody, &[0.01 * (t / 60.0)])?;
//!             // On a solver failure: finish the log with the failure status, then
//!             // return Err(RunError::solver(message, t, smallest_step_s, worst_variables)
//!             //     .with_partial_summary(summary_so_far));
//!         }
//!         log.finish_with_status(&RunStatus::Ok)?;
//!         let mut s = Summary::new();
//!         s.set("roll_angle_max_rad", 0.01);
//!         s.set_solver(SolverTotals {
//!             simulated_time_s: 60.0,
//!             ..Default::default()
//!         });
//!         Ok(s)
//!     }
//! }
//!
//! let mut registry = Registry::builtin();
//! registry.register(Curve);
//! assert!(registry.get("curve").is_some());
//! ```
//!
//! [`experiments::synthetic`] is a small deterministic scenario (a chain of masses integrated with RK4) that
//! exercises the whole pipeline without any vehicle physics; `pneumetro perf` uses it as a
//! benchmark until the physics scenarios register theirs.

pub mod batch;
pub mod contract;
mod error;
pub mod experiments;
pub mod params;
pub mod perf;
mod registry;
mod run;
pub mod runner;
pub mod solver;
mod toml_input;

pub use error::{InputError, RunError};
pub use params::{InputFile, ParamDefault, ParamKind, ParamValue, ParameterSpec, RawValue};
pub use registry::{
    Benchmark, DefaultStudy, FnScenario, Lookup, Registry, RunFn, ScenarioRunner, VehicleUse,
};
pub use run::{CONFIG_FORMAT, OutputDir, ResolvedRun, input_file, sha256_hex};
pub use toml_input::{line_col, parse as parse_toml, read as read_toml};
