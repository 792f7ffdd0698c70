//! ΔQ/Q twist test (thesis §4.2.1, Fig. 4.8; results §4.3.4, Figs. 4.16–4.18): the car stands
//! on its rails (wheel/rail contact, the wheel loads Q are the multipliers of the normal-contact
//! constraints), the right rail under the front bogie is raised by 50 mm between 5 s and 10 s
//! and then held. The ramp is linear as in the thesis (Fig. 4.8b, 10 mm/s), or optionally the
//! C¹ smoothstep 3τ² − 2τ³ over the same interval (peak 15 mm/s). Under a rigid (constraint)
//! contact the velocity step of the linear ramp is an impact: the integration stops exactly
//! at both ends of the ramp and restarts from the post-impact state, the velocities projected
//! onto the new velocity constraints by the contact impulse (M Δv = Gᵀ Λ, G (v + Δv) + ∂h/∂t = 0,
//! the classical impact law of a perfectly plastic rigid contact). Reported per wheel:
//! ΔQ/Q(t) = (Q(t) − Q₀)/Q₀ (Eq. 4.2) with Q₀ the load at the static equilibrium, and its
//! maximum magnitude over wheels and time, to compare with the EN 14363 limit 0.6.
//!
//! The same standing car (without the rig motion) carries the failure cases of §4.3.5 (see
//! [`crate::experiments::leak`]): [`CircuitEdits`] removes valves or adds leaks to the
//! vehicle's circuit before it is compiled.

use crate::contract::{Channel, Channels, ExperimentError, Sink};
use crate::experiments::vehicle_run::{AirColumns, PneumaticDae, push_circuit_log};
use crate::solver::SolverSettings;
use nalgebra::{DMatrix, DVector};
use pneumetro_dae::{Bdf, Dae, SolverProfile, SolverStats};
use pneumetro_multibody::force_element_outputs;
use pneumetro_multibody::track::Progression;
use pneumetro_track::rig::RampShape;
use pneumetro_track::{Rail, RailJack, Track};
use pneumetro_vehicle::contact::WheelRailContact;
use pneumetro_vehicle::equilibrium::{Equilibrium, EquilibriumOptions, solve_equilibrium};
use pneumetro_vehicle::secondary::{PneumaticOptions, PneumaticSecondary};
use pneumetro_vehicle::spec::CircuitEdits;
use pneumetro_vehicle::{BuildOptions, Vehicle, VehicleDae, VehicleSpec};
use pneumetro_wheelrail::contact::ContactSettings;
use std::sync::Arc;
use std::time::Instant;

/// The EN 14363 limit of |ΔQ/Q| for the twist test (quoted in thesis §4.2.1).
pub const EN14363_DQQ_LIMIT: f64 = 0.6;

/// Parameters of the ΔQ/Q test (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct DqqScenario {
    /// h_eq of every chamber, W/K (None: the circuit file's values; the thesis runs this test
    /// adiabatic, §4.3.4).
    pub heat_transfer_w_per_k: Option<f64>,
    /// End of the run, s (thesis: 60 s).
    pub t_end_s: f64,
    /// Start of the rail lift, s (thesis: 5 s).
    pub rig_start_s: f64,
    /// End of the rail lift, s (thesis: 10 s).
    pub rig_end_s: f64,
    /// Lift of the right rail under the front bogie, m (thesis: 50 mm; 0: no rig motion).
    pub rig_height_m: f64,
    /// Shape of the lift in time: [`RampShape::Linear`] (thesis Fig. 4.8b) or
    /// [`RampShape::Smooth`].
    pub ramp: RampShape,
    /// Track abscissa of the car's reference point, m. The lifted stretch spans 3 m to 7 m
    /// ahead of it (the front bogie of the reference car is 5 m ahead, its wheelsets 1 m either
    /// side), as in `tracks/thesis_twist_rig.toml`.
    pub position_m: f64,
    /// Changes to the circuit (valves removed, leaks).
    pub circuit: CircuitEdits,
    /// Sampling interval of the results, s.
    pub output_interval_s: f64,
    /// Integrator settings (default [`SolverSettings::standing_car`]).
    pub solver: SolverSettings,
}

impl Default for DqqScenario {
    fn default() -> Self {
        Self {
            heat_transfer_w_per_k: Some(0.0),
            t_end_s: 60.0,
            rig_start_s: 5.0,
            rig_end_s: 10.0,
            rig_height_m: 0.05,
            ramp: RampShape::Linear,
            position_m: 15.0,
            circuit: CircuitEdits::default(),
            output_interval_s: 0.1,
            solver: SolverSettings::standing_car(),
        }
    }
}

impl DqqScenario {
    fn check(&self) -> Result<(), String> {
        for (n, v) in [
            ("t_end_s", self.t_end_s),
            ("output_interval_s", self.output_interval_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{n} = {v} must be finite and > 0"));
            }
        }
        self.solver.check()?;
        if !(self.rig_start_s.is_finite()
            && self.rig_start_s >= 0.0
            && self.rig_end_s.is_finite()
            && self.rig_end_s > self.rig_start_s)
        {
            return Err(format!(
                "rig_start_s = {} and rig_end_s = {} must satisfy 0 ≤ start < end",
                self.rig_start_s, self.rig_end_s
            ));
        }
        if !(self.rig_height_m.is_finite() && self.rig_height_m.abs() <= 0.2) {
            return Err(format!(
                "rig_height_m = {} must be within ±0.2 m",
                self.rig_height_m
            ));
        }
        if !(self.position_m.is_finite() && (10.0..=1e4).contains(&self.position_m)) {
            return Err(format!(
                "position_m = {} must be in 10 … 10000 m",
                self.position_m
            ));
        }
        Ok(())
    }

    /// The rig: a straight track 15 m longer than the car position, the right rail lifted
    /// over [position + 3, position + 7] m by the ramp in time (Fig. 4.8b, see the module
    /// documentation).
    pub fn track(&self) -> Result<Track, String> {
        let track = Track::straight(self.position_m + 15.0);
        if self.rig_height_m == 0.0 {
            return Ok(track);
        }
        track
            .with_jack(RailJack {
                rail: Rail::Right,
                start_m: self.position_m + 3.0,
                end_m: self.position_m + 7.0,
                ramp_m: 0.0,
                time_s: vec![self.rig_start_s, self.rig_end_s],
                displacement_m: vec![0.0, self.rig_height_m],
                shape: self.ramp,
            })
            .map_err(|e| format!("twist rig: {e}"))
    }

    /// Lift of the rig at time `t`, m.
    pub fn rig_displacement_m(&self, t: f64) -> f64 {
        let tau = ((t - self.rig_start_s) / (self.rig_end_s - self.rig_start_s)).clamp(0.0, 1.0);
        match self.ramp {
            RampShape::Linear => tau * self.rig_height_m,
            RampShape::Smooth => tau * tau * (3.0 - 2.0 * tau) * self.rig_height_m,
        }
    }
}

/// Cumulative solver counters at one sample time of a standing-car run.
#[derive(Clone, Debug)]
pub struct DqqProgress {
    /// Sample time, s.
    pub t_s: f64,
    /// Solver counters up to `t_s`.
    pub stats: SolverStats,
    /// Error sums per unknown up to `t_s` (`SolverProfile::error_share`).
    pub error_share: Vec<f64>,
}

/// Summary of a standing-car run.
#[derive(Clone, Debug)]
pub struct DqqRun {
    /// Channel names (unit in the name).
    pub channels: Vec<String>,
    /// Sample times, s (empty unless kept by [`run_dqq`]).
    pub times: Vec<f64>,
    /// Samples (empty unless kept by [`run_dqq`]).
    pub samples: Vec<Vec<f64>>,
    /// Wheel names (`<wheelset>.<side>`), in the order of [`DqqRun::q0_n`].
    pub wheels: Vec<String>,
    /// Wheel loads at the static equilibrium, N.
    pub q0_n: Vec<f64>,
    /// Largest |ΔQ/Q| of each wheel over the run.
    pub dqq_max_per_wheel: Vec<f64>,
    /// Largest |ΔQ/Q| over wheels and time.
    pub dqq_max: f64,
    /// Time of [`DqqRun::dqq_max`], s.
    pub dqq_max_time_s: f64,
    /// Air supplied by the levelling valves, kg.
    pub air_injected_kg: f64,
    /// Air exhausted to the atmosphere, kg.
    pub air_exhausted_kg: f64,
    /// Air stored at the start and at the end, kg.
    pub air_stored_kg: [f64; 2],
    /// Solver counters.
    pub stats: SolverStats,
    /// Wall-time split of the integration and the unknowns' shares of the local error.
    pub profile: SolverProfile,
    /// Unknown names (index as in [`SolverProfile::worst_error_components`]).
    pub unknown_names: Vec<String>,
    /// Names of the root functions (`Dae::root_names`), indexed as
    /// `SolverStats::root_firings`.
    pub root_names: Vec<String>,
    /// Solver counters and error sums at every sample time after the first (cumulative):
    /// where in the run the steps, Jacobians and failures go, and which unknowns set the
    /// step there.
    pub progress: Vec<DqqProgress>,
    /// Wall time of the integration (equilibrium excluded), s.
    pub wall_time_s: f64,
    /// Time reached, s.
    pub t_end_s: f64,
}

impl DqqRun {
    /// Air balance error (stored change − (entered − exhausted)), kg.
    pub fn air_balance_error_kg(&self) -> f64 {
        (self.air_stored_kg[1] - self.air_stored_kg[0])
            - (self.air_injected_kg - self.air_exhausted_kg)
    }
    /// Index of a channel.
    pub fn channel(&self, name: &str) -> Option<usize> {
        self.channels.iter().position(|c| c == name)
    }
    /// The kept history of channel `name`.
    pub fn history(&self, name: &str) -> Option<Vec<f64>> {
        let c = self.channel(name)?;
        Some(self.samples.iter().map(|r| r[c]).collect())
    }
}

/// Builds the standing car: the vehicle on the rig's rails with wheel/rail contact (constraint
/// normal contact, default creep law at the held rolling speed v_min, which makes the creep
/// forces viscous at rest) and its circuit as edited by the scenario.
pub fn dqq_dae(
    spec: &VehicleSpec,
    sc: &DqqScenario,
) -> Result<(VehicleDae<PneumaticSecondary>, Arc<Track>), ExperimentError> {
    sc.check().map_err(ExperimentError::Parameter)?;
    let spec = sc.solver.apply_to(sc.circuit.apply(spec)?)?;
    let radius = spec
        .wheelsets
        .first()
        .map(|w| w.wheel_radius_m)
        .ok_or_else(|| ExperimentError::Parameter("the vehicle has no [[wheelset]]".into()))?;
    let track = Arc::new(sc.track().map_err(ExperimentError::Parameter)?);
    let contact = WheelRailContact::s1002_60e1(radius, ContactSettings::default(), track.clone())
        .map_err(ExperimentError::Parameter)?;
    let opts = BuildOptions {
        track: track.clone(),
        progression: Progression::stationary(sc.position_m),
        contact: Some(Arc::new(contact)),
        fix_wheelsets: false,
        extensions: Vec::new(),
    };
    let vehicle = Vehicle::build(&spec, &opts)?;
    let sec = PneumaticSecondary::from_vehicle(
        &vehicle,
        &PneumaticOptions {
            heat_transfer_w_per_k: sc.heat_transfer_w_per_k,
        },
    )?;
    Ok((VehicleDae::new(vehicle, sec), track))
}

/// A prepared standing-car run: model, equilibrium, reported channels.
pub struct DqqSetup {
    dae: VehicleDae<PneumaticSecondary>,
    scenario: DqqScenario,
    equilibrium: Equilibrium,
    channels: Channels,
    wheels: Vec<String>,
    /// Channels of the wheel loads Q and of ΔQ/Q, per wheel.
    q_channels: Vec<Channel>,
    dqq_channels: Vec<Channel>,
    q_outputs: Vec<usize>,
    bumpstop_outputs: Vec<usize>,
    cb_coords: Vec<usize>,
    q0: Vec<f64>,
}

impl DqqSetup {
    /// Builds the model and solves its static equilibrium (rig at rest, level rails).
    pub fn new(spec: &VehicleSpec, sc: &DqqScenario) -> Result<Self, ExperimentError> {
        let (dae, _track) = dqq_dae(spec, sc)?;
        let equilibrium = solve_equilibrium(&dae, &EquilibriumOptions::default())?;
        let vehicle = dae.vehicle();
        let model = &vehicle.model;
        let mut channels = Channels::new();
        channels.push("rig.displacement_m", "m");
        let mut wheels = Vec::new();
        let mut q_outputs = Vec::new();
        for (k, n) in model.output_names().iter().enumerate() {
            if let Some(stem) = n.strip_suffix(".q_n") {
                let wheel = stem.replace(".wheel_rail", "");
                q_outputs.push(k);
                wheels.push(wheel);
            }
        }
        if wheels.is_empty() {
            return Err(ExperimentError::Parameter(
                "the vehicle has no wheel on rails (no wheel load output `*.q_n`)".into(),
            ));
        }
        let q_channels: Vec<Channel> = wheels
            .iter()
            .map(|w| channels.push(format!("{w}.q_n"), "N"))
            .collect();
        let dqq_channels: Vec<Channel> = wheels
            .iter()
            .map(|w| channels.push(format!("{w}.dqq"), "1"))
            .collect();
        for a in &vehicle.air_springs {
            channels.push(format!("{}.z_m", a.name), "m");
        }
        for l in &vehicle.levers {
            channels.push(format!("{}.lever_m", l.name), "m");
        }
        let tree = model.tree();
        let cb_coords: Vec<usize> = match tree.id("carbody").map(|id| tree.body(id)) {
            Some(cb) if cb.nv == 6 => vec![cb.v_offset + 2, cb.v_offset + 3],
            _ => Vec::new(),
        };
        if !cb_coords.is_empty() {
            channels.push("carbody.z_m", "m");
            channels.push("carbody.roll_rad", "rad");
        }
        let mut bumpstop_outputs = Vec::new();
        for (k, f) in model.forces().iter().enumerate() {
            let names = f.output_names();
            if names.len() == 2 && names[0] == "displacement_m" && names[1] == "force_n" {
                bumpstop_outputs.push(model.force_offsets(k).2 + 1);
                channels.push(format!("{}.force_n", f.name()), "N");
            }
        }
        for c in dae.secondary().circuit().log_channels() {
            channels.push(c.name.clone(), c.unit.to_string());
        }
        let mut setup = Self {
            dae,
            scenario: sc.clone(),
            equilibrium,
            channels,
            wheels,
            q_channels,
            dqq_channels,
            q_outputs,
            bumpstop_outputs,
            cb_coords,
            q0: Vec::new(),
        };
        let mut ws = setup.dae.workspace();
        let mut row = Vec::new();
        let mut log = vec![0.0; setup.dae.secondary().circuit().log_channels().len()];
        let y0 = setup.equilibrium.y.clone();
        setup.record(0.0, &y0, &mut ws, &mut row, &mut log)?;
        setup.q0 = setup.q_channels.iter().map(|c| c.of(&row)).collect();
        if let Some((w, q)) = setup
            .wheels
            .iter()
            .zip(&setup.q0)
            .find(|(_, q)| !(q.is_finite() && **q > 0.0))
        {
            return Err(ExperimentError::Parameter(format!(
                "wheel {w} carries no load at the static equilibrium (Q₀ = {q} N)"
            )));
        }
        Ok(setup)
    }

    /// The assembled DAE.
    pub fn dae(&self) -> &VehicleDae<PneumaticSecondary> {
        &self.dae
    }

    /// The static equilibrium the run starts from.
    pub fn equilibrium(&self) -> &Equilibrium {
        &self.equilibrium
    }

    /// Reported channels.
    pub fn channels(&self) -> &Channels {
        &self.channels
    }

    /// Wheel names (`<wheelset>.<side>`).
    pub fn wheels(&self) -> &[String] {
        &self.wheels
    }

    /// Wheel loads at the static equilibrium, N.
    pub fn q0_n(&self) -> &[f64] {
        &self.q0
    }

    /// The scenario.
    pub fn scenario(&self) -> &DqqScenario {
        &self.scenario
    }

    fn record(
        &self,
        t: f64,
        y: &[f64],
        ws: &mut <VehicleDae<PneumaticSecondary> as Dae>::Workspace,
        row: &mut Vec<f64>,
        circuit_log: &mut [f64],
    ) -> Result<(), ExperimentError> {
        let dae = &self.dae;
        let model = &dae.vehicle().model;
        // the valve and bumpstop modes of the state (the flows of the log are gated by them)
        dae.init_modes(t, y, ws)
            .map_err(|e| ExperimentError::Solver {
                t,
                message: e.to_string(),
            })?;
        let lambda = &y[dae.layout().lambda..dae.layout().lambda + model.nc()];
        let inputs = std::mem::take(&mut ws.inputs);
        force_element_outputs(model, &mut ws.data, t, &inputs, lambda);
        ws.inputs = inputs;
        row.clear();
        row.push(self.scenario.rig_displacement_m(t));
        for &o in &self.q_outputs {
            row.push(ws.data.outputs[o]);
        }
        for (k, &o) in self.q_outputs.iter().enumerate() {
            let q0 = self.q0.get(k).copied().unwrap_or(f64::NAN);
            row.push(ws.data.outputs[o] / q0 - 1.0);
        }
        row.extend(ws.z.iter().copied());
        row.extend(ws.lever.iter().copied());
        for &c in &self.cb_coords {
            row.push(y[c]);
        }
        for &o in &self.bumpstop_outputs {
            row.push(ws.data.outputs[o]);
        }
        push_circuit_log(dae, y, ws, circuit_log, row);
        Ok(())
    }

    /// Restarts the integration at its current time t from the post-impact state of a jump of
    /// the rail velocity at t: the contact impulse Λ changes the velocities by Δv with
    /// M Δv = Gᵀ Λ and G (v + Δv) + ∂h/∂t(t⁺) = 0 (M the mass matrix, G the constraint
    /// Jacobian, both read from the residual: ∂r_v/∂v' and ∂r_hv/∂v); the coordinate rates
    /// follow (q' = v). Forces, accelerations and pneumatic states are continuous across the
    /// impact and are left to the first step.
    fn restart_after_impact(&self, solver: &mut Bdf<&PneumaticDae>) -> Result<(), String> {
        let dae = &self.dae;
        let model = &dae.vehicle().model;
        let (nv, nc) = (model.nv(), model.nc());
        let lay = *dae.layout();
        let t = solver.t();
        // the rail velocity just after the jump
        let t_after = t + 1e-9 * t.abs().max(1.0);
        let mut y = solver.y().to_vec();
        let mut yp = solver.yp().to_vec();
        let n = y.len();
        let ws = solver.workspace_mut();
        let mut r0 = vec![0.0; n];
        let mut r = vec![0.0; n];
        let err = |e: pneumetro_dae::EvalError| format!("impact restart: {e}");
        dae.residual(t_after, &y, &yp, ws, &mut r0).map_err(err)?;
        let mut kkt = DMatrix::<f64>::zeros(nv + nc, nv + nc);
        let mut rhs = DVector::<f64>::zeros(nv + nc);
        for j in 0..nv {
            // r_hv = G v + ∂h/∂t is linear in v, r_v = M v' + … is linear in v'
            let dv = 1e-3;
            y[lay.v + j] += dv;
            dae.residual(t_after, &y, &yp, ws, &mut r).map_err(err)?;
            y[lay.v + j] -= dv;
            for i in 0..nc {
                let g = (r[lay.lambda + i] - r0[lay.lambda + i]) / dv;
                kkt[(nv + i, j)] = g;
                kkt[(j, nv + i)] = -g;
            }
            let da = 1.0;
            yp[lay.v + j] += da;
            dae.residual(t_after, &y, &yp, ws, &mut r).map_err(err)?;
            yp[lay.v + j] -= da;
            for i in 0..nv {
                kkt[(i, j)] = (r[lay.v + i] - r0[lay.v + i]) / da;
            }
        }
        for i in 0..nc {
            rhs[nv + i] = -r0[lay.lambda + i];
        }
        let x = kkt
            .full_piv_lu()
            .solve(&rhs)
            .ok_or("impact restart: singular impact equations (mass matrix and constraints)")?;
        for j in 0..nv {
            y[lay.v + j] += x[j];
            yp[lay.q + j] += x[j];
        }
        solver.reinit(t, &y, &yp).map_err(|e| e.to_string())
    }

    /// Integrates the run; `on_sample(t, values)` receives every sample (values in the order of
    /// [`DqqSetup::channels`]) as soon as it is computed. Returns the summary quantities.
    pub fn run(&self, sink: &mut dyn Sink) -> Result<DqqRun, ExperimentError> {
        let dae = &self.dae;
        let sc = &self.scenario;
        let eq = &self.equilibrium;
        let circuit = dae.secondary().circuit();
        let fail = |t: f64| {
            move |e: pneumetro_dae::SolverError| ExperimentError::Solver {
                t,
                message: e.to_string(),
            }
        };
        let mut solver = sc
            .solver
            .start(dae, &eq.y, &eq.yp)
            .map_err(|message| ExperimentError::Solver { t: 0.0, message })?;
        // the ramp's ends (jumps of the rail velocity or acceleration) are known times: stop
        // there; after a velocity jump, restart from the post-impact state
        let impacts = sc.ramp == RampShape::Linear;
        let corners = if sc.rig_height_m != 0.0 {
            vec![sc.rig_start_s, sc.rig_end_s]
        } else {
            Vec::new()
        };
        let mut ws = dae.workspace();
        let n_circuit = circuit.log_channels().len();
        let mut circuit_log = vec![0.0; n_circuit];
        let mut row = Vec::with_capacity(self.channels.len());
        let air = AirColumns::new(circuit, self.channels.len());
        let nw = self.wheels.len();
        self.record(0.0, &eq.y, &mut ws, &mut row, &mut circuit_log)?;
        sink.sample(0.0, &row)
            .map_err(|message| ExperimentError::Sink { t: 0.0, message })?;
        let stored0 = air.stored(&row);
        let mut per_wheel = vec![0.0f64; nw];
        let (mut dqq_max, mut dqq_t) = (0.0f64, 0.0);
        let n_out = (sc.t_end_s / sc.output_interval_s).round().max(1.0) as usize;
        let mut progress = Vec::with_capacity(n_out);
        let start = Instant::now();
        let mut next_corner = 0;
        // the next corner is a stop time from the start, so that no step (which may run ahead
        // of the output times) crosses it
        let arm = |solver: &mut Bdf<&PneumaticDae>, next: usize| -> Result<(), ExperimentError> {
            match corners.get(next) {
                Some(&tc) if tc > solver.t_internal() + 1e-12 => {
                    solver.set_stop_time(tc).map_err(fail(solver.t()))
                }
                _ => Ok(()),
            }
        };
        arm(&mut solver, next_corner)?;
        for k in 1..=n_out {
            let t_out = (k as f64 * sc.output_interval_s).min(sc.t_end_s);
            while next_corner < corners.len() && corners[next_corner] <= t_out + 1e-12 {
                let tc = corners[next_corner];
                next_corner += 1;
                if tc > solver.t() + 1e-12 {
                    solver.solve_to(tc).map_err(fail(solver.t()))?;
                }
                if impacts {
                    self.restart_after_impact(&mut solver)
                        .map_err(|message| ExperimentError::Solver { t: tc, message })?;
                }
                arm(&mut solver, next_corner)?;
            }
            if solver.t() < t_out - 1e-12 {
                solver.solve_to(t_out).map_err(fail(solver.t()))?;
            }
            progress.push(DqqProgress {
                t_s: t_out,
                stats: solver.stats(),
                error_share: solver.profile().error_share.clone(),
            });
            let y = solver.y().to_vec();
            self.record(t_out, &y, &mut ws, &mut row, &mut circuit_log)?;
            for (m, c) in per_wheel.iter_mut().zip(&self.dqq_channels) {
                let v = c.of(&row);
                *m = m.max(v.abs());
                if v.abs() > dqq_max {
                    dqq_max = v.abs();
                    dqq_t = t_out;
                }
            }
            sink.sample(t_out, &row)
                .map_err(|message| ExperimentError::Sink { t: t_out, message })?;
        }
        let wall = start.elapsed().as_secs_f64();
        sink.solver_stats(sc.t_end_s, &solver.stats());
        Ok(DqqRun {
            channels: self.channels.iter().map(|c| c.0.to_string()).collect(),
            times: Vec::new(),
            samples: Vec::new(),
            wheels: self.wheels.clone(),
            q0_n: self.q0.clone(),
            dqq_max_per_wheel: per_wheel,
            dqq_max,
            dqq_max_time_s: dqq_t,
            air_injected_kg: air.supplied(&row),
            air_exhausted_kg: air.exhausted(&row),
            air_stored_kg: [stored0, air.stored(&row)],
            stats: solver.stats(),
            profile: solver.profile().clone(),
            unknown_names: dae.unknown_names(),
            root_names: dae.root_names(),
            progress,
            wall_time_s: wall,
            t_end_s: sc.t_end_s,
        })
    }
}

/// Runs the scenario on the vehicle `spec`, keeping every sample.
pub fn run_dqq(spec: &VehicleSpec, sc: &DqqScenario) -> Result<DqqRun, ExperimentError> {
    let setup = DqqSetup::new(spec, sc)?;
    let mut times = Vec::new();
    let mut samples = Vec::new();
    let mut run = setup.run(&mut |t: f64, row: &[f64]| {
        times.push(t);
        samples.push(row.to_vec());
        Ok(())
    })?;
    run.times = times;
    run.samples = samples;
    Ok(run)
}
