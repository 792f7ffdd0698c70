//! Benchmark of the loading/unloading scenario (thesis §4.2.3, 180 s simulated) on one core:
//! simulated seconds per wall second and residual evaluations per step, for each h_eq of
//! Table 4.4. Run with `cargo bench -p pneumetro-experiment --bench loading`.

use pneumetro_experiment::experiments::loading::passenger_load::{LoadingScenario, run_loading};
use pneumetro_vehicle::VehicleSpec;
use std::path::PathBuf;

fn main() {
    let path = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    ));
    let spec = VehicleSpec::from_file(&path).expect("vehicle file");
    println!(
        "loading scenario, {} (180 s simulated, rtol 1e-6, one core)",
        path.display()
    );
    println!(
        "{:>10} {:>10} {:>12} {:>8} {:>10} {:>12} {:>8} {:>8} {:>10}",
        "h_eq W/K",
        "wall s",
        "sim s/wall s",
        "steps",
        "res evals",
        "res per step",
        "jac",
        "events",
        "air kg"
    );
    for h in [0.0, 1.0, 10.0, 1e4] {
        let sc = LoadingScenario {
            heat_transfer_w_per_k: Some(h),
            ..Default::default()
        };
        // best of three
        let mut best = None;
        for _ in 0..3 {
            let r = run_loading(&spec, &sc).expect("loading run");
            if best.as_ref().is_none_or(
                |b: &pneumetro_experiment::experiments::loading::passenger_load::LoadingRun| {
                    r.wall_time_s < b.wall_time_s
                },
            ) {
                best = Some(r);
            }
        }
        let r = best.unwrap();
        let s = &r.stats;
        let res = s.residual_evals + s.jacobian_residual_evals;
        println!(
            "{:>10} {:>10.3} {:>12.0} {:>8} {:>10} {:>12.2} {:>8} {:>8} {:>10.4}",
            h,
            r.wall_time_s,
            180.0 / r.wall_time_s,
            s.steps,
            res,
            res as f64 / s.steps as f64,
            s.jacobian_evals,
            s.events,
            r.air_injected_kg
        );
    }
}
