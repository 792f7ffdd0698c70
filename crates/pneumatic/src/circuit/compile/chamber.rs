//! Chambers (§2.4): tanks, bellows (linear or tabulated, Eqs. 2.1 and 2.3), cylinder chambers,
//! their heat transfer (Eqs. 2.13–2.14) and initial state.

use super::{Compiler, Ctx, PressureFields};
use crate::chamber::{AreaLaw, ChamberGeometry, HeatTransfer, VolumeLaw};
use crate::circuit::model::*;
use crate::circuit::spec::*;
use crate::error::BuildError;
use crate::regularise::is_positive;
use crate::table::MonotoneCubic;

impl Compiler<'_> {
    /// Adds chamber `s`: its node, and its port when its wall moves.
    pub(super) fn chamber(&mut self, s: &ChamberSpec) -> Result<(), BuildError> {
        let ctx = &self.ctx;
        let c = s.name.as_str();
        let geometry = geometry_from(ctx, s)?;
        let heat = heat_from(ctx, c, s.heat_transfer)?;
        let p0 = ctx
            .pressure(
                c,
                PressureFields {
                    absolute: s.initial_pressure_pa,
                    gauge: s.initial_gauge_pressure_pa,
                    abs_field: "initial_pressure_pa",
                    gauge_field: "initial_gauge_pressure_pa",
                },
                self.settings.ambient.pressure_pa,
            )?
            .unwrap_or(self.settings.initial_pressure_pa);
        let t0 = ctx.positive(
            c,
            "initial_temperature_k",
            s.initial_temperature_k
                .unwrap_or(self.settings.initial_temperature_k),
        )?;
        let (v0, _) = geometry.volume(0.0);
        if !is_positive(v0) {
            return Err(ctx.range(c, "volume_m3", v0, "the volume at z = 0 must be > 0"));
        }
        let idx = self.chambers.len();
        let port = if geometry.is_moving() {
            self.bellows.push(idx);
            Some(self.bellows.len() - 1)
        } else {
            None
        };
        let node = self.graph.add(c, NodeKind::Chamber(idx), (p0, t0));
        self.chambers.push(Chamber {
            name: c.to_string(),
            node,
            geometry,
            heat,
            mass: 0,
            energy: 0,
            wall: None,
            work: None,
            heat_lost: None,
            bellows: port,
            initial_pressure_pa: p0,
            initial_temperature_k: t0,
        });
        Ok(())
    }
}

/// Heat-transfer model of chamber `c` (default adiabatic).
fn heat_from(
    ctx: &Ctx,
    c: &str,
    spec: Option<HeatTransferSpec>,
) -> Result<HeatTransfer, BuildError> {
    Ok(match spec {
        None | Some(HeatTransferSpec::Adiabatic) => HeatTransfer::Adiabatic,
        Some(HeatTransferSpec::Newton { h_w_per_k }) => HeatTransfer::Newton {
            h_w_per_k: ctx.non_negative(c, "heat_transfer.h_w_per_k", h_w_per_k)?,
        },
        Some(HeatTransferSpec::Wall {
            inner_w_per_k,
            outer_w_per_k,
            heat_capacity_j_per_k,
        }) => HeatTransfer::Wall {
            inner_w_per_k: ctx.positive(c, "heat_transfer.inner_w_per_k", inner_w_per_k)?,
            outer_w_per_k: ctx.non_negative(c, "heat_transfer.outer_w_per_k", outer_w_per_k)?,
            heat_capacity_j_per_k: ctx.positive(
                c,
                "heat_transfer.heat_capacity_j_per_k",
                heat_capacity_j_per_k,
            )?,
        },
    })
}

/// The fields of one bellows characteristic y(z): a table, or a nominal value with a gradient
/// (the linear law); the table excludes the two others.
struct Characteristic<'s> {
    /// What the tabulated values are, in errors ("volume", "area").
    values: &'s str,
    table: Option<&'s ZTableSpec>,
    table_field: &'s str,
    nominal_given: bool,
    nominal_field: &'s str,
    gradient_given: bool,
    gradient_field: &'s str,
}

/// The table of characteristic `k` (every value > 0), `None` when it is linear.
fn tabulated(ctx: &Ctx, c: &str, k: Characteristic) -> Result<Option<MonotoneCubic>, BuildError> {
    let Some(t) = k.table else {
        return Ok(None);
    };
    if k.nominal_given {
        return Err(ctx.conflict(c, &format!("`{}` and `{}`", k.nominal_field, k.table_field)));
    }
    if k.gradient_given {
        return Err(ctx.conflict(
            c,
            &format!("`{}` and `{}`", k.gradient_field, k.table_field),
        ));
    }
    for (i, v) in t.values.iter().enumerate() {
        if !is_positive(*v) {
            return Err(ctx.table(
                c,
                k.table_field,
                format!("{} {i} = {v} must be > 0", k.values),
            ));
        }
    }
    Ok(Some(ctx.table_shape(
        c,
        k.table_field,
        &t.z_m,
        &t.values,
    )?))
}

/// Volume and effective-area laws of chamber `s`, checked against its kind.
fn geometry_from(ctx: &Ctx, s: &ChamberSpec) -> Result<ChamberGeometry, BuildError> {
    let c = s.name.as_str();
    let reject = |field: &str, v: bool| -> Result<(), BuildError> {
        if v {
            Err(ctx.topology(
                c,
                format!("field `{field}` does not apply to kind = {:?}", s.kind).to_lowercase(),
            ))
        } else {
            Ok(())
        }
    };
    match s.kind {
        ChamberKind::Tank => {
            reject("volume_gradient_m2", s.volume_gradient_m2.is_some())?;
            reject("effective_area_m2", s.effective_area_m2.is_some())?;
            reject("volume_table", s.volume_table.is_some())?;
            reject("piston_area_m2", s.piston_area_m2.is_some())?;
            Ok(ChamberGeometry::Rigid {
                volume_m3: ctx.required_positive(
                    c,
                    "volume_m3",
                    s.volume_m3,
                    "for a tank (its volume, m³)",
                )?,
            })
        }
        ChamberKind::Bellows => {
            reject("piston_area_m2", s.piston_area_m2.is_some())?;
            reject("side", s.side.is_some())?;
            let volume = Characteristic {
                values: "volume",
                table: s.volume_table.as_ref(),
                table_field: "volume_table",
                nominal_given: s.volume_m3.is_some(),
                nominal_field: "volume_m3",
                gradient_given: s.volume_gradient_m2.is_some(),
                gradient_field: "volume_gradient_m2",
            };
            let volume = match tabulated(ctx, c, volume)? {
                Some(t) => VolumeLaw::Table(t),
                None => {
                    let v = ctx.required(
                        c,
                        "volume_m3",
                        s.volume_m3,
                        "for a bellows (nominal volume V_b0, m³, Eq. 2.1)",
                    )?;
                    let g = ctx.required(
                        c,
                        "volume_gradient_m2",
                        s.volume_gradient_m2,
                        "for a linear bellows (dV_b/dz, m², Eq. 2.1)",
                    )?;
                    VolumeLaw::Linear {
                        nominal_m3: ctx.positive(c, "volume_m3", v)?,
                        gradient_m2: ctx.non_negative(c, "volume_gradient_m2", g)?,
                    }
                }
            };
            let area = Characteristic {
                values: "area",
                table: s.effective_area_table.as_ref(),
                table_field: "effective_area_table",
                nominal_given: s.effective_area_m2.is_some(),
                nominal_field: "effective_area_m2",
                gradient_given: s.effective_area_gradient_m.is_some(),
                gradient_field: "effective_area_gradient_m",
            };
            let area = match tabulated(ctx, c, area)? {
                Some(t) => AreaLaw::Table(t),
                None => {
                    let a = ctx.required(
                        c,
                        "effective_area_m2",
                        s.effective_area_m2,
                        "for a bellows (A_e0, m², Eq. 2.3)",
                    )?;
                    let g = s.effective_area_gradient_m.unwrap_or(0.0);
                    AreaLaw::Linear {
                        nominal_m2: ctx.positive(c, "effective_area_m2", a)?,
                        gradient_m: ctx.check(c, "effective_area_gradient_m", g, true, "finite")?,
                    }
                }
            };
            Ok(ChamberGeometry::Moving { volume, area })
        }
        ChamberKind::Cylinder => {
            reject("volume_gradient_m2", s.volume_gradient_m2.is_some())?;
            reject("effective_area_m2", s.effective_area_m2.is_some())?;
            reject("volume_table", s.volume_table.is_some())?;
            let v = ctx.required(
                c,
                "volume_m3",
                s.volume_m3,
                "for a cylinder chamber (volume at zero stroke, m³)",
            )?;
            let a = ctx.required_positive(
                c,
                "piston_area_m2",
                s.piston_area_m2,
                "for a cylinder chamber (m²)",
            )?;
            let sign = match s.side {
                Some(CylinderSide::Cap) => 1.0,
                Some(CylinderSide::Rod) => -1.0,
                None => {
                    return Err(ctx.missing(
                        c,
                        "side",
                        "for a cylinder chamber (\"cap\" or \"rod\")",
                    ));
                }
            };
            Ok(ChamberGeometry::Moving {
                volume: VolumeLaw::Linear {
                    nominal_m3: ctx.positive(c, "volume_m3", v)?,
                    gradient_m2: sign * a,
                },
                area: AreaLaw::Linear {
                    nominal_m2: sign * a,
                    gradient_m: 0.0,
                },
            })
        }
    }
}
