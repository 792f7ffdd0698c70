//! Leak failure sweep (thesis §4.3.5, Fig. 4.20): steady front-right wheel unloading of the
//! reference car against the sonic conductance of a leak on the front-right bellows, with the
//! regime of each point and the real-time factor.
//!
//! `cargo run --release -p pneumetro-vehicle --example leak -- [VEHICLE.toml] [T_END_S] [C ...]`

use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::leak::{DEFAULT_CONDUCTANCES, LeakScenario, run_leak};
use std::path::PathBuf;

fn main() {
    let mut args = std::env::args().skip(1);
    let vehicle = args.next().map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../vehicles/metro_reference.toml"
        ))
    });
    let t_end: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(120.0);
    let mut list: Vec<f64> = args.filter_map(|s| s.parse().ok()).collect();
    if list.is_empty() {
        list = DEFAULT_CONDUCTANCES.to_vec();
    }
    let spec = VehicleSpec::from_file(&vehicle).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    println!(
        "  C [m³/(s·Pa)]  d [mm]  unloading  max     p-p/Q0   bumpstop [N]  diff [g/s]  leak [g/s]  regime              RTF"
    );
    for c in list {
        let mut sc = LeakScenario {
            conductance_m3_per_s_pa: c,
            ..Default::default()
        };
        sc.car.t_end_s = t_end;
        sc.window_s = (0.2 * t_end).min(20.0);
        match run_leak(&spec, &sc) {
            Ok(p) => println!(
                "  {:11.3e}  {:6.2}  {:+.4}    {:+.4}  {:.4}   {:10.1}   {:9.4}   {:9.4}   {} {:20} {:.1}  (air balance {:.1e} kg)",
                p.sonic_conductance,
                p.equivalent_diameter_m * 1e3,
                p.unloading,
                p.unloading_max,
                p.oscillation,
                p.bumpstop_force_n,
                p.differential_flow_kg_per_s * 1e3,
                p.leak_flow_kg_per_s * 1e3,
                p.regime.zone(),
                p.regime.name(),
                p.run.t_end_s / p.run.wall_time_s,
                p.run.air_balance_error_kg()
            ),
            Err(e) => println!("  {c:11.3e}  {e}"),
        }
    }
}
