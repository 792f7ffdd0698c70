//! Quasi-static roll stiffness of the Kinetic H2 circuits adapted to the metro (thesis §4.5):
//! two circuits, each joining the compression chambers of one side to the rebound chambers of
//! the other side on both bogies, so that a carbody roll φ displaces 2(A_comp + A_reb) b φ into
//! (out of) each circuit's gas.

/// Eq. 4.3, hydraulic H2 (oil compressibility neglected): K_roll = 8 b² p₀ (A_comp + A_reb)² γ / V₀
/// [N·m/rad], with b the cylinders' distance to the car's centre line [m], p₀ the initial
/// (absolute) pressure [Pa], the chamber areas [m²] and V₀ the gas volume of each circuit's
/// accumulator [m³].
pub fn hydraulic_h2_roll_stiffness(
    b_m: f64,
    p0_pa: f64,
    compression_area_m2: f64,
    rebound_area_m2: f64,
    gamma: f64,
    accumulator_gas_volume_m3: f64,
) -> f64 {
    let a = compression_area_m2 + rebound_area_m2;
    8.0 * b_m * b_m * p0_pa * a * a * gamma / accumulator_gas_volume_m3
}

/// Eq. 4.4, pneumatic H2: as Eq. 4.3 with the whole air volume of a circuit,
/// V_accu + 2 V_comp,0 + 2 V_reb,0, in the denominator (the cylinders' own air counts).
#[allow(clippy::too_many_arguments)]
pub fn pneumatic_h2_roll_stiffness(
    b_m: f64,
    p0_pa: f64,
    compression_area_m2: f64,
    rebound_area_m2: f64,
    gamma: f64,
    accumulator_volume_m3: f64,
    compression_volume_m3: f64,
    rebound_volume_m3: f64,
) -> f64 {
    hydraulic_h2_roll_stiffness(
        b_m,
        p0_pa,
        compression_area_m2,
        rebound_area_m2,
        gamma,
        accumulator_volume_m3 + 2.0 * compression_volume_m3 + 2.0 * rebound_volume_m3,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq_4_3_and_4_4_with_the_table_values() {
        // Table 4.6, low stiffness: p0 = 10 bar, V0 = 1.7 dm³, A = 6.4e-3 + 5.7e-3 m², b = 1 m
        let k = hydraulic_h2_roll_stiffness(1.0, 10e5, 6.4e-3, 5.7e-3, 1.4, 1.7e-3);
        assert!((k - 8.0 * 10e5 * 12.1e-3f64.powi(2) * 1.4 / 1.7e-3).abs() < 1e-6);
        // the high case doubles p0 and halves V0: four times stiffer, as K_β of §4.4.3
        let k2 = hydraulic_h2_roll_stiffness(1.0, 20e5, 6.4e-3, 5.7e-3, 1.4, 0.85e-3);
        assert!((k2 / k - 4.0).abs() < 1e-12);
        let kp = pneumatic_h2_roll_stiffness(1.0, 4e5, 25.4e-3, 24.7e-3, 1.4, 7e-3, 1e-3, 0.99e-3);
        assert!((kp - 8.0 * 4e5 * 50.1e-3f64.powi(2) * 1.4 / (7e-3 + 2e-3 + 1.98e-3)).abs() < 1e-6);
    }
}
