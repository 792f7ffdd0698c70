//! Validation of a [`HydraulicSpec`] and compilation into a [`HydraulicNetwork`]: names, ranges,
//! line ports, junction and component topology, the unknown layout and the log channels.
//! Errors name the file, the component, the field and the allowed range.

use std::collections::HashMap;

use pneumetro_dae::VarKind;

use super::accumulator::Accumulator;
use super::fluid::Oil;
use super::junction::Junction;
use super::line::HydraulicLine;
use super::network::*;
use super::oil_chamber::OilChamber;
use super::spec::HydraulicSpec;
use crate::circuit::compile::{Ctx, PressureFields};
use crate::circuit::spec::CylinderSide;
use crate::error::BuildError;
use crate::gas::Ambient;

/// Allowed bulk moduli [Pa]: from oil with entrained air to well above any liquid.
pub const BULK_MODULUS_RANGE_PA: (f64, f64) = (1e6, 1e10);

/// Names of the two chambers of a double-acting cylinder called `name`.
pub fn cylinder_chamber_names(name: &str) -> (String, String) {
    (format!("{name}_compression"), format!("{name}_rebound"))
}

/// Compiles the hydraulic system; `taken(name)` tells whether the pneumatic part already uses a
/// name, `first` is the circuit-local index of the block's first unknown.
pub(crate) fn compile(
    spec: &HydraulicSpec,
    ctx: &Ctx,
    ambient: &Ambient,
    taken: &dyn Fn(&str) -> bool,
    first: usize,
) -> Result<HydraulicNetwork, BuildError> {
    let h = "hydraulic";
    let fields = PressureFields {
        absolute: spec.fill_pressure_pa,
        gauge: spec.fill_gauge_pressure_pa,
        abs_field: "fill_pressure_pa",
        gauge_field: "fill_gauge_pressure_pa",
    };
    let Some(fill) = ctx.pressure(h, fields, ambient.pressure_pa)? else {
        return Err(ctx.missing(
            h,
            "fill_gauge_pressure_pa",
            "(or `fill_pressure_pa`): the oil pressure of every node at z = 0 (p0 of thesis Table 4.6)",
        ));
    };
    let fl = &spec.fluid;
    let rho = ctx.check(
        "hydraulic.fluid",
        "density_kg_per_m3",
        fl.density_kg_per_m3,
        (100.0..=3000.0).contains(&fl.density_kg_per_m3),
        "100 <= ρ <= 3000 kg/m³",
    )?;
    let (bmin, bmax) = BULK_MODULUS_RANGE_PA;
    let beta = ctx.check(
        "hydraulic.fluid",
        "bulk_modulus_pa",
        fl.bulk_modulus_pa,
        (bmin..=bmax).contains(&fl.bulk_modulus_pa),
        "1e6 <= β <= 1e10 Pa (mineral oil: about 1e9 to 2e9 Pa)",
    )?;
    let nu = ctx.check(
        "hydraulic.fluid",
        "kinematic_viscosity_m2_per_s",
        fl.kinematic_viscosity_m2_per_s,
        fl.kinematic_viscosity_m2_per_s > 0.0 && fl.kinematic_viscosity_m2_per_s <= 1e-2,
        "0 < ν <= 1e-2 m²/s",
    )?;
    let oil = Oil {
        density_kg_per_m3: rho,
        reference_pressure_pa: fill,
        bulk_modulus_pa: beta,
        kinematic_viscosity_m2_per_s: nu,
    };

    // Names: unique among themselves and against the pneumatic part.
    let mut names: Vec<String> = Vec::new();
    for c in &spec.cylinders {
        let (a, b) = cylinder_chamber_names(&c.name);
        names.extend([c.name.clone(), a, b]);
    }
    names.extend(spec.chambers.iter().map(|c| c.name.clone()));
    names.extend(spec.accumulators.iter().map(|c| c.name.clone()));
    names.extend(spec.junctions.iter().map(|c| c.name.clone()));
    names.extend(spec.lines.iter().map(|c| c.name.clone()));
    let mut seen: HashMap<&str, ()> = HashMap::new();
    for n in &names {
        if n.is_empty() {
            return Err(ctx.missing(
                "hydraulic (unnamed)",
                "name",
                "(a non-empty component name)",
            ));
        }
        if seen.insert(n.as_str(), ()).is_some() || taken(n) {
            return Err(BuildError::DuplicateName {
                file: ctx.file.into(),
                component: n.as_str().into(),
            });
        }
    }

    // Chambers.
    let mut chambers: Vec<ChamberEntry> = Vec::new();
    let mut chamber = |name: String, c: OilChamber| {
        chambers.push(ChamberEntry {
            name,
            chamber: c,
            mass: 0,
            port: None,
        })
    };
    for s in &spec.cylinders {
        let c = s.name.as_str();
        let bore = ctx.positive(c, "bore_diameter_m", s.bore_diameter_m)?;
        let rod = ctx.check(
            c,
            "rod_diameter_m",
            s.rod_diameter_m,
            s.rod_diameter_m > 0.0 && s.rod_diameter_m < bore,
            "0 < rod_diameter_m < bore_diameter_m",
        )?;
        let vc = ctx.positive(c, "compression_volume_m3", s.compression_volume_m3)?;
        let vr = ctx.positive(c, "rebound_volume_m3", s.rebound_volume_m3)?;
        let a_comp = std::f64::consts::PI * bore * bore / 4.0;
        let a_reb = a_comp - std::f64::consts::PI * rod * rod / 4.0;
        let (nc, nr) = cylinder_chamber_names(c);
        chamber(
            nc,
            OilChamber {
                volume_m3: vc,
                signed_area_m2: a_comp,
            },
        );
        chamber(
            nr,
            OilChamber {
                volume_m3: vr,
                signed_area_m2: -a_reb,
            },
        );
    }
    for s in &spec.chambers {
        let c = s.name.as_str();
        let v = ctx.positive(c, "volume_m3", s.volume_m3)?;
        let area = match (s.piston_area_m2, s.side) {
            (None, None) => 0.0,
            (Some(a), Some(side)) => {
                let a = ctx.positive(c, "piston_area_m2", a)?;
                match side {
                    CylinderSide::Cap => a,
                    CylinderSide::Rod => -a,
                }
            }
            (Some(_), None) => {
                return Err(ctx.missing(c, "side", "with `piston_area_m2` (\"cap\" or \"rod\")"));
            }
            (None, Some(_)) => {
                return Err(ctx.missing(c, "piston_area_m2", "with `side` (m²)"));
            }
        };
        chamber(
            c.to_string(),
            OilChamber {
                volume_m3: v,
                signed_area_m2: area,
            },
        );
    }
    let mut accumulators = Vec::new();
    for s in &spec.accumulators {
        let c = s.name.as_str();
        let v = ctx.positive(c, "gas_volume_m3", s.gas_volume_m3)?;
        let g = s.gas_gamma.unwrap_or(1.4);
        let g = ctx.check(c, "gas_gamma", g, g > 1.0 && g <= 2.0, "1 < γ <= 2")?;
        accumulators.push(AccumulatorEntry {
            name: c.to_string(),
            accumulator: Accumulator {
                gas_volume_m3: v,
                fill_pressure_pa: fill,
                gamma: g,
            },
            gas: 0,
        });
    }
    let mut junctions: Vec<JunctionEntry> = spec
        .junctions
        .iter()
        .map(|s| JunctionEntry {
            name: s.name.clone(),
            junction: Junction {
                lines: Vec::new(),
                admittance_sum_m: 0.0,
            },
            pressure: 0,
        })
        .collect();

    // Lines.
    let resolve = |c: &str, field: &str, name: &str| -> Result<HydraulicNode, BuildError> {
        if let Some(i) = chambers.iter().position(|x| x.name == name) {
            return Ok(HydraulicNode::Chamber(i));
        }
        if let Some(i) = accumulators.iter().position(|x| x.name == name) {
            return Ok(HydraulicNode::Accumulator(i));
        }
        if let Some(i) = junctions.iter().position(|x| x.name == name) {
            return Ok(HydraulicNode::Junction(i));
        }
        let mut known: Vec<&str> = chambers
            .iter()
            .map(|x| x.name.as_str())
            .chain(accumulators.iter().map(|x| x.name.as_str()))
            .chain(junctions.iter().map(|x| x.name.as_str()))
            .collect();
        known.sort_unstable();
        Err(BuildError::UnknownNode {
            file: ctx.file.into(),
            component: c.into(),
            field: field.into(),
            name: name.into(),
            known: format!("hydraulic nodes: {}", known.join(", ")).into(),
        })
    };
    let mut lines = Vec::new();
    for s in &spec.lines {
        let c = s.name.as_str();
        let a = resolve(c, "from", &s.from)?;
        let b = resolve(c, "to", &s.to)?;
        if a == b {
            return Err(ctx.topology(c, format!("connects node `{}` to itself", s.from)));
        }
        let len = ctx.positive(c, "length_m", s.length_m)?;
        let d = ctx.positive(c, "diameter_m", s.diameter_m)?;
        let z = ctx.non_negative(c, "loss_coefficient", s.loss_coefficient.unwrap_or(0.0))?;
        lines.push(LineEntry {
            name: c.to_string(),
            line: HydraulicLine::new(len, d, z, rho, nu),
            a,
            b,
            flow: 0,
        });
    }
    for (k, l) in lines.iter().enumerate() {
        for (node, sign) in [(l.a, -1.0), (l.b, 1.0)] {
            if let HydraulicNode::Junction(j) = node {
                junctions[j].junction.lines.push((k, sign));
                junctions[j].junction.admittance_sum_m += l.line.admittance_m();
            }
        }
    }
    for j in &junctions {
        if j.junction.lines.len() < 2 {
            return Err(ctx.topology(
                &j.name,
                format!(
                    "a junction joins at least two lines ({} line ends at it)",
                    j.junction.lines.len()
                ),
            ));
        }
    }

    // Connected parts.
    let index = |n: HydraulicNode| match n {
        HydraulicNode::Chamber(i) => i,
        HydraulicNode::Accumulator(i) => chambers.len() + i,
        HydraulicNode::Junction(i) => chambers.len() + accumulators.len() + i,
    };
    let all: Vec<HydraulicNode> = (0..chambers.len())
        .map(HydraulicNode::Chamber)
        .chain((0..accumulators.len()).map(HydraulicNode::Accumulator))
        .chain((0..junctions.len()).map(HydraulicNode::Junction))
        .collect();
    let mut parent: Vec<usize> = (0..all.len()).collect();
    fn find(p: &mut [usize], i: usize) -> usize {
        let mut r = i;
        while p[r] != r {
            r = p[r];
        }
        p[i] = r;
        r
    }
    for l in &lines {
        let (ra, rb) = (find(&mut parent, index(l.a)), find(&mut parent, index(l.b)));
        parent[ra] = rb;
    }
    let mut by_root: Vec<(usize, Vec<HydraulicNode>)> = Vec::new();
    for &n in &all {
        let r = find(&mut parent, index(n));
        match by_root.iter_mut().find(|(root, _)| *root == r) {
            Some((_, v)) => v.push(n),
            None => by_root.push((r, vec![n])),
        }
    }
    let components: Vec<Vec<HydraulicNode>> = by_root.into_iter().map(|(_, v)| v).collect();
    for comp in &components {
        if comp.iter().all(|n| matches!(n, HydraulicNode::Junction(_))) {
            let HydraulicNode::Junction(j) = comp[0] else {
                unreachable!()
            };
            return Err(ctx.topology(
                &junctions[j].name,
                "the lines of this junction reach no oil chamber or accumulator: its pressure would be undetermined",
            ));
        }
    }

    // Unknowns.
    let mut var_kinds = Vec::new();
    let mut unknown_names = Vec::new();
    let mut push = |name: String, kind: VarKind| -> usize {
        var_kinds.push(kind);
        unknown_names.push(name);
        first + var_kinds.len() - 1
    };
    for c in chambers.iter_mut() {
        c.mass = push(format!("{}.oil_mass_kg", c.name), VarKind::Differential);
    }
    for a in accumulators.iter_mut() {
        a.gas = push(format!("{}.gas_volume_m3", a.name), VarKind::Differential);
    }
    for l in lines.iter_mut() {
        l.flow = push(
            format!("{}.mass_flow_kg_per_s", l.name),
            VarKind::Differential,
        );
    }
    for j in junctions.iter_mut() {
        j.pressure = push(format!("{}.pressure_pa", j.name), VarKind::Algebraic);
    }
    let mut ports = Vec::new();
    for (i, c) in chambers.iter_mut().enumerate() {
        if c.chamber.is_moving() {
            c.port = Some(ports.len());
            ports.push(PortEntry {
                chamber: i,
                z_input: usize::MAX,
            });
        }
    }

    let mut logs = Vec::new();
    for (i, c) in chambers.iter().enumerate() {
        logs.push((
            format!("{}.pressure_pa", c.name),
            "Pa",
            HydraulicLog::ChamberPressure(i),
        ));
    }
    for (i, a) in accumulators.iter().enumerate() {
        logs.push((
            format!("{}.pressure_pa", a.name),
            "Pa",
            HydraulicLog::AccumulatorPressure(i),
        ));
        logs.push((
            format!("{}.gas_volume_m3", a.name),
            "m^3",
            HydraulicLog::AccumulatorGasVolume(i),
        ));
    }
    for (i, l) in lines.iter().enumerate() {
        logs.push((
            format!("{}.mass_flow_kg_per_s", l.name),
            "kg/s",
            HydraulicLog::LineFlow(i),
        ));
    }
    for (i, j) in junctions.iter().enumerate() {
        logs.push((
            format!("{}.pressure_pa", j.name),
            "Pa",
            HydraulicLog::JunctionPressure(i),
        ));
        logs.push((
            format!("{}.imbalance_kg_per_s", j.name),
            "kg/s",
            HydraulicLog::JunctionImbalance(i),
        ));
    }
    logs.push(("oil.stored_kg".into(), "kg", HydraulicLog::StoredOil));

    Ok(HydraulicNetwork {
        oil,
        ambient_pa: ambient.pressure_pa,
        chambers,
        accumulators,
        lines,
        junctions,
        ports,
        components,
        var_kinds,
        unknown_names,
        first,
        logs,
    })
}

impl HydraulicNetwork {
    /// Sets the circuit input index of each port's stroke z (ż follows at +1); returns the
    /// input names added, two per port.
    pub(crate) fn assign_inputs(&mut self, first_input: usize) -> Vec<String> {
        let mut names = Vec::new();
        for (k, p) in self.ports.iter_mut().enumerate() {
            p.z_input = first_input + 2 * k;
            let n = &self.chambers[p.chamber].name;
            names.push(format!("{n}.z_m"));
            names.push(format!("{n}.zdot_m_per_s"));
        }
        names
    }
}
