//! A gas-charged hydraulic accumulator (thesis §4.5.1): "a volume of gas that is assumed to be
//! compressed and expanded under adiabatic conditions; the gas volume varies because of the
//! entering or exiting oil flow; the oil compressibility is negligible compared to that of the
//! gas". The unknown is the gas volume V_g [m³], dV_g/dt = −q/ρ₀ for the oil mass flow q entering,
//! and the pressure is p = p₀ (V_g0/V_g)^γ from the fill state (p₀, V_g0).

/// An accumulator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Accumulator {
    /// Gas volume V_g0 at the fill pressure [m³].
    pub gas_volume_m3: f64,
    /// Fill pressure p₀ [Pa, absolute].
    pub fill_pressure_pa: f64,
    /// Ratio of specific heats γ of the gas.
    pub gamma: f64,
}

impl Accumulator {
    /// Pressure [Pa] at gas volume V_g and dp/dV_g.
    pub fn pressure(&self, gas_volume_m3: f64) -> (f64, f64) {
        let p = self.fill_pressure_pa * (self.gas_volume_m3 / gas_volume_m3).powf(self.gamma);
        (p, -self.gamma * p / gas_volume_m3)
    }

    /// Gas volume at pressure p [m³] (inverse of [`Accumulator::pressure`]).
    pub fn gas_volume_at(&self, pressure_pa: f64) -> f64 {
        self.gas_volume_m3 * (self.fill_pressure_pa / pressure_pa).powf(1.0 / self.gamma)
    }

    /// Adiabatic stiffness of the gas seen by a piston of area A: γ p₀ A²/V_g0 [N/m].
    pub fn stiffness_n_per_m(&self, area_m2: f64) -> f64 {
        self.gamma * self.fill_pressure_pa * area_m2 * area_m2 / self.gas_volume_m3
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn adiabatic_law_and_its_inverse() {
        let a = Accumulator {
            gas_volume_m3: 1.7e-3,
            fill_pressure_pa: 11e5,
            gamma: 1.4,
        };
        let (p, dp) = a.pressure(1.7e-3);
        assert!((p - 11e5).abs() < 1e-6);
        assert!((dp + 1.4 * 11e5 / 1.7e-3).abs() < 1e-3);
        let p2 = a.pressure(1.0e-3).0;
        assert!((a.gas_volume_at(p2) - 1.0e-3).abs() < 1e-15);
        assert!((p2 * 1.0e-3f64.powf(1.4) - 11e5 * 1.7e-3f64.powf(1.4)).abs() < 1e-9 * p2);
    }
}
