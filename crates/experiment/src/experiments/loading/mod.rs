//! `loading`: loading and unloading in station (thesis §4.2.3; results §4.3.2, Fig. 4.13–4.14,
//! Table 4.4). The physics lives in `pneumetro_vehicle::loading`; this file declares the
//! parameters and writes the files of a run.

pub mod passenger_load;

use crate::error::RunError;
use crate::experiments::loading::passenger_load::{LoadingError, LoadingScenario, LoadingSetup};
use crate::params::{ParamDefault, ParameterSpec, known};
use crate::registry::{ScenarioRunner, VehicleUse};
use crate::run::{OutputDir, ResolvedRun};
use pneumetro_output::csv::{Column, TimeHistoryCsv};
use pneumetro_output::log::{GroupedChannels, LogSchema, SolverStatsRecord};
use pneumetro_output::plot::{self, Axes, Series};
use pneumetro_output::{RunStatus, SolverTotals, Summary};
use pneumetro_vehicle::VehicleSpec;

/// The loading/unloading scenario.
pub struct Loading;

const PASSENGER_MASS: ParameterSpec =
    ParameterSpec::positive("passenger_mass_kg", "kg", "mass of one passenger", 500.0)
        .with_default(ParamDefault::Number(70.0));
const STANDING_AREA: ParameterSpec = ParameterSpec::positive(
    "standing_area_m2",
    "m²",
    "floor area the passengers stand on",
    500.0,
)
.with_default(ParamDefault::Number(30.0));
const INGRESS: ParameterSpec = ParameterSpec::number(
    "ingress_density_per_m2",
    "1/m²",
    "passengers per m² after the ingress (0–30 s; thesis: 4)",
    0.0,
    12.0,
)
.with_default(ParamDefault::Number(4.0));
const EXIT: ParameterSpec = ParameterSpec::number(
    "exit_density_per_m2",
    "1/m²",
    "passengers per m² leaving from 150 s to 165 s (thesis: 2)",
    0.0,
    12.0,
)
.with_default(ParamDefault::Number(2.0));

impl ScenarioRunner for Loading {
    fn name(&self) -> &'static str {
        "loading"
    }
    fn description(&self) -> &'static str {
        "loading and unloading in station (thesis §4.2.3): passenger load on the carbody of a car standing on fixed wheelsets, levelling valves re-levelling"
    }
    fn vehicle(&self) -> VehicleUse {
        VehicleUse::Required
    }
    fn parameters(&self) -> Vec<ParameterSpec> {
        vec![
            known::HEAT_TRANSFER_W_PER_K.with_default(ParamDefault::Number(10.0)),
            known::T_END_S.with_default(ParamDefault::Number(180.0)),
            known::LOG_INTERVAL_S.with_default(ParamDefault::Number(0.1)),
            known::RTOL.with_default(ParamDefault::Number(1e-6)),
            PASSENGER_MASS,
            STANDING_AREA,
            INGRESS,
            EXIT,
        ]
    }
    fn run(&self, run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError> {
        let input = |e: LoadingError| -> RunError {
            match e {
                LoadingError::Vehicle(v) => {
                    RunError::Input(crate::InputError::invalid(None, "vehicle", v.to_string()))
                }
                LoadingError::Parameter(m) => {
                    RunError::Input(crate::InputError::invalid(None, "parameters", m))
                }
                other => RunError::solver(other.to_string(), 0.0, 0.0, Vec::new()),
            }
        };
        let vehicle = run.vehicle_file()?;
        let spec =
            VehicleSpec::from_file(&vehicle.path).map_err(|e| input(LoadingError::Vehicle(e)))?;
        let sc = LoadingScenario {
            heat_transfer_w_per_k: Some(run.number("heat_transfer_w_per_k")?),
            t_end_s: run.number("t_end_s")?,
            output_interval_s: run.number("log_interval_s")?,
            rtol: run.number("rtol")?,
            passenger_mass_kg: run.number("passenger_mass_kg")?,
            standing_area_m2: run.number("standing_area_m2")?,
            ingress_density_per_m2: run.number("ingress_density_per_m2")?,
            exit_density_per_m2: run.number("exit_density_per_m2")?,
            ..Default::default()
        };
        let setup = LoadingSetup::new(&spec, &sc).map_err(input)?;
        let channels = setup.channels().to_vec();
        let mut schema = LogSchema::new();
        let mut grouped = GroupedChannels::declare(
            &mut schema,
            "/car",
            "loading in station",
            channels.iter().map(|(n, u)| (n.as_str(), u.as_str())),
        )?;
        let solver_channel = schema.add_solver_stats()?;
        let mut log = run.create_log(out, &schema)?;
        // the CSV keeps the quantities of Fig. 4.13–4.14 and Table 4.4
        let wanted: Vec<usize> = channels
            .iter()
            .enumerate()
            .filter(|(_, (n, _))| {
                n.starts_with("load.")
                    || n.ends_with(".z_m")
                    || n.ends_with(".lever_m")
                    || (n.ends_with(".pressure_pa") && !n.contains("cell"))
                    || n.starts_with("bumpstop")
                    || n.starts_with("air.")
                    || (n.starts_with("levelling_valve") && n.ends_with("mass_flow_kg_per_s"))
                    || n.ends_with("supplied_kg")
            })
            .map(|(i, _)| i)
            .collect();
        let cols: Vec<Column> = wanted
            .iter()
            .map(|&i| Column::new(&channels[i].0, &channels[i].1))
            .collect();
        let mut csv = TimeHistoryCsv::create(&out.file(OutputDir::TIME_HISTORY), &cols)?;
        let z_cols: Vec<usize> = channels
            .iter()
            .enumerate()
            .filter(|(_, (n, _))| n.ends_with(".z_m") && !n.starts_with("carbody"))
            .map(|(i, _)| i)
            .collect();
        let mut times = Vec::new();
        let mut z_hist: Vec<Vec<f64>> = vec![Vec::new(); z_cols.len()];
        let mut picked = Vec::with_capacity(wanted.len());
        let mut sink_error = None;
        let result = setup.run(&mut |t, row| {
            let r = (|| -> Result<(), pneumetro_output::OutputError> {
                grouped.log(&mut log, t, row)?;
                picked.clear();
                picked.extend(wanted.iter().map(|&i| row[i]));
                csv.write(t, &picked)?;
                Ok(())
            })();
            times.push(t);
            for (h, &c) in z_hist.iter_mut().zip(&z_cols) {
                h.push(row[c]);
            }
            r.map_err(|e| {
                let m = e.to_string();
                sink_error = Some(m.clone());
                m
            })
        });
        let stats = |r: &pneumetro_dae::SolverStats, t: f64| SolverTotals {
            simulated_time_s: t,
            steps: r.steps,
            residual_evaluations: r.residual_evals + r.jacobian_residual_evals,
            jacobian_evaluations: r.jacobian_evals,
            newton_iterations: r.newton_iters,
            error_test_failures: r.error_test_fails,
            convergence_failures: r.newton_conv_fails,
        };
        let res = match result {
            Ok(r) => r,
            Err(e) => {
                let t = match &e {
                    LoadingError::Solver { t, .. } => *t,
                    _ => 0.0,
                };
                let err = RunError::solver(e.to_string(), t, 0.0, Vec::new());
                csv.finish()?;
                log.finish_with_status(&err.status())?;
                let mut partial = Summary::new();
                partial.set_solver(SolverTotals {
                    simulated_time_s: t,
                    ..Default::default()
                });
                return Err(err.with_partial_summary(partial));
            }
        };
        let _ = sink_error;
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
        let names: Vec<&str> = z_cols
            .iter()
            .map(|&c| channels[c].0.trim_end_matches(".z_m"))
            .collect();
        let series: Vec<Series> = names
            .iter()
            .zip(&z_hist)
            .map(|(n, h)| Series::line(n, &times, h))
            .collect();
        plot::lines(
            &out.file("bellows_displacement.svg"),
            "Bellows displacement (thesis Fig. 4.13–4.14)",
            "t [s]",
            "z [m]",
            &series,
            Axes::default(),
        )?;
        let mut s = Summary::new();
        s.set("air_injected_kg", res.air_injected_kg);
        s.set("air_exhausted_kg", res.air_exhausted_kg);
        s.set(
            "air_balance_error_kg",
            (res.air_stored_kg[1] - res.air_stored_kg[0])
                - (res.air_injected_kg - res.air_exhausted_kg),
        );
        s.set("bellows_displacement_min_m", res.bellows_displacement_min_m);
        s.set("bellows_displacement_max_m", res.bellows_displacement_max_m);
        s.set("bumpstop_force_max_n", res.bumpstop_force_max_n);
        for (name, p) in &setup.equilibrium().parameters {
            s.set(&format!("equilibrium.{name}"), *p);
        }
        s.set_solver(stats(&res.stats, sc.t_end_s));
        Ok(s)
    }
}
