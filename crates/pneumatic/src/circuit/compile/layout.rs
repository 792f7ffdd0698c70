//! The unknown and input layout: chamber states, the states the element laws own, the
//! air-accounting and energy-accounting states, then the inputs (z and ż of each moving chamber,
//! of each oil chamber of the hydraulic system, then the levers).

use pneumetro_dae::VarKind;

use super::graph::Graph;
use super::{Draft, DraftLaw};
use crate::circuit::model::*;
use crate::hydraulic::network::HydraulicNetwork;

/// The unknowns, inputs, elements and zones allocated so far, in order.
#[derive(Default)]
pub(super) struct Layout {
    pub(super) var_kinds: Vec<VarKind>,
    pub(super) unknown_names: Vec<String>,
    pub(super) input_names: Vec<String>,
    pub(super) ports: Vec<BellowsPort>,
    pub(super) elements: Vec<Element>,
    pub(super) zones: Vec<Zone>,
    /// Discretised pipes so far (each has a scratch slot in the workspace).
    n_pipe_scratch: usize,
}

impl Layout {
    /// Adds a differential unknown; returns its index.
    fn push(&mut self, name: String) -> usize {
        self.var_kinds.push(VarKind::Differential);
        self.unknown_names.push(name);
        self.unknown_names.len() - 1
    }

    /// M, U and, with a lumped wall, T_w of every chamber.
    pub(super) fn chamber_states(&mut self, chambers: &mut [Chamber]) {
        for ch in chambers.iter_mut() {
            ch.mass = self.push(format!("{}.mass_kg", ch.name));
            ch.energy = self.push(format!("{}.internal_energy_j", ch.name));
            if ch.heat.has_wall() {
                ch.wall = Some(self.push(format!("{}.wall_temperature_k", ch.name)));
            }
        }
    }

    /// The elements, with the unknowns their laws own, and their switching zones.
    pub(super) fn elements(&mut self, drafts: Vec<Draft>, q_small_kg_per_s: f64) {
        for d in drafts {
            let law = match d.law {
                DraftLaw::Ready(l) => l,
                DraftLaw::IncDiff { pipe, density } => Law::IncompressibleDifferential {
                    pipe,
                    density,
                    flow: self.push(format!("{}.mass_flow_kg_per_s", d.name)),
                },
                DraftLaw::FannoDiff {
                    table,
                    area_m2,
                    alpha_per_kg,
                } => Law::FannoDifferential {
                    table,
                    area_m2,
                    alpha_per_kg,
                    flow: self.push(format!("{}.mass_flow_kg_per_s", d.name)),
                },
                DraftLaw::Discretised(pipe) => {
                    let first = self.push(format!("{}.face0.mass_flow_kg_per_s", d.name));
                    for j in 0..=pipe.cells {
                        if j > 0 {
                            self.push(format!("{}.face{j}.mass_flow_kg_per_s", d.name));
                        }
                        if j < pipe.cells {
                            self.push(format!("{}.cell{j}.mass_kg", d.name));
                            self.push(format!("{}.cell{j}.energy_j", d.name));
                        }
                    }
                    self.n_pipe_scratch += 1;
                    Law::Discretised {
                        pipe: Box::new(pipe),
                        first,
                        scratch: self.n_pipe_scratch - 1,
                    }
                }
            };
            let zone = d.zone.map(|kind| {
                self.zones.push(Zone {
                    element: self.elements.len(),
                    kind,
                });
                self.zones.len() - 1
            });
            self.elements.push(Element {
                name: d.name,
                component: d.component,
                a: d.a,
                b: d.b,
                law,
                entry: d.entry,
                q_small_kg_per_s,
                zone,
                account: None,
            });
        }
    }

    /// The air supplied or exhausted through every element touching a boundary node.
    pub(super) fn accounts(&mut self, graph: &Graph) {
        for k in 0..self.elements.len() {
            let e = &self.elements[k];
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
            let unknown = self.push(format!("{}.{what}", e.name));
            self.elements[k].account = Some(Account {
                unknown,
                into_circuit_sign: sign,
                role,
            });
        }
    }

    /// The work p dV and the heat lost by every chamber.
    pub(super) fn energy_accounts(&mut self, chambers: &mut [Chamber]) {
        for ch in chambers.iter_mut() {
            ch.work = Some(self.push(format!("{}.work_j", ch.name)));
            ch.heat_lost = Some(self.push(format!("{}.heat_lost_j", ch.name)));
        }
    }

    /// Inputs z and ż of every moving chamber (`bellows`: their chamber indices).
    pub(super) fn bellows_ports(&mut self, chambers: &[Chamber], bellows: &[usize]) {
        for (k, &ci) in bellows.iter().enumerate() {
            let name = chambers[ci].name.clone();
            self.input_names.push(format!("{name}.z_m"));
            self.input_names.push(format!("{name}.zdot_m_per_s"));
            self.ports.push(BellowsPort {
                name,
                chamber: ci,
                z_input: 2 * k,
                zdot_input: 2 * k + 1,
                hydraulic: None,
            });
        }
    }

    /// The unknowns of the hydraulic system, then the inputs z and ż of its oil chambers.
    pub(super) fn hydraulic(&mut self, h: &mut HydraulicNetwork) {
        self.var_kinds.extend_from_slice(&h.var_kinds);
        self.unknown_names.extend(h.unknown_names.iter().cloned());
        let first_input = self.input_names.len();
        self.input_names.extend(h.assign_inputs(first_input));
        for (k, name) in h.port_names().enumerate() {
            self.ports.push(BellowsPort {
                name: name.to_string(),
                chamber: usize::MAX,
                z_input: first_input + 2 * k,
                zdot_input: first_input + 2 * k + 1,
                hydraulic: Some(k),
            });
        }
    }

    /// One input per lever, after the others: the valves' lever indices become input indices.
    pub(super) fn levers(&mut self, levers: &[String]) {
        let lever_base = self.input_names.len();
        for l in levers {
            self.input_names.push(format!("{l}.lever_m"));
        }
        for e in self.elements.iter_mut() {
            if let Law::Iso {
                opening: Opening::Lever { input, .. },
                ..
            } = &mut e.law
            {
                *input += lever_base;
            }
        }
        for z in self.zones.iter_mut() {
            if let RootKind::Lever { input, .. } = &mut z.kind {
                *input += lever_base;
            }
        }
    }
}
