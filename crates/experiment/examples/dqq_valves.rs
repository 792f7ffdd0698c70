//! Long ΔQ/Q twist runs (thesis §4.3.4, Figs. 4.16–4.19) on one valve set: writes the wheel
//! ΔQ/Q, lever displacements, chamber pressures, valve flows and valve states to a CSV and
//! prints, per lever, its mean and peak-to-peak over the last 20 s and the valve switches.
//!
//! `cargo run --release -p pneumetro-experiment --example dqq_valves -- VEHICLE.toml VALVES T_END_S OUT.csv`
//! with VALVES one of `all`, `no_safety`, `none`.

use pneumetro_experiment::experiments::dqq::standing_car::{DqqScenario, run_dqq};
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::spec::CircuitEdits;
use std::io::Write;
use std::path::PathBuf;

fn main() {
    let mut args = std::env::args().skip(1);
    let vehicle = PathBuf::from(args.next().expect("VEHICLE.toml"));
    let valves = args.next().unwrap_or_else(|| "all".into());
    let t_end: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(60.0);
    let out = args.next().map(PathBuf::from);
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
    let sc = DqqScenario {
        t_end_s: t_end,
        output_interval_s: 0.05,
        circuit,
        ..Default::default()
    };
    let r = match run_dqq(&spec, &sc) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1)
        }
    };
    let keep: Vec<usize> = r
        .channels
        .iter()
        .enumerate()
        .filter(|(_, n)| {
            n.ends_with(".dqq")
                || n.ends_with(".lever_m")
                || (n.ends_with(".pressure_pa") && !n.contains("cell"))
                || n.ends_with("mass_flow_kg_per_s")
                || n.ends_with(".open")
                || n.starts_with("air.")
        })
        .map(|(i, _)| i)
        .collect();
    if let Some(path) = out {
        let mut f = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
        let head: Vec<&str> = keep.iter().map(|&i| r.channels[i].as_str()).collect();
        writeln!(f, "t_s,{}", head.join(",")).unwrap();
        for (t, row) in r.times.iter().zip(&r.samples) {
            let v: Vec<String> = keep.iter().map(|&i| format!("{:.6e}", row[i])).collect();
            writeln!(f, "{t},{}", v.join(",")).unwrap();
        }
    }
    let window = 20.0f64.min(t_end / 3.0);
    let from = r
        .times
        .iter()
        .position(|&t| t >= t_end - window)
        .unwrap_or(0);
    println!(
        "{valves}: ΔQ/Q max {:.4} at {:.1} s; air in {:.4} kg, out {:.4} kg; wall {:.1} s, {} steps",
        r.dqq_max,
        r.dqq_max_time_s,
        r.air_injected_kg,
        r.air_exhausted_kg,
        r.wall_time_s,
        r.stats.steps
    );
    println!("  solver: {}", r.stats);
    for (c, n) in r.channels.iter().enumerate() {
        if !(n.ends_with(".lever_m") || n.ends_with(".dqq") || n.ends_with(".open")) {
            continue;
        }
        let h: Vec<f64> = r.samples[from..].iter().map(|s| s[c]).collect();
        let (lo, hi) = h
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
        let mean = h.iter().sum::<f64>() / h.len() as f64;
        let all: Vec<f64> = r.samples.iter().map(|s| s[c]).collect();
        let switches = all.windows(2).filter(|w| w[0] != w[1]).count();
        if n.ends_with(".open") {
            println!(
                "  {n:40} switches over the run {switches}, last {window} s open fraction {mean:.3}"
            );
        } else {
            println!(
                "  {n:40} last {window} s: mean {mean:+.5}, peak-to-peak {:.5}",
                hi - lo
            );
        }
    }
}
