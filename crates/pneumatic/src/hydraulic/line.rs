//! A hydraulic line (thesis §4.5.1: "valves and hydraulic lines are both resistive components;
//! their governing equations are equivalent to the incompressible differential pipe model",
//! Eq. 2.16): an incompressible oil column of length L and section A, accelerated by the end
//! pressure difference and braked by laminar friction (Hagen–Poiseuille) and a lumped loss ζ
//! (damping valve, fittings). For the mass flow q [kg/s], positive from port a to port b,
//!
//!   (L/A) dq/dt = p_a − p_b − R q − K q|q|,   R = 128 ν L/(π d⁴),   K = ζ/(2 ρ₀ A²),
//!
//! with q|q| regularised as in the pneumatic pipes (`regularise::smooth_square`). The line
//! holds no oil of its own (its constant content is not counted).

use crate::regularise::smooth_square;

/// A line's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HydraulicLine {
    /// Length L [m].
    pub length_m: f64,
    /// Section A [m²].
    pub area_m2: f64,
    /// Laminar resistance R [Pa·s/kg] on the mass flow.
    pub laminar_pa_s_per_kg: f64,
    /// Quadratic coefficient K [Pa·s²/kg²] on the mass flow.
    pub quadratic_pa_s2_per_kg2: f64,
    /// Flow below which q|q| is rounded [kg/s].
    pub q_small_kg_per_s: f64,
}

impl HydraulicLine {
    /// A line of diameter d and length L with the lumped loss ζ for the oil (ρ₀, ν).
    pub fn new(
        length_m: f64,
        diameter_m: f64,
        loss_coefficient: f64,
        density_kg_per_m3: f64,
        kinematic_viscosity_m2_per_s: f64,
    ) -> Self {
        let area = std::f64::consts::PI * diameter_m * diameter_m / 4.0;
        Self {
            length_m,
            area_m2: area,
            laminar_pa_s_per_kg: 128.0 * kinematic_viscosity_m2_per_s * length_m
                / (std::f64::consts::PI * diameter_m.powi(4)),
            quadratic_pa_s2_per_kg2: loss_coefficient / (2.0 * density_kg_per_m3 * area * area),
            // 1e-4 of the flow at 1 m/s
            q_small_kg_per_s: 1e-4 * density_kg_per_m3 * area,
        }
    }

    /// Pressure lost at flow q [Pa].
    pub fn loss_pa(&self, q: f64) -> f64 {
        self.laminar_pa_s_per_kg * q
            + self.quadratic_pa_s2_per_kg2 * smooth_square(q, self.q_small_kg_per_s)
    }

    /// A/L [m], the weight of the line in a junction balance.
    pub fn admittance_m(&self) -> f64 {
        self.area_m2 / self.length_m
    }

    /// dq/dt [kg/s²] for the pressure difference p_a − p_b and the flow q.
    pub fn flow_derivative(&self, dp_pa: f64, q: f64) -> f64 {
        self.admittance_m() * (dp_pa - self.loss_pa(q))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steady_laminar_flow_is_hagen_poiseuille() {
        // 6 m of 12 mm line, ISO VG 32 oil: Δp = 128 μ L Q/(π d⁴)
        let l = HydraulicLine::new(6.0, 0.012, 0.0, 860.0, 32e-6);
        let q_vol = 2e-4; // m³/s
        let dp = 128.0 * 860.0 * 32e-6 * 6.0 * q_vol / (std::f64::consts::PI * 0.012f64.powi(4));
        assert!((l.loss_pa(860.0 * q_vol) / dp - 1.0).abs() < 1e-12);
        assert!(l.flow_derivative(dp, 860.0 * q_vol).abs() < 1e-9);
        // inertia: a pressure step accelerates the column at A/(L) Δp
        assert!((l.flow_derivative(1e5, 0.0) - l.area_m2 / 6.0 * 1e5).abs() < 1e-9);
    }
}
