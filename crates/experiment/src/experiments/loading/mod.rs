//! `loading`: loading and unloading in station (thesis §4.2.3; results §4.3.2, Fig. 4.13–4.14,
//! Table 4.4). The passenger load and the run are in [`passenger_load`]; this file is the
//! experiment: parameters, time-history columns, the bellows plot and the summary.

pub mod passenger_load;

use crate::contract::{
    Channel, ChannelPlot, Channels, Experiment, ExperimentError, Failure, Outcome, Prepared, Sink,
    VehicleInput,
};
use crate::parameters;
use crate::params::{ParamDefault, ParameterSpec, known};
use crate::solver::totals;
use passenger_load::{LoadingRun, LoadingScenario, LoadingSetup};
use pneumetro_output::Summary;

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

parameters! {
    /// Parameters of the loading/unloading in station (SI).
    pub struct LoadingParams {
        /// h_eq of every chamber, W/K.
        pub heat_transfer_w_per_k: f64 =
            known::HEAT_TRANSFER_W_PER_K.with_default(ParamDefault::Number(10.0)),
        /// End of the run, s.
        pub t_end_s: f64 = known::T_END_S.with_default(ParamDefault::Number(180.0)),
        /// Interval between samples, s.
        pub log_interval_s: f64 = known::LOG_INTERVAL_S.with_default(ParamDefault::Number(0.1)),
        /// Relative tolerance of the integrator.
        pub rtol: f64 = known::RTOL.with_default(ParamDefault::Number(1e-6)),
        /// Mass of one passenger, kg.
        pub passenger_mass_kg: f64 = PASSENGER_MASS,
        /// Standing floor area, m².
        pub standing_area_m2: f64 = STANDING_AREA,
        /// Passengers per m² after the ingress.
        pub ingress_density_per_m2: f64 = INGRESS,
        /// Passengers per m² leaving in the station.
        pub exit_density_per_m2: f64 = EXIT,
    }
}

impl LoadingParams {
    /// The loading test these parameters describe.
    pub fn scenario(&self) -> LoadingScenario {
        let mut sc = LoadingScenario {
            heat_transfer_w_per_k: Some(self.heat_transfer_w_per_k),
            t_end_s: self.t_end_s,
            output_interval_s: self.log_interval_s,
            passenger_mass_kg: self.passenger_mass_kg,
            standing_area_m2: self.standing_area_m2,
            ingress_density_per_m2: self.ingress_density_per_m2,
            exit_density_per_m2: self.exit_density_per_m2,
            ..Default::default()
        };
        sc.solver.rtol = self.rtol;
        sc
    }
}

/// The loading/unloading in station.
pub struct Loading;

impl Experiment for Loading {
    type Input = VehicleInput;
    type Params = LoadingParams;
    type Prepared = LoadingSetup;
    type Outcome = LoadingRun;
    const NAME: &'static str = "loading";
    const DESCRIPTION: &'static str = "loading and unloading in station (thesis §4.2.3): passenger load on the carbody of a car standing on fixed wheelsets, levelling valves re-levelling";
    const TITLE: &'static str = "loading in station";

    fn prepare(
        &self,
        input: &VehicleInput,
        params: &LoadingParams,
    ) -> Result<LoadingSetup, ExperimentError> {
        LoadingSetup::new(&input.spec, &params.scenario())
    }
}

impl Prepared for LoadingSetup {
    type Outcome = LoadingRun;

    fn channels(&self) -> &Channels {
        LoadingSetup::channels(self)
    }

    /// The quantities of Fig. 4.13–4.14 and Table 4.4.
    fn time_history(&self) -> Vec<Channel> {
        LoadingSetup::channels(self).filter(|n| {
            n.starts_with("load.")
                || n.ends_with(".z_m")
                || n.ends_with(".lever_m")
                || (n.ends_with(".pressure_pa") && !n.contains("cell"))
                || n.starts_with("bumpstop")
                || n.starts_with("air.")
                || (n.starts_with("levelling_valve") && n.ends_with("mass_flow_kg_per_s"))
                || n.ends_with("supplied_kg")
        })
    }

    fn plots(&self) -> Vec<ChannelPlot> {
        let channels = LoadingSetup::channels(self);
        let series = channels
            .filter(|n| n.ends_with(".z_m") && !n.starts_with("carbody"))
            .into_iter()
            .map(|c| (channels.name(c).trim_end_matches(".z_m").to_string(), c))
            .collect();
        vec![ChannelPlot::new(
            "bellows_displacement.svg",
            "Bellows displacement (thesis Fig. 4.13–4.14)",
            "z [m]",
            series,
        )]
    }

    fn run(&self, sink: &mut dyn Sink) -> Result<LoadingRun, Failure<LoadingRun>> {
        Ok(LoadingSetup::run(self, sink)?)
    }
}

impl Outcome for LoadingRun {
    fn summary(&self) -> Summary {
        let mut s = Summary::new();
        s.set("air_injected_kg", self.air_injected_kg);
        s.set("air_exhausted_kg", self.air_exhausted_kg);
        s.set(
            "air_balance_error_kg",
            (self.air_stored_kg[1] - self.air_stored_kg[0])
                - (self.air_injected_kg - self.air_exhausted_kg),
        );
        s.set(
            "bellows_displacement_min_m",
            self.bellows_displacement_min_m,
        );
        s.set(
            "bellows_displacement_max_m",
            self.bellows_displacement_max_m,
        );
        s.set("bumpstop_force_max_n", self.bumpstop_force_max_n);
        for (name, p) in &self.equilibrium.parameters {
            s.set(&format!("equilibrium.{name}"), *p);
        }
        s.set_solver(totals(&self.stats, self.t_end_s));
        s
    }
}
