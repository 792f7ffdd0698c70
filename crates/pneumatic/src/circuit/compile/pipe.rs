//! Pipes (§2.5) of every model: incompressible differential and algebraic (Eqs. 2.16–2.17),
//! Fanno algebraic and differential (Eqs. 2.20–2.28), discretised (Eqs. 2.30–2.34), with their
//! loss budget (Eq. 3.7).

use super::{Compiler, Ctx, Draft, DraftLaw};
use crate::circuit::model::*;
use crate::circuit::spec::*;
use crate::error::BuildError;
use crate::flow::discretised::DiscretisedPipe;
use crate::flow::enthalpy::EntryTemperature;
use crate::flow::fanno::FannoTable;
use crate::flow::friction::{LossBudget, SingularLoss, colebrook_rough};
use crate::flow::incompressible::IncompressiblePipe;
use crate::regularise::is_positive;

impl Compiler<'_> {
    /// Adds the element of pipe `s`.
    pub(super) fn pipe(&mut self, s: &PipeSpec) -> Result<(), BuildError> {
        let (ctx, graph, gas) = (&self.ctx, &self.graph, &self.settings.gas);
        let c = s.name.as_str();
        let a = graph.node(c, "from", &s.from)?;
        let b = graph.node(c, "to", &s.to)?;
        graph.pair(c, a, b)?;
        let length = ctx.required_positive(c, "length_m", s.length_m, "for a pipe")?;
        let diameter = ctx.required_positive(c, "diameter_m", s.diameter_m, "for a pipe")?;
        let area = std::f64::consts::PI * diameter * diameter / 4.0;
        let budget = loss_budget(ctx, s, length, diameter)?;
        let rho0 = graph.initial_density(gas, a, b);
        let dps = ctx.positive(
            c,
            "dp_small_pa",
            s.dp_small_pa.unwrap_or(self.settings.dp_small_pa),
        )?;
        let entry = s.entry_temperature.unwrap_or_default();
        if let EntryTemperature::Exchange {
            conductance_w_per_k,
        } = entry
        {
            ctx.non_negative(
                c,
                "entry_temperature.conductance_w_per_k",
                conductance_w_per_k,
            )?;
        }
        let only = |field: &str, present: bool, model: &str| -> Result<(), BuildError> {
            if present {
                Err(ctx.topology(
                    c,
                    format!("field `{field}` applies only to model = \"{model}\""),
                ))
            } else {
                Ok(())
            }
        };
        if s.model != PipeModel::Discretised {
            only("cells", s.cells.is_some(), "discretised")?;
            only(
                "numerical_dissipation",
                s.numerical_dissipation.is_some(),
                "discretised",
            )?;
        }
        if s.model != PipeModel::FannoDifferential {
            only(
                "delay_per_kg",
                s.delay_per_kg.is_some(),
                "fanno-differential",
            )?;
        }
        let total = budget.total();
        let inc = IncompressiblePipe {
            area_m2: area,
            length_m: length,
            loss_coefficient: total,
        };
        let fanno_table = || -> Result<FannoTable, BuildError> {
            let xi_f = budget.friction_equivalent();
            if !is_positive(xi_f) {
                return Err(ctx.range(
                    c,
                    "total_loss_coefficient",
                    total,
                    "Fanno models need friction: total loss minus exit loss must be > 0",
                ));
            }
            Ok(FannoTable::new(xi_f, gas.gamma))
        };
        let law = match s.model {
            PipeModel::IncompressibleAlgebraic => DraftLaw::Ready(Law::IncompressibleAlgebraic {
                pipe: inc,
                density: density_of(s.density, rho0),
                dp_small_pa: dps,
            }),
            PipeModel::IncompressibleDifferential => DraftLaw::IncDiff {
                pipe: inc,
                density: density_of(s.density, rho0),
            },
            PipeModel::FannoAlgebraic => DraftLaw::Ready(Law::FannoAlgebraic {
                table: fanno_table()?,
                area_m2: area,
                dp_small_pa: dps,
            }),
            PipeModel::FannoDifferential => {
                let alpha = match s.delay_per_kg {
                    Some(a) => ctx.positive(c, "delay_per_kg", a)?,
                    None => inc.delay_parameter(rho0),
                };
                DraftLaw::FannoDiff {
                    table: fanno_table()?,
                    area_m2: area,
                    alpha_per_kg: alpha,
                }
            }
            PipeModel::Discretised => {
                if !matches!(entry, EntryTemperature::Upstream) {
                    return Err(ctx.topology(
                        c,
                        "field `entry_temperature` must be \"upstream\" for model = \"discretised\" (the pipe is adiabatic)",
                    ));
                }
                let cells = s.cells.unwrap_or(20);
                if !(2..=10_000).contains(&cells) {
                    return Err(ctx.range(c, "cells", cells as f64, "2 <= cells <= 10000"));
                }
                let nu = s.numerical_dissipation.unwrap_or(0.5);
                let nu = ctx.check(
                    c,
                    "numerical_dissipation",
                    nu,
                    (0.0..=2.0).contains(&nu),
                    "0 <= ν <= 2",
                )?;
                let t_mean = 0.5 * (graph.init[a].1 + graph.init[b].1);
                DraftLaw::Discretised(DiscretisedPipe {
                    cells,
                    area_m2: area,
                    length_m: length,
                    friction_coefficient: budget.friction_equivalent(),
                    dissipation_m_per_s: nu * gas.speed_of_sound(t_mean) / 8.0,
                    q_small_kg_per_s: self.settings.q_small_kg_per_s,
                })
            }
        };
        self.drafts.push(Draft {
            name: c.into(),
            component: c.into(),
            a,
            b,
            law,
            entry,
            zone: None,
        });
        Ok(())
    }
}

/// Loss budget of a pipe (Eq. 3.7) from its spec.
pub(crate) fn loss_budget(
    ctx: &Ctx,
    s: &PipeSpec,
    length: f64,
    diameter: f64,
) -> Result<LossBudget, BuildError> {
    let c = s.name.as_str();
    let given = [
        s.friction_factor.is_some(),
        s.roughness_m.is_some(),
        s.distributed_loss.is_some(),
    ]
    .iter()
    .filter(|v| **v)
    .count();
    if given > 1 {
        return Err(ctx.conflict(c, "`friction_factor`, `roughness_m` and `distributed_loss`"));
    }
    let distributed = if let Some(l) = s.friction_factor {
        ctx.positive(c, "friction_factor", l)? * length / diameter
    } else if let Some(e) = s.roughness_m {
        let e = ctx.check(
            c,
            "roughness_m",
            e,
            e > 0.0 && e < diameter,
            "0 < roughness_m < diameter_m",
        )?;
        colebrook_rough(e, diameter) * length / diameter
    } else if let Some(d) = s.distributed_loss {
        ctx.non_negative(c, "distributed_loss", d)?
    } else if s.total_loss_coefficient.is_some() {
        0.0
    } else {
        return Err(ctx.missing(
            c,
            "friction_factor",
            "(or `roughness_m`, `distributed_loss` or `total_loss_coefficient`) to define the pipe losses",
        ));
    };
    let mut singular = Vec::new();
    for l in &s.singular_losses {
        singular.push(SingularLoss {
            name: l.name.clone(),
            count: l.count,
            zeta: ctx.non_negative(c, &format!("singular_losses.{}.zeta", l.name), l.zeta)?,
        });
    }
    let exit = ctx.non_negative(c, "exit_loss", s.exit_loss.unwrap_or(1.0))?;
    let total_override = match s.total_loss_coefficient {
        Some(t) => Some(ctx.positive(c, "total_loss_coefficient", t)?),
        None => None,
    };
    Ok(LossBudget {
        distributed,
        singular,
        exit,
        total_override,
    })
}

/// Density of an incompressible law; `initial` [kg/m³] is the constant one.
pub(super) fn density_of(spec: Option<DensitySpec>, initial: f64) -> Density {
    match spec.unwrap_or_default() {
        DensitySpec::Initial => Density::Constant(initial),
        DensitySpec::Mean => Density::Mean,
        DensitySpec::Upstream => Density::Upstream,
    }
}
