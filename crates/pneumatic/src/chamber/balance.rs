//! Mass and energy balances of a chamber (thesis Eqs. 2.10–2.12) as pure functions, shared by
//! the circuit's right-hand side and by every other model of a chamber (the identification
//! rig model writes the same balance for the temperature).

/// Enthalpy flow into a chamber, W, carried by a mass flow `q_in_kg_per_s` counted positive
/// into it (Eq. 2.11, h = c_p T): entering air carries `t_entering_k` (a hypothesis of
/// §2.5.1), leaving air the chamber's own temperature. `entering_weight` ∈ [0, 1] is the
/// share of the flow treated as entering: 1 or 0 for a sharp upwind switch, a smooth weight
/// (e.g. [`crate::regularise::upwind_weight`]) for a regularised one.
pub fn enthalpy_flow_w(
    q_in_kg_per_s: f64,
    entering_weight: f64,
    t_entering_k: f64,
    t_chamber_k: f64,
    cp_j_per_kg_k: f64,
) -> f64 {
    q_in_kg_per_s
        * cp_j_per_kg_k
        * (entering_weight * t_entering_k + (1.0 - entering_weight) * t_chamber_k)
}

/// Rate of the internal energy U of a chamber, W (Eq. 2.11 written for U):
/// dU/dt = Σ qᵢhᵢ − dQ/dt − p dV/dt, with dV/dt = (dV/dz) ż (Eq. 2.12).
pub fn internal_energy_rate_w(
    enthalpy_in_w: f64,
    heat_loss_w: f64,
    pressure_pa: f64,
    volume_rate_m3_per_s: f64,
) -> f64 {
    enthalpy_in_w - heat_loss_w - pressure_pa * volume_rate_m3_per_s
}

/// Rate of the chamber temperature, K/s, from the mass and internal-energy rates
/// (U = M c_v T): dT/dt = (dU/dt − c_v T dM/dt)/(M c_v). With the rates of
/// [`internal_energy_rate_w`] this is Eq. 2.11 in its temperature form.
pub fn temperature_rate_k_per_s(
    cv_j_per_kg_k: f64,
    mass_kg: f64,
    temperature_k: f64,
    mass_rate_kg_per_s: f64,
    energy_rate_w: f64,
) -> f64 {
    (energy_rate_w - cv_j_per_kg_k * temperature_k * mass_rate_kg_per_s) / (mass_kg * cv_j_per_kg_k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gas::Gas;

    /// Adiabatic filling of a rigid chamber from a reservoir at T₀ (Eq. 2.11): at the start
    /// dT/dt = q (γT₀ − T)/M, the classic result (entering enthalpy c_p T₀ minus the c_v T
    /// carried as internal energy).
    #[test]
    fn filling_raises_the_temperature_by_gamma_t0_minus_t() {
        let g = Gas::AIR;
        let (m, t, t0, q) = (0.1, 293.15, 293.15, 1e-3);
        let h = enthalpy_flow_w(q, 1.0, t0, t, g.cp());
        let u_dot = internal_energy_rate_w(h, 0.0, 5e5, 0.0);
        let t_dot = temperature_rate_k_per_s(g.cv(), m, t, q, u_dot);
        assert!((t_dot - q * (g.gamma * t0 - t) / m).abs() < 1e-12 * t_dot.abs());
        // Leaving air carries the chamber's temperature: an adiabatic rigid chamber that
        // empties cools by (γ − 1) T q/M.
        let h_out = enthalpy_flow_w(-q, 0.0, 400.0, t, g.cp());
        let t_dot_out = temperature_rate_k_per_s(g.cv(), m, t, -q, h_out);
        assert!((t_dot_out + (g.gamma - 1.0) * t * q / m).abs() < 1e-12);
        // Compression work: dU/dt = −p dV/dt.
        assert_eq!(internal_energy_rate_w(0.0, 0.0, 4e5, -1e-3), 400.0);
    }
}
