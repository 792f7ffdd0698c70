//! The pneumatic circuit (crates/pneumatic) as the secondary system: its unknowns become a block
//! of the vehicle DAE, the vehicle's air springs are its bellows (matched by name) and the
//! vehicle's levers its lever inputs (matched by name).
//!
//! Static equilibrium: chambers joined by orifices and pipes form groups at a common pressure;
//! each group holding a bellows gets its pressure as a free parameter, fixed by its levelling
//! valves' levers being centred (or, without a valve, by its bellows sitting at nominal height).
//! A closed group without bellows and levelling valve (the cylinders and accumulators of a
//! pneumatic H2 circuit) keeps the air of its fill and sits at the pressure that air has at the
//! equilibrium's strokes and the ambient temperature; a hydraulic system sits at its static state
//! (`Circuit::initial_state`). Vehicle air springs are matched with every moving chamber of the
//! circuit (bellows, cylinder chambers, oil chambers).

use super::{EquilibriumCondition, EquilibriumParameter, PortState, Secondary, SecondaryColumn};
use crate::{Vehicle, VehicleError};
use pneumetro_dae::{EvalError, VarKind};
use pneumetro_pneumatic::CircuitWorkspace;
use pneumetro_pneumatic::circuit::spec::{CircuitSpec, HeatTransferSpec};
use pneumetro_pneumatic::circuit::{Circuit, Column};
use std::collections::HashMap;

/// Per-run changes to the circuit of the vehicle file.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PneumaticOptions {
    /// Heat-transfer coefficient h_eq of every chamber (thesis Eq. 2.13), W/K; 0 = adiabatic.
    /// None keeps the file's settings.
    pub heat_transfer_w_per_k: Option<f64>,
}

/// Mutable data: the circuit workspace and its input vector.
#[derive(Clone, Debug)]
pub struct PneumaticWorkspace {
    /// Circuit workspace.
    pub circuit: CircuitWorkspace,
    /// Circuit inputs (z, ż per bellows, then levers).
    pub inputs: Vec<f64>,
}

#[derive(Clone, Debug, PartialEq)]
struct Group {
    name: String,
    chambers: Vec<usize>,
    condition: EquilibriumCondition,
    initial_pa: f64,
    /// A closed group of cylinder chambers and tanks (no bellows, no levelling valve, e.g. an
    /// H2 circuit): its air mass is the file's fill (initial pressures at z = 0), not a free
    /// parameter; at equilibrium it sits at one pressure at the ambient temperature.
    sealed: bool,
}

/// The circuit attached to a vehicle's ports.
#[derive(Clone, Debug)]
pub struct PneumaticSecondary {
    circuit: Circuit,
    /// Circuit bellows of each vehicle air spring.
    bellows: Vec<usize>,
    /// (circuit input, vehicle lever) pairs.
    levers: Vec<(usize, usize)>,
    /// Local unknown of the force of each air spring (the chamber energy).
    force_unknown: Vec<usize>,
    groups: Vec<Group>,
    spec: CircuitSpec,
}

impl PneumaticSecondary {
    /// Reads the circuit of `vehicle` (file or inline table), applies `opts`, compiles it and
    /// matches its bellows and levers with the vehicle's air springs and levers.
    pub fn from_vehicle(vehicle: &Vehicle, opts: &PneumaticOptions) -> Result<Self, VehicleError> {
        let file = vehicle.file.as_str();
        let entry = vehicle.pneumatic.as_ref().ok_or_else(|| {
            VehicleError::invalid(file, "pneumatic", "the vehicle has no [pneumatic] section")
        })?;
        let (mut spec, circuit_file) = match (&entry.circuit_file, &entry.circuit) {
            (Some(f), None) => {
                let path = vehicle.folder.join(f);
                let spec: CircuitSpec = crate::spec::read_with_extends(&path)
                    .map_err(|e| e.to_string())
                    .and_then(|t| {
                        t.try_into()
                            .map_err(|e: toml::de::Error| format!("{}: {e}", path.display()))
                    })
                    .map_err(|e| VehicleError::invalid(file, "pneumatic, field circuit_file", e))?;
                (spec, path.display().to_string())
            }
            (None, Some(t)) => {
                let spec: CircuitSpec = t.clone().try_into().map_err(|e: toml::de::Error| {
                    VehicleError::invalid(file, "pneumatic.circuit", e.to_string())
                })?;
                (spec, format!("{file} [pneumatic.circuit]"))
            }
            _ => {
                return Err(VehicleError::invalid(
                    file,
                    "pneumatic",
                    "give exactly one of circuit_file and circuit",
                ));
            }
        };
        if let Some(h) = opts.heat_transfer_w_per_k {
            if !(h.is_finite() && h >= 0.0) {
                return Err(VehicleError::invalid(
                    file,
                    "heat_transfer_w_per_k",
                    format!("{h} must be finite and ≥ 0"),
                ));
            }
            let heat = if h == 0.0 {
                HeatTransferSpec::Adiabatic
            } else {
                HeatTransferSpec::Newton { h_w_per_k: h }
            };
            for c in &mut spec.chambers {
                c.heat_transfer = Some(heat);
            }
            for c in &mut spec.double_acting_cylinders {
                c.heat_transfer = Some(heat);
            }
        }
        let circuit = Circuit::compile(&spec, &circuit_file)
            .map_err(|e| VehicleError::invalid(file, "pneumatic", e.to_string()))?;
        Self::attach(vehicle, circuit, spec, &circuit_file)
    }

    fn attach(
        vehicle: &Vehicle,
        circuit: Circuit,
        spec: CircuitSpec,
        circuit_file: &str,
    ) -> Result<Self, VehicleError> {
        let file = vehicle.file.as_str();
        let mut bellows = Vec::new();
        for a in &vehicle.air_springs {
            let b = circuit.bellows_index(&a.name).ok_or_else(|| {
                VehicleError::invalid(
                    file,
                    format!("air spring `{}`", a.name),
                    format!("no bellows chamber of that name in the circuit {circuit_file}"),
                )
            })?;
            bellows.push(b);
        }
        for b in 0..circuit.n_bellows() {
            if !bellows.contains(&b) {
                return Err(VehicleError::invalid(
                    file,
                    "air springs",
                    format!(
                        "bellows `{}` of the circuit {circuit_file} has no air spring of that name",
                        circuit.bellows_name(b)
                    ),
                ));
            }
        }
        let mut levers = Vec::new();
        for name in circuit.lever_names() {
            let j = vehicle
                .levers
                .iter()
                .position(|l| &l.name == name)
                .ok_or_else(|| VehicleError::invalid(file, "levers", format!("lever `{name}` of the circuit {circuit_file} has no [[lever]] of that name")))?;
            levers.push((circuit.lever_input(name).unwrap_or_default(), j));
        }
        let force_unknown = bellows
            .iter()
            .map(|&b| circuit.bellows_force_unknown(b))
            .collect();
        let groups = groups(&circuit, &spec, vehicle, &bellows);
        Ok(Self {
            circuit,
            bellows,
            levers,
            force_unknown,
            groups,
            spec,
        })
    }

    /// The compiled circuit.
    pub fn circuit(&self) -> &Circuit {
        &self.circuit
    }

    /// The circuit description after the per-run options.
    pub fn spec(&self) -> &CircuitSpec {
        &self.spec
    }

    /// Circuit bellows of vehicle air spring k.
    pub fn bellows_of(&self, k: usize) -> usize {
        self.bellows[k]
    }

    fn fill_inputs(&self, ports: &PortState<'_>, inputs: &mut [f64]) {
        for (k, &b) in self.bellows.iter().enumerate() {
            inputs[self.circuit.bellows_z_input(b)] = ports.z[k];
            inputs[self.circuit.bellows_zdot_input(b)] = ports.zdot[k];
        }
        for &(i, j) in &self.levers {
            inputs[i] = ports.lever[j];
        }
    }

    /// Circuit inputs for the given port state (for logging with the circuit's own API).
    pub fn circuit_inputs(&self, ports: &PortState<'_>, ws: &mut PneumaticWorkspace) {
        let mut inputs = std::mem::take(&mut ws.inputs);
        self.fill_inputs(ports, &mut inputs);
        ws.inputs = inputs;
    }
}

/// Groups of chambers joined by orifices and pipes, with the condition fixing their pressure.
fn groups(
    circuit: &Circuit,
    spec: &CircuitSpec,
    vehicle: &Vehicle,
    bellows: &[usize],
) -> Vec<Group> {
    let n = circuit.n_chambers();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], i: usize) -> usize {
        let mut r = i;
        while p[r] != r {
            r = p[r];
        }
        p[i] = r;
        r
    }
    let idx = |name: &str| circuit.chamber_index(name);
    let links = spec
        .orifices
        .iter()
        .map(|o| (o.from.as_str(), o.to.as_str()))
        .chain(spec.pipes.iter().map(|p| (p.from.as_str(), p.to.as_str())));
    for (a, b) in links {
        if let (Some(a), Some(b)) = (idx(a), idx(b)) {
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            parent[ra] = rb;
        }
    }
    let mut by_root: HashMap<usize, Vec<usize>> = HashMap::new();
    for c in 0..n {
        let r = find(&mut parent, c);
        by_root.entry(r).or_default().push(c);
    }
    let mut roots: Vec<usize> = by_root.keys().copied().collect();
    roots.sort_unstable_by_key(|r| by_root[r][0]);
    let mut out = Vec::new();
    for r in roots {
        let chambers = by_root[&r].clone();
        let ports: Vec<usize> = (0..bellows.len())
            .filter(|&k| chambers.contains(&circuit.bellows_chamber(bellows[k])))
            .collect();
        if ports.is_empty() {
            continue;
        }
        let names: Vec<&str> = chambers.iter().map(|&c| circuit.chamber_name(c)).collect();
        let mut levers: Vec<usize> = spec
            .levelling_valves
            .iter()
            .filter(|v| names.contains(&v.chamber.as_str()))
            .filter_map(|v| vehicle.levers.iter().position(|l| l.name == v.lever))
            .collect();
        levers.sort_unstable();
        levers.dedup();
        let has_bellows = names.iter().any(|n| {
            spec.chambers.iter().any(|c| {
                c.name == *n && c.kind == pneumetro_pneumatic::circuit::spec::ChamberKind::Bellows
            })
        });
        let sealed = levers.is_empty() && !has_bellows;
        let condition = if levers.is_empty() {
            EquilibriumCondition::PortsNominal(ports)
        } else {
            EquilibriumCondition::LeversCentred(levers)
        };
        // start from the weight share of the carbody on these air springs
        let share = vehicle.model.total_mass_kg() * vehicle.model.gravity().norm()
            / vehicle.air_springs.len().max(1) as f64;
        out.push(Group {
            name: names.join("+"),
            chambers,
            condition,
            initial_pa: circuit.ambient().pressure_pa + 0.6 * share / 0.13,
            sealed,
        });
    }
    out
}

impl Secondary for PneumaticSecondary {
    type Workspace = PneumaticWorkspace;

    fn n_unknowns(&self) -> usize {
        self.circuit.n_unknowns()
    }
    fn var_kinds(&self) -> &[VarKind] {
        self.circuit.var_kinds()
    }
    fn unknown_names(&self) -> Vec<String> {
        self.circuit.unknown_names().to_vec()
    }
    fn workspace(&self) -> PneumaticWorkspace {
        PneumaticWorkspace {
            circuit: self.circuit.workspace(),
            inputs: vec![0.0; self.circuit.n_inputs()],
        }
    }
    fn port_forces(
        &self,
        y: &[f64],
        ports: &PortState<'_>,
        ws: &mut PneumaticWorkspace,
        forces: &mut [f64],
    ) -> Result<(), EvalError> {
        self.fill_inputs(ports, &mut ws.inputs);
        for (k, &b) in self.bellows.iter().enumerate() {
            forces[k] = self.circuit.bellows_force(b, y, &ws.inputs).force_n;
        }
        Ok(())
    }
    fn residual(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        ports: &PortState<'_>,
        ws: &mut PneumaticWorkspace,
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        self.fill_inputs(ports, &mut ws.inputs);
        self.circuit
            .residual(t, y, yp, &ws.inputs, &mut ws.circuit, r)
    }
    fn pattern_entries(&self) -> Vec<(usize, SecondaryColumn)> {
        let mut input_map: HashMap<usize, SecondaryColumn> = HashMap::new();
        for (k, &b) in self.bellows.iter().enumerate() {
            input_map.insert(self.circuit.bellows_z_input(b), SecondaryColumn::PortZ(k));
            input_map.insert(
                self.circuit.bellows_zdot_input(b),
                SecondaryColumn::PortZdot(k),
            );
        }
        for &(i, j) in &self.levers {
            input_map.insert(i, SecondaryColumn::Lever(j));
        }
        self.circuit
            .pattern_entries()
            .iter()
            .filter_map(|&(row, col)| match col {
                Column::Unknown(i) => Some((row, SecondaryColumn::Unknown(i))),
                Column::Input(k) => input_map.get(&k).map(|c| (row, *c)),
            })
            .collect()
    }
    fn force_dependencies(&self, port: usize) -> Vec<usize> {
        vec![self.force_unknown[port]]
    }
    fn num_roots(&self) -> usize {
        self.circuit.num_roots()
    }
    fn roots(&self, y: &[f64], ports: &PortState<'_>, ws: &mut PneumaticWorkspace, g: &mut [f64]) {
        self.fill_inputs(ports, &mut ws.inputs);
        self.circuit.roots(y, &ws.inputs, &mut ws.circuit, g);
    }
    fn root_names(&self) -> Vec<String> {
        self.circuit
            .root_info()
            .into_iter()
            .map(|r| format!("{} ({})", r.element, r.description))
            .collect()
    }
    /// Every switching zone of the circuit opens a valve at the edge of its characteristic:
    /// the edge is the last zero of the table (dead band of a levelling valve, engage point of
    /// a safety valve, set point of a differential valve, cracking pressure of a check valve;
    /// thesis §2.4, Fig. 2.22), so the flow of the switched element is zero at the root and
    /// the mass and energy rows are continuous across the switch (C0; their slope in the
    /// lever or Δp jumps).
    fn switches_are_continuous(&self) -> bool {
        true
    }
    fn handle_roots(&self, fired: &[i8], ws: &mut PneumaticWorkspace) -> bool {
        self.circuit.handle_roots(fired, &mut ws.circuit)
    }
    fn update_modes(&self, y: &[f64], ports: &PortState<'_>, ws: &mut PneumaticWorkspace) {
        self.fill_inputs(ports, &mut ws.inputs);
        self.circuit.update_modes(y, &ws.inputs, &mut ws.circuit);
    }
    fn equilibrium_parameters(&self) -> Vec<EquilibriumParameter> {
        self.groups
            .iter()
            .filter(|g| !g.sealed)
            .map(|g| EquilibriumParameter {
                name: format!("{}.pressure_pa", g.name),
                scale: 1e5,
                initial: g.initial_pa,
                condition: g.condition.clone(),
            })
            .collect()
    }
    fn equilibrium_state(
        &self,
        p: &[f64],
        ports: &PortState<'_>,
        ws: &mut PneumaticWorkspace,
        y: &mut [f64],
    ) -> Result<(), EvalError> {
        self.fill_inputs(ports, &mut ws.inputs);
        let mut yp = vec![0.0; y.len()];
        self.circuit
            .initial_state(&ws.inputs, &mut ws.circuit, y, &mut yp)?;
        let gas = self.circuit.gas();
        let t_a = self.circuit.ambient().temperature_k;
        // sealed groups: the fill's air mass (the file's state at z = 0) at one pressure
        let mut fill: Vec<f64> = Vec::new();
        if self.groups.iter().any(|g| g.sealed) {
            let zero = vec![0.0; ws.inputs.len()];
            let mut y0 = vec![0.0; y.len()];
            let mut yp0 = vec![0.0; y.len()];
            let mut cws = self.circuit.workspace();
            self.circuit
                .initial_state(&zero, &mut cws, &mut y0, &mut yp0)?;
            fill = y0;
        }
        let volume = |c: usize, y: &mut [f64], inputs: &[f64]| {
            let (_, u) = self.circuit.chamber_unknowns(c);
            let keep = y[u];
            y[u] = 1.0;
            let v = (gas.gamma - 1.0) / self.circuit.chamber_pressure(c, y, inputs);
            y[u] = keep;
            v
        };
        for g in self.groups.iter().filter(|g| g.sealed) {
            let mass: f64 = g
                .chambers
                .iter()
                .map(|&c| fill[self.circuit.chamber_unknowns(c).0])
                .sum();
            let v_total: f64 = g.chambers.iter().map(|&c| volume(c, y, &ws.inputs)).sum();
            let pg = mass * gas.gas_constant_j_per_kg_k * t_a / v_total;
            for &c in &g.chambers {
                let (m, u) = self.circuit.chamber_unknowns(c);
                let v = volume(c, y, &ws.inputs);
                y[m] = pg * v / (gas.gas_constant_j_per_kg_k * t_a);
                y[u] = pg * v / (gas.gamma - 1.0);
            }
        }
        for (g, &pg) in self.groups.iter().filter(|g| !g.sealed).zip(p) {
            if !(pg.is_finite() && pg > 0.0) {
                return Err(EvalError::Recoverable(format!(
                    "group `{}`: pressure {pg} Pa",
                    g.name
                )));
            }
            for &c in &g.chambers {
                let (m, u) = self.circuit.chamber_unknowns(c);
                // volume at the current z: p = (γ − 1) U / V read back with U = 1 J
                let keep = y[u];
                y[u] = 1.0;
                let v = (gas.gamma - 1.0) / self.circuit.chamber_pressure(c, y, &ws.inputs);
                y[u] = keep;
                y[m] = pg * v / (gas.gas_constant_j_per_kg_k * t_a);
                y[u] = pg * v / (gas.gamma - 1.0);
            }
        }
        Ok(())
    }
    fn log_names(&self) -> Vec<String> {
        self.circuit
            .log_channels()
            .iter()
            .map(|c| c.name.clone())
            .collect()
    }
    fn log_values(
        &self,
        y: &[f64],
        ports: &PortState<'_>,
        ws: &mut PneumaticWorkspace,
        out: &mut [f64],
    ) {
        self.fill_inputs(ports, &mut ws.inputs);
        let _ = self
            .circuit
            .log_values(0.0, y, &ws.inputs, &mut ws.circuit, out);
    }
}
