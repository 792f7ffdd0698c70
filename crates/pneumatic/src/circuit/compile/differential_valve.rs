//! Differential-pressure valves (§2.6, Fig. 2.22b): one element per flow direction, the flow
//! tabulated against the pressure difference, between the two chambers or from each to the
//! atmosphere; with events, the set point is a switching threshold.

use super::{Compiler, Draft, DraftLaw};
use crate::circuit::model::*;
use crate::circuit::spec::*;
use crate::error::BuildError;

impl Compiler<'_> {
    /// Adds the two elements of differential valve `s`.
    pub(super) fn differential_valve(
        &mut self,
        s: &DifferentialValveSpec,
    ) -> Result<(), BuildError> {
        let (ctx, graph) = (&self.ctx, &self.graph);
        let c = s.name.as_str();
        let a = graph.chamber_node(c, "a", &s.a)?;
        let b = graph.chamber_node(c, "b", &s.b)?;
        graph.pair(c, a, b)?;
        let f = "flow_table";
        let t = &s.flow_table;
        let tab = ctx.table_shape(c, f, &t.pressure_difference_pa, &t.mass_flow_kg_per_s)?;
        if t.pressure_difference_pa[0] != 0.0 {
            return Err(ctx.table(c, f, "the first pressure difference must be 0"));
        }
        let y = &t.mass_flow_kg_per_s;
        for i in 0..y.len() {
            if y[i] < 0.0 || (i > 0 && y[i] < y[i - 1]) {
                return Err(ctx.table(
                    c,
                    f,
                    format!("mass flows must be >= 0 and non-decreasing in Δp (entry {i})"),
                ));
            }
        }
        if y[0] != 0.0 {
            return Err(ctx.table(c, f, "the flow must be 0 at Δp = 0"));
        }
        let set = (0..y.len())
            .take_while(|&i| y[i] == 0.0)
            .last()
            .map(|i| t.pressure_difference_pa[i])
            .unwrap();
        let entry = s.entry_temperature.unwrap_or_default();
        let atm = graph.node(c, "exhaust", ATMOSPHERE)?;
        let pairs = match s.exhaust {
            DifferentialExhaust::Between => [
                (format!("{c}.a_to_b"), a, b, a, b),
                (format!("{c}.b_to_a"), b, a, b, a),
            ],
            DifferentialExhaust::Atmosphere => [
                (format!("{c}.a_vent"), a, atm, a, b),
                (format!("{c}.b_vent"), b, atm, b, a),
            ],
        };
        for (name, from, to, plus, minus) in pairs {
            self.drafts.push(Draft {
                name,
                component: c.into(),
                a: from,
                b: to,
                law: DraftLaw::Ready(Law::DifferentialValve {
                    plus,
                    minus,
                    table: tab.clone(),
                }),
                entry,
                zone: (self.settings.events && set > 0.0).then_some(RootKind::PressureDifference {
                    plus,
                    minus,
                    threshold_pa: set,
                }),
            });
        }
        Ok(())
    }
}
