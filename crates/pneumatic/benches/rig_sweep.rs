//! The Table 2.1 sweep of the issue: 40 log-spaced frequencies from 0.1 to 30 Hz, 10 mm, each
//! rig model (the discretised pipe with 40 cells), integrated by the project's BDF; prints
//! simulated seconds per wall second per model. Both chambers exchange heat with h_eq = 10 W/K
//! (the setting of Fig. 2.18): without exchange the energy-conserving models heat the air by
//! hundreds of kelvin over a dwell (Fig. 2.10) and never reach a steady state. With `--features ida` the same dwells are also
//! integrated by SUNDIALS IDA (same residual, rtol and atol) and the wall-time ratio is printed.
//!
//!     cargo bench -p pneumetro-pneumatic --bench rig_sweep
//!     cargo bench -p pneumetro-pneumatic --bench rig_sweep --features ida
//!     cargo bench -p pneumetro-pneumatic --bench rig_sweep -- discretised   (only these models)

use std::path::PathBuf;
use std::time::Instant;

use pneumetro_pneumatic::rig::*;

#[cfg(feature = "ida")]
#[path = "../../dae/benches/ida.rs"]
#[allow(dead_code)]
mod ida;

fn main() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../vehicles/rigs/thesis_ch2_benchmark.toml");
    let file = path.display().to_string();
    let spec = RigSpec::from_file(&path).unwrap();
    let freqs = parse_frequencies("0.1:30:40").unwrap();
    let solve = SolveSettings::default();
    let dwell = DwellSettings::default();
    println!(
        "Table 2.1 rig, 10 mm, 40 frequencies 0.1-30 Hz (log), h_eq 10 W/K, settle <= {} s, one core",
        dwell.max_settle_time_s
    );
    println!(
        "{:<28} {:>6} {:>7} {:>11} {:>9} {:>12} {:>9} {:>10}",
        "model", "rtol", "dwells", "simulated_s", "wall_s", "sim_per_wall", "steps", "res_evals"
    );
    let mut lumped_worst = f64::INFINITY;
    let mut cases: Vec<(RigModel, f64)> = RigModel::ALL.iter().map(|&m| (m, 1e-6)).collect();
    cases.push((RigModel::Discretised, 1e-5));
    let only: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    cases.retain(|(m, _)| only.is_empty() || only.iter().any(|o| o == m.name()));
    for (model, rtol) in cases {
        let solve = SolveSettings {
            rtol,
            atol_fraction: rtol,
            ..solve
        };
        let opts = RigOptions {
            cells: (model == RigModel::Discretised).then_some(40),
            heat_transfer_w_per_k: Some(10.0),
            ..Default::default()
        };
        let plant = Plant::of(&spec.compile(&file, model, &opts).unwrap());
        let wall = Instant::now();
        let (mut sim, mut steps, mut res) = (0.0, 0u64, 0u64);
        let mut durations = Vec::new();
        for &f in &freqs {
            let p = sine_dwell(&plant, &[], 0.01, f, &solve, &dwell).unwrap();
            sim += p.simulated_s;
            steps += p.stats.steps;
            res += p.stats.residual_evals + p.stats.jacobian_residual_evals;
            durations.push((f, p.simulated_s));
        }
        let w = wall.elapsed().as_secs_f64();
        println!(
            "{:<28} {:>6.0e} {:>7} {:>11.1} {:>9.3} {:>12.0} {:>9} {:>10}",
            model.name(),
            rtol,
            freqs.len(),
            sim,
            w,
            sim / w,
            steps,
            res
        );
        if model != RigModel::Discretised {
            lumped_worst = lumped_worst.min(sim / w);
        }
        #[cfg(feature = "ida")]
        compare_with_ida(&plant, &durations, &solve);
        #[cfg(not(feature = "ida"))]
        let _ = durations;
    }
    println!(
        "slowest lumped model: {lumped_worst:.0}x real time (target >= 1000x); discretised target >= 50x"
    );
}

/// Integrates each dwell's simulated time once with our BDF and once with IDA (no sampling).
#[cfg(feature = "ida")]
fn compare_with_ida(plant: &Plant, durations: &[(f64, f64)], solve: &SolveSettings) {
    use pneumetro_dae::Dae;
    let (mut ours, mut theirs) = (0.0, 0.0);
    for &(f, t_end) in durations {
        let motion = Motion::Sine {
            amplitude_m: 0.01,
            frequency_hz: f,
            ramp_periods: 1.0,
        };
        let system = RigSystem::new(plant.clone(), motion.clone(), vec![]);
        let mut ws = system.workspace();
        let (y0, yp0) = system.initial_state(&mut ws).unwrap();
        let atol: Vec<f64> = system
            .unknown_scales(&y0)
            .iter()
            .map(|s| s * solve.atol_fraction)
            .collect();
        let t = Instant::now();
        let mut run = RigRun::start(
            RigSystem::new(plant.clone(), motion.clone(), vec![]),
            solve,
            0.25 / f,
            "bdf",
        )
        .unwrap();
        let periods = (t_end * f).ceil() as usize;
        for k in 1..=periods {
            run.advance_to((k as f64 / f).min(t_end)).unwrap();
        }
        ours += t.elapsed().as_secs_f64();
        let r = ida::run(
            &system, solve.rtol, &atol, 0.0, &y0, &yp0, t_end, false, false,
        )
        .unwrap();
        theirs += r.seconds;
    }
    println!(
        "    same dwells, no sampling: BDF {ours:.3} s, IDA {theirs:.3} s, IDA/BDF wall-time ratio {:.2}",
        theirs / ours
    );
}
