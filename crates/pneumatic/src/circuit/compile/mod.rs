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
use crate::table::MonotoneCubic;

mod chamber;
mod ctx;
mod graph;
mod iso;
mod orifice;
mod pipe;
mod settings;
mod source;

pub(crate) use ctx::{Ctx, PressureFields};
pub(crate) use pipe::loss_budget;

use graph::Graph;
use iso::{iso_fields, iso_from, lever_iso};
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

/// Lever table of a levelling valve: conductance ≥ 0, zero at lever 0, non-increasing for
/// lever ≤ 0 and non-decreasing for lever ≥ 0. Returns the table and the dead-band edges
/// (largest zero plateau around 0) as (exhaust edge ≤ 0, supply edge ≥ 0).
fn levelling_table(
    ctx: &Ctx,
    c: &str,
    t: &LeverTableSpec,
) -> Result<(MonotoneCubic, f64, f64), BuildError> {
    let f = "conductance_table";
    let tab = ctx.table_shape(c, f, &t.lever_m, &t.conductance_m3_per_s_pa)?;
    let (x, y) = (&t.lever_m, &t.conductance_m3_per_s_pa);
    for (i, v) in y.iter().enumerate() {
        if *v < 0.0 {
            return Err(ctx.table(c, f, format!("conductance {i} = {v} must be >= 0")));
        }
    }
    if tab.value(0.0) != 0.0 {
        return Err(ctx.table(
            c,
            f,
            "the conductance must be 0 at lever 0 (valve closed at nominal height)",
        ));
    }
    for i in 1..x.len() {
        let (x0, x1) = (x[i - 1], x[i]);
        if x1 <= 0.0 && y[i] > y[i - 1] {
            return Err(ctx.table(
                c,
                f,
                format!("not monotone in the lever: for lever <= 0 the conductance must not increase with the lever (entries {} and {i})", i - 1),
            ));
        }
        if x0 >= 0.0 && y[i] < y[i - 1] {
            return Err(ctx.table(
                c,
                f,
                format!("not monotone in the lever: for lever >= 0 the conductance must not decrease with the lever (entries {} and {i})", i - 1),
            ));
        }
    }
    // Dead-band edges: the zero plateau containing 0.
    let mut supply = f64::INFINITY;
    let mut exhaust = f64::NEG_INFINITY;
    for i in 0..x.len() {
        if x[i] >= 0.0 && y[i] > 0.0 {
            supply = if i > 0 { x[i - 1].max(0.0) } else { 0.0 };
            break;
        }
    }
    for i in (0..x.len()).rev() {
        if x[i] <= 0.0 && y[i] > 0.0 {
            exhaust = if i + 1 < x.len() {
                x[i + 1].min(0.0)
            } else {
                0.0
            };
            break;
        }
    }
    Ok((tab, exhaust, supply))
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
    drafts: Vec<Draft>,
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
        let Compiler {
            ctx,
            settings,
            graph,
            mut chambers,
            bellows,
            mut drafts,
        } = c;
        let Settings {
            gas,
            ambient,
            q_small_kg_per_s: q_small,
            events,
            energy_accounting,
            ..
        } = settings;

        // Levers (inputs named by valves).
        let mut levers: Vec<String> = Vec::new();
        let mut lever_of = |name: &str| -> usize {
            if let Some(i) = levers.iter().position(|l| l == name) {
                i
            } else {
                levers.push(name.to_string());
                levers.len() - 1
            }
        };

        // Flow elements.
        for s in &spec.levelling_valves {
            let c = s.name.as_str();
            let ch = graph.chamber_node(c, "chamber", &s.chamber)?;
            let src = graph.node(c, "source", &s.source)?;
            let exh = graph.node(c, "exhaust", s.exhaust.as_deref().unwrap_or(ATMOSPHERE))?;
            graph.pair(c, src, ch)?;
            graph.pair(c, ch, exh)?;
            let orifice = iso_from(&ctx, c, lever_iso!(s), false)?;
            let table = match (&s.conductance_table, s.dead_band_m) {
                (Some(_), Some(_)) => {
                    return Err(ctx.conflict(c, "`conductance_table` and `dead_band_m`"));
                }
                (Some(t), None) => {
                    if s.conductance_m3_per_s_pa.is_some() {
                        return Err(
                            ctx.conflict(c, "`conductance_table` and `conductance_m3_per_s_pa`")
                        );
                    }
                    t.clone()
                }
                (None, Some(db)) => {
                    let db = ctx.non_negative(c, "dead_band_m", db)?;
                    let full =
                        ctx.required(c, "full_opening_m", s.full_opening_m, "with `dead_band_m`")?;
                    let full = ctx.check(c, "full_opening_m", full, full > db, "> dead_band_m")?;
                    let cmax = ctx.required_positive(
                        c,
                        "conductance_m3_per_s_pa",
                        s.conductance_m3_per_s_pa,
                        "with `dead_band_m` (full-opening conductance)",
                    )?;
                    let mut lever = vec![-full, -db, db, full];
                    let mut cond = vec![cmax, 0.0, 0.0, cmax];
                    if db == 0.0 {
                        lever = vec![-full, 0.0, full];
                        cond = vec![cmax, 0.0, cmax];
                    }
                    LeverTableSpec {
                        lever_m: lever,
                        conductance_m3_per_s_pa: cond,
                    }
                }
                (None, None) => {
                    return Err(ctx.missing(
                        c,
                        "conductance_table",
                        "(or `dead_band_m`, `full_opening_m`, `conductance_m3_per_s_pa`)",
                    ));
                }
            };
            let (_, exhaust_edge, supply_edge) = levelling_table(&ctx, c, &table)?;
            // One-sided characteristics: the supply branch sees the lever ≥ 0 half of the table,
            // the exhaust branch the lever ≤ 0 half (both 0 at lever 0 and held beyond).
            let half = |positive: bool| -> Result<MonotoneCubic, BuildError> {
                let mut pts: Vec<(f64, f64)> = table
                    .lever_m
                    .iter()
                    .zip(&table.conductance_m3_per_s_pa)
                    .filter(|(x, _)| if positive { **x > 0.0 } else { **x < 0.0 })
                    .map(|(x, y)| (*x, *y))
                    .collect();
                pts.push((0.0, 0.0));
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                let (x, y): (Vec<f64>, Vec<f64>) = pts.into_iter().unzip();
                if x.len() < 2 {
                    return Err(ctx.table(
                        c,
                        "conductance_table",
                        format!(
                            "needs a point with lever {} 0",
                            if positive { ">" } else { "<" }
                        ),
                    ));
                }
                ctx.table_shape(c, "conductance_table", &x, &y)
            };
            let (supply_tab, exhaust_tab) = (half(true)?, half(false)?);
            let lever = lever_of(&s.lever);
            let entry = s.entry_temperature.unwrap_or_default();
            drafts.push(Draft {
                name: format!("{c}.supply"),
                component: c.into(),
                a: src,
                b: ch,
                law: DraftLaw::Ready(Law::Iso {
                    orifice,
                    opening: Opening::Lever {
                        input: lever,
                        table: supply_tab,
                    },
                }),
                entry,
                zone: (events && supply_edge.is_finite()).then_some(RootKind::Lever {
                    input: lever,
                    threshold_m: supply_edge,
                    sign: 1.0,
                }),
            });
            drafts.push(Draft {
                name: format!("{c}.exhaust"),
                component: c.into(),
                a: ch,
                b: exh,
                law: DraftLaw::Ready(Law::Iso {
                    orifice,
                    opening: Opening::Lever {
                        input: lever,
                        table: exhaust_tab,
                    },
                }),
                entry,
                zone: (events && exhaust_edge.is_finite()).then_some(RootKind::Lever {
                    input: lever,
                    threshold_m: exhaust_edge,
                    sign: -1.0,
                }),
            });
        }
        for s in &spec.safety_valves {
            let c = s.name.as_str();
            let ch = graph.chamber_node(c, "chamber", &s.chamber)?;
            let exh = graph.node(c, "exhaust", s.exhaust.as_deref().unwrap_or(ATMOSPHERE))?;
            graph.pair(c, ch, exh)?;
            let orifice = iso_from(&ctx, c, lever_iso!(s), false)?;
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
                    return Err(ctx.table(
                        c,
                        f,
                        format!("conductance {i} = {} must be >= 0", y[i]),
                    ));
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
            let lever = lever_of(&s.lever);
            drafts.push(Draft {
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
                zone: events.then_some(RootKind::Lever {
                    input: lever,
                    threshold_m: engage,
                    sign: -1.0,
                }),
            });
        }
        for s in &spec.differential_valves {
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
                drafts.push(Draft {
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
                    zone: (events && set > 0.0).then_some(RootKind::PressureDifference {
                        plus,
                        minus,
                        threshold_pa: set,
                    }),
                });
            }
        }
        for s in &spec.leaks {
            let c = s.name.as_str();
            let a = graph.chamber_node(c, "chamber", &s.chamber)?;
            let b = graph.node(c, "to", s.to.as_deref().unwrap_or(ATMOSPHERE))?;
            graph.pair(c, a, b)?;
            drafts.push(Draft {
                name: c.into(),
                component: c.into(),
                a,
                b,
                law: DraftLaw::Ready(Law::Iso {
                    orifice: iso_from(&ctx, c, iso_fields!(s), true)?,
                    opening: Opening::Fixed,
                }),
                entry: EntryTemperature::Upstream,
                zone: None,
            });
        }
        for s in &spec.check_valves {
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
            drafts.push(Draft {
                name: c.into(),
                component: c.into(),
                a,
                b,
                law: DraftLaw::Ready(Law::CheckValve {
                    orifice: iso_from(&ctx, c, iso_fields!(s), true)?,
                    cracking_pa: cracking,
                    span_pa: span,
                }),
                entry: s.entry_temperature.unwrap_or_default(),
                zone: (events && cracking > 0.0).then_some(RootKind::PressureDifference {
                    plus: a,
                    minus: b,
                    threshold_pa: cracking,
                }),
            });
        }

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
