//! The compiled hydraulic system: oil chambers, accumulators, lines and junctions with their
//! block of unknowns inside the circuit's (oil masses, gas volumes and line flows are
//! differential; junction pressures are index-1 algebraic), its rows, force ports, static
//! state, sparsity entries and logs. Nothing here allocates at evaluation time.

use pneumetro_dae::{EvalError, VarKind};

use super::accumulator::Accumulator;
use super::fluid::Oil;
use super::junction::Junction;
use super::line::HydraulicLine;
use super::oil_chamber::OilChamber;
use crate::circuit::{BellowsForce, Column};
use crate::regularise::is_positive;

/// A node of the hydraulic system.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HydraulicNode {
    /// Oil chamber (index into the chambers).
    Chamber(usize),
    /// Accumulator.
    Accumulator(usize),
    /// Junction.
    Junction(usize),
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ChamberEntry {
    pub name: String,
    pub chamber: OilChamber,
    /// Unknown m [kg].
    pub mass: usize,
    /// Force port, when the chamber moves.
    pub port: Option<usize>,
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct AccumulatorEntry {
    pub name: String,
    pub accumulator: Accumulator,
    /// Unknown V_g [m³].
    pub gas: usize,
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LineEntry {
    pub name: String,
    pub line: HydraulicLine,
    pub a: HydraulicNode,
    pub b: HydraulicNode,
    /// Unknown q [kg/s].
    pub flow: usize,
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct JunctionEntry {
    pub name: String,
    pub junction: Junction,
    /// Unknown p_j [Pa].
    pub pressure: usize,
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PortEntry {
    pub chamber: usize,
    pub z_input: usize,
}

/// What a log channel of the hydraulic system shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum HydraulicLog {
    ChamberPressure(usize),
    AccumulatorPressure(usize),
    AccumulatorGasVolume(usize),
    LineFlow(usize),
    JunctionPressure(usize),
    JunctionImbalance(usize),
    StoredOil,
}

/// The compiled hydraulic system of a circuit (see [`super`]).
#[derive(Clone, Debug, PartialEq)]
pub struct HydraulicNetwork {
    pub(crate) oil: Oil,
    pub(crate) ambient_pa: f64,
    pub(crate) chambers: Vec<ChamberEntry>,
    pub(crate) accumulators: Vec<AccumulatorEntry>,
    pub(crate) lines: Vec<LineEntry>,
    pub(crate) junctions: Vec<JunctionEntry>,
    pub(crate) ports: Vec<PortEntry>,
    /// Nodes joined by lines (each with at least one chamber or accumulator).
    pub(crate) components: Vec<Vec<HydraulicNode>>,
    pub(crate) var_kinds: Vec<VarKind>,
    pub(crate) unknown_names: Vec<String>,
    /// Circuit-local index of the first unknown.
    pub(crate) first: usize,
    pub(crate) logs: Vec<(String, &'static str, HydraulicLog)>,
}

impl HydraulicNetwork {
    /// The oil.
    pub fn oil(&self) -> &Oil {
        &self.oil
    }

    /// Number of unknowns of the block.
    pub fn n_unknowns(&self) -> usize {
        self.var_kinds.len()
    }

    /// Circuit-local index of the block's first unknown.
    pub fn first_unknown(&self) -> usize {
        self.first
    }

    /// Names of the moving oil chambers (force ports), in port order.
    pub fn port_names(&self) -> impl Iterator<Item = &str> {
        self.ports
            .iter()
            .map(|p| self.chambers[p.chamber].name.as_str())
    }

    /// Names of the junctions.
    pub fn junction_names(&self) -> Vec<&str> {
        self.junctions.iter().map(|j| j.name.as_str()).collect()
    }

    /// Names of the lines.
    pub fn line_names(&self) -> Vec<&str> {
        self.lines.iter().map(|l| l.name.as_str()).collect()
    }

    /// Index of the node called `name`.
    pub fn node(&self, name: &str) -> Option<HydraulicNode> {
        if let Some(i) = self.chambers.iter().position(|c| c.name == name) {
            return Some(HydraulicNode::Chamber(i));
        }
        if let Some(i) = self.accumulators.iter().position(|c| c.name == name) {
            return Some(HydraulicNode::Accumulator(i));
        }
        self.junctions
            .iter()
            .position(|c| c.name == name)
            .map(HydraulicNode::Junction)
    }

    fn z(&self, chamber: usize, inputs: &[f64]) -> f64 {
        self.chambers[chamber]
            .port
            .map(|p| inputs[self.ports[p].z_input])
            .unwrap_or(0.0)
    }

    /// Pressure of `node` [Pa, absolute] from the circuit's unknowns and inputs.
    pub fn pressure(&self, node: HydraulicNode, y: &[f64], inputs: &[f64]) -> f64 {
        match node {
            HydraulicNode::Chamber(c) => {
                let e = &self.chambers[c];
                e.chamber
                    .pressure(&self.oil, y[e.mass], self.z(c, inputs))
                    .0
            }
            HydraulicNode::Accumulator(a) => {
                let e = &self.accumulators[a];
                e.accumulator.pressure(y[e.gas]).0
            }
            HydraulicNode::Junction(j) => y[self.junctions[j].pressure],
        }
    }

    /// Oil held by the system [kg]: chamber masses plus ρ₀ (V_g0 − V_g) in the accumulators
    /// (the oil that entered them since the fill; lines hold a constant amount, not counted).
    pub fn oil_mass_kg(&self, y: &[f64]) -> f64 {
        let rho = self.oil.density_kg_per_m3;
        self.chambers.iter().map(|c| y[c.mass]).sum::<f64>()
            + self
                .accumulators
                .iter()
                .map(|a| rho * (a.accumulator.gas_volume_m3 - y[a.gas]))
                .sum::<f64>()
    }

    /// Net mass flow into junction `j`, Σ sₖ qₖ [kg/s] (zero when the constraint holds).
    pub fn junction_imbalance(&self, j: usize, y: &[f64]) -> f64 {
        self.junctions[j]
            .junction
            .imbalance(|k| y[self.lines[k].flow])
    }

    /// Mass flow of line `k` [kg/s].
    pub fn line_flow(&self, k: usize, y: &[f64]) -> f64 {
        y[self.lines[k].flow]
    }

    /// Rows of the block into `f` (the circuit's right-hand side vector): dm/dt, dV_g/dt and
    /// dq/dt for the differential unknowns, g_j for the junction pressures.
    pub(crate) fn rhs(&self, y: &[f64], inputs: &[f64], f: &mut [f64]) -> Result<(), EvalError> {
        for c in &self.chambers {
            f[c.mass] = 0.0;
        }
        for a in &self.accumulators {
            f[a.gas] = 0.0;
        }
        for j in &self.junctions {
            f[j.pressure] = 0.0;
        }
        for (i, c) in self.chambers.iter().enumerate() {
            let (v, _) = c.chamber.volume(self.z(i, inputs));
            let m = y[c.mass];
            if !(is_positive(v) && is_positive(m)) {
                return Err(EvalError::Recoverable(format!(
                    "oil chamber `{}` left its domain (mass {m:e} kg, volume {v:e} m³)",
                    c.name
                )));
            }
        }
        for a in &self.accumulators {
            if !is_positive(y[a.gas]) {
                return Err(EvalError::Recoverable(format!(
                    "accumulator `{}`: gas volume {:e} m³",
                    a.name, y[a.gas]
                )));
            }
        }
        let rho = self.oil.density_kg_per_m3;
        for l in &self.lines {
            let q = y[l.flow];
            let dp = self.pressure(l.a, y, inputs) - self.pressure(l.b, y, inputs);
            let dq = l.line.flow_derivative(dp, q);
            f[l.flow] = dq;
            for (node, sign) in [(l.a, -1.0), (l.b, 1.0)] {
                match node {
                    HydraulicNode::Chamber(c) => f[self.chambers[c].mass] += sign * q,
                    HydraulicNode::Accumulator(a) => f[self.accumulators[a].gas] -= sign * q / rho,
                    HydraulicNode::Junction(j) => {
                        let e = &self.junctions[j];
                        f[e.pressure] += sign * dq / e.junction.admittance_sum_m;
                    }
                }
            }
        }
        Ok(())
    }

    /// Static state at the inputs' strokes: in each connected part the oil of the fill (every
    /// node at the fill pressure p₀ with the chambers at z = 0) redistributed at one common
    /// pressure, accumulators on their adiabatic curve from the fill state, lines at rest.
    pub(crate) fn static_state(&self, inputs: &[f64], y: &mut [f64]) -> Result<(), EvalError> {
        let p0 = self.oil.reference_pressure_pa;
        let rho0 = self.oil.density_kg_per_m3;
        let beta = self.oil.bulk_modulus_pa;
        for comp in &self.components {
            // oil content minus its fill value, as a function of the common pressure p
            let excess = |p: f64| -> (f64, f64) {
                let rho = self.oil.density(p);
                let (mut f, mut df) = (0.0, 0.0);
                for n in comp {
                    match *n {
                        HydraulicNode::Chamber(c) => {
                            let ch = &self.chambers[c].chamber;
                            let v = ch.volume(self.z(c, inputs)).0;
                            f += rho * v - rho0 * ch.volume_m3;
                            df += rho * v / beta;
                        }
                        HydraulicNode::Accumulator(a) => {
                            let acc = &self.accumulators[a].accumulator;
                            let vg = acc.gas_volume_at(p);
                            f += rho0 * (acc.gas_volume_m3 - vg);
                            df += rho0 * vg / (acc.gamma * p);
                        }
                        HydraulicNode::Junction(_) => {}
                    }
                }
                (f, df)
            };
            for n in comp {
                if let HydraulicNode::Chamber(c) = *n {
                    let v = self.chambers[c].chamber.volume(self.z(c, inputs)).0;
                    if !is_positive(v) {
                        return Err(EvalError::Recoverable(format!(
                            "oil chamber `{}`: volume {v:e} m³ at the given stroke",
                            self.chambers[c].name
                        )));
                    }
                }
            }
            let mut p = p0;
            let mut converged = false;
            for _ in 0..100 {
                let (f, df) = excess(p);
                let step = f / df;
                let next = if p - step > 0.0 { p - step } else { 0.5 * p };
                if (next - p).abs() <= 1e-13 * p {
                    p = next;
                    converged = true;
                    break;
                }
                p = next;
            }
            if !converged {
                return Err(EvalError::Recoverable(
                    "hydraulic static state: the pressure iteration did not converge".into(),
                ));
            }
            let rho = self.oil.density(p);
            for n in comp {
                match *n {
                    HydraulicNode::Chamber(c) => {
                        let e = &self.chambers[c];
                        y[e.mass] = rho * e.chamber.volume(self.z(c, inputs)).0;
                    }
                    HydraulicNode::Accumulator(a) => {
                        let e = &self.accumulators[a];
                        y[e.gas] = e.accumulator.gas_volume_at(p);
                    }
                    HydraulicNode::Junction(j) => y[self.junctions[j].pressure] = p,
                }
            }
        }
        for l in &self.lines {
            y[l.flow] = 0.0;
        }
        Ok(())
    }

    /// Force of port `k` on its plates, F = A_s (p − p_a), and its derivatives (the force depends
    /// on the chamber's oil mass, reported as `energy_unknown`, and on the stroke).
    pub(crate) fn port_force(&self, k: usize, y: &[f64], inputs: &[f64]) -> BellowsForce {
        let port = &self.ports[k];
        let e = &self.chambers[port.chamber];
        let a = e.chamber.signed_area_m2;
        let (p, dpm, dpz) = e
            .chamber
            .pressure(&self.oil, y[e.mass], inputs[port.z_input]);
        BellowsForce {
            force_n: a * (p - self.ambient_pa),
            d_force_d_z: a * dpz,
            d_force_d_energy: a * dpm,
            energy_unknown: e.mass,
        }
    }

    /// Local unknown the force of port `k` depends on (the oil mass of its chamber).
    pub(crate) fn port_force_unknown(&self, k: usize) -> usize {
        self.chambers[self.ports[k].chamber].mass
    }

    /// Volume of port `k`'s chamber [m³].
    pub(crate) fn port_volume(&self, k: usize, inputs: &[f64]) -> f64 {
        let port = &self.ports[k];
        self.chambers[port.chamber]
            .chamber
            .volume(inputs[port.z_input])
            .0
    }

    fn node_columns(&self, n: HydraulicNode, out: &mut Vec<Column>) {
        match n {
            HydraulicNode::Chamber(c) => {
                out.push(Column::Unknown(self.chambers[c].mass));
                if let Some(p) = self.chambers[c].port {
                    out.push(Column::Input(self.ports[p].z_input));
                }
            }
            HydraulicNode::Accumulator(a) => out.push(Column::Unknown(self.accumulators[a].gas)),
            HydraulicNode::Junction(j) => out.push(Column::Unknown(self.junctions[j].pressure)),
        }
    }

    /// Structural entries (row, column) of the block's rows (diagonal included).
    pub(crate) fn pattern_entries(&self) -> Vec<(usize, Column)> {
        let mut out = Vec::new();
        for i in 0..self.n_unknowns() {
            out.push((self.first + i, Column::Unknown(self.first + i)));
        }
        for l in &self.lines {
            let mut cols = vec![Column::Unknown(l.flow)];
            self.node_columns(l.a, &mut cols);
            self.node_columns(l.b, &mut cols);
            for &c in &cols {
                out.push((l.flow, c));
            }
            for n in [l.a, l.b] {
                match n {
                    HydraulicNode::Chamber(c) => {
                        out.push((self.chambers[c].mass, Column::Unknown(l.flow)));
                    }
                    HydraulicNode::Accumulator(a) => {
                        out.push((self.accumulators[a].gas, Column::Unknown(l.flow)));
                    }
                    HydraulicNode::Junction(j) => {
                        for &c in &cols {
                            out.push((self.junctions[j].pressure, c));
                        }
                    }
                }
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// Typical magnitude of local unknown `i` of the block (absolute tolerances): the mass
    /// change of a chamber whose pressure changes by p₀ (m p₀/β), the fill gas volume, the flow
    /// at 1 m/s in the line, the fill pressure.
    pub(crate) fn unknown_scale(&self, i: usize, y0: &[f64]) -> f64 {
        let p0 = self.oil.reference_pressure_pa;
        let rho = self.oil.density_kg_per_m3;
        if let Some(c) = self.chambers.iter().find(|c| c.mass == i) {
            return y0[c.mass].abs() * p0 / self.oil.bulk_modulus_pa;
        }
        if let Some(a) = self.accumulators.iter().find(|a| a.gas == i) {
            return a.accumulator.gas_volume_m3;
        }
        if let Some(l) = self.lines.iter().find(|l| l.flow == i) {
            return rho * l.line.area_m2;
        }
        p0
    }

    /// Log channels: (name, unit).
    pub(crate) fn log_channels(&self) -> impl Iterator<Item = (&str, &'static str)> {
        self.logs.iter().map(|(n, u, _)| (n.as_str(), *u))
    }

    /// Value of log channel `i`.
    pub(crate) fn log_value(&self, i: usize, y: &[f64], inputs: &[f64]) -> f64 {
        match self.logs[i].2 {
            HydraulicLog::ChamberPressure(c) => self.pressure(HydraulicNode::Chamber(c), y, inputs),
            HydraulicLog::AccumulatorPressure(a) => {
                self.pressure(HydraulicNode::Accumulator(a), y, inputs)
            }
            HydraulicLog::AccumulatorGasVolume(a) => y[self.accumulators[a].gas],
            HydraulicLog::LineFlow(k) => y[self.lines[k].flow],
            HydraulicLog::JunctionPressure(j) => y[self.junctions[j].pressure],
            HydraulicLog::JunctionImbalance(j) => self.junction_imbalance(j, y),
            HydraulicLog::StoredOil => self.oil_mass_kg(y),
        }
    }
}
