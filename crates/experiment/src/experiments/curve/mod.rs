//! `curve`: curve passing (thesis §4.2.2; results §4.3.1, Fig. 4.11–4.12, Table 4.3). The
//! physics lives in `pneumetro_vehicle::curve` and `pneumetro_vehicle::track_run`; this file
//! declares the parameters and writes the files of a run (MCAP log of every channel, a CSV of
//! the quantities of Fig. 4.11–4.12 and Table 4.3, SVG plots of the roll angle and the wheel
//! loads).

pub mod curve_metrics;

use crate::error::RunError;
use crate::experiments::curve::curve_metrics::{CurveScenario, CurveSetup};
use crate::experiments::running_car::{TrackRunError, TrackRunScenario, TrackRunSetup};
use crate::params::{ParamDefault, ParameterSpec, known};
use crate::registry::{ScenarioRunner, VehicleUse};
use crate::run::{OutputDir, ResolvedRun};
use pneumetro_output::csv::{Column, TimeHistoryCsv};
use pneumetro_output::log::{GroupedChannels, LogSchema, McapLog, SolverStatsRecord};
use pneumetro_output::plot::{self, Axes, Series};
use pneumetro_output::{RunStatus, SolverTotals, Summary};
use pneumetro_track::Track;
use pneumetro_vehicle::VehicleSpec;
use std::sync::Arc;

/// The curve-passing scenario.
pub struct Curve;

/// The thesis curve track (tracks/thesis_curve_r100.toml), used when no `track` is given.
const THESIS_CURVE_TRACK: &str = include_str!("../../../../../tracks/thesis_curve_r100.toml");

/// Whether the levelling and safety valves are connected.
pub(crate) const VALVES: ParameterSpec = ParameterSpec::switch(
    "valves",
    "levelling and safety valves connected (false: removed from the circuit, thesis Fig. 4.11)",
)
.with_default(ParamDefault::Bool(true));

/// Friction coefficient of the wheel/rail contact.
pub(crate) const FRICTION: ParameterSpec =
    ParameterSpec::positive("friction", "1", "wheel/rail friction coefficient μ", 1.0)
        .with_default(ParamDefault::Number(0.3));

/// Errors of the physics as run errors.
pub(crate) fn run_error(e: TrackRunError) -> RunError {
    match e {
        TrackRunError::Vehicle(v) => {
            RunError::Input(crate::InputError::invalid(None, "vehicle", v.to_string()))
        }
        TrackRunError::Parameter(m) => {
            RunError::Input(crate::InputError::invalid(None, "parameters", m))
        }
        TrackRunError::Solver { t, .. } => RunError::solver(e.to_string(), t, 0.0, Vec::new()),
        other => RunError::solver(other.to_string(), 0.0, 0.0, Vec::new()),
    }
}

/// The track of a run: the `track` parameter, or the built-in text.
pub(crate) fn track(run: &ResolvedRun, builtin: &str) -> Result<Arc<Track>, RunError> {
    let t = match run.file("track") {
        Ok(f) => Track::from_file(&f.path).map_err(|e| {
            RunError::Input(crate::InputError::invalid(
                None,
                "track",
                format!("{}: {e}", f.path.display()),
            ))
        })?,
        Err(_) => Track::from_toml_str(builtin).map_err(|e| {
            RunError::Input(crate::InputError::invalid(None, "track", e.to_string()))
        })?,
    };
    Ok(Arc::new(t))
}

/// The common run settings from the parameters.
pub(crate) fn track_run(
    run: &ResolvedRun,
    track: Arc<Track>,
) -> Result<TrackRunScenario, RunError> {
    let mut sc = TrackRunScenario::new(track, run.number("speed_m_per_s")?, run.number("t_end_s")?);
    sc.heat_transfer_w_per_k = Some(run.number("heat_transfer_w_per_k")?);
    sc.output_interval_s = run.number("log_interval_s")?;
    sc.rtol = run.number("rtol")?;
    sc.friction = run.number("friction")?;
    Ok(sc)
}

pub(crate) fn totals(r: &pneumetro_dae::SolverStats, t: f64) -> SolverTotals {
    SolverTotals {
        simulated_time_s: t,
        steps: r.steps,
        residual_evaluations: r.residual_evals + r.jacobian_residual_evals,
        jacobian_evaluations: r.jacobian_evals,
        newton_iterations: r.newton_iters,
        error_test_failures: r.error_test_fails,
        convergence_failures: r.newton_conv_fails,
    }
}

/// MCAP log of every channel of a run and CSV of the chosen columns.
pub(crate) struct RunFiles {
    log: McapLog,
    grouped: GroupedChannels,
    solver_channel: pneumetro_output::log::ChannelId,
    csv: TimeHistoryCsv,
    wanted: Vec<usize>,
    picked: Vec<f64>,
}

impl RunFiles {
    pub(crate) fn create(
        run: &ResolvedRun,
        out: &OutputDir,
        setup: &TrackRunSetup,
        title: &str,
        csv_column: &dyn Fn(&str) -> bool,
    ) -> Result<Self, RunError> {
        let channels = setup.channels();
        let mut schema = LogSchema::new();
        let grouped = GroupedChannels::declare(
            &mut schema,
            "/car",
            title,
            channels.iter().map(|(n, u)| (n.as_str(), u.as_str())),
        )?;
        let solver_channel = schema.add_solver_stats()?;
        let log = run.create_log(out, &schema)?;
        let wanted: Vec<usize> = channels
            .iter()
            .enumerate()
            .filter(|(_, (n, _))| csv_column(n))
            .map(|(i, _)| i)
            .collect();
        let cols: Vec<Column> = wanted
            .iter()
            .map(|&i| Column::new(&channels[i].0, &channels[i].1))
            .collect();
        let csv = TimeHistoryCsv::create(&out.file(OutputDir::TIME_HISTORY), &cols)?;
        Ok(Self {
            log,
            grouped,
            solver_channel,
            csv,
            picked: Vec::with_capacity(wanted.len()),
            wanted,
        })
    }

    pub(crate) fn sample(&mut self, t: f64, row: &[f64]) -> Result<(), String> {
        (|| -> Result<(), pneumetro_output::OutputError> {
            self.grouped.log(&mut self.log, t, row)?;
            self.picked.clear();
            self.picked.extend(self.wanted.iter().map(|&i| row[i]));
            self.csv.write(t, &self.picked)?;
            Ok(())
        })()
        .map_err(|e| e.to_string())
    }

    /// Closes the files after a failure at `t` and returns the error to report.
    pub(crate) fn fail(self, e: TrackRunError, mut partial: Summary) -> RunError {
        let t = match &e {
            TrackRunError::Solver { t, .. } => *t,
            _ => 0.0,
        };
        let err = run_error(e);
        let _ = self.csv.finish();
        let _ = self.log.finish_with_status(&err.status());
        partial.set_solver(SolverTotals {
            simulated_time_s: t,
            ..Default::default()
        });
        err.with_partial_summary(partial)
    }

    pub(crate) fn finish(
        mut self,
        t_end: f64,
        stats: &pneumetro_dae::SolverStats,
    ) -> Result<(), RunError> {
        self.log.log_solver_stats(
            t_end,
            self.solver_channel,
            &SolverStatsRecord {
                step_size_s: stats.last_step,
                order: stats.last_order as u32,
                steps: stats.steps,
                residual_evaluations: stats.residual_evals + stats.jacobian_residual_evals,
                ..Default::default()
            },
        )?;
        self.csv.finish()?;
        self.log.finish_with_status(&RunStatus::Ok)?;
        Ok(())
    }
}

impl ScenarioRunner for Curve {
    fn name(&self) -> &'static str {
        "curve"
    }
    fn description(&self) -> &'static str {
        "curve passing (thesis §4.2.2): 10 m/s, straight, 15 m transition, R 100 m without cant, exit transition, straight; roll angle, bellows pressures, Q, Y, Y/Q, air injected"
    }
    fn vehicle(&self) -> VehicleUse {
        VehicleUse::Required
    }
    fn parameters(&self) -> Vec<ParameterSpec> {
        vec![
            known::SPEED_M_PER_S.with_default(ParamDefault::Number(10.0)),
            known::HEAT_TRANSFER_W_PER_K.with_default(ParamDefault::Number(10.0)),
            // until the leading wheelset leaves the arc: beyond it, on the exit transition, the
            // run currently fails (a wheelset leaves the contact tables, see
            // crates/vehicle/src/curve.rs)
            known::T_END_S.with_default(ParamDefault::Number(53.0)),
            known::LOG_INTERVAL_S.with_default(ParamDefault::Number(0.05)),
            known::RTOL.with_default(ParamDefault::Number(1e-5)),
            known::TRACK.with_default(ParamDefault::Optional),
            VALVES,
            FRICTION,
        ]
    }
    fn run(&self, run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError> {
        let vehicle = run.vehicle_file()?;
        let spec = VehicleSpec::from_file(&vehicle.path)
            .map_err(|e| run_error(TrackRunError::Vehicle(e)))?;
        let mut sc = CurveScenario {
            run: track_run(run, track(run, THESIS_CURVE_TRACK)?)?,
        };
        sc.run.valves = run.flag("valves")?;
        sc.run.atol_mechanics = 1e-2 * sc.run.rtol;
        let setup = CurveSetup::new(&spec, &sc).map_err(run_error)?;
        let mut files = RunFiles::create(run, out, &setup.run, "curve passing", &|n| {
            n.starts_with("carbody.")
                || n.ends_with(".z_m")
                || n.ends_with(".lever_m")
                || (n.ends_with(".pressure_pa") && !n.contains("cell"))
                || n.ends_with(".q_n")
                || n.ends_with(".y_n")
                || n.ends_with(".y_over_q")
                || n.starts_with("air.")
        })?;
        let channels = setup.run.channels().to_vec();
        let q_cols: Vec<usize> = channels
            .iter()
            .enumerate()
            .filter(|(_, c)| c.0.ends_with(".q_n"))
            .map(|(i, _)| i)
            .collect();
        let mut times = Vec::new();
        let mut q_hist: Vec<Vec<f64>> = vec![Vec::new(); q_cols.len()];
        let (cs, result) = setup.run(&mut |t, row| {
            times.push(t);
            for (h, &c) in q_hist.iter_mut().zip(&q_cols) {
                h.push(row[c]);
            }
            files.sample(t, row)
        });
        let mut s = Summary::new();
        s.set("roll_angle_max_rad", cs.roll_angle_max_rad);
        s.set(
            "roll_angle_end_of_curve_rad",
            cs.roll_angle_end_of_curve_rad,
        );
        s.set("roll_angle_arc_start_rad", cs.roll_angle_arc_start_rad);
        s.set("air_injected_kg", cs.air_injected_kg);
        s.set("air_injected_total_kg", cs.air_injected_total_kg);
        s.set("air_exhausted_kg", cs.air_exhausted_kg);
        s.set("air_balance_error_kg", cs.air_balance_error_kg);
        s.set("y_over_q_max", cs.y_over_q_max);
        s.set("wheel_load_min_n", cs.wheel_load_range_n[0]);
        s.set("wheel_load_max_n", cs.wheel_load_range_n[1]);
        s.set("curve.arc_start_s", cs.timing.arc_start_s);
        s.set("curve.arc_end_s", cs.timing.arc_end_s);
        s.set("curve.radius_m", cs.timing.radius_m);
        let res = match result {
            Ok(r) => r,
            Err(e) => return Err(files.fail(e, s)),
        };
        files.finish(sc.run.t_end_s, &res.stats)?;
        let roll: Vec<f64> = cs.roll_history.iter().map(|p| p.1).collect();
        plot::lines(
            &out.file("roll_angle.svg"),
            "Carbody roll angle (thesis Fig. 4.11–4.12)",
            "t [s]",
            "roll [rad]",
            &[Series::line("carbody roll", &times, &roll)],
            Axes::default(),
        )?;
        let names: Vec<String> = q_cols
            .iter()
            .map(|&c| channels[c].0.trim_end_matches(".q_n").to_string())
            .collect();
        let series: Vec<Series> = names
            .iter()
            .zip(&q_hist)
            .map(|(n, h)| Series::line(n, &times, h))
            .collect();
        plot::lines(
            &out.file("wheel_loads.svg"),
            "Vertical wheel loads Q",
            "t [s]",
            "Q [N]",
            &series,
            Axes::default(),
        )?;
        s.set_solver(totals(&res.stats, sc.run.t_end_s));
        Ok(s)
    }
}
