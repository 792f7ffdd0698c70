//! Safety valves (§2.6): an ISO 6358 restriction from the chamber to the exhaust whose
//! conductance is tabulated against the lever, closed above the engaging lever (over-extension
//! opens it); with events, the engaging lever is a switching threshold.

use super::iso::{iso_from, lever_iso};
use super::{Compiler, Draft, DraftLaw};
use crate::circuit::model::*;
use crate::circuit::spec::*;
use crate::error::BuildError;
use crate::flow::enthalpy::EntryTemperature;

impl Compiler<'_> {
    /// Adds the element of safety valve `s`.
    pub(super) fn safety_valve(&mut self, s: &SafetyValveSpec) -> Result<(), BuildError> {
        let (ctx, graph) = (&self.ctx, &self.graph);
        let c = s.name.as_str();
        let ch = graph.chamber_node(c, "chamber", &s.chamber)?;
        let exh = graph.node(c, "exhaust", s.exhaust.as_deref().unwrap_or(ATMOSPHERE))?;
        graph.pair(c, ch, exh)?;
        let orifice = iso_from(ctx, c, lever_iso!(s), false)?;
        let table = match (&s.conductance_table, s.engage_lever_m) {
            (Some(_), Some(_)) => {
                return Err(ctx.conflict(c, "`conductance_table` and `engage_lever_m`"));
            }
            (Some(t), None) => t.clone(),
            (None, Some(e)) => {
                let e = ctx.check(c, "engage_lever_m", e, true, "finite")?;
                let travel =
                    ctx.positive(c, "opening_travel_m", s.opening_travel_m.unwrap_or(1e-3))?;
                let cmax = ctx.required_positive(
                    c,
                    "conductance_m3_per_s_pa",
                    s.conductance_m3_per_s_pa,
                    "with `engage_lever_m`",
                )?;
                LeverTableSpec {
                    lever_m: vec![e - travel, e],
                    conductance_m3_per_s_pa: vec![cmax, 0.0],
                }
            }
            (None, None) => {
                return Err(ctx.missing(c, "engage_lever_m", "(or `conductance_table`)"));
            }
        };
        let f = "conductance_table";
        let tab = ctx.table_shape(c, f, &table.lever_m, &table.conductance_m3_per_s_pa)?;
        let y = &table.conductance_m3_per_s_pa;
        for i in 0..y.len() {
            if y[i] < 0.0 {
                return Err(ctx.table(c, f, format!("conductance {i} = {} must be >= 0", y[i])));
            }
            if i > 0 && y[i] > y[i - 1] {
                return Err(ctx.table(c, f, format!("not monotone in the lever: a safety valve's conductance must not increase with the lever (entries {} and {i})", i - 1)));
            }
        }
        if *y.last().unwrap() != 0.0 {
            return Err(ctx.table(
                c,
                f,
                "the last conductance must be 0 (closed above the engaging lever)",
            ));
        }
        let engage = (0..y.len())
            .rev()
            .take_while(|&i| y[i] == 0.0)
            .last()
            .map(|i| table.lever_m[i])
            .unwrap();
        let lever = self.lever(&s.lever);
        self.drafts.push(Draft {
            name: c.into(),
            component: c.into(),
            a: ch,
            b: exh,
            law: DraftLaw::Ready(Law::Iso {
                orifice,
                opening: Opening::Lever {
                    input: lever,
                    table: tab,
                },
            }),
            entry: EntryTemperature::Upstream,
            zone: self.settings.events.then_some(RootKind::Lever {
                input: lever,
                threshold_m: engage,
                sign: -1.0,
            }),
        });
        Ok(())
    }
}
