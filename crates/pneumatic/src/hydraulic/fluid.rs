//! The hydraulic oil of the H2 system (thesis §4.5.1): a barotropic liquid with a constant bulk
//! modulus β, ρ(p) = ρ₀ exp((p − p₀)/β), so that dρ/ρ = dp/β and a chamber of volume V filled
//! with the mass m obeys the thesis's pressure equation dp/dt = (β/V)(Q − dV/dt) with
//! Q = (dm/dt)/ρ.

/// Oil properties.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oil {
    /// ρ₀ at the fill pressure p₀ [kg/m³].
    pub density_kg_per_m3: f64,
    /// Fill pressure p₀ [Pa, absolute], the reference of ρ₀.
    pub reference_pressure_pa: f64,
    /// Bulk modulus β [Pa].
    pub bulk_modulus_pa: f64,
    /// Kinematic viscosity ν [m²/s].
    pub kinematic_viscosity_m2_per_s: f64,
}

impl Oil {
    /// Density at pressure `p` [kg/m³].
    pub fn density(&self, pressure_pa: f64) -> f64 {
        self.density_kg_per_m3
            * ((pressure_pa - self.reference_pressure_pa) / self.bulk_modulus_pa).exp()
    }

    /// Pressure at density ρ [Pa] and its derivative dp/dρ = β/ρ.
    pub fn pressure(&self, density_kg_per_m3: f64) -> (f64, f64) {
        let p = self.reference_pressure_pa
            + self.bulk_modulus_pa * (density_kg_per_m3 / self.density_kg_per_m3).ln();
        (p, self.bulk_modulus_pa / density_kg_per_m3)
    }

    /// Dynamic viscosity μ = ρ₀ ν [Pa·s].
    pub fn dynamic_viscosity_pa_s(&self) -> f64 {
        self.density_kg_per_m3 * self.kinematic_viscosity_m2_per_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pressure_and_density_are_inverse_and_follow_the_bulk_modulus() {
        let oil = Oil {
            density_kg_per_m3: 860.0,
            reference_pressure_pa: 11e5,
            bulk_modulus_pa: 1.5e9,
            kinematic_viscosity_m2_per_s: 32e-6,
        };
        for p in [1e5, 11e5, 50e5] {
            let (back, dp) = oil.pressure(oil.density(p));
            assert!((back - p).abs() < 1e-6 * p);
            // dp/dρ = β/ρ: a 1 % compression raises the pressure by about β/100
            assert!((dp * oil.density(p) - 1.5e9).abs() < 1e-3);
        }
        let rho = oil.density(11e5 + 15e6);
        assert!((rho / 860.0 - (0.01f64).exp()).abs() < 1e-12);
    }
}
