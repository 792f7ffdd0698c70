//! Air as an ideal gas (thesis §2.4): the pneumatic crate's [`Gas::AIR`] and a transport
//! property.

use pneumetro_pneumatic::gas::Gas;

/// The gas of the rig: the pneumatic crate's dry air (γ = 1.4, R = 287.1 J/(kg·K), §3.2.2).
pub const AIR: Gas = Gas::AIR;
/// Specific gas constant of air, J/(kg·K).
pub const R_AIR: f64 = AIR.gas_constant_j_per_kg_k;
/// Ratio of specific heats.
pub const GAMMA: f64 = AIR.gamma;
/// Specific heat at constant volume, J/(kg·K) (the value of [`Gas::cv`]).
pub const CV: f64 = R_AIR / (GAMMA - 1.0);
/// Specific heat at constant pressure, J/(kg·K) (the value of [`Gas::cp`]).
pub const CP: f64 = GAMMA * R_AIR / (GAMMA - 1.0);
/// Dynamic viscosity of air near 20 °C, Pa·s.
pub const MU_AIR: f64 = 1.81e-5;

/// Speed of sound, m/s.
pub fn sound_speed(t_k: f64) -> f64 {
    AIR.speed_of_sound(t_k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_are_the_pneumatic_gas() {
        assert_eq!(CV, AIR.cv());
        assert_eq!(CP, AIR.cp());
    }
}
