//! The traits every experiment implements.

use super::{
    Artefact, Channel, ChannelPlot, Channels, ExperimentError, ExperimentInput, Parameters,
};
use super::{Recording, Sink};
use pneumetro_output::Summary;

/// An experiment: a typed unit that sets a problem up from its input and parameters, runs it
/// into a sink and returns a typed outcome.
///
/// ```
/// use pneumetro_experiment::contract::{Experiment, Parameters, VehicleInput};
/// use pneumetro_experiment::experiments::dqq::{Dqq, DqqParams};
///
/// let car = VehicleInput::load("../../vehicles/metro_reference.toml").unwrap();
/// let mut params = DqqParams::default();
/// params.set("t_end_s", 1.0).unwrap().set("valves", "none").unwrap();
/// let run = Dqq.run(&car, &params).unwrap();
/// // the rail has not moved yet: the wheel loads are those of the equilibrium
/// assert!(run.metric("dqq_max").unwrap() < 1e-3);
/// assert_eq!(run.recording.times().last(), Some(&1.0));
/// assert!(run.channel("wheelset_front_1.right.q_n").is_some());
/// ```
pub trait Experiment: Send + Sync + 'static {
    /// What the experiment reads besides its parameters.
    type Input: ExperimentInput;
    /// Its parameters.
    type Params: Parameters;
    /// The set-up problem.
    type Prepared: Prepared<Outcome = Self::Outcome>;
    /// What a run returns.
    type Outcome: Outcome;

    /// Name on the command line and in batch files.
    const NAME: &'static str;
    /// One sentence: what it simulates, with the thesis section.
    const DESCRIPTION: &'static str;
    /// Short title of its log and plots.
    const TITLE: &'static str;

    /// Builds the problem (model, equilibrium, channels); bad parameters or input are refused
    /// here with a message naming the field and the allowed range.
    fn prepare(
        &self,
        input: &Self::Input,
        params: &Self::Params,
    ) -> Result<Self::Prepared, ExperimentError>;

    /// Prepares and runs in memory: every sample is kept in the returned [`Recording`].
    fn run(
        &self,
        input: &Self::Input,
        params: &Self::Params,
    ) -> Result<Run<Self::Outcome>, Failure<Self::Outcome>> {
        params.check().map_err(ExperimentError::Input)?;
        let prepared = self.prepare(input, params)?;
        let mut recording = Recording::new(prepared.channels().clone());
        let outcome = prepared.run(&mut recording)?;
        Ok(Run { outcome, recording })
    }

    /// Prepares and runs into the run directory `dir`, writing what `pneumetro run` writes
    /// (see [`crate::runner::write_to`]); returns the status and summary of the run.
    fn write_to(
        &self,
        input: &Self::Input,
        params: &Self::Params,
        dir: &std::path::Path,
    ) -> Result<crate::batch::RunRecord, pneumetro_output::OutputError>
    where
        Self: Sized,
    {
        crate::runner::write_to(self, input, params, dir)
    }
}

/// A run kept in memory: its outcome and every sample.
#[derive(Clone, Debug)]
pub struct Run<O> {
    /// The typed outcome.
    pub outcome: O,
    /// The samples of every channel.
    pub recording: Recording,
}

impl<O: Outcome> Run<O> {
    /// The metric `name` of the summary, if it is a number.
    pub fn metric(&self, name: &str) -> Option<f64> {
        self.outcome.summary().number(name)
    }

    /// The history of channel `name`, one value per sample.
    pub fn channel(&self, name: &str) -> Option<Vec<f64>> {
        self.recording.channel(name)
    }
}

/// A set-up problem, ready to run.
pub trait Prepared {
    /// What a run returns.
    type Outcome: Outcome;

    /// The channels of every sample row.
    fn channels(&self) -> &Channels;

    /// The channels of `time_history.csv` (the log holds every channel); all by default.
    fn time_history(&self) -> Vec<Channel> {
        self.channels().all()
    }

    /// Plots of channels against time, drawn from the samples when the run ends.
    fn plots(&self) -> Vec<ChannelPlot> {
        Vec::new()
    }

    /// Integrates, sending every sample to `sink` as soon as it is computed (so a failed run
    /// keeps what came before the failure).
    fn run(&self, sink: &mut dyn Sink) -> Result<Self::Outcome, Failure<Self::Outcome>>;
}

/// What a run returns.
pub trait Outcome {
    /// Named metrics (names carry their SI unit) and solver totals: `summary.json`.
    fn summary(&self) -> Summary;

    /// The experiment's own files beyond the time history, the log and the channel plots.
    fn artefacts(&self) -> Vec<Artefact> {
        Vec::new()
    }
}

/// A run that did not complete: why, and what it had computed until then.
#[derive(Debug)]
pub struct Failure<O> {
    /// Why.
    pub error: ExperimentError,
    /// The outcome of the samples computed before the failure, if the experiment keeps one.
    pub partial: Option<O>,
}

impl<O> Failure<O> {
    /// A failure with a partial outcome.
    pub fn with_partial(error: ExperimentError, partial: O) -> Self {
        Self {
            error,
            partial: Some(partial),
        }
    }
}

impl<O> From<ExperimentError> for Failure<O> {
    fn from(error: ExperimentError) -> Self {
        Self {
            error,
            partial: None,
        }
    }
}

macro_rules! failure_from {
    ($($t:ty),*) => {$(
        impl<O> From<$t> for Failure<O> {
            fn from(e: $t) -> Self {
                ExperimentError::from(e).into()
            }
        }
    )*};
}
failure_from!(
    pneumetro_vehicle::VehicleError,
    pneumetro_vehicle::equilibrium::EquilibriumError,
    crate::InputError
);

impl<O> std::fmt::Display for Failure<O> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.error.fmt(f)
    }
}

impl<O: std::fmt::Debug> std::error::Error for Failure<O> {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.error)
    }
}
