//! The confusable pair `rubber_friction` / `sensor_delay` (issue "How it is checked"): a
//! friction dataset of the sine-band protocol (dwells 5–20 Hz, bellows alone and short line,
//! deflate tests) at one amplitude and at two, identified as shipped; prints the verdict,
//! the refitted candidates and the wall time for each effect size.
//!
//! `cargo run --release -p pneumetro-identify --example confusable_pair -- [SEED [SIZE...]]`
//! (frequencies from `CONFUSABLE_BAND_HZ`, comma-separated; default 5.23–20 Hz)

use pneumetro_identify::synth::{Protocol, ProtocolOptions, generate_dataset_sized};
use pneumetro_identify::workflow::{IdentifyOptions, identify};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let seed: u64 = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(8101);
    let sizes: Vec<f64> = if a.len() > 2 {
        a[2..].iter().filter_map(|s| s.parse().ok()).collect()
    } else {
        vec![0.1, 0.2, 0.3]
    };
    let band: Vec<f64> = std::env::var("CONFUSABLE_BAND_HZ")
        .ok()
        .map(|v| v.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![5.23, 7.32, 10.2, 14.3, 20.0]);
    for &size in &sizes {
        for amps in [&[0.0025][..], &[0.0025, 0.001][..]] {
            let t0 = std::time::Instant::now();
            let proto = Protocol::new(&ProtocolOptions::sine_band(amps, &band));
            let (ds, truth) = generate_dataset_sized("rubber_friction", seed, size, &proto)
                .unwrap_or_else(|e| panic!("{e}"));
            let d = identify(&ds, &IdentifyOptions::default())
                .unwrap_or_else(|e| panic!("{e}"))
                .diagnosis;
            println!(
                "size {size} amplitudes {}: truth {:?}; verdict {} {:?} accepted {:?} separating {:?} ({:.1} s)",
                amps.len(),
                truth.effect_parameters,
                d.verdict,
                d.ambiguous_between,
                d.accepted
                    .iter()
                    .map(|x| (&x.mechanism, &x.parameters))
                    .collect::<Vec<_>>(),
                d.separating_test,
                t0.elapsed().as_secs_f64()
            );
            for c in d.candidates.iter().filter(|c| c.refitted) {
                println!(
                    "    round {} {}: ΔJ {:.1} ΔBIC {:.1} LR p {:.4} held-out {:.3} failed {:?}",
                    c.round,
                    c.mechanism,
                    c.delta_j,
                    c.delta_bic,
                    c.lr_p_value,
                    c.heldout_error_ratio,
                    c.failed
                );
            }
            for p in &d.decision_path {
                println!("    | {p}");
            }
        }
    }
}
