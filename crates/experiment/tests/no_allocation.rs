//! The assembled vehicle residual (mechanics + pneumatic circuit) and its root functions do not
//! allocate (docs/numerics.md#no-allocation): allocations of the calling thread counted around 100
//! evaluations (the test harness's own threads do not count).

use pneumetro_dae::Dae;
use pneumetro_experiment::experiments::loading::passenger_load::{LoadingScenario, loading_dae};
use pneumetro_testkit::CountingAllocator;
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::equilibrium::{EquilibriumOptions, solve_equilibrium};
use std::path::PathBuf;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn vehicle_residual_and_roots_do_not_allocate() {
    let spec = VehicleSpec::from_file(&PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    )))
    .unwrap();
    let dae = loading_dae(&spec, &LoadingScenario::default()).unwrap();
    let eq = solve_equilibrium(&dae, &EquilibriumOptions::default()).unwrap();
    let mut ws = dae.workspace();
    dae.init_modes(0.0, &eq.y, &mut ws).unwrap();
    let mut r = vec![0.0; dae.dim()];
    let mut g = vec![0.0; dae.num_roots()];
    let mut y = eq.y.clone();
    dae.residual(0.0, &y, &eq.yp, &mut ws, &mut r).unwrap();
    let ((), allocations) = pneumetro_testkit::count_allocations(|| {
        for k in 0..100 {
            y[2] = eq.y[2] - 1e-4 * k as f64;
            dae.residual(0.1 * k as f64, &y, &eq.yp, &mut ws, &mut r)
                .unwrap();
            dae.roots(0.1 * k as f64, &y, &eq.yp, &mut ws, &mut g);
        }
    });
    assert_eq!(
        allocations, 0,
        "allocations during 100 residual + root evaluations"
    );
}
