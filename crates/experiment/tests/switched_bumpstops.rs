//! Bumpstops switched by events (`law = "switched"`) on the full car: the deflated front-right
//! bellows (thesis §4.3.5, a punctured cushion) lets its corner down onto the emergency spring,
//! the bumpstop beyond the 20 mm clearance (§4.1.2). Without contact damping the stop touches
//! with zero force and the switch keeps the integrator's history; with damping the force jumps
//! and the car re-initialises its accelerations and multipliers itself. Either way no
//! re-initialisation fails, and the corner rests on the stop with the quarter-carbody load the
//! air used to carry, as with the smooth law of the reference file.

use pneumetro_experiment::experiments::leak::failure_cases::{
    Failure, LeakPoint, LeakScenario, run_leak,
};
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::spec::BumpstopLawEntry;
use std::path::Path;

fn car(law: BumpstopLawEntry, damping_n_s_per_m: f64) -> VehicleSpec {
    let mut spec = VehicleSpec::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    )))
    .unwrap();
    for b in &mut spec.bumpstops {
        b.law = law;
        b.damping_n_s_per_m = damping_n_s_per_m;
    }
    spec
}

fn deflated(spec: &VehicleSpec) -> LeakPoint {
    let mut sc = LeakScenario {
        failure: Failure::DeflatedBellows,
        window_s: 3.0,
        ..Default::default()
    };
    sc.car.t_end_s = 15.0;
    sc.car.output_interval_s = 0.2;
    let p = run_leak(spec, &sc).unwrap();
    println!(
        "bumpstop force {:.0} N; {}",
        p.bumpstop_force_n, p.run.stats
    );
    p
}

#[test]
fn a_deflated_corner_lands_on_a_switched_bumpstop() {
    let smooth = deflated(&car(BumpstopLawEntry::Smooth, 0.0));
    let undamped = deflated(&car(BumpstopLawEntry::Switched, 0.0));
    let damped = deflated(&car(BumpstopLawEntry::Switched, 20e3));
    // the quarter-carbody load the air carried (A_e p_g ≈ 0.134 m² × 3.1 bar = 42 kN) now
    // rests on the stop, whatever its law (the smooth law's offset k w/2 only shifts z)
    for p in [&smooth, &undamped, &damped] {
        assert!(
            p.bumpstop_force_n > 30e3 && p.bumpstop_force_n < 50e3,
            "{}",
            p.bumpstop_force_n
        );
        assert!(
            (p.bumpstop_force_n / smooth.bumpstop_force_n - 1.0).abs() < 0.03,
            "{} vs smooth {}",
            p.bumpstop_force_n,
            smooth.bumpstop_force_n
        );
        assert!(p.run.air_balance_error_kg().abs() < 1e-9);
        assert_eq!(p.run.stats.event_ic_failures, 0, "{}", p.run.stats);
    }
    // the smooth law has no events of its own: the stop's switches add continuous ones
    // (zero force at the clearance), and no restart
    let (s, u, d) = (&smooth.run.stats, &undamped.run.stats, &damped.run.stats);
    assert!(u.continuous_switches > s.continuous_switches, "{u} vs {s}");
    assert_eq!(u.restarts, s.restarts, "{u} vs {s}");
    // damped, each touch or release restarts from the model's own consistent state
    assert!(d.restarts > s.restarts, "{d} vs {s}");
}
