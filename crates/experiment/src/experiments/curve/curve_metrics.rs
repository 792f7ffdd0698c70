//! Curve passing (thesis §4.2.2, results §4.3.1, Fig. 4.11–4.12, Table 4.3): the car runs at
//! 10 m/s on a straight track, a 15 m transition, a 100 m radius arc without cant (≈ 1 m/s²
//! of lateral acceleration), the exit transition and a straight (`tracks/thesis_curve_r100.toml`,
//! car centre in the curve from 5 s to 55 s). Reported: the carbody roll angle, bellows
//! pressures, the wheel forces Q and Y and Y/Q, and the air injected by the levelling valves
//! during the curve entry (from the start to the end of the constant-radius arc).
//!
//! The car runs at the prescribed speed: its body is held to its track frame along the track
//! (see [`crate::track_run`]), which supplies the traction against the curving resistance of
//! the creep forces. (A car left free along the track slows down in the arc, falls behind its
//! track frames and every body's yaw relative to its frame then drifts as −Δx/R.) The
//! scenario's default run ends when the leading wheelset leaves the arc, where the curve
//! quantities are taken; longer runs go through the exit transition and the final straight.

use crate::experiments::running_car::{
    SampleSink, TrackRunError, TrackRunResult, TrackRunScenario, TrackRunSetup,
};
use pneumetro_track::Track;
use pneumetro_vehicle::VehicleSpec;
use std::sync::Arc;

/// When the car centre passes the parts of a curve, s after the start of the run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveTiming {
    /// Start of the entry transition.
    pub entry_start_s: f64,
    /// Start of the constant-radius arc.
    pub arc_start_s: f64,
    /// End of the arc for the whole car: the leading wheelset leaves the arc (the time the
    /// "end of curve" quantities are taken at).
    pub arc_end_s: f64,
    /// End of the exit transition.
    pub exit_end_s: f64,
    /// Radius of the arc, m.
    pub radius_m: f64,
}

impl CurveTiming {
    /// Finds the (first) curve of `track` from its curvature, sampled every 0.1 m, for a car
    /// whose centre starts at `start_m` and runs at `speed_m_per_s`.
    pub fn of_track(track: &Track, start_m: f64, speed_m_per_s: f64) -> Option<Self> {
        let a = track.alignment();
        let n = (a.length_m() / 0.1).floor() as usize;
        let kappa: Vec<f64> = (0..=n)
            .map(|i| a.curvature(i as f64 * 0.1).0.abs())
            .collect();
        let kmax = kappa.iter().copied().fold(0.0, f64::max);
        if kmax <= 0.0 {
            return None;
        }
        let first = |pred: &dyn Fn(f64) -> bool| kappa.iter().position(|&k| pred(k));
        let entry = first(&|k| k > 1e-9 * kmax)?;
        let arc = first(&|k| k >= (1.0 - 1e-6) * kmax)?;
        let arc_end = arc + kappa[arc..].iter().position(|&k| k < (1.0 - 1e-6) * kmax)?;
        let exit_end = arc_end
            + kappa[arc_end..]
                .iter()
                .position(|&k| k <= 1e-9 * kmax)
                .unwrap_or(kappa.len() - arc_end);
        let t = |i: usize| (i as f64 * 0.1 - start_m) / speed_m_per_s;
        Some(Self {
            entry_start_s: t(entry),
            arc_start_s: t(arc),
            arc_end_s: t(arc_end),
            exit_end_s: t(exit_end),
            radius_m: 1.0 / kmax,
        })
    }
}

/// Parameters of the curve scenario.
#[derive(Clone, Debug)]
pub struct CurveScenario {
    /// The run along the track (speed, h_eq, valves, tolerances).
    pub run: TrackRunScenario,
}

impl CurveScenario {
    /// The thesis test on `track` (normally `tracks/thesis_curve_r100.toml`): 10 m/s, car
    /// centre at the track origin at t = 0, 53 s (until the leading wheelset leaves the arc),
    /// samples every 0.05 s, rtol 1e-5 and atol 1e-7 (looser tolerances leave the centred wheelsets
    /// of the perfect straight chattering inside the tolerance band, which costs more steps).
    pub fn thesis(track: Arc<Track>) -> Self {
        let mut run = TrackRunScenario::new(track, 10.0, 53.0);
        run.output_interval_s = 0.05;
        run.rtol = 1e-5;
        run.atol_mechanics = 1e-7;
        Self { run }
    }
}

/// The curve quantities of a run (thesis Fig. 4.11–4.12, Table 4.3).
#[derive(Clone, Debug, PartialEq)]
pub struct CurveSummary {
    /// Curve timing.
    pub timing: CurveTiming,
    /// Largest carbody roll angle magnitude relative to the track, rad.
    pub roll_angle_max_rad: f64,
    /// Roll angle magnitude at the end of the arc (leading wheelset leaving it), rad.
    pub roll_angle_end_of_curve_rad: f64,
    /// Roll angle magnitude when the car centre enters the arc, rad.
    pub roll_angle_arc_start_rad: f64,
    /// Air supplied by the levelling valves from the start to the end of the arc (leading
    /// wheelset leaving it), kg.
    pub air_injected_kg: f64,
    /// Air supplied over the whole run, kg.
    pub air_injected_total_kg: f64,
    /// Air exhausted over the whole run, kg.
    pub air_exhausted_kg: f64,
    /// stored(end) − stored(start) − (supplied − exhausted), kg.
    pub air_balance_error_kg: f64,
    /// Largest |Y/Q| of any wheel.
    pub y_over_q_max: f64,
    /// Smallest and largest wheel load, N.
    pub wheel_load_range_n: [f64; 2],
    /// Roll angle time history: (t, roll).
    pub roll_history: Vec<(f64, f64)>,
}

/// Accumulates the curve quantities from the samples of a run.
pub struct CurveMetrics {
    timing: CurveTiming,
    roll: Option<usize>,
    supplied: Option<usize>,
    exhausted: Option<usize>,
    stored: Option<usize>,
    y_over_q: Vec<usize>,
    q: Vec<usize>,
    roll_max: f64,
    roll_arc_start: f64,
    roll_arc_end: f64,
    air_at_arc_end: f64,
    last_supplied: f64,
    last_exhausted: f64,
    stored0: Option<f64>,
    last_stored: f64,
    yq_max: f64,
    q_range: [f64; 2],
    history: Vec<(f64, f64)>,
}

impl CurveMetrics {
    /// For the channels of `setup` and the curve `timing`.
    pub fn new(setup: &TrackRunSetup, timing: CurveTiming) -> Self {
        let names = setup.channels();
        let find = |suffix: &str| -> Vec<usize> {
            names
                .iter()
                .enumerate()
                .filter(|(_, c)| c.0.ends_with(suffix))
                .map(|(i, _)| i)
                .collect()
        };
        Self {
            timing,
            roll: setup.channel("carbody.roll_rad"),
            supplied: setup.channel("air.supplied_kg"),
            exhausted: setup.channel("air.exhausted_kg"),
            stored: setup.channel("air.stored_kg"),
            y_over_q: find(".y_over_q"),
            q: find(".q_n"),
            roll_max: 0.0,
            roll_arc_start: f64::NAN,
            roll_arc_end: f64::NAN,
            air_at_arc_end: f64::NAN,
            last_supplied: 0.0,
            last_exhausted: 0.0,
            stored0: None,
            last_stored: 0.0,
            yq_max: 0.0,
            q_range: [f64::INFINITY, f64::NEG_INFINITY],
            history: Vec::new(),
        }
    }

    /// Takes one sample.
    pub fn push(&mut self, t: f64, row: &[f64]) {
        let get = |i: Option<usize>| i.map(|i| row[i]).unwrap_or(f64::NAN);
        let roll = get(self.roll);
        self.history.push((t, roll));
        self.roll_max = self.roll_max.max(roll.abs());
        if self.roll_arc_start.is_nan() && t >= self.timing.arc_start_s - 1e-9 {
            self.roll_arc_start = roll.abs();
        }
        self.last_supplied = get(self.supplied);
        self.last_exhausted = get(self.exhausted);
        self.last_stored = get(self.stored);
        self.stored0.get_or_insert(self.last_stored);
        if t <= self.timing.arc_end_s + 1e-9 {
            self.roll_arc_end = roll.abs();
            self.air_at_arc_end = self.last_supplied;
        }
        for &i in &self.y_over_q {
            self.yq_max = self.yq_max.max(row[i].abs());
        }
        for &i in &self.q {
            self.q_range[0] = self.q_range[0].min(row[i]);
            self.q_range[1] = self.q_range[1].max(row[i]);
        }
    }

    /// The summary.
    pub fn finish(self) -> CurveSummary {
        let stored0 = self.stored0.unwrap_or(f64::NAN);
        CurveSummary {
            timing: self.timing,
            roll_angle_max_rad: self.roll_max,
            roll_angle_end_of_curve_rad: self.roll_arc_end,
            roll_angle_arc_start_rad: self.roll_arc_start,
            air_injected_kg: self.air_at_arc_end,
            air_injected_total_kg: self.last_supplied,
            air_exhausted_kg: self.last_exhausted,
            air_balance_error_kg: (self.last_stored - stored0)
                - (self.last_supplied - self.last_exhausted),
            y_over_q_max: self.yq_max,
            wheel_load_range_n: self.q_range,
            roll_history: self.history,
        }
    }
}

/// A prepared curve run.
pub struct CurveSetup {
    /// The run along the track.
    pub run: TrackRunSetup,
    /// The curve timing.
    pub timing: CurveTiming,
}

impl CurveSetup {
    /// Builds the model, its starting state and finds the curve of the track.
    pub fn new(spec: &VehicleSpec, sc: &CurveScenario) -> Result<Self, TrackRunError> {
        let mut timing = CurveTiming::of_track(&sc.run.track, sc.run.start_m, sc.run.speed_m_per_s)
            .ok_or_else(|| {
                TrackRunError::Parameter(format!(
                    "the track `{}` has no curve (curvature zero everywhere)",
                    sc.run.track.name()
                ))
            })?;
        // the car is wholly in the arc until its leading wheelset leaves it
        let lead = crate::experiments::comfort::floor_sensors::leading_wheelset_offset_m(spec);
        if let Some(t) =
            CurveTiming::of_track(&sc.run.track, sc.run.start_m + lead, sc.run.speed_m_per_s)
        {
            timing.arc_end_s = t.arc_end_s;
        }
        let run = TrackRunSetup::new(spec, &sc.run)?;
        Ok(Self { run, timing })
    }

    /// Runs, passing every sample to `on_sample` as well. The curve quantities cover the
    /// samples computed, also when the integration fails (then with the error).
    pub fn run(
        &self,
        on_sample: &mut SampleSink<'_>,
    ) -> (CurveSummary, Result<TrackRunResult, TrackRunError>) {
        let mut metrics = CurveMetrics::new(&self.run, self.timing);
        let res = self.run.run(&mut |t, row| {
            metrics.push(t, row);
            on_sample(t, row)
        });
        (metrics.finish(), res)
    }
}

/// Runs the scenario on `spec` and returns the curve quantities.
pub fn run_curve(
    spec: &VehicleSpec,
    sc: &CurveScenario,
) -> Result<(CurveSummary, TrackRunResult), TrackRunError> {
    let (summary, res) = CurveSetup::new(spec, sc)?.run(&mut |_, _| Ok(()));
    Ok((summary, res?))
}
