//! The loading/unloading in station scenario (thesis §4.2.3; results §4.3.2, Fig. 4.13,
//! Table 4.4) on the reference car with its four-point circuit.

use pneumetro_experiment::experiments::loading::passenger_load::{
    LoadingRun, LoadingScenario, run_loading,
};
use pneumetro_vehicle::VehicleSpec;
use std::path::PathBuf;

fn spec() -> VehicleSpec {
    VehicleSpec::from_file(&PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    )))
    .unwrap()
}

fn run(h: f64) -> LoadingRun {
    let sc = LoadingScenario {
        heat_transfer_w_per_k: Some(h),
        ..Default::default()
    };
    run_loading(&spec(), &sc).unwrap()
}

#[test]
fn valves_relevel_after_the_ingress_and_air_use_grows_with_heat_transfer() {
    let names = ["front_left", "front_right", "rear_left", "rear_right"];
    let mut injected = Vec::new();
    // Table 4.4, h_eq = 0, 1, 10, 10^4 W/K: 0.29, 0.36, 0.38, 0.41 kg
    let thesis = [0.29, 0.36, 0.38, 0.41];
    for (h, reference) in [0.0, 1.0, 10.0, 1e4].into_iter().zip(thesis) {
        let r = run(h);
        println!(
            "h_eq {h:>7} W/K: injected {:.3} kg (thesis {reference} kg), exhausted {:.3} kg, z in [{:.1}, {:.1}] mm, {} | {:.0}x real time",
            r.air_injected_kg,
            r.air_exhausted_kg,
            1e3 * r.bellows_displacement_min_m,
            1e3 * r.bellows_displacement_max_m,
            r.stats,
            180.0 / r.wall_time_s
        );
        // every kilogram is accounted for: stored(end) − stored(start) = injected − exhausted
        let balance =
            (r.air_stored_kg[1] - r.air_stored_kg[0]) - (r.air_injected_kg - r.air_exhausted_kg);
        assert!(balance.abs() < 1e-9, "air balance {balance} kg");
        // after the ingress and the hold, each bellows has been brought back to the edge of the
        // ±3 mm dead band and settles there, crushed by about 3 mm (Fig. 4.13)
        for n in names {
            let z = r.value_at(&format!("{n}.z_m"), 150.0).unwrap();
            let lever = r.value_at(&format!("{n}.lever_m"), 150.0).unwrap();
            assert!((-4.5e-3..-2.5e-3).contains(&z), "h {h}: {n} z(150 s) = {z}");
            assert!(lever.abs() < 4.5e-3, "h {h}: {n} lever {lever}");
        }
        // the load enters from the right-hand door: the left bellows first extend (Fig. 4.13)
        let first_left = r
            .times
            .iter()
            .zip(&r.samples)
            .take_while(|(t, _)| **t <= 10.0)
            .map(|(_, row)| row[r.channel("front_left.z_m").unwrap()])
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(
            first_left > 0.0,
            "h {h}: left bellows never extended ({first_left})"
        );
        // the bumpstops (±20 mm) are approached ("in all cases", §4.3.2) but, with the assumed
        // 8.4 t ingress load, not reached; the thesis has them reached for h_eq = 10^4 W/K, which
        // a load near 10 t reproduces (docs/validation.md#loading-air)
        assert!(r.bellows_displacement_min_m > -0.020 && r.bellows_displacement_min_m < -0.010);
        assert_eq!(r.bumpstop_force_max_n, 0.0);
        injected.push(r.air_injected_kg);
    }
    // Table 4.4 ordering: more heat transfer, more air (the air cooled back to ambient needs to
    // be topped up); our totals are within 25 % of the thesis values with the assumed load
    assert!(injected.windows(2).all(|w| w[0] < w[1]), "{injected:?}");
    for (ours, reference) in injected.iter().zip(thesis) {
        assert!(
            (ours / reference - 1.0).abs() < 0.25,
            "{ours} vs {reference}"
        );
    }
}
