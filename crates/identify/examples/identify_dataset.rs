//! Runs the identification workflow on a dataset and prints the decision path, the verdict
//! and the wall time (the benchmark of the issue: target ≤ 5 min on 2 cores for the bench
//! example).
//!
//! `cargo run --release -p pneumetro-identify --example identify_dataset [DATASET_DIR [OUT_DIR]]`
//! (DATASET_DIR defaults to the repository's `examples/data/bench_example`).

use pneumetro_identify::dataset::Dataset;
use pneumetro_identify::workflow::{IdentifyOptions, identify};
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
    let run = identify(
        &ds,
        &IdentifyOptions {
            verbose: true,
            ..Default::default()
        },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let d = &run.diagnosis;
    for p in &d.decision_path {
        println!("{p}");
    }
    println!("verdict: {}", d.verdict);
    for a in &d.accepted {
        println!(
            "accepted {} {:?} ci95 {:?}",
            a.mechanism, a.parameters, a.ci95
        );
    }
    println!("held-out error ratio {:.4}", d.gain.heldout_error_ratio);
    for st in &d.stage_times {
        println!("stage {:<50} {:8.1} s", st.stage, st.wall_s);
    }
    if let Some(out) = std::env::args().nth(2) {
        pneumetro_identify::report::write_report(
            std::path::Path::new(&out),
            &ds,
            &run.reductions,
            d,
            run.baseline_fit(),
            run.final_fit(),
        )
        .unwrap_or_else(|e| panic!("{out}: {e}"));
    }
    println!(
        "identify wall time on {} threads: {:.1} s",
        rayon::current_num_threads(),
        t0.elapsed().as_secs_f64()
    );
}
