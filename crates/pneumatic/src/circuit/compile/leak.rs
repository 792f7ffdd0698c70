//! Leaks: a fixed ISO 6358 restriction (Eq. 2.19) from a chamber to the atmosphere or another
//! node.

use super::iso::{iso_fields, iso_from};
use super::{Compiler, Draft, DraftLaw};
use crate::circuit::model::*;
use crate::circuit::spec::*;
use crate::error::BuildError;
use crate::flow::enthalpy::EntryTemperature;

impl Compiler<'_> {
    /// Adds the element of leak `s`.
    pub(super) fn leak(&mut self, s: &LeakSpec) -> Result<(), BuildError> {
        let graph = &self.graph;
        let c = s.name.as_str();
        let a = graph.chamber_node(c, "chamber", &s.chamber)?;
        let b = graph.node(c, "to", s.to.as_deref().unwrap_or(ATMOSPHERE))?;
        graph.pair(c, a, b)?;
        self.drafts.push(Draft {
            name: c.into(),
            component: c.into(),
            a,
            b,
            law: DraftLaw::Ready(Law::Iso {
                orifice: iso_from(&self.ctx, c, iso_fields!(s), true)?,
                opening: Opening::Fixed,
            }),
            entry: EntryTemperature::Upstream,
            zone: None,
        });
        Ok(())
    }
}
