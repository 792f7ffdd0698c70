//! Failure modes of the standing car (thesis §4.3.5, Figs. 4.20–4.21; UIC 518 failure cases).
//!
//! The car stands on level rails and one failure of the front-right air spring is applied from
//! t = 0 ([`Failure`]); the wheel loads, bellows pressures and valve flows are measured over a
//! final window once the car has settled.
//!
//! Simple leakage ([`Failure::Leak`], Fig. 4.20): an ISO 6358 orifice (Eq. 2.36) of sonic
//! conductance C connects the front-right bellows to the atmosphere. Each point is tagged with
//! the regime it ends in, the zones A–D of Fig. 4.21, by these criteria on the final window
//! (tested in this order; [`classify`]):
//! - D, `differential_valve_open`: the mean flow of the bogie's differential valve exceeds
//!   [`DIFFERENTIAL_FLOW_THRESHOLD_KG_PER_S`] — the left–right pressure difference has passed
//!   its set point and air goes from the left to the leaking right side;
//! - C, `on_bumpstop`: the leaking spring's bumpstop (emergency spring) carries more than
//!   [`CONTACT_FORCE_N`] in every sample and the load is not oscillating (below) — resting on
//!   it, oscillations vanished;
//! - B, `oscillating`: a sustained oscillation — the reported wheel load, less its straight-line
//!   trend over the window (the slow settling), varies by [`OSCILLATION_THRESHOLD`] of Q₀ or
//!   more peak to peak, and by at least half as much in the second half of the window as in
//!   the first (a decaying transient does not count) — or the bumpstop is touched in some
//!   samples only: roll oscillations, intermittent bumpstop contact;
//! - A, `valve_compensating`: none of these, a steady state in which the levelling valve
//!   admits what the leak loses (its mean flow is reported with the leak flow).
//!
//! The two other failure cases named in §4.3.5 (the thesis shows no figure for them):
//! - [`Failure::ValveStuckAdmission`]: the front-right levelling valve is stuck in its
//!   admission position: its supply port stays at full opening whatever the lever and its
//!   exhaust port stays closed (an ISO 6358 orifice of the valve's full conductance from its
//!   source to the bellows replaces it);
//! - [`Failure::DeflatedBellows`]: the front-right bellows is burst: an orifice of
//!   [`DEFLATED_CONDUCTANCE`] (25 mm equivalent diameter) to the atmosphere keeps it at
//!   atmospheric pressure while its levelling valve keeps feeding it, so the car rests on the
//!   emergency spring (the bumpstop element) of that corner.

use crate::contract::{Choice, ExperimentError};
use crate::experiments::dqq::standing_car::{DqqRun, DqqScenario, DqqSetup};
use pneumetro_vehicle::VehicleError;
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::spec::CircuitEdits;

/// Regime a leak point settles in (Fig. 4.21).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LeakRegime {
    /// No leak (C = 0).
    NoLeak,
    /// Zone A: the levelling valve compensates the leak.
    ValveCompensating,
    /// Zone B: sustained oscillations, bumpstop touched intermittently.
    Oscillating,
    /// Zone C: the air spring rests on its bumpstop.
    OnBumpstop,
    /// Zone D: the differential-pressure valve of the bogie is open.
    DifferentialValveOpen,
}

impl LeakRegime {
    /// Name used in summaries.
    pub fn name(self) -> &'static str {
        match self {
            LeakRegime::NoLeak => "no_leak",
            LeakRegime::ValveCompensating => "valve_compensating",
            LeakRegime::Oscillating => "oscillating",
            LeakRegime::OnBumpstop => "on_bumpstop",
            LeakRegime::DifferentialValveOpen => "differential_valve_open",
        }
    }
    /// Zone letter of Fig. 4.20–4.21 (`-` without a leak).
    pub fn zone(self) -> &'static str {
        match self {
            LeakRegime::NoLeak => "-",
            LeakRegime::ValveCompensating => "A",
            LeakRegime::Oscillating => "B",
            LeakRegime::OnBumpstop => "C",
            LeakRegime::DifferentialValveOpen => "D",
        }
    }
}

crate::choice! {
    /// The failure applied to the front-right air spring.
    pub enum Failure {
        /// Simple leakage of sonic conductance [`LeakScenario::conductance_m3_per_s_pa`]
        /// (Fig. 4.20).
        Leak = "leak",
        /// Levelling valve stuck in admission (supply port fully open, exhaust closed).
        ValveStuckAdmission = "valve_stuck_admission",
        /// Burst bellows at atmospheric pressure, the corner on its emergency spring.
        DeflatedBellows = "deflated_bellows",
    }
}

/// Sonic conductance of the burst bellows' hole, m³/(s·Pa): 25 mm equivalent diameter by
/// Eq. 2.37, 250 times the levelling valve's full opening (4e-9), so that the valve's
/// 4.3 g/s raise the bellows pressure by some 20 Pa only: the bellows stays at atmospheric
/// pressure.
pub const DEFLATED_CONDUCTANCE: f64 = 1e-6;

/// Differential-valve flow above which zone D is declared, kg/s: 1 % of the 5 g/s point of the
/// reference circuit's flow table (vehicles/circuits/metro_four_point.toml).
pub const DIFFERENTIAL_FLOW_THRESHOLD_KG_PER_S: f64 = 5e-5;
/// Bumpstop force above which the spring is in contact with it, N.
pub const CONTACT_FORCE_N: f64 = 1.0;
/// Peak-to-peak variation of the reported wheel load, over Q₀, above which the final window
/// is oscillating.
pub const OSCILLATION_THRESHOLD: f64 = 0.01;
/// Safety-valve flow above which the safety valve is acting, kg/s (0.1 % of its choked flow
/// of about 0.1 kg/s at 4 bar).
pub const SAFETY_FLOW_THRESHOLD_KG_PER_S: f64 = 1e-4;

/// Parameters of one failure run (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct LeakScenario {
    /// The standing car (rig height 0; its circuit edits are kept and the failure is added).
    pub car: DqqScenario,
    /// The failure.
    pub failure: Failure,
    /// Failing chamber (thesis: the front-right bellows).
    pub chamber: String,
    /// Wheel whose unloading is reported (the front-right wheel of the leading wheelset).
    pub wheel: String,
    /// Bumpstop (emergency spring) of the failing air spring.
    pub bumpstop: String,
    /// Differential valve of the failing bogie.
    pub differential_valve: String,
    /// ISO 6358 sonic conductance of the leak ([`Failure::Leak`]), m³/(s·Pa).
    pub conductance_m3_per_s_pa: f64,
    /// Length of the final window over which the steady state is measured, s.
    pub window_s: f64,
}

/// The leak sizes of the default sweep, m³/(s·Pa), from a pin hole (C = 5e-10, 0.56 mm
/// equivalent diameter by Eq. 2.37) to an 8 mm hole (1e-7, the orifice of thesis Fig. 2.21).
/// The levelling valve fully open passes 4.3 g/s from the 8 bar gauge supply (C = 4e-9); the
/// leak loses as much from a bellows at 4 bar (abs.) at C ≈ 9e-9, so zone A ends there; the
/// spring then rests on its bumpstop (zone C) until the right tank pressure is 2.25 bar under
/// the left one and the differential valve opens (zone D, from C ≈ 3e-8 on our circuit).
pub const DEFAULT_CONDUCTANCES: [f64; 12] = [
    5e-10, 1e-9, 2e-9, 4e-9, 6e-9, 8e-9, 1e-8, 1.5e-8, 2e-8, 3e-8, 5e-8, 1e-7,
];

impl Default for LeakScenario {
    fn default() -> Self {
        Self {
            car: DqqScenario {
                rig_height_m: 0.0,
                t_end_s: 120.0,
                output_interval_s: 0.1,
                ..Default::default()
            },
            failure: Failure::Leak,
            chamber: "front_right".into(),
            wheel: "wheelset_front_1.right".into(),
            bumpstop: "bumpstop_front_right".into(),
            differential_valve: "differential_valve_front".into(),
            conductance_m3_per_s_pa: 1e-9,
            window_s: 20.0,
        }
    }
}

/// Mean over the final window of one named quantity.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedValue {
    /// Name (wheel, chamber or valve).
    pub name: String,
    /// Value (unit in the field that holds it).
    pub value: f64,
}

/// What one failure run settled to (means over the final window unless said otherwise).
#[derive(Clone, Debug)]
pub struct LeakPoint {
    /// The failure.
    pub failure: Failure,
    /// Sonic conductance of the leak (the hole of a deflated bellows, the stuck valve's full
    /// opening), m³/(s·Pa).
    pub sonic_conductance: f64,
    /// Equivalent orifice diameter by thesis Eq. 2.37 ([`equivalent_diameter_m`]), m.
    pub equivalent_diameter_m: f64,
    /// Unloading of the reported wheel, (Q₀ − Q̄)/Q₀.
    pub unloading: f64,
    /// Largest unloading in the window.
    pub unloading_max: f64,
    /// Regime of the final window (criteria of the module documentation).
    pub regime: LeakRegime,
    /// Unloading (Q₀ − Q̄)/Q₀ of every wheel (negative: the wheel is loaded more).
    pub wheel_unloading: Vec<NamedValue>,
    /// Absolute pressure of every air spring's bellows, Pa.
    pub bellows_pressure_pa: Vec<NamedValue>,
    /// Air-spring deflection of every air spring (negative: crushed), m.
    pub air_spring_z_m: Vec<NamedValue>,
    /// Mean flow of the failure's orifice (leak, hole or stuck admission), kg/s.
    pub leak_flow_kg_per_s: f64,
    /// Mean supply flow of the failing chamber's levelling valve, kg/s.
    pub levelling_flow_kg_per_s: f64,
    /// Mean flow of every safety valve, kg/s.
    pub safety_flow_kg_per_s: Vec<NamedValue>,
    /// Mean flow magnitude of every differential valve, kg/s.
    pub differential_flow_per_valve_kg_per_s: Vec<NamedValue>,
    /// Mean bumpstop force of the failing spring, N.
    pub bumpstop_force_n: f64,
    /// Mean differential-valve flow magnitude of the failing bogie, kg/s.
    pub differential_flow_kg_per_s: f64,
    /// Peak-to-peak of the reported wheel's load less its straight-line trend in the window,
    /// divided by Q₀.
    pub oscillation: f64,
    /// Whether that oscillation is sustained (the second half of the window oscillates by at
    /// least half the first half's peak to peak).
    pub oscillation_sustained: bool,
    /// Change of the reported wheel's load across the window, divided by Q₀ (how far from
    /// settled the run still is).
    pub drift: f64,
    /// Carbody roll angle, rad.
    pub roll_rad: f64,
    /// The run (with its samples).
    pub run: DqqRun,
}

/// A multi-line account of the point: regime, unloading of every wheel, bellows pressures and
/// deflections, valve and failure-orifice flows.
impl std::fmt::Display for LeakPoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "{}: FR unloading {:+.4}, regime {}, drift {:+.4}, roll {:+.5} rad",
            self.failure.name(),
            self.unloading,
            self.regime.name(),
            self.drift,
            self.roll_rad
        )?;
        for w in &self.wheel_unloading {
            writeln!(f, "  unloading {:26} {:+.4}", w.name, w.value)?;
        }
        for (b, z) in self.bellows_pressure_pa.iter().zip(&self.air_spring_z_m) {
            writeln!(
                f,
                "  bellows {:12} {:7.3} bar (abs.)   z {:+7.2} mm",
                b.name,
                b.value * 1e-5,
                z.value * 1e3
            )?;
        }
        for v in self
            .safety_flow_kg_per_s
            .iter()
            .chain(&self.differential_flow_per_valve_kg_per_s)
        {
            writeln!(f, "  {:28} {:8.4} g/s", v.name, v.value * 1e3)?;
        }
        write!(
            f,
            "  failure orifice {:.4} g/s, levelling valve {:.4} g/s, bumpstop {:.0} N; safety valve acts: {}, differential valve acts: {}, air injected {:.4} kg",
            self.leak_flow_kg_per_s * 1e3,
            self.levelling_flow_kg_per_s * 1e3,
            self.bumpstop_force_n,
            self.safety_valve_acts(),
            self.differential_valve_acts(),
            self.run.air_injected_kg
        )
    }
}

impl LeakPoint {
    /// Whether any safety valve exhausts more than [`SAFETY_FLOW_THRESHOLD_KG_PER_S`].
    pub fn safety_valve_acts(&self) -> bool {
        self.safety_flow_kg_per_s
            .iter()
            .any(|v| v.value > SAFETY_FLOW_THRESHOLD_KG_PER_S)
    }
    /// Whether any differential valve passes more than
    /// [`DIFFERENTIAL_FLOW_THRESHOLD_KG_PER_S`].
    pub fn differential_valve_acts(&self) -> bool {
        self.differential_flow_per_valve_kg_per_s
            .iter()
            .any(|v| v.value > DIFFERENTIAL_FLOW_THRESHOLD_KG_PER_S)
    }
    /// The value named `name` in `list`.
    pub fn get(list: &[NamedValue], name: &str) -> Option<f64> {
        list.iter().find(|v| v.name == name).map(|v| v.value)
    }
}

/// Equivalent diameter of the orifice of sonic conductance `c` (m³/(s·Pa)), thesis Eq. 2.37:
/// A = C ρ_ref √(s R T_ref) with s = 1/(1 − b), b = 0.53 (the leak's critical ratio),
/// ρ_ref = 1.185 kg/m³, T_ref = 293.15 K (ISO 8778), and A = π d²/4.
pub fn equivalent_diameter_m(c: f64) -> f64 {
    let (b, rho_ref, r, t_ref): (f64, f64, f64, f64) = (0.53, 1.185, 287.05, 293.15);
    let area = c.max(0.0) * rho_ref * (r * t_ref / (1.0 - b)).sqrt();
    (4.0 * area / std::f64::consts::PI).sqrt()
}

/// Runs one failure case.
pub fn run_leak(spec: &VehicleSpec, sc: &LeakScenario) -> Result<LeakPoint, ExperimentError> {
    let setup = leak_setup(spec, sc)?;
    let mut times = Vec::new();
    let mut samples = Vec::new();
    let mut run = setup.run(&mut |t: f64, row: &[f64]| {
        times.push(t);
        samples.push(row.to_vec());
        Ok(())
    })?;
    run.times = times;
    run.samples = samples;
    classify(sc, failure_conductance(spec, sc)?, run)
}

/// The prepared standing car with the failure of `sc`.
pub fn leak_setup(spec: &VehicleSpec, sc: &LeakScenario) -> Result<DqqSetup, ExperimentError> {
    if !(sc.window_s.is_finite() && sc.window_s > 0.0 && sc.window_s < sc.car.t_end_s) {
        return Err(ExperimentError::Parameter(format!(
            "window_s = {} must be in (0, t_end_s = {})",
            sc.window_s, sc.car.t_end_s
        )));
    }
    let c = sc.conductance_m3_per_s_pa;
    if sc.failure == Failure::Leak && !(c.is_finite() && c >= 0.0) {
        return Err(ExperimentError::Parameter(format!(
            "leak sonic conductance {c} m³/(s·Pa) must be finite and ≥ 0"
        )));
    }
    let edited = failure_spec(spec, sc)?;
    let mut car = sc.car.clone();
    car.rig_height_m = 0.0;
    car.circuit = CircuitEdits::default();
    DqqSetup::new(&edited, &car)
}

/// The vehicle with the scenario's circuit edits and the failure of `sc` in its circuit
/// (an inline circuit table).
pub fn failure_spec(spec: &VehicleSpec, sc: &LeakScenario) -> Result<VehicleSpec, ExperimentError> {
    let base = sc.car.circuit.apply(spec)?;
    let file = base.file.as_str();
    let mut table = base.circuit_table()?;
    let invalid =
        |item: &str, msg: String| ExperimentError::Vehicle(VehicleError::invalid(file, item, msg));
    let mut orifice = toml::Table::new();
    orifice.insert("chamber".into(), sc.chamber.clone().into());
    match sc.failure {
        Failure::Leak => {
            if sc.conductance_m3_per_s_pa == 0.0 {
                return Ok(base.with_inline_circuit(table));
            }
            orifice.insert("name".into(), format!("leak_{}", sc.chamber).into());
            orifice.insert(
                "conductance_m3_per_s_pa".into(),
                sc.conductance_m3_per_s_pa.into(),
            );
        }
        Failure::DeflatedBellows => {
            orifice.insert("name".into(), format!("leak_{}", sc.chamber).into());
            orifice.insert(
                "conductance_m3_per_s_pa".into(),
                DEFLATED_CONDUCTANCE.into(),
            );
        }
        Failure::ValveStuckAdmission => {
            let valves = match table.get_mut("levelling_valve") {
                Some(toml::Value::Array(a)) => a,
                _ => {
                    return Err(invalid(
                        "pneumatic circuit, levelling_valve",
                        format!(
                            "a stuck levelling valve needs a levelling valve on `{}`",
                            sc.chamber
                        ),
                    ));
                }
            };
            let k = valves
                .iter()
                .position(|v| v.get("chamber").and_then(|c| c.as_str()) == Some(&sc.chamber))
                .ok_or_else(|| {
                    invalid(
                        "pneumatic circuit, levelling_valve",
                        format!("no levelling valve on chamber `{}`", sc.chamber),
                    )
                })?;
            let valve = valves.remove(k);
            let name = valve
                .get("name")
                .and_then(|v| v.as_str())
                .unwrap_or("valve");
            let source = valve
                .get("source")
                .and_then(|v| v.as_str())
                .ok_or_else(|| invalid("levelling_valve", format!("`{name}` has no source")))?;
            let full = full_conductance(&valve).ok_or_else(|| {
                invalid(
                    "levelling_valve",
                    format!("`{name}` has no conductance_m3_per_s_pa nor conductance_table"),
                )
            })?;
            orifice.insert("name".into(), format!("stuck_admission_{name}").into());
            orifice.insert("to".into(), source.into());
            orifice.insert("conductance_m3_per_s_pa".into(), full.into());
            if let Some(b) = valve.get("critical_ratio") {
                orifice.insert("critical_ratio".into(), b.clone());
            }
        }
    }
    let list = table
        .entry("leak")
        .or_insert_with(|| toml::Value::Array(Vec::new()));
    match list {
        toml::Value::Array(a) => a.push(toml::Value::Table(orifice)),
        _ => {
            return Err(invalid(
                "pneumatic circuit, field leak",
                "must be an array of tables".into(),
            ));
        }
    }
    Ok(base.with_inline_circuit(table))
}

/// Largest sonic conductance of a levelling valve's table (its full opening), m³/(s·Pa).
fn full_conductance(valve: &toml::Value) -> Option<f64> {
    let num = |v: &toml::Value| v.as_float().or_else(|| v.as_integer().map(|i| i as f64));
    if let Some(c) = valve.get("conductance_m3_per_s_pa").and_then(num) {
        return Some(c);
    }
    let table = valve.get("conductance_table")?;
    table
        .as_table()?
        .values()
        .filter_map(|v| v.as_array())
        .filter(|a| a.iter().all(|x| num(x).is_some_and(|x| x >= 0.0)))
        .map(|a| a.iter().filter_map(num).fold(0.0, f64::max))
        .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))))
}

/// Sonic conductance of the failure's orifice in the circuit of `spec` (the leak, the burst
/// bellows' hole or the stuck valve's full opening), m³/(s·Pa).
pub fn failure_conductance(spec: &VehicleSpec, sc: &LeakScenario) -> Result<f64, ExperimentError> {
    Ok(match sc.failure {
        Failure::Leak => sc.conductance_m3_per_s_pa,
        Failure::DeflatedBellows => DEFLATED_CONDUCTANCE,
        Failure::ValveStuckAdmission => {
            let edited = failure_spec(spec, sc)?;
            edited
                .pneumatic
                .as_ref()
                .and_then(|p| p.circuit.as_ref())
                .and_then(|t| t.get("leak"))
                .and_then(|l| l.as_array())
                .and_then(|a| {
                    a.iter().find(|v| {
                        v.get("name")
                            .and_then(|n| n.as_str())
                            .is_some_and(|n| n.starts_with("stuck_admission_"))
                    })
                })
                .and_then(full_conductance)
                .unwrap_or(f64::NAN)
        }
    })
}

/// Measures the final window of a run of `sc` (samples kept) and tags its regime;
/// `conductance_m3_per_s_pa` is that of the failure's orifice ([`failure_conductance`]).
pub fn classify(
    sc: &LeakScenario,
    conductance_m3_per_s_pa: f64,
    run: DqqRun,
) -> Result<LeakPoint, ExperimentError> {
    let col = |name: &str| {
        run.channel(name)
            .ok_or_else(|| ExperimentError::Parameter(format!("no channel `{name}` in the run")))
    };
    let q = col(&format!("{}.q_n", sc.wheel))?;
    let bump = col(&format!("{}.force_n", sc.bumpstop))?;
    let wheel_k = run
        .wheels
        .iter()
        .position(|w| *w == sc.wheel)
        .ok_or_else(|| ExperimentError::Parameter(format!("no wheel `{}`", sc.wheel)))?;
    let q0 = run.q0_n[wheel_k];
    let flows = |prefix: &str, suffix: &str| -> Vec<usize> {
        run.channels
            .iter()
            .enumerate()
            .filter(|(_, n)| n.starts_with(prefix) && n.ends_with(suffix))
            .map(|(i, _)| i)
            .collect()
    };
    let diff = flows(
        &format!("{}.", sc.differential_valve),
        ".mass_flow_kg_per_s",
    );
    let failure_prefix = match sc.failure {
        Failure::ValveStuckAdmission => "stuck_admission_".to_string(),
        _ => format!("leak_{}.", sc.chamber),
    };
    let leak_col = flows(&failure_prefix, ".mass_flow_kg_per_s")
        .first()
        .copied();
    let t0 = run.t_end_s - sc.window_s;
    let window: Vec<&Vec<f64>> = run
        .times
        .iter()
        .zip(&run.samples)
        .filter(|(t, _)| **t >= t0 - 1e-9)
        .map(|(_, r)| r)
        .collect();
    if window.is_empty() {
        return Err(ExperimentError::Parameter(format!(
            "no sample in the final window of {} s",
            sc.window_s
        )));
    }
    let n = window.len() as f64;
    let mean_of = |c: usize| window.iter().map(|r| r[c]).sum::<f64>() / n;
    let abs_mean_of = |cs: &[usize]| {
        window
            .iter()
            .map(|r| cs.iter().map(|&i| r[i].abs()).sum::<f64>())
            .sum::<f64>()
            / n
    };
    let q_mean = mean_of(q);
    let q_min = window.iter().map(|r| r[q]).fold(f64::INFINITY, f64::min);
    // bumpstop force: compressive contact force, of either sign convention
    let bump_abs: Vec<f64> = window.iter().map(|r| r[bump].abs()).collect();
    let bump_mean = bump_abs.iter().sum::<f64>() / n;
    let touching = bump_abs.iter().filter(|f| **f > CONTACT_FORCE_N).count();
    let diff_flow = abs_mean_of(&diff);
    let leak_flow = leak_col.map(|c| abs_mean_of(&[c])).unwrap_or(0.0);
    let levelling_flow = flows(
        &format!("levelling_valve_{}.supply", sc.chamber),
        ".mass_flow_kg_per_s",
    )
    .first()
    .map(|&c| mean_of(c))
    .unwrap_or(0.0);
    let times: Vec<f64> = run
        .times
        .iter()
        .copied()
        .filter(|t| *t >= t0 - 1e-9)
        .collect();
    let loads: Vec<f64> = window.iter().map(|r| r[q]).collect();
    let (oscillation, first, second) = detrended_peak_to_peak(&times, &loads);
    let oscillation = oscillation / q0;
    let sustained = oscillation >= OSCILLATION_THRESHOLD && second >= 0.5 * first;
    let drift = (window[window.len() - 1][q] - window[0][q]) / q0;
    let failing = sc.failure != Failure::Leak || sc.conductance_m3_per_s_pa > 0.0;
    let regime = if !failing {
        LeakRegime::NoLeak
    } else if diff_flow > DIFFERENTIAL_FLOW_THRESHOLD_KG_PER_S {
        LeakRegime::DifferentialValveOpen
    } else if touching == window.len() && !sustained {
        LeakRegime::OnBumpstop
    } else if touching > 0 || sustained {
        LeakRegime::Oscillating
    } else {
        LeakRegime::ValveCompensating
    };
    let wheel_unloading = run
        .wheels
        .iter()
        .zip(&run.q0_n)
        .filter_map(|(w, &q0w)| {
            run.channel(&format!("{w}.q_n")).map(|c| NamedValue {
                name: w.clone(),
                value: 1.0 - mean_of(c) / q0w,
            })
        })
        .collect();
    let springs: Vec<String> = run
        .channels
        .iter()
        .filter_map(|n| n.strip_suffix(".z_m"))
        .filter(|n| *n != "carbody")
        .map(str::to_string)
        .collect();
    let per_spring = |suffix: &str| -> Vec<NamedValue> {
        springs
            .iter()
            .filter_map(|s| {
                run.channel(&format!("{s}{suffix}")).map(|c| NamedValue {
                    name: s.clone(),
                    value: mean_of(c),
                })
            })
            .collect()
    };
    let per_valve = |prefix: &str, suffix: &str, group: bool| -> Vec<NamedValue> {
        let mut out: Vec<NamedValue> = Vec::new();
        for c in flows(prefix, suffix) {
            let full = &run.channels[c];
            let name = if group {
                full.split('.').next().unwrap_or(full).to_string()
            } else {
                full.trim_end_matches(suffix).to_string()
            };
            let v = abs_mean_of(&[c]);
            match out.iter_mut().find(|o| o.name == name) {
                Some(o) => o.value += v,
                None => out.push(NamedValue { name, value: v }),
            }
        }
        out
    };
    let roll = run
        .channel("carbody.roll_rad")
        .map(mean_of)
        .unwrap_or(f64::NAN);
    let c = conductance_m3_per_s_pa;
    Ok(LeakPoint {
        failure: sc.failure,
        sonic_conductance: c,
        equivalent_diameter_m: equivalent_diameter_m(c),
        unloading: 1.0 - q_mean / q0,
        unloading_max: 1.0 - q_min / q0,
        regime,
        wheel_unloading,
        bellows_pressure_pa: per_spring(".pressure_pa"),
        air_spring_z_m: per_spring(".z_m"),
        leak_flow_kg_per_s: leak_flow,
        levelling_flow_kg_per_s: levelling_flow,
        safety_flow_kg_per_s: per_valve("safety_valve_", ".mass_flow_kg_per_s", false),
        differential_flow_per_valve_kg_per_s: per_valve(
            "differential_valve_",
            ".mass_flow_kg_per_s",
            true,
        ),
        bumpstop_force_n: bump_mean,
        differential_flow_kg_per_s: diff_flow,
        oscillation,
        oscillation_sustained: sustained,
        drift,
        roll_rad: roll,
        run,
    })
}

/// Peak to peak of `y(t)` less its least-squares straight line, over the whole series and over
/// its first and second halves (in the unit of `y`).
fn detrended_peak_to_peak(t: &[f64], y: &[f64]) -> (f64, f64, f64) {
    let n = t.len().min(y.len());
    if n < 2 {
        return (0.0, 0.0, 0.0);
    }
    let nf = n as f64;
    let (tm, ym) = (
        t[..n].iter().sum::<f64>() / nf,
        y[..n].iter().sum::<f64>() / nf,
    );
    let (mut stt, mut sty) = (0.0, 0.0);
    for k in 0..n {
        stt += (t[k] - tm) * (t[k] - tm);
        sty += (t[k] - tm) * (y[k] - ym);
    }
    let slope = if stt > 0.0 { sty / stt } else { 0.0 };
    let r: Vec<f64> = (0..n).map(|k| y[k] - ym - slope * (t[k] - tm)).collect();
    let p2p = |s: &[f64]| {
        s.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            - s.iter().copied().fold(f64::INFINITY, f64::min)
    };
    (p2p(&r), p2p(&r[..n / 2]), p2p(&r[n / 2..]))
}

#[cfg(test)]
mod tests {
    use super::detrended_peak_to_peak;

    #[test]
    fn the_trend_is_removed_and_a_decaying_oscillation_is_told_from_a_sustained_one() {
        let t: Vec<f64> = (0..=400).map(|k| k as f64 * 0.05).collect();
        // a ramp of 5 over the window with a cosine of amplitude 1 (period 4 s, even about the
        // window's centre so that it does not bias the fitted line): 2 peak to peak
        let y: Vec<f64> = t
            .iter()
            .map(|t| 0.25 * t + (std::f64::consts::PI * t / 2.0).cos())
            .collect();
        let (all, first, second) = detrended_peak_to_peak(&t, &y);
        assert!((all - 2.0).abs() < 0.02, "{all}");
        assert!((first - second).abs() < 0.02, "{first} {second}");
        // a pure ramp does not oscillate
        let ramp: Vec<f64> = t.iter().map(|t| 3.0 * t).collect();
        assert!(detrended_peak_to_peak(&t, &ramp).0 < 1e-9);
        // decaying by e^(−t/3): the second half oscillates far less than the first
        let d: Vec<f64> = t
            .iter()
            .map(|t| (-t / 3.0).exp() * (std::f64::consts::PI * t / 2.0).sin())
            .collect();
        let (_, first, second) = detrended_peak_to_peak(&t, &d);
        assert!(second < 0.5 * first, "{first} {second}");
    }
}
