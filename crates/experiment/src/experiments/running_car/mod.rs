//! The car running along a track at constant speed (thesis §4.2.2 curve passing and §4.2.4
//! comfort test): the full vehicle DAE with its pneumatic circuit and the S1002/60E1 wheel/rail
//! contact (constraint normal contact, multipliers = wheel loads Q; creep forces of the chosen
//! law), started from the static equilibrium of the same car standing at the start abscissa
//! with its wheelsets spinning at V/r₀.
//!
//! Reported per sample: carbody lateral, vertical and roll motion relative to its track frame,
//! bellows displacements and valve levers, per wheel Q, Y and Y/Q, the specific force measured
//! by each floor sensor in carbody axes, and every channel of the circuit log (pressures, valve
//! flows, air supplied, exhausted and stored).

use crate::experiments::vehicle_run::{AirColumns, push_circuit_log, start_solver};
use pneumetro_dae::{Dae, SolverOptions, SolverProfile, SolverStats, Tolerance};
use pneumetro_multibody::track::Progression;
use pneumetro_multibody::{
    body_accelerations, crba, force_element_outputs, forward_kinematics_of, point_acceleration,
};
use pneumetro_track::Track;
use pneumetro_vehicle::contact::WheelRailContact;
use pneumetro_vehicle::equilibrium::{Equilibrium, EquilibriumOptions, solve_equilibrium};
use pneumetro_vehicle::secondary::{PneumaticOptions, PneumaticSecondary};
use pneumetro_vehicle::{BuildOptions, Vehicle, VehicleDae, VehicleError, VehicleSpec};
use pneumetro_wheelrail::contact::{ContactSettings, WheelsetContactModel};
use pneumetro_wheelrail::{CreepLaw, Fastsim, TractionBound, WheelsetGeometry};
use std::sync::Arc;
use std::time::Instant;

pub use crate::experiments::loading::passenger_load::SampleSink;

/// Parameters of a run along a track (SI).
#[derive(Clone, Debug)]
pub struct TrackRunScenario {
    /// The track (alignment, irregularities).
    pub track: Arc<Track>,
    /// Constant speed, m/s (> 0).
    pub speed_m_per_s: f64,
    /// Track abscissa of the vehicle reference point (carbody centre) at t = 0, m.
    pub start_m: f64,
    /// End of the run, s.
    pub t_end_s: f64,
    /// h_eq of every chamber, W/K (None: the circuit file's values).
    pub heat_transfer_w_per_k: Option<f64>,
    /// Keep the levelling and safety valves of the circuit (false: the circuit without them,
    /// as for Fig. 4.11).
    pub valves: bool,
    /// Creep-force law of the wheel/rail contact.
    pub creep_law: CreepLaw,
    /// Coefficient of friction.
    pub friction: f64,
    /// Sampling interval of the results, s.
    pub output_interval_s: f64,
    /// Sampling interval of the floor sensors alone, s (None: the sensors are sampled with the
    /// results). A whole fraction of `output_interval_s`: between two result rows only the
    /// carbody kinematics and accelerations are evaluated, not the force elements (wheel/rail
    /// contact, creep) and the circuit log of a full row. The integrator stops at every sensor
    /// time either way, so its steps do not depend on this setting.
    pub sensor_interval_s: Option<f64>,
    /// Relative tolerance of the integrator.
    pub rtol: f64,
    /// Absolute tolerance of the mechanical coordinates and velocities (m, rad, m/s, rad/s).
    pub atol_mechanics: f64,
    /// Factor on `atol_mechanics` for the wheelset velocities: their bounce, roll and yaw
    /// modes on the wheel/rail contact stiffness are the fastest of the car and, at the
    /// common tolerance, set the step size (1.3 ms on the comfort run) while the carbody
    /// results stay the same to four digits with 100.
    pub wheelset_rate_atol_factor: f64,
    /// Factor on `atol_mechanics` for the bogie velocities (bodies named `bogie…`). With the
    /// wheelset velocities loosened, the bogie lateral and roll velocities set the step of the
    /// comfort run (64 % of the error sums on the bogie lateral velocities at 20 m/s); at 10
    /// (1e-5 m/s, rad/s) the 20 m/s run takes 25 439 steps instead of 28 930 and its a_w z
    /// centre/front/rear are the same to five digits (0.05700/0.09658/0.06280 m/s²; 10 m/s
    /// 0.02157/0.03360/0.03744 both). Default 10.
    pub bogie_rate_atol_factor: f64,
    /// Restart the integrator at every valve switch, as before the switches kept the BDF
    /// history (`VehicleDae::set_restart_on_continuous_switches`): for back-to-back speed
    /// comparisons only. Default `false`.
    pub restart_on_valve_switches: bool,
    /// Regularisation width of the √Δp laws of the circuit for this run, Pa (the circuit's
    /// `options.dp_small_pa`; None keeps the circuit file's value, 10 Pa by default). Default
    /// 40 Pa, as the standing car (`DqqScenario::orifice_dp_small_pa`): with 10 Pa the comfort
    /// run at 10 m/s failed Newton's iteration 165 times (most in the first 2 s, while the
    /// irregularities fade in and the bellows–tank orifices carry almost no flow), with a
    /// fresh Jacobian too (convergence rate ≈ 1 on the bogie vertical and roll velocities
    /// that the bellows forces drive): the correction flips the sign of the orifice flow on
    /// the square-root branch at every iteration. With 40 Pa: 2 failures, 592 → 188 model
    /// Jacobians; a_w z centre/front/rear 0.02157/0.03362/0.03745 → 0.02157/0.03360/0.03744
    /// m/s² (20 m/s: 0.05701/0.09659/0.06280 → 0.05700/0.09658/0.06280; curve R 100 m with
    /// valves: roll max 0.01401 rad both, air injected 0.01813 → 0.01812 kg). 40 Pa lowers
    /// the flow only below Δp ≈ 40 Pa (0.5 g/s through the 9 mm orifice).
    pub orifice_dp_small_pa: Option<f64>,
}

impl TrackRunScenario {
    /// Defaults on `track`: FASTSIM 10 × 10 with the elliptic traction bound, μ = 0.3,
    /// rtol 1e-4, atol 1e-6 (1e-4 on the wheelset velocities, 1e-5 on the bogie velocities),
    /// samples every 0.01 s, valves
    /// connected, the circuit file's h_eq, √Δp laws regularised below 40 Pa.
    pub fn new(track: Arc<Track>, speed_m_per_s: f64, t_end_s: f64) -> Self {
        Self {
            track,
            speed_m_per_s,
            start_m: 0.0,
            t_end_s,
            heat_transfer_w_per_k: None,
            valves: true,
            creep_law: fastsim(),
            friction: 0.3,
            output_interval_s: 0.01,
            sensor_interval_s: None,
            rtol: 1e-4,
            atol_mechanics: 1e-6,
            wheelset_rate_atol_factor: 100.0,
            bogie_rate_atol_factor: 10.0,
            restart_on_valve_switches: false,
            orifice_dp_small_pa: Some(40.0),
        }
    }

    fn check(&self) -> Result<(), String> {
        let pos = [
            ("speed_m_per_s", self.speed_m_per_s),
            ("t_end_s", self.t_end_s),
            ("output_interval_s", self.output_interval_s),
            ("rtol", self.rtol),
            ("atol_mechanics", self.atol_mechanics),
            ("wheelset_rate_atol_factor", self.wheelset_rate_atol_factor),
            ("bogie_rate_atol_factor", self.bogie_rate_atol_factor),
            ("friction", self.friction),
        ];
        for (n, v) in pos {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{n} = {v} must be finite and > 0"));
            }
        }
        if let Some(v) = self.orifice_dp_small_pa
            && !(v.is_finite() && v > 0.0)
        {
            return Err(format!("orifice_dp_small_pa = {v} must be finite and > 0"));
        }
        if let Some(dt) = self.sensor_interval_s {
            let ratio = self.output_interval_s / dt;
            if !(dt.is_finite() && dt > 0.0 && ratio >= 1.0 - 1e-9)
                || (ratio - ratio.round()).abs() > 1e-6
            {
                return Err(format!(
                    "sensor_interval_s = {dt} must be > 0 and a whole fraction of output_interval_s = {}",
                    self.output_interval_s
                ));
            }
        }
        if !self.start_m.is_finite() {
            return Err(format!("start_m = {} must be finite", self.start_m));
        }
        Ok(())
    }
}

/// FASTSIM with a 10 × 10 grid and the elliptic traction bound.
pub fn fastsim() -> CreepLaw {
    CreepLaw::Fastsim(
        Fastsim::new(10, 10, TractionBound::Elliptic).expect("10 × 10 is a valid FASTSIM grid"),
    )
}

/// Why a run along a track failed.
#[derive(Debug, thiserror::Error)]
pub enum TrackRunError {
    /// The vehicle description is invalid.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// A parameter is out of range.
    #[error("track run: {0}")]
    Parameter(String),
    /// The equilibrium did not converge.
    #[error(transparent)]
    Equilibrium(#[from] pneumetro_vehicle::equilibrium::EquilibriumError),
    /// The integration failed at time `t`.
    #[error("integration failed at t = {t:.6} s: {message}")]
    Solver {
        /// Time reached, s.
        t: f64,
        /// Solver message.
        message: String,
    },
}

/// The vehicle file with the levelling and safety valves removed from its circuit (thesis
/// Fig. 4.11: "levelling and safety valves are disconnected"); the circuit is inlined.
pub fn without_valves(spec: &VehicleSpec) -> Result<VehicleSpec, TrackRunError> {
    let edits = pneumetro_vehicle::spec::CircuitEdits {
        levelling_valves: false,
        safety_valves: false,
        ..Default::default()
    };
    Ok(edits.apply(spec)?)
}

/// S1002 wheels of the vehicle's nominal radius on 60E1 rails inclined 1:40.
fn geometry(spec: &VehicleSpec) -> Result<Arc<WheelsetGeometry>, TrackRunError> {
    let radius = spec
        .wheelsets
        .first()
        .map(|w| w.wheel_radius_m)
        .ok_or_else(|| {
            VehicleError::invalid(&spec.file, "wheelset", "a running car needs wheelsets")
        })?;
    pneumetro_vehicle::contact::s1002_60e1_geometry(radius)
        .map_err(|e| TrackRunError::Parameter(format!("wheel/rail geometry: {e}")))
}

fn build(
    spec: &VehicleSpec,
    sc: &TrackRunScenario,
    geometry: &Arc<WheelsetGeometry>,
    speed: f64,
) -> Result<VehicleDae<PneumaticSecondary>, TrackRunError> {
    let settings = ContactSettings {
        creep_law: sc.creep_law.clone(),
        friction: sc.friction,
        ..ContactSettings::default()
    };
    let model = WheelsetContactModel::new(geometry.clone(), settings)
        .map_err(|e| TrackRunError::Parameter(format!("wheel/rail contact: {e}")))?;
    let contact = WheelRailContact {
        model: Arc::new(model),
        rails: sc.track.clone(),
    };
    let vehicle = Vehicle::build(
        spec,
        &BuildOptions {
            track: sc.track.clone(),
            progression: Progression::uniform(sc.start_m, speed),
            contact: Some(Arc::new(contact)),
            extensions: vec![speed_hold()],
            ..Default::default()
        },
    )?;
    let sec = PneumaticSecondary::from_vehicle(
        &vehicle,
        &PneumaticOptions {
            heat_transfer_w_per_k: sc.heat_transfer_w_per_k,
        },
    )?;
    let mut dae = VehicleDae::new(vehicle, sec);
    dae.set_restart_on_continuous_switches(sc.restart_on_valve_switches);
    Ok(dae)
}

/// Longitudinal stiffness of the speed hold, N/m: 1.4 kN of curving resistance on R = 100 m
/// (μ = 0.3) deflects it by 0.7 mm.
pub const SPEED_HOLD_STIFFNESS_N_PER_M: f64 = 2.0e6;
/// Longitudinal damping of the speed hold, N·s/m (about half the critical damping of the
/// 17 t car body on the hold alone).
pub const SPEED_HOLD_DAMPING_N_S_PER_M: f64 = 2.0e5;

/// The run is at constant speed (thesis §4.2.2: "a 10 m/s constant speed"): the track frames
/// move at the prescribed speed and the car body is held to its own track frame along the
/// track by a longitudinal spring-damper (`carbody.speed_hold`, stiffness and damping along
/// the track only) that supplies the traction against the running resistance. Without it the
/// car is free along the track, the curving resistance of the creep forces decelerates it and
/// it falls behind its track frames (≈ 13 m after 25 s in the R = 100 m arc): every body then
/// sits on the tangent of its frame and its yaw relative to the frame grows as −Δx/R.
fn speed_hold() -> pneumetro_vehicle::build::ModelExtension {
    use pneumetro_multibody::BodyPoint;
    use pneumetro_multibody::forces::{Bushing, PointPair};
    use pneumetro_multibody::spatial::Vec3;
    Arc::new(|mb: &mut pneumetro_multibody::ModelBuilder| {
        let tree = mb.tree();
        let car = tree
            .id("carbody")
            .ok_or_else(|| "the speed hold needs a body named `carbody`".to_string())?;
        let frame = tree
            .id(&pneumetro_vehicle::build::track_frame_name("carbody"))
            .filter(|&f| tree.body(car).parent == f)
            .ok_or_else(|| "the speed hold needs a track joint on `carbody`".to_string())?;
        // the car origin's place in its track frame at q = 0
        let at = tree.body(car).parent_m_joint.pos;
        mb.add_force(Box::new(Bushing::new(
            "carbody.speed_hold",
            PointPair {
                a: BodyPoint::new(frame, at),
                b: BodyPoint::new(car, Vec3::zeros()),
            },
            Vec3::new(SPEED_HOLD_STIFFNESS_N_PER_M, 0.0, 0.0),
            Vec3::new(SPEED_HOLD_DAMPING_N_S_PER_M, 0.0, 0.0),
            Vec3::zeros(),
        )));
        Ok(())
    })
}

/// Indices of the reported quantities in the state or the force-element outputs.
#[derive(Clone, Debug, Default)]
struct Probes {
    /// Carbody y, z, roll coordinates, then wheelset y and yaw (indices into q).
    carbody: Vec<usize>,
    /// Per wheel (output index of Q, of Y).
    wheels: Vec<(usize, usize)>,
    /// Sensor indices of the vehicle.
    sensors: usize,
}

/// A prepared run: the model, its starting state and the channels it reports.
pub struct TrackRunSetup {
    dae: VehicleDae<PneumaticSecondary>,
    scenario: TrackRunScenario,
    equilibrium: Equilibrium,
    y0: Vec<f64>,
    yp0: Vec<f64>,
    channels: Vec<(String, String)>,
    probes: Probes,
    /// Per body, whether the floor sensors read it (their bodies and ancestors): the
    /// sensor-only samples run the kinematics of these bodies only.
    sensor_bodies: Vec<bool>,
}

/// Summary quantities of a run.
#[derive(Clone, Debug)]
pub struct TrackRunResult {
    /// Air supplied by the levelling valves, kg.
    pub air_injected_kg: f64,
    /// Air exhausted, kg.
    pub air_exhausted_kg: f64,
    /// Air stored at the start and at the end, kg.
    pub air_stored_kg: [f64; 2],
    /// Solver counters.
    pub stats: SolverStats,
    /// Wall time of the integration (set-up excluded), s.
    pub wall_time_s: f64,
    /// Where the solver's wall time went and which unknowns the error test was spent on
    /// (`SolverProfile::error_share` indexed as [`TrackRunResult::unknown_names`]).
    pub profile: SolverProfile,
    /// Names of the unknowns of the running car (`VehicleDae::unknown_names`).
    pub unknown_names: Vec<String>,
    /// Names of the root functions (`Dae::root_names`), indexed as
    /// `SolverStats::root_firings`.
    pub root_names: Vec<String>,
}

impl TrackRunResult {
    /// The root functions that fired, as (name, firings), most frequent first.
    pub fn root_firings(&self) -> Vec<(&str, u64)> {
        let mut v: Vec<(&str, u64)> = self
            .root_names
            .iter()
            .map(String::as_str)
            .zip(self.stats.root_firings.iter().copied())
            .filter(|(_, n)| *n > 0)
            .collect();
        v.sort_by_key(|e| std::cmp::Reverse(e.1));
        v
    }
}

impl TrackRunSetup {
    /// Builds the running and the standing models, solves the standing car's static
    /// equilibrium and sets the wheelsets spinning.
    pub fn new(spec: &VehicleSpec, sc: &TrackRunScenario) -> Result<Self, TrackRunError> {
        sc.check().map_err(TrackRunError::Parameter)?;
        let mut spec = if sc.valves {
            spec.clone()
        } else {
            without_valves(spec)?
        };
        if let Some(dp) = sc.orifice_dp_small_pa {
            spec = pneumetro_vehicle::spec::with_circuit_option(&spec, "dp_small_pa", dp.into())?;
        }
        let geometry = geometry(&spec)?;
        let rolling_radius_m = geometry.rigid_contact(0.0).left.rolling_radius_m;
        let dae = build(&spec, sc, &geometry, sc.speed_m_per_s)?;
        let rest = build(&spec, sc, &geometry, 0.0)?;
        let equilibrium = solve_equilibrium(&rest, &EquilibriumOptions::default())?;
        let (y0, yp0) = rolling_state(&dae, &equilibrium, sc.speed_m_per_s / rolling_radius_m)?;
        let vehicle = dae.vehicle();
        let model = &vehicle.model;
        let tree = model.tree();
        let mut channels: Vec<(String, String)> = Vec::new();
        let mut probes = Probes::default();
        let cb = tree.body(tree.id("carbody").ok_or_else(|| {
            TrackRunError::Parameter("the vehicle has no body named `carbody`".into())
        })?);
        if cb.nv == 6 {
            probes.carbody = vec![
                cb.v_offset + 1,
                cb.v_offset + 2,
                cb.v_offset + 3,
                cb.v_offset + 5,
            ];
            for (n, u) in [
                ("y_m", "m"),
                ("z_m", "m"),
                ("roll_rad", "rad"),
                ("yaw_rad", "rad"),
            ] {
                channels.push((format!("carbody.{n}"), u.into()));
            }
        }
        let bogies: Vec<_> = tree
            .bodies()
            .iter()
            .filter(|b| b.name.starts_with("bogie") && b.nv == 6)
            .collect();
        let wheelsets = vehicle.wheelsets.iter().map(|w| tree.body(w.body));
        for body in bogies.into_iter().chain(wheelsets) {
            for (c, n, u) in [(".y", "y_m", "m"), (".rz", "yaw_rad", "rad")] {
                let k = (0..model.nv()).find(|&k| {
                    let name = tree.coordinate_name(k);
                    name.starts_with(&body.name) && name.ends_with(c)
                });
                if let Some(k) = k {
                    probes.carbody.push(k);
                    channels.push((format!("{}.{n}", body.name), u.into()));
                }
            }
        }
        for a in &vehicle.air_springs {
            channels.push((format!("{}.z_m", a.name), "m".into()));
        }
        for l in &vehicle.levers {
            channels.push((format!("{}.lever_m", l.name), "m".into()));
        }
        for (k, f) in model.forces().iter().enumerate() {
            let Some(ws) = f.name().strip_suffix(".wheel_rail") else {
                continue;
            };
            let names = f.output_names();
            let o = model.force_offsets(k).2;
            for side in ["left", "right"] {
                let q = names.iter().position(|n| *n == format!("{side}.q_n"));
                let y = names.iter().position(|n| *n == format!("{side}.y_n"));
                if let (Some(q), Some(y)) = (q, y) {
                    probes.wheels.push((o + q, o + y));
                    channels.push((format!("{ws}.{side}.q_n"), "N".into()));
                    channels.push((format!("{ws}.{side}.y_n"), "N".into()));
                    channels.push((format!("{ws}.{side}.y_over_q"), "1".into()));
                }
            }
        }
        probes.sensors = vehicle.sensors.len();
        for s in &vehicle.sensors {
            for axis in ["x", "y", "z"] {
                channels.push((format!("{}.a{axis}_m_per_s2", s.name), "m/s²".into()));
            }
        }
        for c in dae.secondary().circuit().log_channels() {
            channels.push((c.name.clone(), c.unit.to_string()));
        }
        let sensor_bodies = {
            let vehicle = dae.vehicle();
            let bodies: Vec<_> = vehicle.sensors.iter().map(|s| s.point.body).collect();
            vehicle.model.tree().kinematic_support(&bodies)
        };
        Ok(Self {
            dae,
            scenario: sc.clone(),
            equilibrium,
            y0,
            yp0,
            channels,
            probes,
            sensor_bodies,
        })
    }

    /// The assembled DAE of the running car.
    pub fn dae(&self) -> &VehicleDae<PneumaticSecondary> {
        &self.dae
    }

    /// The static equilibrium of the standing car the run starts from.
    pub fn equilibrium(&self) -> &Equilibrium {
        &self.equilibrium
    }

    /// The scenario.
    pub fn scenario(&self) -> &TrackRunScenario {
        &self.scenario
    }

    /// Reported channels: (name with unit suffix, SI unit).
    pub fn channels(&self) -> &[(String, String)] {
        &self.channels
    }

    /// Index of channel `name`.
    pub fn channel(&self, name: &str) -> Option<usize> {
        self.channels.iter().position(|c| c.0 == name)
    }

    fn record(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        ws: &mut <VehicleDae<PneumaticSecondary> as Dae>::Workspace,
        row: &mut Vec<f64>,
        circuit_log: &mut [f64],
    ) -> Result<(), TrackRunError> {
        let dae = &self.dae;
        let vehicle = dae.vehicle();
        let model = &vehicle.model;
        let layout = *dae.layout();
        self.ports_at(t, y, ws)?;
        let lambda = &y[layout.lambda..layout.lambda + model.nc()];
        let inputs = std::mem::take(&mut ws.inputs);
        force_element_outputs(model, &mut ws.data, t, &inputs, lambda);
        ws.inputs = inputs;
        row.clear();
        for &c in &self.probes.carbody {
            row.push(y[layout.q + c]);
        }
        row.extend(ws.z.iter().copied());
        row.extend(ws.lever.iter().copied());
        for &(q, yy) in &self.probes.wheels {
            let (q, yf) = (ws.data.outputs[q], ws.data.outputs[yy]);
            row.push(q);
            row.push(yf);
            row.push(if q.abs() > 1e-9 { yf / q } else { 0.0 });
        }
        if self.probes.sensors > 0 {
            self.push_sensors(yp, ws, row);
        }
        push_circuit_log(dae, y, ws, circuit_log, row);
        Ok(())
    }

    /// Appends the specific force (what an accelerometer reads, carbody axes, m/s²) of each
    /// floor sensor to `row`, from the kinematics of the last `dae.ports` call on `ws`.
    fn push_sensors(
        &self,
        yp: &[f64],
        ws: &mut <VehicleDae<PneumaticSecondary> as Dae>::Workspace,
        row: &mut Vec<f64>,
    ) {
        let vehicle = self.dae.vehicle();
        let model = &vehicle.model;
        let layout = *self.dae.layout();
        body_accelerations(model, &mut ws.data, &yp[layout.v..layout.v + model.nv()]);
        let g = model.gravity();
        for s in &vehicle.sensors {
            let a = point_acceleration(&ws.data, &s.point);
            let rot = ws.data.kin.world_m_body[s.point.body.0].rot;
            let f = rot.transpose() * (a - g);
            row.extend([f.x, f.y, f.z]);
        }
    }

    /// The floor sensors alone at (t, y, y'): `row` gets three values per sensor (x, y, z).
    fn record_sensors(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        ws: &mut <VehicleDae<PneumaticSecondary> as Dae>::Workspace,
        row: &mut Vec<f64>,
    ) -> Result<(), TrackRunError> {
        // the sensors read the kinematics of their bodies only (no ports, no forces)
        let model = &self.dae.vehicle().model;
        let (q, v, _, _) = self.dae.layout().split(model, y);
        forward_kinematics_of(model, &mut ws.data, t, q, v, &self.sensor_bodies);
        row.clear();
        self.push_sensors(yp, ws, row);
        Ok(())
    }

    /// Kinematics, force-element inputs and secondary ports of (t, y) on `ws`.
    fn ports_at(
        &self,
        t: f64,
        y: &[f64],
        ws: &mut <VehicleDae<PneumaticSecondary> as Dae>::Workspace,
    ) -> Result<(), TrackRunError> {
        self.dae.ports(t, y, ws).map_err(|e| TrackRunError::Solver {
            t,
            message: e.to_string(),
        })
    }

    /// Index of the first sensor channel in a result row (the sensors' x, y, z follow in the
    /// vehicle file's order).
    fn first_sensor_channel(&self) -> Option<usize> {
        let first = self.dae.vehicle().sensors.first()?;
        self.channel(&format!("{}.ax_m_per_s2", first.name))
    }

    /// Integrates the run; `on_sample(t, values)` receives every sample (values in the order of
    /// [`TrackRunSetup::channels`]) as soon as it is computed, so a failed run keeps what came
    /// before the failure.
    pub fn run(&self, on_sample: &mut SampleSink<'_>) -> Result<TrackRunResult, TrackRunError> {
        self.run_with_sensors(on_sample, &mut |_, _| {})
    }

    /// As [`TrackRunSetup::run`], and `on_sensors(t, values)` receives the floor sensors
    /// (x, y, z specific force per sensor, m/s², carbody axes) at t = 0 and every
    /// `sensor_interval_s` (every output time without it), result rows included.
    pub fn run_with_sensors(
        &self,
        on_sample: &mut SampleSink<'_>,
        on_sensors: &mut dyn FnMut(f64, &[f64]),
    ) -> Result<TrackRunResult, TrackRunError> {
        let dae = &self.dae;
        let sc = &self.scenario;
        let circuit = dae.secondary().circuit();
        let fail = |t: f64| {
            move |e: pneumetro_dae::SolverError| TrackRunError::Solver {
                t,
                message: e.to_string(),
            }
        };
        let mut atol = crate::experiments::loading::passenger_load::absolute_tolerances(
            dae, &self.y0, sc.rtol,
        );
        let model = &dae.vehicle().model;
        let layout = *dae.layout();
        let (nv, nc) = (model.nv(), model.nc());
        for start in [layout.q, layout.v] {
            atol[start..start + nv].fill(sc.atol_mechanics);
        }
        // multipliers (N): a thousandth of a newton
        for start in [layout.mu, layout.lambda] {
            atol[start..start + nc].fill(1e-3);
        }
        // wheelset velocities: their modes on the contact stiffness (bounce, roll, yaw) are
        // fast and need no more than a looser absolute tolerance
        let atol_ws = sc.atol_mechanics * sc.wheelset_rate_atol_factor;
        for w in &dae.vehicle().wheelsets {
            let prefix = format!("{}.", model.tree().body(w.body).name);
            for k in 0..nv {
                if model.tree().coordinate_name(k).starts_with(&prefix) {
                    atol[layout.v + k] = atol_ws;
                }
            }
        }
        // bogie velocities (bodies named `bogie…`, as the reported channels)
        let atol_bogie = sc.atol_mechanics * sc.bogie_rate_atol_factor;
        for k in 0..nv {
            if model.tree().coordinate_name(k).starts_with("bogie") {
                atol[layout.v + k] = atol_bogie;
            }
        }
        let mut opts = SolverOptions::with_tolerances(sc.rtol, Tolerance::PerComponent(atol));
        opts.max_steps = 100_000_000;
        // the running car's events (valve zones, contact flags) switch a few terms of the
        // matrix: keep it across them and let only Newton failures refresh it (comfort run:
        // 1568 → 845 model Jacobians, same results)
        opts.keep_jacobian_across_events = true;
        opts.max_jacobian_age = 1000;
        // IDA's Newton test (idaNlsConvTest): the rate factor S = R/(1 − R) of the previous
        // step accepts the first correction when S‖δ‖ ≤ 0.1, with no floor on S. The floor 1 of
        // the defaults (set for the GGL pendulum) made nearly every step of the running car
        // take two iterations; without it, comfort 10 m/s costs 13.6 % fewer instructions in
        // the integrator (callgrind; 52 200 → 43 113 residuals for 25 545 → 29 267 steps) and
        // the a_w move by ≤ 1e-5 m/s²
        opts.newton_rate_factor_floor = 0.0;
        let mut solver = start_solver(dae, opts, &self.y0, &self.yp0)
            .map_err(|message| TrackRunError::Solver { t: 0.0, message })?;
        let mut ws = dae.workspace();
        let n_circuit = circuit.log_channels().len();
        let mut circuit_log = vec![0.0; n_circuit];
        let mut row = Vec::with_capacity(self.channels.len());
        let air = AirColumns::new(circuit, self.channels.len());
        self.record(
            0.0,
            &self.y0,
            &self.yp0,
            &mut ws,
            &mut row,
            &mut circuit_log,
        )?;
        on_sample(0.0, &row).map_err(|m| TrackRunError::Solver { t: 0.0, message: m })?;
        let n_sensor_values = 3 * dae.vehicle().sensors.len();
        let sensor_columns = self.first_sensor_channel().map(|c| c..c + n_sensor_values);
        if let Some(c) = &sensor_columns {
            on_sensors(0.0, &row[c.clone()]);
        }
        let stored0 = air.stored(&row);
        let n_out = (sc.t_end_s / sc.output_interval_s).round().max(1.0) as usize;
        let (sensor_dt, per_row) = match sc.sensor_interval_s {
            Some(dt) => (dt, (sc.output_interval_s / dt).round() as usize),
            None => (sc.output_interval_s, 1),
        };
        let n_stops = n_out * per_row;
        let start = Instant::now();
        let mut y = vec![0.0; dae.dim()];
        let mut yp = vec![0.0; dae.dim()];
        let mut sensor_row = Vec::with_capacity(n_sensor_values);
        for k in 1..=n_stops {
            let t_out = (k as f64 * sensor_dt).min(sc.t_end_s);
            solver.solve_to(t_out).map_err(fail(solver.t()))?;
            y.copy_from_slice(solver.y());
            yp.copy_from_slice(solver.yp());
            if k % per_row == 0 {
                self.record(t_out, &y, &yp, &mut ws, &mut row, &mut circuit_log)?;
                on_sample(t_out, &row).map_err(|m| TrackRunError::Solver {
                    t: t_out,
                    message: m,
                })?;
                if let Some(c) = &sensor_columns {
                    on_sensors(t_out, &row[c.clone()]);
                }
            } else if sensor_columns.is_some() {
                self.record_sensors(t_out, &y, &yp, &mut ws, &mut sensor_row)?;
                on_sensors(t_out, &sensor_row);
            }
        }
        let wall = start.elapsed().as_secs_f64();
        Ok(TrackRunResult {
            air_injected_kg: air.supplied(&row),
            air_exhausted_kg: air.exhausted(&row),
            air_stored_kg: [stored0, air.stored(&row)],
            stats: solver.stats(),
            wall_time_s: wall,
            profile: solver.profile().clone(),
            unknown_names: dae.unknown_names(),
            root_names: dae.root_names(),
        })
    }
}

/// The running car's starting state: the standing equilibrium `eq` (same model at speed 0),
/// wheelsets spinning at `spin_rad_per_s` = V/r (r the rolling radius of the centred
/// wheelset), and v' consistent with the force rows (r_v is linear in v' through the mass
/// matrix).
fn rolling_state(
    dae: &VehicleDae<PneumaticSecondary>,
    eq: &Equilibrium,
    spin_rad_per_s: f64,
) -> Result<(Vec<f64>, Vec<f64>), TrackRunError> {
    let vehicle = dae.vehicle();
    let model = &vehicle.model;
    let l = *dae.layout();
    let (mut y, mut yp) = (eq.y.clone(), eq.yp.clone());
    for w in &vehicle.wheelsets {
        let prefix = format!("{}.", model.tree().body(w.body).name);
        for k in 0..model.nv() {
            let n = model.tree().coordinate_name(k);
            // x-z-y sequence: the spin about the axle is the last Cardan angle, `ry`
            if n.starts_with(&prefix) && n.ends_with(".ry") {
                y[l.v + k] = spin_rad_per_s;
                yp[l.q + k] = spin_rad_per_s;
            }
        }
    }
    let mut ws = dae.workspace();
    let mut res = vec![0.0; dae.dim()];
    let err = |e: String| TrackRunError::Solver { t: 0.0, message: e };
    dae.residual(0.0, &y, &yp, &mut ws, &mut res)
        .map_err(|e| err(e.to_string()))?;
    crba(model, &mut ws.data);
    let nv = model.nv();
    let rv = nalgebra::DVector::from_column_slice(&res[l.v..l.v + nv]);
    let dv = ws
        .data
        .mass_matrix
        .clone()
        .lu()
        .solve(&rv)
        .ok_or_else(|| err("singular mass matrix".into()))?;
    for k in 0..nv {
        yp[l.v + k] -= dv[k];
    }
    Ok((y, yp))
}
