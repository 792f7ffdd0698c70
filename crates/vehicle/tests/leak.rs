//! Leak failure of the front-right bellows (thesis §4.3.5, Figs. 4.20–4.21), shortened runs of
//! 30 s (the sweep of Fig. 4.20 is `examples/leak.rs` and the `leak` scenario).

use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::leak::{LeakRegime, LeakScenario, equivalent_diameter_m, run_leak};
use std::path::Path;

fn point(c: f64) -> pneumetro_vehicle::leak::LeakPoint {
    let spec = VehicleSpec::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    )))
    .unwrap();
    let mut sc = LeakScenario {
        conductance_m3_per_s_pa: c,
        window_s: 5.0,
        ..Default::default()
    };
    sc.car.t_end_s = 30.0;
    run_leak(&spec, &sc).unwrap()
}

#[test]
fn a_small_leak_is_compensated_and_a_large_one_puts_the_spring_on_its_bumpstop() {
    let small = point(5e-10);
    let large = point(5e-8);
    for p in [&small, &large] {
        println!(
            "C = {:e}: unloading {:.4}, regime {}, leak {:.3} g/s, bumpstop {:.0} N",
            p.sonic_conductance,
            p.unloading,
            p.regime.name(),
            p.leak_flow_kg_per_s * 1e3,
            p.bumpstop_force_n
        );
        // the leak exhausts air: the accounting still closes (issue: 1e-9 kg)
        assert!(p.run.air_balance_error_kg().abs() < 1e-9);
        assert!(p.run.air_exhausted_kg > 0.0);
        // the leaking front-right spring sags, its wheel loses load (Fig. 4.20)
        assert!(p.unloading > 0.0, "unloading {}", p.unloading);
    }
    // zone A: the levelling valve admits what a small leak loses; a steady, small unloading
    assert_eq!(small.regime, LeakRegime::ValveCompensating);
    assert!(small.unloading < 0.05);
    // a leak far above the levelling valve's conductance (4e-9 m³/(s·Pa) fully open) cannot be
    // compensated: the spring ends on its bumpstop (zone C) or beyond (zone D)
    assert!(matches!(
        large.regime,
        LeakRegime::OnBumpstop | LeakRegime::DifferentialValveOpen
    ));
    assert!(large.bumpstop_force_n > 1e3);
    assert!(large.unloading > small.unloading);
}

#[test]
fn equivalent_diameter_follows_eq_2_37() {
    // A = C ρ_ref √(s R T_ref), s = 1/(1 − b): C = 4e-9 m³/(s·Pa) is a 1.6 mm orifice, the
    // value quoted for the levelling valve in vehicles/circuits/metro_four_point.toml
    let d = equivalent_diameter_m(4e-9);
    assert!((d - 1.598e-3).abs() < 1e-5, "{d}");
    assert_eq!(equivalent_diameter_m(0.0), 0.0);
}
