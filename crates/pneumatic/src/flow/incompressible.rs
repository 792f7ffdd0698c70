//! Incompressible one-dimensional pipe flow: the algebraic law (thesis Eq. 2.17) and the
//! differential law with the air-mass inertia (Eq. 2.16).

use crate::regularise::{reg_root, smooth_square};

/// Pipe geometry and loss coefficient shared by the incompressible laws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IncompressiblePipe {
    /// Flow section A_p [m²].
    pub area_m2: f64,
    /// Length L_p [m].
    pub length_m: f64,
    /// Total pressure-drop coefficient ξ = λL/d + ζ [-] (Eq. 3.7).
    pub loss_coefficient: f64,
}

impl IncompressiblePipe {
    /// Steady mass flow of Eq. 2.17, q = √(2ρA²/ξ) √|Δp| sign(Δp), with the square root
    /// regularised below `dp_small_pa` (finite slope at zero flow) [kg/s].
    pub fn algebraic_flow(&self, density_kg_per_m3: f64, dp_pa: f64, dp_small_pa: f64) -> f64 {
        let k = (2.0 * density_kg_per_m3 / self.loss_coefficient).sqrt() * self.area_m2;
        k * reg_root(dp_pa, dp_small_pa).0
    }

    /// Right-hand side of Eq. 2.16, dq/dt = (A/L)(Δp − ξ q|q|/(2ρA²)) [kg/s²], with q|q|
    /// smoothed below `q_small` ([`smooth_square`]; 0 gives the exact law).
    pub fn flow_derivative(
        &self,
        density_kg_per_m3: f64,
        dp_pa: f64,
        q_kg_per_s: f64,
        q_small: f64,
    ) -> f64 {
        let a = self.area_m2;
        (a / self.length_m)
            * (dp_pa
                - self.loss_coefficient * smooth_square(q_kg_per_s, q_small)
                    / (2.0 * density_kg_per_m3 * a * a))
    }

    /// Pressure drop of Eq. 2.17 at the flow of Reynolds number `reynolds`,
    /// Δp = ξ q²/(2ρA²) with q = Re π d μ / 4 (Re = 4q/(π d μ), d = √(4A/π) the bore) [Pa]:
    /// the physical scale below which the flow leaves the turbulent √Δp law, i.e. the
    /// largest regularisation width of [`IncompressiblePipe::algebraic_flow`] that physics
    /// supports.
    pub fn transition_pressure_drop(
        &self,
        density_kg_per_m3: f64,
        reynolds: f64,
        dynamic_viscosity_pa_s: f64,
    ) -> f64 {
        let d = (4.0 * self.area_m2 / std::f64::consts::PI).sqrt();
        let q = reynolds * std::f64::consts::PI * d * dynamic_viscosity_pa_s / 4.0;
        self.loss_coefficient * q * q / (2.0 * density_kg_per_m3 * self.area_m2 * self.area_m2)
    }

    /// Laminar (Poiseuille) pressure drop of the pipe at mass flow q, Δp = 32 μ L w/d² with
    /// w = q/(ρA) and d = √(4A/π) the bore [Pa]. Not part of Eq. 2.16; a model that adds it to
    /// the turbulent loss (`flow_derivative` with Δp minus this drop) keeps a finite loss
    /// slope at zero flow without a regularisation width.
    pub fn laminar_pressure_drop(
        &self,
        density_kg_per_m3: f64,
        q_kg_per_s: f64,
        dynamic_viscosity_pa_s: f64,
    ) -> f64 {
        let d2 = 4.0 * self.area_m2 / std::f64::consts::PI;
        32.0 * dynamic_viscosity_pa_s * self.length_m * q_kg_per_s
            / (density_kg_per_m3 * self.area_m2 * d2)
    }

    /// Delay parameter α = ξ/(2ρAL) [1/kg] (Eq. 2.28): Eq. 2.16 reads dq/dt = α(q_alg² − q|q|).
    pub fn delay_parameter(&self, density_kg_per_m3: f64) -> f64 {
        self.loss_coefficient / (2.0 * density_kg_per_m3 * self.area_m2 * self.length_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Eq. 2.18: the differential law relaxes to the algebraic one, and α of Table 2.5
    /// (1232 1/kg for ξ = λL/d + 1, λ = 0.03567, d = 18 mm, L = 1 m, ρ at 4 bar and 293 K).
    #[test]
    fn differential_relaxes_to_algebraic_and_alpha_table_2_5() {
        let d = 0.018;
        let area = std::f64::consts::PI * d * d / 4.0;
        let lambda = crate::flow::friction::colebrook_rough(0.15e-3, d);
        let pipe = IncompressiblePipe {
            area_m2: area,
            length_m: 1.0,
            loss_coefficient: lambda * 1.0 / d + 1.0,
        };
        let rho = 4e5 / (287.1 * 293.0);
        let alpha = pipe.delay_parameter(rho);
        assert!((alpha - 1232.0).abs() < 0.001 * 1232.0, "α = {alpha}");
        let dp = 5e3;
        let q = pipe.algebraic_flow(rho, dp, 1e-3);
        assert!(pipe.flow_derivative(rho, dp, q, 0.0).abs() < 1e-6 * dp * area);
        // Eq. 2.18 form.
        let qd = 0.5 * q;
        let lhs = pipe.flow_derivative(rho, dp, qd, 0.0);
        let rhs = alpha * (q * q - qd * qd);
        assert!((lhs - rhs).abs() < 1e-9 * rhs.abs());
    }

    /// Poiseuille: the laminar drop equals the Darcy loss with λ = 64/Re (Re = ρwd/μ),
    /// Δp = (64/Re)(L/d)·½ρw², for the 15.5 mm, 10.25 m line of the chapter-3 bench.
    #[test]
    fn laminar_drop_is_poiseuille() {
        let (d, len, rho, mu, w) = (0.0155, 10.25, 4.8, 1.81e-5, 0.05);
        let area = std::f64::consts::PI * d * d / 4.0;
        let pipe = IncompressiblePipe {
            area_m2: area,
            length_m: len,
            loss_coefficient: 60.0,
        };
        let re = rho * w * d / mu;
        let darcy = 64.0 / re * len / d * 0.5 * rho * w * w;
        let q = rho * area * w;
        let lam = pipe.laminar_pressure_drop(rho, q, mu);
        assert!((lam / darcy - 1.0).abs() < 1e-12, "{lam} vs {darcy}");
        assert!((pipe.laminar_pressure_drop(rho, -q, mu) + lam).abs() < 1e-15);
    }

    /// The 9 mm, ζ 1.5 orifice of Table 4.2 at the bellows pressure of the empty car (4.1 bar
    /// absolute, 293 K, μ = 1.81e-5 Pa·s): the laminar–turbulent transition of pipe flow
    /// (Re 2300, q = 0.29 g/s) is at Δp ≈ 3.3 Pa and fully turbulent flow (Re 4000) at
    /// Δp ≈ 10 Pa, the default `dp_small_pa`. A wider regularisation has no physical basis.
    #[test]
    fn transition_pressure_drop_of_the_table_4_2_orifice() {
        let d = 0.009;
        let pipe = IncompressiblePipe {
            area_m2: std::f64::consts::PI * d * d / 4.0,
            length_m: 1.0,
            loss_coefficient: 1.5,
        };
        let rho = 4.1e5 / (287.1 * 293.15);
        let laminar = pipe.transition_pressure_drop(rho, 2300.0, 1.81e-5);
        let turbulent = pipe.transition_pressure_drop(rho, 4000.0, 1.81e-5);
        assert!((laminar - 3.3).abs() < 0.1, "Re 2300: {laminar} Pa");
        assert!((turbulent - 10.0).abs() < 0.3, "Re 4000: {turbulent} Pa");
        // the law at that flow is the turbulent one: q = Re π d μ / 4 gives back Δp
        let q = 4000.0 * std::f64::consts::PI * d * 1.81e-5 / 4.0;
        let back = pipe.algebraic_flow(rho, turbulent, 1e-9);
        assert!((back / q - 1.0).abs() < 1e-6);
    }
}
