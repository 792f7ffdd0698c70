//! Extensions compose with the rig model: a Maxwell branch (spring k in series with a dashpot c)
//! in parallel with the closed adiabatic bellows adds k·iωτ/(1 + iωτ), τ = c/k, to the bellows
//! stiffness of Table 2.2 (816 kN/m).

mod common;

use std::sync::Arc;

use common::*;
use pneumetro_pneumatic::rig::*;

#[test]
fn maxwell_branch_in_parallel_with_the_bellows() {
    let p = plant(
        "thesis_ch2_benchmark.toml",
        RigModel::IncompressibleAlgebraic,
        &Case {
            line: Some("bellows_only"),
            ..Default::default()
        },
    );
    let (k, c) = (2.0e5, 2.0e4);
    let ext: Vec<Arc<dyn RigExtension>> = vec![Arc::new(MaxwellBranch {
        stiffness_n_per_m: k,
        damping_n_s_per_m: c,
    })];
    let bare = sine_dwell(
        &p,
        &[],
        0.002,
        1.0,
        &SolveSettings::default(),
        &test_dwell(2.0),
    )
    .unwrap();
    for f in [0.5, 1.0, 4.0] {
        let with = sine_dwell(
            &p,
            &ext,
            0.002,
            f,
            &SolveSettings::default(),
            &test_dwell(2.0),
        )
        .unwrap();
        let w = 2.0 * std::f64::consts::PI * f;
        let tau = c / k;
        let (re, im) = (
            k * (w * tau).powi(2) / (1.0 + (w * tau).powi(2)),
            k * w * tau / (1.0 + (w * tau).powi(2)),
        );
        let kb = bare.harmonic.kdyn_n_per_m;
        let expected = ((kb + re).powi(2) + im * im).sqrt();
        let phase = im.atan2(kb + re).to_degrees();
        assert!(
            (with.harmonic.kdyn_n_per_m / expected - 1.0).abs() < 2e-3,
            "{f} Hz: {} vs {expected}",
            with.harmonic.kdyn_n_per_m
        );
        assert!(
            (with.harmonic.phase_deg - phase).abs() < 0.05,
            "{f} Hz: {} vs {phase}",
            with.harmonic.phase_deg
        );
    }
}
