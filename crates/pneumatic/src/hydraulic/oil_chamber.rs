//! An oil chamber of the hydraulic system (thesis §4.5.1): a control volume of oil whose
//! pressure follows from its mass and volume through the bulk modulus (see [`super::fluid`]),
//! rigid or on one side of a piston. Its unknown is the oil mass m [kg], balanced by the line
//! flows, dm/dt = Σ q; then p = p₀ + β ln(m/(ρ₀V)), which is the thesis's
//! dp/dt = (β/V)(Q − dV/dt) written for the mass, so that a closed system conserves its oil
//! exactly. A piston chamber pushes its plates apart with F = A_s (p − p_a), A_s = +A on the
//! compression side and −A on the rebound side.

use super::fluid::Oil;

/// Geometry of an oil chamber.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OilChamber {
    /// Volume at z = 0 [m³].
    pub volume_m3: f64,
    /// Signed piston area A_s [m²]: +A when the volume grows with the stroke z (compression
    /// chamber), −A when it shrinks (rebound chamber), 0 for a rigid chamber.
    pub signed_area_m2: f64,
}

impl OilChamber {
    /// (V [m³], dV/dz [m²]) at stroke z [m].
    pub fn volume(&self, z_m: f64) -> (f64, f64) {
        (
            self.volume_m3 + self.signed_area_m2 * z_m,
            self.signed_area_m2,
        )
    }

    /// Pressure [Pa] of the mass `m` at stroke z, with ∂p/∂m and ∂p/∂z.
    pub fn pressure(&self, oil: &Oil, mass_kg: f64, z_m: f64) -> (f64, f64, f64) {
        let (v, dv) = self.volume(z_m);
        let (p, dp_drho) = oil.pressure(mass_kg / v);
        (p, dp_drho / v, -dp_drho * mass_kg * dv / (v * v))
    }

    /// Whether the chamber has a moving wall (a force port).
    pub fn is_moving(&self) -> bool {
        self.signed_area_m2 != 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compression_raises_the_pressure_by_the_bulk_modulus() {
        let oil = Oil {
            density_kg_per_m3: 860.0,
            reference_pressure_pa: 11e5,
            bulk_modulus_pa: 1.5e9,
            kinematic_viscosity_m2_per_s: 32e-6,
        };
        let c = OilChamber {
            volume_m3: 0.4e-3,
            signed_area_m2: 6.36e-3,
        };
        let m = 860.0 * 0.4e-3;
        let (p0, dpm, dpz) = c.pressure(&oil, m, 0.0);
        assert!((p0 - 11e5).abs() < 1e-6);
        // k = β A²/V for a sealed chamber
        assert!((dpz * c.signed_area_m2 + 1.5e9 * 6.36e-3f64.powi(2) / 0.4e-3).abs() < 1e-3);
        assert!((dpm - 1.5e9 / m).abs() < 1e-3);
        let h = 1e-7;
        let fd = (c.pressure(&oil, m, h).0 - c.pressure(&oil, m, -h).0) / (2.0 * h);
        assert!((fd / dpz - 1.0).abs() < 1e-6);
    }
}
