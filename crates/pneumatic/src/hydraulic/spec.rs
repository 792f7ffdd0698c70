//! The hydraulic part of a circuit description (`[hydraulic]`, thesis §4.5.1, Fig. 4.29):
//! oil chambers (double-acting cylinders or single chambers), gas-charged accumulators,
//! junctions and lines. Every field is SI and carries its unit in its name.
//!
//! ```toml
//! [hydraulic]
//! fill_gauge_pressure_pa = 10.0e5        # p0 of Table 4.6, every node at z = 0
//! fluid = { density_kg_per_m3 = 860.0, bulk_modulus_pa = 1.5e9, kinematic_viscosity_m2_per_s = 32e-6 }
//!
//! [[hydraulic.cylinder]]                 # chambers `h2_fl_compression` and `h2_fl_rebound`
//! name = "h2_fl"
//! bore_diameter_m = 0.090
//! rod_diameter_m = 0.030
//! compression_volume_m3 = 0.4e-3
//! rebound_volume_m3 = 0.4e-3
//!
//! [[hydraulic.accumulator]]
//! name = "accumulator_a"
//! gas_volume_m3 = 1.7e-3                 # V0 of Table 4.6 at the fill pressure
//!
//! [[hydraulic.junction]]
//! name = "centre_a"
//!
//! [[hydraulic.line]]
//! name = "line_fl_compression"
//! from = "h2_fl_compression"
//! to = "centre_a"
//! length_m = 6.0
//! diameter_m = 0.012
//! loss_coefficient = 2.0                 # damping valve and fittings
//! ```
//!
//! Node names (chambers, cylinder chambers, accumulators, junctions) share the name space of the
//! circuit's pneumatic nodes and components.

use serde::Deserialize;

use crate::circuit::spec::CylinderSide;

/// The hydraulic system of a circuit.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct HydraulicSpec {
    /// Absolute pressure of every node at z = 0 [Pa] (excludes `fill_gauge_pressure_pa`).
    pub fill_pressure_pa: Option<f64>,
    /// Gauge pressure of every node at z = 0 [Pa].
    pub fill_gauge_pressure_pa: Option<f64>,
    /// The oil.
    #[serde(default)]
    pub fluid: FluidSpec,
    /// Double-acting cylinders (two oil chambers on one piston).
    #[serde(default, rename = "cylinder")]
    pub cylinders: Vec<HydraulicCylinderSpec>,
    /// Single oil chambers (rigid, or one side of a piston).
    #[serde(default, rename = "chamber")]
    pub chambers: Vec<OilChamberSpec>,
    /// Gas-charged accumulators.
    #[serde(default, rename = "accumulator")]
    pub accumulators: Vec<AccumulatorSpec>,
    /// Junctions (nodes without volume).
    #[serde(default, rename = "junction")]
    pub junctions: Vec<JunctionSpec>,
    /// Lines.
    #[serde(default, rename = "line")]
    pub lines: Vec<LineSpec>,
}

fn default_density() -> f64 {
    860.0
}
fn default_bulk_modulus() -> f64 {
    1.5e9
}
fn default_viscosity() -> f64 {
    32e-6
}

/// Oil properties; the defaults are a mineral oil of viscosity grade ISO VG 32 at 40 °C with an
/// effective bulk modulus that accounts for hoses and dissolved air.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FluidSpec {
    /// ρ₀ at the fill pressure [kg/m³] (default 860).
    #[serde(default = "default_density")]
    pub density_kg_per_m3: f64,
    /// Bulk modulus β [Pa] (default 1.5e9).
    #[serde(default = "default_bulk_modulus")]
    pub bulk_modulus_pa: f64,
    /// Kinematic viscosity ν [m²/s] (default 32e-6).
    #[serde(default = "default_viscosity")]
    pub kinematic_viscosity_m2_per_s: f64,
}

impl Default for FluidSpec {
    fn default() -> Self {
        Self {
            density_kg_per_m3: default_density(),
            bulk_modulus_pa: default_bulk_modulus(),
            kinematic_viscosity_m2_per_s: default_viscosity(),
        }
    }
}

/// A double-acting hydraulic cylinder: the compression chamber (bore area, volume growing with
/// the stroke z, positive in extension) and the rebound chamber (annulus area, volume shrinking
/// with z), named `NAME_compression` and `NAME_rebound`, each a force port of the mechanics.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct HydraulicCylinderSpec {
    /// Unique name.
    pub name: String,
    /// Cylinder inner diameter [m].
    pub bore_diameter_m: f64,
    /// Rod diameter [m] (< bore).
    pub rod_diameter_m: f64,
    /// Compression chamber volume at z = 0 [m³].
    pub compression_volume_m3: f64,
    /// Rebound chamber volume at z = 0 [m³].
    pub rebound_volume_m3: f64,
}

/// A single oil chamber: rigid (`volume_m3` only) or one side of a piston.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct OilChamberSpec {
    /// Unique name.
    pub name: String,
    /// Volume at z = 0 [m³].
    pub volume_m3: f64,
    /// Piston area [m²] (a moving chamber and force port).
    pub piston_area_m2: Option<f64>,
    /// Which side of the piston (`cap`: volume grows with z; `rod`: shrinks).
    pub side: Option<CylinderSide>,
}

/// A gas-charged accumulator (adiabatic gas, §4.5.1).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AccumulatorSpec {
    /// Unique name.
    pub name: String,
    /// Gas volume at the fill pressure [m³] (V0 of Table 4.6).
    pub gas_volume_m3: f64,
    /// Ratio of specific heats of the gas (default 1.4, nitrogen or air).
    pub gas_gamma: Option<f64>,
}

/// A junction of lines: a node without volume whose pressure is an algebraic unknown.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct JunctionSpec {
    /// Unique name.
    pub name: String,
}

/// A hydraulic line between two nodes: incompressible oil column with inertia, laminar friction
/// and a lumped loss (valve, fittings).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LineSpec {
    /// Unique name.
    pub name: String,
    /// Port a (positive flow from a to b).
    pub from: String,
    /// Port b.
    pub to: String,
    /// Length [m].
    pub length_m: f64,
    /// Inner diameter [m].
    pub diameter_m: f64,
    /// Lumped loss coefficient ζ on the line velocity [-] (default 0).
    pub loss_coefficient: Option<f64>,
}
