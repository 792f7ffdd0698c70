//! Full runs of the running-car scenarios on the reference car (`vehicles/metro_reference.toml`,
//! one core): the curve passing of thesis §4.2.2 for h_eq ∈ {0, 1, 10, 1e4} W/K without and with
//! the valves (Fig. 4.11–4.12, Table 4.3), and the 100 s comfort test of §4.2.4 at 10 and
//! 20 m/s. Prints the roll angles, the air injected, the ISO 2631-1 weighted r.m.s. floor
//! accelerations and the real-time factor of each run.
//!
//! `cargo bench -p pneumetro-experiment --bench track_runs` runs everything (several minutes);
//! `-- curve` or `-- comfort` runs one part, `-- quick` one curve and one 20 m/s comfort run; `t_end=SECONDS` shortens every run.

use pneumetro_comfort::Weighting;
use pneumetro_comfort::metrics::{EvaluationOptions, evaluate_axis};
use pneumetro_experiment::experiments::comfort::floor_sensors::{ComfortRunScenario, run_comfort};
use pneumetro_experiment::experiments::curve::curve_metrics::CurveScenario;
use pneumetro_track::Track;
use pneumetro_vehicle::VehicleSpec;
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

fn root(p: &str) -> String {
    format!("{}/../../{p}", env!("CARGO_MANIFEST_DIR"))
}

/// `novalves`, `polach`, `rtol=X`, `atol=X`, `speed=X`, `start=X`, `mu=X` change the runs.
fn tune(
    run: &mut pneumetro_experiment::experiments::running_car::TrackRunScenario,
    args: &[String],
) {
    for a in args {
        if a == "novalves" {
            run.valves = false;
        } else if a == "polach" {
            run.creep_law = pneumetro_wheelrail::CreepLaw::Polach;
        } else if let Some(v) = a.strip_prefix("rtol=").and_then(|v| v.parse().ok()) {
            run.rtol = v;
        } else if let Some(v) = a.strip_prefix("speed=").and_then(|v| v.parse().ok()) {
            run.speed_m_per_s = v;
        } else if let Some(v) = a.strip_prefix("mu=").and_then(|v| v.parse().ok()) {
            run.friction = v;
        } else if let Some(v) = a.strip_prefix("start=").and_then(|v| v.parse().ok()) {
            run.start_m = v;
        } else if let Some(v) = a.strip_prefix("atol=").and_then(|v| v.parse().ok()) {
            run.atol_mechanics = v;
        }
    }
}

/// Writes every channel of a curve run to the CSV file `path` (a look at a failed run).
fn dump(spec: &VehicleSpec, sc: &CurveScenario, path: &str) {
    use std::io::Write;
    let setup =
        pneumetro_experiment::experiments::curve::curve_metrics::CurveSetup::new(spec, sc).unwrap();
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    let names: Vec<&str> = setup.run.channels().iter().map(|c| c.0.as_str()).collect();
    writeln!(f, "t_s,{}", names.join(",")).unwrap();
    let r = setup.run(&mut |t, row| {
        let v: Vec<String> = row.iter().map(|x| format!("{x:.6e}")).collect();
        writeln!(f, "{t},{}", v.join(",")).map_err(|e| e.to_string())
    });
    println!(
        "dump to {path}: roll max {} rad, {:?}",
        r.0.roll_angle_max_rad,
        r.1.err()
    );
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let want = |p: &str| args.is_empty() || args.iter().any(|a| a == p);
    let quick = args.iter().any(|a| a == "quick");
    // `t_end=SECONDS` shortens every run (a look at the first seconds)
    let t_end: Option<f64> = args
        .iter()
        .find_map(|a| a.strip_prefix("t_end=").and_then(|v| v.parse().ok()));
    let spec = VehicleSpec::from_file(Path::new(&root("vehicles/metro_reference.toml"))).unwrap();
    if args.iter().any(|a| a == "frames") {
        let track = Track::from_file(root("tracks/thesis_curve_r100.toml")).unwrap();
        for s in [0.0, 60.0, 100.0, 200.0, 300.0, 500.0] {
            let (a, b) = (track.frame(s - 0.01), track.frame(s + 0.01));
            let d = [
                b.position_m[0] - a.position_m[0],
                b.position_m[1] - a.position_m[1],
            ];
            println!(
                "s {s}: heading {:.5}, tangent direction {:.5}, |d|/0.02 {:.5}, κ {:.5}",
                track.frame(s).heading_rad,
                d[1].atan2(d[0]),
                (d[0] * d[0] + d[1] * d[1]).sqrt() / 0.02,
                track.frame(s).curvature_per_m
            );
        }
        return;
    }
    if want("curve") || quick {
        let track = Arc::new(Track::from_file(root("tracks/thesis_curve_r100.toml")).unwrap());
        println!(
            "curve R 100 m at 10 m/s (thesis §4.2.2), Table 4.3: 0.049 / 0.052 / 0.067 / 0.072 kg"
        );
        let cases: Vec<(bool, f64)> = if quick {
            vec![(true, 10.0)]
        } else {
            [false, true]
                .iter()
                .flat_map(|&v| [0.0, 1.0, 10.0, 1e4].map(|h| (v, h)))
                .collect()
        };
        for (valves, h) in cases {
            let mut sc = CurveScenario::thesis(track.clone());
            sc.run.valves = valves;
            sc.run.heat_transfer_w_per_k = Some(h);
            if let Some(t) = t_end {
                sc.run.t_end_s = t;
            }
            tune(&mut sc.run, &args);
            let wall = Instant::now();
            if let Some(path) = args.iter().find_map(|a| a.strip_prefix("dump=")) {
                dump(&spec, &sc, path);
                continue;
            }
            let setup =
                match pneumetro_experiment::experiments::curve::curve_metrics::CurveSetup::new(
                    &spec, &sc,
                ) {
                    Ok(s) => s,
                    Err(e) => {
                        println!("valves {valves} h_eq {h:.0e}: {e}");
                        continue;
                    }
                };
            let setup_s = wall.elapsed().as_secs_f64();
            let (s, r) = setup.run(&mut |_, _| Ok(()));
            let run_s = wall.elapsed().as_secs_f64() - setup_s;
            let t_reached = s.roll_history.last().map(|p| p.0).unwrap_or(0.0);
            println!(
                "valves {valves:5} h_eq {h:7.0e} W/K: roll max {:.4} rad, at arc start {:.4}, at arc end {:.4}; air injected in curve entry {:.4} kg (total {:.4}, balance error {:.1e} kg); Y/Q max {:.3}; {t_reached:.1} s simulated in {run_s:.2} s → {:.1} × real time (set-up {setup_s:.2} s); {}",
                s.roll_angle_max_rad,
                s.roll_angle_arc_start_rad,
                s.roll_angle_end_of_curve_rad,
                s.air_injected_kg,
                s.air_injected_total_kg,
                s.air_balance_error_kg,
                s.y_over_q_max,
                t_reached / run_s,
                match r {
                    Ok(r) => r.stats.to_string(),
                    Err(e) => format!("FAILED: {e}"),
                }
            );
        }
    }
    if want("comfort") || quick {
        let track = Arc::new(Track::from_file(root("tracks/thesis_comfort_ore_low.toml")).unwrap());
        let speeds: &[f64] = if quick { &[20.0] } else { &[10.0, 20.0] };
        for &v in speeds {
            let mut sc = ComfortRunScenario::thesis(track.clone(), v, 100.0);
            if let Some(t) = t_end {
                sc.run.t_end_s = t.max(sc.warm_up_s + 1.0);
            }
            tune(&mut sc.run, &args);
            match run_comfort(&spec, &sc) {
                Ok((series, r)) => {
                    let options = EvaluationOptions {
                        warm_up_s: sc.warm_up_s,
                        ..EvaluationOptions::default()
                    };
                    let g = spec.gravity_m_per_s2;
                    let aw = |x: &[f64], w: Weighting, offset: f64| {
                        let x: Vec<f64> = x.iter().map(|a| a - offset).collect();
                        evaluate_axis("floor", &x, sc.sample_rate_hz(), w, &options)
                            .map(|m| m.a_w_m_s2)
                            .unwrap_or(f64::NAN)
                    };
                    let text: Vec<String> = series
                        .iter()
                        .map(|s| {
                            format!(
                                "{} a_w z (Wk) {:.4} y (Wd) {:.4} m/s²",
                                s.name,
                                aw(&s.xyz_m_per_s2[2], Weighting::Wk, g),
                                aw(&s.xyz_m_per_s2[1], Weighting::Wd, 0.0)
                            )
                        })
                        .collect();
                    println!(
                        "comfort {v} m/s (Table 4.5 centre: {}): {}; {:.1} s simulated in {:.2} s → {:.1} × real time; {}",
                        if v == 10.0 { "0.0836" } else { "0.1587" },
                        text.join(", "),
                        sc.run.t_end_s,
                        r.wall_time_s,
                        sc.run.t_end_s / r.wall_time_s,
                        r.stats
                    );
                }
                Err(e) => println!("comfort {v} m/s: failed: {e}"),
            }
        }
    }
}
