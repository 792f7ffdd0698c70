//! Orifices: a fixed ISO 6358 restriction (Eq. 2.19) or an algebraic incompressible one
//! (Eq. 2.17 with ξ = ζ).

use super::iso::{iso_fields, iso_from};
use super::pipe::density_of;
use super::{Compiler, Draft, DraftLaw};
use crate::circuit::model::*;
use crate::circuit::spec::*;
use crate::error::BuildError;
use crate::flow::incompressible::IncompressiblePipe;

impl Compiler<'_> {
    /// Adds the element of orifice `s`.
    pub(super) fn orifice(&mut self, s: &OrificeSpec) -> Result<(), BuildError> {
        let (ctx, graph) = (&self.ctx, &self.graph);
        let c = s.name.as_str();
        let a = graph.node(c, "from", &s.from)?;
        let b = graph.node(c, "to", &s.to)?;
        graph.pair(c, a, b)?;
        let law = match s.model {
            OrificeModel::Iso6358 => {
                if s.diameter_m.is_some() || s.loss_coefficient.is_some() {
                    return Err(ctx.topology(c, "fields `diameter_m` and `loss_coefficient` apply only to model = \"incompressible\""));
                }
                Law::Iso {
                    orifice: iso_from(ctx, c, iso_fields!(s), true)?,
                    opening: Opening::Fixed,
                }
            }
            OrificeModel::Incompressible => {
                if s.conductance_m3_per_s_pa.is_some() {
                    return Err(ctx.topology(
                        c,
                        "field `conductance_m3_per_s_pa` applies only to model = \"iso6358\"",
                    ));
                }
                let d = ctx.required_positive(
                    c,
                    "diameter_m",
                    s.diameter_m,
                    "for an incompressible orifice",
                )?;
                let z = ctx.required_positive(
                    c,
                    "loss_coefficient",
                    s.loss_coefficient,
                    "for an incompressible orifice (ζ)",
                )?;
                Law::IncompressibleAlgebraic {
                    pipe: IncompressiblePipe {
                        area_m2: std::f64::consts::PI * d * d / 4.0,
                        length_m: 1.0,
                        loss_coefficient: z,
                    },
                    density: density_of(s.density, graph.initial_density(&self.settings.gas, a, b)),
                    dp_small_pa: ctx.positive(
                        c,
                        "dp_small_pa",
                        s.dp_small_pa.unwrap_or(self.settings.dp_small_pa),
                    )?,
                }
            }
        };
        self.drafts.push(Draft {
            name: c.into(),
            component: c.into(),
            a,
            b,
            law: DraftLaw::Ready(law),
            entry: s.entry_temperature.unwrap_or_default(),
            zone: None,
        });
        Ok(())
    }
}
