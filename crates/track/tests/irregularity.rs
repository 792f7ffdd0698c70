//! Irregularity synthesis against the spectra of docs/standards.md (#ore-b176, #fra,
//! #irregularity-synthesis).

use pneumetro_track::irregularity::{
    Component, ComponentSet, Irregularity, IrregularityParams, Spectrum, SplitMix64, welch_psd,
};
use std::f64::consts::TAU;

#[test]
fn splitmix64_reproduces_the_reference_sequence() {
    // reference outputs of splitmix64.c (Vigna) for seed 0
    let mut r = SplitMix64::new(0);
    assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
    assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
    assert_eq!(r.next_u64(), 0x06C4_5D18_8009_454F);
    assert_eq!(r.next_u64(), 0xF88B_B8A8_724C_81EC);
}

fn only(c: Component) -> ComponentSet {
    ComponentSet {
        vertical: c == Component::Vertical,
        lateral: c == Component::Lateral,
        cross_level: c == Component::CrossLevel,
        gauge: c == Component::Gauge,
    }
}

/// Standard deviation of the synthesis, √(Σ a_k²/2) (m).
fn synthesis_sigma(spec: Spectrum, c: Component, lmin: f64, lmax: f64) -> f64 {
    let mut p = IrregularityParams::new(spec, lmin, lmax, 11);
    p.components = only(c);
    p.harmonics = Some(4000);
    p.synthesis(c, 10_000.0).unwrap().variance().sqrt()
}

#[test]
fn standard_deviations_match_the_notes() {
    // docs/standards.md#ore-b176 (standard deviations computed from the formulas, λ 3–150 m
    // and D1 = 3–25 m) and #fra (computed σ_v; class 6 vertical D1 1.43 mm).
    let ore_low = Spectrum::OreB176Low;
    let ore_high = Spectrum::OreB176High;
    let cases: [(Spectrum, Component, f64, f64); 12] = [
        (ore_low, Component::Vertical, 150.0, 2.86e-3),
        (ore_low, Component::Vertical, 25.0, 0.98e-3),
        (ore_high, Component::Vertical, 150.0, 4.69e-3),
        (ore_high, Component::Vertical, 25.0, 1.61e-3),
        (ore_low, Component::Lateral, 150.0, 2.08e-3),
        (ore_low, Component::Lateral, 25.0, 0.71e-3),
        (ore_high, Component::Lateral, 150.0, 3.53e-3),
        (ore_high, Component::Lateral, 25.0, 1.21e-3),
        (Spectrum::Fra(1), Component::Vertical, 150.0, 25.8e-3),
        (Spectrum::Fra(5), Component::Vertical, 150.0, 10.7e-3),
        (Spectrum::Fra(6), Component::Vertical, 150.0, 4.3e-3),
        (Spectrum::Fra(6), Component::Vertical, 25.0, 1.43e-3),
    ];
    for (spec, c, lmax, sigma) in cases {
        let got = synthesis_sigma(spec, c, 3.0, lmax);
        assert!(
            (got / sigma - 1.0).abs() < 0.01,
            "{spec:?} {c:?} 3–{lmax} m: σ = {got:.5e}, expected {sigma:.3e}"
        );
    }
    // cross-level angle σ 1.22e-3 rad (low) / 1.99e-3 rad (high): the height difference over
    // 2b = 1.5 m is 1.5 × the angle
    for (spec, theta) in [(ore_low, 1.22e-3), (ore_high, 1.99e-3)] {
        let got = synthesis_sigma(spec, Component::CrossLevel, 3.0, 150.0) / 1.5;
        assert!(
            (got / theta - 1.0).abs() < 0.01,
            "{spec:?}: θ σ = {got:.4e}, expected {theta:.3e}"
        );
    }
}

#[test]
fn generated_profile_has_the_spectrum_and_the_sigma() {
    // ORE B176 low vertical, λ = 3…150 m, 100 km sampled every 0.5 m
    let length = 100_000.0;
    let mut p = IrregularityParams::new(Spectrum::OreB176Low, 3.0, 150.0, 2024);
    p.components = only(Component::Vertical);
    p.harmonics = Some(8000);
    p.sample_step_m = Some(0.5);
    let irr = Irregularity::generate(&p, length).unwrap();
    let z = irr.samples(Component::Vertical).unwrap();
    // sample standard deviation against the 2.86 mm of docs/standards.md#ore-b176
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    let sigma = (z.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / z.len() as f64).sqrt();
    assert!((sigma / 2.86e-3 - 1.0).abs() < 0.03, "σ = {sigma:.4e}");
    // Welch PSD (Hann, 2048-sample segments = 1024 m) in octave bands across the band, against
    // S(Ω) averaged over the same bins (docs/standards.md#irregularity-synthesis item 4: ±10 %)
    let w = welch_psd(z, irr.step_m(), 2048);
    for (lo, hi) in [
        (0.05, 0.1),
        (0.1, 0.2),
        (0.2, 0.4),
        (0.4, 0.8),
        (0.8, 1.6),
        (1.6, 2.0),
    ] {
        let (mut s_ref, mut n) = (0.0, 0);
        for &om in &w.omega_rad_per_m {
            if om >= lo && om < hi {
                s_ref += Spectrum::OreB176Low.psd(Component::Vertical, om).unwrap();
                n += 1;
            }
        }
        s_ref /= n as f64;
        let s = w.band_mean(lo, hi).unwrap();
        println!("Ω ∈ [{lo}, {hi}): Welch/S = {:.4}", s / s_ref);
        assert!(
            (s / s_ref - 1.0).abs() < 0.10,
            "Ω ∈ [{lo}, {hi}): Welch {s:.4e} vs S {s_ref:.4e}"
        );
    }
    // and nothing outside the band: above 2π/3 rad/m the estimate is orders of magnitude lower
    let out = w.band_mean(2.6, 3.0).unwrap();
    let inside = Spectrum::OreB176Low.psd(Component::Vertical, 2.0).unwrap();
    assert!(out < 0.01 * inside, "leakage {out:e} vs {inside:e}");
}

#[test]
fn same_seed_same_track_other_seed_other_track() {
    let mut p = IrregularityParams::new(Spectrum::OreB176High, 1.0, 120.0, 42);
    p.fade_m = 10.0;
    let a = Irregularity::generate(&p, 500.0).unwrap();
    let b = Irregularity::generate(&p, 500.0).unwrap();
    for c in Component::ALL {
        assert_eq!(a.samples(c).unwrap(), b.samples(c).unwrap());
    }
    p.seed = 43;
    let c = Irregularity::generate(&p, 500.0).unwrap();
    assert_ne!(
        a.samples(Component::Vertical).unwrap(),
        c.samples(Component::Vertical).unwrap()
    );
    // components are independent streams: dropping one leaves the others unchanged
    let mut q = IrregularityParams::new(Spectrum::OreB176High, 1.0, 120.0, 42);
    q.fade_m = 10.0;
    q.components.lateral = false;
    let d = Irregularity::generate(&q, 500.0).unwrap();
    assert_eq!(
        a.samples(Component::Vertical).unwrap(),
        d.samples(Component::Vertical).unwrap()
    );
    assert!(d.samples(Component::Lateral).is_none());
}

#[test]
fn interpolation_follows_the_exact_sum_and_rails_combine_components() {
    let mut p = IrregularityParams::new(Spectrum::OreB176Low, 2.0, 100.0, 5);
    p.harmonics = Some(500);
    let length = 400.0;
    let irr = Irregularity::generate(&p, length).unwrap();
    let sum = p.synthesis(Component::Vertical, length).unwrap();
    let rms = sum.variance().sqrt();
    for s in [0.01, 17.3, 123.456, 399.9] {
        let (v, d, _) = irr.component(Component::Vertical, s);
        let (ve, de, _) = sum.eval(s);
        // cubic Hermite on λ_min/20 cells: error ≪ 1 % of σ
        assert!((v - ve).abs() < 1e-3 * rms, "s = {s}: {v} vs {ve}");
        assert!(
            (d - de).abs() < 2e-3 * rms * TAU / 2.0,
            "slope at s = {s}: {d} vs {de}"
        );
    }
    let r = irr.rails(50.0);
    let v = irr.component(Component::Vertical, 50.0).0;
    let h = irr.component(Component::CrossLevel, 50.0).0;
    let a = irr.component(Component::Lateral, 50.0).0;
    let g = irr.component(Component::Gauge, 50.0).0;
    assert!((r.left.vertical_m - (v + 0.5 * h)).abs() < 1e-15);
    assert!((r.right.vertical_m - (v - 0.5 * h)).abs() < 1e-15);
    assert!((r.left.lateral_m - (a + 0.5 * g)).abs() < 1e-15);
    assert!((r.right.lateral_m - (a - 0.5 * g)).abs() < 1e-15);
    // outside the track: zero
    assert_eq!(irr.component(Component::Vertical, -1.0).0, 0.0);
}

#[test]
fn fade_in_starts_from_a_perfect_track() {
    let mut p = IrregularityParams::new(Spectrum::OreB176Low, 1.0, 120.0, 9);
    p.fade_m = 20.0;
    let irr = Irregularity::generate(&p, 200.0).unwrap();
    let (v, d, _) = irr.component(Component::Vertical, 0.0);
    assert_eq!((v, d), (0.0, 0.0));
    let (v, _, _) = irr.component(Component::Vertical, 199.9999);
    assert!(v.abs() < 1e-9);
}

#[test]
fn a_user_psd_equal_to_the_spectrum_gives_the_same_track() {
    let p = IrregularityParams::new(Spectrum::OreB176Low, 1.0, 120.0, 77);
    let a = Irregularity::generate(&p, 300.0).unwrap();
    let spectrum = p.spectrum;
    let same = |c, w| spectrum.psd(c, w).unwrap();
    let b = Irregularity::generate_with_psd(&p, 300.0, &same).unwrap();
    for c in [Component::Vertical, Component::CrossLevel] {
        assert_eq!(a.samples(c).unwrap(), b.samples(c).unwrap());
    }
    // a quarter of the PSD halves every amplitude
    let quarter = |c, w| 0.25 * spectrum.psd(c, w).unwrap();
    let q = Irregularity::generate_with_psd(&p, 300.0, &quarter).unwrap();
    for (x, y) in a
        .samples(Component::Vertical)
        .unwrap()
        .iter()
        .zip(q.samples(Component::Vertical).unwrap())
    {
        assert!((0.5 * x - y).abs() < 1e-15);
    }
}
