//! Leak failure of the front-right bellows (thesis §4.3.5, Figs. 4.20–4.21), shortened runs of
//! 30 s (the sweep of Fig. 4.20 is `examples/leak.rs` and the `leak` scenario).

use pneumetro_experiment::experiments::leak::failure_cases::{
    LeakRegime, LeakScenario, equivalent_diameter_m, run_leak,
};
use pneumetro_vehicle::VehicleSpec;
use std::path::Path;

fn point(c: f64) -> pneumetro_experiment::experiments::leak::failure_cases::LeakPoint {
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
    let large = point(1e-7);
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
    // zone A: the crushed spring has engaged its levelling valve, which admits air but not
    // more than the leak loses (the pressure is still settling after 30 s; the example's
    // 150 s runs end with the two flows equal)
    assert!(
        small.levelling_flow_kg_per_s > 0.2 * small.leak_flow_kg_per_s
            && small.levelling_flow_kg_per_s < 1.05 * small.leak_flow_kg_per_s,
        "valve {} against leak {}",
        small.levelling_flow_kg_per_s,
        small.leak_flow_kg_per_s
    );
}

#[test]
fn an_8_mm_leak_opens_the_differential_valve_zone_d() {
    // thesis §4.3.5, part D: "the pressure difference between the left and right bellows is
    // greater than the engaging value of the differential valve. Consequently, the fluid goes
    // from left to right and the front left cushion begins to deflate. The corresponding
    // levelling valve compensates by injecting air." C = 1e-7 m³/(s·Pa) is the 8 mm orifice of
    // Fig. 2.21, beyond the right end of Fig. 4.20's axis.
    let p = point(1e-7);
    let get = |l: &[pneumetro_experiment::experiments::leak::failure_cases::NamedValue],
               n: &str| {
        pneumetro_experiment::experiments::leak::failure_cases::LeakPoint::get(l, n).unwrap()
    };
    let dp = get(&p.bellows_pressure_pa, "front_left") - get(&p.bellows_pressure_pa, "front_right");
    println!(
        "C = 1e-7: unloading {:.4}, left–right {:.3} bar, differential valve {:.3} g/s, regime {}",
        p.unloading,
        dp * 1e-5,
        p.differential_flow_kg_per_s * 1e3,
        p.regime.name()
    );
    assert_eq!(p.regime, LeakRegime::DifferentialValveOpen);
    // the difference sits just above the 2.25 bar set point (Table 4.2), within the span of the
    // valve's flow table (2.25–3 bar)
    assert!(dp > 2.25e5 && dp < 3.0e5, "{dp}");
    // air flows left → right and the left levelling valve admits (the left spring is crushed)
    assert!(p.differential_flow_kg_per_s > 1e-3);
    let left_supply = p
        .run
        .channel("levelling_valve_front_left.supply.mass_flow_kg_per_s")
        .unwrap();
    let last = p.run.samples.last().unwrap();
    assert!(last[left_supply] > 1e-3, "{}", last[left_supply]);
    // the leak takes what both the right levelling valve (fully open) and the differential
    // valve bring: mass balance of the right side in the settled window, within 10 %
    let inflow = p.levelling_flow_kg_per_s + p.differential_flow_kg_per_s;
    assert!(
        (inflow - p.leak_flow_kg_per_s).abs() < 0.1 * p.leak_flow_kg_per_s,
        "in {inflow}, leak {}",
        p.leak_flow_kg_per_s
    );
}

#[test]
fn equivalent_diameter_follows_eq_2_37() {
    // A = C ρ_ref √(s R T_ref), s = 1/(1 − b): C = 4e-9 m³/(s·Pa) is a 1.6 mm orifice, the
    // value quoted for the levelling valve in vehicles/circuits/metro_four_point.toml
    let d = equivalent_diameter_m(4e-9);
    assert!((d - 1.598e-3).abs() < 1e-5, "{d}");
    assert_eq!(equivalent_diameter_m(0.0), 0.0);
}
