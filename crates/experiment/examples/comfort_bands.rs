//! Where the comfort test's weighted acceleration comes from (thesis §4.2.4, Tables 4.5, 4.8):
//! one comfort run of a car on the comfort track, with the ISO 2631-1 Wk-weighted r.m.s. of the
//! vertical floor acceleration at each sensor (time-domain filter and, as a check, the
//! frequency-domain integral ∫ PSD·|Wk|² df), its split into one-third-octave bands and into
//! carbody bounce ((front + rear)/2) and pitch ((front − rear)/2) at the bogie sensors.
//!
//! ```sh
//! cargo run --release -p pneumetro-experiment --example comfort_bands -- \
//!     [vehicle=vehicles/metro_reference.toml] [speed=20] [duration=100] \
//!     [spectrum=ore_b176_low] [lambda_min=1] [lambda_max=120] [components=vertical,cross_level] \
//!     [scale=1] [seed=N] [irr.FIELD=TOML_VALUE …] [shape=cycles]
//! ```
//! `shape=cycles` evaluates the spectrum formula with the spatial frequency in cycles/m and
//! reads it as a density per cycle/m (a unit mix-up that moves every knee of the spectrum
//! 2π towards shorter wavelengths), to see what such a track would do to the car.
//! Paths are relative to the repository root. The track is `tracks/thesis_comfort_ore_low.toml`
//! with the given fields replaced.

use pneumetro_comfort::Weighting;
use pneumetro_comfort::metrics::{EvaluationOptions, evaluate_axis};
use pneumetro_comfort::spectrum::{WelchOptions, welch};
use pneumetro_experiment::experiments::comfort::floor_sensors::{ComfortRunScenario, run_comfort};
use pneumetro_track::Track;
use pneumetro_track::irregularity::Irregularity;
use pneumetro_vehicle::VehicleSpec;
use std::f64::consts::TAU;
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

fn root(p: &str) -> String {
    format!("{}/../../{p}", env!("CARGO_MANIFEST_DIR"))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |k: &str| {
        args.iter()
            .find_map(|a| a.strip_prefix(&format!("{k}=")).map(str::to_string))
    };
    let num = |k: &str, d: f64| arg(k).and_then(|v| v.parse().ok()).unwrap_or(d);
    let vehicle = arg("vehicle").unwrap_or_else(|| "vehicles/metro_reference.toml".into());
    let speed = num("speed", 20.0);
    let duration = num("duration", 100.0);
    let spec = VehicleSpec::from_file(Path::new(&root(&vehicle))).unwrap();
    let text = std::fs::read_to_string(root("tracks/thesis_comfort_ore_low.toml")).unwrap();
    let mut table: toml::Table = text.parse().unwrap();
    let irr = table["irregularities"].as_table_mut().unwrap();
    if let Some(s) = arg("spectrum") {
        irr.insert("spectrum".into(), toml::Value::String(s));
    }
    for (k, field) in [
        ("lambda_min", "wavelength_min_m"),
        ("lambda_max", "wavelength_max_m"),
        ("scale", "amplitude_scale"),
    ] {
        if let Some(v) = arg(k).and_then(|v| v.parse::<f64>().ok()) {
            irr.insert(field.into(), toml::Value::Float(v));
        }
    }
    if let Some(v) = arg("seed").and_then(|v| v.parse::<i64>().ok()) {
        irr.insert("seed".into(), toml::Value::Integer(v));
    }
    // any other field of [irregularities]: `irr.FIELD=TOML_VALUE`
    for a in &args {
        if let Some((k, v)) = a.strip_prefix("irr.").and_then(|kv| kv.split_once('=')) {
            let value: toml::Table = format!("v = {v}").parse().unwrap();
            irr.insert(k.into(), value["v"].clone());
        }
    }
    if let Some(c) = arg("components") {
        let list = c
            .split(',')
            .map(|s| toml::Value::String(s.into()))
            .collect();
        irr.insert("components".into(), toml::Value::Array(list));
    }
    let mut track = Track::from_toml_str(&table.to_string()).unwrap();
    if arg("shape").as_deref() == Some("cycles") {
        // hypothesis test: the published formula evaluated with the spatial frequency in
        // cycles/m and read as a density per cycle/m, S'(Ω) = S(Ω/2π)/2π (knees 2π shorter)
        let irr = track.irregularity().unwrap();
        let spectrum = irr.params().spectrum;
        let psd = move |c, w: f64| spectrum.psd(c, w / TAU).unwrap_or(0.0) / TAU;
        let irr = Irregularity::generate_with_psd(irr.params(), track.length_m(), &psd).unwrap();
        track = track.with_irregularity(irr);
    }
    let track = Arc::new(track);
    let sc = ComfortRunScenario::thesis(track, speed, duration);
    let wall = Instant::now();
    let (series, _) = run_comfort(&spec, &sc).unwrap();
    let fs = sc.sample_rate_hz();
    let skip = (sc.warm_up_s * fs).round() as usize;
    let g = spec.gravity_m_per_s2;
    let options = EvaluationOptions {
        warm_up_s: sc.warm_up_s,
        ..EvaluationOptions::default()
    };
    println!(
        "{vehicle}, {speed} m/s, {duration} s evaluated, track: {:?} ({:.1} s wall)",
        table["irregularities"].to_string().replace('\n', "; "),
        wall.elapsed().as_secs_f64()
    );
    let vertical = |name: &str| -> Vec<f64> {
        let s = series.iter().find(|s| s.name == name).unwrap();
        s.xyz_m_per_s2[2].iter().map(|a| a - g).collect()
    };
    let bands: Vec<f64> = (-10..=13).map(|n| 10f64.powf(n as f64 / 10.0)).collect();
    let welch_opts = WelchOptions {
        segment_s: 20.0,
        overlap: 0.5,
    };
    let wk2 = |f: f64| Weighting::Wk.analog_magnitude(f).powi(2);
    let mut rows: Vec<(String, Vec<f64>)> = Vec::new();
    for name in ["floor_centre", "floor_front", "floor_rear"] {
        let z = vertical(name);
        let m = evaluate_axis(name, &z, fs, Weighting::Wk, &options).unwrap();
        let psd = welch(&z[skip..], fs, &welch_opts).unwrap();
        let aw_f = psd.weighted_integral(0.0, 0.5 * fs, wk2).sqrt();
        let rms = psd.band_mean_square(0.0, 0.5 * fs).sqrt();
        println!(
            "{name:>12}: a_w(Wk) {:.4} m/s² (frequency domain {:.4}), unweighted r.m.s. {rms:.4} m/s²",
            m.a_w_m_s2, aw_f
        );
        rows.push((
            name.into(),
            bands
                .iter()
                .map(|&fc| {
                    let (lo, hi) = (fc * 10f64.powf(-0.05), fc * 10f64.powf(0.05));
                    psd.weighted_integral(lo, hi, wk2).sqrt()
                })
                .collect(),
        ));
    }
    let (front, rear) = (vertical("floor_front"), vertical("floor_rear"));
    for (label, sign) in [("bounce (f+r)/2", 1.0), ("pitch (f−r)/2", -1.0)] {
        let x: Vec<f64> = front
            .iter()
            .zip(&rear)
            .map(|(f, r)| 0.5 * (f + sign * r))
            .collect();
        let m = evaluate_axis(label, &x, fs, Weighting::Wk, &options).unwrap();
        let psd = welch(&x[skip..], fs, &welch_opts).unwrap();
        println!("{label:>14}: a_w(Wk) {:.4} m/s²", m.a_w_m_s2);
        rows.push((
            label.into(),
            bands
                .iter()
                .map(|&fc| {
                    let (lo, hi) = (fc * 10f64.powf(-0.05), fc * 10f64.powf(0.05));
                    psd.weighted_integral(lo, hi, wk2).sqrt()
                })
                .collect(),
        ));
    }
    print!(
        "\nWk-weighted r.m.s. per one-third-octave band, m/s²\n{:>8}",
        "f Hz"
    );
    for (n, _) in &rows {
        print!(" {n:>14}");
    }
    println!();
    for (k, fc) in bands.iter().enumerate() {
        print!("{fc:>8.2}");
        for (_, v) in &rows {
            print!(" {:>14.5}", v[k]);
        }
        println!();
    }
}
