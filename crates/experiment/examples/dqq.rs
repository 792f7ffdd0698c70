//! ΔQ/Q twist test (thesis §4.3.4) on a vehicle file with all valves and without valves:
//! prints the largest |ΔQ/Q| of each wheel, the air accounting and the real-time factor.
//!
//! `cargo run --release -p pneumetro-experiment --example dqq -- [VEHICLE.toml] [T_END_S] [RTOL]`

use pneumetro_experiment::experiments::dqq::standing_car::{
    DqqScenario, DqqSetup, EN14363_DQQ_LIMIT,
};
use pneumetro_experiment::solver::SolverSettings;
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::spec::CircuitEdits;
use std::path::PathBuf;

fn main() {
    let mut args = std::env::args().skip(1);
    let vehicle = args.next().map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../vehicles/metro_reference.toml"
        ))
    });
    let t_end: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(60.0);
    let rtol: f64 = args
        .next()
        .and_then(|s| s.parse().ok())
        .unwrap_or(DqqScenario::default().solver.rtol);
    let spec = VehicleSpec::from_file(&vehicle).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    for (label, circuit) in [
        ("all valves", CircuitEdits::default()),
        ("no valves", CircuitEdits::no_valves()),
    ] {
        let sc = DqqScenario {
            t_end_s: t_end,
            circuit,
            ..Default::default()
        };
        let sc = DqqScenario {
            solver: SolverSettings { rtol, ..sc.solver },
            ..sc
        };
        let setup = match DqqSetup::new(&spec, &sc) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{label}: {e}");
                continue;
            }
        };
        let mut last_print = 0.0;
        let res = setup.run(&mut |t: f64, row: &[f64]| {
            if t - last_print >= 5.0 {
                last_print = t;
                let nw = setup.wheels().len();
                let dqq: Vec<String> = row[1 + nw..1 + 2 * nw]
                    .iter()
                    .map(|v| format!("{v:+.3}"))
                    .collect();
                eprintln!("  t = {t:5.1} s  ΔQ/Q = [{}]", dqq.join(", "));
            }
            Ok(())
        });
        match res {
            Ok(r) => {
                println!(
                    "{label}: ΔQ/Q max = {:.4} at t = {:.1} s (EN 14363 limit {EN14363_DQQ_LIMIT}: {})",
                    r.dqq_max,
                    r.dqq_max_time_s,
                    if r.dqq_max <= EN14363_DQQ_LIMIT {
                        "pass"
                    } else {
                        "fail"
                    }
                );
                for ((w, q0), m) in r.wheels.iter().zip(&r.q0_n).zip(&r.dqq_max_per_wheel) {
                    println!("  {w:26} Q0 = {q0:8.1} N  max |ΔQ/Q| = {m:.4}");
                }
                println!(
                    "  air injected {:.6} kg, exhausted {:.6} kg, balance error {:.3e} kg",
                    r.air_injected_kg,
                    r.air_exhausted_kg,
                    r.air_balance_error_kg()
                );
                println!(
                    "  {:.1} s simulated in {:.2} s wall: real-time factor {:.1}; {} steps, {} Jacobians",
                    r.t_end_s,
                    r.wall_time_s,
                    r.t_end_s / r.wall_time_s,
                    r.stats.steps,
                    r.stats.jacobian_evals
                );
            }
            Err(e) => println!("{label}: {e}"),
        }
    }
}
