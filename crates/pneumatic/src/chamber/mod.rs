//! Pneumatic chambers (thesis §2.4): bellows, tanks and cylinder chambers.
//!
//! A chamber owns the states M (air mass, kg) and U = M c_v T (internal energy, J), plus the
//! wall temperature T_w with the lumped wall model. Its balances are
//! - mass, Eq. 2.10: dM/dt = Σ qᵢ;
//! - energy of an open system, Eq. 2.11 written for U: dU/dt = Σ qᵢhᵢ − dQ/dt − p dV/dt,
//!   with dV/dt = (dV/dz) ż (Eq. 2.12) and hᵢ = c_p Tᵢ;
//! - ideal gas, Eq. 2.15: p = M R T/V = (γ − 1) U/V, T = U/(M c_v).
//!
//! Writing Eq. 2.11 for U instead of T is algebraically identical (dU/dt = c_v(T dM/dt +
//! M dT/dt)) and makes mass and energy linear invariants of the discretised circuit, so a closed
//! circuit conserves its air mass to round-off.

pub mod balance;
pub mod geometry;
pub mod heat_transfer;

pub use geometry::{AreaLaw, ChamberGeometry, VolumeLaw};
pub use heat_transfer::HeatTransfer;
