//! Why an experiment could not be set up or run.

use crate::{InputError, RunError};
use pneumetro_vehicle::VehicleError;
use pneumetro_vehicle::equilibrium::EquilibriumError;

/// Why an experiment could not be set up or run. Bad input (the vehicle file, a parameter) is
/// told apart from a failure of the simulation: the first exits the command line with 2, the
/// second with 1 and keeps what the run had written.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// The vehicle (or rig) description is invalid.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// A parameter, or a combination of parameters, is out of range.
    #[error("{0}")]
    Parameter(String),
    /// Bad input naming its file and field.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The static equilibrium did not converge.
    #[error(transparent)]
    Equilibrium(#[from] EquilibriumError),
    /// The integration failed at time `t`.
    #[error("integration failed at t = {t:.6} s: {message}")]
    Solver {
        /// Time reached, s.
        t: f64,
        /// Solver message.
        message: String,
    },
    /// The sink refused a sample (an output file could not be written).
    #[error("at t = {t:.6} s: {message}")]
    Sink {
        /// Time of the sample, s.
        t: f64,
        /// What the sink said.
        message: String,
    },
    /// Any other failure of the run.
    #[error("{0}")]
    Failed(String),
}

impl ExperimentError {
    /// A solver failure at `t`.
    pub fn solver(t: f64, message: impl ToString) -> Self {
        ExperimentError::Solver {
            t,
            message: message.to_string(),
        }
    }

    /// Simulated time reached when the failure happened, s (0 before the integration).
    pub fn time_reached_s(&self) -> f64 {
        match self {
            ExperimentError::Solver { t, .. } | ExperimentError::Sink { t, .. } => *t,
            _ => 0.0,
        }
    }

    /// Whether the input was refused (as opposed to a failure of the simulation).
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            ExperimentError::Vehicle(_) | ExperimentError::Parameter(_) | ExperimentError::Input(_)
        )
    }
}

impl From<ExperimentError> for RunError {
    fn from(e: ExperimentError) -> Self {
        match e {
            ExperimentError::Vehicle(v) => {
                RunError::Input(InputError::invalid(None, "vehicle", v.to_string()))
            }
            ExperimentError::Parameter(m) => {
                RunError::Input(InputError::invalid(None, "parameters", m))
            }
            ExperimentError::Input(i) => RunError::Input(i),
            ExperimentError::Solver { t, .. } | ExperimentError::Sink { t, .. } => {
                RunError::solver(e.to_string(), t, 0.0, Vec::new())
            }
            other => RunError::solver(other.to_string(), 0.0, 0.0, Vec::new()),
        }
    }
}
