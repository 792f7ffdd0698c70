//! Curve-entry air consumption study (thesis §4.3.1, Table 4.3): runs the curve scenario on a
//! vehicle file for the four h_eq values and prints, per run, the air supplied by the levelling
//! valves to the end of the arc (the `air_injected_kg` metric), over the whole run and the
//! air exhausted, the roll angle, the carbody lateral offset and each bellows+tank pressure
//! change between the start and the end of the arc, the quantities behind the air.
//!
//! `cargo run --release -p pneumetro-experiment --example curve_air -- [VEHICLE.toml] [T_END_S]
//! [H_EQ,H_EQ,...] [valves|no_valves]`
//!
//! `T_END_S` (default 53 s) beyond about 60 s runs through the exit transition and the final
//! straight, where the levelling valves re-inflate the formerly inner bellows.

use pneumetro_experiment::experiments::curve::curve_metrics::{
    CurveMetrics, CurveScenario, CurveSetup,
};
use pneumetro_track::Track;
use pneumetro_vehicle::VehicleSpec;
use std::path::PathBuf;
use std::sync::Arc;

fn main() {
    let mut args = std::env::args().skip(1);
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let vehicle = args
        .next()
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("vehicles/metro_reference.toml"));
    let t_end: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(53.0);
    let h_list: Vec<f64> = args
        .next()
        .map(|s| s.split(',').filter_map(|v| v.parse().ok()).collect())
        .unwrap_or_else(|| vec![0.0, 1.0, 10.0, 1e4]);
    let valves = args.next().map(|s| s != "no_valves").unwrap_or(true);
    let spec = VehicleSpec::from_file(&vehicle).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    let track = Arc::new(
        Track::from_file(root.join("tracks/thesis_curve_r100.toml")).unwrap_or_else(|e| {
            eprintln!("{e}");
            std::process::exit(2)
        }),
    );
    println!(
        "vehicle {}, valves {valves}, t_end {t_end} s",
        vehicle.display()
    );
    for h in h_list {
        let mut sc = CurveScenario::thesis(track.clone());
        sc.run.valves = valves;
        sc.run.heat_transfer_w_per_k = Some(h);
        sc.run.t_end_s = t_end;
        let setup = match CurveSetup::new(&spec, &sc) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("h_eq {h}: {e}");
                continue;
            }
        };
        let names = setup.run.channels().to_vec();
        let pressures: Vec<usize> = names
            .iter()
            .enumerate()
            .filter(|(_, c)| c.0.ends_with("pressure_pa"))
            .map(|(i, _)| i)
            .collect();
        let strokes: Vec<usize> = setup
            .run
            .dae()
            .vehicle()
            .air_springs
            .iter()
            .filter_map(|a| setup.run.channel(&format!("{}.z_m", a.name)))
            .collect();
        let mut stroke_max = vec![0.0_f64; strokes.len()];
        let differential: Vec<usize> = names
            .iter()
            .enumerate()
            .filter(|(_, c)| c.0.starts_with("differential_valve") && c.0.contains("mass_flow"))
            .map(|(i, _)| i)
            .collect();
        let mut differential_max = 0.0_f64;
        let y = setup.run.channel("carbody.y_m");
        let timing = setup.timing;
        let mut metrics = CurveMetrics::new(&setup.run, timing);
        let (mut first, mut at_arc_end): (Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new());
        let res = setup.run.run(&mut |t, row| {
            metrics.push(t, row);
            for &i in &differential {
                differential_max = differential_max.max(row[i].abs());
            }
            for (m, &i) in stroke_max.iter_mut().zip(&strokes) {
                *m = m.max(row[i].abs());
            }
            if first.is_empty() {
                first = row.to_vec();
            }
            if t <= timing.arc_end_s + 1e-9 {
                at_arc_end = row.to_vec();
            }
            Ok(())
        });
        let s = metrics.finish();
        let wall = res.as_ref().map(|r| r.wall_time_s).unwrap_or(f64::NAN);
        if let Err(e) = &res {
            println!("h_eq {h}: integration stopped: {e}");
        }
        println!(
            "h_eq {h:7.0e} W/K: air to arc end {:.4} kg, supplied in the run {:.4} kg, exhausted {:.4} kg; roll arc start {:.5}, max {:.5}, arc end {:.5} rad; carbody y at arc end {:+.4} m; wall {:.0} s",
            s.air_injected_kg,
            s.air_injected_total_kg,
            s.air_exhausted_kg,
            s.roll_angle_arc_start_rad,
            s.roll_angle_max_rad,
            s.roll_angle_end_of_curve_rad,
            y.map(|i| at_arc_end[i]).unwrap_or(f64::NAN),
            wall
        );
        println!("    differential valves: largest flow {differential_max:.2e} kg/s");
        for (&i, m) in strokes.iter().zip(&stroke_max) {
            println!(
                "    {:45} {:+.4} m at the arc end, largest |z| {:.4} m",
                names[i].0, at_arc_end[i], m
            );
        }
        for &i in &pressures {
            println!(
                "    {:45} {:9.0} Pa -> {:9.0} Pa ({:+7.0} Pa)",
                names[i].0,
                first[i],
                at_arc_end[i],
                at_arc_end[i] - first[i]
            );
        }
    }
}
