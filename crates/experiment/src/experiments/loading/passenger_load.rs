//! Loading and unloading in station (thesis §4.2.3, Fig. 4.10; results §4.3.2, Fig. 4.13–4.14,
//! Table 4.4): the car stands on fixed wheelsets (no wheel/rail contact), the passengers are a
//! vertical force on the carbody floor whose magnitude and lateral point of application follow
//! the ingress of 4 persons/m² over 30 s, a hold to 150 s, the exit of 2 persons/m² and the
//! re-ingress to the maximal load from 165 s to 180 s. The run starts from the static
//! equilibrium and reports bellows displacements and pressures, valve mass flows, bumpstop
//! forces and the air injected by the levelling valves.
//!
//! The thesis gives the profile as a figure only; the timing follows the text, the magnitude
//! uses the parameters below (defaults assumed: 70 kg per person on 30 m² of standing floor, so
//! that 4 persons/m² is half of the full-occupancy payload that doubles the carbody mass,
//! §4.1.1), the lateral path follows Fig. 4.10b: from the right-hand door to the centre during
//! the ingress, back toward the door in proportion to the load leaving during the exit.

use crate::contract::{Channel, Channels, ExperimentError, Sink};
use crate::experiments::vehicle_run::{AirColumns, push_circuit_log};
use crate::solver::SolverSettings;
use pneumetro_dae::{Dae, SolverStats};
use pneumetro_multibody::force_element_outputs;
use pneumetro_multibody::forces::{AppliedLoad, LoadDirection, Table1D};
use pneumetro_multibody::spatial::Vec3;
use pneumetro_vehicle::equilibrium::{Equilibrium, EquilibriumOptions, solve_equilibrium};
use pneumetro_vehicle::secondary::{PneumaticOptions, PneumaticSecondary};
use pneumetro_vehicle::{BuildOptions, Vehicle, VehicleDae, VehicleSpec};
use std::sync::Arc;
use std::time::Instant;

/// Parameters of the loading scenario (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct LoadingScenario {
    /// h_eq of every chamber, W/K (None: the circuit file's values).
    pub heat_transfer_w_per_k: Option<f64>,
    /// End of the run, s.
    pub t_end_s: f64,
    /// Mass of one passenger, kg.
    pub passenger_mass_kg: f64,
    /// Standing floor area, m².
    pub standing_area_m2: f64,
    /// Passenger density after the ingress, persons/m².
    pub ingress_density_per_m2: f64,
    /// Density that leaves in the station, persons/m².
    pub exit_density_per_m2: f64,
    /// End of the ingress, s.
    pub ingress_end_s: f64,
    /// Start of the exit, s.
    pub exit_start_s: f64,
    /// End of the exit and start of the re-ingress, s.
    pub exit_end_s: f64,
    /// End of the re-ingress, s.
    pub reingress_end_s: f64,
    /// Lateral position of the door the passengers use (carbody y, m; right side negative).
    pub door_y_m: f64,
    /// Application point, longitudinal and vertical (carbody frame), m.
    pub load_point_xz_m: [f64; 2],
    /// Sampling interval of the results, s.
    pub output_interval_s: f64,
    /// Integrator settings (default: rtol 1e-6, 1e-8 on every mechanical unknown).
    pub solver: SolverSettings,
}

impl Default for LoadingScenario {
    fn default() -> Self {
        Self {
            heat_transfer_w_per_k: None,
            t_end_s: 180.0,
            passenger_mass_kg: 70.0,
            standing_area_m2: 30.0,
            ingress_density_per_m2: 4.0,
            exit_density_per_m2: 2.0,
            ingress_end_s: 30.0,
            exit_start_s: 150.0,
            exit_end_s: 165.0,
            reingress_end_s: 180.0,
            door_y_m: -1.2,
            load_point_xz_m: [0.0, -0.7],
            output_interval_s: 0.1,
            solver: SolverSettings::uniform(1e-6, 1e-8),
        }
    }
}

impl LoadingScenario {
    /// Force magnitude (N) and lateral point (m) tables of Fig. 4.10.
    pub fn profile(&self, g: f64) -> Result<(Table1D, Table1D), String> {
        let per = self.passenger_mass_kg * self.standing_area_m2 * g;
        let f_in = self.ingress_density_per_m2 * per;
        let f_out = (self.ingress_density_per_m2 - self.exit_density_per_m2) * per;
        let frac = self.exit_density_per_m2 / self.ingress_density_per_m2.max(1e-300);
        let t = [
            0.0,
            self.ingress_end_s,
            self.exit_start_s,
            self.exit_end_s,
            self.reingress_end_s,
        ];
        let mag = Table1D::new(t.to_vec(), vec![0.0, f_in, f_in, f_out, f_in])
            .map_err(|e| format!("load profile: {e}"))?;
        let y = Table1D::new(
            t.to_vec(),
            vec![self.door_y_m, 0.0, 0.0, frac * self.door_y_m, 0.0],
        )
        .map_err(|e| format!("load profile: {e}"))?;
        Ok((mag, y))
    }

    fn check(&self) -> Result<(), String> {
        let pos = [
            ("t_end_s", self.t_end_s),
            ("passenger_mass_kg", self.passenger_mass_kg),
            ("standing_area_m2", self.standing_area_m2),
            ("output_interval_s", self.output_interval_s),
        ];
        for (n, v) in pos {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{n} = {v} must be finite and > 0"));
            }
        }
        if !(self.exit_density_per_m2 >= 0.0
            && self.exit_density_per_m2 <= self.ingress_density_per_m2)
        {
            return Err(format!(
                "exit_density_per_m2 = {} must be in [0, ingress_density_per_m2 = {}]",
                self.exit_density_per_m2, self.ingress_density_per_m2
            ));
        }
        self.solver.check()
    }
}

/// Result of a loading run.
#[derive(Clone, Debug)]
pub struct LoadingRun {
    /// Channel names with their unit in the name (e.g. `front_left.z_m`).
    pub channels: Vec<String>,
    /// Sample times, s.
    pub times: Vec<f64>,
    /// One row of channel values per sample.
    pub samples: Vec<Vec<f64>>,
    /// The static equilibrium the run started from.
    pub equilibrium: Equilibrium,
    /// Air injected by the levelling valves from the supply, kg (Table 4.4).
    pub air_injected_kg: f64,
    /// Air exhausted to the atmosphere, kg.
    pub air_exhausted_kg: f64,
    /// Air stored at the start and at the end, kg.
    pub air_stored_kg: [f64; 2],
    /// Smallest bellows displacement over the run, m (Fig. 4.13).
    pub bellows_displacement_min_m: f64,
    /// Largest bellows displacement, m.
    pub bellows_displacement_max_m: f64,
    /// Largest bumpstop force magnitude, N.
    pub bumpstop_force_max_n: f64,
    /// Solver counters.
    pub stats: SolverStats,
    /// Wall time of the integration (equilibrium excluded), s.
    pub wall_time_s: f64,
    /// End of the run, s.
    pub t_end_s: f64,
}

impl LoadingRun {
    /// Index of a channel.
    pub fn channel(&self, name: &str) -> Option<usize> {
        self.channels.iter().position(|c| c == name)
    }
    /// Value of channel `name` at the sample closest to `t`.
    pub fn value_at(&self, name: &str, t: f64) -> Option<f64> {
        let c = self.channel(name)?;
        let k = self
            .times
            .iter()
            .position(|&x| x >= t - 1e-9)
            .unwrap_or(self.times.len() - 1);
        Some(self.samples[k][c])
    }
}

/// Builds the loading model: the vehicle on fixed wheelsets with the passenger load on the
/// carbody, and its circuit.
pub fn loading_dae(
    spec: &VehicleSpec,
    sc: &LoadingScenario,
) -> Result<VehicleDae<PneumaticSecondary>, ExperimentError> {
    sc.check().map_err(ExperimentError::Parameter)?;
    let (mag, y) = sc
        .profile(spec.gravity_m_per_s2)
        .map_err(ExperimentError::Parameter)?;
    let [x, z] = sc.load_point_xz_m;
    let ext: pneumetro_vehicle::ModelExtension = Arc::new(move |mb| {
        let body = mb
            .tree()
            .id("carbody")
            .ok_or("the vehicle has no body named `carbody` to load")?;
        mb.add_force(Box::new(AppliedLoad {
            name: "passengers".into(),
            body,
            direction: LoadDirection::World(Vec3::new(0.0, 0.0, -1.0)),
            magnitude_n: mag.clone(),
            point_m: [Table1D::constant(x), y.clone(), Table1D::constant(z)],
        }));
        Ok(())
    });
    let opts = BuildOptions {
        fix_wheelsets: true,
        extensions: vec![ext],
        ..Default::default()
    };
    let spec = sc.solver.apply_to(spec.clone())?;
    let vehicle = Vehicle::build(&spec, &opts)?;
    let sec = PneumaticSecondary::from_vehicle(
        &vehicle,
        &PneumaticOptions {
            heat_transfer_w_per_k: sc.heat_transfer_w_per_k,
        },
    )?;
    let mut dae = VehicleDae::new(vehicle, sec);
    dae.set_restart_on_continuous_switches(sc.solver.restart_on_valve_switches);
    Ok(dae)
}

/// Absolute tolerances: 1e-8 m (rad, m/s) for the mechanics, rtol × the circuit's own scales.
pub fn absolute_tolerances(
    dae: &VehicleDae<PneumaticSecondary>,
    y0: &[f64],
    rtol: f64,
) -> Vec<f64> {
    let so = dae.secondary_offset();
    let mut atol = vec![1e-8; dae.dim()];
    let scales = dae.secondary().circuit().unknown_scales(&y0[so..]);
    for (i, s) in scales.iter().enumerate() {
        atol[so + i] = (rtol * s).max(1e-12);
    }
    atol
}

/// Receiver of the samples of a run: (time in s, values in channel order); an error stops the run.
pub type SampleSink<'a> = dyn FnMut(f64, &[f64]) -> Result<(), String> + 'a;

/// A prepared loading run: the model, its equilibrium and the channels it will report.
pub struct LoadingSetup {
    dae: VehicleDae<PneumaticSecondary>,
    scenario: LoadingScenario,
    equilibrium: Equilibrium,
    channels: Channels,
    /// Channels of the bellows displacements and of the bumpstop forces.
    z_channels: Vec<Channel>,
    bumpstop_channels: Vec<Channel>,
    cb_coords: Vec<usize>,
    bumpstop_outputs: Vec<usize>,
    load_output: usize,
}

impl LoadingSetup {
    /// Builds the model and solves its static equilibrium.
    pub fn new(spec: &VehicleSpec, sc: &LoadingScenario) -> Result<Self, ExperimentError> {
        let dae = loading_dae(spec, sc)?;
        let equilibrium = solve_equilibrium(&dae, &EquilibriumOptions::default())?;
        let vehicle = dae.vehicle();
        let model = &vehicle.model;
        let mut channels = Channels::new();
        channels.push("load.magnitude_n", "N");
        channels.push("load.point_y_m", "m");
        let z_channels: Vec<Channel> = vehicle
            .air_springs
            .iter()
            .map(|a| channels.push(format!("{}.z_m", a.name), "m"))
            .collect();
        for l in &vehicle.levers {
            channels.push(format!("{}.lever_m", l.name), "m");
        }
        let tree = model.tree();
        let cb = tree.body(tree.id("carbody").ok_or_else(|| {
            ExperimentError::Parameter("the vehicle has no body named `carbody`".into())
        })?);
        let cb_coords: Vec<usize> = if cb.nv == 6 {
            vec![cb.v_offset + 2, cb.v_offset + 3]
        } else {
            Vec::new()
        };
        if !cb_coords.is_empty() {
            channels.push("carbody.z_m", "m");
            channels.push("carbody.roll_rad", "rad");
        }
        let mut bumpstop_outputs = Vec::new();
        let mut bumpstop_channels = Vec::new();
        for (k, f) in model.forces().iter().enumerate() {
            let names = f.output_names();
            if names.len() == 2 && names[0] == "displacement_m" && names[1] == "force_n" {
                bumpstop_outputs.push(model.force_offsets(k).2 + 1);
                bumpstop_channels.push(channels.push(format!("{}.force_n", f.name()), "N"));
            }
        }
        for c in dae.secondary().circuit().log_channels() {
            channels.push(c.name.clone(), c.unit);
        }
        let load_output = model
            .force_index("passengers")
            .map(|k| model.force_offsets(k).2)
            .unwrap_or(0);
        Ok(Self {
            dae,
            scenario: sc.clone(),
            equilibrium,
            channels,
            z_channels,
            bumpstop_channels,
            cb_coords,
            bumpstop_outputs,
            load_output,
        })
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
        dae.ports(t, y, ws).map_err(|e| ExperimentError::Solver {
            t,
            message: e.to_string(),
        })?;
        let lambda = &y[dae.layout().lambda..dae.layout().lambda + model.nc()];
        let inputs = std::mem::take(&mut ws.inputs);
        force_element_outputs(model, &mut ws.data, t, &inputs, lambda);
        ws.inputs = inputs;
        row.clear();
        row.push(ws.data.outputs[self.load_output]);
        row.push(ws.data.outputs[self.load_output + 2]);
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

    /// Integrates the scenario; `sink` receives every sample (values in the order of
    /// [`LoadingSetup::channels`]) as soon as it is computed, so a failed run keeps what came
    /// before the failure. Returns the summary quantities (samples left empty).
    pub fn run(&self, sink: &mut dyn Sink) -> Result<LoadingRun, ExperimentError> {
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
        // the load's corners are known times: stop there so that no step straddles a kink
        let corners = [
            sc.ingress_end_s,
            sc.exit_start_s,
            sc.exit_end_s,
            sc.reingress_end_s,
        ];
        let mut ws = dae.workspace();
        let n_circuit = circuit.log_channels().len();
        let mut circuit_log = vec![0.0; n_circuit];
        let mut row = Vec::with_capacity(self.channels.len());
        let air = AirColumns::new(circuit, self.channels.len());
        self.record(0.0, &eq.y, &mut ws, &mut row, &mut circuit_log)?;
        sink.sample(0.0, &row)
            .map_err(|message| ExperimentError::Sink { t: 0.0, message })?;
        let stored0 = air.stored(&row);
        let (mut zmin, mut zmax, mut bump_max) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
        let n_out = (sc.t_end_s / sc.output_interval_s).round() as usize;
        let start = Instant::now();
        let mut next_corner = 0;
        for k in 1..=n_out {
            let t_out = (k as f64 * sc.output_interval_s).min(sc.t_end_s);
            while next_corner < corners.len() && corners[next_corner] <= solver.t() + 1e-12 {
                next_corner += 1;
            }
            if next_corner < corners.len()
                && corners[next_corner] <= t_out
                && corners[next_corner] > solver.t()
            {
                solver
                    .set_stop_time(corners[next_corner])
                    .map_err(fail(solver.t()))?;
            }
            solver.solve_to(t_out).map_err(fail(solver.t()))?;
            if solver.t() < t_out - 1e-12 {
                // stopped at a corner: continue to the output time
                solver.solve_to(t_out).map_err(fail(solver.t()))?;
            }
            let y = solver.y().to_vec();
            self.record(t_out, &y, &mut ws, &mut row, &mut circuit_log)?;
            for z in self.z_channels.iter().map(|c| c.of(&row)) {
                zmin = zmin.min(z);
                zmax = zmax.max(z);
            }
            for f in self.bumpstop_channels.iter().map(|c| c.of(&row)) {
                bump_max = bump_max.max(f.abs());
            }
            sink.sample(t_out, &row)
                .map_err(|message| ExperimentError::Sink { t: t_out, message })?;
        }
        let wall = start.elapsed().as_secs_f64();
        sink.solver_stats(sc.t_end_s, &solver.stats());
        Ok(LoadingRun {
            air_injected_kg: air.supplied(&row),
            air_exhausted_kg: air.exhausted(&row),
            air_stored_kg: [stored0, air.stored(&row)],
            bellows_displacement_min_m: zmin,
            bellows_displacement_max_m: zmax,
            bumpstop_force_max_n: bump_max,
            stats: solver.stats(),
            wall_time_s: wall,
            t_end_s: sc.t_end_s,
            channels: self.channels.iter().map(|c| c.0.to_string()).collect(),
            times: Vec::new(),
            samples: Vec::new(),
            equilibrium: eq.clone(),
        })
    }
}

/// Runs the scenario on the vehicle `spec`, keeping every sample.
pub fn run_loading(
    spec: &VehicleSpec,
    sc: &LoadingScenario,
) -> Result<LoadingRun, ExperimentError> {
    let setup = LoadingSetup::new(spec, sc)?;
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
