//! The double-acting pneumatic cylinder of the pneumatic H2 system (thesis §4.5.2): treated as
//! a "double cushion", each chamber a control volume with the equations of a bellows (§§2.1,
//! 2.4) on the shared piston stroke z, with a constant effective area and, for the rebound
//! chamber, a negative volume gradient. A `[[double_acting_cylinder]]` entry expands into two
//! cylinder chambers `NAME_compression` (bore area, V = V_c0 + A_c z, pushes: F = A_c (p − p_a))
//! and `NAME_rebound` (annulus area, V = V_r0 − A_r z, pulls: F = −A_r (p − p_a)); both are
//! moving chambers whose stroke the mechanics gives (two force ports on the same anchor points).
//!
//! ```toml
//! [[double_acting_cylinder]]
//! name = "h2_front_left"
//! bore_diameter_m = 0.25          # Table 4.7, high stiffness case
//! rod_diameter_m = 0.03
//! compression_volume_m3 = 2.0e-3
//! rebound_volume_m3 = 1.9e-3
//! initial_gauge_pressure_pa = 3.1e5
//! heat_transfer = { model = "newton", h_w_per_k = 10.0 }
//! ```

use serde::Deserialize;

use super::compile::Ctx;
use super::spec::{ChamberKind, ChamberSpec, CircuitSpec, CylinderSide, HeatTransferSpec};
use crate::error::BuildError;

/// A double-acting pneumatic cylinder.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DoubleActingCylinderSpec {
    /// Unique name (not a node: the nodes are its two chambers).
    pub name: String,
    /// Cylinder inner diameter [m].
    pub bore_diameter_m: f64,
    /// Rod diameter [m] (< bore).
    pub rod_diameter_m: f64,
    /// Compression chamber volume at z = 0 [m³].
    pub compression_volume_m3: f64,
    /// Rebound chamber volume at z = 0 [m³].
    pub rebound_volume_m3: f64,
    /// Initial absolute pressure of both chambers [Pa].
    pub initial_pressure_pa: Option<f64>,
    /// Initial gauge pressure of both chambers [Pa].
    pub initial_gauge_pressure_pa: Option<f64>,
    /// Initial temperature [K].
    pub initial_temperature_k: Option<f64>,
    /// Heat transfer of both chambers (default adiabatic).
    pub heat_transfer: Option<HeatTransferSpec>,
}

/// Names of the chambers of cylinder `name`: (compression, rebound).
pub fn chamber_names(name: &str) -> (String, String) {
    (format!("{name}_compression"), format!("{name}_rebound"))
}

impl DoubleActingCylinderSpec {
    /// Compression (bore) and rebound (annulus) areas [m²].
    pub fn areas_m2(&self) -> (f64, f64) {
        let a = std::f64::consts::PI * self.bore_diameter_m * self.bore_diameter_m / 4.0;
        let r = std::f64::consts::PI * self.rod_diameter_m * self.rod_diameter_m / 4.0;
        (a, a - r)
    }
}

/// The spec with every double-acting cylinder replaced by its two cylinder chambers.
pub(crate) fn expand(spec: &CircuitSpec, ctx: &Ctx) -> Result<CircuitSpec, BuildError> {
    let mut out = spec.clone();
    out.double_acting_cylinders.clear();
    for s in &spec.double_acting_cylinders {
        let c = s.name.as_str();
        if c.is_empty() {
            return Err(ctx.missing("(unnamed)", "name", "(a non-empty cylinder name)"));
        }
        let bore = ctx.positive(c, "bore_diameter_m", s.bore_diameter_m)?;
        ctx.check(
            c,
            "rod_diameter_m",
            s.rod_diameter_m,
            s.rod_diameter_m > 0.0 && s.rod_diameter_m < bore,
            "0 < rod_diameter_m < bore_diameter_m",
        )?;
        ctx.positive(c, "compression_volume_m3", s.compression_volume_m3)?;
        ctx.positive(c, "rebound_volume_m3", s.rebound_volume_m3)?;
        let (a_comp, a_reb) = s.areas_m2();
        let (nc, nr) = chamber_names(c);
        for (name, volume, area, side) in [
            (nc, s.compression_volume_m3, a_comp, CylinderSide::Cap),
            (nr, s.rebound_volume_m3, a_reb, CylinderSide::Rod),
        ] {
            out.chambers.push(ChamberSpec {
                name,
                kind: ChamberKind::Cylinder,
                volume_m3: Some(volume),
                volume_gradient_m2: None,
                effective_area_m2: None,
                effective_area_gradient_m: None,
                volume_table: None,
                effective_area_table: None,
                piston_area_m2: Some(area),
                side: Some(side),
                initial_pressure_pa: s.initial_pressure_pa,
                initial_gauge_pressure_pa: s.initial_gauge_pressure_pa,
                initial_temperature_k: s.initial_temperature_k,
                heat_transfer: s.heat_transfer,
            });
        }
    }
    Ok(out)
}
