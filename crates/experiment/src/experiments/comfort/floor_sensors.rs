//! Comfort test (thesis §4.2.4, results §4.3.3 and §4.5.4, Tables 4.5 and 4.8): the car runs
//! 100 s at constant speed (10 or 20 m/s) on straight track with stochastic vertical and
//! cross-level irregularities (`tracks/thesis_comfort_ore_low.toml`, ORE B176 low level); the
//! floor sensors of the vehicle file (carbody centre and above each bogie) record the specific
//! force in carbody axes, sampled at 200 Hz for the ISO 2631-1 weightings (crates/comfort).
//!
//! The run is 100 s of evaluation after a warm-up (default 5 s) that covers the fade-in of the
//! irregularities and the start transient; the warm-up samples are kept but flagged by
//! [`ComfortRunScenario::warm_up_s`] for the evaluation to skip.

use crate::experiments::running_car::{
    SampleSink, TrackRunError, TrackRunResult, TrackRunScenario, TrackRunSetup,
};
use pneumetro_track::Track;
use pneumetro_vehicle::VehicleSpec;
use std::sync::Arc;

/// Parameters of the comfort run.
#[derive(Clone, Debug)]
pub struct ComfortRunScenario {
    /// The run along the track; its `t_end_s` is warm-up + evaluated duration.
    pub run: TrackRunScenario,
    /// Start of the evaluation, s.
    pub warm_up_s: f64,
}

impl ComfortRunScenario {
    /// The thesis test on `track` at `speed_m_per_s`: 5 s of warm-up then `duration_s`
    /// (thesis: 100 s) evaluated, samples at 200 Hz; at t = 0 the leading wheelset is at the
    /// track origin (where the irregularities start to fade in, so that the standing car's
    /// equilibrium is a consistent start for the running car).
    ///
    /// The floor sensors are sampled at 200 Hz (ISO 2631-1 W_k and W_d need it), the full
    /// result rows (contact forces, circuit) every 0.05 s: a full row evaluates every force
    /// element, FASTSIM included, and at 200 Hz cost a fifth of the run.
    pub fn thesis(track: Arc<Track>, speed_m_per_s: f64, duration_s: f64) -> Self {
        let warm_up_s = 5.0;
        let mut run = TrackRunScenario::new(track, speed_m_per_s, warm_up_s + duration_s);
        run.output_interval_s = 0.05;
        run.sensor_interval_s = Some(1.0 / 200.0);
        Self { run, warm_up_s }
    }

    /// Sample rate of the floor sensors, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        1.0 / self
            .run
            .sensor_interval_s
            .unwrap_or(self.run.output_interval_s)
    }
}

/// The floor specific forces of one sensor, m/s², carbody axes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FloorSeries {
    /// Sensor name (vehicle file).
    pub name: String,
    /// Longitudinal, lateral, vertical.
    pub xyz_m_per_s2: [Vec<f64>; 3],
}

/// Collects the floor-sensor samples of a run.
pub struct FloorRecorder {
    /// The series, one per sensor, in the vehicle file's order.
    pub series: Vec<FloorSeries>,
}

impl FloorRecorder {
    /// For the sensors of `setup`, with room for every sample of its run (t = 0 and each
    /// sensor time), so that recording never reallocates.
    pub fn new(setup: &TrackRunSetup) -> Self {
        let sc = setup.scenario();
        let dt = sc.sensor_interval_s.unwrap_or(sc.output_interval_s);
        let samples = (sc.t_end_s / dt).round().max(1.0) as usize + 1;
        let series = setup
            .dae()
            .vehicle()
            .sensors
            .iter()
            .map(|s| FloorSeries {
                name: s.name.clone(),
                xyz_m_per_s2: std::array::from_fn(|_| Vec::with_capacity(samples)),
            })
            .collect();
        Self { series }
    }

    /// Takes one sample of every sensor (x, y, z per sensor, as `run_with_sensors` gives it).
    pub fn push(&mut self, values: &[f64]) {
        for (s, v) in self.series.iter_mut().zip(values.chunks_exact(3)) {
            for (axis, &a) in s.xyz_m_per_s2.iter_mut().zip(v) {
                axis.push(a);
            }
        }
    }
}

/// A prepared comfort run.
pub struct ComfortRunSetup {
    /// The run along the track.
    pub run: TrackRunSetup,
    /// The scenario.
    pub scenario: ComfortRunScenario,
}

impl ComfortRunSetup {
    /// Builds the model and its starting state.
    pub fn new(spec: &VehicleSpec, sc: &ComfortRunScenario) -> Result<Self, TrackRunError> {
        if !(sc.warm_up_s.is_finite() && sc.warm_up_s >= 0.0 && sc.warm_up_s < sc.run.t_end_s) {
            return Err(TrackRunError::Parameter(format!(
                "warm_up_s = {} must be in [0, t_end_s = {})",
                sc.warm_up_s, sc.run.t_end_s
            )));
        }
        let mut run_sc = sc.run.clone();
        run_sc.start_m -= leading_wheelset_offset_m(spec);
        let run = TrackRunSetup::new(spec, &run_sc)?;
        if run.dae().vehicle().sensors.is_empty() {
            return Err(TrackRunError::Parameter(format!(
                "the vehicle `{}` has no [[sensor]]: the comfort test needs floor sensors",
                spec.name
            )));
        }
        Ok(Self {
            run,
            scenario: sc.clone(),
        })
    }

    /// Runs, passing every sample to `on_sample` as well; returns the floor series (warm-up
    /// included) and the run totals.
    pub fn run(
        &self,
        on_sample: &mut SampleSink<'_>,
    ) -> Result<(Vec<FloorSeries>, TrackRunResult), TrackRunError> {
        let mut rec = FloorRecorder::new(&self.run);
        let res = self
            .run
            .run_with_sensors(on_sample, &mut |_, values| rec.push(values))?;
        Ok((rec.series, res))
    }
}

/// Abscissa offset of the leading wheelset from the vehicle reference point, m.
pub fn leading_wheelset_offset_m(spec: &VehicleSpec) -> f64 {
    spec.wheelsets
        .iter()
        .filter_map(|w| spec.bodies.iter().find(|b| b.name == w.body))
        .filter_map(|b| match b.joint {
            pneumetro_vehicle::spec::JointEntry::Track { offset_m, .. } => Some(offset_m),
            _ => None,
        })
        .fold(0.0, f64::max)
}

/// Runs the scenario on `spec`.
pub fn run_comfort(
    spec: &VehicleSpec,
    sc: &ComfortRunScenario,
) -> Result<(Vec<FloorSeries>, TrackRunResult), TrackRunError> {
    ComfortRunSetup::new(spec, sc)?.run(&mut |_, _| Ok(()))
}
