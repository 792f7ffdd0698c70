//! Solver study of the standing car (ΔQ/Q twist test, thesis §4.2.1): one run with a given
//! valve set, relative tolerance and √Δp regularisation of the orifice laws, printing the
//! real-time factor, ΔQ/Q max, the air balance and the solver counters.
//!
//! `cargo run --release -p pneumetro-vehicle --example dqq_solver_study -- VEHICLE.toml VALVES RTOL [DP_SMALL_PA|-] [T_END_S] [ATOL_MECHANICS]`
//! with VALVES one of `all`, `no_safety`, `none`; DP_SMALL_PA overrides the circuit's
//! `options.dp_small_pa` (`-` or absent: the circuit's value), ATOL_MECHANICS the absolute
//! tolerance of the mechanical coordinates and velocities (default: the scenario's).

use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::dqq::{CircuitEdits, DqqScenario, DqqSetup};
use pneumetro_vehicle::spec::PneumaticEntry;
use std::path::PathBuf;

fn main() {
    let mut args = std::env::args().skip(1);
    let vehicle = PathBuf::from(args.next().expect("VEHICLE.toml"));
    let valves = args.next().unwrap_or_else(|| "all".into());
    let rtol: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(1e-5);
    let dp_small: Option<f64> = args.next().and_then(|s| s.parse().ok());
    let t_end: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(60.0);
    let atol_mechanics: Option<f64> = args.next().and_then(|s| s.parse().ok());
    let mut spec = VehicleSpec::from_file(&vehicle).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    if let Some(dp) = dp_small {
        let entry = spec.pneumatic.clone().expect("a pneumatic vehicle");
        let mut table = match (entry.circuit_file, entry.circuit) {
            (Some(f), None) => pneumetro_vehicle::spec::read_with_extends(&spec.folder.join(f))
                .unwrap_or_else(|e| {
                    eprintln!("{e}");
                    std::process::exit(2)
                }),
            (_, Some(t)) => t,
            _ => panic!("no circuit"),
        };
        let opts = table
            .entry("options")
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        if let toml::Value::Table(o) = opts {
            o.insert("dp_small_pa".into(), dp.into());
        }
        spec.pneumatic = Some(PneumaticEntry {
            circuit_file: None,
            circuit: Some(table),
        });
    }
    let circuit = match valves.as_str() {
        "none" => CircuitEdits::no_valves(),
        "no_safety" => CircuitEdits {
            safety_valves: false,
            ..Default::default()
        },
        _ => CircuitEdits::default(),
    };
    let sc = DqqScenario {
        t_end_s: t_end,
        circuit,
        rtol,
        ..Default::default()
    };
    let sc = DqqScenario {
        atol_mechanics: atol_mechanics.unwrap_or(sc.atol_mechanics),
        ..sc
    };
    let setup = DqqSetup::new(&spec, &sc).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    let dqq_cols: Vec<usize> = setup
        .channels()
        .iter()
        .enumerate()
        .filter(|(_, c)| c.0.ends_with(".dqq"))
        .map(|(k, _)| k)
        .collect();
    let mut at_12 = Vec::new();
    let mut last = Vec::new();
    let result = setup.run(&mut |t, row| {
        let v: Vec<f64> = dqq_cols.iter().map(|&k| row[k]).collect();
        if (t - 12.0).abs() < 1e-9 {
            at_12 = v.clone();
        }
        last = v;
        Ok(())
    });
    let fmt = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.4}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    println!(
        "    ΔQ/Q at 12 s: {}; at the end: {}",
        fmt(&at_12),
        fmt(&last)
    );
    match result {
        Ok(r) => {
            let worst: Vec<String> = r
                .profile
                .worst_error_components(10)
                .into_iter()
                .map(|(i, f)| {
                    let name = r.unknown_names.get(i).map(String::as_str).unwrap_or("?");
                    format!("{name} {:.1} %", 100.0 * f)
                })
                .collect();
            println!(
                "valves {valves} rtol {rtol:e} dp_small {dp_small:?}: {:.1} × real time ({:.0} s in {:.2} s); ΔQ/Q max {:.4} at {:.1} s; air injected {:.5} kg, exhausted {:.5} kg, balance {:.1e} kg; {}",
                r.t_end_s / r.wall_time_s,
                r.t_end_s,
                r.wall_time_s,
                r.dqq_max,
                r.dqq_max_time_s,
                r.air_injected_kg,
                r.air_exhausted_kg,
                r.air_balance_error_kg(),
                r.stats
            );
            println!("    split: {}", r.profile);
            println!("    error test spent on: {}", worst.join(", "));
        }
        Err(e) => {
            println!("valves {valves} rtol {rtol:e} dp_small {dp_small:?}: failed: {e}");
            for (i, n) in setup.dae().unknown_names().iter().enumerate() {
                println!("  y[{i}] {n}");
            }
        }
    }
}
