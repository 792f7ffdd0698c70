//! Solver study of the standing car (ΔQ/Q twist test, thesis §4.2.1): one run with a given
//! valve set, relative tolerance and √Δp regularisation of the orifice laws, printing the
//! real-time factor, ΔQ/Q max, the air balance and the solver counters.
//!
//! `cargo run --release -p pneumetro-experiment --example dqq_solver_study -- VEHICLE.toml VALVES RTOL [DP_SMALL_PA|-] [T_END_S] [ATOL_MECHANICS] [BOGIE_RATE_FACTOR] [WHEELSET_RATE_FACTOR] [MAX_NEWTON_ITERS]`
//! with VALVES one of `all`, `no_safety`, `none`; DP_SMALL_PA sets the circuit's
//! `options.dp_small_pa` for the run (`-` or absent: the scenario's default), ATOL_MECHANICS the absolute
//! tolerance of the mechanical coordinates and velocities (default: the scenario's),
//! BOGIE_RATE_FACTOR and WHEELSET_RATE_FACTOR the factors on it for the bogie and wheelset
//! velocities and MAX_NEWTON_ITERS the Newton iterations per step (default: the scenario's;
//! `-` keeps any of them). It
//! also prints the root firings per root function and, per 5 s of simulated time, the steps,
//! Jacobians, failures and events with the unknowns the error test was spent on there.

use pneumetro_experiment::experiments::dqq::standing_car::{DqqScenario, DqqSetup};
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::spec::CircuitEdits;
use std::path::PathBuf;

fn main() {
    let mut args = std::env::args().skip(1);
    let vehicle = PathBuf::from(args.next().expect("VEHICLE.toml"));
    let valves = args.next().unwrap_or_else(|| "all".into());
    let rtol: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(1e-5);
    let dp_small: Option<f64> = args.next().and_then(|s| s.parse().ok());
    let t_end: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(60.0);
    let atol_mechanics: Option<f64> = args.next().and_then(|s| s.parse().ok());
    let bogie_factor: Option<f64> = args.next().and_then(|s| s.parse().ok());
    let wheelset_factor: Option<f64> = args.next().and_then(|s| s.parse().ok());
    let max_newton_iters: Option<usize> = args.next().and_then(|s| s.parse().ok());
    let spec = VehicleSpec::from_file(&vehicle).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    let circuit = match valves.as_str() {
        "none" => CircuitEdits::no_valves(),
        "no_safety" => CircuitEdits {
            safety_valves: false,
            ..Default::default()
        },
        _ => CircuitEdits::default(),
    };
    let mut sc = DqqScenario {
        t_end_s: t_end,
        circuit,
        ..Default::default()
    };
    let s = &mut sc.solver;
    s.rtol = rtol;
    s.atol_mechanics = atol_mechanics.unwrap_or(s.atol_mechanics);
    s.orifice_dp_small_pa = dp_small.or(s.orifice_dp_small_pa);
    s.bogie_rate_atol_factor = bogie_factor.unwrap_or(s.bogie_rate_atol_factor);
    s.wheelset_rate_atol_factor = wheelset_factor.unwrap_or(s.wheelset_rate_atol_factor);
    s.max_newton_iters = max_newton_iters.unwrap_or(s.max_newton_iters);
    let setup = DqqSetup::new(&spec, &sc).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    {
        use pneumetro_dae::Dae;
        let dae = setup.dae();
        let p = dae.pattern();
        let n = p.dim();
        let names = dae.unknown_names();
        let mut row_nnz = vec![0usize; n];
        for &r in p.row_idx() {
            row_nnz[r] += 1;
        }
        let mut rows: Vec<usize> = (0..n).collect();
        rows.sort_by(|a, b| row_nnz[*b].cmp(&row_nnz[*a]));
        let top: Vec<String> = rows
            .iter()
            .take(8)
            .map(|&r| format!("{} {}", names[r], row_nnz[r]))
            .collect();
        println!(
            "    pattern: n {n}, nnz {}; densest rows: {}",
            p.nnz(),
            top.join(", ")
        );
    }
    let dqq_cols: Vec<usize> = setup
        .channels()
        .iter()
        .enumerate()
        .filter(|(_, c)| c.0.ends_with(".dqq"))
        .map(|(k, _)| k)
        .collect();
    let mut at_12 = Vec::new();
    let mut last = Vec::new();
    let result = setup.run(&mut |t: f64, row: &[f64]| {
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
                "valves {valves} rtol {rtol:e} dp_small {dp_small:?}: {:.1} × real time ({:.0} s in {:.2} s); ΔQ/Q max {:.5} at {:.1} s; air injected {:.5} kg, exhausted {:.5} kg, balance {:.1e} kg; {}",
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
            let fired: Vec<String> = r
                .root_names
                .iter()
                .zip(&r.stats.root_firings)
                .filter(|(_, n)| **n > 0)
                .map(|(name, n)| format!("{name} {n}"))
                .collect();
            println!("    root firings: {}", fired.join(", "));
            // where in the run the work goes: counters per `BIN_S` of simulated time, and the
            // unknowns the error test is spent on there
            const BIN_S: f64 = 5.0;
            println!(
                "    per {BIN_S} s: t_end steps mean_h_ms jac LU conv_fails err_fails events roots | error test spent on"
            );
            let mut prev: Option<
                &pneumetro_experiment::experiments::dqq::standing_car::DqqProgress,
            > = None;
            let mut t_prev = 0.0;
            for (k, p) in r.progress.iter().enumerate() {
                let last = k + 1 == r.progress.len();
                if !last && p.t_s < t_prev + BIN_S - 1e-9 {
                    continue;
                }
                let zero = pneumetro_dae::SolverStats::default();
                let (s0, e0) = prev.map_or((&zero, None), |q| (&q.stats, Some(&q.error_share)));
                let s = &p.stats;
                let steps = s.steps - s0.steps;
                let shares: Vec<f64> = p
                    .error_share
                    .iter()
                    .enumerate()
                    .map(|(i, v)| v - e0.map_or(0.0, |e| e[i]))
                    .collect();
                let total: f64 = shares.iter().sum();
                let mut order: Vec<usize> = (0..shares.len()).collect();
                order.sort_by(|a, b| shares[*b].total_cmp(&shares[*a]));
                let top: Vec<String> = order
                    .iter()
                    .take(3)
                    .map(|&i| {
                        let name = r.unknown_names.get(i).map(String::as_str).unwrap_or("?");
                        format!("{name} {:.0} %", 100.0 * shares[i] / total.max(1e-300))
                    })
                    .collect();
                println!(
                    "    {:5.1} {steps:6} {:8.3} {:4} {:4} {:3} {:4} {:4} {:6} | {}",
                    p.t_s,
                    1e3 * (p.t_s - t_prev) / steps.max(1) as f64,
                    s.jacobian_evals - s0.jacobian_evals,
                    s.lu_factorizations - s0.lu_factorizations,
                    s.newton_conv_fails - s0.newton_conv_fails,
                    s.error_test_fails - s0.error_test_fails,
                    s.events - s0.events,
                    s.root_evals - s0.root_evals,
                    top.join(", ")
                );
                prev = Some(p);
                t_prev = p.t_s;
            }
        }
        Err(e) => {
            println!("valves {valves} rtol {rtol:e} dp_small {dp_small:?}: failed: {e}");
            for (i, n) in setup.dae().unknown_names().iter().enumerate() {
                println!("  y[{i}] {n}");
            }
        }
    }
}
