//! The digital weighting filters: magnitude inside the ISO 8041-1:2017 Table 5 tolerances
//! around the Annex B design goal over the nominal range at every supported sample rate, close
//! to the analog definition, phase inside the Table 5 phase tolerance at ≥ 500 Hz, and the
//! reference sine of ISO 8041-1 Table 1 through the filter.

mod common;

use common::annex_b::band_centre_hz;
use pneumetro_comfort::metrics::{EvaluationOptions, evaluate_axis};
use pneumetro_comfort::{ComfortError, Weighting, WeightingFilter, weighted_series};

/// Log rates a simulation typically writes, plus odd ones, from the 200 Hz minimum up.
const RATES_HZ: [f64; 14] = [
    200.0, 210.0, 256.0, 300.0, 400.0, 441.0, 500.0, 800.0, 1000.0, 1024.0, 2000.0, 5000.0,
    20000.0, 48000.0,
];

const WHOLE_BODY: [Weighting; 7] = [
    Weighting::Wk,
    Weighting::Wd,
    Weighting::Wb,
    Weighting::WbEn12299,
    Weighting::Wc,
    Weighting::We,
    Weighting::Wj,
];

/// Upper end (Hz) of the check at `fs`: 80 Hz, the top of the whole-body nominal range
/// (ISO 8041-1 5.6), or 0.4·fs when lower (never the case from 200 Hz up).
fn top_hz(fs: f64) -> f64 {
    80.0_f64.min(0.4 * fs)
}

#[test]
fn digital_magnitude_inside_iso8041_tolerance_of_annex_b() {
    // ISO 8041-1 Table 5: +12 %/−11 % between ft2 = 0.631 Hz and ft3 = 63.1 Hz, +26 %/−21 % in
    // the skirts, around the Annex B design goal; bands n = −10 … 19 (0.1–79.4 Hz).
    for fs in RATES_HZ {
        for w in WHOLE_BODY.into_iter().chain([Weighting::Wf]) {
            let filter = WeightingFilter::new(w, fs).unwrap();
            let rows = common::annex_b(w);
            for &(n, factor, _) in rows {
                let f = band_centre_hz(n);
                let limit = if w == Weighting::Wf { 1.0 } else { top_hz(fs) };
                if f > limit * 1.0001 {
                    continue;
                }
                let (upper, lower) = w.tolerance(f);
                let ratio = filter.magnitude(f) / factor;
                assert!(
                    ratio <= 1.0 + upper && ratio >= 1.0 - lower,
                    "{w} at {fs} Hz, band {n} ({f:.3} Hz): digital/Annex B = {ratio:.4}"
                );
            }
        }
    }
}

#[test]
fn digital_magnitude_close_to_analog() {
    // Tighter than ISO 8041 (docs/standards.md#weighting-factors: ≤ 2 % in 0.5–31.5 Hz):
    // ≤ 1 % up to 31.6 Hz, ≤ 2 % up to 63.1 Hz, ≤ 5 % up to 80 Hz, at every rate from 200 Hz;
    // ≤ 0.1 % up to 80 Hz from 2 kHz. The bilinear transform gives −8.7 %, −49 % and −88 % at
    // 31.5, 63 and 80 Hz for fs = 200 Hz (docs/standards.md#weighting-factors).
    let mut worst_200: f64 = 0.0;
    for fs in RATES_HZ {
        for w in WHOLE_BODY {
            let filter = WeightingFilter::new(w, fs).unwrap();
            for i in 0..=400 {
                let f = 0.1 * (top_hz(fs) / 0.1f64).powf(i as f64 / 400.0);
                let dev = filter.magnitude(f) / w.analog_magnitude(f) - 1.0;
                let tol = if fs >= 2000.0 {
                    0.001
                } else if f <= 31.63 {
                    0.01
                } else if f <= 63.1 {
                    0.02
                } else {
                    0.05
                };
                assert!(
                    dev.abs() <= tol,
                    "{w} at {fs} Hz, {f:.2} Hz: deviation {:.3} %",
                    dev * 100.0
                );
                if fs == 200.0 {
                    worst_200 = worst_200.max(dev.abs());
                }
            }
        }
    }
    println!(
        "worst |digital/analog − 1| at 200 Hz, 0.1–80 Hz: {:.2} %",
        worst_200 * 100.0
    );
}

#[test]
fn wf_inside_tolerance_down_to_its_minimum_rate() {
    // Wf: Annex B Table B.5 bands up to ft4 = 1 Hz, Table 5 tolerances, at 10 Hz (its minimum)
    // and 50 Hz; and within 1 % of the analog value up to 1 Hz.
    for fs in [10.0, 50.0] {
        let filter = WeightingFilter::new(Weighting::Wf, fs).unwrap();
        for &(n, factor, _) in common::annex_b::WF {
            let f = band_centre_hz(n);
            if f > 1.0001 {
                continue;
            }
            let (upper, lower) = Weighting::Wf.tolerance(f);
            let ratio = filter.magnitude(f) / factor;
            assert!(
                ratio <= 1.0 + upper && ratio >= 1.0 - lower,
                "Wf {fs} Hz band {n}: {ratio}"
            );
            let dev = filter.magnitude(f) / Weighting::Wf.analog_magnitude(f) - 1.0;
            assert!(dev.abs() < 0.01, "Wf {fs} Hz band {n}: {dev}");
        }
    }
}

#[test]
fn high_rate_filter_follows_annex_b_up_to_400_hz() {
    // At 20 kHz the fit reaches 400 Hz: every Annex B band within Table 5 tolerances and within
    // 0.5 % of the design goal (beyond the 4-figure print rounding of the table).
    for w in WHOLE_BODY {
        if w == Weighting::WbEn12299 {
            continue;
        }
        let filter = WeightingFilter::new(w, 20_000.0).unwrap();
        for &(n, factor, _) in common::annex_b(w) {
            let ratio = filter.magnitude(band_centre_hz(n)) / factor;
            assert!((ratio - 1.0).abs() < 0.005, "{w} band {n}: {ratio}");
        }
    }
}

/// Phase of digital over analog, degrees, at `f`.
fn phase_deviation_deg(filter: &WeightingFilter, f: f64) -> f64 {
    (filter.response(f) / filter.weighting().analog_response(f))
        .arg()
        .to_degrees()
}

#[test]
fn phase_inside_iso8041_tolerance_from_500_hz() {
    // ISO 8041-1 Table 5 phase tolerance (for quantities other than r.m.s.): 6° between ft2 and
    // ft3, 12° in the skirts, over the nominal range 0.5–80 Hz. The filters carry a whole-sample
    // delay that aligns them with the analog phase; met from 500 Hz for the principal weightings.
    for fs in [500.0, 800.0, 1000.0, 1024.0, 2000.0, 5000.0, 20000.0] {
        for w in [
            Weighting::Wk,
            Weighting::Wd,
            Weighting::Wb,
            Weighting::Wc,
            Weighting::We,
        ] {
            let filter = WeightingFilter::new(w, fs).unwrap();
            for n in -3..=19 {
                let f = band_centre_hz(n);
                let tol = if (0.631..=63.1).contains(&f) {
                    6.0
                } else {
                    12.0
                };
                let dev = phase_deviation_deg(&filter, f);
                assert!(
                    dev.abs() <= tol,
                    "{w} at {fs} Hz, {f:.2} Hz: phase {dev:.2}°"
                );
            }
        }
    }
}

#[test]
fn phase_at_200_hz_is_a_time_shift_plus_a_bounded_residual() {
    // At 200 Hz the phase deviation is not inside ISO 8041's 6° near 63 Hz (printed below); the
    // part that is not a pure time shift stays ≤ 12° up to 80 Hz and ≤ 2° up to 16 Hz, and a
    // time shift leaves r.m.s., running r.m.s., MTVV, VDV and peaks unchanged.
    for w in [Weighting::Wk, Weighting::Wd, Weighting::Wb] {
        let filter = WeightingFilter::new(w, 200.0).unwrap();
        let lead = filter.phase_lead_samples();
        let mut worst_raw: f64 = 0.0;
        for i in 0..=100 {
            let f = 0.5 * (80.0f64 / 0.5).powf(i as f64 / 100.0);
            let raw = phase_deviation_deg(&filter, f);
            worst_raw = worst_raw.max(raw.abs());
            let residual = raw - (lead * 2.0 * std::f64::consts::PI * f / 200.0).to_degrees();
            let tol = if f <= 16.0 { 2.0 } else { 12.0 };
            assert!(
                residual.abs() <= tol,
                "{w} {f:.2} Hz: residual {residual:.2}°"
            );
        }
        println!(
            "{w} at 200 Hz: worst raw phase deviation {worst_raw:.1}°, lead {lead:.3} samples"
        );
    }
}

#[test]
fn reference_sine_through_the_digital_filter() {
    // ISO 8041-1 Table 1: 100 rad/s (15.915 Hz), 1 m/s² r.m.s. gives Wk 0.7718, Wd 0.1261,
    // Wc 0.5145, Wb 0.8126 (docs/standards.md#weighting-factors; We 0.0629 and Wj 1.0185 from
    // the formula). Within 1 % at 200 Hz, 500 Hz and 1 kHz (10 s warm-up, then 60 s).
    let f = 100.0 / (2.0 * std::f64::consts::PI);
    let options = EvaluationOptions {
        warm_up_s: 10.0,
        ..EvaluationOptions::default()
    };
    for fs in [200.0, 500.0, 1000.0] {
        let signal = common::sine(std::f64::consts::SQRT_2, f, fs, 70.0);
        for (w, expected) in [
            (Weighting::Wk, 0.7718),
            (Weighting::Wd, 0.1261),
            (Weighting::Wc, 0.5145),
            (Weighting::Wb, 0.8126),
            (Weighting::We, 0.0629),
            (Weighting::Wj, 1.0185),
        ] {
            let m = evaluate_axis("reference sine", &signal, fs, w, &options).unwrap();
            let dev = m.a_w_m_s2 / expected - 1.0;
            assert!(
                dev.abs() < 0.01,
                "{w} at {fs} Hz: a_w = {:.5}, expected {expected}",
                m.a_w_m_s2
            );
        }
    }
    // Wf: 2.5 rad/s, factor 0.3888 (ISO 8041-1 Table 1, docs/standards.md#weighting-factors),
    // at 20 Hz.
    let f = 2.5 / (2.0 * std::f64::consts::PI);
    let signal = common::sine(std::f64::consts::SQRT_2, f, 20.0, 900.0);
    let options = EvaluationOptions {
        warm_up_s: 100.0,
        ..EvaluationOptions::default()
    };
    let m = evaluate_axis("Wf reference sine", &signal, 20.0, Weighting::Wf, &options).unwrap();
    assert!(
        (m.a_w_m_s2 / 0.3888 - 1.0).abs() < 0.01,
        "Wf: {}",
        m.a_w_m_s2
    );
}

#[test]
fn filter_is_a_cascade_of_second_order_sections_started_at_rest() {
    let mut filter = WeightingFilter::new(Weighting::Wk, 1000.0).unwrap();
    // High-pass, low-pass, transition, step and the one-sample delay.
    assert_eq!(filter.sections().len(), 5);
    assert_eq!(filter.delay_samples(), 1);
    let input = common::noise(5000, 7);
    let mut by_slice = vec![0.0; input.len()];
    filter.process_slice(&input, &mut by_slice);
    filter.reset();
    let by_sample: Vec<f64> = input.iter().map(|&x| filter.process(x)).collect();
    assert_eq!(by_slice, by_sample);
    assert_eq!(
        weighted_series("noise", &input, 1000.0, Weighting::Wk).unwrap(),
        by_sample
    );
    let mut bad = input.clone();
    bad[9] = f64::NAN;
    assert!(matches!(
        weighted_series("noise", &bad, 1000.0, Weighting::Wk),
        Err(ComfortError::NonFiniteSample { index: 9, .. })
    ));
    // DC is rejected by the band-limiting high-pass: a constant 9.81 m/s² decays to nothing.
    filter.reset();
    let mut last = 0.0;
    for _ in 0..60_000 {
        last = filter.process(9.81);
    }
    assert!(last.abs() < 1e-9, "{last}");
}

#[test]
fn sample_rate_below_minimum_is_refused() {
    for (w, fs) in [
        (Weighting::Wk, 199.9),
        (Weighting::Wd, 100.0),
        (Weighting::Wb, 0.0),
        (Weighting::Wc, -1000.0),
        (Weighting::Wk, f64::NAN),
        (Weighting::Wk, f64::INFINITY),
        (Weighting::Wf, 9.0),
    ] {
        match WeightingFilter::new(w, fs) {
            Err(ComfortError::SampleRate { min_hz, .. }) => {
                assert_eq!(min_hz, w.min_sample_rate_hz());
            }
            other => panic!("{w} at {fs} Hz: expected a sample-rate error, got {other:?}"),
        }
    }
    let message = WeightingFilter::new(Weighting::Wk, 100.0)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("100 Hz") && message.contains("200 Hz"),
        "{message}"
    );
}
