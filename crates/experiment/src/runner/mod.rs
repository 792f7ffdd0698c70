//! The runner: one experiment, its input and parameters into a run directory — the MCAP log,
//! the time history, the channel plots, the outcome's artefacts and `summary.json` (the
//! directory itself, with `config.json`, `status.json` and `done.json`, is
//! [`crate::batch::execute_into`]'s). Written once for every experiment; the command line, the
//! batch runner and the library all go through it.

mod artefacts;
mod files;

pub use artefacts::write_artefacts;
pub use files::RunFiles;

use crate::batch::{RunRecord, execute_with};
use crate::contract::{Experiment, ExperimentInput, Outcome, Parameters, Prepared};
use crate::error::RunError;
use crate::params::ParameterSpec;
use crate::registry::{ScenarioRunner, VehicleUse};
use crate::run::{OutputDir, ResolvedRun};
use pneumetro_output::{OutputError, SolverTotals, Summary};
use std::path::Path;

/// Topic under which the log groups an experiment's channels.
pub const LOG_TOPIC: &str = "/car";

/// Runs `experiment` on `input` with `params` into `out` (the files of `run`, whose
/// configuration names the same input and parameters) and returns its summary. A failure keeps
/// the files written so far, the log finished with the failure's status, and carries the
/// summary of what was computed until then.
pub fn write_run<E: Experiment>(
    experiment: &E,
    input: &E::Input,
    params: &E::Params,
    run: &ResolvedRun,
    out: &OutputDir,
) -> Result<Summary, RunError> {
    params.check()?;
    let prepared = experiment.prepare(input, params)?;
    let mut files = RunFiles::create(
        run,
        out,
        LOG_TOPIC,
        E::TITLE,
        prepared.channels(),
        prepared.time_history(),
        prepared.plots(),
    )?;
    match prepared.run(&mut files) {
        Ok(outcome) => {
            files.finish()?;
            write_artefacts(out, &outcome.artefacts())?;
            Ok(outcome.summary())
        }
        Err(failure) => {
            let t = failure.error.time_reached_s();
            let err = RunError::from(failure.error);
            files.fail(&err.status());
            let mut partial = failure.partial.map(|o| o.summary()).unwrap_or_default();
            if partial.solver().is_none() {
                partial.set_solver(SolverTotals {
                    simulated_time_s: t,
                    ..Default::default()
                });
            }
            Err(err.with_partial_summary(partial))
        }
    }
}

/// Runs `experiment` into the run directory `dir` with the files `pneumetro run` writes
/// (`config.json`, the experiment's files, `summary.json`, `status.json`, `done.json`; the
/// directory is replaced), under the configuration hash the command line gives the same run.
pub fn write_to<E: Experiment>(
    experiment: &E,
    input: &E::Input,
    params: &E::Params,
    dir: &Path,
) -> Result<RunRecord, OutputError> {
    let run = ResolvedRun::new(0, "", E::NAME, input.file().cloned(), params.values());
    execute_with(&run, dir, &|run, out| {
        write_run(experiment, input, params, run, out)
    })
}

/// An [`Experiment`] as the registry and the batch runner see it: parameters by name, input
/// by file.
pub struct Registered<E>(pub E);

impl<E: Experiment> ScenarioRunner for Registered<E> {
    fn name(&self) -> &'static str {
        E::NAME
    }
    fn description(&self) -> &'static str {
        E::DESCRIPTION
    }
    fn vehicle(&self) -> VehicleUse {
        match <E::Input as ExperimentInput>::KIND {
            crate::contract::InputKind::None => VehicleUse::None,
            _ => VehicleUse::Required,
        }
    }
    fn parameters(&self) -> Vec<ParameterSpec> {
        E::Params::specs()
    }
    fn run(&self, run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError> {
        let input = E::Input::read(run.vehicle.as_ref())?;
        let params = E::Params::from_values(&run.parameters)?;
        write_run(&self.0, &input, &params, run, out)
    }
}
