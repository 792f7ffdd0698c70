//! The rig as a DAE: a compiled circuit (or a reference mechanical model) driven by a prescribed
//! displacement z(t), with optional extensions in parallel. Outputs: the measured force, the
//! displacement, pressures, temperatures and the line flow.

use std::sync::Arc;

use pneumetro_dae::{Dae, EvalError, EventAction, Pattern, PatternBuilder, VarKind};

use super::build::{CompiledRig, RigKind};
use super::extension::{RigExtension, RigSignals};
use super::motion::Motion;
use crate::circuit::{Circuit, CircuitWorkspace, Column};
use crate::mechanical::{EquivalentMechanical, OscillatingMass};

/// Names of the rig outputs, in the order of [`RigSystem::outputs`].
pub const OUTPUTS: [&str; 8] = [
    "force_n",
    "displacement_m",
    "bellows_pressure_pa",
    "tank_pressure_pa",
    "bellows_temperature_k",
    "tank_temperature_k",
    "line_mass_flow_kg_per_s",
    "tank_side_mass_flow_kg_per_s",
];

/// What the rig simulates (cheap to clone: the circuit is shared).
#[derive(Clone, Debug)]
pub enum Plant {
    /// A circuit whose moving chamber 0 is the bellows; chamber `tank` and element `line`, if
    /// present, are logged.
    Circuit {
        /// The compiled circuit.
        circuit: Arc<Circuit>,
        /// Tank chamber index.
        tank: Option<usize>,
        /// Line element index.
        line: Option<usize>,
    },
    /// Model 1.
    Equivalent(EquivalentMechanical),
    /// Model 2.
    Oscillating(OscillatingMass),
}

impl Plant {
    /// The plant of a compiled rig.
    pub fn of(rig: &CompiledRig) -> Plant {
        match &rig.kind {
            RigKind::Circuit(c) => Plant::circuit(Arc::new((**c).clone())),
            RigKind::EquivalentMechanical(m) => Plant::Equivalent(*m),
            RigKind::OscillatingMass(m) => Plant::Oscillating(*m),
        }
    }

    /// A circuit plant (bellows = moving chamber 0; tank and line found by their rig names).
    pub fn circuit(circuit: Arc<Circuit>) -> Plant {
        Plant::Circuit {
            tank: circuit.chamber_index(super::build::TANK),
            line: circuit.element_index(super::build::LINE),
            circuit,
        }
    }
}

/// The rig DAE.
#[derive(Debug)]
pub struct RigSystem {
    plant: Plant,
    motion: Motion,
    lever_motion: Option<Motion>,
    extensions: Vec<(usize, Arc<dyn RigExtension>)>,
    n: usize,
    var_kinds: Vec<VarKind>,
    pattern: Pattern,
}

/// Workspace of [`RigSystem`].
#[derive(Clone, Debug)]
pub struct RigWorkspace {
    circuit: Option<CircuitWorkspace>,
    inputs: Vec<f64>,
}

impl RigWorkspace {
    /// The circuit's workspace (valve modes, last flows), for circuit models.
    pub fn circuit(&self) -> Option<&CircuitWorkspace> {
        self.circuit.as_ref()
    }

    /// Mutable access to the circuit's workspace.
    pub fn circuit_mut(&mut self) -> Option<&mut CircuitWorkspace> {
        self.circuit.as_mut()
    }
}

impl RigSystem {
    /// A rig of the compiled model driven by `motion`.
    pub fn of(rig: &CompiledRig, motion: Motion) -> Self {
        Self::new(Plant::of(rig), motion, Vec::new())
    }

    /// A rig of `plant` driven by `motion`, with extensions in parallel with the bellows.
    pub fn new(plant: Plant, motion: Motion, extensions: Vec<Arc<dyn RigExtension>>) -> Self {
        Self::from_plant(plant, motion, extensions)
    }

    /// The plant.
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    fn from_plant(plant: Plant, motion: Motion, extensions: Vec<Arc<dyn RigExtension>>) -> Self {
        let base = match &plant {
            Plant::Circuit { circuit, .. } => circuit.n_unknowns(),
            _ => 2,
        };
        let mut n = base;
        let mut ext = Vec::new();
        for e in extensions {
            let k = e.n_states();
            ext.push((n, e));
            n += k;
        }
        let mut var_kinds = vec![VarKind::Differential; n];
        let mut pb = PatternBuilder::new(n);
        match &plant {
            Plant::Circuit { circuit, .. } => {
                var_kinds[..base].copy_from_slice(circuit.var_kinds());
                for &(r, c) in circuit.pattern_entries() {
                    if let Column::Unknown(i) = c {
                        pb.add(r, i);
                    }
                }
            }
            _ => {
                pb.add_block(0..2, 0..2);
            }
        }
        // Extensions: dense over their own states and the bellows chamber's unknowns.
        let bellows_cols: Vec<usize> = match &plant {
            Plant::Circuit { circuit, .. } => {
                let (m, u) = circuit.chamber_unknowns(circuit.bellows_chamber(0));
                vec![m, u]
            }
            _ => vec![0, 1],
        };
        for (off, e) in &ext {
            let rows = *off..*off + e.n_states();
            pb.add_block(rows.clone(), rows.clone());
            pb.add_block(rows, bellows_cols.iter().copied());
        }
        Self {
            plant,
            motion,
            lever_motion: None,
            extensions: ext,
            n,
            var_kinds,
            pattern: pb.build(),
        }
    }

    /// The prescribed motion.
    pub fn motion(&self) -> &Motion {
        &self.motion
    }

    /// Drives every lever input of the circuit with `lever` (its z is the lever displacement);
    /// without it the levers stay at 0.
    pub fn with_lever_motion(mut self, lever: Motion) -> Self {
        self.lever_motion = Some(lever);
        self
    }

    /// The circuit inputs at time t (bellows 0 from the motion, the levers from the lever motion,
    /// the other moving chambers at rest); no effect without a circuit.
    pub fn circuit_inputs(&self, t: f64, inputs: &mut [f64]) {
        if let Plant::Circuit { circuit, .. } = &self.plant {
            self.set_inputs(circuit, t, inputs);
        }
    }

    fn set_inputs(&self, circuit: &Circuit, t: f64, inputs: &mut [f64]) {
        let (z, zdot) = self.motion.eval(t);
        inputs[circuit.bellows_z_input(0)] = z;
        inputs[circuit.bellows_zdot_input(0)] = zdot;
        if let Some(m) = &self.lever_motion {
            let e = m.eval(t).0;
            for name in circuit.lever_names() {
                if let Some(i) = circuit.lever_input(name) {
                    inputs[i] = e;
                }
            }
        }
    }

    /// The circuit, for circuit models.
    pub fn circuit(&self) -> Option<&Arc<Circuit>> {
        match &self.plant {
            Plant::Circuit { circuit, .. } => Some(circuit),
            _ => None,
        }
    }

    /// Consistent initial state at t = 0 (rest at the motion's z(0)).
    pub fn initial_state(&self, ws: &mut RigWorkspace) -> Result<(Vec<f64>, Vec<f64>), EvalError> {
        let mut y = vec![0.0; self.n];
        let mut yp = vec![0.0; self.n];
        if let (Plant::Circuit { circuit, .. }, Some(cws)) = (&self.plant, ws.circuit.as_mut()) {
            let m = circuit.n_unknowns();
            self.set_inputs(circuit, 0.0, &mut ws.inputs);
            circuit.initial_state(&ws.inputs, cws, &mut y[..m], &mut yp[..m])?;
        }
        for (off, e) in &self.extensions {
            e.initial_state(&mut y[*off..*off + e.n_states()]);
        }
        // y' = f at t = 0.
        let mut r = vec![0.0; self.n];
        let zeros = vec![0.0; self.n];
        self.residual(0.0, &y, &zeros, ws, &mut r)?;
        for i in 0..self.n {
            yp[i] = -r[i];
        }
        Ok((y, yp))
    }

    /// Sets the valve mode flags of `ws` from the state (y at time t): call on the integrator's
    /// workspace after initialisation.
    pub fn init_modes(&self, t: f64, y: &[f64], ws: &mut RigWorkspace) {
        if let (Plant::Circuit { circuit, .. }, Some(cws)) = (&self.plant, ws.circuit.as_mut()) {
            self.set_inputs(circuit, t, &mut ws.inputs);
            circuit.update_modes(&y[..circuit.n_unknowns()], &ws.inputs, cws);
        }
    }

    /// Absolute-tolerance scale of each unknown (typical magnitude).
    pub fn unknown_scales(&self, y0: &[f64]) -> Vec<f64> {
        let mut s = vec![1.0; self.n];
        match &self.plant {
            Plant::Circuit { circuit, .. } => {
                let m = circuit.n_unknowns();
                s[..m].copy_from_slice(&circuit.unknown_scales(&y0[..m]));
            }
            _ => {
                s[0] = 1e-2;
                s[1] = 1e-1;
            }
        }
        for (off, e) in &self.extensions {
            for i in 0..e.n_states() {
                s[off + i] = e.state_scale(i);
            }
        }
        s
    }

    fn signals(&self, t: f64, y: &[f64], ws: &RigWorkspace) -> RigSignals {
        let (z, zdot) = self.motion.eval(t);
        let p = match &self.plant {
            Plant::Circuit { circuit, .. } => {
                circuit.chamber_pressure(circuit.bellows_chamber(0), y, &ws.inputs)
                    - circuit.ambient().pressure_pa
            }
            Plant::Equivalent(_) => f64::NAN,
            Plant::Oscillating(m) => m.pressures(y[0], z).0 - m.physical.ambient_pressure_pa,
        };
        RigSignals {
            t,
            z_m: z,
            zdot_m_per_s: zdot,
            bellows_gauge_pressure_pa: p,
        }
    }

    /// Rig outputs ([`OUTPUTS`]) at (t, y); NaN where a model has no such quantity.
    pub fn outputs(
        &self,
        t: f64,
        y: &[f64],
        ws: &mut RigWorkspace,
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        out.fill(f64::NAN);
        let (z, _) = self.motion.eval(t);
        out[1] = z;
        let force = match &self.plant {
            Plant::Circuit {
                circuit,
                tank,
                line,
            } => {
                let cws = ws.circuit.as_mut().expect("circuit workspace");
                self.set_inputs(circuit, t, &mut ws.inputs);
                let m = circuit.n_unknowns();
                // Refresh flows.
                let mut f = std::mem::take(&mut cws.f);
                let res = circuit.rhs(t, &y[..m], &ws.inputs, cws, &mut f);
                cws.f = f;
                res?;
                let bc = circuit.bellows_chamber(0);
                out[2] = circuit.chamber_pressure(bc, y, &ws.inputs);
                out[4] = circuit.chamber_temperature(bc, y);
                if let Some(t_idx) = tank {
                    out[3] = circuit.chamber_pressure(*t_idx, y, &ws.inputs);
                    out[5] = circuit.chamber_temperature(*t_idx, y);
                }
                if let Some(l) = line {
                    out[6] = cws.element_flow(*l);
                    out[7] = cws.flow_b[*l];
                }
                circuit.bellows_force(0, y, &ws.inputs).force_n
            }
            Plant::Equivalent(m) => m.force(y, -z),
            Plant::Oscillating(m) => {
                let (pb, pt) = m.pressures(y[0], z);
                out[2] = pb;
                out[3] = pt;
                out[6] = -y[1] * m.physical.pipe_area_m2 * m.physical.density();
                m.force(y, z)
            }
        };
        let s = self.signals(t, y, ws);
        let ext: f64 = self
            .extensions
            .iter()
            .map(|(off, e)| e.force(&s, &y[*off..*off + e.n_states()]))
            .sum();
        out[0] = force + ext;
        Ok(())
    }
}

impl Dae for RigSystem {
    type Workspace = RigWorkspace;

    fn dim(&self) -> usize {
        self.n
    }

    fn var_kinds(&self) -> &[VarKind] {
        &self.var_kinds
    }

    fn pattern(&self) -> &Pattern {
        &self.pattern
    }

    fn workspace(&self) -> RigWorkspace {
        match &self.plant {
            Plant::Circuit { circuit, .. } => RigWorkspace {
                circuit: Some(circuit.workspace()),
                inputs: vec![0.0; circuit.n_inputs()],
            },
            _ => RigWorkspace {
                circuit: None,
                inputs: Vec::new(),
            },
        }
    }

    fn residual(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        ws: &mut RigWorkspace,
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        let (z, _) = self.motion.eval(t);
        match &self.plant {
            Plant::Circuit { circuit, .. } => {
                let m = circuit.n_unknowns();
                self.set_inputs(circuit, t, &mut ws.inputs);
                let cws = ws.circuit.as_mut().expect("circuit workspace");
                circuit.residual(t, &y[..m], &yp[..m], &ws.inputs, cws, &mut r[..m])?;
            }
            Plant::Equivalent(mdl) => {
                let mut f = [0.0; 2];
                mdl.rhs(&y[..2], -z, &mut f);
                r[0] = yp[0] - f[0];
                r[1] = yp[1] - f[1];
            }
            Plant::Oscillating(mdl) => {
                let mut f = [0.0; 2];
                mdl.rhs(&y[..2], z, &mut f);
                if !f[1].is_finite() {
                    return Err(EvalError::Recoverable(
                        "oscillating mass: chamber volume <= 0".into(),
                    ));
                }
                r[0] = yp[0] - f[0];
                r[1] = yp[1] - f[1];
            }
        }
        if !self.extensions.is_empty() {
            let s = self.signals(t, y, ws);
            for (off, e) in &self.extensions {
                let k = e.n_states();
                e.rhs(&s, &y[*off..*off + k], &mut r[*off..*off + k]);
                for i in *off..*off + k {
                    r[i] = yp[i] - r[i];
                }
            }
        }
        Ok(())
    }

    fn num_roots(&self) -> usize {
        match &self.plant {
            Plant::Circuit { circuit, .. } => circuit.num_roots(),
            _ => 0,
        }
    }

    fn roots(&self, t: f64, y: &[f64], _yp: &[f64], ws: &mut RigWorkspace, g: &mut [f64]) {
        if let Plant::Circuit { circuit, .. } = &self.plant {
            self.set_inputs(circuit, t, &mut ws.inputs);
            let m = circuit.n_unknowns();
            circuit.roots(
                &y[..m],
                &ws.inputs,
                ws.circuit.as_mut().expect("circuit workspace"),
                g,
            );
        }
    }

    fn root_names(&self) -> Vec<String> {
        match &self.plant {
            Plant::Circuit { circuit, .. } => circuit
                .root_info()
                .into_iter()
                .map(|r| format!("{} ({})", r.element, r.description))
                .collect(),
            _ => Vec::new(),
        }
    }

    fn handle_event(
        &self,
        _t: f64,
        _y: &mut [f64],
        _yp: &mut [f64],
        fired: &[i8],
        ws: &mut RigWorkspace,
    ) -> Result<EventAction, EvalError> {
        // Every switching zone of a circuit opens a valve at the edge of its characteristic,
        // where the tabulated flow is zero: the dead-band edge of a levelling valve, the engage
        // point of a safety valve, the set point of a differential valve, the cracking
        // pressure of a check valve (thesis §2.4, Fig. 2.22). The switched flow vanishes at
        // the root, so the mass and energy rows are continuous across the switch (C⁰, their
        // slope in the lever or Δp jumps) and y, y' stay consistent: the integrator keeps
        // its history. The extensions have no modes.
        if let Plant::Circuit { circuit, .. } = &self.plant
            && circuit.handle_roots(fired, ws.circuit.as_mut().expect("circuit workspace"))
        {
            return Ok(EventAction::ContinueSwitched);
        }
        Ok(EventAction::Continue)
    }
}
