//! Simple-leakage failure (thesis §4.3.5, Figs. 4.20–4.21): the car stands on level rails, an
//! ISO 6358 orifice (Eq. 2.36) of sonic conductance C connects the front-right bellows to the
//! atmosphere from t = 0, and the front-right wheel unloading is measured once the car has
//! settled. Each point is tagged with the regime it ends in, the zones A–D of Fig. 4.21:
//! - A, `valve_compensating`: the levelling valve admits what the leak loses, a steady state;
//! - B, `oscillating`: roll oscillations, the air spring touching its bumpstop intermittently;
//! - C, `on_bumpstop`: the air spring rests on its bumpstop, the oscillations have vanished;
//! - D, `differential_valve_open`: the left–right pressure difference of the bogie exceeds the
//!   differential valve's set point and air flows from the left to the leaking right side.

use crate::VehicleSpec;
use crate::dqq::{DqqError, DqqRun, DqqScenario, DqqSetup, LeakEdit};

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

/// Parameters of one leak point (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct LeakScenario {
    /// The standing car (rig height 0; its circuit edits are kept and the leak is added).
    pub car: DqqScenario,
    /// Leaking chamber (thesis: the front-right bellows).
    pub chamber: String,
    /// Wheel whose unloading is reported (the front-right wheel of the leading wheelset).
    pub wheel: String,
    /// Bumpstop of the leaking air spring.
    pub bumpstop: String,
    /// Differential valve of the leaking bogie.
    pub differential_valve: String,
    /// ISO 6358 sonic conductance of the leak, m³/(s·Pa).
    pub conductance_m3_per_s_pa: f64,
    /// Length of the final window over which the steady state is measured, s.
    pub window_s: f64,
}

/// The leak sizes of the default sweep, m³/(s·Pa): from a pin hole (C = 5e-10, 0.56 mm
/// equivalent diameter by Eq. 2.37) past the levelling valve's full conductance (4e-9, 1.6 mm)
/// to a hole of 8 mm (1e-7).
pub const DEFAULT_CONDUCTANCES: [f64; 6] = [5e-10, 2e-9, 8e-9, 2e-8, 5e-8, 1e-7];

impl Default for LeakScenario {
    fn default() -> Self {
        Self {
            car: DqqScenario {
                rig_height_m: 0.0,
                t_end_s: 120.0,
                output_interval_s: 0.1,
                ..Default::default()
            },
            chamber: "front_right".into(),
            wheel: "wheelset_front_1.right".into(),
            bumpstop: "bumpstop_front_right".into(),
            differential_valve: "differential_valve_front".into(),
            conductance_m3_per_s_pa: 1e-9,
            window_s: 20.0,
        }
    }
}

/// What one leak point settled to.
#[derive(Clone, Debug)]
pub struct LeakPoint {
    /// Sonic conductance, m³/(s·Pa).
    pub sonic_conductance: f64,
    /// Equivalent orifice diameter by thesis Eq. 2.37 ([`equivalent_diameter_m`]), m.
    pub equivalent_diameter_m: f64,
    /// Unloading of the reported wheel, (Q₀ − Q̄)/Q₀ over the final window.
    pub unloading: f64,
    /// Largest unloading in the window.
    pub unloading_max: f64,
    /// Regime of the final window.
    pub regime: LeakRegime,
    /// Mean leak mass flow in the window, kg/s.
    pub leak_flow_kg_per_s: f64,
    /// Mean bumpstop force of the leaking spring in the window, N.
    pub bumpstop_force_n: f64,
    /// Mean differential-valve flow magnitude in the window, kg/s.
    pub differential_flow_kg_per_s: f64,
    /// Peak-to-peak of the reported wheel's load in the window, divided by Q₀.
    pub oscillation: f64,
    /// The run (with its samples).
    pub run: DqqRun,
}

/// Equivalent diameter of the orifice of sonic conductance `c` (m³/(s·Pa)), thesis Eq. 2.37:
/// A = C ρ_ref √(s R T_ref) with s = 1/(1 − b), b = 0.53 (the leak's critical ratio),
/// ρ_ref = 1.185 kg/m³, T_ref = 293.15 K (ISO 8778), and A = π d²/4.
pub fn equivalent_diameter_m(c: f64) -> f64 {
    let (b, rho_ref, r, t_ref): (f64, f64, f64, f64) = (0.53, 1.185, 287.05, 293.15);
    let area = c.max(0.0) * rho_ref * (r * t_ref / (1.0 - b)).sqrt();
    (4.0 * area / std::f64::consts::PI).sqrt()
}

/// Runs one leak point.
pub fn run_leak(spec: &VehicleSpec, sc: &LeakScenario) -> Result<LeakPoint, DqqError> {
    let setup = leak_setup(spec, sc)?;
    let mut times = Vec::new();
    let mut samples = Vec::new();
    let mut run = setup.run(&mut |t, row| {
        times.push(t);
        samples.push(row.to_vec());
        Ok(())
    })?;
    run.times = times;
    run.samples = samples;
    classify(sc, run)
}

/// The prepared standing car with the leak of `sc`.
pub fn leak_setup(spec: &VehicleSpec, sc: &LeakScenario) -> Result<DqqSetup, DqqError> {
    if !(sc.window_s.is_finite() && sc.window_s > 0.0 && sc.window_s < sc.car.t_end_s) {
        return Err(DqqError::Parameter(format!(
            "window_s = {} must be in (0, t_end_s = {})",
            sc.window_s, sc.car.t_end_s
        )));
    }
    let mut car = sc.car.clone();
    car.rig_height_m = 0.0;
    car.circuit.leaks.push(LeakEdit {
        chamber: sc.chamber.clone(),
        conductance_m3_per_s_pa: sc.conductance_m3_per_s_pa,
    });
    DqqSetup::new(spec, &car)
}

/// Measures the final window of a run of `sc` (samples kept) and tags its regime.
pub fn classify(sc: &LeakScenario, run: DqqRun) -> Result<LeakPoint, DqqError> {
    let col = |name: &str| {
        run.channel(name)
            .ok_or_else(|| DqqError::Parameter(format!("no channel `{name}` in the run")))
    };
    let q = col(&format!("{}.q_n", sc.wheel))?;
    let bump = col(&format!("{}.force_n", sc.bumpstop))?;
    let wheel_k = run
        .wheels
        .iter()
        .position(|w| *w == sc.wheel)
        .ok_or_else(|| DqqError::Parameter(format!("no wheel `{}`", sc.wheel)))?;
    let q0 = run.q0_n[wheel_k];
    let diff: Vec<usize> = run
        .channels
        .iter()
        .enumerate()
        .filter(|(_, n)| n.starts_with(&sc.differential_valve) && n.ends_with("mass_flow_kg_per_s"))
        .map(|(i, _)| i)
        .collect();
    let leak_col = run
        .channels
        .iter()
        .position(|n| n.starts_with(&format!("leak_{}", sc.chamber)) && n.ends_with("kg_per_s"));
    let t0 = run.t_end_s - sc.window_s;
    let window: Vec<&Vec<f64>> = run
        .times
        .iter()
        .zip(&run.samples)
        .filter(|(t, _)| **t >= t0 - 1e-9)
        .map(|(_, r)| r)
        .collect();
    let n = window.len().max(1) as f64;
    let mean = |f: &dyn Fn(&Vec<f64>) -> f64| window.iter().map(|r| f(r)).sum::<f64>() / n;
    let q_mean = mean(&|r| r[q]);
    let q_min = window.iter().map(|r| r[q]).fold(f64::INFINITY, f64::min);
    let q_max = window
        .iter()
        .map(|r| r[q])
        .fold(f64::NEG_INFINITY, f64::max);
    // bumpstop force: compressive contact force, of either sign convention
    let bump_abs: Vec<f64> = window.iter().map(|r| r[bump].abs()).collect();
    let bump_mean = bump_abs.iter().sum::<f64>() / n;
    let touching = bump_abs.iter().filter(|f| **f > 1.0).count();
    let diff_flow = mean(&|r| diff.iter().map(|&i| r[i].abs()).sum::<f64>());
    let leak_flow = leak_col.map(|c| mean(&|r| r[c].abs())).unwrap_or(0.0);
    let oscillation = (q_max - q_min) / q0;
    // thresholds: a differential-valve flow above 1 % of its 5 g/s point of the reference
    // circuit; a bumpstop loaded by more than 1 N; oscillations of more than 1 % of Q₀
    let regime = if sc.conductance_m3_per_s_pa == 0.0 {
        LeakRegime::NoLeak
    } else if diff_flow > 5e-5 {
        LeakRegime::DifferentialValveOpen
    } else if touching == window.len() && oscillation < 0.01 {
        LeakRegime::OnBumpstop
    } else if touching > 0 || oscillation >= 0.01 {
        LeakRegime::Oscillating
    } else {
        LeakRegime::ValveCompensating
    };
    Ok(LeakPoint {
        sonic_conductance: sc.conductance_m3_per_s_pa,
        equivalent_diameter_m: equivalent_diameter_m(sc.conductance_m3_per_s_pa),
        unloading: 1.0 - q_mean / q0,
        unloading_max: 1.0 - q_min / q0,
        regime,
        leak_flow_kg_per_s: leak_flow,
        bumpstop_force_n: bump_mean,
        differential_flow_kg_per_s: diff_flow,
        oscillation,
        run,
    })
}
