//! pneumetro-pneumatic: the pneumatic circuits of railway air-spring suspensions (Docquier,
//! chapters 2–3) as residual rows of one DAE, and the air-spring rig of chapter 2–3.
//!
//! - [`gas`], [`chamber`], [`flow`]: the physics of each component, one concept per file, each
//!   documented with its thesis equation.
//! - [`circuit`]: circuits described in TOML, validated and compiled into an immutable
//!   [`Circuit`] with its workspace; the contract with the vehicle assembly is documented there.
//! - [`hydraulic`]: the oil side of the hydraulic H2 system (§4.5.1) as a block of a circuit;
//!   [`h2`]: the H2 roll stiffness of Eqs. 4.3–4.4.
//! - [`mechanical`]: the reference mechanical models 1 and 2 of §2.3.
//! - [`rig`]: the air-spring rig (sine dwells, steps, quasi-static tests) and the `rig`
//!   subcommand's logic.
//!
//! Units are SI throughout; pressures are absolute unless a name says `gauge`.

pub mod chamber;
pub mod circuit;
pub mod error;
pub mod flow;
pub mod gas;
pub mod h2;
pub mod hydraulic;
pub mod mechanical;
pub mod regularise;
pub mod rig;
pub mod table;

pub use circuit::{Circuit, CircuitWorkspace};
pub use error::BuildError;
