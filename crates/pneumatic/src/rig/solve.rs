//! Integration of the rig DAE with the project's BDF integrator (crates/dae).

use pneumetro_dae::{Bdf, SolverError, SolverOptions, SolverStats, Tolerance};

use super::system::{RigSystem, RigWorkspace};

/// Why a rig run failed.
#[derive(Debug, thiserror::Error)]
pub enum RigError {
    /// The description is invalid.
    #[error(transparent)]
    Build(#[from] crate::BuildError),
    /// The integrator stopped.
    #[error("{context}: integration failed: {source}")]
    Solver {
        /// What was being simulated.
        context: String,
        /// The solver's error.
        #[source]
        source: SolverError,
    },
    /// A model evaluation failed outside the integrator.
    #[error("{context}: {message}")]
    Model {
        /// What was being simulated.
        context: String,
        /// Message.
        message: String,
    },
    /// Writing results failed.
    #[error(transparent)]
    Output(#[from] pneumetro_output::OutputError),
    /// A command-line value is invalid.
    #[error("{0}")]
    Usage(String),
}

/// Integrator settings of rig runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveSettings {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance of each unknown as a fraction of its typical magnitude
    /// ([`RigSystem::unknown_scales`]).
    pub atol_fraction: f64,
    /// Largest step as a fraction of the excitation period (sine dwells).
    pub max_step_fraction_of_period: f64,
    /// Largest BDF order (1–5).
    pub max_order: usize,
    /// Largest BDF order when the circuit has a discretised pipe. BDF3–5 are not A-stable and
    /// the pipe's lightly damped acoustic modes make them step-limited: on the Table 2.1 sweep
    /// order 2 needs 2.5× less wall time than order 5 at the same tolerance.
    pub max_order_discretised: usize,
}

impl Default for SolveSettings {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol_fraction: 1e-6,
            max_step_fraction_of_period: 0.25,
            max_order: 5,
            max_order_discretised: 2,
        }
    }
}

/// A running integration of a rig, with a second workspace for outputs.
pub struct RigRun {
    /// The solver (owns the system).
    pub solver: Bdf<RigSystem>,
    /// Workspace used to evaluate outputs at output times.
    pub output_ws: RigWorkspace,
    context: String,
}

impl RigRun {
    /// Starts `system` at t = 0 from rest; `h_max` bounds the step [s].
    pub fn start(
        system: RigSystem,
        settings: &SolveSettings,
        h_max: f64,
        context: &str,
    ) -> Result<Self, RigError> {
        let mut ws = pneumetro_dae::Dae::workspace(&system);
        let (y0, yp0) = system.initial_state(&mut ws).map_err(|e| RigError::Model {
            context: context.into(),
            message: e.to_string(),
        })?;
        let scales = system.unknown_scales(&y0);
        let atol: Vec<f64> = scales.iter().map(|s| settings.atol_fraction * s).collect();
        let mut options =
            SolverOptions::with_tolerances(settings.rtol, Tolerance::PerComponent(atol));
        options.h_max = h_max;
        let waves = system.circuit().is_some_and(|c| c.has_discretised_pipe());
        options.max_order = if waves {
            settings.max_order_discretised
        } else {
            settings.max_order
        };
        let wrap = |source| RigError::Solver {
            context: context.into(),
            source,
        };
        let mut solver = Bdf::new(system, options).map_err(wrap)?;
        solver.init(0.0, &y0, &yp0).map_err(wrap)?;
        // The integrator created its own workspace: give it the modes of the initial state.
        *solver.workspace_mut() = ws.clone();
        Ok(Self {
            solver,
            output_ws: ws,
            context: context.into(),
        })
    }

    /// Integrates to `t` [s] (dense output).
    pub fn advance_to(&mut self, t: f64) -> Result<(), RigError> {
        self.solver.solve_to(t).map_err(|source| RigError::Solver {
            context: self.context.clone(),
            source,
        })?;
        Ok(())
    }

    /// Rig outputs at the current output time into `out` (length [`super::OUTPUTS`]).
    pub fn outputs(&mut self, out: &mut [f64]) -> Result<(), RigError> {
        let RigRun {
            solver,
            output_ws,
            context,
        } = self;
        // Valve modes follow the integrator's (they change at events).
        output_ws.clone_from(solver.workspace());
        solver
            .dae()
            .outputs(solver.t(), solver.y(), output_ws, out)
            .map_err(|e| RigError::Model {
                context: context.clone(),
                message: e.to_string(),
            })
    }

    /// The workspace of the last [`RigRun::outputs`] call (modes and flows at the output time).
    pub fn output_workspace(&mut self) -> &mut RigWorkspace {
        &mut self.output_ws
    }

    /// Work counters.
    pub fn stats(&self) -> SolverStats {
        self.solver.stats()
    }
}
