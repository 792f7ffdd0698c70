//! The restart baseline (`restart_on_valve_switches`, the behaviour before the valve switches
//! kept the BDF history) restarts at order 1 from the consistent state at each switch, without
//! a failing re-initialisation, and gives the same loading run (thesis §4.2.3, Table 4.4
//! h_eq 10 W/K: 0.38 kg) as the run that keeps the history.

use pneumetro_experiment::experiments::loading::passenger_load::{LoadingScenario, run_loading};
use pneumetro_vehicle::VehicleSpec;
use std::path::PathBuf;

#[test]
fn restarting_at_every_valve_switch_changes_cost_not_result() {
    let spec = VehicleSpec::from_file(&PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    )))
    .unwrap();
    let run = |restart: bool| {
        let mut sc = LoadingScenario {
            heat_transfer_w_per_k: Some(10.0),
            ..Default::default()
        };
        sc.solver.restart_on_valve_switches = restart;
        let r = run_loading(&spec, &sc).unwrap();
        println!(
            "restart {restart}: injected {:.5} kg; {}",
            r.air_injected_kg, r.stats
        );
        r
    };
    let kept = run(false);
    let restarted = run(true);
    let (k, r) = (&kept.stats, &restarted.stats);
    assert!(k.continuous_switches > 0 && k.restarts == 0, "{k}");
    // every valve switch of the baseline restarts, from consistent values
    assert!(r.restarts > 0 && r.continuous_switches == 0, "{r}");
    assert_eq!(r.restarts, r.events, "{r}");
    assert_eq!((k.event_ic_failures, r.event_ic_failures), (0, 0));
    // same air consumption (Table 4.4 gives 0.38 kg at h_eq 10 W/K; the physics check of the
    // value itself is tests/loading.rs) within the integration tolerance
    let rel = restarted.air_injected_kg / kept.air_injected_kg - 1.0;
    assert!(
        rel.abs() < 1e-3,
        "{} vs {} kg",
        restarted.air_injected_kg,
        kept.air_injected_kg
    );
    assert!(kept.air_injected_kg > 0.19 && kept.air_injected_kg < 0.76);
}
