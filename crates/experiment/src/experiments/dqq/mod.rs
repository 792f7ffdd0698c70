//! `dqq`: the ΔQ/Q twist test (thesis §4.2.1; results §4.3.4, Figs. 4.16–4.18). The physics
//! lives in `pneumetro_vehicle::dqq`; this file declares the parameters and writes the files of
//! a run: `summary.json` (`dqq_max`, the EN 14363 limit 0.6 and the verdict, per-wheel maxima,
//! air accounting), `time_history.csv` (rig, Q and ΔQ/Q per wheel, bellows and levers,
//! pressures, valve flows, air accounting), `dqq.svg`, `lever.svg` and the MCAP log of every
//! channel.

pub mod standing_car;

use crate::error::RunError;
use crate::experiments::dqq::standing_car::{
    DqqError, DqqRun, DqqScenario, DqqSetup, EN14363_DQQ_LIMIT,
};
use crate::params::{ParamDefault, ParameterSpec, known};
use crate::registry::{ScenarioRunner, VehicleUse};
use crate::run::{OutputDir, ResolvedRun};
use pneumetro_output::csv::{Column, TimeHistoryCsv};
use pneumetro_output::log::{GroupedChannels, LogSchema, McapLog, SolverStatsRecord};
use pneumetro_output::plot::{self, Axes, Series};
use pneumetro_output::{RunStatus, SolverTotals, Summary};
use pneumetro_track::rig::RampShape;
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::spec::CircuitEdits;

/// The ΔQ/Q scenario.
pub struct Dqq;

/// Which valves of the vehicle's circuit stay connected (thesis Figs. 4.16–4.18).
pub(crate) const VALVES: ParameterSpec = ParameterSpec::choice(
    "valves",
    "valves kept in the vehicle's circuit: all (Fig. 4.16), none (Fig. 4.16 'without any valves'), no_safety (Fig. 4.18 'safety valves not connected'), no_differential",
    &["all", "none", "no_safety", "no_differential"],
)
.with_default(ParamDefault::Text("all"));
const RIG_HEIGHT: ParameterSpec = ParameterSpec::number(
    "rig_height_m",
    "m",
    "lift of the right rail under the front bogie (thesis: 0.05)",
    -0.2,
    0.2,
)
.with_default(ParamDefault::Number(0.05));
const RIG_START: ParameterSpec = ParameterSpec::number(
    "rig_start_s",
    "s",
    "start of the rail lift (thesis: 5)",
    0.0,
    1e5,
)
.with_default(ParamDefault::Number(5.0));
const RIG_END: ParameterSpec = ParameterSpec::positive(
    "rig_end_s",
    "s",
    "end of the rail lift, after rig_start_s (thesis: 10)",
    1e5,
)
.with_default(ParamDefault::Number(10.0));

const ATOL_MECHANICS: ParameterSpec = ParameterSpec::number(
    "atol_mechanics_m",
    "m",
    "absolute tolerance of the mechanical coordinates (m, rad); velocities take 10× it (default 1e-7: 1e-6 lets the pneumatic H2 twist depend on the output grid)",
    1e-12,
    1e-3,
)
.with_default(ParamDefault::Number(1e-7));
const ORIFICE_DP_SMALL: ParameterSpec = ParameterSpec::number(
    "orifice_dp_small_pa",
    "Pa",
    "regularisation width of the circuit's square-root pressure-drop laws for this run (numerical; the 9 mm orifice's physical laminar transition is 3–10 Pa; 0 keeps the circuit file's value)",
    0.0,
    1e4,
)
.with_default(ParamDefault::Number(40.0));

const RIG_RAMP: ParameterSpec = ParameterSpec::choice(
    "rig_ramp",
    "time shape of the rail lift: linear (thesis Fig. 4.8b; the integration restarts from the post-impact state at both velocity steps) or smooth (smoothstep 3τ² − 2τ³, no velocity step)",
    &["linear", "smooth"],
)
.with_default(ParamDefault::Text("linear"));

/// The ramp shape named by a `rig_ramp` value.
pub(crate) fn ramp_shape(ramp: &str) -> RampShape {
    match ramp {
        "smooth" => RampShape::Smooth,
        _ => RampShape::Linear,
    }
}

/// The circuit edits named by a `valves` value.
pub(crate) fn valve_edits(valves: &str) -> CircuitEdits {
    match valves {
        "none" => CircuitEdits::no_valves(),
        "no_safety" => CircuitEdits {
            safety_valves: false,
            ..Default::default()
        },
        "no_differential" => CircuitEdits {
            differential_valves: false,
            ..Default::default()
        },
        _ => CircuitEdits::default(),
    }
}

/// Maps a physics error to a run error (bad input or solver failure).
pub(crate) fn run_error(e: DqqError) -> RunError {
    match e {
        DqqError::Vehicle(v) => {
            RunError::Input(crate::InputError::invalid(None, "vehicle", v.to_string()))
        }
        DqqError::Parameter(m) => {
            RunError::Input(crate::InputError::invalid(None, "parameters", m))
        }
        DqqError::Solver { t, .. } => RunError::solver(e.to_string(), t, 0.0, Vec::new()),
        other => RunError::solver(other.to_string(), 0.0, 0.0, Vec::new()),
    }
}

/// Channels worth a CSV column: rig, wheel loads, bellows, levers, carbody, bumpstops,
/// chamber pressures, valve flows, air accounting.
pub(crate) fn csv_columns(channels: &[(String, String)]) -> Vec<usize> {
    channels
        .iter()
        .enumerate()
        .filter(|(_, (n, _))| {
            n.starts_with("rig.")
                || n.ends_with(".q_n")
                || n.ends_with(".dqq")
                || n.ends_with(".z_m")
                || n.ends_with(".lever_m")
                || n.ends_with(".roll_rad")
                || n.starts_with("bumpstop")
                || (n.ends_with(".pressure_pa") && !n.contains("cell"))
                || n.ends_with("mass_flow_kg_per_s")
                || n.starts_with("air.")
        })
        .map(|(i, _)| i)
        .collect()
}

/// Solver totals of a run.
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

/// A run streamed into the log and a CSV, with the history of the `keep` channels.
pub(crate) struct Streamed {
    /// Summary quantities.
    pub run: DqqRun,
    /// Sample times, s.
    pub times: Vec<f64>,
    /// History of each kept channel.
    pub kept: Vec<Vec<f64>>,
}

/// Runs `setup`, sending every sample to the log group and the CSV columns `wanted` (after the
/// value `lead` if given), keeping the channels `keep`. A failure returns the error with the
/// time reached.
pub(crate) fn stream(
    setup: &DqqSetup,
    log: &mut McapLog,
    grouped: &mut GroupedChannels,
    csv: &mut TimeHistoryCsv,
    wanted: &[usize],
    keep: &[usize],
    lead: Option<f64>,
) -> Result<Streamed, (DqqError, f64)> {
    let mut times = Vec::new();
    let mut kept: Vec<Vec<f64>> = vec![Vec::new(); keep.len()];
    let mut picked = Vec::with_capacity(wanted.len());
    let mut reached = 0.0;
    let result = setup.run(&mut |t, row| {
        reached = t;
        grouped.log(log, t, row).map_err(|e| e.to_string())?;
        picked.clear();
        picked.extend(lead);
        picked.extend(wanted.iter().map(|&i| row[i]));
        csv.write(t, &picked).map_err(|e| e.to_string())?;
        times.push(t);
        for (h, &c) in kept.iter_mut().zip(keep) {
            h.push(row[c]);
        }
        Ok(())
    });
    match result {
        Ok(run) => Ok(Streamed { run, times, kept }),
        Err(e) => Err((e, reached)),
    }
}

impl ScenarioRunner for Dqq {
    fn name(&self) -> &'static str {
        "dqq"
    }
    fn description(&self) -> &'static str {
        "ΔQ/Q twist test (thesis §4.2.1): stationary car on wheel/rail contact, right rail under the front bogie raised 50 mm from 5 s to 10 s; ΔQ/Q per wheel against the EN 14363 limit 0.6"
    }
    fn vehicle(&self) -> VehicleUse {
        VehicleUse::Required
    }
    fn parameters(&self) -> Vec<ParameterSpec> {
        vec![
            known::HEAT_TRANSFER_W_PER_K.with_default(ParamDefault::Number(0.0)),
            known::T_END_S.with_default(ParamDefault::Number(60.0)),
            known::LOG_INTERVAL_S.with_default(ParamDefault::Number(0.05)),
            known::RTOL.with_default(ParamDefault::Number(1e-5)),
            VALVES,
            RIG_HEIGHT,
            RIG_START,
            RIG_END,
            RIG_RAMP,
            ATOL_MECHANICS,
            ORIFICE_DP_SMALL,
        ]
    }
    fn run(&self, run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError> {
        let vehicle = run.vehicle_file()?;
        let spec =
            VehicleSpec::from_file(&vehicle.path).map_err(|e| run_error(DqqError::Vehicle(e)))?;
        let sc = DqqScenario {
            heat_transfer_w_per_k: Some(run.number("heat_transfer_w_per_k")?),
            t_end_s: run.number("t_end_s")?,
            output_interval_s: run.number("log_interval_s")?,
            rtol: run.number("rtol")?,
            rig_height_m: run.number("rig_height_m")?,
            rig_start_s: run.number("rig_start_s")?,
            rig_end_s: run.number("rig_end_s")?,
            ramp: ramp_shape(run.text("rig_ramp")?),
            circuit: valve_edits(run.text("valves")?),
            atol_mechanics: run.number("atol_mechanics_m")?,
            orifice_dp_small_pa: Some(run.number("orifice_dp_small_pa")?).filter(|&dp| dp > 0.0),
            ..Default::default()
        };
        let setup = DqqSetup::new(&spec, &sc).map_err(run_error)?;
        let channels = setup.channels().to_vec();
        let mut schema = LogSchema::new();
        let mut grouped = GroupedChannels::declare(
            &mut schema,
            "/car",
            "ΔQ/Q twist test",
            channels.iter().map(|(n, u)| (n.as_str(), u.as_str())),
        )?;
        let solver_channel = schema.add_solver_stats()?;
        let mut log = run.create_log(out, &schema)?;
        let wanted = csv_columns(&channels);
        let cols: Vec<Column> = wanted
            .iter()
            .map(|&i| Column::new(&channels[i].0, &channels[i].1))
            .collect();
        let mut csv = TimeHistoryCsv::create(&out.file(OutputDir::TIME_HISTORY), &cols)?;
        let dqq_cols: Vec<usize> = channels
            .iter()
            .enumerate()
            .filter(|(_, (n, _))| n.ends_with(".dqq"))
            .map(|(i, _)| i)
            .collect();
        let lever_cols: Vec<usize> = channels
            .iter()
            .enumerate()
            .filter(|(_, (n, _))| n.ends_with(".lever_m"))
            .map(|(i, _)| i)
            .collect();
        let keep: Vec<usize> = dqq_cols.iter().chain(&lever_cols).copied().collect();
        let streamed = match stream(
            &setup,
            &mut log,
            &mut grouped,
            &mut csv,
            &wanted,
            &keep,
            None,
        ) {
            Ok(s) => s,
            Err((e, reached)) => {
                let err = run_error(e);
                csv.finish()?;
                log.finish_with_status(&err.status())?;
                let mut partial = Summary::new();
                partial.set_solver(SolverTotals {
                    simulated_time_s: reached,
                    ..Default::default()
                });
                return Err(err.with_partial_summary(partial));
            }
        };
        let res = &streamed.run;
        log.log_solver_stats(
            sc.t_end_s,
            solver_channel,
            &SolverStatsRecord {
                step_size_s: res.stats.last_step,
                order: res.stats.last_order as u32,
                steps: res.stats.steps,
                residual_evaluations: res.stats.residual_evals + res.stats.jacobian_residual_evals,
                ..Default::default()
            },
        )?;
        csv.finish()?;
        log.finish_with_status(&RunStatus::Ok)?;
        let names: Vec<&str> = keep.iter().map(|&c| channels[c].0.as_str()).collect();
        let series = |range: std::ops::Range<usize>, suffix: &str| -> Vec<(String, usize)> {
            range
                .map(|k| (names[k].trim_end_matches(suffix).to_string(), k))
                .collect()
        };
        let dqq_series = series(0..dqq_cols.len(), ".dqq");
        let lever_series = series(dqq_cols.len()..keep.len(), ".lever_m");
        let limit_x = [0.0, sc.t_end_s];
        let limit_hi = [EN14363_DQQ_LIMIT; 2];
        let limit_lo = [-EN14363_DQQ_LIMIT; 2];
        let mut s: Vec<Series> = dqq_series
            .iter()
            .map(|(n, k)| Series::line(n, &streamed.times, &streamed.kept[*k]))
            .collect();
        s.push(Series::line("EN 14363 limit", &limit_x, &limit_hi));
        s.push(Series::line("", &limit_x, &limit_lo));
        plot::lines(
            &out.file("dqq.svg"),
            "ΔQ/Q per wheel, twist test (thesis Eq. 4.2, §4.3.4)",
            "t [s]",
            "ΔQ/Q [-]",
            &s,
            Axes::default(),
        )?;
        let s: Vec<Series> = lever_series
            .iter()
            .map(|(n, k)| Series::line(n, &streamed.times, &streamed.kept[*k]))
            .collect();
        plot::lines(
            &out.file("lever.svg"),
            "Valve lever displacement, twist test (thesis Fig. 4.16)",
            "t [s]",
            "lever [m]",
            &s,
            Axes::default(),
        )?;
        let mut sum = Summary::new();
        sum.set("dqq_max", res.dqq_max);
        sum.set("dqq_max_time_s", res.dqq_max_time_s);
        sum.set("dqq_limit_en14363", EN14363_DQQ_LIMIT);
        sum.set(
            "dqq_en14363",
            if res.dqq_max <= EN14363_DQQ_LIMIT {
                "pass"
            } else {
                "fail"
            },
        );
        for ((w, q0), m) in res.wheels.iter().zip(&res.q0_n).zip(&res.dqq_max_per_wheel) {
            sum.set(&format!("{w}.dqq_max"), *m);
            sum.set(&format!("{w}.q0_n"), *q0);
        }
        sum.set("air_injected_kg", res.air_injected_kg);
        sum.set("air_exhausted_kg", res.air_exhausted_kg);
        sum.set("air_balance_error_kg", res.air_balance_error_kg());
        sum.set("real_time_factor", res.t_end_s / res.wall_time_s.max(1e-9));
        sum.set_solver(totals(&res.stats, sc.t_end_s));
        Ok(sum)
    }
}
