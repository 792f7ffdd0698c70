//! EN 12299 mean comfort and Sperling Wz against their published formulas
//! (docs/standards.md#en12299-mean-comfort and #sperling).

mod common;

use std::f64::consts::SQRT_2;

use pneumetro_comfort::Weighting;
use pneumetro_comfort::en12299::{
    MeanComfortClass, evaluate_mean_comfort, mean_comfort_standard, mean_comfort_standing,
};
use pneumetro_comfort::metrics::EvaluationOptions;
use pneumetro_comfort::spectrum::{WelchOptions, welch};
use pneumetro_comfort::sperling::{
    SperlingDirection, combine_wz, sperling_weighting, sperling_wz, sperling_wz_single_frequency,
};

#[test]
fn mean_comfort_formulas() {
    // §7 item 5: 0.1 m/s² on all floor axes → N_MV = 6√0.03 = 1.039; N_VD with
    // a_X = a_Y = a_Z = 0.1 → 3√(0.16 + 0.04 + 0.01) + 0.5 = 1.875.
    assert!((mean_comfort_standard(0.1, 0.1, 0.1) - 1.0392).abs() < 1e-4);
    assert!((mean_comfort_standing(0.1, 0.1, 0.1, 0.1) - 1.8748).abs() < 1e-4);
    // EN 12299:2009 scale (docs/standards.md#en12299-mean-comfort): < 1.5 very comfortable …
    // ≥ 4.5 very uncomfortable.
    assert_eq!(
        MeanComfortClass::of(1.039),
        MeanComfortClass::VeryComfortable
    );
    assert_eq!(MeanComfortClass::of(2.0), MeanComfortClass::Comfortable);
    assert_eq!(MeanComfortClass::of(3.0), MeanComfortClass::Medium);
    assert_eq!(MeanComfortClass::of(4.0), MeanComfortClass::Uncomfortable);
    assert_eq!(
        MeanComfortClass::of(4.5),
        MeanComfortClass::VeryUncomfortable
    );
}

#[test]
fn n_mv_of_0_1_m_s2_weighted_on_all_axes_is_1_039() {
    // §7 item 5 through the whole chain: sines whose weighted r.m.s. is 0.1 m/s² (x: 1 Hz and
    // y: 0.8 Hz with Wd, z: 6 Hz with Wb), 5 min zone (60 blocks of 5 s) after 10 s warm-up, at
    // 200 Hz and 1 kHz. Expected 1.039 within 1 % (digital |W| within 1 % of the analog one).
    for fs in [200.0, 1000.0] {
        let duration = 310.0;
        let amplitude = |w: Weighting, f: f64| 0.1 * SQRT_2 / w.analog_magnitude(f);
        let x = common::sine(amplitude(Weighting::Wd, 1.0), 1.0, fs, duration);
        let y = common::sine(amplitude(Weighting::Wd, 0.8), 0.8, fs, duration);
        let z = common::sine(amplitude(Weighting::Wb, 6.0), 6.0, fs, duration);
        let options = EvaluationOptions {
            warm_up_s: 10.0,
            ..EvaluationOptions::default()
        };
        let m = evaluate_mean_comfort("floor", &x, &y, &z, fs, Weighting::Wb, &options).unwrap();
        assert_eq!(m.blocks, 60);
        assert!(
            (m.n_mv / 1.0392 - 1.0).abs() < 0.01,
            "{fs} Hz: N_MV = {}",
            m.n_mv
        );
        for a in [m.a_xp95_m_s2, m.a_yp95_m_s2, m.a_zp95_m_s2] {
            assert!((a / 0.1 - 1.0).abs() < 0.01, "{a}");
        }
        assert_eq!(m.class, MeanComfortClass::VeryComfortable);
    }
}

#[test]
fn sperling_weighting_values() {
    // §2.5 (computed from the B_z formula of comfpy and SimulinkMatlab): B_z(1 Hz) = 0.489,
    // B_z(4 Hz) = 0.773; B_y = 1.25 B_z. Classic form 0.6936 (F/f)^⅓: 0.477 at 1 Hz, 0.757 at
    // 4 Hz.
    assert!((sperling_weighting(1.0, SperlingDirection::Vertical) - 0.489).abs() < 5e-4);
    assert!((sperling_weighting(4.0, SperlingDirection::Vertical) - 0.773).abs() < 5e-4);
    for f in [0.5, 2.0, 7.0, 20.0] {
        let ratio = sperling_weighting(f, SperlingDirection::Lateral)
            / sperling_weighting(f, SperlingDirection::Vertical);
        assert!((ratio - 1.25).abs() < 1e-12);
    }
    let classic = |f: f64, k: f64| 0.896f64.powf(10.0 / 3.0) * (k * f * f / f).powf(1.0 / 3.0);
    assert!((classic(1.0, 0.325) - 0.477).abs() < 5e-4);
    assert!((classic(4.0, 0.325) - 0.757).abs() < 5e-4);
}

#[test]
fn spectral_wz_of_a_sine_matches_the_classic_single_frequency_formula() {
    // Sperling's formula Wz = 0.896 (b³ F(f)/f)^{1/10} (b peak in cm/s²) against the spectral
    // form on a sampled sine. The spectral weightings B and the classic 0.6936 (F/f)^⅓ differ by
    // ≤ 3 % vertically and up to 8 % laterally (B_y = 1.25 B_z against F_y = 0.8 f², whose
    // ratio to F_z = 0.325 f² would give 1.35), i.e. ≤ 1 % and ≤ 2.5 % in Wz (exponent 0.3).
    let fs = 200.0;
    let options = WelchOptions::default();
    for (direction, f) in [
        (SperlingDirection::Vertical, 1.0),
        (SperlingDirection::Vertical, 4.0),
        (SperlingDirection::Vertical, 8.0),
        (SperlingDirection::Lateral, 1.5),
        (SperlingDirection::Lateral, 3.0),
        (SperlingDirection::Lateral, 10.0),
    ] {
        let peak = 0.5;
        let signal = common::sine(peak, f, fs, 200.0);
        let ours = sperling_wz(&signal, fs, direction, &options).unwrap();
        let classic = sperling_wz_single_frequency(peak, f, direction);
        // Spectral form exactly: (b B(f))^0.3.
        let exact = (100.0 * peak * sperling_weighting(f, direction)).powf(0.3);
        assert!(
            (ours / exact - 1.0).abs() < 0.002,
            "{direction:?} {f} Hz: {ours} vs {exact}"
        );
        let tol = match direction {
            SperlingDirection::Vertical => 0.01,
            SperlingDirection::Lateral => 0.025,
        };
        assert!(
            (ours / classic - 1.0).abs() < tol,
            "{direction:?} {f} Hz: {ours} vs {classic}"
        );
    }
    // Components combine as (Σ Wz^10)^{1/10}.
    assert!((combine_wz(&[2.0, 2.0]) - 2.0 * 2f64.powf(0.1)).abs() < 1e-12);
}

#[test]
fn welch_psd_integrates_to_the_mean_square() {
    // Parseval with the density normalisation: ∫ PSD df = mean square (minus the mean removed).
    let fs = 500.0;
    let noise = common::noise(100_000, 3);
    let psd = welch(&noise, fs, &WelchOptions::default()).unwrap();
    let mean_square = noise.iter().map(|x| x * x).sum::<f64>() / noise.len() as f64;
    let integral = psd.band_mean_square(0.0, fs / 2.0);
    assert!(
        (integral / mean_square - 1.0).abs() < 0.01,
        "{integral} vs {mean_square}"
    );
    // A sine's power sits at its frequency.
    let sine = common::sine(2.0, 12.5, fs, 100.0);
    let psd = welch(&sine, fs, &WelchOptions::default()).unwrap();
    assert!((psd.band_mean_square(12.0, 13.0) / 2.0 - 1.0).abs() < 0.01);
    assert!(psd.band_mean_square(20.0, 250.0) < 1e-6);
    assert!((psd.resolution_hz - 0.1).abs() < 1e-12);
}
