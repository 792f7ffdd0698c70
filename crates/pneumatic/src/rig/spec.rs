//! The rig description (`vehicles/rigs/*.toml`): the bellows, the tank, the initial state and the
//! named line configurations of a bench like the thesis's (Fig. 2.1, §3.1). The rig compiles one
//! line configuration with one flow model into a [`crate::circuit::spec::CircuitSpec`] (or into a
//! reference mechanical model).

use serde::Deserialize;

use crate::circuit::spec::{AmbientSpec, GasSpec, HeatTransferSpec, InitialSpec, ZTableSpec};
use crate::error::BuildError;
use crate::flow::enthalpy::EntryTemperature;

/// A rig file.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RigSpec {
    /// Rig name.
    #[serde(default)]
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Atmosphere.
    #[serde(default)]
    pub ambient: AmbientSpec,
    /// Gas.
    #[serde(default)]
    pub gas: GasSpec,
    /// Initial state of bellows and tank.
    #[serde(default)]
    pub initial: InitialSpec,
    /// The air spring.
    pub bellows: RigBellowsSpec,
    /// The auxiliary tank (absent: the bellows alone).
    pub tank: Option<RigTankSpec>,
    /// Defaults for the run options.
    #[serde(default)]
    pub defaults: RigDefaultsSpec,
    /// Loss coefficient of one element of each kind (Eq. 3.7).
    #[serde(default)]
    pub loss_coefficients: LossCoefficientsSpec,
    /// Line configurations, selectable by name.
    #[serde(default, rename = "line")]
    pub lines: Vec<RigLineSpec>,
    /// Overrides of the derived parameters of model 1.
    #[serde(default)]
    pub equivalent_mechanical: EquivalentMechanicalSpec,
}

/// The air spring (§2.1).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RigBellowsSpec {
    /// V_b0 [m³] (Eq. 2.1).
    pub volume_m3: Option<f64>,
    /// dV_b/dz [m²].
    pub volume_gradient_m2: Option<f64>,
    /// A_e0 [m²] (Eq. 2.3).
    pub effective_area_m2: Option<f64>,
    /// dA_e/dz [m].
    pub effective_area_gradient_m: Option<f64>,
    /// Tabulated V_b(z) (excludes the linear fields).
    pub volume_table: Option<ZTableSpec>,
    /// Tabulated A_e(z).
    pub effective_area_table: Option<ZTableSpec>,
    /// Heat transfer (§2.4).
    pub heat_transfer: Option<HeatTransferSpec>,
}

/// The auxiliary tank.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RigTankSpec {
    /// V_t [m³].
    pub volume_m3: f64,
    /// Heat transfer (§2.4).
    pub heat_transfer: Option<HeatTransferSpec>,
}

/// Defaults of the run options.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RigDefaultsSpec {
    /// Line configuration used when none is chosen.
    pub line: Option<String>,
    /// Temperature of air entering a chamber (§2.5.1).
    pub entry_temperature: Option<EntryTemperature>,
    /// Cells of the discretised pipe.
    pub cells: Option<usize>,
}

/// Loss coefficients of one element of each kind (the table after Eq. 3.7).
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LossCoefficientsSpec {
    /// 90° elbow.
    #[serde(default = "one")]
    pub elbow: f64,
    /// Quick coupling.
    #[serde(default = "coupling")]
    pub coupling: f64,
    /// Restriction orifice.
    #[serde(default = "orifice")]
    pub orifice: f64,
}

fn one() -> f64 {
    1.0
}
fn coupling() -> f64 {
    13.0
}
fn orifice() -> f64 {
    16.0
}

impl Default for LossCoefficientsSpec {
    fn default() -> Self {
        Self {
            elbow: 1.0,
            coupling: 13.0,
            orifice: 16.0,
        }
    }
}

/// A line configuration between bellows and tank.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RigLineSpec {
    /// Name (`--line`).
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Whether the tank is connected (false: the bellows alone, no line).
    #[serde(default = "yes")]
    pub tank: bool,
    /// Length L_p [m] (volume-equivalent when several segments, §3.3.1).
    pub length_m: Option<f64>,
    /// Inner diameter d_p [m].
    pub diameter_m: Option<f64>,
    /// Darcy friction factor λ.
    pub friction_factor: Option<f64>,
    /// Wall roughness ε [m] (λ from Eq. 2.29).
    pub roughness_m: Option<f64>,
    /// Distributed loss λL/d.
    pub distributed_loss: Option<f64>,
    /// Number of elbows (Eq. 3.7).
    #[serde(default)]
    pub elbows: u32,
    /// Number of quick couplings.
    #[serde(default)]
    pub couplings: u32,
    /// Number of restriction orifices.
    #[serde(default)]
    pub orifices: u32,
    /// Exit loss ζ_end (default 1).
    pub exit_loss: Option<f64>,
    /// Total loss coefficient replacing the sum of Eq. 3.7.
    pub total_loss_coefficient: Option<f64>,
    /// Bellows volume used with this line by the lumped models (line volume half included,
    /// §3.3.2) [m³]; default the `[bellows]` volume.
    pub bellows_volume_m3: Option<f64>,
    /// Tank volume used with this line by the lumped models [m³]; default the `[tank]` volume.
    pub tank_volume_m3: Option<f64>,
    /// Sonic conductance of the ISO 6358 model (model 5) [m³/(s·Pa)].
    pub sonic_conductance_m3_per_s_pa: Option<f64>,
    /// Critical pressure ratio of the ISO 6358 model.
    pub critical_ratio: Option<f64>,
    /// α of the Fanno differential model [1/kg] (default Eq. 2.28).
    pub delay_per_kg: Option<f64>,
    /// Cells of the discretised model.
    pub cells: Option<usize>,
}

fn yes() -> bool {
    true
}

/// Optional overrides of model 1's parameters (default: derived, Table 2.3).
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct EquivalentMechanicalSpec {
    /// K_ez [N/m].
    pub parallel_stiffness_n_per_m: Option<f64>,
    /// K_vz [N/m].
    pub serial_stiffness_n_per_m: Option<f64>,
    /// M [kg].
    pub serial_mass_kg: Option<f64>,
    /// C_zp [N (s/m)^β].
    pub damping_coefficient: Option<f64>,
    /// β.
    pub damping_exponent: Option<f64>,
}

impl RigSpec {
    /// Parses a rig TOML text; `file` names it in errors.
    pub fn from_toml_str(text: &str, file: &str) -> Result<Self, BuildError> {
        crate::error::parse_toml(text, file)
    }

    /// Reads a rig TOML file.
    pub fn from_file(path: &std::path::Path) -> Result<Self, BuildError> {
        crate::error::read_toml(path)
    }

    /// The line called `name`.
    pub fn line(&self, name: &str) -> Option<&RigLineSpec> {
        self.lines.iter().find(|l| l.name == name)
    }
}
