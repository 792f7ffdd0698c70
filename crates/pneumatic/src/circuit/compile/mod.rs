//! Validation of a [`CircuitSpec`] and compilation into a [`Circuit`]: node graph, unknown layout,
//! switching zones, sparsity entries and log channels.
//!
//! One file per component kind, each adding its nodes or its draft flow elements to the shared
//! [`Compiler`] state; [`Circuit::compile`] runs them in a fixed order, which fixes the numbering
//! of nodes, elements, unknowns and inputs and which error a bad file reports first.

mod chamber;
mod check_valve;
mod ctx;
mod differential_valve;
mod graph;
mod iso;
mod layout;
mod leak;
mod levelling_valve;
mod orifice;
mod pipe;
mod safety_valve;
mod settings;
mod source;

pub(crate) use ctx::{Ctx, PressureFields};
pub(crate) use pipe::loss_budget;

use super::model::*;
use super::spec::*;
use crate::error::BuildError;
use crate::flow::discretised::DiscretisedPipe;
use crate::flow::enthalpy::EntryTemperature;
use crate::flow::fanno::FannoTable;
use crate::flow::incompressible::IncompressiblePipe;
use graph::Graph;
use layout::Layout;
use settings::Settings;

/// Element before unknowns are allocated.
struct Draft {
    /// Element name (the component's, or `component.branch`).
    name: String,
    /// Component it belongs to.
    component: String,
    /// Node of port a (positive flow from a to b).
    a: usize,
    /// Node of port b.
    b: usize,
    law: DraftLaw,
    entry: EntryTemperature,
    /// Root function of its switching zone, if it has one.
    zone: Option<RootKind>,
}

/// Flow law of a draft element: complete, or waiting for the unknowns it owns.
enum DraftLaw {
    /// A law without unknowns.
    Ready(Law),
    /// Eq. 2.16; will own its mass flow.
    IncDiff {
        pipe: IncompressiblePipe,
        density: Density,
    },
    /// Eq. 2.27; will own its mass flow.
    FannoDiff {
        table: FannoTable,
        area_m2: f64,
        alpha_per_kg: f64,
    },
    /// Eqs. 2.30–2.34; will own its face flows and cell states.
    Discretised(DiscretisedPipe),
}

/// State shared by the compilation steps: what the circuit-wide sections gave, the node graph
/// and the components compiled so far.
struct Compiler<'a> {
    ctx: Ctx<'a>,
    settings: Settings,
    graph: Graph<'a>,
    chambers: Vec<Chamber>,
    /// Chamber index of each moving chamber, in port order.
    bellows: Vec<usize>,
    /// Lever input names, in order of first use by a valve.
    levers: Vec<String>,
    drafts: Vec<Draft>,
}

impl Compiler<'_> {
    /// Index of lever `name`, added at first use.
    fn lever(&mut self, name: &str) -> usize {
        if let Some(i) = self.levers.iter().position(|l| l == name) {
            i
        } else {
            self.levers.push(name.to_string());
            self.levers.len() - 1
        }
    }
}

impl Circuit {
    /// Validates `spec` and compiles it. `file` names the source in error messages.
    pub fn compile(spec: &CircuitSpec, file: &str) -> Result<Circuit, BuildError> {
        let ctx = Ctx { file };
        let expanded;
        let spec = if spec.double_acting_cylinders.is_empty() {
            spec
        } else {
            expanded = super::double_acting::expand(spec, &ctx)?;
            &expanded
        };
        let settings = Settings::from_spec(&ctx, spec)?;
        let names = graph::unique_names(&ctx, spec)?;

        let mut c = Compiler {
            ctx,
            graph: Graph::with_atmosphere(ctx, &settings.ambient),
            settings,
            chambers: Vec::new(),
            bellows: Vec::new(),
            levers: Vec::new(),
            drafts: Vec::new(),
        };
        for s in &spec.chambers {
            c.chamber(s)?;
        }
        for s in &spec.sources {
            c.source(s)?;
        }
        for s in &spec.pipes {
            c.pipe(s)?;
        }
        for s in &spec.orifices {
            c.orifice(s)?;
        }
        for s in &spec.levelling_valves {
            c.levelling_valve(s)?;
        }
        for s in &spec.safety_valves {
            c.safety_valve(s)?;
        }
        for s in &spec.differential_valves {
            c.differential_valve(s)?;
        }
        for s in &spec.leaks {
            c.leak(s)?;
        }
        for s in &spec.check_valves {
            c.check_valve(s)?;
        }

        // Unknowns: chambers, element states, accounting, energy accounting; inputs: z, ż per
        // moving chamber, the hydraulic system's, then the levers.
        let mut layout = Layout::default();
        layout.chamber_states(&mut c.chambers);
        layout.elements(c.drafts, c.settings.q_small_kg_per_s);
        layout.accounts(&c.graph);
        if c.settings.energy_accounting {
            layout.energy_accounts(&mut c.chambers);
        }
        layout.bellows_ports(&c.chambers, &c.bellows);
        // Hydraulic system (§4.5.1): unknowns after the air unknowns, ports after the bellows.
        let mut hydraulic = match &spec.hydraulic {
            Some(h) => Some(crate::hydraulic::compile::compile(
                h,
                &c.ctx,
                &c.settings.ambient,
                &|n| c.graph.index.contains_key(n) || names.contains(n),
                layout.var_kinds.len(),
            )?),
            None => None,
        };
        if let Some(h) = hydraulic.as_mut() {
            layout.hydraulic(h);
        }
        layout.levers(&c.levers);

        let mut circuit = Circuit {
            file: file.to_string(),
            name: spec.name.clone(),
            gas: c.settings.gas,
            ambient: c.settings.ambient,
            nodes: c.graph.nodes,
            chambers: c.chambers,
            bellows: layout.ports,
            levers: c.levers,
            elements: layout.elements,
            zones: layout.zones,
            var_kinds: layout.var_kinds,
            unknown_names: layout.unknown_names,
            input_names: layout.input_names,
            pattern: Vec::new(),
            log_channels: Vec::new(),
            log_sources: Vec::new(),
            hydraulic,
        };
        circuit.pattern = super::pattern::entries(&circuit);
        if let Some(h) = &circuit.hydraulic {
            circuit.pattern.extend(h.pattern_entries());
            circuit.pattern.sort_unstable();
            circuit.pattern.dedup();
        }
        super::log::channels(&mut circuit);
        Ok(circuit)
    }
}
