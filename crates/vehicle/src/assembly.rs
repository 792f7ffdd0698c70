//! The vehicle as ONE DAE (thesis Eq. 1.3): y = (q, v, μ, λ | secondary block). One residual
//! evaluation runs the kinematics, hands z, ż and the levers to the secondary system, takes its
//! bellows forces as inputs of the air-spring ports, then evaluates the mechanical rows (GGL
//! form) and the secondary rows. No co-simulation, no allocation.

use crate::Vehicle;
use crate::secondary::{PortState, Secondary, SecondaryColumn};
use pneumetro_dae::{Dae, EvalError, EventAction, Pattern, PatternBuilder, VarKind};
use pneumetro_multibody::mechanics::{
    MechanicsLayout, mechanics_derivative_pattern, mechanics_kinematics, mechanics_pattern,
    mechanics_residual,
};
use pneumetro_multibody::{
    BodyId, Data, ModeSwitch, consistent_accelerations, force_element_roots, forward_kinematics,
    forward_kinematics_of, handle_force_switches,
};

/// Mutable per-run data of a [`VehicleDae`].
#[derive(Debug)]
pub struct VehicleWorkspace<W> {
    /// Multibody workspace.
    pub data: Data,
    /// Secondary workspace.
    pub secondary: W,
    /// Bellows displacements of the last evaluation, m.
    pub z: Vec<f64>,
    /// Bellows rates, m/s.
    pub zdot: Vec<f64>,
    /// Lever displacements, m.
    pub lever: Vec<f64>,
    /// Bellows forces, N (air-spring order).
    pub forces: Vec<f64>,
    /// Model inputs.
    pub inputs: Vec<f64>,
}

/// Mechanics of a [`Vehicle`] and a [`Secondary`] system in one residual.
#[derive(Debug)]
pub struct VehicleDae<S: Secondary> {
    vehicle: Vehicle,
    secondary: S,
    layout: MechanicsLayout,
    sec_offset: usize,
    kinds: Vec<VarKind>,
    pattern: Pattern,
    /// Structure of dF/dy' alone: q' on the kinematic rows, the mass matrix of each branch on
    /// the dynamic rows (inverse dynamics of v'), the secondary's own y' entries.
    derivative_pattern: Pattern,
    n_mech_roots: usize,
    /// Per body, whether the root functions read it (the bodies of the bellows and lever
    /// probes and of the force elements with roots, with their ancestors): the root
    /// functions run the kinematics of these bodies only.
    root_bodies: Vec<bool>,
    restart_on_continuous_switches: bool,
}

impl<S: Secondary> VehicleDae<S> {
    /// Assembles `vehicle` with `secondary` (whose ports and levers are indexed like the
    /// vehicle's air springs and levers).
    pub fn new(vehicle: Vehicle, secondary: S) -> Self {
        let model = &vehicle.model;
        let layout = MechanicsLayout::contiguous(model, 0);
        let sec_offset = MechanicsLayout::len(model);
        let n = sec_offset + secondary.n_unknowns();
        let mut kinds = vec![VarKind::Differential; n];
        layout.var_kinds(model, &mut kinds);
        kinds[sec_offset..].copy_from_slice(secondary.var_kinds());
        let probe_q = |probe: pneumetro_multibody::ProbeId| -> Vec<usize> {
            let p = &model.probes()[probe.0];
            let mut d: Vec<usize> = [p.a.body, p.b.body]
                .iter()
                .flat_map(|&b: &BodyId| model.tree().supporting_dofs(b))
                .collect();
            d.sort_unstable();
            d.dedup();
            d.into_iter().map(|k| layout.q + k).collect()
        };
        let with_v = |cols: &[usize]| -> Vec<usize> {
            cols.iter()
                .copied()
                .chain(cols.iter().map(|c| c - layout.q + layout.v))
                .collect()
        };
        let mut input_cols = vec![Vec::new(); model.n_inputs()];
        for (k, a) in vehicle.air_springs.iter().enumerate() {
            let mut cols = probe_q(a.probe);
            cols = with_v(&cols);
            cols.extend(
                secondary
                    .force_dependencies(k)
                    .into_iter()
                    .map(|i| sec_offset + i),
            );
            input_cols[a.input] = cols;
        }
        let mut b = PatternBuilder::new(n);
        mechanics_pattern(model, &layout, &input_cols, &mut b);
        for (row, col) in secondary.pattern_entries() {
            let r = sec_offset + row;
            match col {
                SecondaryColumn::Unknown(i) => {
                    b.add(r, sec_offset + i);
                }
                SecondaryColumn::PortZ(k) => {
                    for c in probe_q(vehicle.air_springs[k].probe) {
                        b.add(r, c);
                    }
                }
                SecondaryColumn::PortZdot(k) => {
                    for c in with_v(&probe_q(vehicle.air_springs[k].probe)) {
                        b.add(r, c);
                    }
                }
                SecondaryColumn::Lever(j) => {
                    for c in probe_q(vehicle.levers[j].probe) {
                        b.add(r, c);
                    }
                }
            }
        }
        let derivative_pattern = {
            let mut d = PatternBuilder::new(n);
            mechanics_derivative_pattern(model, &layout, &mut d);
            for (r, c) in secondary.derivative_entries() {
                d.add(sec_offset + r, sec_offset + c);
            }
            d.build()
        };
        let n_mech_roots = model.n_roots();
        let root_bodies = {
            let probes = model.probes();
            let probe_bodies = |id: pneumetro_multibody::ProbeId| {
                let p = &probes[id.0];
                [p.a.body, p.b.body]
            };
            let mut bodies: Vec<BodyId> = vehicle
                .air_springs
                .iter()
                .map(|a| a.probe)
                .chain(vehicle.levers.iter().map(|l| l.probe))
                .flat_map(probe_bodies)
                .collect();
            for f in model.forces() {
                if f.num_roots() > 0 {
                    bodies.extend(f.bodies());
                }
            }
            model.tree().kinematic_support(&bodies)
        };
        Self {
            pattern: b.build(),
            derivative_pattern,
            vehicle,
            secondary,
            layout,
            sec_offset,
            kinds,
            n_mech_roots,
            root_bodies,
            restart_on_continuous_switches: false,
        }
    }

    /// Restart the integrator at order 1 also after the mode switches that leave the residual
    /// continuous (valve zones of a pneumatic circuit, see
    /// [`Secondary::switches_are_continuous`], undamped switched bumpstops), from the state
    /// at the event, which is consistent (`EventAction::RestartConsistent`), as before
    /// `EventAction::ContinueSwitched` existed: for back-to-back comparisons of the cost of
    /// losing the history. Default `false`.
    pub fn set_restart_on_continuous_switches(&mut self, restart: bool) {
        self.restart_on_continuous_switches = restart;
    }

    /// The vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }
    /// The secondary system.
    pub fn secondary(&self) -> &S {
        &self.secondary
    }
    /// Layout of the mechanical unknowns.
    pub fn layout(&self) -> &MechanicsLayout {
        &self.layout
    }
    /// Offset of the secondary block in y.
    pub fn secondary_offset(&self) -> usize {
        self.sec_offset
    }

    /// Names of every unknown (`body.coordinate`, `v.body.coordinate`, multipliers, secondary).
    pub fn unknown_names(&self) -> Vec<String> {
        let m = &self.vehicle.model;
        let nv = m.nv();
        let mut out: Vec<String> = (0..nv).map(|k| m.tree().coordinate_name(k)).collect();
        out.extend((0..nv).map(|k| format!("{}.rate", m.tree().coordinate_name(k))));
        out.extend(
            m.constraint_row_names()
                .into_iter()
                .map(|n| format!("{n}.ggl")),
        );
        out.extend(m.constraint_row_names());
        out.extend(self.secondary.unknown_names());
        out
    }

    /// Stage 1 of an evaluation: kinematics, port kinematics and bellows forces into `ws`.
    pub fn ports(
        &self,
        t: f64,
        y: &[f64],
        ws: &mut VehicleWorkspace<S::Workspace>,
    ) -> Result<(), EvalError> {
        let model = &self.vehicle.model;
        mechanics_kinematics(model, &mut ws.data, t, y, &self.layout);
        self.read_ports(ws);
        let ports = PortState {
            z: &ws.z,
            zdot: &ws.zdot,
            lever: &ws.lever,
        };
        self.secondary.port_forces(
            &y[self.sec_offset..],
            &ports,
            &mut ws.secondary,
            &mut ws.forces,
        )?;
        for (k, a) in self.vehicle.air_springs.iter().enumerate() {
            ws.inputs[a.input] = ws.forces[k];
        }
        Ok(())
    }

    /// Sets the discrete modes (valve zones, switched bumpstops) consistently with the state y
    /// at time t; call on the solver's workspace before the first step.
    pub fn init_modes(
        &self,
        t: f64,
        y: &[f64],
        ws: &mut VehicleWorkspace<S::Workspace>,
    ) -> Result<(), EvalError> {
        self.ports(t, y, ws)?;
        let model = &self.vehicle.model;
        let (_, _, _, lambda) = self.layout.split(model, y);
        let inputs = std::mem::take(&mut ws.inputs);
        pneumetro_multibody::init_force_modes(model, &mut ws.data, t, &inputs, lambda);
        ws.inputs = inputs;
        let ports = PortState {
            z: &ws.z,
            zdot: &ws.zdot,
            lever: &ws.lever,
        };
        self.secondary
            .update_modes(&y[self.sec_offset..], &ports, &mut ws.secondary);
        Ok(())
    }

    fn read_ports(&self, ws: &mut VehicleWorkspace<S::Workspace>) {
        let model = &self.vehicle.model;
        for (k, a) in self.vehicle.air_springs.iter().enumerate() {
            let (z, zd) = ws.data.probe(model, a.probe);
            ws.z[k] = z;
            ws.zdot[k] = zd;
        }
        for (j, l) in self.vehicle.levers.iter().enumerate() {
            ws.lever[j] = ws.data.probe(model, l.probe).0;
        }
    }
}

impl<S: Secondary> Dae for VehicleDae<S> {
    type Workspace = VehicleWorkspace<S::Workspace>;

    fn dim(&self) -> usize {
        self.kinds.len()
    }
    fn var_kinds(&self) -> &[VarKind] {
        &self.kinds
    }
    fn pattern(&self) -> &Pattern {
        &self.pattern
    }
    fn derivative_pattern(&self) -> Option<&Pattern> {
        Some(&self.derivative_pattern)
    }
    fn workspace(&self) -> Self::Workspace {
        let m = &self.vehicle.model;
        VehicleWorkspace {
            data: Data::new(m),
            secondary: self.secondary.workspace(),
            z: vec![0.0; self.vehicle.air_springs.len()],
            zdot: vec![0.0; self.vehicle.air_springs.len()],
            lever: vec![0.0; self.vehicle.levers.len()],
            forces: vec![0.0; self.vehicle.air_springs.len()],
            inputs: vec![0.0; m.n_inputs()],
        }
    }
    fn residual(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        ws: &mut Self::Workspace,
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        self.ports(t, y, ws)?;
        let model = &self.vehicle.model;
        mechanics_residual(model, &mut ws.data, t, y, yp, &self.layout, &ws.inputs, r)?;
        let o = self.sec_offset;
        let ports = PortState {
            z: &ws.z,
            zdot: &ws.zdot,
            lever: &ws.lever,
        };
        self.secondary
            .residual(t, &y[o..], &yp[o..], &ports, &mut ws.secondary, &mut r[o..])
    }
    fn num_roots(&self) -> usize {
        self.n_mech_roots + self.secondary.num_roots()
    }
    fn roots(&self, t: f64, y: &[f64], _yp: &[f64], ws: &mut Self::Workspace, g: &mut [f64]) {
        let model = &self.vehicle.model;
        let (q, v, _, lambda) = self.layout.split(model, y);
        forward_kinematics_of(model, &mut ws.data, t, q, v, &self.root_bodies);
        self.read_ports(ws);
        let (gm, gs) = g.split_at_mut(self.n_mech_roots);
        force_element_roots(model, &ws.data, t, &ws.inputs, lambda, gm);
        let ports = PortState {
            z: &ws.z,
            zdot: &ws.zdot,
            lever: &ws.lever,
        };
        self.secondary
            .roots(&y[self.sec_offset..], &ports, &mut ws.secondary, gs);
    }
    fn handle_event(
        &self,
        t: f64,
        y: &mut [f64],
        yp: &mut [f64],
        fired: &[i8],
        ws: &mut Self::Workspace,
    ) -> Result<EventAction, EvalError> {
        let model = &self.vehicle.model;
        let (q, v, _, lambda) = self.layout.split(model, y);
        forward_kinematics(model, &mut ws.data, t, q, v);
        let (fm, fs) = fired.split_at(self.n_mech_roots);
        let mech = handle_force_switches(model, &mut ws.data, t, &ws.inputs, lambda, fm);
        let valves = self.secondary.handle_roots(fs, &mut ws.secondary);
        let continuous = self.secondary.switches_are_continuous();
        // after a continuous switch y, y' are consistent: the history is kept, or on request
        // the BDF restarts at order 1 from them (the cost of a restart per switch, for
        // comparisons)
        let keep = if self.restart_on_continuous_switches {
            EventAction::RestartConsistent
        } else {
            EventAction::ContinueSwitched
        };
        Ok(match (mech, valves) {
            (ModeSwitch::None, false) => EventAction::Continue,
            // a valve opening or closing at zero flow (thesis §2.4, Fig. 2.22) and/or an
            // undamped bumpstop touching or leaving at its clearance with zero force (§4.1.2):
            // the residual is continuous, y and y' stay consistent
            (ModeSwitch::Continuous, false) => keep,
            (ModeSwitch::None | ModeSwitch::Continuous, true) if continuous => keep,
            // a damped bumpstop: its force jumps by d |δ̇|, the accelerations and the
            // multipliers with it. The pneumatic rows see z, ż and the levers only, which are
            // continuous: their y, y' stay consistent (valve switches at zero flow), and the
            // mechanics are re-initialised at the air-spring forces of the state.
            (ModeSwitch::Discontinuous, b) if !b || continuous => {
                self.ports(t, y, ws)?;
                consistent_accelerations(model, &mut ws.data, t, y, yp, &self.layout, &ws.inputs)
                    .map_err(|e| {
                    EvalError::Fatal(format!(
                        "{}: re-initialisation after a bumpstop switch at t = {t} s: {e}",
                        self.vehicle.file
                    ))
                })?;
                EventAction::RestartConsistent
            }
            // a secondary system whose switches are not continuous (none of this crate's): the
            // solver's consistent re-initialisation, which cannot treat the index-2 mechanics
            // (counted in `SolverStats::event_ic_failures`, an error with
            // `SolverOptions::fail_on_event_ic_failure`)
            _ => EventAction::Restart,
        })
    }
    fn root_names(&self) -> Vec<String> {
        let model = &self.vehicle.model;
        let mut names = vec![String::new(); self.n_mech_roots];
        for (k, f) in model.forces().iter().enumerate() {
            let r0 = model.force_offsets(k).1;
            for j in 0..f.num_roots() {
                names[r0 + j] = format!("{}.g[{j}]", f.name());
            }
        }
        names.extend(self.secondary.root_names());
        names
    }
}
