//! One comfort run (ORE B176 low track, FASTSIM, reference car) of a chosen length, printing
//! the solver counters, the wall-time split, the a_w z at the three floor points and a bitwise
//! fingerprint of every floor sample: a short case to profile the running car's residual with
//! callgrind or perf, and to check that a speed change leaves the results bit for bit alone.
//!
//! `cargo run --release -p pneumetro-experiment --example comfort_profile -- [duration_s] [speed_m_per_s]`
//! (defaults 15 s after the 5 s warm-up, 20 m/s).

use pneumetro_experiment::experiments::comfort::floor_sensors::{ComfortRunScenario, run_comfort};
use pneumetro_vehicle::VehicleSpec;
use std::path::Path;
use std::sync::Arc;

fn root(p: &str) -> String {
    format!("{}/../../{p}", env!("CARGO_MANIFEST_DIR"))
}

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let duration_s = args.first().copied().unwrap_or(15.0);
    let speed = args.get(1).copied().unwrap_or(20.0);
    let spec = VehicleSpec::from_file(Path::new(&root("vehicles/metro_reference.toml")))
        .expect("reference vehicle");
    let track = Arc::new(
        pneumetro_track::Track::from_file(root("tracks/thesis_comfort_ore_low.toml"))
            .expect("comfort track"),
    );
    let sc = ComfortRunScenario::thesis(track, speed, duration_s);
    let (series, r) = run_comfort(&spec, &sc).expect("comfort run");
    let g = spec.gravity_m_per_s2;
    let options = pneumetro_comfort::metrics::EvaluationOptions {
        warm_up_s: sc.warm_up_s,
        ..Default::default()
    };
    // a bitwise fingerprint of every floor-sensor sample, to compare builds
    let mut fingerprint = 0u64;
    for s in &series {
        for axis in &s.xyz_m_per_s2 {
            for a in axis {
                fingerprint = fingerprint.rotate_left(5) ^ a.to_bits();
            }
        }
    }
    println!("floor samples fingerprint {fingerprint:016x}");
    for s in &series {
        let z: Vec<f64> = s.xyz_m_per_s2[2].iter().map(|a| a - g).collect();
        let a = pneumetro_comfort::metrics::evaluate_axis(
            "floor",
            &z,
            sc.sample_rate_hz(),
            pneumetro_comfort::Weighting::Wk,
            &options,
        )
        .map(|m| m.a_w_m_s2)
        .unwrap_or(f64::NAN);
        println!("a_w z {} {a:.9} m/s²", s.name);
    }
    println!(
        "{:.1} × real time ({:.0} s in {:.2} s); {}",
        sc.run.t_end_s / r.wall_time_s,
        sc.run.t_end_s,
        r.wall_time_s,
        r.stats
    );
    println!("split: {}", r.profile);
}
