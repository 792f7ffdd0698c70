//! The irregularities of the comfort track (`tracks/thesis_comfort_ore_low.toml`, thesis
//! §4.2.4) against the analytic ORE B176 low-level spectra, written out here from their
//! constants (docs/standards.md#ore-b176: A_v = 4.032e-7 m²·rad/m,
//! Ω_c = 0.8246, Ω_r = 0.0206, Ω_s = 0.4380 rad/m, b = 0.75 m; Ω = 2π/λ in rad/m, S one-sided
//! in m²/(rad/m), so that the variance is ∫ S dΩ over the band).
//!
//! What the car sees is checked, not only the synthesis: the variance over the file's
//! wavelength band (1–120 m) of the realised profile and cross level, their Welch PSDs, and
//! the split into the two rails (z_L = z_v + h/2, z_R = z_v − h/2, h = 2b·θ).

use pneumetro_track::Track;
use pneumetro_track::irregularity::{Component, welch_psd};
use std::f64::consts::TAU;

const A_V: f64 = 4.032e-7;
const OMEGA_C: f64 = 0.8246;
const OMEGA_R: f64 = 0.0206;
const OMEGA_S: f64 = 0.4380;
const HALF_BASE_M: f64 = 0.75;

/// ORE B176 vertical profile, one-sided, m²/(rad/m).
fn s_vertical(w: f64) -> f64 {
    A_V * OMEGA_C * OMEGA_C / ((w * w + OMEGA_R * OMEGA_R) * (w * w + OMEGA_C * OMEGA_C))
}

/// ORE B176 cross-level height difference over 2b: (2b)² × the angle spectrum
/// (A_v/b²)·Ω_c²Ω² / ((Ω² + Ω_r²)(Ω² + Ω_c²)(Ω² + Ω_s²)), m²/(rad/m).
fn s_cross_level(w: f64) -> f64 {
    let w2 = w * w;
    4.0 * HALF_BASE_M * HALF_BASE_M * (A_V / (HALF_BASE_M * HALF_BASE_M)) * OMEGA_C * OMEGA_C * w2
        / ((w2 + OMEGA_R * OMEGA_R) * (w2 + OMEGA_C * OMEGA_C) * (w2 + OMEGA_S * OMEGA_S))
}

/// ∫ S_v dΩ over [a, b] in closed form (partial fractions):
/// A_v Ω_c²/(Ω_c² − Ω_r²) · [atan(Ω/Ω_r)/Ω_r − atan(Ω/Ω_c)/Ω_c].
fn vertical_variance(a: f64, b: f64) -> f64 {
    let f = |w: f64| (w / OMEGA_R).atan() / OMEGA_R - (w / OMEGA_C).atan() / OMEGA_C;
    A_V * OMEGA_C * OMEGA_C / (OMEGA_C * OMEGA_C - OMEGA_R * OMEGA_R) * (f(b) - f(a))
}

/// ∫ s dΩ over [a, b] by composite Simpson on a logarithmic grid (for the cross level).
fn integral(s: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let n = 20_000;
    let (la, lb) = (a.ln(), b.ln());
    let h = (lb - la) / n as f64;
    let g = |k: usize| {
        let w = (la + k as f64 * h).exp();
        s(w) * w // dΩ = Ω d(ln Ω)
    };
    let mut sum = g(0) + g(n);
    for k in 1..n {
        sum += if k % 2 == 1 { 4.0 } else { 2.0 } * g(k);
    }
    sum * h / 3.0
}

fn comfort_track() -> Track {
    Track::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tracks/thesis_comfort_ore_low.toml"
    ))
    .unwrap()
}

fn variance(x: &[f64]) -> f64 {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64
}

#[test]
fn analytic_integrals_agree() {
    // the closed form and the quadrature of the same formula
    let (a, b) = (TAU / 120.0, TAU / 1.0);
    let q = integral(s_vertical, a, b);
    let c = vertical_variance(a, b);
    assert!((q / c - 1.0).abs() < 1e-6, "{q} vs {c}");
    // docs/standards.md#ore-b176, λ 3–150 m: σ_v 2.86 mm, σ_θ 1.22 mrad (independent computation)
    let sv = vertical_variance(TAU / 150.0, TAU / 3.0).sqrt();
    assert!((sv / 2.86e-3 - 1.0).abs() < 0.005, "σ_v {sv}");
    let st = integral(s_cross_level, TAU / 150.0, TAU / 3.0).sqrt() / (2.0 * HALF_BASE_M);
    assert!((st / 1.22e-3 - 1.0).abs() < 0.005, "σ_θ {st}");
}

#[test]
fn comfort_track_reproduces_the_ore_b176_low_spectra() {
    let track = comfort_track();
    let irr = track
        .irregularity()
        .expect("the comfort track has irregularities");
    let p = irr.params();
    let (w_lo, w_hi) = (TAU / p.wavelength_max_m, TAU / p.wavelength_min_m);
    assert_eq!((p.wavelength_min_m, p.wavelength_max_m), (1.0, 120.0));
    assert_eq!(p.amplitude_scale, 1.0);
    let ds = irr.step_m();
    // the evaluated part: between the fade-in and the fade-out
    let (j0, j1) = (
        (p.fade_m / ds).ceil() as usize,
        ((track.length_m() - p.fade_m) / ds).floor() as usize,
    );
    let cases = [
        (
            Component::Vertical,
            s_vertical as fn(f64) -> f64,
            vertical_variance(w_lo, w_hi),
        ),
        (
            Component::CrossLevel,
            s_cross_level,
            integral(s_cross_level, w_lo, w_hi),
        ),
    ];
    for (c, s, var_ref) in cases {
        // the synthesis itself: Σ a_k²/2 = ∫ S dΩ to 1 % (jittered bins)
        let sum = p.synthesis(c, track.length_m()).unwrap();
        let var_sum = sum.variance();
        assert!(
            (var_sum / var_ref - 1.0).abs() < 0.01,
            "{c:?}: Σ a²/2 = {var_sum:.4e} m², ∫ S dΩ = {var_ref:.4e} m²"
        );
        // the realised track: 2100 m hold about 17 periods of the longest wavelength, whose
        // band carries most of the variance, so the sample σ scatters by some per cent
        let x = &irr.samples(c).unwrap()[j0..j1];
        let var_track = variance(x);
        println!(
            "{c:?}: σ realised {:.4} mm, analytic {:.4} mm (λ 1–120 m)",
            1e3 * var_track.sqrt(),
            1e3 * var_ref.sqrt()
        );
        assert!(
            (var_track.sqrt() / var_ref.sqrt() - 1.0).abs() < 0.15,
            "{c:?}: σ realised {:.4e} m vs analytic {:.4e} m",
            var_track.sqrt(),
            var_ref.sqrt()
        );
        // Welch PSD (Hann, 4096 samples = 205 m) in bands where 2100 m hold many periods,
        // against the mean of the formula over the same bins
        // (docs/standards.md#irregularity-synthesis item 4)
        let w = welch_psd(x, ds, 4096);
        for (lo, hi) in [(0.4, 0.8), (0.8, 1.6), (1.6, 3.2), (3.2, 6.0)] {
            let (mut s_ref, mut n) = (0.0, 0);
            for &om in &w.omega_rad_per_m {
                if om >= lo && om < hi {
                    s_ref += s(om);
                    n += 1;
                }
            }
            s_ref /= n as f64;
            let est = w.band_mean(lo, hi).unwrap();
            println!("  Ω ∈ [{lo}, {hi}) rad/m: Welch/S = {:.3}", est / s_ref);
            assert!(
                (est / s_ref - 1.0).abs() < 0.15,
                "{c:?}, Ω ∈ [{lo}, {hi}): Welch {est:.4e} vs S {s_ref:.4e} m²/(rad/m)"
            );
        }
        // nothing below the 1 m cut-off: above 2π/1 m the estimate is far below the band edge
        let out = w.band_mean(7.0, 9.0).unwrap();
        assert!(
            out < 1e-2 * s(w_hi),
            "{c:?}: leakage {out:e} vs {:e}",
            s(w_hi)
        );
    }
}

#[test]
fn rails_carry_the_profile_and_half_the_cross_level_each() {
    let track = comfort_track();
    let irr = track.irregularity().unwrap();
    // no alignment and no gauge on the comfort track (thesis §4.2.4: vertical and roll only)
    assert!(irr.samples(Component::Lateral).is_none());
    assert!(irr.samples(Component::Gauge).is_none());
    let mut diff = Vec::new();
    for k in 0..2000 {
        let s = 60.0 + 1.037 * k as f64;
        let r = track.rail_offsets(s, 0.0);
        let v = irr.component(Component::Vertical, s).0;
        let h = irr.component(Component::CrossLevel, s).0;
        assert!((0.5 * (r.left.vertical_m + r.right.vertical_m) - v).abs() < 1e-15);
        assert!((r.left.vertical_m - r.right.vertical_m - h).abs() < 1e-15);
        assert_eq!((r.left.lateral_m, r.right.lateral_m), (0.0, 0.0));
        diff.push(r.left.vertical_m - r.right.vertical_m);
    }
    // the height difference over 2b = 1.5 m is of the order of the 1.8 mm σ (λ 3–150 m) of
    // docs/standards.md#ore-b176
    let sigma = variance(&diff).sqrt();
    assert!(
        sigma > 0.8e-3 && sigma < 3.0e-3,
        "cross level σ {sigma:e} m"
    );
}
