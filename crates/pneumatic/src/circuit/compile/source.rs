//! Pressure sources: boundary nodes at a fixed pressure and temperature (the compressed-air
//! supply). The other boundary node, the atmosphere, is the graph's first node.

use super::{Compiler, PressureFields};
use crate::circuit::model::*;
use crate::circuit::spec::*;
use crate::error::BuildError;

impl Compiler<'_> {
    /// Adds the node of source `s`.
    pub(super) fn source(&mut self, s: &SourceSpec) -> Result<(), BuildError> {
        let ctx = &self.ctx;
        let ambient = &self.settings.ambient;
        let c = s.name.as_str();
        let fields = PressureFields {
            absolute: s.pressure_pa,
            gauge: s.gauge_pressure_pa,
            abs_field: "pressure_pa",
            gauge_field: "gauge_pressure_pa",
        };
        let Some(p) = ctx.pressure(c, fields, ambient.pressure_pa)? else {
            return Err(ctx.missing(c, "gauge_pressure_pa", "(or `pressure_pa`) for a source"));
        };
        let t = ctx.positive(
            c,
            "temperature_k",
            s.temperature_k.unwrap_or(ambient.temperature_k),
        )?;
        self.graph.add(
            c,
            NodeKind::Boundary {
                pressure_pa: p,
                temperature_k: t,
                role: BoundaryRole::Source,
            },
            (p, t),
        );
        Ok(())
    }
}
