//! Prints the reduction of a dataset (default: the repository's bench example,
//! `examples/data/bench_example`): dynamic stiffness and loss angle per configuration and
//! frequency, step relaxations, quasi-static gaps, deflate lines.
//!
//! `cargo run --release -p pneumetro-identify --example explore_reduction [DATASET_DIR]`

use pneumetro_identify::dataset::Dataset;
use pneumetro_identify::reduce::{TestReduction, reduce_dataset};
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
    let ds = match Dataset::load(&dir) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let red = reduce_dataset(&ds).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    println!(
        "loaded and reduced {} tests in {:.2} s",
        red.len(),
        t0.elapsed().as_secs_f64()
    );
    println!(
        "{:<34} {:>6} {:>4} {:>11} {:>8} {:>7} {:>6} {:>11} {:>7} {:>11} {:>7} {:>7} {:>7}",
        "sine test",
        "f Hz",
        "P",
        "|K| N/m",
        "se",
        "ph deg",
        "se",
        "|Gb|Pa/m",
        "ph",
        "|Gt| Pa/m",
        "ph",
        "H2/H1",
        "H3/H1"
    );
    for ((t, _), r) in ds.tests().zip(&red) {
        if let TestReduction::Sine(s) = r {
            let k = s.stiffness.unwrap();
            let gb = s.bellows_gain.unwrap();
            let (gtm, gtp) = s
                .tank_gain
                .map(|g| (g.magnitude(), g.phase_rad().to_degrees()))
                .unwrap_or((f64::NAN, f64::NAN));
            println!(
                "{:<34} {:>6.2} {:>4} {:>11.0} {:>8.0} {:>7.2} {:>6.2} {:>11.0} {:>7.2} {:>11.0} {:>7.2} {:>7.4} {:>7.4}",
                t.id,
                s.frequency_hz,
                s.periods_used,
                k.magnitude(),
                k.magnitude_se(),
                k.phase_rad().to_degrees(),
                k.phase_se_rad().to_degrees(),
                gb.magnitude(),
                gb.phase_rad().to_degrees(),
                gtm,
                gtp,
                s.force_h2.map(|h| h.mean).unwrap_or(f64::NAN),
                s.force_h3.map(|h| h.mean).unwrap_or(f64::NAN),
            );
        }
    }
    for ((t, _), r) in ds.tests().zip(&red) {
        match r {
            TestReduction::Step(s) => {
                println!(
                    "step {}: noise F {:?}, p_b {:?}; initial p_b {:?}, returned {:?}",
                    t.id,
                    s.noise_force.map(|n| (n.sigma, n.ar1, n.quantum)),
                    s.noise_bellows.map(|n| (n.sigma, n.ar1, n.quantum)),
                    s.initial_bellows_pa,
                    s.returned_bellows_pa
                );
                for h in &s.holds {
                    println!(
                        "   hold t={:.1}s dur={:.0}s z={:.4} step={:.4} relax={:?} final={:?} tau_e={:?} ratio={:?} late slope={:?} tank final={:?}",
                        h.t_start_s,
                        h.duration_s,
                        h.displacement_m,
                        h.step_m,
                        h.relaxation_bellows_pa,
                        h.final_bellows_pa,
                        h.tau_e_bellows_s,
                        h.tau_ratio_bellows,
                        h.late_slope_bellows_pa_per_s,
                        h.final_tank_pa
                    );
                }
            }
            TestReduction::QuasiStatic(q) => {
                println!(
                    "quasi-static {}: force gap {:?} N, pressure gap {:?} Pa, mechanical gap {:?} N ({} bins)",
                    t.id, q.force_gap_n, q.pressure_gap_pa, q.mechanical_gap_n, q.gap_bins
                );
                for b in &q.branches {
                    println!(
                        "   {:?} {:.4}->{:.4} dF/dz={:.0} N/m dp/dz={:.0} Pa/m",
                        b.stroke,
                        b.z_from_m,
                        b.z_to_m,
                        b.force_slope_n_per_m,
                        b.pressure_slope_pa_per_m
                    );
                }
            }
            TestReduction::Deflate(d) => println!(
                "deflate {}: A_e = {:.5} ± {:.5} m², F0 = {:.1} ± {:.1} N, rms {:.1} N, vented F {:.1} N, vent at {:.2} s",
                t.id,
                d.effective_area_m2,
                d.effective_area_se_m2,
                d.force_offset_n,
                d.force_offset_se_n,
                d.rms_residual_n,
                d.vented_force_n,
                d.vent_time_s
            ),
            TestReduction::Sine(_) => {}
        }
    }
}
