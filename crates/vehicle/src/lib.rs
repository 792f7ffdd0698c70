//! pneumetro-vehicle: the metro car as one DAE (thesis chapter 4, Eq. 1.3).
//!
//! - [`spec`]: the vehicle TOML schema (bodies, joints, force elements, anti-roll bars, air
//!   springs, levers, sensors, wheelsets, pneumatic circuit).
//! - [`Vehicle::build`]: compiles a file into a multibody model with its ports.
//! - [`secondary`]: what drives the air-spring ports (the pneumatic circuit, or linear springs).
//! - [`VehicleDae`]: mechanics and secondary states in one residual.
//! - [`equilibrium`]: the static equilibrium every scenario starts from.
//! - [`modes`]: linearisation about equilibrium and eigenvalues.
//! - [`contact`]: how a wheel/rail contact model plugs in.
//! - [`cosim`]: the same car co-simulated (mechanics and pneumatics exchanging every 1 ms),
//!   for comparison with the monolithic DAE.

pub mod assembly;
pub mod build;
pub mod contact;
pub mod cosim;
pub mod equilibrium;
mod error;
pub mod frequency_response;
pub mod modes;
pub mod secondary;
pub mod spec;

pub use assembly::VehicleDae;
pub use build::{AirSpringPort, BuildOptions, LeverPort, ModelExtension, Sensor, Vehicle};
pub use error::VehicleError;
pub use spec::VehicleSpec;
