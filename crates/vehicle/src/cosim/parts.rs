//! The two subsystems of a co-simulation, cut out of one [`VehicleDae`] at its air-spring
//! ports (thesis Fig. 4.6): the mechanics (multibody and wheel/rail, every unknown before the
//! secondary block) with the bellows forces as held inputs, and the secondary system (every
//! pneumatic unknown) with the bellows displacement z, rate ż and the valve levers as inputs
//! given by the exchange (held, or extrapolated linearly from the last exchange).

use crate::VehicleDae;
use crate::secondary::{PortState, Secondary, SecondaryColumn};
use pneumetro_dae::{Dae, EvalError, EventAction, Pattern, PatternBuilder, VarKind};
use pneumetro_multibody::mechanics::{mechanics_kinematics, mechanics_pattern, mechanics_residual};
use pneumetro_multibody::{
    Data, ModeSwitch, consistent_accelerations, force_element_roots, forward_kinematics,
    handle_force_switches,
};

/// How the pneumatic subsystem sees the kinematics between two exchanges.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PortExtrapolation {
    /// z, ż and the levers held at their values of the last exchange (zero-order hold, as the
    /// thesis's SIMAT coupling with inner steps equal to the exchange step).
    #[default]
    Hold,
    /// z and the levers extrapolated linearly with the rates of the last exchange
    /// (z(t) = z_n + ż_n (t − t_n)), ż held.
    Linear,
}

/// The mechanical subsystem: the mechanics rows of the vehicle DAE, the air-spring force
/// inputs held over each exchange interval (zero-order hold).
pub struct MechanicsPart<'a, S: Secondary> {
    dae: &'a VehicleDae<S>,
    kinds: Vec<VarKind>,
    pattern: Pattern,
}

/// Workspace of a [`MechanicsPart`]: multibody data and the held model inputs.
#[derive(Debug)]
pub struct MechanicsPartWorkspace {
    /// Multibody workspace.
    pub data: Data,
    /// Model inputs (the held bellows forces at the air-spring inputs), N.
    pub inputs: Vec<f64>,
}

impl<'a, S: Secondary> MechanicsPart<'a, S> {
    /// The mechanics of `dae` as a DAE of its own (unknowns `0..dae.secondary_offset()`).
    pub fn new(dae: &'a VehicleDae<S>) -> Self {
        let model = &dae.vehicle().model;
        let n = dae.secondary_offset();
        let kinds = dae.var_kinds()[..n].to_vec();
        // the bellows forces are inputs held over the interval: no column of theirs
        let input_cols = vec![Vec::new(); model.n_inputs()];
        let mut b = PatternBuilder::new(n);
        mechanics_pattern(model, dae.layout(), &input_cols, &mut b);
        Self {
            dae,
            kinds,
            pattern: b.build(),
        }
    }

    /// Sets the held bellows forces (N, air-spring order).
    pub fn hold_forces(&self, forces: &[f64], ws: &mut MechanicsPartWorkspace) {
        for (a, &f) in self.dae.vehicle().air_springs.iter().zip(forces) {
            ws.inputs[a.input] = f;
        }
    }

    /// Sets the force-element modes (bumpstops) from the state `y` at `t`.
    pub fn init_modes(&self, t: f64, y: &[f64], ws: &mut MechanicsPartWorkspace) {
        let model = &self.dae.vehicle().model;
        let layout = self.dae.layout();
        mechanics_kinematics(model, &mut ws.data, t, y, layout);
        let (_, _, _, lambda) = layout.split(model, y);
        pneumetro_multibody::init_force_modes(model, &mut ws.data, t, &ws.inputs, lambda);
    }
}

impl<S: Secondary> Dae for MechanicsPart<'_, S> {
    type Workspace = MechanicsPartWorkspace;

    fn dim(&self) -> usize {
        self.kinds.len()
    }
    fn var_kinds(&self) -> &[VarKind] {
        &self.kinds
    }
    fn pattern(&self) -> &Pattern {
        &self.pattern
    }
    fn workspace(&self) -> MechanicsPartWorkspace {
        let m = &self.dae.vehicle().model;
        MechanicsPartWorkspace {
            data: Data::new(m),
            inputs: vec![0.0; m.n_inputs()],
        }
    }
    fn residual(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        ws: &mut MechanicsPartWorkspace,
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        let model = &self.dae.vehicle().model;
        let layout = self.dae.layout();
        mechanics_kinematics(model, &mut ws.data, t, y, layout);
        mechanics_residual(model, &mut ws.data, t, y, yp, layout, &ws.inputs, r)
    }
    fn num_roots(&self) -> usize {
        self.dae.vehicle().model.n_roots()
    }
    fn roots(&self, t: f64, y: &[f64], _yp: &[f64], ws: &mut Self::Workspace, g: &mut [f64]) {
        let model = &self.dae.vehicle().model;
        let (q, v, _, lambda) = self.dae.layout().split(model, y);
        forward_kinematics(model, &mut ws.data, t, q, v);
        force_element_roots(model, &ws.data, t, &ws.inputs, lambda, g);
    }
    fn root_names(&self) -> Vec<String> {
        let mut names = self.dae.root_names();
        names.truncate(self.num_roots());
        names
    }
    fn handle_event(
        &self,
        t: f64,
        y: &mut [f64],
        yp: &mut [f64],
        fired: &[i8],
        ws: &mut Self::Workspace,
    ) -> Result<EventAction, EvalError> {
        let model = &self.dae.vehicle().model;
        let layout = self.dae.layout();
        let (q, v, _, lambda) = layout.split(model, y);
        forward_kinematics(model, &mut ws.data, t, q, v);
        Ok(
            match handle_force_switches(model, &mut ws.data, t, &ws.inputs, lambda, fired) {
                ModeSwitch::None => EventAction::Continue,
                // an undamped bumpstop touching or leaving at its clearance: zero force at
                // the root (thesis §4.1.2), the residual is continuous
                ModeSwitch::Continuous => EventAction::ContinueSwitched,
                // a damped bumpstop: the force jumps by d |δ̇|; v' and λ from the
                // acceleration-level system at the held bellows forces (the solver's
                // initialisation cannot treat the index-2 multipliers)
                ModeSwitch::Discontinuous => {
                    consistent_accelerations(model, &mut ws.data, t, y, yp, layout, &ws.inputs)
                        .map_err(|e| {
                            EvalError::Fatal(format!(
                                "mechanics: re-initialisation after a bumpstop switch at t = {t} s: {e}"
                            ))
                        })?;
                    EventAction::RestartConsistent
                }
            },
        )
    }
}

/// The port kinematics handed over at one exchange time.
#[derive(Clone, Debug, Default)]
pub struct ExchangedKinematics {
    /// Exchange time t_n, s.
    pub t_s: f64,
    /// Bellows displacements, m.
    pub z: Vec<f64>,
    /// Bellows rates, m/s.
    pub zdot: Vec<f64>,
    /// Lever displacements, m.
    pub lever: Vec<f64>,
    /// Lever rates, m/s.
    pub lever_rate: Vec<f64>,
}

/// Workspace of a [`PneumaticPart`]: the secondary workspace, the last exchanged kinematics
/// and the port values at the current evaluation.
#[derive(Debug)]
pub struct PneumaticPartWorkspace<W> {
    /// Secondary workspace.
    pub secondary: W,
    /// Kinematics of the last exchange.
    pub exchanged: ExchangedKinematics,
    z: Vec<f64>,
    zdot: Vec<f64>,
    lever: Vec<f64>,
}

/// The pneumatic subsystem: the secondary rows of the vehicle DAE, driven by the exchanged
/// port kinematics.
pub struct PneumaticPart<'a, S: Secondary> {
    dae: &'a VehicleDae<S>,
    extrapolation: PortExtrapolation,
    pattern: Pattern,
}

impl<'a, S: Secondary> PneumaticPart<'a, S> {
    /// The secondary block of `dae` as a DAE of its own.
    pub fn new(dae: &'a VehicleDae<S>, extrapolation: PortExtrapolation) -> Self {
        let sec = dae.secondary();
        let mut b = PatternBuilder::new(sec.n_unknowns());
        for (row, col) in sec.pattern_entries() {
            if let SecondaryColumn::Unknown(i) = col {
                b.add(row, i);
            }
        }
        Self {
            dae,
            extrapolation,
            pattern: b.build(),
        }
    }

    /// Sets the valve modes from the state `y` at the exchanged kinematics.
    pub fn init_modes(&self, y: &[f64], ws: &mut PneumaticPartWorkspace<S::Workspace>) {
        let t = ws.exchanged.t_s;
        let (ports, secondary) = self.ports_at(t, ws);
        self.dae.secondary().update_modes(y, &ports, secondary);
    }

    /// The port kinematics at `t` (held or extrapolated from the last exchange) and the
    /// circuit's workspace, borrowed side by side.
    fn ports_at<'w>(
        &self,
        t: f64,
        ws: &'w mut PneumaticPartWorkspace<S::Workspace>,
    ) -> (PortState<'w>, &'w mut S::Workspace) {
        let e = &ws.exchanged;
        let dt = match self.extrapolation {
            PortExtrapolation::Hold => 0.0,
            PortExtrapolation::Linear => t - e.t_s,
        };
        for k in 0..ws.z.len() {
            ws.z[k] = e.z[k] + dt * e.zdot[k];
            ws.zdot[k] = e.zdot[k];
        }
        for j in 0..ws.lever.len() {
            ws.lever[j] = e.lever[j] + dt * e.lever_rate[j];
        }
        let ports = PortState {
            z: &ws.z,
            zdot: &ws.zdot,
            lever: &ws.lever,
        };
        (ports, &mut ws.secondary)
    }
}

impl<S: Secondary> Dae for PneumaticPart<'_, S> {
    type Workspace = PneumaticPartWorkspace<S::Workspace>;

    fn dim(&self) -> usize {
        self.dae.secondary().n_unknowns()
    }
    fn var_kinds(&self) -> &[VarKind] {
        self.dae.secondary().var_kinds()
    }
    fn pattern(&self) -> &Pattern {
        &self.pattern
    }
    fn workspace(&self) -> Self::Workspace {
        let v = self.dae.vehicle();
        let (na, nl) = (v.air_springs.len(), v.levers.len());
        PneumaticPartWorkspace {
            secondary: self.dae.secondary().workspace(),
            exchanged: ExchangedKinematics {
                t_s: 0.0,
                z: vec![0.0; na],
                zdot: vec![0.0; na],
                lever: vec![0.0; nl],
                lever_rate: vec![0.0; nl],
            },
            z: vec![0.0; na],
            zdot: vec![0.0; na],
            lever: vec![0.0; nl],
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
        let (ports, secondary) = self.ports_at(t, ws);
        self.dae
            .secondary()
            .residual(t, y, yp, &ports, secondary, r)
    }
    fn num_roots(&self) -> usize {
        self.dae.secondary().num_roots()
    }
    fn roots(&self, t: f64, y: &[f64], _yp: &[f64], ws: &mut Self::Workspace, g: &mut [f64]) {
        let (ports, secondary) = self.ports_at(t, ws);
        self.dae.secondary().roots(y, &ports, secondary, g);
    }
    fn root_names(&self) -> Vec<String> {
        self.dae.secondary().root_names()
    }
    fn handle_event(
        &self,
        _t: f64,
        _y: &mut [f64],
        _yp: &mut [f64],
        fired: &[i8],
        ws: &mut Self::Workspace,
    ) -> Result<EventAction, EvalError> {
        let secondary = self.dae.secondary();
        Ok(if !secondary.handle_roots(fired, &mut ws.secondary) {
            EventAction::Continue
        } else if secondary.switches_are_continuous() {
            // valves opening or closing at zero flow (thesis §2.4, Fig. 2.22): the residual
            // is continuous at the root, the history is kept
            EventAction::ContinueSwitched
        } else {
            // no index-2 unknowns here: the solver's initialisation applies
            EventAction::Restart
        })
    }
}
