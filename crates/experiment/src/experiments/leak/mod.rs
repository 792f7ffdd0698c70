//! `leak`: failure modes of the front-right air spring of the standing car (thesis §4.3.5). The
//! failures and the classification of the regimes are in [`failure_cases`]. `failure = "leak"` (default) is the
//! simple-leakage sweep of Figs. 4.20–4.21: one run simulates one leak size
//! (`leak_sonic_conductance`; a batch sweeps the list) or, without it, the built-in list of
//! sizes; `summary.json` carries per point `sonic_conductance`, `unloading` (steady front-right
//! wheel unloading, (Q₀ − Q̄)/Q₀) and `regime` (valve_compensating / oscillating / on_bumpstop /
//! differential_valve_open, zones A–D of Fig. 4.21). `failure = "valve_stuck_admission"` (the
//! front-right levelling valve stuck in admission) and `failure = "deflated_bellows"` (the
//! front-right bellows burst, the corner on its emergency spring) run one point each. Every
//! point also carries the unloading of each wheel, the bellows pressures, the valve flows and
//! whether the safety and differential valves act. Files: `leak_points.csv`, `unloading.svg`
//! (Fig. 4.20), and the time histories of every point in `time_history.csv` and the MCAP log
//! (channel `point`: the index of the point; with several points, the channels every point
//! has).

pub mod failure_cases;

use crate::contract::{
    Artefact, Channel, Channels, Choice, Experiment, ExperimentError, Failure as RunFailure,
    Outcome, Plot, Prepared, Sink, Table, TableCell, VehicleInput,
};
use crate::experiments::dqq::standing_car::{DqqRun, DqqScenario, DqqSetup};
use crate::experiments::dqq::{VALVES, ValveSet, time_history_columns};
use crate::parameters;
use crate::params::{ParamDefault, ParameterSpec, known};
use crate::solver::totals;
use failure_cases::{
    DEFAULT_CONDUCTANCES, Failure, LeakPoint, LeakScenario, classify, failure_conductance,
    leak_setup,
};
use pneumetro_dae::SolverStats;
use pneumetro_output::plot::{Axes, Chart, ChartSeries};
use pneumetro_output::{Summary, Value};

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
    Failure::NAMES,
)
.with_default(ParamDefault::Text("leak"));

parameters! {
    /// Parameters of the failure runs of the front-right air spring (SI).
    pub struct LeakParams {
        /// ISO 6358 sonic conductance of the leak, m³/(s·Pa) (unset: the built-in sweep).
        pub leak_sonic_conductance: Option<f64> =
            known::LEAK_SONIC_CONDUCTANCE.with_default(ParamDefault::Optional),
        /// h_eq of every chamber, W/K.
        pub heat_transfer_w_per_k: f64 =
            known::HEAT_TRANSFER_W_PER_K.with_default(ParamDefault::Number(0.0)),
        /// End of each run, s: a leak just above the levelling valve's full flow drains
        /// bellows and tank for minutes before zones C and D are steady.
        pub t_end_s: f64 = known::T_END_S.with_default(ParamDefault::Number(150.0)),
        /// Interval between samples, s.
        pub log_interval_s: f64 = known::LOG_INTERVAL_S.with_default(ParamDefault::Number(0.1)),
        /// Relative tolerance of the integrator.
        pub rtol: f64 = known::RTOL.with_default(ParamDefault::Number(1e-5)),
        /// Final window of the steady state, s.
        pub window_s: f64 = WINDOW,
        /// Valves kept in the circuit.
        pub valves: ValveSet = VALVES,
        /// The failure.
        pub failure: Failure = FAILURE,
    }
}

impl LeakParams {
    /// One failure run per point: the given leak size, the built-in sweep without it, one
    /// point for the other failures.
    pub fn scenarios(&self) -> Vec<LeakScenario> {
        let list: Vec<f64> = match (self.failure, self.leak_sonic_conductance) {
            (Failure::Leak, Some(c)) => vec![c],
            (Failure::Leak, None) => DEFAULT_CONDUCTANCES.to_vec(),
            (_, _) => vec![0.0],
        };
        let mut car = DqqScenario {
            heat_transfer_w_per_k: Some(self.heat_transfer_w_per_k),
            t_end_s: self.t_end_s,
            output_interval_s: self.log_interval_s,
            rig_height_m: 0.0,
            circuit: self.valves.edits(),
            ..Default::default()
        };
        car.solver.rtol = self.rtol;
        list.iter()
            .map(|&c| LeakScenario {
                car: car.clone(),
                failure: self.failure,
                conductance_m3_per_s_pa: c,
                window_s: self.window_s,
                ..Default::default()
            })
            .collect()
    }
}

/// The failure runs of the front-right air spring.
pub struct Leak;

impl Experiment for Leak {
    type Input = VehicleInput;
    type Params = LeakParams;
    type Prepared = LeakSweep;
    type Outcome = LeakOutcome;
    const NAME: &'static str = "leak";
    const DESCRIPTION: &'static str = "leak failure (thesis §4.3.5): ISO 6358 leak from the front-right bellows of the standing car; steady front-right wheel unloading and its regime (zones A–D of Fig. 4.21) per sonic conductance";
    const TITLE: &'static str = "standing car with a failing air spring";

    fn prepare(
        &self,
        input: &VehicleInput,
        params: &LeakParams,
    ) -> Result<LeakSweep, ExperimentError> {
        let spec = &input.spec;
        let scenarios = params.scenarios();
        let conductances = scenarios
            .iter()
            .map(|sc| failure_conductance(spec, sc))
            .collect::<Result<Vec<_>, _>>()?;
        let setups = scenarios
            .iter()
            .map(|sc| leak_setup(spec, sc))
            .collect::<Result<Vec<_>, _>>()?;
        // the channels every point has (a point without a leak has no leak channel)
        let first = setups[0].channels();
        let mut channels = Channels::new();
        channels.push("point", "1");
        let mut picks = vec![Vec::new(); setups.len()];
        for (name, unit) in first.iter() {
            let found: Vec<Option<Channel>> =
                setups.iter().map(|s| s.channels().find(name)).collect();
            if found.iter().all(Option::is_some) {
                channels.push(name, unit);
                for (p, c) in picks.iter_mut().zip(found) {
                    p.extend(c);
                }
            }
        }
        let mut time_history = vec![channels.find("point").expect("declared above")];
        time_history.extend(time_history_columns(&channels));
        Ok(LeakSweep {
            failure: params.failure,
            scenarios,
            conductances,
            setups,
            channels,
            picks,
            time_history,
        })
    }
}

/// The prepared failure runs, one standing car per point.
pub struct LeakSweep {
    failure: Failure,
    scenarios: Vec<LeakScenario>,
    conductances: Vec<f64>,
    setups: Vec<DqqSetup>,
    channels: Channels,
    /// Per point, the channels of its own rows that make the common row.
    picks: Vec<Vec<Channel>>,
    time_history: Vec<Channel>,
}

/// The points of a failure run.
#[derive(Clone, Debug)]
pub struct LeakOutcome {
    /// The failure.
    pub failure: Failure,
    /// One classified point per run.
    pub points: Vec<LeakPoint>,
    /// Simulated time of every run together, s.
    pub simulated_s: f64,
    /// Wall time of every integration together, s.
    pub wall_time_s: f64,
    /// Solver counters of every run together.
    pub stats: SolverStats,
}

impl Prepared for LeakSweep {
    type Outcome = LeakOutcome;

    fn channels(&self) -> &Channels {
        &self.channels
    }

    fn time_history(&self) -> Vec<Channel> {
        self.time_history.clone()
    }

    fn run(&self, sink: &mut dyn Sink) -> Result<LeakOutcome, RunFailure<LeakOutcome>> {
        let mut outcome = LeakOutcome {
            failure: self.failure,
            points: Vec::new(),
            simulated_s: 0.0,
            wall_time_s: 0.0,
            stats: SolverStats::default(),
        };
        let mut common = Vec::with_capacity(self.channels.len());
        for (k, setup) in self.setups.iter().enumerate() {
            let (mut times, mut samples) = (Vec::new(), Vec::new());
            let mut reached = 0.0;
            let picks = &self.picks[k];
            let result = setup.run(&mut |t: f64, row: &[f64]| {
                reached = t;
                times.push(t);
                samples.push(row.to_vec());
                common.clear();
                common.push(k as f64);
                common.extend(picks.iter().map(|c| c.of(row)));
                sink.sample(t, &common)
            });
            let mut run: DqqRun = match result {
                Ok(r) => r,
                Err(e) => {
                    outcome.simulated_s += reached;
                    return Err(RunFailure::with_partial(e, outcome));
                }
            };
            run.times = times;
            run.samples = samples;
            outcome.simulated_s += run.t_end_s;
            outcome.wall_time_s += run.wall_time_s;
            add_stats(&mut outcome.stats, &run.stats);
            match classify(&self.scenarios[k], self.conductances[k], run) {
                Ok(p) => outcome.points.push(p),
                Err(e) => return Err(RunFailure::with_partial(e, outcome)),
            }
        }
        Ok(outcome)
    }
}

impl Outcome for LeakOutcome {
    fn summary(&self) -> Summary {
        let mut s = Summary::new();
        s.set("failure", self.failure.name());
        if let [p] = self.points.as_slice() {
            for (k, v) in point_metrics(p) {
                s.set(&k, v);
            }
        }
        let list: Vec<Value> = self
            .points
            .iter()
            .map(|p| Value::Object(point_metrics(p).into_iter().collect()))
            .collect();
        s.set("points", Value::List(list));
        let balance = self
            .points
            .iter()
            .map(|p| p.run.air_balance_error_kg().abs())
            .fold(0.0, f64::max);
        s.set("air_balance_error_kg", balance);
        s.set(
            "real_time_factor",
            self.simulated_s / self.wall_time_s.max(1e-9),
        );
        s.set_solver(totals(&self.stats, self.simulated_s));
        s
    }

    fn artefacts(&self) -> Vec<Artefact> {
        let columns = [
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
        let rows = self
            .points
            .iter()
            .map(|p| {
                let mut row: Vec<TableCell> = [
                    p.sonic_conductance,
                    p.equivalent_diameter_m,
                    p.unloading,
                    p.unloading_max,
                    p.oscillation,
                    p.bumpstop_force_n,
                    p.differential_flow_kg_per_s,
                    p.leak_flow_kg_per_s,
                    p.levelling_flow_kg_per_s,
                    p.drift,
                ]
                .into_iter()
                .map(TableCell::from)
                .collect();
                row.push(p.regime.zone().into());
                row.push(p.regime.name().into());
                row
            })
            .collect();
        let xs: Vec<f64> = self.points.iter().map(|p| p.sonic_conductance).collect();
        let ys: Vec<f64> = self.points.iter().map(|p| p.unloading).collect();
        vec![
            Artefact::Table(Table {
                file: "leak_points.csv".into(),
                columns: columns
                    .iter()
                    .map(|(n, u)| (n.to_string(), u.to_string()))
                    .collect(),
                rows,
            }),
            Artefact::Plot(Plot {
                file: "unloading.svg".into(),
                chart: Chart::new(
                    "Front-right wheel unloading against leak size (thesis Fig. 4.20)",
                    "sonic conductance C [m³/(s·Pa)]",
                    "unloading (Q₀ − Q)/Q₀ [-]",
                    vec![ChartSeries::points("steady unloading", xs, ys)],
                    Axes {
                        x_log: true,
                        y_log: false,
                    },
                ),
            }),
        ]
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
