//! The exact analog weightings against ISO 8041-1:2017 Annex B (factors and phases at the 37
//! exact one-third-octave centres 0.1–400 Hz; Wf at its 21 centres 0.02–2 Hz), the ISO 8041-1
//! Table 1 reference-frequency factors, and the known misprints of public transcriptions
//! (docs/standards.md#weighting-factors).

mod common;

use common::annex_b as table;
use common::annex_b::{band_centre_hz, print_rounding};
use pneumetro_comfort::Weighting;

const TABLED: [Weighting; 7] = [
    Weighting::Wk,
    Weighting::Wd,
    Weighting::Wb,
    Weighting::Wc,
    Weighting::We,
    Weighting::Wj,
    Weighting::Wf,
];

#[test]
fn annex_b_factors_reproduced_to_print_rounding() {
    // ISO 8041-1:2017 Annex B, Tables B.1–B.8: every printed factor to its 4th significant
    // figure (half a unit of the last digit, plus 1e-12 for binary rounding).
    for w in TABLED {
        let rows = common::annex_b(w);
        assert!(rows.len() == 37 || (w == Weighting::Wf && rows.len() == 21));
        for &(n, factor, _) in rows {
            let ours = w.analog_magnitude(band_centre_hz(n));
            let tol = print_rounding(factor) + 1e-12;
            assert!(
                (ours - factor).abs() <= tol,
                "{w} n = {n}: |W| = {ours:.6}, Annex B {factor} (±{tol:e})"
            );
        }
    }
}

#[test]
fn annex_b_phases_reproduced_to_print_rounding() {
    // Same tables, phase column (degrees, branch starting near +180°). Printed to 4 significant
    // figures; tolerance half a unit of the 4th figure, at least 0.005°.
    for w in TABLED {
        for &(n, _, phase) in common::annex_b(w) {
            let ours = w.analog_phase_deg(band_centre_hz(n));
            let tol = print_rounding(phase).max(0.005) + 1e-9;
            assert!(
                (ours - phase).abs() <= tol,
                "{w} n = {n}: phase {ours:.4}°, Annex B {phase}° (±{tol})"
            );
        }
    }
}

#[test]
fn reference_frequency_factors() {
    // ISO 8041-1 Table 1 at 100 rad/s (15.915 Hz): Wd 0.1261, Wc 0.5145; from the formula
    // (docs/standards.md#weighting-factors): Wk 0.7718, We 0.0629, Wj 1.0185, Wb 0.8126; Wf at
    // 2.5 rad/s: 0.3888.
    let f_ref = 100.0 / (2.0 * std::f64::consts::PI);
    for (w, expected, tol) in [
        (Weighting::Wd, 0.1261, 0.00005),
        (Weighting::Wc, 0.5145, 0.00005),
        (Weighting::Wk, 0.7718, 0.00005),
        (Weighting::We, 0.0629, 0.00005),
        (Weighting::Wj, 1.0185, 0.00005),
        (Weighting::Wb, 0.8126, 0.00005),
    ] {
        let ours = w.analog_magnitude(f_ref);
        assert!(
            (ours - expected).abs() <= tol,
            "{w}: {ours:.5} vs {expected}"
        );
    }
    let wf = Weighting::Wf.analog_magnitude(2.5 / (2.0 * std::f64::consts::PI));
    assert!((wf - 0.3888).abs() <= 0.00005, "Wf: {wf:.5}");
}

#[test]
fn nominal_frequency_table_and_known_misprints() {
    // ISO 2631-1:1997 Table 3 convention (nominal centres), docs/standards.md#weighting-factors
    // (×1000, 3 significant figures): tested to print rounding.
    for (w, f, expected) in [
        (Weighting::Wk, 0.4, 0.352),
        (Weighting::Wk, 0.5, 0.418),
        (Weighting::Wk, 1.0, 0.482),
        (Weighting::Wk, 2.5, 0.631),
        (Weighting::Wk, 4.0, 0.967),
        (Weighting::Wk, 6.3, 1.054),
        (Weighting::Wk, 16.0, 0.769),
        (Weighting::Wd, 1.0, 1.011),
        (Weighting::Wd, 10.0, 0.202),
        (Weighting::Wd, 16.0, 0.125),
        (Weighting::Wc, 8.0, 0.891),
        (Weighting::We, 1.0, 0.880),
        (Weighting::Wj, 10.0, 1.030),
    ] {
        let ours = w.analog_magnitude(f);
        assert!(
            (ours - expected).abs() <= 0.5 * 10f64.powf(expected.log10().floor() - 2.0) + 1e-12,
            "{w} at {f} Hz nominal: {ours:.5} vs {expected}"
        );
    }
    // Pitfall 1: transcriptions giving Wd(10 Hz) = 0.212 are wrong; the definition (and Annex B,
    // 0.2017) is ≈ 5 % lower.
    let wd10 = Weighting::Wd.analog_magnitude(10.0);
    assert!((wd10 - 0.2017).abs() < 0.00005);
    assert!(
        wd10 / 0.212 - 1.0 < -0.04,
        "Wd(10 Hz) must not match the 0.212 misprint"
    );
    // Pitfall 2: Wk lists shifted by three bands (0.482 at 0.5 Hz). Correct: 0.5 Hz → 0.418,
    // 1 Hz → 0.482, 6.3 Hz → 1.054; the shifted list would put 1.054 at 3.15 Hz.
    assert!((Weighting::Wk.analog_magnitude(0.5) - 0.482).abs() > 0.05);
    assert!((Weighting::Wk.analog_magnitude(3.15) - 1.054).abs() > 0.2);
}

#[test]
fn en12299_wb_variant_differs_as_documented() {
    // docs/standards.md#en12299-weightings: the EN 12299 implementations' Wb (Q4 0.63,
    // Q5 = Q6 0.8) differs from the ISO 8041 Wb by up to +13 % at 16 Hz and −7.5 % at 4–5 Hz;
    // ratio 1.00 below 1 Hz and above 100 Hz.
    let ratio =
        |f: f64| Weighting::WbEn12299.analog_magnitude(f) / Weighting::Wb.analog_magnitude(f);
    assert!((ratio(16.0) - 1.13).abs() < 0.01, "16 Hz: {}", ratio(16.0));
    let low = (40..=55)
        .map(|i| ratio(i as f64 / 10.0))
        .fold(f64::MAX, f64::min);
    assert!((low - 0.925).abs() < 0.01, "4–5 Hz minimum ratio {low}");
    assert!((ratio(0.5) - 1.0).abs() < 0.01 && (ratio(400.0) - 1.0).abs() < 0.01);
}

#[test]
fn tables_cover_the_37_band_centres() {
    // 0.1 Hz (n = −10) to 400 Hz (n = 26).
    assert_eq!(table::WK.first().map(|r| r.0), Some(-10));
    assert_eq!(table::WK.last().map(|r| r.0), Some(26));
    assert!((band_centre_hz(26) - 398.107).abs() < 1e-3);
}
