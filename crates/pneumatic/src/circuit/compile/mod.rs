//! Validation of a [`CircuitSpec`] and compilation into a [`Circuit`]: node graph, unknown layout,
//! switching zones, sparsity entries and log channels.

use pneumetro_dae::VarKind;

use super::model::*;
use super::spec::*;
use crate::error::BuildError;
use crate::flow::discretised::DiscretisedPipe;
use crate::flow::enthalpy::EntryTemperature;
use crate::flow::fanno::FannoTable;
use crate::flow::incompressible::IncompressiblePipe;

mod chamber;
mod check_valve;
mod ctx;
mod differential_valve;
mod graph;
mod iso;
mod leak;
mod levelling_valve;
mod orifice;
mod pipe;
mod safety_valve;
mod settings;
mod source;

pub(crate) use ctx::{Ctx, PressureFields};
pub(crate) use pipe::loss_budget;

use graph::Graph;
use settings::Settings;

/// Element before unknowns are allocated.
struct Draft {
    name: String,
    component: String,
    a: usize,
    b: usize,
    law: DraftLaw,
    entry: EntryTemperature,
    zone: Option<RootKind>,
}

enum DraftLaw {
    Ready(Law),
    IncDiff {
        pipe: IncompressiblePipe,
        density: Density,
    },
    FannoDiff {
        table: FannoTable,
        area_m2: f64,
        alpha_per_kg: f64,
    },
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
        let Compiler {
            ctx,
            settings,
            graph,
            mut chambers,
            bellows,
            levers,
            drafts,
        } = c;
        let Settings {
            gas,
            ambient,
            q_small_kg_per_s: q_small,
            energy_accounting,
            ..
        } = settings;

        // Unknown layout: chambers, element states, accounting, energy accounting.
        let mut var_kinds = Vec::new();
        let mut unknown_names = Vec::new();
        let mut push = |name: String| -> usize {
            var_kinds.push(VarKind::Differential);
            unknown_names.push(name);
            unknown_names.len() - 1
        };
        for ch in chambers.iter_mut() {
            ch.mass = push(format!("{}.mass_kg", ch.name));
            ch.energy = push(format!("{}.internal_energy_j", ch.name));
            if ch.heat.has_wall() {
                ch.wall = Some(push(format!("{}.wall_temperature_k", ch.name)));
            }
        }
        let mut elements = Vec::new();
        let mut zones = Vec::new();
        let mut n_pipe_scratch = 0;
        for d in drafts {
            let law = match d.law {
                DraftLaw::Ready(l) => l,
                DraftLaw::IncDiff { pipe, density } => Law::IncompressibleDifferential {
                    pipe,
                    density,
                    flow: push(format!("{}.mass_flow_kg_per_s", d.name)),
                },
                DraftLaw::FannoDiff {
                    table,
                    area_m2,
                    alpha_per_kg,
                } => Law::FannoDifferential {
                    table,
                    area_m2,
                    alpha_per_kg,
                    flow: push(format!("{}.mass_flow_kg_per_s", d.name)),
                },
                DraftLaw::Discretised(pipe) => {
                    let first = push(format!("{}.face0.mass_flow_kg_per_s", d.name));
                    for j in 0..=pipe.cells {
                        if j > 0 {
                            push(format!("{}.face{j}.mass_flow_kg_per_s", d.name));
                        }
                        if j < pipe.cells {
                            push(format!("{}.cell{j}.mass_kg", d.name));
                            push(format!("{}.cell{j}.energy_j", d.name));
                        }
                    }
                    n_pipe_scratch += 1;
                    Law::Discretised {
                        pipe: Box::new(pipe),
                        first,
                        scratch: n_pipe_scratch - 1,
                    }
                }
            };
            let zone = d.zone.map(|kind| {
                zones.push(Zone {
                    element: elements.len(),
                    kind,
                });
                zones.len() - 1
            });
            elements.push(Element {
                name: d.name,
                component: d.component,
                a: d.a,
                b: d.b,
                law,
                entry: d.entry,
                q_small_kg_per_s: q_small,
                zone,
                account: None,
            });
        }
        for e in elements.iter_mut() {
            let (boundary, sign) = if graph.is_boundary(e.a) {
                (e.a, 1.0)
            } else if graph.is_boundary(e.b) {
                (e.b, -1.0)
            } else {
                continue;
            };
            let NodeKind::Boundary { role, .. } = graph.nodes[boundary].kind else {
                unreachable!()
            };
            let what = match role {
                BoundaryRole::Source => "supplied_kg",
                BoundaryRole::Atmosphere => "exhausted_kg",
            };
            e.account = Some(Account {
                unknown: push(format!("{}.{what}", e.name)),
                into_circuit_sign: sign,
                role,
            });
        }
        if energy_accounting {
            for ch in chambers.iter_mut() {
                ch.work = Some(push(format!("{}.work_j", ch.name)));
                ch.heat_lost = Some(push(format!("{}.heat_lost_j", ch.name)));
            }
        }

        // Inputs: z, ż per moving chamber, then levers.
        let mut input_names = Vec::new();
        let mut ports = Vec::new();
        for (k, &ci) in bellows.iter().enumerate() {
            let name = chambers[ci].name.clone();
            input_names.push(format!("{name}.z_m"));
            input_names.push(format!("{name}.zdot_m_per_s"));
            ports.push(BellowsPort {
                name,
                chamber: ci,
                z_input: 2 * k,
                zdot_input: 2 * k + 1,
                hydraulic: None,
            });
        }
        // Hydraulic system (§4.5.1): unknowns after the air unknowns, ports after the bellows.
        let mut hydraulic = match &spec.hydraulic {
            Some(h) => Some(crate::hydraulic::compile::compile(
                h,
                &ctx,
                &ambient,
                &|n| graph.index.contains_key(n) || names.contains(n),
                var_kinds.len(),
            )?),
            None => None,
        };
        if let Some(h) = hydraulic.as_mut() {
            var_kinds.extend_from_slice(&h.var_kinds);
            unknown_names.extend(h.unknown_names.iter().cloned());
            let first_input = input_names.len();
            input_names.extend(h.assign_inputs(first_input));
            for (k, name) in h.port_names().enumerate() {
                ports.push(BellowsPort {
                    name: name.to_string(),
                    chamber: usize::MAX,
                    z_input: first_input + 2 * k,
                    zdot_input: first_input + 2 * k + 1,
                    hydraulic: Some(k),
                });
            }
        }
        let lever_base = input_names.len();
        for l in &levers {
            input_names.push(format!("{l}.lever_m"));
        }
        for e in elements.iter_mut() {
            if let Law::Iso {
                opening: Opening::Lever { input, .. },
                ..
            } = &mut e.law
            {
                *input += lever_base;
            }
        }
        for z in zones.iter_mut() {
            if let RootKind::Lever { input, .. } = &mut z.kind {
                *input += lever_base;
            }
        }

        let mut circuit = Circuit {
            file: file.to_string(),
            name: spec.name.clone(),
            gas,
            ambient,
            nodes: graph.nodes,
            chambers,
            bellows: ports,
            levers,
            elements,
            zones,
            var_kinds,
            unknown_names,
            input_names,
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
