//! Comfort test (thesis §4.2.4; Tables 4.5 and 4.8) on the reference car: straight track with
//! ORE B176 low-level vertical and cross-level irregularities (`tracks/thesis_comfort_ore_low.toml`),
//! ISO 2631-1 Wk-weighted r.m.s. of the vertical floor acceleration (crates/comfort).
//!
//! To keep the test short the evaluated duration is 20 s instead of the thesis's 100 s (after
//! the 5 s warm-up); the full runs are `cargo bench -p pneumetro-experiment --bench track_runs --
//! comfort` and `pneumetro run comfort`.

use pneumetro_comfort::Weighting;
use pneumetro_comfort::metrics::{EvaluationOptions, evaluate_axis};
use pneumetro_experiment::experiments::comfort::floor_sensors::{
    ComfortRunScenario, ComfortRunSetup, run_comfort,
};
use pneumetro_track::Track;
use pneumetro_vehicle::VehicleSpec;
use std::path::PathBuf;
use std::sync::Arc;

fn spec() -> VehicleSpec {
    VehicleSpec::from_file(&PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    )))
    .unwrap()
}

fn track() -> Arc<Track> {
    Arc::new(
        Track::from_file(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../tracks/thesis_comfort_ore_low.toml"
        ))
        .unwrap(),
    )
}

/// a_w (m/s²) of the vertical (Wk) floor acceleration at centre, front, rear and of the lateral
/// (Wd) one at the centre.
fn weighted_rms(speed: f64, duration_s: f64) -> [f64; 4] {
    let sc = ComfortRunScenario::thesis(track(), speed, duration_s);
    let (series, r) = run_comfort(&spec(), &sc).unwrap();
    let options = EvaluationOptions {
        warm_up_s: sc.warm_up_s,
        ..EvaluationOptions::default()
    };
    let fs = sc.sample_rate_hz();
    let g = spec().gravity_m_per_s2;
    let point = |name: &str| series.iter().find(|s| s.name == name).unwrap();
    let aw = |name: &str, axis: usize, w: Weighting| {
        let s = point(name);
        let x: Vec<f64> = s.xyz_m_per_s2[axis]
            .iter()
            .map(|a| if axis == 2 { a - g } else { *a })
            .collect();
        evaluate_axis(name, &x, fs, w, &options).unwrap().a_w_m_s2
    };
    let out = [
        aw("floor_centre", 2, Weighting::Wk),
        aw("floor_front", 2, Weighting::Wk),
        aw("floor_rear", 2, Weighting::Wk),
        aw("floor_centre", 1, Weighting::Wd),
    ];
    println!(
        "{speed} m/s, {duration_s} s evaluated: a_w z centre {:.4}, front {:.4}, rear {:.4}, y centre {:.4} m/s²; {:.1} x real time; {}",
        out[0],
        out[1],
        out[2],
        out[3],
        sc.run.t_end_s / r.wall_time_s,
        r.stats
    );
    let balance =
        (r.air_stored_kg[1] - r.air_stored_kg[0]) - (r.air_injected_kg - r.air_exhausted_kg);
    assert!(balance.abs() < 1e-9, "air balance {balance} kg");
    out
}

#[test]
fn weighted_floor_accelerations_are_of_the_thesis_order_and_grow_with_speed() {
    // Table 4.5 (reference car, 9 mm orifice, carbody centre): 0.0836 m/s² at 10 m/s,
    // 0.1587 m/s² at 20 m/s; Table 4.8 (all morphologies): 0.076 … 0.31 m/s². The thesis does
    // not state its track spectrum; ORE B176 low, the smoothest ORE level, gives values 3.9
    // (10 m/s) and 2.8 (20 m/s) times lower over 100 s (ORE B176 high gives 1.5 and 1.7 times
    // the low level, FRA class 6 1.4 and 1.5 times, FRA 5 3.2 and 4.3 times: no level matches
    // both speeds, `cargo run --release -p pneumetro-experiment --example comfort_bands`), so the
    // check is the order of magnitude — within a factor 4 of Table 4.5 at the same speed — and
    // the growth with speed of Table 4.5.
    let slow = weighted_rms(10.0, 20.0);
    let fast = weighted_rms(20.0, 20.0);
    for (v, aw, table) in [(10.0, slow, 0.0836), (20.0, fast, 0.1587)] {
        assert!(
            aw[0] > table / 4.0 && aw[0] < 4.0 * table,
            "{v} m/s: a_w z centre {} m/s² vs Table 4.5 {table} m/s²",
            aw[0]
        );
        for a in aw {
            assert!(a.is_finite() && a > 1e-3 && a < 1.0, "{v} m/s: {aw:?}");
        }
    }
    for k in 0..4 {
        assert!(fast[k] > slow[k], "20 m/s {fast:?} vs 10 m/s {slow:?}");
    }
}

#[test]
fn floor_sensors_sampled_between_result_rows_are_those_of_full_rows() {
    // 3 s at 20 m/s: sensors at 200 Hz with full rows every 0.05 s, against full rows at
    // 200 Hz. The integrator stops at the same times, so every floor sample must be the same
    // number, and the full rows must fall on every tenth sensor time.
    let mut light = ComfortRunScenario::thesis(track(), 20.0, 0.0);
    light.warm_up_s = 0.0;
    light.run.t_end_s = 3.0;
    let mut full = light.clone();
    full.run.output_interval_s = 0.005;
    full.run.sensor_interval_s = None;
    let spec = spec();
    let mut rows_light = Vec::new();
    let setup = ComfortRunSetup::new(&spec, &light).unwrap();
    let (series_light, _) = setup
        .run(&mut |t, _| {
            rows_light.push(t);
            Ok(())
        })
        .unwrap();
    let (series_full, _) = run_comfort(&spec, &full).unwrap();
    assert_eq!(rows_light.len(), 61, "t = 0 and every 0.05 s to 3 s");
    assert!((rows_light[60] - 3.0).abs() < 1e-12);
    assert_eq!(
        series_light.len(),
        3,
        "floor_centre, floor_front, floor_rear"
    );
    for (a, b) in series_light.iter().zip(&series_full) {
        assert_eq!(a.name, b.name);
        for axis in 0..3 {
            assert_eq!(a.xyz_m_per_s2[axis].len(), 601, "t = 0 and every 5 ms");
            assert_eq!(
                a.xyz_m_per_s2[axis], b.xyz_m_per_s2[axis],
                "{} axis {axis}",
                a.name
            );
        }
    }
}
