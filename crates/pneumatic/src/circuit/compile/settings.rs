//! The circuit-wide sections: gas, atmosphere, default initial state of the chambers and the
//! numerical options.

use super::{Ctx, PressureFields};
use crate::circuit::spec::*;
use crate::error::BuildError;
use crate::gas::{Ambient, Gas};

/// The validated circuit-wide sections.
pub(super) struct Settings {
    pub(super) gas: Gas,
    pub(super) ambient: Ambient,
    /// Initial absolute pressure of a chamber that gives none [Pa].
    pub(super) initial_pressure_pa: f64,
    /// Initial temperature of a chamber that gives none [K].
    pub(super) initial_temperature_k: f64,
    /// Default regularisation of the √Δp laws [Pa].
    pub(super) dp_small_pa: f64,
    /// Flow below which upwinding is blended [kg/s].
    pub(super) q_small_kg_per_s: f64,
    /// Dead bands and set points switch at located events (`options.switching = "events"`).
    pub(super) events: bool,
    /// Per-chamber work and heat-lost states.
    pub(super) energy_accounting: bool,
}

impl Settings {
    /// Validates the sections `[gas]`, `[ambient]`, `[initial]` and `[options]`, in this order.
    pub(super) fn from_spec(ctx: &Ctx, spec: &CircuitSpec) -> Result<Settings, BuildError> {
        let gas = Gas {
            gamma: ctx.check("gas", "gamma", spec.gas.gamma, spec.gas.gamma > 1.0, "> 1")?,
            gas_constant_j_per_kg_k: ctx.positive(
                "gas",
                "gas_constant_j_per_kg_k",
                spec.gas.gas_constant_j_per_kg_k,
            )?,
        };
        let ambient = Ambient {
            pressure_pa: ctx.positive("ambient", "pressure_pa", spec.ambient.pressure_pa)?,
            temperature_k: ctx.positive("ambient", "temperature_k", spec.ambient.temperature_k)?,
        };
        let initial_pressure_pa = ctx
            .pressure(
                "initial",
                PressureFields {
                    absolute: spec.initial.pressure_pa,
                    gauge: spec.initial.gauge_pressure_pa,
                    abs_field: "pressure_pa",
                    gauge_field: "gauge_pressure_pa",
                },
                ambient.pressure_pa,
            )?
            .unwrap_or(ambient.pressure_pa);
        let initial_temperature_k = ctx.positive(
            "initial",
            "temperature_k",
            spec.initial.temperature_k.unwrap_or(ambient.temperature_k),
        )?;
        let opts = &spec.options;
        Ok(Settings {
            gas,
            ambient,
            initial_pressure_pa,
            initial_temperature_k,
            dp_small_pa: ctx.positive("options", "dp_small_pa", opts.dp_small_pa)?,
            q_small_kg_per_s: ctx.positive("options", "q_small_kg_per_s", opts.q_small_kg_per_s)?,
            events: opts.switching == Switching::Events,
            energy_accounting: opts.energy_accounting,
        })
    }
}
