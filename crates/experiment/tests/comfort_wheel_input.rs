//! The track input of the comfort test reaches the car with the right amplitude and the right
//! delays (thesis §4.2.4): the reference car (`vehicles/metro_reference.toml`, bogie centres
//! 10 m apart, wheelbase 2 m, Table 4.1) runs at constant speed over a vertical profile that is
//! a single cosine (one harmonic of the ORE B176 synthesis on a narrow wavelength band).
//!
//! - λ = 100 m at 20 m/s (0.2 Hz, far below the carbody bounce mode near 1.4 Hz): the car
//!   follows the rails, so the floor acceleration at the carbody centre has the amplitude
//!   A·(2πf)² times the geometric filters of the wheel spacing, cos(π·10/λ)·cos(π·2/λ).
//! - λ = 10 m at 10 m/s: both bogies see the same phase, the carbody only bounces.
//! - λ = 20 m at 10 m/s: the bogies see opposite phases, the carbody only pitches and the
//!   centre of the floor stays still.
//!
//! The bounce and pitch parts are (front ± rear)/2 of the floor sensors above the bogies.

use pneumetro_experiment::experiments::comfort::floor_sensors::{ComfortRunScenario, run_comfort};
use pneumetro_track::Track;
use pneumetro_track::irregularity::Component;
use pneumetro_vehicle::VehicleSpec;
use std::f64::consts::{PI, TAU};
use std::path::PathBuf;
use std::sync::Arc;

fn spec() -> VehicleSpec {
    VehicleSpec::from_file(&PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    )))
    .unwrap()
}

/// A straight 800 m track whose vertical profile is one cosine of wavelength ≈ `lambda_m`.
fn single_cosine_track(lambda_m: f64) -> Track {
    Track::from_toml_str(&format!(
        r#"
name = "single cosine"
length_m = 800.0
[irregularities]
spectrum = "ore_b176_low"
components = ["vertical"]
wavelength_min_m = {lo}
wavelength_max_m = {hi}
harmonics = 1
jitter = false
amplitude_scale = 30.0
seed = 1
fade_m = 40.0
"#,
        lo = lambda_m * 0.995,
        hi = lambda_m * 1.005
    ))
    .unwrap()
}

/// Root mean square of the vertical floor accelerations (centre, bounce, pitch) after the
/// warm-up, m/s², and the rail amplitude A (m) and wavelength (m).
fn run(lambda_m: f64, speed: f64, warm_up_s: f64, evaluated_s: f64) -> ([f64; 3], f64, f64) {
    let track = single_cosine_track(lambda_m);
    let sum = track
        .irregularity()
        .unwrap()
        .params()
        .synthesis(Component::Vertical, track.length_m())
        .unwrap();
    assert_eq!(sum.len(), 1);
    // amplitude read back from the track; without jitter the harmonic sits at the middle of
    // the band in Ω
    let amplitude = (2.0 * sum.variance()).sqrt();
    let p = track.irregularity().unwrap().params();
    let wavelength = 2.0 / (1.0 / p.wavelength_min_m + 1.0 / p.wavelength_max_m);
    let mut peak = 0.0f64;
    for k in 0..=20_000 {
        let s = 200.0 + 0.02 * k as f64;
        let r = track.rail_offsets(s, 0.0);
        assert!((r.left.vertical_m - r.right.vertical_m).abs() < 1e-15);
        peak = peak.max(r.left.vertical_m.abs());
    }
    assert!(
        (peak / amplitude - 1.0).abs() < 0.01,
        "{peak} vs {amplitude}"
    );
    // the warm-up covers the fade-in (40 m) under the rear wheelset (12 m behind the front
    // one) and the start transient of the carbody
    let mut sc = ComfortRunScenario::thesis(Arc::new(track), speed, evaluated_s);
    sc.warm_up_s = warm_up_s;
    sc.run.t_end_s = sc.warm_up_s + evaluated_s;
    let (series, _) = run_comfort(&spec(), &sc).unwrap();
    let g = spec().gravity_m_per_s2;
    let skip = (sc.warm_up_s * sc.sample_rate_hz()).round() as usize;
    let z = |name: &str| -> Vec<f64> {
        let s = series.iter().find(|s| s.name == name).unwrap();
        s.xyz_m_per_s2[2][skip..].iter().map(|a| a - g).collect()
    };
    let (c, f, r) = (z("floor_centre"), z("floor_front"), z("floor_rear"));
    let rms = |x: &mut dyn Iterator<Item = f64>| {
        let v: Vec<f64> = x.collect();
        (v.iter().map(|a| a * a).sum::<f64>() / v.len() as f64).sqrt()
    };
    let out = [
        rms(&mut c.iter().copied()),
        rms(&mut f.iter().zip(&r).map(|(f, r)| 0.5 * (f + r))),
        rms(&mut f.iter().zip(&r).map(|(f, r)| 0.5 * (f - r))),
    ];
    println!(
        "λ {wavelength:.2} m, {speed} m/s, A {:.3} mm: r.m.s. centre {:.4e}, bounce {:.4e}, pitch {:.4e} m/s²",
        1e3 * amplitude,
        out[0],
        out[1],
        out[2]
    );
    (out, amplitude, wavelength)
}

#[test]
fn slow_wave_is_followed_with_the_rail_amplitude() {
    // 0.2 Hz: two whole periods in the 10 s evaluated
    let ([centre, _, _], a, lambda) = run(100.0, 20.0, 8.0, 10.0);
    let f = 20.0 / lambda;
    let expected = a * (TAU * f).powi(2) * (PI * 10.0 / lambda).cos() * (PI * 2.0 / lambda).cos()
        / 2f64.sqrt();
    assert!(
        (centre / expected - 1.0).abs() < 0.1,
        "centre floor r.m.s. {centre:.4e} m/s² vs quasi-static {expected:.4e} m/s²"
    );
}

#[test]
fn bogie_spacing_sets_bounce_and_pitch() {
    // λ = bogie spacing: in phase, bounce only
    let ([centre, bounce, pitch], _, _) = run(10.0, 10.0, 6.0, 6.0);
    assert!(
        pitch < 0.05 * bounce,
        "λ 10 m: pitch {pitch:e}, bounce {bounce:e}"
    );
    assert!(
        (centre / bounce - 1.0).abs() < 0.05,
        "{centre:e} vs {bounce:e}"
    );
    // λ = twice the bogie spacing: opposite phases, pitch only
    let ([centre, bounce, pitch], _, _) = run(20.0, 10.0, 6.0, 6.0);
    assert!(
        bounce < 0.05 * pitch,
        "λ 20 m: pitch {pitch:e}, bounce {bounce:e}"
    );
    assert!(
        centre < 0.05 * pitch,
        "λ 20 m: centre {centre:e}, pitch {pitch:e}"
    );
}
