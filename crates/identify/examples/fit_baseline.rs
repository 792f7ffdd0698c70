//! Fits the baseline rig model to a dataset and prints estimates, standard errors,
//! identifiability flags, the objective per test and the wall time.
//!
//! `cargo run --release -p pneumetro-identify --example fit_baseline [DATASET_DIR]`
//! (DATASET_DIR defaults to the repository's `examples/data/bench_example`).

use pneumetro_identify::dataset::Dataset;
use pneumetro_identify::model::Numerics;
use pneumetro_identify::reduce::reduce_dataset;
use pneumetro_identify::stats::{LmOptions, Problem, Transform, levenberg_marquardt, uncertainty};
use pneumetro_identify::workflow::baseline::baseline_objective;
use std::path::PathBuf;

fn main() {
    let dir = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../examples/data/bench_example"
            ))
        });
    let t0 = std::time::Instant::now();
    let ds = Dataset::load(&dir).unwrap_or_else(|e| panic!("{e}"));
    let red = reduce_dataset(&ds).unwrap_or_else(|e| panic!("{e}"));
    let obj = baseline_objective(&ds, &red, Numerics::model());
    let th0: Vec<f64> = obj.defs.iter().map(|d| d.start).collect();
    let t1 = std::time::Instant::now();
    let r0 = obj.residuals(&th0).expect("initial evaluation");
    println!(
        "initial J = {:.4e} over {} residuals; one evaluation {:.2} s",
        r0.iter().map(|v| v * v).sum::<f64>(),
        r0.len(),
        t1.elapsed().as_secs_f64()
    );
    let tr: Vec<Transform> = obj
        .defs
        .iter()
        .map(|d| Transform::for_bounds(d.lower, d.upper))
        .collect();
    let fit = levenberg_marquardt(
        &obj,
        &tr,
        &th0,
        &LmOptions {
            max_iterations: 30,
            ..Default::default()
        },
    )
    .expect("fit");
    let names: Vec<String> = obj.defs.iter().map(|d| d.name.clone()).collect();
    let u = uncertainty(&fit.jacobian, &names);
    println!(
        "J = {:.4e} (N = {}), {} iterations, {} evaluations, converged {}",
        fit.objective,
        fit.residuals.len(),
        fit.iterations,
        fit.evaluations,
        fit.converged
    );
    for (k, d) in obj.defs.iter().enumerate() {
        println!(
            "{:<24} {:>12.5e} ± {:>10.3e} {:<5} {}",
            d.name,
            fit.theta[k],
            u.se[k],
            d.unit,
            if u.non_identifiable[k] {
                &u.reasons[k]
            } else {
                ""
            }
        );
    }
    println!("condition {:.3e}", u.condition);
    for b in &obj.blocks {
        let j: f64 = fit.residuals[b.offset..b.offset + b.len]
            .iter()
            .map(|v| v * v)
            .sum();
        println!(
            "{:<34} n={:>5} J={:>12.1} J/n={:>8.2}",
            ds.manifest.tests[b.test].id,
            b.len,
            j,
            j / b.len as f64
        );
    }
    use pneumetro_identify::workflow::objective::BlockData;
    println!("sine channels: measured |.| and phase (deg) vs baseline model");
    for b in &obj.blocks {
        if let BlockData::Sine {
            channels,
            frequency_hz,
            ..
        } = &b.data
        {
            let mut line = format!("{:<32} {:>5.2}", ds.manifest.tests[b.test].id, frequency_hz);
            for (i, c) in channels.iter().enumerate() {
                let re = c.value.re + fit.residuals[b.offset + 2 * i] * c.sigma;
                let im = c.value.im + fit.residuals[b.offset + 2 * i + 1] * c.sigma;
                let m = nalgebra::Complex::new(re, im);
                line += &format!(
                    " | {} {:.4e} {:7.2} / {:.4e} {:7.2}",
                    &c.name[..2],
                    c.value.norm(),
                    c.value.arg().to_degrees(),
                    m.norm(),
                    m.arg().to_degrees()
                );
            }
            println!("{line}");
        }
    }
    println!("wall time {:.1} s", t0.elapsed().as_secs_f64());
}
