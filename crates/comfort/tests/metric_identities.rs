//! Evaluation quantities on synthetic signals with closed-form values
//! (docs/standards.md#evaluation-quantities; ISO 2631-1:1997 clauses 6 and 8,
//! Annex C).

mod common;

use std::f64::consts::{PI, SQRT_2};

use pneumetro_comfort::Weighting;
use pneumetro_comfort::metrics::{
    AxisFactors, ComfortReaction, EvaluationOptions, ExponentialRms, comfort_reactions,
    crest_factor, evaluate_axis, mtvv, peak_abs, percentile, point_vector_sum, rms, running_rms,
    total_vector_sum, vdv, vdv_ratio,
};

#[test]
fn sine_rms_crest_factor_and_vdv() {
    // a(t) = A sin ωt over whole periods: a_w = A/√2, CF = √2, VDV = A (3T/8)^¼
    // (∫ sin⁴ = 3T/8), so VDV/(a_w T^¼) = √2 (3/8)^¼ = 1.1067.
    let (a, f, fs, duration) = (0.7, 2.0, 1000.0, 30.0);
    let signal = common::sine(a, f, fs, duration);
    assert!((rms(&signal) - a / SQRT_2).abs() < 1e-12);
    assert!((crest_factor(&signal).unwrap() - SQRT_2).abs() < 1e-9);
    let expected_vdv = a * (3.0 * duration / 8.0).powf(0.25);
    assert!((vdv(&signal, fs) - expected_vdv).abs() < 1e-12 * expected_vdv.max(1.0));
    let ratio = vdv_ratio(vdv(&signal, fs), rms(&signal), duration).unwrap();
    assert!(
        (ratio - SQRT_2 * (0.375f64).powf(0.25)).abs() < 1e-9,
        "{ratio}"
    );
    assert!((ratio - 1.1067).abs() < 1e-4);
}

#[test]
fn running_rms_of_a_sine_is_its_rms_and_mtvv_ratio_is_one() {
    // τ = 1 s holds a whole number of periods of a 3 Hz sine: every full window gives A/√2.
    let (a, fs) = (0.4, 500.0);
    let signal = common::sine(a, 3.0, fs, 20.0);
    let running = running_rms(&signal, fs, 1.0).unwrap();
    for value in &running[500..] {
        assert!((value - a / SQRT_2).abs() < 1e-9, "{value}");
    }
    // The window fills from the first sample (signal taken as zero before it).
    assert!(running[249] < running[499]);
    let m = mtvv(&signal, fs, 1.0).unwrap();
    assert!((m / rms(&signal) - 1.0).abs() < 1e-9);
}

#[test]
fn mtvv_of_a_burst() {
    // A 2 s sine burst in a 20 s record: MTVV = burst r.m.s. A/√2 (τ = 1 s fits in the burst),
    // a_w = A/√2·√(2/20), so MTVV/a_w = √10 = 3.16 > 1.5.
    let (a, fs) = (1.0, 400.0);
    let mut signal = vec![0.0; 20 * 400];
    let burst = common::sine(a, 5.0, fs, 2.0);
    signal[3200..3200 + burst.len()].copy_from_slice(&burst);
    let m = mtvv(&signal, fs, 1.0).unwrap();
    assert!((m - a / SQRT_2).abs() < 1e-9, "{m}");
    assert!((m / rms(&signal) - 10f64.sqrt()).abs() < 1e-9);
}

#[test]
fn exponential_running_rms_settles_to_the_rms_and_decays_with_tau() {
    // τ ds/dt = a² − s: for a constant a, s → a²; after switch-off s decays as e^{−t/τ}, so the
    // indication falls to 10 % (−20 dB) in τ ln 100 = 4.61 s (ISO 8041-1 Table 11: 4.61 s for
    // τ = 1 s).
    let fs = 1000.0;
    let mut e = ExponentialRms::new(1.0, fs);
    let mut last = 0.0;
    for _ in 0..20_000 {
        last = e.push(0.5);
    }
    assert!((last - 0.5).abs() < 1e-6);
    let mut t_10 = None;
    for i in 1..10_000 {
        let v = e.push(0.0);
        if v <= 0.05 && t_10.is_none() {
            t_10 = Some(i as f64 / fs);
        }
    }
    let t_10 = t_10.unwrap();
    assert!((t_10 - 100f64.ln()).abs() < 2e-3, "{t_10}");
}

#[test]
fn weighted_sine_quantities_follow_the_weighting_factor() {
    // Through the weighting: a_w = A |W(f)|/√2, CF → √2, VDV → A |W| (3T/8)^¼, MTVV/a_w → 1
    // (digital |W| within 1 % of the analog one below 31.6 Hz, tests/digital_weighting.rs).
    let options = EvaluationOptions {
        warm_up_s: 10.0,
        ..EvaluationOptions::default()
    };
    for (w, f, fs) in [
        (Weighting::Wk, 5.0, 200.0),
        (Weighting::Wd, 1.0, 500.0),
        (Weighting::Wb, 8.0, 1000.0),
    ] {
        let a = 1.3;
        let duration = 60.0;
        let signal = common::sine(a, f, fs, duration + 10.0);
        let m = evaluate_axis("sine", &signal, fs, w, &options).unwrap();
        let gain = w.analog_magnitude(f);
        assert!(
            (m.a_w_m_s2 / (a * gain / SQRT_2) - 1.0).abs() < 0.01,
            "{w}: {}",
            m.a_w_m_s2
        );
        assert!((m.crest_factor.unwrap() / SQRT_2 - 1.0).abs() < 0.01);
        let vdv_expected = a * gain * (3.0 * duration / 8.0).powf(0.25);
        assert!((m.vdv_m_s1_75 / vdv_expected - 1.0).abs() < 0.01);
        assert!((m.mtvv_ratio.unwrap() - 1.0).abs() < 0.01);
        assert!((m.duration_s - duration).abs() < 1e-9);
        assert!(!m.additional_methods_recommended());
    }
}

#[test]
fn single_half_sine_shock_exceeds_the_crest_and_vdv_limits() {
    // docs/standards.md#evaluation-quantities: one half-sine shock in a quiet record → CF > 9 and
    // VDV/(a_w T^¼) > 1.75 (ISO 2631-1 6.3.3: additional methods needed). 0.1 s, 5 Hz half-sine
    // of 3 m/s² in 60 s, weighted with Wk at 500 Hz.
    let fs = 500.0;
    let mut signal = vec![0.0; 60 * 500];
    for i in 0..50 {
        signal[10_000 + i] = 3.0 * (PI * i as f64 / 50.0).sin();
    }
    let m = evaluate_axis(
        "shock",
        &signal,
        fs,
        Weighting::Wk,
        &EvaluationOptions::default(),
    )
    .unwrap();
    assert!(
        m.crest_factor.unwrap() > 9.0,
        "CF {}",
        m.crest_factor.unwrap()
    );
    assert!(
        m.vdv_ratio.unwrap() > 1.75,
        "VDV ratio {}",
        m.vdv_ratio.unwrap()
    );
    assert!(m.mtvv_ratio.unwrap() > 1.5);
    assert!(m.additional_methods_recommended());
    // Unweighted, closed form: CF = √(T/(T_s/2)) = √(60/0.05) = 34.6 for a half-sine of
    // duration T_s = 0.1 s (mean square A²/2 over T_s).
    assert!((crest_factor(&signal).unwrap() - (60.0f64 / 0.05).sqrt()).abs() < 0.05);
    assert!((peak_abs(&signal) - 3.0).abs() < 0.01);
}

#[test]
fn comfort_reactions_follow_the_overlapping_bands() {
    // ISO 2631-1 Annex C: < 0.315 not uncomfortable; 0.315–0.63 a little; 0.5–1 fairly;
    // 0.8–1.6 uncomfortable; 1.25–2.5 very; > 2 extremely.
    use ComfortReaction::*;
    for (a, expected) in [
        (0.0, vec![NotUncomfortable]),
        (0.3, vec![NotUncomfortable]),
        (0.315, vec![ALittleUncomfortable]),
        (0.4, vec![ALittleUncomfortable]),
        (0.55, vec![ALittleUncomfortable, FairlyUncomfortable]),
        (0.7, vec![FairlyUncomfortable]),
        (0.9, vec![FairlyUncomfortable, Uncomfortable]),
        (1.1, vec![Uncomfortable]),
        (1.4, vec![Uncomfortable, VeryUncomfortable]),
        (2.0, vec![VeryUncomfortable]),
        (2.2, vec![VeryUncomfortable, ExtremelyUncomfortable]),
        (3.0, vec![ExtremelyUncomfortable]),
    ] {
        assert_eq!(comfort_reactions(a), expected, "a = {a}");
    }
    // Every value belongs to one or two bands.
    for i in 0..400 {
        let n = comfort_reactions(i as f64 * 0.01).len();
        assert!((1..=2).contains(&n));
    }
}

#[test]
fn vector_sums() {
    // ISO 2631-1 6.5: comfort k = 1 on x, y, z; health seated k = 1.4 on x, y.
    let (x, y, z) = (0.1, 0.2, 0.3);
    assert!((point_vector_sum(x, y, z, AxisFactors::COMFORT) - 0.14f64.sqrt()).abs() < 1e-12);
    let health = (0.14f64.powi(2) + 0.28f64.powi(2) + 0.09).sqrt();
    assert!((point_vector_sum(x, y, z, AxisFactors::HEALTH_SEATED) - health).abs() < 1e-12);
    assert!((total_vector_sum(&[0.3, 0.4]) - 0.5).abs() < 1e-12);
}

#[test]
fn percentile_is_linear_between_closest_ranks() {
    // rank p/100 (n − 1): for 1, 2, 3, 4 the 95th percentile is 3.85, the median 2.5.
    let v = [4.0, 1.0, 3.0, 2.0];
    assert!((percentile(&v, 95.0).unwrap() - 3.85).abs() < 1e-12);
    assert!((percentile(&v, 50.0).unwrap() - 2.5).abs() < 1e-12);
    assert_eq!(percentile(&v, 100.0), Some(4.0));
    assert_eq!(percentile(&[], 95.0), None);
    assert_eq!(percentile(&v, 101.0), None);
}
