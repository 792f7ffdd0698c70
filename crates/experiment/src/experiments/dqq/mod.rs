//! `dqq`: the ΔQ/Q twist test (thesis §4.2.1; results §4.3.4, Figs. 4.16–4.18). The standing
//! car and its integration are in [`standing_car`]; this file is the experiment: its
//! parameters, its channels in the time history and plots (`dqq.svg`, `lever.svg`) and its
//! summary (`dqq_max`, the EN 14363 limit 0.6 and the verdict, per-wheel maxima, air
//! accounting).

pub mod standing_car;

use crate::contract::{
    Channel, ChannelPlot, Channels, Choice, Experiment, ExperimentError, Failure, Outcome,
    Prepared, Sink, VehicleInput,
};
use crate::params::{ParamDefault, ParameterSpec, known};
use crate::solver::{SolverSettings, totals};
use crate::{choice, parameters};
use pneumetro_output::Summary;
use pneumetro_track::rig::RampShape;
use pneumetro_vehicle::spec::CircuitEdits;
use standing_car::{DqqRun, DqqScenario, DqqSetup, EN14363_DQQ_LIMIT};

choice! {
    /// Which valves of the vehicle's circuit stay connected (thesis Figs. 4.16–4.18).
    pub enum ValveSet {
        /// Every valve (Fig. 4.16).
        All = "all",
        /// No valve (Fig. 4.16, "without any valves").
        None = "none",
        /// The safety valves removed (Fig. 4.18).
        NoSafety = "no_safety",
        /// The differential-pressure valves removed.
        NoDifferential = "no_differential",
    }
}

impl ValveSet {
    /// The circuit edits that keep these valves.
    pub fn edits(self) -> CircuitEdits {
        match self {
            ValveSet::All => CircuitEdits::default(),
            ValveSet::None => CircuitEdits::no_valves(),
            ValveSet::NoSafety => CircuitEdits {
                safety_valves: false,
                ..Default::default()
            },
            ValveSet::NoDifferential => CircuitEdits {
                differential_valves: false,
                ..Default::default()
            },
        }
    }
}

choice! {
    /// Time shape of the rail lift.
    pub enum RigRamp {
        /// Linear (thesis Fig. 4.8b).
        Linear = "linear",
        /// Smoothstep 3τ² − 2τ³.
        Smooth = "smooth",
    }
}

impl RigRamp {
    /// The track's ramp shape.
    pub fn shape(self) -> RampShape {
        match self {
            RigRamp::Linear => RampShape::Linear,
            RigRamp::Smooth => RampShape::Smooth,
        }
    }
}

/// Which valves of the vehicle's circuit stay connected (thesis Figs. 4.16–4.18).
pub(crate) const VALVES: ParameterSpec = ParameterSpec::choice(
    "valves",
    "valves kept in the vehicle's circuit: all (Fig. 4.16), none (Fig. 4.16 'without any valves'), no_safety (Fig. 4.18 'safety valves not connected'), no_differential",
    ValveSet::NAMES,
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
    RigRamp::NAMES,
)
.with_default(ParamDefault::Text("linear"));

parameters! {
    /// Parameters of the ΔQ/Q twist test (SI).
    pub struct DqqParams {
        /// h_eq of every chamber, W/K (thesis: adiabatic, §4.3.4).
        pub heat_transfer_w_per_k: f64 =
            known::HEAT_TRANSFER_W_PER_K.with_default(ParamDefault::Number(0.0)),
        /// End of the run, s.
        pub t_end_s: f64 = known::T_END_S.with_default(ParamDefault::Number(60.0)),
        /// Interval between samples, s.
        pub log_interval_s: f64 = known::LOG_INTERVAL_S.with_default(ParamDefault::Number(0.05)),
        /// Relative tolerance of the integrator.
        pub rtol: f64 = known::RTOL.with_default(ParamDefault::Number(1e-5)),
        /// Valves kept in the circuit.
        pub valves: ValveSet = VALVES,
        /// Lift of the right rail under the front bogie, m.
        pub rig_height_m: f64 = RIG_HEIGHT,
        /// Start of the lift, s.
        pub rig_start_s: f64 = RIG_START,
        /// End of the lift, s.
        pub rig_end_s: f64 = RIG_END,
        /// Time shape of the lift.
        pub rig_ramp: RigRamp = RIG_RAMP,
        /// Absolute tolerance of the mechanical coordinates, m or rad.
        pub atol_mechanics_m: f64 = ATOL_MECHANICS,
        /// Width of the linear part of the √Δp laws, Pa (0: the circuit file's).
        pub orifice_dp_small_pa: f64 = ORIFICE_DP_SMALL,
    }
}

impl DqqParams {
    /// The standing-car test these parameters describe.
    pub fn scenario(&self) -> DqqScenario {
        let mut solver = SolverSettings::standing_car();
        solver.rtol = self.rtol;
        solver.atol_mechanics = self.atol_mechanics_m;
        solver.orifice_dp_small_pa = Some(self.orifice_dp_small_pa).filter(|&dp| dp > 0.0);
        DqqScenario {
            heat_transfer_w_per_k: Some(self.heat_transfer_w_per_k),
            t_end_s: self.t_end_s,
            output_interval_s: self.log_interval_s,
            rig_height_m: self.rig_height_m,
            rig_start_s: self.rig_start_s,
            rig_end_s: self.rig_end_s,
            ramp: self.rig_ramp.shape(),
            circuit: self.valves.edits(),
            solver,
            ..Default::default()
        }
    }
}

/// The ΔQ/Q twist test.
pub struct Dqq;

impl Experiment for Dqq {
    type Input = VehicleInput;
    type Params = DqqParams;
    type Prepared = DqqSetup;
    type Outcome = DqqRun;
    const NAME: &'static str = "dqq";
    const DESCRIPTION: &'static str = "ΔQ/Q twist test (thesis §4.2.1): stationary car on wheel/rail contact, right rail under the front bogie raised 50 mm from 5 s to 10 s; ΔQ/Q per wheel against the EN 14363 limit 0.6";
    const TITLE: &'static str = "ΔQ/Q twist test";

    fn prepare(
        &self,
        input: &VehicleInput,
        params: &DqqParams,
    ) -> Result<DqqSetup, ExperimentError> {
        DqqSetup::new(&input.spec, &params.scenario())
    }
}

/// Channels worth a CSV column: rig, wheel loads, bellows, levers, carbody, bumpstops,
/// chamber pressures, valve flows, air accounting.
pub(crate) fn time_history_columns(channels: &Channels) -> Vec<Channel> {
    channels.filter(|n| {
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
}

/// The series of the channels ending with `suffix`, named without it.
fn series(channels: &Channels, suffix: &str) -> Vec<(String, Channel)> {
    channels
        .ending_with(suffix)
        .into_iter()
        .map(|c| (channels.name(c).trim_end_matches(suffix).to_string(), c))
        .collect()
}

impl Prepared for DqqSetup {
    type Outcome = DqqRun;

    fn channels(&self) -> &Channels {
        DqqSetup::channels(self)
    }

    fn time_history(&self) -> Vec<Channel> {
        time_history_columns(DqqSetup::channels(self))
    }

    fn plots(&self) -> Vec<ChannelPlot> {
        let channels = DqqSetup::channels(self);
        vec![
            ChannelPlot::new(
                "dqq.svg",
                "ΔQ/Q per wheel, twist test (thesis Eq. 4.2, §4.3.4)",
                "ΔQ/Q [-]",
                series(channels, ".dqq"),
            )
            .with_level("EN 14363 limit", EN14363_DQQ_LIMIT)
            .with_level("EN 14363 limit", -EN14363_DQQ_LIMIT),
            ChannelPlot::new(
                "lever.svg",
                "Valve lever displacement, twist test (thesis Fig. 4.16)",
                "lever [m]",
                series(channels, ".lever_m"),
            ),
        ]
    }

    fn run(&self, sink: &mut dyn Sink) -> Result<DqqRun, Failure<DqqRun>> {
        Ok(DqqSetup::run(self, sink)?)
    }
}

impl Outcome for DqqRun {
    fn summary(&self) -> Summary {
        let mut sum = Summary::new();
        sum.set("dqq_max", self.dqq_max);
        sum.set("dqq_max_time_s", self.dqq_max_time_s);
        sum.set("dqq_limit_en14363", EN14363_DQQ_LIMIT);
        sum.set(
            "dqq_en14363",
            if self.dqq_max <= EN14363_DQQ_LIMIT {
                "pass"
            } else {
                "fail"
            },
        );
        for ((w, q0), m) in self
            .wheels
            .iter()
            .zip(&self.q0_n)
            .zip(&self.dqq_max_per_wheel)
        {
            sum.set(&format!("{w}.dqq_max"), *m);
            sum.set(&format!("{w}.q0_n"), *q0);
        }
        sum.set("air_injected_kg", self.air_injected_kg);
        sum.set("air_exhausted_kg", self.air_exhausted_kg);
        sum.set("air_balance_error_kg", self.air_balance_error_kg());
        sum.set(
            "real_time_factor",
            self.t_end_s / self.wall_time_s.max(1e-9),
        );
        sum.set_solver(totals(&self.stats, self.t_end_s));
        sum
    }
}
