//! `comfort`: the comfort test (thesis §4.2.4; results §4.3.3 and §4.5.4, Tables 4.5 and 4.8).
//! The physics lives in `pneumetro_vehicle::comfort_run`; the ISO 2631-1 evaluation in
//! `pneumetro_comfort`. This file declares the parameters and writes the files of a run: the
//! MCAP log of every channel and the time history at `log_interval_s`, the floor accelerations
//! at 200 Hz (`floor_accelerations.csv`), the comfort report
//! (`comfort.md`, `comfort.json`, weighted-PSD plots) and `summary.json` with the Wk-weighted
//! r.m.s. of the vertical floor acceleration at the carbody centre and above each bogie and the
//! Wd-weighted lateral one at the centre.

pub mod floor_sensors;

use crate::error::RunError;
use crate::experiments::comfort::floor_sensors::{
    ComfortRunScenario, ComfortRunSetup, FloorSeries,
};
use crate::experiments::curve::{FRICTION, RunFiles, run_error, totals, track_run};
use crate::experiments::running_car::TrackRunError;
use crate::params::{ParamDefault, ParameterSpec, known};
use crate::registry::{ScenarioRunner, VehicleUse};
use crate::run::{OutputDir, ResolvedRun};
use pneumetro_comfort::report::{MeasuringPoint, ReportOptions, write_comfort_report};
use pneumetro_output::Summary;
use pneumetro_output::csv::{Column, TimeHistoryCsv};
use pneumetro_track::Track;
use pneumetro_vehicle::VehicleSpec;
use std::sync::Arc;

/// The comfort scenario.
pub struct Comfort;

/// The thesis comfort track (tracks/thesis_comfort_ore_low.toml), used when no `track` is given.
const THESIS_COMFORT_TRACK: &str =
    include_str!("../../../../../tracks/thesis_comfort_ore_low.toml");

const WARM_UP: ParameterSpec = ParameterSpec::number(
    "warm_up_s",
    "s",
    "start of the comfort evaluation (fade-in of the irregularities and start transient)",
    0.0,
    1e3,
)
.with_default(ParamDefault::Number(5.0));

/// The irregularity spectrum, replacing the track file's (the thesis does not state its
/// spectrum; the default track uses ORE B176 low).
const SPECTRUM: ParameterSpec = ParameterSpec::choice(
    "spectrum",
    "track irregularity spectrum replacing the track file's: ORE B176 low or high level, FRA class 1 (worst) to 6 (best) (docs/standards.md#ore-b176, #fra)",
    &[
        "ore_b176_low",
        "ore_b176_high",
        "fra_1",
        "fra_2",
        "fra_3",
        "fra_4",
        "fra_5",
        "fra_6",
    ],
)
.with_default(ParamDefault::Optional);

/// The floor sensors of the reference car and the names of their summary entries.
const POINTS: [(&str, &str); 3] = [
    ("floor_centre", "centre"),
    ("floor_front", "front"),
    ("floor_rear", "rear"),
];

/// The track with the irregularity seed and spectrum replaced by `seed` and `spectrum` (if
/// given).
fn seeded_track(run: &ResolvedRun) -> Result<Arc<Track>, RunError> {
    let bad = |m: String| RunError::Input(crate::InputError::invalid(None, "track", m));
    let (text, origin) = match run.file("track") {
        Ok(f) => (
            std::fs::read_to_string(&f.path)
                .map_err(|e| bad(format!("{}: {e}", f.path.display())))?,
            f.path.display().to_string(),
        ),
        Err(_) => (
            THESIS_COMFORT_TRACK.to_string(),
            "built-in comfort track".into(),
        ),
    };
    let seed = run.optional_number("seed");
    let spectrum = run.text("spectrum").ok();
    if seed.is_none() && spectrum.is_none() {
        return Track::from_toml_str(&text)
            .map(Arc::new)
            .map_err(|e| bad(format!("{origin}: {e}")));
    }
    let mut table: toml::Table = text.parse().map_err(|e| bad(format!("{origin}: {e}")))?;
    let irr = table
        .get_mut("irregularities")
        .and_then(|v| v.as_table_mut())
        .ok_or_else(|| {
            bad(format!(
                "{origin}: `seed` or `spectrum` given but the track has no [irregularities]"
            ))
        })?;
    if let Some(seed) = seed {
        irr.insert("seed".into(), toml::Value::Integer(seed as i64));
    }
    if let Some(spectrum) = spectrum {
        irr.insert("spectrum".into(), toml::Value::String(spectrum.into()));
    }
    Track::from_toml_str(&table.to_string())
        .map(Arc::new)
        .map_err(|e| bad(format!("{origin}: {e}")))
}

impl ScenarioRunner for Comfort {
    fn name(&self) -> &'static str {
        "comfort"
    }
    fn description(&self) -> &'static str {
        "comfort test (thesis §4.2.4): straight track with vertical and cross-level irregularities (ORE B176 low), ISO 2631-1 Wk/Wd-weighted r.m.s. floor accelerations"
    }
    fn vehicle(&self) -> VehicleUse {
        VehicleUse::Required
    }
    fn parameters(&self) -> Vec<ParameterSpec> {
        vec![
            known::SPEED_M_PER_S.with_default(ParamDefault::Number(20.0)),
            known::HEAT_TRANSFER_W_PER_K.with_default(ParamDefault::Number(10.0)),
            known::T_END_S.with_default(ParamDefault::Number(105.0)),
            WARM_UP,
            known::LOG_INTERVAL_S.with_default(ParamDefault::Number(0.05)),
            known::RTOL.with_default(ParamDefault::Number(1e-4)),
            known::SEED.with_default(ParamDefault::Optional),
            SPECTRUM,
            known::TRACK.with_default(ParamDefault::Optional),
            FRICTION,
        ]
    }
    fn run(&self, run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError> {
        let vehicle = run.vehicle_file()?;
        let spec = VehicleSpec::from_file(&vehicle.path)
            .map_err(|e| run_error(TrackRunError::Vehicle(e)))?;
        let interval = run.number("log_interval_s")?;
        let per_row = interval / SENSOR_INTERVAL_S;
        if per_row < 1.0 - 1e-9 || (per_row - per_row.round()).abs() > 1e-6 {
            return Err(RunError::Input(crate::InputError::invalid(
                None,
                "log_interval_s",
                format!(
                    "{interval} s: the full rows are logged at a whole multiple of the floor sensors' {SENSOR_INTERVAL_S} s (200 Hz for the ISO 2631-1 weightings), e.g. 0.005, 0.01, 0.05"
                ),
            )));
        }
        let mut track_sc = track_run(run, seeded_track(run)?)?;
        track_sc.sensor_interval_s = Some(SENSOR_INTERVAL_S);
        let sc = ComfortRunScenario {
            run: track_sc,
            warm_up_s: run.number("warm_up_s")?,
        };
        let setup = ComfortRunSetup::new(&spec, &sc).map_err(run_error)?;
        let mut files = RunFiles::create(run, out, &setup.run, "comfort test", &|n| {
            n.starts_with("floor") || n.starts_with("carbody.")
        })?;
        let result = setup.run(&mut |t, row| files.sample(t, row));
        let (series, res) = match result {
            Ok(r) => r,
            Err(e) => return Err(files.fail(e, Summary::new())),
        };
        files.finish(sc.run.t_end_s, &res.stats)?;
        write_floor_csv(&out.file(FLOOR_CSV), &series, SENSOR_INTERVAL_S)?;
        let g = spec.gravity_m_per_s2;
        let dynamic: Vec<(String, [Vec<f64>; 3])> = series
            .iter()
            .map(|s| {
                let [x, y, z] = &s.xyz_m_per_s2;
                (
                    s.name.clone(),
                    [x.clone(), y.clone(), z.iter().map(|a| a - g).collect()],
                )
            })
            .collect();
        let points: Vec<MeasuringPoint> = dynamic
            .iter()
            .map(|(name, [x, y, z])| MeasuringPoint {
                name,
                sample_rate_hz: sc.sample_rate_hz(),
                x_m_s2: x,
                y_m_s2: y,
                z_m_s2: z,
            })
            .collect();
        let mut options = ReportOptions {
            title: format!(
                "Ride comfort, {} at {} m/s (thesis §4.2.4)",
                spec.name, sc.run.speed_m_per_s
            ),
            ..ReportOptions::default()
        };
        options.evaluation.warm_up_s = sc.warm_up_s;
        let report = write_comfort_report(&points, out.path(), &options).map_err(|e| {
            RunError::Input(crate::InputError::invalid(
                None,
                "comfort report",
                e.to_string(),
            ))
        })?;
        let mut s = Summary::new();
        let a_w = |point: &str, axis: usize| {
            report
                .points
                .iter()
                .find(|p| p.name == point)
                .and_then(|p| p.axes.get(axis))
                .map(|a| a.metrics.a_w_m_s2)
        };
        for (sensor, key) in POINTS {
            if let Some(v) = a_w(sensor, 2) {
                s.set(&format!("aw_z_{key}_m_per_s2"), v);
            }
        }
        if let Some(v) = a_w("floor_centre", 1) {
            s.set("aw_y_centre_m_per_s2", v);
        }
        for p in &report.points {
            s.set(&format!("av_{}_m_per_s2", p.name), p.a_v_m_s2);
        }
        s.set(
            "air_balance_error_kg",
            (res.air_stored_kg[1] - res.air_stored_kg[0])
                - (res.air_injected_kg - res.air_exhausted_kg),
        );
        s.set("air_injected_kg", res.air_injected_kg);
        s.set_solver(totals(&res.stats, sc.run.t_end_s));
        Ok(s)
    }
}

/// Sampling interval of the floor sensors, s (200 Hz: ISO 2631-1 W_k and W_d).
const SENSOR_INTERVAL_S: f64 = 0.005;

/// The floor sensors' specific forces at every sensor time (the time history and the log
/// hold the full rows at `log_interval_s`).
const FLOOR_CSV: &str = "floor_accelerations.csv";

fn write_floor_csv(
    path: &std::path::Path,
    series: &[FloorSeries],
    dt_s: f64,
) -> Result<(), RunError> {
    let err = |e: pneumetro_output::OutputError| {
        RunError::Input(crate::InputError::invalid(None, FLOOR_CSV, e.to_string()))
    };
    let columns: Vec<Column> = series
        .iter()
        .flat_map(|s| {
            ["x", "y", "z"].map(|a| Column::new(&format!("{}.a{a}_m_per_s2", s.name), "m/s²"))
        })
        .collect();
    let mut csv = TimeHistoryCsv::create(path, &columns).map_err(err)?;
    let n = series.first().map_or(0, |s| s.xyz_m_per_s2[0].len());
    let mut values = Vec::with_capacity(columns.len());
    for k in 0..n {
        values.clear();
        for s in series {
            values.extend(s.xyz_m_per_s2.iter().map(|axis| axis[k]));
        }
        csv.write(k as f64 * dt_s, &values).map_err(err)?;
    }
    csv.finish().map_err(err)
}
