//! The rig model: the bellows–tank bench of the thesis (chapter 2) as an ODE with imposed
//! displacement, its load-cell force, and the library extensions as parameters with null values.

pub mod air;
pub mod force;
pub mod integrator;
pub mod parameters;
pub mod pneumatic_rig;
pub mod predict;
pub mod rig;

pub use parameters::{RigParameters, WallParams};
pub use rig::{
    Excitation, GasTrajectory, LineGeometry, Numerics, RigSetup, SimError, simulate_gas,
};
