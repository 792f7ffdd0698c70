//! The hydraulic system of the Kinetic H2 suspension adapted to the metro (thesis §4.5.1,
//! Fig. 4.29, Table 4.6), as a block of the circuit's unknowns:
//!
//! - [`fluid`]: the oil, ρ(p) with a constant bulk modulus;
//! - [`oil_chamber`]: oil chambers, rigid or on a piston (double-acting cylinders are two of them
//!   on one stroke), unknown: the oil mass;
//! - [`accumulator`]: gas-charged accumulators with adiabatic gas, unknown: the gas volume;
//! - [`line`]: incompressible lines with inertia and losses (Eq. 2.16 for oil), unknown: the
//!   mass flow;
//! - [`junction`]: nodes without volume whose pressure is an index-1 algebraic unknown fixed by
//!   the conservation of the line flows;
//! - [`spec`], [`network`]: the `[hydraulic]` schema of a circuit file and the compiled system.
//!
//! Moving oil chambers are force ports of the circuit, like bellows: the mechanics hands over
//! their stroke z (positive in extension) and receives F = A_s (p − p_a).

pub mod accumulator;
pub(crate) mod compile;
pub mod fluid;
pub mod junction;
pub mod line;
pub mod network;
pub mod oil_chamber;
pub mod spec;

pub use compile::{BULK_MODULUS_RANGE_PA, cylinder_chamber_names};
pub use network::{HydraulicNetwork, HydraulicNode};
