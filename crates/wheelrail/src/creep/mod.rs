//! Tangential contact: creep force laws (docs/wheel-rail.md#creep-laws), selectable per vehicle.
//!
//! Conventions (Kalker): x rolling direction, y lateral in the contact plane, z the contact
//! normal pointing into the wheel, (x, y, z) right-handed. Creepages are the rigid slip of the
//! wheel relative to the rail divided by the rolling speed: ξ = Δv_x/V, η = Δv_y/V,
//! φ = Δω_z/V (1/m). Forces and moment are those on the wheel; they oppose the slip.

mod fastsim;
mod linear;
mod polach;
mod she;

pub use fastsim::{Fastsim, TractionBound};

use crate::KalkerCoefficients;

/// One tangential contact problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CreepInput {
    /// Semi-axis in the rolling direction (m).
    pub a_m: f64,
    /// Lateral semi-axis (m).
    pub b_m: f64,
    /// Normal force (N), ≥ 0.
    pub normal_force_n: f64,
    /// Longitudinal creepage ξ (−).
    pub xi: f64,
    /// Lateral creepage η (−).
    pub eta: f64,
    /// Spin creepage φ (1/m).
    pub spin_per_m: f64,
    /// Coefficient of friction μ.
    pub friction: f64,
    /// Combined shear modulus G (Pa).
    pub shear_modulus_pa: f64,
    /// Kalker coefficients at this a/b and ν.
    pub kalker: KalkerCoefficients,
}

/// Tangential forces on the wheel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CreepForces {
    /// Longitudinal force F_x (N).
    pub fx_n: f64,
    /// Lateral force F_y (N).
    pub fy_n: f64,
    /// Spin moment M_z about the contact normal (N m).
    pub mz_nm: f64,
}

/// A creep force law.
#[derive(Clone, Debug)]
pub enum CreepLaw {
    /// Kalker's linear theory (no saturation).
    KalkerLinear,
    /// Kalker's simplified theory (FASTSIM) with three flexibilities.
    Fastsim(Fastsim),
    /// Polach (1999/2000), with the linear spin moment scaled by the saturation of the force.
    Polach,
    /// Shen, Hedrick and Elkins (1983): linear forces saturated by a cubic; optionally the spin
    /// moment scaled by the same factor.
    ShenHedrickElkins {
        /// Scale M_z with the force saturation (otherwise M_z stays linear).
        scale_spin_moment: bool,
    },
}

impl CreepLaw {
    /// Forces on the wheel for one contact. Does not allocate.
    pub fn forces(&self, input: &CreepInput) -> CreepForces {
        if input.normal_force_n <= 0.0 || input.a_m <= 0.0 || input.b_m <= 0.0 {
            return CreepForces::default();
        }
        match self {
            CreepLaw::KalkerLinear => linear::kalker_linear(input),
            CreepLaw::Fastsim(f) => f.forces(input),
            CreepLaw::Polach => polach::polach(input),
            CreepLaw::ShenHedrickElkins { scale_spin_moment } => {
                she::she(input, *scale_spin_moment)
            }
        }
    }

    /// Name for logs and reports.
    pub fn name(&self) -> &'static str {
        match self {
            CreepLaw::KalkerLinear => "kalker_linear",
            CreepLaw::Fastsim(_) => "fastsim",
            CreepLaw::Polach => "polach",
            CreepLaw::ShenHedrickElkins { .. } => "shen_hedrick_elkins",
        }
    }
}
