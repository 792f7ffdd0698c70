//! The secondary suspension system that drives the air-spring force ports: a block of DAE
//! unknowns with its rows, the bellows forces it returns to the mechanics, and the levers and
//! bellows kinematics it reads (thesis Fig. 4.6: z, ż and the lever L from the mechanics,
//! the force F back).

mod linear;
mod pneumatic;

pub use linear::LinearAirSprings;
pub use pneumatic::{PneumaticOptions, PneumaticSecondary, PneumaticWorkspace};

use pneumetro_dae::{EvalError, VarKind};

/// Kinematics handed to the secondary system at each evaluation, indexed like the vehicle's
/// air springs and levers.
#[derive(Clone, Copy, Debug)]
pub struct PortState<'a> {
    /// Bellows displacement z of each air spring (positive in extension, 0 at nominal height), m.
    pub z: &'a [f64],
    /// Rate ż, m/s.
    pub zdot: &'a [f64],
    /// Lever displacement of each lever (positive when crushed), m.
    pub lever: &'a [f64],
}

/// A column a secondary row may depend on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SecondaryColumn {
    /// Local unknown i of the block.
    Unknown(usize),
    /// Bellows displacement of air spring k.
    PortZ(usize),
    /// Bellows rate of air spring k.
    PortZdot(usize),
    /// Lever j.
    Lever(usize),
}

/// The condition fixing one free parameter of the static equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub enum EquilibriumCondition {
    /// The mean of these levers is zero (levelling valves at the centre of their dead band).
    LeversCentred(Vec<usize>),
    /// The mean bellows displacement of these air springs is zero (nominal height).
    PortsNominal(Vec<usize>),
}

/// One free parameter of the static equilibrium (e.g. the pressure of a bellows–tank group).
#[derive(Clone, Debug, PartialEq)]
pub struct EquilibriumParameter {
    /// Name with unit, e.g. `front_left.pressure_pa`.
    pub name: String,
    /// Typical magnitude (Newton scaling).
    pub scale: f64,
    /// Starting value.
    pub initial: f64,
    /// What fixes it.
    pub condition: EquilibriumCondition,
}

/// A secondary suspension system: unknowns, rows, port forces, events, equilibrium.
/// Differential rows must read r = y' − f (unit coefficient on y'), so that a consistent y' is
/// −r evaluated with y' = 0.
pub trait Secondary: Send + Sync {
    /// Mutable per-run data.
    type Workspace: Send;

    /// Number of unknowns of the block.
    fn n_unknowns(&self) -> usize;
    /// Kinds of the unknowns.
    fn var_kinds(&self) -> &[VarKind];
    /// Names of the unknowns (with units).
    fn unknown_names(&self) -> Vec<String>;
    /// A fresh workspace.
    fn workspace(&self) -> Self::Workspace;
    /// Bellows forces (N, positive pushing the plates apart), one per air spring.
    fn port_forces(
        &self,
        y: &[f64],
        ports: &PortState<'_>,
        ws: &mut Self::Workspace,
        forces: &mut [f64],
    ) -> Result<(), EvalError>;
    /// Residual rows of the block. Must not allocate.
    fn residual(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        ports: &PortState<'_>,
        ws: &mut Self::Workspace,
        r: &mut [f64],
    ) -> Result<(), EvalError>;
    /// Structural entries (local row, column) of the rows.
    fn pattern_entries(&self) -> Vec<(usize, SecondaryColumn)>;
    /// Structural entries (local row, local column) of d(rows)/dy': the rows are written
    /// r = y' − f for the differential unknowns (default: the diagonal of those) and hold no
    /// y' of the mechanics.
    fn derivative_entries(&self) -> Vec<(usize, usize)> {
        self.var_kinds()
            .iter()
            .enumerate()
            .filter(|(_, k)| k.is_differential())
            .map(|(i, _)| (i, i))
            .collect()
    }
    /// Local unknowns the force of air spring `port` depends on (besides its z).
    fn force_dependencies(&self, port: usize) -> Vec<usize>;
    /// Number of root functions.
    fn num_roots(&self) -> usize {
        0
    }
    /// Root functions.
    fn roots(&self, _y: &[f64], _ports: &PortState<'_>, _ws: &mut Self::Workspace, _g: &mut [f64]) {
    }
    /// What each root function is (length [`Secondary::num_roots`]).
    fn root_names(&self) -> Vec<String> {
        (0..self.num_roots())
            .map(|k| format!("secondary.g[{k}]"))
            .collect()
    }
    /// Whether every mode switch of [`Secondary::handle_roots`] leaves the residual
    /// continuous at the root (the switched term vanishes there), so that the integrator may
    /// keep its history across the event (`EventAction::ContinueSwitched`). Default `false`:
    /// a switch restarts the integrator.
    fn switches_are_continuous(&self) -> bool {
        false
    }
    /// Applies fired roots; returns whether a mode changed.
    fn handle_roots(&self, _fired: &[i8], _ws: &mut Self::Workspace) -> bool {
        false
    }
    /// Sets the discrete modes from the current state.
    fn update_modes(&self, _y: &[f64], _ports: &PortState<'_>, _ws: &mut Self::Workspace) {}
    /// Free parameters of the static equilibrium.
    fn equilibrium_parameters(&self) -> Vec<EquilibriumParameter>;
    /// Writes the block state for equilibrium parameters `p` at the port kinematics `ports`.
    fn equilibrium_state(
        &self,
        p: &[f64],
        ports: &PortState<'_>,
        ws: &mut Self::Workspace,
        y: &mut [f64],
    ) -> Result<(), EvalError>;
    /// Names of logged quantities (with units).
    fn log_names(&self) -> Vec<String> {
        Vec::new()
    }
    /// Logged quantities.
    fn log_values(
        &self,
        _y: &[f64],
        _ports: &PortState<'_>,
        _ws: &mut Self::Workspace,
        _out: &mut [f64],
    ) {
    }
}
