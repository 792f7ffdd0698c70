//! FASTSIM 10 × 10 (elliptic bound) on a sweep of creepages typical of a metro wheel on
//! tangent track (ξ, η from 1e-5 to 5e-3, spin 0 … 0.1 /m; 60 kN on a 6 × 4 mm ellipse):
//! nanoseconds per call, and a bitwise checksum of the forces to compare builds.
//!
//! `cargo run --release -p pneumetro-wheelrail --example fastsim_timing`

use pneumetro_wheelrail::{CreepInput, Fastsim, KalkerCoefficients, TractionBound};
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let law = Fastsim::new(10, 10, TractionBound::Elliptic).expect("grid");
    let mut inputs = Vec::new();
    for i in 0..40 {
        for j in 0..25 {
            let c = 1e-5 * (500.0f64).powf(i as f64 / 39.0);
            inputs.push(CreepInput {
                a_m: 6e-3,
                b_m: 4e-3,
                normal_force_n: 60e3,
                xi: c * if i % 2 == 0 { 1.0 } else { -0.7 },
                eta: 0.6 * c * if j % 3 == 0 { -1.0 } else { 1.0 },
                spin_per_m: 0.1 * j as f64 / 24.0,
                friction: 0.4,
                shear_modulus_pa: 8.0e10,
                kalker: KalkerCoefficients {
                    c11: 4.6,
                    c22: 4.0,
                    c23: 1.6,
                    c33: 0.7,
                },
            });
        }
    }
    let mut checksum = 0u64;
    for i in &inputs {
        let f = law.forces(i);
        for v in [f.fx_n, f.fy_n, f.mz_nm] {
            checksum = checksum.rotate_left(7) ^ v.to_bits();
        }
    }
    let rounds = 200;
    let start = Instant::now();
    for _ in 0..rounds {
        for i in &inputs {
            black_box(law.forces(black_box(i)));
        }
    }
    let ns = start.elapsed().as_secs_f64() * 1e9 / (rounds * inputs.len()) as f64;
    println!("FASTSIM 10 x 10: {ns:.0} ns per call; checksum {checksum:016x}");
}
