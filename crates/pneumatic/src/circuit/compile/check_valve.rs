//! Check valves: ISO 6358 flow (Eq. 2.19) from inlet to outlet only, opening over a pressure
//! span above the cracking pressure; with events, the cracking pressure is a set point.

use super::iso::{iso_fields, iso_from};
use super::{Compiler, Draft, DraftLaw};
use crate::circuit::model::*;
use crate::circuit::spec::*;
use crate::error::BuildError;

impl Compiler<'_> {
    /// Adds the element of check valve `s`.
    pub(super) fn check_valve(&mut self, s: &CheckValveSpec) -> Result<(), BuildError> {
        let (ctx, graph) = (&self.ctx, &self.graph);
        let c = s.name.as_str();
        let a = graph.node(c, "from", &s.from)?;
        let b = graph.node(c, "to", &s.to)?;
        graph.pair(c, a, b)?;
        let cracking = ctx.non_negative(
            c,
            "cracking_pressure_pa",
            s.cracking_pressure_pa.unwrap_or(0.0),
        )?;
        let span = ctx.positive(c, "opening_span_pa", s.opening_span_pa.unwrap_or(1e4))?;
        self.drafts.push(Draft {
            name: c.into(),
            component: c.into(),
            a,
            b,
            law: DraftLaw::Ready(Law::CheckValve {
                orifice: iso_from(ctx, c, iso_fields!(s), true)?,
                cracking_pa: cracking,
                span_pa: span,
            }),
            entry: s.entry_temperature.unwrap_or_default(),
            zone: (self.settings.events && cracking > 0.0).then_some(
                RootKind::PressureDifference {
                    plus: a,
                    minus: b,
                    threshold_pa: cracking,
                },
            ),
        });
        Ok(())
    }
}
