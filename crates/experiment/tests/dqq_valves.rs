//! The valves of the four-point circuit in the ΔQ/Q twist test (thesis §4.3.4, Figs.
//! 4.16–4.19), run long enough to see the late regime (adiabatic, h_eq = 0, as the thesis).
//!
//! - All valves (Figs. 4.16–4.17): "When the rear right valve lever displacement reaches the
//!   engaging value of the safety valve, a sudden exhaust flow passes through this valve and
//!   thus decreases (in absolute value) the lever displacement. The repetition of this process
//!   causes undesirable oscillations" — a sustained oscillation of the rear-right lever about
//!   the −14 mm engaging value, with the pressures and wheel loads.
//! - Safety valves removed (Fig. 4.18–4.19a): "the system tends toward a stable situation ...
//!   The mean value of those oscillations is greater (in absolute value) than the engaging value
//!   of the safety valve".
//! - Differential valves exhausting to the atmosphere (Figs. 4.18, 4.19b): "this solution
//!   reaches an equilibrium ... the levelling and the safety valves on the unloaded diagonal
//!   are not engaged ... for the overloaded bellows, the levelling valve admits air that is
//!   directly exhausted to the atmosphere via the modified pressure differential valve".
//!
//! - The twist ramp itself is linear in time (Fig. 4.8b), run through its velocity steps.
//!
//! Oscillating and settled are told apart by the largest rate of ΔQ/Q and of the chamber
//! pressures over a 10 s window, by the valve switches in it and by the trend of the lever
//! rates between two windows. The long runs (120 s) and every channel are printed by
//! `examples/dqq_valves.rs`.

use pneumetro_experiment::experiments::dqq::standing_car::{DqqRun, DqqScenario, run_dqq};
use pneumetro_track::rig::RampShape;
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::spec::CircuitEdits;
use std::path::Path;

fn vehicle(file: &str) -> VehicleSpec {
    VehicleSpec::from_file(
        &Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../vehicles")).join(file),
    )
    .unwrap()
}

fn run(file: &str, circuit: CircuitEdits, t_end_s: f64) -> DqqRun {
    let sc = DqqScenario {
        t_end_s,
        output_interval_s: 0.05,
        circuit,
        ..Default::default()
    };
    let r = run_dqq(&vehicle(file), &sc).unwrap_or_else(|e| panic!("{file}: {e}"));
    // air mass accounting: entered − exhausted − stored change = 0 (issue: 1e-9 kg)
    assert!(r.air_balance_error_kg().abs() < 1e-9, "{file}");
    r
}

/// Statistics of the channels whose names end with `suffix` over the samples with t in
/// [a, b].
struct Window {
    /// Largest |dx/dt| between consecutive samples, over the channels.
    rate: f64,
    /// Largest peak-to-peak, over the channels.
    peak_to_peak: f64,
}

fn window(r: &DqqRun, suffix: &str, a: f64, b: f64) -> Window {
    let ks: Vec<usize> = (0..r.times.len())
        .filter(|&k| r.times[k] >= a - 1e-9 && r.times[k] <= b + 1e-9)
        .collect();
    let mut w = Window {
        rate: 0.0,
        peak_to_peak: 0.0,
    };
    let mut found = false;
    for (c, name) in r.channels.iter().enumerate() {
        if !name.ends_with(suffix) || name.contains(".cell") {
            continue;
        }
        found = true;
        let x: Vec<f64> = ks.iter().map(|&k| r.samples[k][c]).collect();
        let (lo, hi) = x
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
        w.peak_to_peak = w.peak_to_peak.max(hi - lo);
        for p in ks.windows(2) {
            let dt = r.times[p[1]] - r.times[p[0]];
            let dx = r.samples[p[1]][c] - r.samples[p[0]][c];
            w.rate = w.rate.max((dx / dt).abs());
        }
    }
    assert!(found, "no channel *{suffix}");
    w
}

/// Valve-mode switches of `flag` (a `*.open` channel) between samples in [a, b].
fn switches(r: &DqqRun, flag: &str, a: f64, b: f64) -> usize {
    let h = r
        .history(flag)
        .unwrap_or_else(|| panic!("no channel {flag}"));
    (1..h.len())
        .filter(|&k| r.times[k - 1] >= a - 1e-9 && r.times[k] <= b + 1e-9 && h[k] != h[k - 1])
        .count()
}

/// All valve-mode switches in [a, b], by flag.
fn all_switches(r: &DqqRun, a: f64, b: f64) -> Vec<(String, usize)> {
    r.channels
        .iter()
        .filter(|n| n.ends_with(".open"))
        .map(|n| (n.clone(), switches(r, n, a, b)))
        .filter(|(_, s)| *s > 0)
        .collect()
}

fn mean(r: &DqqRun, name: &str, a: f64, b: f64) -> f64 {
    let h = r
        .history(name)
        .unwrap_or_else(|| panic!("no channel {name}"));
    let v: Vec<f64> = (0..h.len())
        .filter(|&k| r.times[k] >= a - 1e-9 && r.times[k] <= b + 1e-9)
        .map(|k| h[k])
        .collect();
    v.iter().sum::<f64>() / v.len() as f64
}

/// Thresholds between "oscillating" and "settled" (10 s windows). The sustained oscillation
/// of the reference car has |d(ΔQ/Q)/dt| ≈ 0.06 /s and |dp/dt| ≈ 1e4 Pa/s at every window
/// from 40 s on; the settled runs fall below them by more than 20 times.
const SETTLED_DQQ_RATE_PER_S: f64 = 3e-3;
const SETTLED_PRESSURE_RATE_PA_PER_S: f64 = 1e3;

fn assert_settled(name: &str, r: &DqqRun, a: f64, b: f64) {
    let before = window(r, ".lever_m", a - (b - a), a);
    let dqq = window(r, ".dqq", a, b);
    let p = window(r, ".pressure_pa", a, b);
    let lever = window(r, ".lever_m", a, b);
    let sw = all_switches(r, a, b);
    println!(
        "{name}, [{a}, {b}] s: |dΔQ/Q/dt| ≤ {:.2e} /s (p-p {:.2e}), |dp/dt| ≤ {:.0} Pa/s (p-p {:.0} Pa), lever rate {:.3} mm/s (previous window {:.3}), switches {sw:?}",
        dqq.rate,
        dqq.peak_to_peak,
        p.rate,
        p.peak_to_peak,
        lever.rate * 1e3,
        before.rate * 1e3
    );
    assert!(
        dqq.rate < SETTLED_DQQ_RATE_PER_S,
        "{name}: ΔQ/Q rate {}",
        dqq.rate
    );
    assert!(
        p.rate < SETTLED_PRESSURE_RATE_PA_PER_S,
        "{name}: pressure rate {}",
        p.rate
    );
    assert!(sw.is_empty(), "{name}: valve switches {sw:?}");
    // still approaching the equilibrium, not cycling: the motion dies out
    assert!(
        lever.rate < 0.6 * before.rate,
        "{name}: lever rate {} after {}",
        lever.rate,
        before.rate
    );
}

#[test]
fn safety_valves_keep_the_rear_right_bellows_oscillating() {
    let r = run("metro_reference.toml", CircuitEdits::default(), 60.0);
    let flag = "safety_valve_rear_right.open";
    let (early, late) = (
        window(&r, "wheelset_rear_2.right.dqq", 40.0, 50.0),
        window(&r, "wheelset_rear_2.right.dqq", 50.0, 60.0),
    );
    let lever = window(&r, "rear_right.lever_m", 50.0, 60.0);
    let p = window(&r, "rear_right.pressure_pa", 50.0, 60.0);
    let lever_min = r
        .history("rear_right.lever_m")
        .unwrap()
        .iter()
        .zip(&r.times)
        .filter(|(_, t)| **t >= 50.0)
        .fold(f64::MAX, |m, (v, _)| m.min(*v));
    let n = switches(&r, flag, 40.0, 60.0);
    println!(
        "all valves: ΔQ/Q max {:.4} at {:.1} s; fourth wheelset right ΔQ/Q p-p {:.4} (40–50 s) {:.4} (50–60 s), rate {:.3} /s; rear-right lever p-p {:.2} mm, min {:.2} mm; rear-right bellows p-p {:.0} Pa, rate {:.0} Pa/s; rear-right safety valve switches 40–60 s: {n}",
        r.dqq_max,
        r.dqq_max_time_s,
        early.peak_to_peak,
        late.peak_to_peak,
        late.rate,
        lever.peak_to_peak * 1e3,
        lever_min * 1e3,
        p.peak_to_peak,
        p.rate
    );
    // the lever reaches the safety valve's engaging value (−14 mm, Table 4.2) again and again
    assert!(lever_min < -0.014, "rear-right lever min {lever_min}");
    assert!(n >= 8, "rear-right safety valve switched {n} times in 20 s");
    // the oscillation is sustained (Fig. 4.17): it does not decay from one window to the next
    assert!(late.peak_to_peak > 0.008, "ΔQ/Q p-p {}", late.peak_to_peak);
    assert!(late.peak_to_peak > 0.7 * early.peak_to_peak);
    assert!(lever.peak_to_peak > 1e-3);
    // and it is far from the settled thresholds used below
    assert!(window(&r, ".dqq", 50.0, 60.0).rate > 5.0 * SETTLED_DQQ_RATE_PER_S);
    assert!(window(&r, ".pressure_pa", 50.0, 60.0).rate > 5.0 * SETTLED_PRESSURE_RATE_PA_PER_S);
}

#[test]
fn without_safety_valves_the_twisted_car_settles() {
    let r = run(
        "metro_reference.toml",
        CircuitEdits {
            safety_valves: false,
            ..Default::default()
        },
        75.0,
    );
    println!(
        "no safety valves: ΔQ/Q max {:.4} at {:.1} s",
        r.dqq_max, r.dqq_max_time_s
    );
    assert_settled("no safety valves", &r, 65.0, 75.0);
    // Fig. 4.19a: the rear-right lever settles beyond the safety valve's engaging value, which
    // is why the safety valve, when connected, keeps cycling
    let rr = mean(&r, "rear_right.lever_m", 65.0, 75.0);
    println!("rear-right lever mean 65–75 s: {:.2} mm", rr * 1e3);
    assert!(rr < -0.014, "rear-right lever {rr}");
}

#[test]
fn differential_valves_to_atmosphere_settle_the_twisted_car() {
    let r = run(
        "metro_diff_valve_to_atmosphere.toml",
        CircuitEdits::default(),
        75.0,
    );
    println!(
        "differential valves to atmosphere: ΔQ/Q max {:.4} at {:.1} s; air in {:.3} kg, out {:.3} kg",
        r.dqq_max, r.dqq_max_time_s, r.air_injected_kg, r.air_exhausted_kg
    );
    assert_settled("differential valves to atmosphere", &r, 65.0, 75.0);
    // the unloaded diagonal's safety valves are closed and its levers are back near the
    // levelling dead band (±3 mm, Table 4.2), far from the −14 mm engaging value
    for bellows in ["front_left", "rear_right"] {
        let l = mean(&r, &format!("{bellows}.lever_m"), 65.0, 75.0);
        let sv = window(
            &r,
            &format!("safety_valve_{bellows}.mass_flow_kg_per_s"),
            65.0,
            75.0,
        );
        println!("{bellows}: lever {:.2} mm", l * 1e3);
        assert!((-0.006..0.0).contains(&l), "{bellows}: lever {l}");
        assert!(sv.peak_to_peak == 0.0, "{bellows}: safety valve flows");
    }
    // the overloaded bellows' levelling valves feed air that the modified differential valves
    // vent: a steady consumption (the thesis's "important compressed air consumption")
    for (supply, vent) in [
        (
            "levelling_valve_front_right.supply.mass_flow_kg_per_s",
            "differential_valve_front.b_vent.mass_flow_kg_per_s",
        ),
        (
            "levelling_valve_rear_left.supply.mass_flow_kg_per_s",
            "differential_valve_rear.a_vent.mass_flow_kg_per_s",
        ),
    ] {
        let (s, v) = (mean(&r, supply, 65.0, 75.0), mean(&r, vent, 65.0, 75.0));
        println!("{supply} {:.3} g/s, {vent} {:.3} g/s", s * 1e3, v * 1e3);
        assert!(s > 5e-4 && v > 5e-4, "{supply} {s}, {vent} {v}");
    }
}

#[test]
fn the_linear_twist_ramp_of_fig_4_8b_runs_through_its_velocity_steps() {
    let run_ramp = |ramp: RampShape| {
        let sc = DqqScenario {
            t_end_s: 15.0,
            output_interval_s: 0.05,
            circuit: CircuitEdits::no_valves(),
            ramp,
            ..Default::default()
        };
        run_dqq(&vehicle("metro_reference.toml"), &sc).unwrap_or_else(|e| panic!("{ramp:?}: {e}"))
    };
    let linear = run_ramp(RampShape::Linear);
    let smooth = run_ramp(RampShape::Smooth);
    println!(
        "no valves: ΔQ/Q max {:.4} at {:.2} s with the linear ramp, {:.4} at {:.2} s with the smoothstep",
        linear.dqq_max, linear.dqq_max_time_s, smooth.dqq_max, smooth.dqq_max_time_s
    );
    // Fig. 4.8b: 50 mm reached linearly between 5 s and 10 s
    let at = |r: &DqqRun, name: &str, t: f64| {
        let k = r.times.iter().position(|&x| x >= t - 1e-9).unwrap();
        r.history(name).unwrap()[k]
    };
    assert!((at(&linear, "rig.displacement_m", 6.25) - 0.0125).abs() < 1e-9);
    assert!((at(&smooth, "rig.displacement_m", 6.25) - 0.0125).abs() > 1e-3);
    // the integration restarted at both velocity steps (post-impact state)
    assert!(
        linear.stats.restarts >= 2,
        "{} restarts",
        linear.stats.restarts
    );
    // both ramps end in the same twisted car: the held state does not depend on the ramp
    for w in &linear.wheels {
        let name = format!("{w}.dqq");
        let (a, b) = (at(&linear, &name, 15.0), at(&smooth, &name, 15.0));
        assert!((a - b).abs() < 0.01, "{w}: {a} (linear) vs {b} (smooth)");
    }
    // the no-valve response stays that of Figs. 4.16–4.17: max |ΔQ/Q| well below the all-valve
    // case (0.42) and the EN 14363 limit
    assert!(
        linear.dqq_max > 0.1 && linear.dqq_max < 0.25,
        "{}",
        linear.dqq_max
    );
    assert!((linear.dqq_max - smooth.dqq_max).abs() < 0.03);
}
