//! `leak`: failure modes of the front-right air spring of the standing car (thesis §4.3.5). The
//! physics lives in `pneumetro_vehicle::leak`. `failure = "leak"` (default) is the
//! simple-leakage sweep of Figs. 4.20–4.21: one run simulates one leak size
//! (`leak_sonic_conductance`; a batch sweeps the list) or, without it, the built-in list of
//! sizes; `summary.json` carries per point `sonic_conductance`, `unloading` (steady front-right
//! wheel unloading, (Q₀ − Q̄)/Q₀) and `regime` (valve_compensating / oscillating / on_bumpstop /
//! differential_valve_open, zones A–D of Fig. 4.21). `failure = "valve_stuck_admission"` (the
//! front-right levelling valve stuck in admission) and `failure = "deflated_bellows"` (the
//! front-right bellows burst, the corner on its emergency spring) run one point each. Every
//! point also carries the unloading of each wheel, the bellows pressures, the valve flows and
//! whether the safety and differential valves act. Files: `leak_points.csv`, `unloading.svg`
//! (Fig. 4.20), the time histories of every point in `time_history.csv` (column `point`) and
//! the MCAP log (one topic group per point).

pub mod failure_cases;

use crate::error::RunError;
use crate::experiments::dqq::standing_car::{DqqError, DqqScenario};
use crate::experiments::dqq::{VALVES, csv_columns, run_error, stream, totals, valve_edits};
use crate::experiments::leak::failure_cases::{
    DEFAULT_CONDUCTANCES, Failure, LeakPoint, LeakScenario, classify, failure_conductance,
    leak_setup,
};
use crate::params::{ParamDefault, ParameterSpec, known};
use crate::registry::{ScenarioRunner, VehicleUse};
use crate::run::{OutputDir, ResolvedRun};
use pneumetro_output::csv::{Cell, Column, CsvWriter, TimeHistoryCsv};
use pneumetro_output::log::{GroupedChannels, LogSchema};
use pneumetro_output::plot::{self, Axes, Series};
use pneumetro_output::{RunStatus, SolverTotals, Summary, Value};
use pneumetro_vehicle::VehicleSpec;

/// The leak failure sweep.
pub struct Leak;

const WINDOW: ParameterSpec = ParameterSpec::positive(
    "window_s",
    "s",
    "final stretch of the run over which the steady unloading and the regime are measured",
    1e5,
)
.with_default(ParamDefault::Number(20.0));
const FAILURE: ParameterSpec = ParameterSpec::choice(
    "failure",
    "failure of the front-right air spring: leak (ISO 6358 leak to the atmosphere, Fig. 4.20), valve_stuck_admission (levelling valve stuck in admission), deflated_bellows (burst bellows, the corner on its emergency spring)",
    &Failure::NAMES,
)
.with_default(ParamDefault::Text("leak"));

impl ScenarioRunner for Leak {
    fn name(&self) -> &'static str {
        "leak"
    }
    fn description(&self) -> &'static str {
        "leak failure (thesis §4.3.5): ISO 6358 leak from the front-right bellows of the standing car; steady front-right wheel unloading and its regime (zones A–D of Fig. 4.21) per sonic conductance"
    }
    fn vehicle(&self) -> VehicleUse {
        VehicleUse::Required
    }
    fn parameters(&self) -> Vec<ParameterSpec> {
        vec![
            known::LEAK_SONIC_CONDUCTANCE.with_default(ParamDefault::Optional),
            known::HEAT_TRANSFER_W_PER_K.with_default(ParamDefault::Number(0.0)),
            // a leak just above the levelling valve's full flow drains bellows and tank for
            // minutes: 150 s are needed before zones C and D are steady
            known::T_END_S.with_default(ParamDefault::Number(150.0)),
            known::LOG_INTERVAL_S.with_default(ParamDefault::Number(0.1)),
            known::RTOL.with_default(ParamDefault::Number(1e-5)),
            WINDOW,
            VALVES,
            FAILURE,
        ]
    }
    fn run(&self, run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError> {
        let vehicle = run.vehicle_file()?;
        let spec =
            VehicleSpec::from_file(&vehicle.path).map_err(|e| run_error(DqqError::Vehicle(e)))?;
        let failure_name = run.text("failure")?;
        let failure = Failure::from_name(failure_name).ok_or_else(|| {
            run_error(DqqError::Parameter(format!(
                "failure = `{failure_name}` must be one of {}",
                Failure::NAMES.join(", ")
            )))
        })?;
        let list: Vec<f64> = match (failure, run.optional_number("leak_sonic_conductance")) {
            (Failure::Leak, Some(c)) => vec![c],
            (Failure::Leak, None) => DEFAULT_CONDUCTANCES.to_vec(),
            (_, _) => vec![0.0],
        };
        let car = DqqScenario {
            heat_transfer_w_per_k: Some(run.number("heat_transfer_w_per_k")?),
            t_end_s: run.number("t_end_s")?,
            output_interval_s: run.number("log_interval_s")?,
            rtol: run.number("rtol")?,
            rig_height_m: 0.0,
            circuit: valve_edits(run.text("valves")?),
            ..Default::default()
        };
        let window = run.number("window_s")?;
        let scenarios: Vec<LeakScenario> = list
            .iter()
            .map(|&c| LeakScenario {
                car: car.clone(),
                failure,
                conductance_m3_per_s_pa: c,
                window_s: window,
                ..Default::default()
            })
            .collect();
        let conductances = scenarios
            .iter()
            .map(|sc| failure_conductance(&spec, sc))
            .collect::<Result<Vec<_>, _>>()
            .map_err(run_error)?;
        let setups = scenarios
            .iter()
            .map(|sc| leak_setup(&spec, sc))
            .collect::<Result<Vec<_>, _>>()
            .map_err(run_error)?;
        let mut schema = LogSchema::new();
        let mut groups = Vec::new();
        for (k, s) in setups.iter().enumerate() {
            let prefix = if setups.len() == 1 {
                "/car".to_string()
            } else {
                format!("/point_{k}")
            };
            groups.push(GroupedChannels::declare(
                &mut schema,
                &prefix,
                &format!(
                    "standing car, {} C = {:e} m³/(s·Pa)",
                    failure.name(),
                    conductances[k]
                ),
                s.channels().iter().map(|(n, u)| (n.as_str(), u.as_str())),
            )?);
        }
        let mut log = run.create_log(out, &schema)?;
        // CSV columns: those every point has (a point without a leak has no leak channel)
        let channels = setups[0].channels().to_vec();
        let names: Vec<(String, String)> = csv_columns(&channels)
            .into_iter()
            .map(|i| channels[i].clone())
            .filter(|(n, _)| {
                setups
                    .iter()
                    .all(|s| s.channels().iter().any(|c| &c.0 == n))
            })
            .collect();
        let mut cols = vec![Column::new("point", "1")];
        cols.extend(names.iter().map(|(n, u)| Column::new(n, u)));
        let mut csv = TimeHistoryCsv::create(&out.file(OutputDir::TIME_HISTORY), &cols)?;
        let mut points = Vec::new();
        let mut steps_total = pneumetro_dae::SolverStats::default();
        let mut simulated = 0.0;
        let mut wall = 0.0;
        for (k, ((setup, sc), &c)) in setups.iter().zip(&scenarios).zip(&conductances).enumerate() {
            let own = setup.channels();
            let wanted: Vec<usize> = names
                .iter()
                .filter_map(|(n, _)| own.iter().position(|c| &c.0 == n))
                .collect();
            let all: Vec<usize> = (0..own.len()).collect();
            let streamed = match stream(
                setup,
                &mut log,
                &mut groups[k],
                &mut csv,
                &wanted,
                &all,
                Some(k as f64),
            ) {
                Ok(s) => s,
                Err((e, reached)) => {
                    let err = run_error(e);
                    csv.finish()?;
                    log.finish_with_status(&err.status())?;
                    let mut partial = Summary::new();
                    partial.set_solver(SolverTotals {
                        simulated_time_s: simulated + reached,
                        ..Default::default()
                    });
                    return Err(err.with_partial_summary(partial));
                }
            };
            let mut r = streamed.run;
            r.times = streamed.times;
            r.samples = (0..r.times.len())
                .map(|i| streamed.kept.iter().map(|h| h[i]).collect())
                .collect();
            simulated += r.t_end_s;
            wall += r.wall_time_s;
            add_stats(&mut steps_total, &r.stats);
            let p = classify(sc, c, r).map_err(run_error)?;
            points.push(p);
        }
        csv.finish()?;
        log.finish_with_status(&RunStatus::Ok)?;
        let header = [
            ("sonic_conductance", "m3/(s Pa)"),
            ("equivalent_diameter_m", "m"),
            ("unloading", "1"),
            ("unloading_max", "1"),
            ("oscillation_peak_to_peak", "1"),
            ("bumpstop_force_n", "N"),
            ("differential_valve_flow_kg_per_s", "kg/s"),
            ("leak_flow_kg_per_s", "kg/s"),
            ("levelling_valve_flow_kg_per_s", "kg/s"),
            ("drift", "1"),
            ("zone", ""),
            ("regime", ""),
        ];
        let cols: Vec<Column> = header.iter().map(|(n, u)| Column::new(n, u)).collect();
        let mut table = CsvWriter::create(&out.file("leak_points.csv"), &cols)?;
        for p in &points {
            table.write_cells(&[
                Cell::Number(p.sonic_conductance),
                Cell::Number(p.equivalent_diameter_m),
                Cell::Number(p.unloading),
                Cell::Number(p.unloading_max),
                Cell::Number(p.oscillation),
                Cell::Number(p.bumpstop_force_n),
                Cell::Number(p.differential_flow_kg_per_s),
                Cell::Number(p.leak_flow_kg_per_s),
                Cell::Number(p.levelling_flow_kg_per_s),
                Cell::Number(p.drift),
                Cell::Text(p.regime.zone()),
                Cell::Text(p.regime.name()),
            ])?;
        }
        table.finish()?;
        let xs: Vec<f64> = points.iter().map(|p| p.sonic_conductance).collect();
        let ys: Vec<f64> = points.iter().map(|p| p.unloading).collect();
        plot::lines(
            &out.file("unloading.svg"),
            "Front-right wheel unloading against leak size (thesis Fig. 4.20)",
            "sonic conductance C [m³/(s·Pa)]",
            "unloading (Q₀ − Q)/Q₀ [-]",
            &[Series::points("steady unloading", &xs, &ys)],
            Axes {
                x_log: true,
                y_log: false,
            },
        )?;
        let mut s = Summary::new();
        s.set("failure", failure.name());
        if let [p] = points.as_slice() {
            for (k, v) in point_metrics(p) {
                s.set(&k, v);
            }
        }
        let list: Vec<Value> = points
            .iter()
            .map(|p| Value::Object(point_metrics(p).into_iter().collect()))
            .collect();
        s.set("points", Value::List(list));
        let balance = points
            .iter()
            .map(|p| p.run.air_balance_error_kg().abs())
            .fold(0.0, f64::max);
        s.set("air_balance_error_kg", balance);
        s.set("real_time_factor", simulated / wall.max(1e-9));
        s.set_solver(totals(&steps_total, simulated));
        Ok(s)
    }
}

/// The named metrics of one point: the sweep's (`sonic_conductance`, `unloading`, `regime`,
/// ...) and, per wheel and per bellows, `unloading.<wheel>`, `bellows_pressure_pa.<spring>`,
/// `air_spring_z_m.<spring>`, with `safety_valve_acts` and `differential_valve_acts`.
fn point_metrics(p: &LeakPoint) -> Vec<(String, Value)> {
    let mut o: Vec<(String, Value)> = vec![
        ("sonic_conductance".into(), p.sonic_conductance.into()),
        ("unloading".into(), p.unloading.into()),
        ("regime".into(), p.regime.name().into()),
        ("zone".into(), p.regime.zone().into()),
        ("unloading_max".into(), p.unloading_max.into()),
        (
            "equivalent_diameter_m".into(),
            p.equivalent_diameter_m.into(),
        ),
        ("leak_flow_kg_per_s".into(), p.leak_flow_kg_per_s.into()),
        (
            "levelling_valve_flow_kg_per_s".into(),
            p.levelling_flow_kg_per_s.into(),
        ),
        (
            "differential_valve_flow_kg_per_s".into(),
            p.differential_flow_kg_per_s.into(),
        ),
        ("bumpstop_force_n".into(), p.bumpstop_force_n.into()),
        ("oscillation_peak_to_peak".into(), p.oscillation.into()),
        (
            "oscillation_sustained".into(),
            p.oscillation_sustained.into(),
        ),
        ("drift".into(), p.drift.into()),
        ("roll_angle_rad".into(), p.roll_rad.into()),
        ("safety_valve_acts".into(), p.safety_valve_acts().into()),
        (
            "differential_valve_acts".into(),
            p.differential_valve_acts().into(),
        ),
        ("air_injected_kg".into(), p.run.air_injected_kg.into()),
    ];
    for (prefix, list) in [
        ("unloading.", &p.wheel_unloading),
        ("bellows_pressure_pa.", &p.bellows_pressure_pa),
        ("air_spring_z_m.", &p.air_spring_z_m),
        ("safety_valve_flow_kg_per_s.", &p.safety_flow_kg_per_s),
    ] {
        for v in list {
            o.push((format!("{prefix}{}", v.name), v.value.into()));
        }
    }
    o
}

fn add_stats(total: &mut pneumetro_dae::SolverStats, r: &pneumetro_dae::SolverStats) {
    total.steps += r.steps;
    total.residual_evals += r.residual_evals;
    total.jacobian_residual_evals += r.jacobian_residual_evals;
    total.jacobian_evals += r.jacobian_evals;
    total.newton_iters += r.newton_iters;
    total.error_test_fails += r.error_test_fails;
    total.newton_conv_fails += r.newton_conv_fails;
}
