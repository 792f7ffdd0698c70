//! The ISO 6358 restriction (Eq. 2.19) shared by orifices, valves, leaks and check valves: sonic
//! conductance C, critical ratio b, subsonic index m, laminar ratio and reference density.

use super::Ctx;
use crate::error::BuildError;
use crate::flow::iso6358::Iso6358;

/// The ISO 6358 fields of a component.
pub(super) struct IsoFields {
    pub(super) conductance: Option<f64>,
    pub(super) critical_ratio: Option<f64>,
    pub(super) subsonic_index: Option<f64>,
    pub(super) laminar_ratio: Option<f64>,
    pub(super) reference_density: Option<f64>,
}

/// The [`IsoFields`] of a spec that has the five ISO 6358 fields.
macro_rules! iso_fields {
    ($s:expr) => {
        $crate::circuit::compile::iso::IsoFields {
            conductance: $s.conductance_m3_per_s_pa,
            critical_ratio: $s.critical_ratio,
            subsonic_index: $s.subsonic_index,
            laminar_ratio: $s.laminar_ratio,
            reference_density: $s.reference_density_kg_per_m3,
        }
    };
}
pub(super) use iso_fields;

/// The [`IsoFields`] of a lever-operated valve, whose conductance is its lever table's.
macro_rules! lever_iso {
    ($s:expr) => {
        $crate::circuit::compile::iso::IsoFields {
            conductance: None,
            ..$crate::circuit::compile::iso::iso_fields!($s)
        }
    };
}
pub(super) use lever_iso;

/// ISO 6358 restriction from the fields; without a required conductance the restriction has
/// C = 1 and the conductance comes from a lever table.
pub(super) fn iso_from(
    ctx: &Ctx,
    c: &str,
    fields: IsoFields,
    conductance_required: bool,
) -> Result<Iso6358, BuildError> {
    let IsoFields {
        conductance,
        critical_ratio,
        subsonic_index,
        laminar_ratio,
        reference_density,
    } = fields;
    let cond = match conductance {
        Some(v) => ctx.non_negative(c, "conductance_m3_per_s_pa", v)?,
        None if conductance_required => {
            return Err(ctx.missing(
                c,
                "conductance_m3_per_s_pa",
                "(ISO 6358 sonic conductance, m³/(s·Pa))",
            ));
        }
        None => 1.0,
    };
    let mut o = Iso6358::new(cond, 0.53);
    if let Some(b) = critical_ratio {
        o.critical_ratio = ctx.check(c, "critical_ratio", b, b > 0.0 && b < 1.0, "0 < b < 1")?;
    }
    if let Some(m) = subsonic_index {
        o.subsonic_index = ctx.check(c, "subsonic_index", m, m > 0.0 && m <= 1.0, "0 < m <= 1")?;
    }
    if let Some(l) = laminar_ratio {
        o.laminar_ratio = ctx.check(
            c,
            "laminar_ratio",
            l,
            l > o.critical_ratio && l < 1.0,
            "critical_ratio < laminar_ratio < 1",
        )?;
    } else if o.laminar_ratio <= o.critical_ratio {
        return Err(ctx.range(
            c,
            "critical_ratio",
            o.critical_ratio,
            "< laminar_ratio (default 0.999)",
        ));
    }
    if let Some(r) = reference_density {
        o.reference_density_kg_per_m3 = ctx.positive(c, "reference_density_kg_per_m3", r)?;
    }
    Ok(o)
}
