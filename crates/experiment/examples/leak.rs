//! Failure modes of the front-right air spring (thesis §4.3.5): the leak sweep of Fig. 4.20
//! (steady front-right wheel unloading of the reference car against the sonic conductance of a
//! leak on the front-right bellows, with the regime of each point, zones A–D of Fig. 4.21) and
//! the two other failure cases, with the real-time factor of each run.
//!
//! `~` after the peak to peak marks a sustained oscillation.
//!
//! `cargo run --release -p pneumetro-experiment --example leak -- [VEHICLE.toml] [T_END_S] [C | valve_stuck_admission | deflated_bellows ...]`

use pneumetro_experiment::contract::Choice;
use pneumetro_experiment::experiments::leak::failure_cases::{
    DEFAULT_CONDUCTANCES, Failure, LeakScenario, run_leak,
};
use pneumetro_vehicle::VehicleSpec;
use std::path::PathBuf;

fn main() {
    let mut args = std::env::args().skip(1);
    let vehicle = args.next().map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../vehicles/metro_reference.toml"
        ))
    });
    let t_end: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(150.0);
    let mut list: Vec<(Failure, f64)> = args
        .filter_map(|s| match Failure::from_name(&s) {
            Some(f) => Some((f, 0.0)),
            None => s.parse().ok().map(|c| (Failure::Leak, c)),
        })
        .collect();
    if list.is_empty() {
        list = DEFAULT_CONDUCTANCES
            .iter()
            .map(|&c| (Failure::Leak, c))
            .chain([
                (Failure::ValveStuckAdmission, 0.0),
                (Failure::DeflatedBellows, 0.0),
            ])
            .collect();
    }
    let spec = VehicleSpec::from_file(&vehicle).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    println!(
        "  failure                C [m³/(s·Pa)]  d [mm]  unloading  max     p-p/Q0  drift/Q0  bumpstop [N]  LV [g/s]  diff [g/s]  leak [g/s]  regime                     RTF"
    );
    let mut failures = Vec::new();
    for (failure, c) in list {
        let mut sc = LeakScenario {
            failure,
            conductance_m3_per_s_pa: c,
            ..Default::default()
        };
        sc.car.t_end_s = t_end;
        sc.window_s = (0.2 * t_end).min(20.0);
        match run_leak(&spec, &sc) {
            Ok(p) => {
                println!(
                    "  {:22} {:11.3e}  {:6.2}  {:+.4}    {:+.4}  {:.4}{} {:+.4}   {:10.1}   {:7.3}   {:9.4}   {:9.4}   {} {:24} {:.1}  (air balance {:.1e} kg)",
                    p.failure.name(),
                    p.sonic_conductance,
                    p.equivalent_diameter_m * 1e3,
                    p.unloading,
                    p.unloading_max,
                    p.oscillation,
                    if p.oscillation_sustained { '~' } else { ' ' },
                    p.drift,
                    p.bumpstop_force_n,
                    p.levelling_flow_kg_per_s * 1e3,
                    p.differential_flow_kg_per_s * 1e3,
                    p.leak_flow_kg_per_s * 1e3,
                    p.regime.zone(),
                    p.regime.name(),
                    p.run.t_end_s / p.run.wall_time_s,
                    p.run.air_balance_error_kg()
                );
                if failure != Failure::Leak {
                    failures.push(p);
                }
            }
            Err(e) => println!("  {:22} {c:11.3e}  {e}", failure.name()),
        }
    }
    for p in &failures {
        println!("\n{p}");
    }
}
