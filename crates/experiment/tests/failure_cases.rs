//! Failure cases of the front-right air spring other than the simple leakage (thesis §4.3.5
//! names "a punctured cushion, ... a levelling valve locked in admission position" without a
//! figure): shortened runs of 30 s from the static equilibrium of the reference car. The
//! expected outcomes are physical reasoning stated at each assertion.

use pneumetro_experiment::contract::Choice;
use pneumetro_experiment::experiments::leak::failure_cases::{
    DEFLATED_CONDUCTANCE, Failure, LeakPoint, LeakRegime, LeakScenario, failure_spec, run_leak,
};
use pneumetro_vehicle::VehicleSpec;
use std::path::Path;

fn reference() -> VehicleSpec {
    VehicleSpec::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    )))
    .unwrap()
}

fn scenario(failure: Failure) -> LeakScenario {
    let mut sc = LeakScenario {
        failure,
        window_s: 5.0,
        ..Default::default()
    };
    sc.car.t_end_s = 30.0;
    sc.car.output_interval_s = 0.2;
    sc
}

fn value(
    list: &[pneumetro_experiment::experiments::leak::failure_cases::NamedValue],
    name: &str,
) -> f64 {
    LeakPoint::get(list, name).unwrap_or_else(|| panic!("no value for `{name}`"))
}

fn report(p: &LeakPoint) {
    println!("{p}");
}

#[test]
fn a_levelling_valve_stuck_in_admission_lifts_its_corner_until_the_safety_valve_vents() {
    let p = run_leak(&reference(), &scenario(Failure::ValveStuckAdmission)).unwrap();
    report(&p);
    assert!(p.run.air_balance_error_kg().abs() < 1e-9);
    // the stuck valve admits its full opening (C = 4e-9 m³/(s·Pa) of the circuit file) from the
    // 9.1 bar (abs.) supply into a bellows below 0.53 × 9.1 bar: choked, Eq. 2.35,
    // q = C p₁ ρ_ref = 4e-9 × 901 325 × 1.185 = 4.27 g/s
    assert!((p.sonic_conductance - 4e-9).abs() < 1e-21);
    assert!((p.leak_flow_kg_per_s - 4.272e-3).abs() < 0.05e-3);
    // the front-right spring over-inflates and extends: its lever (positive when crushed)
    // passes the safety valve's engaging value of −14 mm (Table 4.2), and the safety valve
    // vents what the stuck valve admits; the spring stays short of its extension bumpstop
    // (20 mm, §4.1.2)
    let z_fr = value(&p.air_spring_z_m, "front_right");
    assert!(z_fr > 0.013 && z_fr < 0.020, "front-right z {z_fr}");
    assert!(p.safety_valve_acts());
    let vent = value(&p.safety_flow_kg_per_s, "safety_valve_front_right");
    assert!(
        (vent - p.leak_flow_kg_per_s).abs() < 0.25 * p.leak_flow_kg_per_s,
        "safety valve {vent} against admission {}",
        p.leak_flow_kg_per_s
    );
    assert_eq!(p.bumpstop_force_n, 0.0);
    // the over-inflated corner pushes its wheel and, through the stiff carbody, the diagonal
    // wheel down (twist: the front-right/rear-left diagonal is loaded, the other unloaded)
    let fr = value(&p.wheel_unloading, "wheelset_front_1.right");
    let rl = value(&p.wheel_unloading, "wheelset_rear_2.left");
    let fl = value(&p.wheel_unloading, "wheelset_front_1.left");
    let rr = value(&p.wheel_unloading, "wheelset_rear_2.right");
    assert!(
        fr < -0.01 && rl < -0.01,
        "loaded diagonal: FR {fr}, RL {rl}"
    );
    assert!(
        fl > 0.01 && rr > 0.01,
        "unloaded diagonal: FL {fl}, RR {rr}"
    );
    // bounded: far from the EN 14363 wheel-unloading limit ΔQ/Q = 0.6 (quoted in §4.2.1)
    assert!(p.wheel_unloading.iter().all(|w| w.value.abs() < 0.2));
    // the front-right bellows holds more pressure than the others
    let p_fr = value(&p.bellows_pressure_pa, "front_right");
    for other in ["front_left", "rear_left", "rear_right"] {
        assert!(p_fr > value(&p.bellows_pressure_pa, other), "{other}");
    }
}

#[test]
fn a_deflated_bellows_puts_its_corner_on_the_emergency_spring() {
    let p = run_leak(&reference(), &scenario(Failure::DeflatedBellows)).unwrap();
    report(&p);
    assert!(p.run.air_balance_error_kg().abs() < 1e-9);
    assert_eq!(p.sonic_conductance, DEFLATED_CONDUCTANCE);
    // the burst bellows is at atmospheric pressure (101 325 Pa of the circuit file): its
    // levelling valve's 4.3 g/s through the 25 mm hole raise it by some 10² Pa only
    let p_fr = value(&p.bellows_pressure_pa, "front_right");
    assert!((p_fr - 101_325.0).abs() < 2e3, "front-right {p_fr} Pa");
    // the corner rests on its emergency spring (bumpstop beyond 20 mm, §4.1.2), which carries
    // nearly the quarter-carbody load the air used to carry (A_e p_g ≈ 0.134 × 3.1 bar = 42 kN)
    let z_fr = value(&p.air_spring_z_m, "front_right");
    assert!(z_fr < -0.020, "front-right z {z_fr}");
    assert!(
        p.bumpstop_force_n > 30e3 && p.bumpstop_force_n < 50e3,
        "{}",
        p.bumpstop_force_n
    );
    // its levelling valve is wide open (lever beyond 15 mm) and the left–right difference of
    // the front bogie exceeds the 2.25 bar set point: the differential valve drains the left
    // tank into the burst side (zone D of Fig. 4.21)
    assert!((p.levelling_flow_kg_per_s - 4.272e-3).abs() < 0.1e-3);
    assert!(p.differential_valve_acts());
    assert_eq!(p.regime, LeakRegime::DifferentialValveOpen);
    let dp = value(&p.bellows_pressure_pa, "front_left") - p_fr;
    assert!(dp > 2.25e5 && dp < 3.0e5, "left–right difference {dp} Pa");
    // the car leans onto the deflated corner; the front-right wheel is unloaded, the
    // front-left loaded, by a bounded amount (the emergency spring carries the corner):
    // below the EN 14363 limit 0.6 and of the order of the 0.07–0.13 of Fig. 4.20's zones C–D
    let fr = value(&p.wheel_unloading, "wheelset_front_1.right");
    let fl = value(&p.wheel_unloading, "wheelset_front_1.left");
    assert!(fr > 0.02 && fr < 0.3, "FR {fr}");
    assert!(fl < -0.02, "FL {fl}");
    assert!(!p.safety_valve_acts());
}

#[test]
fn the_stuck_valve_replaces_the_levelling_valve_of_its_chamber_only() {
    let spec = reference();
    let edited = failure_spec(&spec, &scenario(Failure::ValveStuckAdmission)).unwrap();
    let circuit = edited.pneumatic.unwrap().circuit.unwrap();
    let valves = circuit["levelling_valve"].as_array().unwrap();
    assert_eq!(valves.len(), 3);
    assert!(
        valves
            .iter()
            .all(|v| v["chamber"].as_str() != Some("front_right"))
    );
    let leaks = circuit["leak"].as_array().unwrap();
    assert_eq!(leaks.len(), 1);
    assert_eq!(
        leaks[0]["name"].as_str(),
        Some("stuck_admission_levelling_valve_front_right")
    );
    assert_eq!(leaks[0]["to"].as_str(), Some("supply"));
    // a chamber without a levelling valve is refused with the file and field named
    let mut sc = scenario(Failure::ValveStuckAdmission);
    sc.chamber = "tank_front_right".into();
    let e = failure_spec(&spec, &sc).unwrap_err().to_string();
    assert!(e.contains("metro_reference.toml"), "{e}");
    assert!(
        e.contains("levelling_valve") && e.contains("tank_front_right"),
        "{e}"
    );
    assert_eq!(
        Failure::from_name("deflated_bellows"),
        Some(Failure::DeflatedBellows)
    );
    assert_eq!(Failure::from_name("punctured"), None);
}
