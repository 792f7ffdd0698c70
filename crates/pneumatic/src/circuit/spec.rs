//! The circuit description as written in TOML (serde schema). Every field is SI and carries its
//! unit in its name. [`crate::circuit::Circuit::compile`] validates it and builds the compiled
//! circuit; this module only parses.
//!
//! ```toml
//! [ambient]
//! pressure_pa = 101325.0
//! temperature_k = 293.15
//!
//! [[chamber]]
//! name = "bellows"
//! kind = "bellows"                  # "tank" | "bellows" | "cylinder"
//! volume_m3 = 11.6e-3               # V_b0 (Eq. 2.1)
//! volume_gradient_m2 = 0.13         # dV_b/dz
//! effective_area_m2 = 0.13          # A_e0 (Eq. 2.3)
//! effective_area_gradient_m = 0.0   # dA_e/dz
//! initial_pressure_pa = 4.0e5
//! heat_transfer = { model = "newton", h_w_per_k = 10.0 }
//!
//! [[chamber]]
//! name = "tank"
//! kind = "tank"
//! volume_m3 = 27e-3
//!
//! [[pipe]]
//! name = "line"
//! from = "bellows"
//! to = "tank"
//! model = "incompressible-differential"
//! length_m = 1.0
//! diameter_m = 0.018
//! roughness_m = 0.15e-3
//! ```
//!
//! Nodes are the chambers, the sources and the implicit boundary node `atmosphere`.

use serde::Deserialize;

use crate::flow::enthalpy::EntryTemperature;

/// Name of the implicit atmosphere node.
pub const ATMOSPHERE: &str = "atmosphere";

/// A complete circuit description.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CircuitSpec {
    /// Free text.
    #[serde(default)]
    pub name: String,
    /// Atmosphere.
    #[serde(default)]
    pub ambient: AmbientSpec,
    /// Gas properties.
    #[serde(default)]
    pub gas: GasSpec,
    /// Default initial state of the chambers.
    #[serde(default)]
    pub initial: InitialSpec,
    /// Numerical options.
    #[serde(default)]
    pub options: OptionsSpec,
    /// Chambers (bellows, tanks, cylinder chambers).
    #[serde(default, rename = "chamber")]
    pub chambers: Vec<ChamberSpec>,
    /// Pressure sources.
    #[serde(default, rename = "source")]
    pub sources: Vec<SourceSpec>,
    /// Pipes.
    #[serde(default, rename = "pipe")]
    pub pipes: Vec<PipeSpec>,
    /// Orifices and restrictions.
    #[serde(default, rename = "orifice")]
    pub orifices: Vec<OrificeSpec>,
    /// Levelling valves.
    #[serde(default, rename = "levelling_valve")]
    pub levelling_valves: Vec<LevellingValveSpec>,
    /// Safety valves.
    #[serde(default, rename = "safety_valve")]
    pub safety_valves: Vec<SafetyValveSpec>,
    /// Differential-pressure valves.
    #[serde(default, rename = "differential_valve")]
    pub differential_valves: Vec<DifferentialValveSpec>,
    /// Leaks.
    #[serde(default, rename = "leak")]
    pub leaks: Vec<LeakSpec>,
    /// Check valves.
    #[serde(default, rename = "check_valve")]
    pub check_valves: Vec<CheckValveSpec>,
    /// Double-acting pneumatic cylinders, each expanded into two cylinder chambers (§4.5.2).
    #[serde(default, rename = "double_acting_cylinder")]
    pub double_acting_cylinders: Vec<super::double_acting::DoubleActingCylinderSpec>,
    /// Hydraulic system (oil chambers, accumulators, lines, junctions; §4.5.1).
    #[serde(default)]
    pub hydraulic: Option<crate::hydraulic::spec::HydraulicSpec>,
}

/// Atmosphere p_a, T_a.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AmbientSpec {
    /// p_a [Pa absolute].
    #[serde(default = "default_ambient_pressure")]
    pub pressure_pa: f64,
    /// T_a [K].
    #[serde(default = "default_ambient_temperature")]
    pub temperature_k: f64,
}

fn default_ambient_pressure() -> f64 {
    101_325.0
}
fn default_ambient_temperature() -> f64 {
    293.15
}

impl Default for AmbientSpec {
    fn default() -> Self {
        Self {
            pressure_pa: default_ambient_pressure(),
            temperature_k: default_ambient_temperature(),
        }
    }
}

/// Gas properties (default dry air, thesis §3.2.2).
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GasSpec {
    /// γ [-].
    #[serde(default = "default_gamma")]
    pub gamma: f64,
    /// R [J/(kg·K)].
    #[serde(default = "default_r")]
    pub gas_constant_j_per_kg_k: f64,
}

fn default_gamma() -> f64 {
    1.4
}
fn default_r() -> f64 {
    287.1
}

impl Default for GasSpec {
    fn default() -> Self {
        Self {
            gamma: default_gamma(),
            gas_constant_j_per_kg_k: default_r(),
        }
    }
}

/// Default initial chamber state; absent values fall back to the ambient state.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct InitialSpec {
    /// Absolute pressure [Pa].
    pub pressure_pa: Option<f64>,
    /// Gauge pressure [Pa] (excludes `pressure_pa`).
    pub gauge_pressure_pa: Option<f64>,
    /// Temperature [K].
    pub temperature_k: Option<f64>,
}

/// How valves with a dead band or a set point are switched.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum Switching {
    /// Root functions at the dead-band edges and set points, a mode flag per valve opening
    /// switched at the located event (docs/numerics.md#discontinuities).
    #[default]
    Events,
    /// No events: the C¹ tabulated characteristics are evaluated everywhere.
    Smooth,
}

/// Numerical options.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct OptionsSpec {
    /// Valve switching strategy.
    #[serde(default)]
    pub switching: Switching,
    /// Adds per-chamber states for the work p dV and the heat lost, to close the energy balance.
    #[serde(default)]
    pub energy_accounting: bool,
    /// Default pressure difference below which √Δp laws are regularised [Pa]. The default,
    /// 10 Pa, is the pressure drop of the 9 mm orifice of thesis Table 4.2 at the onset of
    /// fully turbulent flow (Re 4000; Re 2300 gives 3.3 Pa, see
    /// `IncompressiblePipe::transition_pressure_drop`). Below it the flow is laminar, linear
    /// in Δp, as the regularisation makes it; a wider regularisation has no physical basis.
    #[serde(default = "default_dp_small")]
    pub dp_small_pa: f64,
    /// Default flow below which upwinding is blended [kg/s].
    #[serde(default = "default_q_small")]
    pub q_small_kg_per_s: f64,
}

fn default_dp_small() -> f64 {
    10.0
}
fn default_q_small() -> f64 {
    1e-4
}

impl Default for OptionsSpec {
    fn default() -> Self {
        Self {
            switching: Switching::Events,
            energy_accounting: false,
            dp_small_pa: default_dp_small(),
            q_small_kg_per_s: default_q_small(),
        }
    }
}

/// Kind of chamber.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum ChamberKind {
    /// Rigid tank: `volume_m3`.
    Tank,
    /// Air-spring bellows: linear (`volume_m3`, `volume_gradient_m2`, `effective_area_m2`,
    /// `effective_area_gradient_m`) or tabulated (`volume_table`, `effective_area_table`).
    Bellows,
    /// Cylinder chamber: `volume_m3` at zero stroke, `piston_area_m2`, `side`.
    Cylinder,
}

/// Side of a cylinder chamber.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum CylinderSide {
    /// Volume grows with the stroke coordinate; pushes (A_e = +A).
    Cap,
    /// Volume shrinks with the stroke coordinate; pulls (A_e = −A).
    Rod,
}

/// A tabulated characteristic y(z).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ZTableSpec {
    /// Displacement z [m], strictly increasing.
    pub z_m: Vec<f64>,
    /// Values (m³ for volumes, m² for areas).
    pub values: Vec<f64>,
}

/// Heat-transfer model of a chamber (§2.4).
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
#[serde(rename_all = "kebab-case", tag = "model", deny_unknown_fields)]
pub enum HeatTransferSpec {
    /// No exchange.
    Adiabatic,
    /// Eq. 2.13.
    Newton {
        /// h_eq [W/K].
        h_w_per_k: f64,
    },
    /// Eq. 2.14.
    Wall {
        /// h_i [W/K].
        inner_w_per_k: f64,
        /// h_a [W/K].
        outer_w_per_k: f64,
        /// m c [J/K].
        heat_capacity_j_per_k: f64,
    },
}

/// A chamber.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ChamberSpec {
    /// Unique name (also the node name).
    pub name: String,
    /// Kind.
    pub kind: ChamberKind,
    /// Tank volume, bellows V_b0, or cylinder volume at zero stroke [m³].
    pub volume_m3: Option<f64>,
    /// Bellows dV_b/dz [m²].
    pub volume_gradient_m2: Option<f64>,
    /// Bellows A_e0 [m²].
    pub effective_area_m2: Option<f64>,
    /// Bellows dA_e/dz [m].
    pub effective_area_gradient_m: Option<f64>,
    /// Bellows V_b(z) table (excludes the linear volume fields).
    pub volume_table: Option<ZTableSpec>,
    /// Bellows A_e(z) table (excludes the linear area fields).
    pub effective_area_table: Option<ZTableSpec>,
    /// Cylinder piston area [m²].
    pub piston_area_m2: Option<f64>,
    /// Cylinder side.
    pub side: Option<CylinderSide>,
    /// Initial absolute pressure [Pa].
    pub initial_pressure_pa: Option<f64>,
    /// Initial gauge pressure [Pa].
    pub initial_gauge_pressure_pa: Option<f64>,
    /// Initial temperature [K].
    pub initial_temperature_k: Option<f64>,
    /// Heat transfer (default adiabatic).
    pub heat_transfer: Option<HeatTransferSpec>,
}

/// A constant-pressure source (compressed-air supply).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SourceSpec {
    /// Unique name (also the node name).
    pub name: String,
    /// Absolute pressure [Pa].
    pub pressure_pa: Option<f64>,
    /// Gauge pressure [Pa] (e.g. 8e5 for the 8 bar supply of §4.1.3).
    pub gauge_pressure_pa: Option<f64>,
    /// Temperature [K] (default ambient).
    pub temperature_k: Option<f64>,
}

/// Pipe flow model (§2.5).
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum PipeModel {
    /// Eq. 2.16.
    IncompressibleDifferential,
    /// Eq. 2.17.
    IncompressibleAlgebraic,
    /// Eqs. 2.20–2.26.
    FannoAlgebraic,
    /// Eq. 2.27 with α of Eq. 2.28.
    FannoDifferential,
    /// Eqs. 2.30–2.34.
    Discretised,
}

/// Density used by the incompressible laws.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum DensitySpec {
    /// Constant, from the initial state of the upstream end (the thesis's choice, §2.5.1).
    #[default]
    Initial,
    /// Mean of the two end densities, updated in time.
    Mean,
    /// Density of the upstream end, updated in time.
    Upstream,
}

/// One kind of lumped loss on a pipe (Eq. 3.7).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SingularLossSpec {
    /// What the elements are (elbow, coupling, orifice, …).
    pub name: String,
    /// Number of elements (default 1).
    #[serde(default = "one")]
    pub count: u32,
    /// Loss coefficient of one element [-].
    pub zeta: f64,
}

fn one() -> u32 {
    1
}

/// A pipe between two nodes.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PipeSpec {
    /// Unique name.
    pub name: String,
    /// Port a (positive flow from a to b).
    pub from: String,
    /// Port b.
    pub to: String,
    /// Flow model.
    pub model: PipeModel,
    /// Length L [m].
    pub length_m: Option<f64>,
    /// Inner diameter d [m].
    pub diameter_m: Option<f64>,
    /// Darcy friction factor λ [-].
    pub friction_factor: Option<f64>,
    /// Wall roughness ε [m], λ from Colebrook (Eq. 2.29).
    pub roughness_m: Option<f64>,
    /// Distributed loss λL/d [-].
    pub distributed_loss: Option<f64>,
    /// Lumped losses.
    #[serde(default)]
    pub singular_losses: Vec<SingularLossSpec>,
    /// Exit loss ζ_end [-] (default 1).
    pub exit_loss: Option<f64>,
    /// Total loss coefficient ξ replacing the sum of Eq. 3.7.
    pub total_loss_coefficient: Option<f64>,
    /// Density of the incompressible laws.
    pub density: Option<DensitySpec>,
    /// α of Eq. 2.27 [1/kg] (default Eq. 2.28).
    pub delay_per_kg: Option<f64>,
    /// Cells of the discretised model (default 20).
    pub cells: Option<usize>,
    /// Grid-scale damping ratio ν of the discretised model (default 0.5).
    pub numerical_dissipation: Option<f64>,
    /// Temperature of entering air (default upstream).
    pub entry_temperature: Option<EntryTemperature>,
    /// Regularisation of √Δp [Pa].
    pub dp_small_pa: Option<f64>,
}

/// Restriction model.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum OrificeModel {
    /// ISO 6358 (Eq. 2.19): `conductance_m3_per_s_pa`, `critical_ratio`.
    Iso6358,
    /// Algebraic incompressible (Eq. 2.17 with ξ = ζ): `diameter_m`, `loss_coefficient`.
    Incompressible,
}

/// An orifice between two nodes.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct OrificeSpec {
    /// Unique name.
    pub name: String,
    /// Port a.
    pub from: String,
    /// Port b.
    pub to: String,
    /// Model.
    pub model: OrificeModel,
    /// ISO 6358 sonic conductance C [m³/(s·Pa)].
    pub conductance_m3_per_s_pa: Option<f64>,
    /// ISO 6358 critical pressure ratio b (default 0.53).
    pub critical_ratio: Option<f64>,
    /// ISO 6358 subsonic index m (default 0.5).
    pub subsonic_index: Option<f64>,
    /// Laminar ratio β_lam of the regularisation (default 0.999).
    pub laminar_ratio: Option<f64>,
    /// ISO 6358 reference density ρ_ref [kg/m³] (default ISO 8778, 1.185).
    pub reference_density_kg_per_m3: Option<f64>,
    /// Incompressible: bore diameter [m].
    pub diameter_m: Option<f64>,
    /// Incompressible: loss coefficient ζ [-].
    pub loss_coefficient: Option<f64>,
    /// Incompressible: density.
    pub density: Option<DensitySpec>,
    /// Temperature of entering air.
    pub entry_temperature: Option<EntryTemperature>,
    /// Regularisation of √Δp [Pa].
    pub dp_small_pa: Option<f64>,
}

/// A conductance-versus-lever table.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LeverTableSpec {
    /// Lever displacement [m], strictly increasing; positive = air spring crushed.
    pub lever_m: Vec<f64>,
    /// Sonic conductance [m³/(s·Pa)], ≥ 0.
    pub conductance_m3_per_s_pa: Vec<f64>,
}

/// A levelling valve (§2.6): admits air from `source` into `chamber` when the lever is above its
/// dead band (air spring crushed), exhausts `chamber` to `exhaust` below it.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LevellingValveSpec {
    /// Unique name.
    pub name: String,
    /// The chamber it controls.
    pub chamber: String,
    /// Supply node.
    pub source: String,
    /// Exhaust node (default `atmosphere`).
    pub exhaust: Option<String>,
    /// Name of the lever input (several valves may share one).
    pub lever: String,
    /// Conductance vs lever (Fig. 2.22a), zero in the dead band.
    pub conductance_table: Option<LeverTableSpec>,
    /// Parametric alternative to the table: half-width of the dead band [m].
    pub dead_band_m: Option<f64>,
    /// Parametric: lever beyond which the valve is fully open [m] (> dead band).
    pub full_opening_m: Option<f64>,
    /// ISO 6358 sonic conductance C [m³/(s·Pa)].
    pub conductance_m3_per_s_pa: Option<f64>,
    /// ISO 6358 critical pressure ratio b (default 0.53).
    pub critical_ratio: Option<f64>,
    /// ISO 6358 subsonic index m (default 0.5).
    pub subsonic_index: Option<f64>,
    /// Laminar ratio β_lam of the regularisation (default 0.999).
    pub laminar_ratio: Option<f64>,
    /// ISO 6358 reference density ρ_ref [kg/m³] (default ISO 8778, 1.185).
    pub reference_density_kg_per_m3: Option<f64>,
    /// Temperature of entering air.
    pub entry_temperature: Option<EntryTemperature>,
}

/// A safety valve (§2.6): exhausts `chamber` when the lever passes `engage_lever_m` (over-extension).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SafetyValveSpec {
    /// Unique name.
    pub name: String,
    /// The chamber it protects.
    pub chamber: String,
    /// Exhaust node (default `atmosphere`).
    pub exhaust: Option<String>,
    /// Lever input name.
    pub lever: String,
    /// Lever value at which it engages [m] (e.g. −0.014); opens for lever below it.
    pub engage_lever_m: Option<f64>,
    /// Lever travel from engagement to full opening [m] (default 1e-3).
    pub opening_travel_m: Option<f64>,
    /// Conductance vs lever table (alternative to the parametric form), non-increasing.
    pub conductance_table: Option<LeverTableSpec>,
    /// ISO 6358 sonic conductance C [m³/(s·Pa)].
    pub conductance_m3_per_s_pa: Option<f64>,
    /// ISO 6358 critical pressure ratio b (default 0.53).
    pub critical_ratio: Option<f64>,
    /// ISO 6358 subsonic index m (default 0.5).
    pub subsonic_index: Option<f64>,
    /// Laminar ratio β_lam of the regularisation (default 0.999).
    pub laminar_ratio: Option<f64>,
    /// ISO 6358 reference density ρ_ref [kg/m³] (default ISO 8778, 1.185).
    pub reference_density_kg_per_m3: Option<f64>,
}

/// Where a differential-pressure valve sends the air.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum DifferentialExhaust {
    /// From the higher- to the lower-pressure port (Fig. 4.5).
    #[default]
    Between,
    /// The higher-pressure port vents to the atmosphere (Fig. 4.19b).
    Atmosphere,
}

/// A flow-versus-pressure-difference table.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DpTableSpec {
    /// Pressure difference [Pa], ≥ 0, strictly increasing, starting at 0.
    pub pressure_difference_pa: Vec<f64>,
    /// Mass flow [kg/s], ≥ 0, non-decreasing, zero up to the set point.
    pub mass_flow_kg_per_s: Vec<f64>,
}

/// A differential-pressure valve (§2.6, Fig. 2.22b).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DifferentialValveSpec {
    /// Unique name.
    pub name: String,
    /// First chamber.
    pub a: String,
    /// Second chamber.
    pub b: String,
    /// Destination of the flow.
    #[serde(default)]
    pub exhaust: DifferentialExhaust,
    /// Flow vs |Δp|.
    pub flow_table: DpTableSpec,
    /// Temperature of entering air.
    pub entry_temperature: Option<EntryTemperature>,
}

/// A leak: ISO 6358 orifice from a chamber to the atmosphere.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LeakSpec {
    /// Unique name.
    pub name: String,
    /// Leaking chamber.
    pub chamber: String,
    /// Where it leaks to (default `atmosphere`).
    pub to: Option<String>,
    /// ISO 6358 sonic conductance C [m³/(s·Pa)].
    pub conductance_m3_per_s_pa: Option<f64>,
    /// ISO 6358 critical pressure ratio b (default 0.53).
    pub critical_ratio: Option<f64>,
    /// ISO 6358 subsonic index m (default 0.5).
    pub subsonic_index: Option<f64>,
    /// Laminar ratio β_lam of the regularisation (default 0.999).
    pub laminar_ratio: Option<f64>,
    /// ISO 6358 reference density ρ_ref [kg/m³] (default ISO 8778, 1.185).
    pub reference_density_kg_per_m3: Option<f64>,
}

/// A check valve: ISO 6358 flow from `from` to `to` only, above a cracking pressure.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CheckValveSpec {
    /// Unique name.
    pub name: String,
    /// Inlet.
    pub from: String,
    /// Outlet.
    pub to: String,
    /// Cracking pressure difference [Pa] (default 0).
    pub cracking_pressure_pa: Option<f64>,
    /// Pressure span over which it opens fully [Pa] (default 1e4).
    pub opening_span_pa: Option<f64>,
    /// ISO 6358 sonic conductance C [m³/(s·Pa)].
    pub conductance_m3_per_s_pa: Option<f64>,
    /// ISO 6358 critical pressure ratio b (default 0.53).
    pub critical_ratio: Option<f64>,
    /// ISO 6358 subsonic index m (default 0.5).
    pub subsonic_index: Option<f64>,
    /// Laminar ratio β_lam of the regularisation (default 0.999).
    pub laminar_ratio: Option<f64>,
    /// ISO 6358 reference density ρ_ref [kg/m³] (default ISO 8778, 1.185).
    pub reference_density_kg_per_m3: Option<f64>,
    /// Temperature of entering air.
    pub entry_temperature: Option<EntryTemperature>,
}

impl CircuitSpec {
    /// Parses a TOML text; `file` names it in error messages.
    pub fn from_toml_str(text: &str, file: &str) -> Result<Self, crate::BuildError> {
        crate::error::parse_toml(text, file)
    }

    /// Reads and parses a TOML file.
    pub fn from_file(path: &std::path::Path) -> Result<Self, crate::BuildError> {
        crate::error::read_toml(path)
    }
}
