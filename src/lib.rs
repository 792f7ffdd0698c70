//! pneumetro: a monolithic simulator of metro railway cars with pneumatic (air-spring)
//! secondary suspensions.
//!
//! The carbody, bogie frames, anti-roll bar and wheelsets (relative-coordinate multibody), the
//! wheel/rail contact and every pneumatic state of the suspension circuit form one
//! differential-algebraic system (Docquier, Eq. 1.3), integrated by an implicit BDF.
//!
//! This crate is the library facade over the workspace crates and the `pneumetro` binary.

pub use pneumetro_comfort as comfort;
pub use pneumetro_experiment as experiment;
pub use pneumetro_identify as identify;
pub use pneumetro_output as output;
pub use pneumetro_pneumatic as pneumatic;
pub use pneumetro_vehicle as vehicle;
