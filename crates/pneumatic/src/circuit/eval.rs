//! Evaluation of the compiled circuit: the right-hand side f of dy/dt = f(t, y, inputs), the
//! residual F = y' − f of the DAE rows, bellows forces (Eq. 2.2) and the initial state. Nothing
//! here allocates.

use pneumetro_dae::EvalError;

use super::model::*;
use crate::chamber::balance::{enthalpy_flow_w, internal_energy_rate_w};
use crate::flow::discretised::{EndState, PipeScratch};
use crate::regularise::is_positive;
use crate::regularise::{reg_root, smooth_ramp, smooth_square, upwind_weight};

/// Mutable per-run data of a circuit: node states, flow accumulators, valve mode flags and the
/// scratch of discretised pipes. Created once by [`Circuit::workspace`].
#[derive(Clone, Debug)]
pub struct CircuitWorkspace {
    pub(crate) p: Vec<f64>,
    pub(crate) t: Vec<f64>,
    pub(crate) rho: Vec<f64>,
    pub(crate) mass_in: Vec<f64>,
    pub(crate) energy_in: Vec<f64>,
    /// Flow of each element at port a (a → b) [kg/s].
    pub(crate) flow_a: Vec<f64>,
    /// Flow of each element at port b (a → b) [kg/s].
    pub(crate) flow_b: Vec<f64>,
    /// Whether each switching zone is open.
    pub(crate) open: Vec<bool>,
    /// Whether `open` has been set from a state (by [`Circuit::update_modes`], or by the first
    /// evaluation after [`Circuit::workspace`]).
    pub(crate) modes_set: bool,
    pub(crate) pipes: Vec<PipeScratch>,
    pub(crate) f: Vec<f64>,
}

impl CircuitWorkspace {
    /// Whether switching zone `k` is open (valve opening active).
    pub fn zone_open(&self, k: usize) -> bool {
        self.open[k]
    }

    /// Mass flow of element `e` at its port a, from the last evaluation [kg/s].
    pub fn element_flow(&self, e: usize) -> f64 {
        self.flow_a[e]
    }
}

/// Force of a chamber with a moving wall on that wall and its partial derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BellowsForce {
    /// F = A_e(z)(p − p_a) [N] (Eq. 2.2), positive when the bellows pushes its plates apart.
    pub force_n: f64,
    /// ∂F/∂z [N/m] at fixed air state.
    pub d_force_d_z: f64,
    /// ∂F/∂U [N/J] with respect to the chamber's internal-energy unknown.
    pub d_force_d_energy: f64,
    /// Local index of that unknown (the force depends on no other unknown).
    pub energy_unknown: usize,
}

impl Circuit {
    /// A fresh workspace (allocates; once per run).
    pub fn workspace(&self) -> CircuitWorkspace {
        let nn = self.nodes.len();
        let ne = self.elements.len();
        let mut ws = CircuitWorkspace {
            p: vec![0.0; nn],
            t: vec![0.0; nn],
            rho: vec![0.0; nn],
            mass_in: vec![0.0; nn],
            energy_in: vec![0.0; nn],
            flow_a: vec![0.0; ne],
            flow_b: vec![0.0; ne],
            open: vec![false; self.zones.len()],
            modes_set: false,
            pipes: Vec::new(),
            f: vec![0.0; self.n_unknowns()],
        };
        for e in &self.elements {
            if let Law::Discretised { pipe, .. } = &e.law {
                ws.pipes.push(pipe.scratch());
            }
        }
        for (i, n) in self.nodes.iter().enumerate() {
            if let NodeKind::Boundary {
                pressure_pa,
                temperature_k,
                ..
            } = n.kind
            {
                ws.p[i] = pressure_pa;
                ws.t[i] = temperature_k;
                ws.rho[i] = self.gas.density(pressure_pa, temperature_k);
            }
        }
        ws
    }

    /// Initial state: chambers at their initial pressure and temperature with the wall at z given
    /// by `inputs`, walls at ambient temperature, flows zero, accounting zero; `yp` consistent
    /// (yp = f). Also sets the valve mode flags from the signs of the root functions.
    pub fn initial_state(
        &self,
        inputs: &[f64],
        ws: &mut CircuitWorkspace,
        y: &mut [f64],
        yp: &mut [f64],
    ) -> Result<(), EvalError> {
        y.fill(0.0);
        for c in &self.chambers {
            let z = c
                .bellows
                .map(|b| inputs[self.bellows[b].z_input])
                .unwrap_or(0.0);
            let (v, _) = c.geometry.volume(z);
            let m = self
                .gas
                .density(c.initial_pressure_pa, c.initial_temperature_k)
                * v;
            y[c.mass] = m;
            y[c.energy] = m * self.gas.cv() * c.initial_temperature_k;
            if let Some(w) = c.wall {
                y[w] = self.ambient.temperature_k;
            }
        }
        for e in &self.elements {
            if let Law::Discretised { pipe, first, .. } = &e.law {
                let end = |n: usize| match self.nodes[n].kind {
                    NodeKind::Chamber(c) => (
                        self.chambers[c].initial_pressure_pa,
                        self.chambers[c].initial_temperature_k,
                    ),
                    NodeKind::Boundary {
                        pressure_pa,
                        temperature_k,
                        ..
                    } => (pressure_pa, temperature_k),
                };
                let len = pipe.unknowns();
                pipe.initial_state(&self.gas, end(e.a), end(e.b), &mut y[*first..*first + len]);
            }
        }
        if let Some(h) = &self.hydraulic {
            h.static_state(inputs, y)?;
        }
        self.update_modes(y, inputs, ws);
        self.rhs(0.0, y, inputs, ws, yp)?;
        for (ypi, k) in yp.iter_mut().zip(&self.var_kinds) {
            if !k.is_differential() {
                *ypi = 0.0;
            }
        }
        Ok(())
    }

    /// Residual of the circuit's rows, r = y' − f(t, y, inputs) for differential unknowns and
    /// r = −g for the algebraic ones (hydraulic junction constraints). Slices are the circuit's own
    /// block (length [`Circuit::n_unknowns`]) and its inputs (length [`Circuit::n_inputs`]).
    pub fn residual(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        inputs: &[f64],
        ws: &mut CircuitWorkspace,
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        self.rhs(t, y, inputs, ws, r)?;
        // differential rows r = y' − f; the algebraic rows (hydraulic junctions) r = −g
        for ((ri, ypi), k) in r.iter_mut().zip(yp).zip(&self.var_kinds) {
            *ri = if k.is_differential() { ypi - *ri } else { -*ri };
        }
        Ok(())
    }

    /// Right-hand side f of dy/dt = f(t, y, inputs) for the differential unknowns; for the
    /// algebraic unknowns (hydraulic junction pressures) the constraint value g, zero on the
    /// solution.
    pub fn rhs(
        &self,
        _t: f64,
        y: &[f64],
        inputs: &[f64],
        ws: &mut CircuitWorkspace,
        f: &mut [f64],
    ) -> Result<(), EvalError> {
        let gas = &self.gas;
        let (cv, cp) = (gas.cv(), gas.cp());
        let t_amb = self.ambient.temperature_k;
        if !ws.modes_set {
            self.update_modes(y, inputs, ws);
        }
        // 1. Chamber states (Eq. 2.15).
        for c in &self.chambers {
            let z = c
                .bellows
                .map(|b| inputs[self.bellows[b].z_input])
                .unwrap_or(0.0);
            let (v, _) = c.geometry.volume(z);
            let (m, u) = (y[c.mass], y[c.energy]);
            if !is_positive(m) || !is_positive(u) || !is_positive(v) {
                return Err(EvalError::Recoverable(format!(
                    "chamber `{}` left its domain (mass {m:e} kg, internal energy {u:e} J, volume {v:e} m³)",
                    c.name
                )));
            }
            ws.t[c.node] = u / (m * cv);
            ws.p[c.node] = (gas.gamma - 1.0) * u / v;
            ws.rho[c.node] = m / v;
        }
        ws.mass_in.fill(0.0);
        ws.energy_in.fill(0.0);
        // 2. Flow elements.
        for (ei, e) in self.elements.iter().enumerate() {
            let closed = e.zone.is_some_and(|z| !ws.open[z]);
            let (pa, pb) = (ws.p[e.a], ws.p[e.b]);
            let (ta, tb) = (ws.t[e.a], ws.t[e.b]);
            let q = match &e.law {
                Law::Discretised {
                    pipe,
                    first,
                    scratch,
                } => {
                    let len = pipe.unknowns();
                    let end = |n: usize| EndState {
                        pressure_pa: ws.p[n],
                        temperature_k: ws.t[n],
                        density_kg_per_m3: ws.rho[n],
                    };
                    let (ea, eb) = (end(e.a), end(e.b));
                    let flows = pipe
                        .rhs(
                            gas,
                            &ea,
                            &eb,
                            &y[*first..*first + len],
                            &mut ws.pipes[*scratch],
                            &mut f[*first..*first + len],
                        )
                        .map_err(|msg| {
                            EvalError::Recoverable(format!("pipe `{}`: {msg}", e.name))
                        })?;
                    ws.mass_in[e.a] -= flows.mass_a_kg_per_s;
                    ws.energy_in[e.a] -= flows.energy_a_w;
                    ws.mass_in[e.b] += flows.mass_b_kg_per_s;
                    ws.energy_in[e.b] += flows.energy_b_w;
                    ws.flow_a[ei] = flows.mass_a_kg_per_s;
                    ws.flow_b[ei] = flows.mass_b_kg_per_s;
                    if let Some(acc) = &e.account {
                        let into = if acc.into_circuit_sign > 0.0 {
                            flows.mass_a_kg_per_s
                        } else {
                            -flows.mass_b_kg_per_s
                        };
                        f[acc.unknown] = account_rate(acc, into);
                    }
                    continue;
                }
                _ if closed => 0.0,
                Law::IncompressibleAlgebraic {
                    pipe,
                    density,
                    dp_small_pa,
                } => {
                    let rho = density_value(*density, ws.rho[e.a], ws.rho[e.b], pa >= pb);
                    pipe.algebraic_flow(rho, pa - pb, *dp_small_pa)
                }
                Law::IncompressibleDifferential {
                    pipe,
                    density,
                    flow,
                } => {
                    let q = y[*flow];
                    let rho = density_value(*density, ws.rho[e.a], ws.rho[e.b], q >= 0.0);
                    f[*flow] = pipe.flow_derivative(rho, pa - pb, q, e.q_small_kg_per_s);
                    q
                }
                Law::FannoAlgebraic {
                    table,
                    area_m2,
                    dp_small_pa,
                } => {
                    let (pu, rho_u) = if pa >= pb {
                        (pa, ws.rho[e.a])
                    } else {
                        (pb, ws.rho[e.b])
                    };
                    let s = ((pa - pb).abs() / pu).sqrt();
                    let k = area_m2 * (2.0 * rho_u / (1.0 + table.friction_coefficient())).sqrt();
                    k * table.phi(s) * reg_root(pa - pb, *dp_small_pa).0
                }
                Law::FannoDifferential {
                    table,
                    area_m2,
                    alpha_per_kg,
                    flow,
                } => {
                    let q = y[*flow];
                    let (pu, rho_u) = if pa >= pb {
                        (pa, ws.rho[e.a])
                    } else {
                        (pb, ws.rho[e.b])
                    };
                    let s = ((pa - pb).abs() / pu).sqrt();
                    let phi = table.phi(s);
                    // q_F² sign(Δp) = φ² · 2ρA²Δp/(1 + ξ_f): smooth through Δp = 0.
                    let qf2 = phi * phi * 2.0 * rho_u * area_m2 * area_m2 * (pa - pb)
                        / (1.0 + table.friction_coefficient());
                    f[*flow] = alpha_per_kg * (qf2 - smooth_square(q, e.q_small_kg_per_s));
                    q
                }
                Law::Iso { orifice, opening } => {
                    let c = match opening {
                        Opening::Fixed => 1.0,
                        Opening::Lever { input, table } => table.value(inputs[*input]),
                    };
                    orifice.mass_flow(c, pa, ta, pb, tb)
                }
                Law::DifferentialValve { plus, minus, table } => {
                    table.value(ws.p[*plus] - ws.p[*minus])
                }
                Law::CheckValve {
                    orifice,
                    cracking_pa,
                    span_pa,
                } => {
                    let dp = pa - pb;
                    if dp <= *cracking_pa {
                        0.0
                    } else {
                        orifice.mass_flow(smooth_ramp((dp - cracking_pa) / span_pa), pa, ta, pb, tb)
                    }
                }
            };
            ws.flow_a[ei] = q;
            ws.flow_b[ei] = q;
            // Mass (Eq. 2.10) and enthalpy flows (Eq. 2.11, hypotheses of §2.5.1).
            let w = upwind_weight(q, e.q_small_kg_per_s);
            let q_abs = q.abs();
            let t_in_b = e.entry.entering(ta, tb, t_amb, q_abs, cp);
            let t_in_a = e.entry.entering(tb, ta, t_amb, q_abs, cp);
            ws.mass_in[e.a] -= q;
            ws.mass_in[e.b] += q;
            ws.energy_in[e.a] += enthalpy_flow_w(-q, 1.0 - w, t_in_a, ta, cp);
            ws.energy_in[e.b] += enthalpy_flow_w(q, w, t_in_b, tb, cp);
            if let Some(acc) = &e.account {
                f[acc.unknown] = account_rate(acc, acc.into_circuit_sign * q);
            }
        }
        // 3. Chamber balances (Eqs. 2.10–2.14).
        for c in &self.chambers {
            let (z, zdot) = match c.bellows {
                Some(b) => (
                    inputs[self.bellows[b].z_input],
                    inputs[self.bellows[b].zdot_input],
                ),
                None => (0.0, 0.0),
            };
            let (_, dvdz) = c.geometry.volume(z);
            let t = ws.t[c.node];
            let tw = c.wall.map(|w| y[w]).unwrap_or(t_amb);
            let qdot = c.heat.heat_loss_w(t, tw, t_amb);
            let work = ws.p[c.node] * dvdz * zdot;
            f[c.mass] = ws.mass_in[c.node];
            f[c.energy] =
                internal_energy_rate_w(ws.energy_in[c.node], qdot, ws.p[c.node], dvdz * zdot);
            if let Some(w) = c.wall {
                f[w] = c.heat.wall_rate(t, tw, t_amb);
            }
            if let Some(i) = c.work {
                f[i] = work;
            }
            if let Some(i) = c.heat_lost {
                f[i] = qdot;
            }
        }
        // 4. Hydraulic system (§4.5.1): its differential rates and junction rows g.
        if let Some(h) = &self.hydraulic {
            h.rhs(y, inputs, f)?;
        }
        Ok(())
    }

    /// Force F = A_e(z)(p − p_a) of moving chamber `bellows` (Eq. 2.2) and its derivatives, from
    /// the circuit unknowns `y` and the inputs.
    pub fn bellows_force(&self, bellows: usize, y: &[f64], inputs: &[f64]) -> BellowsForce {
        let port = &self.bellows[bellows];
        if let (Some(k), Some(h)) = (port.hydraulic, &self.hydraulic) {
            return h.port_force(k, y, inputs);
        }
        let c = &self.chambers[port.chamber];
        let z = inputs[port.z_input];
        let (v, dv) = c.geometry.volume(z);
        let (a, da) = c.geometry.effective_area(z);
        let k = self.gas.gamma - 1.0;
        let u = y[c.energy];
        let p = k * u / v;
        BellowsForce {
            force_n: a * (p - self.ambient.pressure_pa),
            d_force_d_z: da * (p - self.ambient.pressure_pa) - a * p * dv / v,
            d_force_d_energy: a * k / v,
            energy_unknown: c.energy,
        }
    }

    /// Pressure of chamber `chamber` [Pa] from the unknowns and inputs.
    pub fn chamber_pressure(&self, chamber: usize, y: &[f64], inputs: &[f64]) -> f64 {
        let c = &self.chambers[chamber];
        let z = c
            .bellows
            .map(|b| inputs[self.bellows[b].z_input])
            .unwrap_or(0.0);
        (self.gas.gamma - 1.0) * y[c.energy] / c.geometry.volume(z).0
    }

    /// Volume of chamber `chamber` at the inputs' displacement [m³].
    pub fn chamber_volume_m3(&self, chamber: usize, inputs: &[f64]) -> f64 {
        let c = &self.chambers[chamber];
        let z = c
            .bellows
            .map(|b| inputs[self.bellows[b].z_input])
            .unwrap_or(0.0);
        c.geometry.volume(z).0
    }

    /// Writes the mass and internal energy of chamber `chamber` into `y` so that it holds air at
    /// `pressure_pa` and `temperature_k` at the inputs' displacement (equilibrium searches).
    pub fn set_chamber_state(
        &self,
        chamber: usize,
        pressure_pa: f64,
        temperature_k: f64,
        inputs: &[f64],
        y: &mut [f64],
    ) {
        let c = &self.chambers[chamber];
        let m =
            self.gas.density(pressure_pa, temperature_k) * self.chamber_volume_m3(chamber, inputs);
        y[c.mass] = m;
        y[c.energy] = m * self.gas.cv() * temperature_k;
    }

    /// Puts the air of every discretised pipe at rest, with pressure and temperature interpolated
    /// between the current states of its end nodes (after [`Circuit::set_chamber_state`]).
    pub fn settle_pipes(&self, y: &mut [f64], inputs: &[f64]) {
        let end = |n: usize, y: &[f64]| match self.nodes[n].kind {
            NodeKind::Chamber(c) => (
                self.chamber_pressure(c, y, inputs),
                self.chamber_temperature(c, y),
            ),
            NodeKind::Boundary {
                pressure_pa,
                temperature_k,
                ..
            } => (pressure_pa, temperature_k),
        };
        for e in &self.elements {
            if let Law::Discretised { pipe, first, .. } = &e.law {
                let (a, b) = (end(e.a, y), end(e.b, y));
                let len = pipe.unknowns();
                pipe.initial_state(&self.gas, a, b, &mut y[*first..*first + len]);
            }
        }
    }

    /// Temperature of chamber `chamber` [K].
    pub fn chamber_temperature(&self, chamber: usize, y: &[f64]) -> f64 {
        let c = &self.chambers[chamber];
        y[c.energy] / (y[c.mass] * self.gas.cv())
    }

    /// Air mass held by the circuit (chambers and pipe cells) [kg].
    pub fn stored_mass_kg(&self, y: &[f64]) -> f64 {
        let mut m: f64 = self.chambers.iter().map(|c| y[c.mass]).sum();
        for e in &self.elements {
            if let Law::Discretised { pipe, first, .. } = &e.law {
                m += pipe.mass_kg(&y[*first..*first + pipe.unknowns()]);
            }
        }
        m
    }

    /// Energy held by the circuit (internal energy of the chambers, total energy of pipe cells) [J].
    pub fn stored_energy_j(&self, y: &[f64]) -> f64 {
        let mut u: f64 = self.chambers.iter().map(|c| y[c.energy]).sum();
        for e in &self.elements {
            if let Law::Discretised { pipe, first, .. } = &e.law {
                u += pipe.energy_j(&y[*first..*first + pipe.unknowns()]);
            }
        }
        u
    }

    /// Air supplied by all sources since the start [kg].
    pub fn air_supplied_kg(&self, y: &[f64]) -> f64 {
        self.accounts(y, BoundaryRole::Source)
    }

    /// Air exhausted to the atmosphere since the start [kg].
    pub fn air_exhausted_kg(&self, y: &[f64]) -> f64 {
        self.accounts(y, BoundaryRole::Atmosphere)
    }

    fn accounts(&self, y: &[f64], role: BoundaryRole) -> f64 {
        self.elements
            .iter()
            .filter_map(|e| e.account)
            .filter(|a| a.role == role)
            .map(|a| y[a.unknown])
            .sum()
    }

    /// Work done by the air on the moving walls, ∫ p dV, and heat lost, ∫ dQ/dt, since the start
    /// [J]; `None` unless `options.energy_accounting` is set.
    pub fn work_and_heat_j(&self, y: &[f64]) -> Option<(f64, f64)> {
        let mut w = 0.0;
        let mut q = 0.0;
        for c in &self.chambers {
            w += y[c.work?];
            q += y[c.heat_lost?];
        }
        Some((w, q))
    }
}

/// Accounting rate: air supplied counts flow into the circuit, air exhausted flow out of it.
fn account_rate(acc: &Account, into_circuit: f64) -> f64 {
    match acc.role {
        BoundaryRole::Source => into_circuit,
        BoundaryRole::Atmosphere => -into_circuit,
    }
}

fn density_value(d: Density, rho_a: f64, rho_b: f64, a_upstream: bool) -> f64 {
    match d {
        Density::Constant(r) => r,
        Density::Mean => 0.5 * (rho_a + rho_b),
        Density::Upstream => {
            if a_upstream {
                rho_a
            } else {
                rho_b
            }
        }
    }
}
