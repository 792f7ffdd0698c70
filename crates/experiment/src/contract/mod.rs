//! The experiment contract: what every experiment (ΔQ/Q, curve, loading, comfort, leak,
//! compare, the rig tests, frequency response, modes, …) is made of.
//!
//! - [`Parameters`]: a typed struct, each field declared once with its unit, range, default and
//!   description (a [`ParameterSpec`](crate::ParameterSpec)); the same declaration feeds
//!   `pneumetro run --list`, batch-file checking and the library's setters by name
//!   (see the [`parameters!`](crate::parameters) macro).
//! - [`ExperimentInput`]: what the experiment reads besides its parameters (a vehicle file, a
//!   rig file, or nothing).
//! - [`Experiment::prepare`]: set-up from the input and the parameters (model, static
//!   equilibrium, channels) into a [`Prepared`] problem.
//! - [`Channels`]: the named channels with their SI units, handed out as [`Channel`] handles; the
//!   columns of the time history and the MCAP log, and the names a script reads.
//! - [`Prepared::run`]: integrates into a [`Sink`] (one row per sample, in channel order) and
//!   returns the typed [`Outcome`], whose [`Outcome::summary`] becomes `summary.json` and whose
//!   [`Outcome::artefacts`] are the experiment's own tables, plots and reports.
//!
//! The runner ([`crate::runner`]) turns an experiment, its input and parameters into files
//! (log, time history, plots, artefacts, summary) or into an in-memory [`Recording`]; it is
//! written once for every experiment.

mod artefact;
mod channels;
mod error;
mod experiment;
mod input;
mod parameters;
mod sink;

pub use artefact::{Artefact, ChannelPlot, Plot, Table, TableCell};
pub use channels::{Channel, Channels};
pub use error::ExperimentError;
pub use experiment::{Experiment, Failure, Outcome, Prepared, Run};
pub use input::{ExperimentInput, InputKind, NoInput, RigInput, VehicleInput};
pub use parameters::{Choice, ParamField, Parameters};
pub use sink::{NullSink, Recording, Sink};
