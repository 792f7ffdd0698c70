//! A sweep scripted through the library: the ΔQ/Q twist test of the reference car (thesis
//! §4.2.1, all valves) for three heat-transfer coefficients h_eq of the chambers, from
//! adiabatic to nearly isothermal, printed as a table.
//!
//! `cargo run --release --example scripted_sweep [VEHICLE.toml]`

use pneumetro::experiments::{Dqq, DqqParams};
use pneumetro::{Experiment, Parameters, Vehicle};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "vehicles/metro_reference.toml".into());
    let car = Vehicle::load(&path)?;
    println!("ΔQ/Q twist test of {} (EN 14363 limit 0.6)", car.spec.name);
    println!("| h_eq [W/K] | ΔQ/Q max | at t [s] | air injected [kg] | steps |");
    println!("| ---: | ---: | ---: | ---: | ---: |");
    for h_eq in [0.0, 10.0, 1e4] {
        let mut params = DqqParams::default();
        params.set("heat_transfer_w_per_k", h_eq)?;
        let run = Dqq.run(&car, &params)?;
        let o = &run.outcome;
        println!(
            "| {h_eq} | {:.4} | {:.2} | {:.5} | {} |",
            o.dqq_max, o.dqq_max_time_s, o.air_injected_kg, o.stats.steps
        );
    }
    Ok(())
}
