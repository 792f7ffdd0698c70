//! Physical parameters of the rig model: the baseline of the thesis (chapter 2: Eqs. 2.1, 2.3,
//! 2.13, 2.16) and the extension parameters of every library mechanism, each with its null
//! value (the value at which the extended model equals the baseline).

use pneumetro_pneumatic::chamber::{AreaLaw, VolumeLaw};
use serde::Serialize;

/// Wall thermal inertia of one chamber (thesis Eq. 2.14).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct WallParams {
    /// Wall heat capacity M·c, J/K (null: 0, then the exchange is Eq. 2.13).
    pub capacity_j_per_k: f64,
}

/// All parameters of one rig-model evaluation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RigParameters {
    /// Bellows volume at z = 0, m³ (Eq. 2.1; includes its hose).
    pub v_b0_m3: f64,
    /// dV_b/dz, m² (Eq. 2.1).
    pub dvb_dz_m2: f64,
    /// Effective area at z = 0, m² (Eq. 2.3).
    pub ae0_m2: f64,
    /// dA_e/dz, m (Eq. 2.3; negative when the area grows on crushing).
    pub dae_dz_m: f64,
    /// Bellows heat-exchange coefficient h_eq, W/K (Eq. 2.13).
    pub h_bellows_w_per_k: f64,
    /// Tank heat-exchange coefficient h_eq, W/K.
    pub h_tank_w_per_k: f64,
    /// Total pressure-loss coefficient ξ = λL/d + ζ of each line (Eq. 2.16), by line index.
    pub line_loss: Vec<f64>,
    /// Moving mass between load cell and bellows, kg (declared as `base_mass_kg`).
    pub moving_mass_kg: f64,

    // ---- extensions (null values give the baseline) ----
    /// `wall_thermal_inertia`: wall capacities of bellows and tank; the gas–wall and
    /// wall–ambient conductances are h_eq/κ and h_eq/(1−κ) so that the steady conductance is
    /// h_eq whatever the capacity.
    pub wall_bellows: WallParams,
    pub wall_tank: WallParams,
    /// Share κ of the steady thermal resistance on the gas side of the wall (0 < κ < 1).
    pub wall_split: f64,
    /// `pipe_wave`: fraction φ of each line's air compliance distributed along it (1-D
    /// staggered finite volumes); 0 = lumped at the ends (baseline).
    pub pipe_distributed_fraction: f64,
    /// `leakage`: bellows leak conductance, kg/(s·Pa) (ṁ = −G (p_b − p_a)); null 0.
    pub leak_conductance: f64,
    /// `rubber_friction` (Berg): asymptotic friction force F_fmax, N (null 0) and x₂, m.
    pub friction_force_n: f64,
    pub friction_x2_m: f64,
    /// `rubber_viscoelastic`: loss-stiffness scale k_ve, N/m (null 0), and the exponent α of
    /// its power-law relaxation spectrum (K″ ∝ f^α).
    pub ve_stiffness_n_per_m: f64,
    pub ve_exponent: f64,
    /// `sensor_delay`: delay of the force channel relative to displacement, s (null 0).
    pub force_delay_s: f64,
    /// `eff_area_nonlinearity`: d²A_e/dz², m⁰ (A_e = A_e0 + A_e'z + ½A_e''z²); null 0.
    pub d2ae_dz2: f64,
    /// `emergency_spring_contact`: contact stiffness, N/m (null 0), and the crushing at which
    /// it engages, m.
    pub contact_stiffness_n_per_m: f64,
    pub contact_gap_m: f64,
}

impl RigParameters {
    /// Baseline parameters with every extension at its null value.
    pub fn baseline(n_lines: usize) -> Self {
        Self {
            v_b0_m3: 0.015,
            dvb_dz_m2: 0.13,
            ae0_m2: 0.13,
            dae_dz_m: -0.3,
            h_bellows_w_per_k: 10.0,
            h_tank_w_per_k: 5.0,
            line_loss: vec![20.0; n_lines],
            moving_mass_kg: 0.0,
            wall_bellows: WallParams {
                capacity_j_per_k: 0.0,
            },
            wall_tank: WallParams {
                capacity_j_per_k: 0.0,
            },
            wall_split: 0.5,
            pipe_distributed_fraction: 0.0,
            leak_conductance: 0.0,
            friction_force_n: 0.0,
            friction_x2_m: 1e-3,
            ve_stiffness_n_per_m: 0.0,
            ve_exponent: 0.0,
            force_delay_s: 0.0,
            d2ae_dz2: 0.0,
            contact_stiffness_n_per_m: 0.0,
            contact_gap_m: 0.02,
        }
    }

    /// A key of every parameter that changes the gas simulation of a test on line `line`
    /// (not the effective area, moving mass or force-side extensions).
    pub fn gas_key(&self, line: Option<usize>) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        let mut put = |v: f64| v.to_bits().hash(&mut h);
        put(self.v_b0_m3);
        put(self.dvb_dz_m2);
        put(self.h_bellows_w_per_k);
        put(self.wall_bellows.capacity_j_per_k);
        put(self.wall_split);
        put(self.leak_conductance);
        if let Some(k) = line {
            put(self.h_tank_w_per_k);
            put(self.line_loss[k]);
            put(self.wall_tank.capacity_j_per_k);
            put(self.pipe_distributed_fraction);
        }
        h.finish()
    }

    /// The baseline effective-area law of the pneumatic crate, A_e0 + (dA_e/dz) z (Eq. 2.3).
    pub fn area_law(&self) -> AreaLaw {
        AreaLaw::Linear {
            nominal_m2: self.ae0_m2,
            gradient_m: self.dae_dz_m,
        }
    }

    /// The bellows volume law of the pneumatic crate, V_b0 + (dV_b/dz) z (Eq. 2.1).
    pub fn volume_law(&self) -> VolumeLaw {
        VolumeLaw::Linear {
            nominal_m3: self.v_b0_m3,
            gradient_m2: self.dvb_dz_m2,
        }
    }

    /// Effective area at displacement z, m²: the law of Eq. 2.3 plus the curvature of
    /// `eff_area_nonlinearity`, ½ A_e'' z².
    pub fn effective_area(&self, z_m: f64) -> f64 {
        self.area_law().eval(z_m).0 + 0.5 * self.d2ae_dz2 * z_m * z_m
    }

    /// Bellows volume at displacement z, m³ (Eq. 2.1).
    pub fn bellows_volume(&self, z_m: f64) -> f64 {
        self.volume_law().eval(z_m).0
    }
}
