//! The node graph: unique names, the nodes (atmosphere, chambers, sources) with their initial
//! state, and the lookups and two-port checks of the flow elements.

use std::collections::{HashMap, HashSet};

use super::Ctx;
use crate::circuit::model::*;
use crate::circuit::spec::*;
use crate::error::BuildError;
use crate::gas::{Ambient, Gas};

/// Every node and component name, checked non-empty and unique (the atmosphere included).
pub(super) fn unique_names<'s>(
    ctx: &Ctx,
    spec: &'s CircuitSpec,
) -> Result<HashSet<&'s str>, BuildError> {
    let mut seen: HashSet<&str> = HashSet::new();
    let mut names: Vec<&str> = vec![ATMOSPHERE];
    names.extend(spec.chambers.iter().map(|c| c.name.as_str()));
    names.extend(spec.sources.iter().map(|c| c.name.as_str()));
    names.extend(spec.pipes.iter().map(|c| c.name.as_str()));
    names.extend(spec.orifices.iter().map(|c| c.name.as_str()));
    names.extend(spec.levelling_valves.iter().map(|c| c.name.as_str()));
    names.extend(spec.safety_valves.iter().map(|c| c.name.as_str()));
    names.extend(spec.differential_valves.iter().map(|c| c.name.as_str()));
    names.extend(spec.leaks.iter().map(|c| c.name.as_str()));
    names.extend(spec.check_valves.iter().map(|c| c.name.as_str()));
    for n in names {
        if n.is_empty() {
            return Err(ctx.missing("(unnamed)", "name", "(a non-empty component name)"));
        }
        if !seen.insert(n) {
            return Err(BuildError::DuplicateName {
                file: ctx.file.into(),
                component: n.into(),
            });
        }
    }
    Ok(seen)
}

/// The nodes so far, by name.
pub(super) struct Graph<'a> {
    ctx: Ctx<'a>,
    pub(super) index: HashMap<String, usize>,
    pub(super) nodes: Vec<Node>,
    /// Initial (p [Pa], T [K]) of each node.
    pub(super) init: Vec<(f64, f64)>,
}

impl<'a> Graph<'a> {
    /// The graph with its first node, the atmosphere.
    pub(super) fn with_atmosphere(ctx: Ctx<'a>, ambient: &Ambient) -> Self {
        let mut g = Graph {
            ctx,
            index: HashMap::new(),
            nodes: Vec::new(),
            init: Vec::new(),
        };
        g.add(
            ATMOSPHERE,
            NodeKind::Boundary {
                pressure_pa: ambient.pressure_pa,
                temperature_k: ambient.temperature_k,
                role: BoundaryRole::Atmosphere,
            },
            (ambient.pressure_pa, ambient.temperature_k),
        );
        g
    }
}

impl Graph<'_> {
    /// Adds node `name` with initial (p [Pa], T [K]) `init`; returns its index.
    pub(super) fn add(&mut self, name: &str, kind: NodeKind, init: (f64, f64)) -> usize {
        self.index.insert(name.to_string(), self.nodes.len());
        self.nodes.push(Node {
            name: name.to_string(),
            kind,
        });
        self.init.push(init);
        self.nodes.len() - 1
    }

    /// Index of node `name`, named by `field` of `component`.
    pub(super) fn node(
        &self,
        component: &str,
        field: &str,
        name: &str,
    ) -> Result<usize, BuildError> {
        self.index.get(name).copied().ok_or_else(|| {
            let mut known: Vec<&str> = self.nodes.iter().map(|n| n.name.as_str()).collect();
            known.sort_unstable();
            BuildError::UnknownNode {
                file: self.ctx.file.into(),
                component: component.into(),
                field: field.into(),
                name: name.into(),
                known: known.join(", ").into(),
            }
        })
    }

    /// Index of node `name`, which must be a chamber.
    pub(super) fn chamber_node(
        &self,
        component: &str,
        field: &str,
        name: &str,
    ) -> Result<usize, BuildError> {
        let i = self.node(component, field, name)?;
        match self.nodes[i].kind {
            NodeKind::Chamber(_) => Ok(i),
            NodeKind::Boundary { role, .. } => Err(BuildError::WrongNodeKind {
                file: self.ctx.file.into(),
                component: component.into(),
                field: field.into(),
                name: name.into(),
                problem: match role {
                    BoundaryRole::Source => "a source; expected a chamber".into(),
                    BoundaryRole::Atmosphere => "the atmosphere; expected a chamber".into(),
                },
            }),
        }
    }

    /// Whether node `i` is a source or the atmosphere.
    pub(super) fn is_boundary(&self, i: usize) -> bool {
        matches!(self.nodes[i].kind, NodeKind::Boundary { .. })
    }

    /// Checks a two-port connection.
    pub(super) fn pair(&self, component: &str, a: usize, b: usize) -> Result<(), BuildError> {
        if a == b {
            return Err(self.ctx.topology(
                component,
                format!("connects node `{}` to itself", self.nodes[a].name),
            ));
        }
        if self.is_boundary(a) && self.is_boundary(b) {
            return Err(self.ctx.topology(
                component,
                format!(
                    "connects two boundary nodes (`{}` and `{}`); a flow element needs at least one chamber",
                    self.nodes[a].name, self.nodes[b].name
                ),
            ));
        }
        Ok(())
    }

    /// Mean of the initial densities of nodes a and b [kg/m³].
    pub(super) fn initial_density(&self, gas: &Gas, a: usize, b: usize) -> f64 {
        let (pa, ta) = self.init[a];
        let (pb, tb) = self.init[b];
        0.5 * (gas.density(pa, ta) + gas.density(pb, tb))
    }
}
