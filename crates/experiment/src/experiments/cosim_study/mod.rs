//! Monolithic against co-simulated ΔQ/Q twist test (thesis §4.2.1 with its valves, h_eq 0):
//! the same standing car integrated as one DAE and as two exchanging subsystems, each sampled
//! on the same grid; the deviations of ΔQ/Q, the carbody roll angle, the bellows pressures and
//! the air injected from a tight-tolerance monolithic reference.

use crate::contract::ExperimentError;
use crate::experiments::dqq::standing_car::{DqqScenario, DqqSetup};
use crate::experiments::vehicle_run::{PneumaticDae, PneumaticWorkspace};
use crate::solver::SolverSettings;
use pneumetro_dae::{Dae, SolverStats};
use pneumetro_multibody::force_element_outputs;
use pneumetro_track::rig::RampShape;
use pneumetro_vehicle::cosim::{CosimError, CosimOptions, CosimStart, CosimStats, cosimulate};
use pneumetro_vehicle::secondary::{PortState, Secondary};
use pneumetro_vehicle::{VehicleError, VehicleSpec};
use std::time::Instant;

/// Why a comparison run failed.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// Building the standing car or its equilibrium failed.
    #[error(transparent)]
    Dqq(#[from] ExperimentError),
    /// The vehicle has not what the comparison reads.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// The co-simulation failed.
    #[error(transparent)]
    Cosim(#[from] CosimError),
    /// The monolithic run failed.
    #[error("monolithic run at t = {t:.6} s: {message}")]
    Monolithic {
        /// Time reached, s.
        t: f64,
        /// Message.
        message: String,
    },
    /// The scenario's rig ramp cannot be co-simulated.
    #[error(
        "the co-simulation study needs ramp = Smooth: the linear ramp's velocity steps are impacts that only the monolithic run restarts from (crate::dqq)"
    )]
    LinearRamp,
}

/// The compared quantities on the sampling grid.
#[derive(Clone, Debug, Default)]
pub struct Trajectory {
    /// Sample times, s.
    pub times: Vec<f64>,
    /// ΔQ/Q of every wheel (Eq. 4.2), per sample.
    pub dqq: Vec<Vec<f64>>,
    /// Carbody roll angle, rad.
    pub roll_rad: Vec<f64>,
    /// Bellows pressures (air-spring order), Pa, per sample.
    pub bellows_pressure_pa: Vec<Vec<f64>>,
    /// Air supplied by the levelling valves since the start, kg.
    pub air_injected_kg: Vec<f64>,
}

impl Trajectory {
    /// Largest |ΔQ/Q| over wheels and samples.
    pub fn dqq_max(&self) -> f64 {
        self.dqq
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(v.abs()))
    }
    /// Largest |roll angle|, rad.
    pub fn roll_max_rad(&self) -> f64 {
        self.roll_rad.iter().fold(0.0f64, |m, v| m.max(v.abs()))
    }
}

/// Largest deviations of a trajectory from a reference on the same grid.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Deviation {
    /// max |ΔQ/Q − ΔQ/Q_ref| over wheels and samples.
    pub dqq: f64,
    /// max |roll − roll_ref|, rad.
    pub roll_rad: f64,
    /// max |p − p_ref| over bellows and samples, Pa.
    pub bellows_pressure_pa: f64,
    /// max |air injected − reference| over samples, kg.
    pub air_injected_kg: f64,
}

/// The deviation of `run` from `reference` (same sampling grid; NaN if the grids differ).
pub fn deviation(run: &Trajectory, reference: &Trajectory) -> Deviation {
    if run.times.len() != reference.times.len() {
        return Deviation {
            dqq: f64::NAN,
            roll_rad: f64::NAN,
            bellows_pressure_pa: f64::NAN,
            air_injected_kg: f64::NAN,
        };
    }
    let max_abs = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
    };
    let nested = |a: &[Vec<f64>], b: &[Vec<f64>]| {
        a.iter()
            .zip(b)
            .fold(0.0f64, |m, (x, y)| m.max(max_abs(x, y)))
    };
    Deviation {
        dqq: nested(&run.dqq, &reference.dqq),
        roll_rad: max_abs(&run.roll_rad, &reference.roll_rad),
        bellows_pressure_pa: nested(&run.bellows_pressure_pa, &reference.bellows_pressure_pa),
        air_injected_kg: max_abs(&run.air_injected_kg, &reference.air_injected_kg),
    }
}

/// One sampled run with its cost.
#[derive(Clone, Debug)]
pub struct StudyRun {
    /// The compared quantities.
    pub trajectory: Trajectory,
    /// Wall time of the integration (equilibrium excluded), s.
    pub wall_time_s: f64,
    /// Integrator steps (both subsystems for a co-simulation).
    pub steps: u64,
    /// Residual evaluations (both subsystems, Jacobian columns included).
    pub residual_evals: u64,
    /// Events handled (both subsystems).
    pub events: u64,
    /// Of those, mode switches that kept the BDF history (`EventAction::ContinueSwitched`).
    pub continuous_switches: u64,
    /// Restarts after events whose consistent re-initialisation failed
    /// (`SolverStats::event_ic_failures`, both subsystems).
    pub event_ic_failures: u64,
}

/// Reads the compared quantities from a state of the monolithic layout.
struct Recorder<'a> {
    dae: &'a PneumaticDae,
    q_outputs: Vec<usize>,
    q0: Vec<f64>,
    roll: usize,
    pressure_cols: Vec<usize>,
    air_col: usize,
    ws: PneumaticWorkspace,
    log: Vec<f64>,
}

impl<'a> Recorder<'a> {
    fn new(setup: &'a DqqSetup) -> Result<Self, StudyError> {
        let dae = setup.dae();
        let vehicle = dae.vehicle();
        let model = &vehicle.model;
        let file = vehicle.file.as_str();
        let q_outputs: Vec<usize> = model
            .output_names()
            .iter()
            .enumerate()
            .filter(|(_, n)| n.ends_with(".q_n"))
            .map(|(k, _)| k)
            .collect();
        let tree = model.tree();
        let roll = match tree.id("carbody").map(|id| tree.body(id)) {
            Some(cb) if cb.nv == 6 => dae.layout().q + cb.v_offset + 3,
            _ => {
                return Err(VehicleError::invalid(
                    file,
                    "carbody",
                    "the comparison needs a free (6-dof) body `carbody`",
                )
                .into());
            }
        };
        let circuit = dae.secondary().circuit();
        let col = |name: &str| {
            circuit.log_channel_index(name).ok_or_else(|| {
                VehicleError::invalid(
                    file,
                    "pneumatic",
                    format!("no circuit log channel `{name}`"),
                )
            })
        };
        let pressure_cols = vehicle
            .air_springs
            .iter()
            .map(|a| col(&format!("{}.pressure_pa", a.name)))
            .collect::<Result<Vec<_>, _>>()?;
        let air_col = col("air.supplied_kg")?;
        Ok(Self {
            dae,
            q_outputs,
            q0: setup.q0_n().to_vec(),
            roll,
            pressure_cols,
            air_col,
            ws: dae.workspace(),
            log: vec![0.0; circuit.log_channels().len()],
        })
    }

    fn record(&mut self, t: f64, y: &[f64], out: &mut Trajectory) -> Result<(), String> {
        let dae = self.dae;
        let model = &dae.vehicle().model;
        let ws = &mut self.ws;
        dae.ports(t, y, ws).map_err(|e| e.to_string())?;
        let lambda = &y[dae.layout().lambda..dae.layout().lambda + model.nc()];
        let inputs = std::mem::take(&mut ws.inputs);
        force_element_outputs(model, &mut ws.data, t, &inputs, lambda);
        ws.inputs = inputs;
        out.times.push(t);
        out.dqq.push(
            self.q_outputs
                .iter()
                .zip(&self.q0)
                .map(|(&o, q0)| ws.data.outputs[o] / q0 - 1.0)
                .collect(),
        );
        out.roll_rad.push(y[self.roll]);
        let ports = PortState {
            z: &ws.z,
            zdot: &ws.zdot,
            lever: &ws.lever,
        };
        dae.secondary().log_values(
            &y[dae.secondary_offset()..],
            &ports,
            &mut ws.secondary,
            &mut self.log,
        );
        out.bellows_pressure_pa
            .push(self.pressure_cols.iter().map(|&c| self.log[c]).collect());
        out.air_injected_kg.push(self.log[self.air_col]);
        Ok(())
    }
}

/// The prepared comparison: the standing car of `scenario` at its static equilibrium.
pub struct CosimStudy {
    setup: DqqSetup,
}

impl CosimStudy {
    /// Builds the car and its equilibrium. The run length and the rig times of `scenario`
    /// should be whole multiples of the exchange intervals that will be compared.
    /// The rig must use the smooth ramp ([`RampShape::Smooth`]): the linear ramp's velocity
    /// steps need the impact restart of the monolithic ΔQ/Q run, which the explicit exchange has
    /// no counterpart for.
    pub fn new(spec: &VehicleSpec, scenario: &DqqScenario) -> Result<Self, StudyError> {
        if scenario.ramp != RampShape::Smooth {
            return Err(StudyError::LinearRamp);
        }
        Ok(Self {
            setup: DqqSetup::new(spec, scenario)?,
        })
    }

    /// The standing-car set-up.
    pub fn setup(&self) -> &DqqSetup {
        &self.setup
    }

    fn n_outputs(&self) -> usize {
        let sc = self.setup.scenario();
        (sc.t_end_s / sc.output_interval_s).round().max(1.0) as usize
    }

    /// The monolithic run at relative tolerance `rtol`, sampled every output interval.
    pub fn monolithic(&self, rtol: f64) -> Result<StudyRun, StudyError> {
        let dae = self.setup.dae();
        let sc = self.setup.scenario();
        let eq = self.setup.equilibrium();
        let settings = SolverSettings::uniform(rtol, 1e-8);
        let fail = |t: f64| move |message: String| StudyError::Monolithic { t, message };
        let mut rec = Recorder::new(&self.setup)?;
        let mut out = Trajectory::default();
        let start = Instant::now();
        let mut solver = settings.start(dae, &eq.y, &eq.yp).map_err(fail(0.0))?;
        rec.record(0.0, &eq.y, &mut out).map_err(fail(0.0))?;
        // the ends of the rig ramp (jumps of the rail acceleration) are hit exactly
        let mut corners: Vec<f64> = if sc.rig_height_m != 0.0 {
            vec![sc.rig_start_s, sc.rig_end_s]
        } else {
            Vec::new()
        };
        corners.retain(|&c| c > 0.0);
        let n_out = self.n_outputs();
        for k in 1..=n_out {
            let t_out = (k as f64 * sc.output_interval_s).min(sc.t_end_s);
            while solver.t() < t_out - 1e-12 {
                if let Some(&c) = corners
                    .iter()
                    .find(|&&c| c > solver.t_internal() && c <= t_out)
                {
                    solver
                        .set_stop_time(c)
                        .map_err(|e| fail(solver.t())(e.to_string()))?;
                }
                solver
                    .solve_to(t_out)
                    .map_err(|e| fail(solver.t())(e.to_string()))?;
            }
            let y = solver.y().to_vec();
            rec.record(t_out, &y, &mut out).map_err(fail(t_out))?;
        }
        let stats: SolverStats = solver.stats();
        Ok(StudyRun {
            trajectory: out,
            wall_time_s: start.elapsed().as_secs_f64(),
            steps: stats.steps,
            residual_evals: stats.residual_evals + stats.jacobian_residual_evals,
            events: stats.events,
            continuous_switches: stats.continuous_switches,
            event_ic_failures: stats.event_ic_failures,
        })
    }

    /// The co-simulated run, sampled every output interval (a whole number of exchanges).
    pub fn cosimulated(&self, opts: &CosimOptions) -> Result<(StudyRun, CosimStats), StudyError> {
        let dae = self.setup.dae();
        let sc = self.setup.scenario();
        let eq = self.setup.equilibrium();
        let every = (sc.output_interval_s / opts.exchange_interval_s).round();
        if every < 1.0
            || (every * opts.exchange_interval_s - sc.output_interval_s).abs()
                > 1e-9 * sc.output_interval_s
        {
            return Err(CosimError::Parameter(format!(
                "output_interval_s = {} must be a whole number of exchange intervals of {} s",
                sc.output_interval_s, opts.exchange_interval_s
            ))
            .into());
        }
        let atol = SolverSettings::uniform(opts.rtol, 1e-8).absolute_tolerances(dae, &eq.y);
        let mut rec = Recorder::new(&self.setup)?;
        let mut out = Trajectory::default();
        let start = Instant::now();
        let stats = cosimulate(
            dae,
            CosimStart {
                y: &eq.y,
                yp: &eq.yp,
                atol: &atol,
            },
            opts,
            sc.t_end_s,
            every as usize,
            &mut |t, y| rec.record(t, y, &mut out),
        )?;
        let wall = start.elapsed().as_secs_f64();
        let (m, p) = (&stats.mechanics, &stats.pneumatics);
        Ok((
            StudyRun {
                trajectory: out,
                wall_time_s: wall,
                steps: m.steps + p.steps,
                residual_evals: m.residual_evals
                    + m.jacobian_residual_evals
                    + p.residual_evals
                    + p.jacobian_residual_evals,
                events: m.events + p.events,
                continuous_switches: m.continuous_switches + p.continuous_switches,
                event_ic_failures: m.event_ic_failures + p.event_ic_failures,
            },
            stats,
        ))
    }
}
