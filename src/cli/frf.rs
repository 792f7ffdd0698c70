//! `pneumetro frf`: linear frequency response of the car to vertical track input and the
//! PSD prediction of the ISO 2631-1 W_k weighted floor acceleration (the comfort test of
//! thesis §4.2.4 in the frequency domain).

use crate::cli::common::{CliError, Global};
use pneumetro_comfort::Weighting;
use pneumetro_output::csv::{Column, CsvWriter};
use pneumetro_output::markdown::{Table, sig};
use pneumetro_output::plot::{Axes, Series, lines};
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::frequency_response::{
    CarLinearModel, EquivalentLinearisation, FixedPoint, LinearModelOptions, PsdPrediction,
    Spectrum, TrackResponse, TrackSpectrum, equivalent_linearisation, log_grid,
};

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Linear frequency response to track input and PSD-predicted comfort
#[derive(clap::Args)]
#[command(
    long_about = "Linear frequency response of a vehicle to vertical track input and the PSD prediction of the
ISO 2631-1 Wk weighted vertical floor acceleration (comfort test of thesis §4.2.4).

The full DAE is linearised about the static equilibrium; the wheelsets follow the rails
vertically (vertical profile and cross level, delayed by x_i/V between wheelsets) and are held
laterally. Per speed: a_w = sqrt(∫ |Wk|² |H|² G df) at each floor sensor, with the orifices
linearised as in the model (laminar below dp_small_pa) and, by statistical linearisation of
the √Δp law at the predicted RMS orifice flow, iterated to a fixed point.

Input: VEHICLE, a vehicle TOML file with floor sensors (e.g. vehicles/metro_reference.toml).
Output (with --out DIR): frf.csv and frf_equivalent.csv (f [Hz], |H| [m/s² per m], phase [deg]
per sensor and irregularity component), frf_<V>.svg, report.md."
)]
pub struct Args {
    /// Vehicle TOML file
    vehicle: PathBuf,
    /// Speeds, m/s (comma-separated)
    #[arg(long, value_name = "V", value_delimiter = ',', default_values_t = vec![10.0, 20.0])]
    speed_m_per_s: Vec<f64>,
    /// Write frf.csv, frf_equivalent.csv, frf_<V>.svg and report.md into this directory
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Track file whose irregularity spectrum, band and components are used (default: ORE B176
    /// low, wavelengths 1–120 m, vertical and cross level, as tracks/thesis_comfort_ore_low.toml)
    #[arg(long, value_name = "FILE")]
    track: Option<PathBuf>,
    /// Lowest frequency, Hz
    #[arg(long, default_value_t = 0.05)]
    f_min_hz: f64,
    /// Highest frequency, Hz
    #[arg(long, default_value_t = 40.0)]
    f_max_hz: f64,
    /// Frequencies (log-spaced)
    #[arg(long, default_value_t = 1500)]
    points: usize,
    /// Factor on the irregularity amplitudes (default: the track file's, 1 without a file)
    #[arg(long, value_name = "X")]
    amplitude_scale: Option<f64>,
    /// Heat-transfer coefficient h_eq of every chamber, W/K (default: the circuit file's)
    #[arg(long, value_name = "H")]
    heat_transfer_w_per_k: Option<f64>,
    /// Also tabulate a_w against the orifice regularisation width (linearised orifice
    /// damping), the tank volume (bounce frequency) and the track amplitude
    #[arg(long)]
    sensitivity: bool,
}

fn bad(e: impl std::fmt::Display) -> CliError {
    CliError::BadInput(e.to_string())
}

fn failed(e: impl std::fmt::Display) -> CliError {
    CliError::Failed(e.to_string())
}

fn wk(f: f64) -> f64 {
    Weighting::Wk.analog_magnitude(f)
}

/// One evaluated model at one speed.
struct Case {
    speed: f64,
    response: TrackResponse,
    prediction: PsdPrediction,
    bounce: Option<(f64, f64)>,
    in_phase_peak_hz: f64,
}

fn evaluate(
    car: &CarLinearModel,
    speed: f64,
    f: &[f64],
    track: &TrackSpectrum,
) -> Result<Case, CliError> {
    let response = car.track_response(speed, f).map_err(failed)?;
    let prediction = response.predict(track, &wk);
    Ok(Case {
        speed,
        in_phase_peak_hz: car
            .in_phase_peak_hz(&car.sensors[0].1, &log_grid(0.3, 5.0, 400))
            .map_err(failed)?,
        bounce: car.bounce_mode(),
        response,
        prediction,
    })
}

fn aw_cells(p: &PsdPrediction) -> Vec<String> {
    p.aw_z_m_per_s2.iter().map(|(_, v)| sig(*v, 3)).collect()
}

fn write_csv(path: &Path, cases: &[&Case]) -> Result<(), CliError> {
    let Some(first) = cases.first() else {
        return Ok(());
    };
    let mut cols = vec![
        Column::new("speed", "m/s"),
        Column::new("f", "Hz"),
        Column::new("wk", "1"),
    ];
    for s in &first.response.sensors {
        for c in ["vertical", "cross_level"] {
            cols.push(Column::new(&format!("{s}.{c}.abs"), "m/s2/m"));
            cols.push(Column::new(&format!("{s}.{c}.phase"), "deg"));
        }
    }
    let mut w = CsvWriter::create(path, &cols)?;
    for case in cases {
        let r = &case.response;
        for (k, &f) in r.f_hz.iter().enumerate() {
            let mut row = vec![case.speed, f, wk(f)];
            for h in &r.acceleration {
                for comp in h {
                    row.push(comp[k].norm());
                    row.push(comp[k].arg().to_degrees());
                }
            }
            w.write_row(&row)?;
        }
    }
    w.finish()?;
    Ok(())
}

fn plot(path: &Path, case: &Case, title: &str) -> Result<(), CliError> {
    let r = &case.response;
    let mags: Vec<Vec<f64>> = r
        .acceleration
        .iter()
        .map(|h| h[0].iter().map(|x| x.norm()).collect())
        .collect();
    let names: Vec<String> = r
        .sensors
        .iter()
        .map(|s| format!("{s} (vertical)"))
        .collect();
    let series: Vec<Series<'_>> = names
        .iter()
        .zip(&mags)
        .map(|(n, m)| Series::line(n, &r.f_hz, m))
        .collect();
    lines(
        path,
        title,
        "f [Hz]",
        "|a_z / z_v| [m/s² per m]",
        &series,
        Axes {
            x_log: true,
            y_log: true,
        },
    )?;
    Ok(())
}

/// Runs the subcommand.
pub fn run(args: Args, g: &Global) -> Result<(), CliError> {
    if !(args.f_min_hz > 0.0 && args.f_max_hz > args.f_min_hz && args.points >= 10) {
        return Err(bad(format!(
            "--f-min-hz {} / --f-max-hz {} / --points {}: need 0 < f_min < f_max and at least 10 points",
            args.f_min_hz, args.f_max_hz, args.points
        )));
    }
    if let Some(v) = args
        .speed_m_per_s
        .iter()
        .find(|v| !(v.is_finite() && **v > 0.0))
    {
        return Err(bad(format!("--speed-m-per-s {v}: must be positive")));
    }
    let spec = VehicleSpec::from_file(&args.vehicle).map_err(bad)?;
    let track = match &args.track {
        Some(p) => TrackSpectrum::of_track_file(p).map_err(bad)?,
        None => TrackSpectrum {
            spectrum: Spectrum::OreB176Low,
            wavelength_band_m: (1.0, 120.0),
            vertical: true,
            cross_level: true,
            amplitude_scale: 1.0,
        },
    };
    let mut track = track;
    if let Some(x) = args.amplitude_scale {
        if !(x.is_finite() && x > 0.0) {
            return Err(bad(format!("--amplitude-scale {x}: must be positive")));
        }
        track.amplitude_scale = x;
    }
    let f = log_grid(args.f_min_hz, args.f_max_hz, args.points);
    let opts = LinearModelOptions {
        heat_transfer_w_per_k: args.heat_transfer_w_per_k,
        ..Default::default()
    };
    let car = CarLinearModel::build(&spec, &opts).map_err(failed)?;
    if car.sensors.is_empty() {
        return Err(bad(format!(
            "{}: the vehicle has no [[sensor]] (floor points for the accelerations)",
            args.vehicle.display()
        )));
    }
    let mut plain = Vec::new();
    let mut equivalent: Vec<(Case, EquivalentLinearisation)> = Vec::new();
    for &v in &args.speed_m_per_s {
        plain.push(evaluate(&car, v, &f, &track)?);
        let eq = equivalent_linearisation(&spec, &opts, v, &f, &track, &wk, FixedPoint::default())
            .map_err(failed)?;
        let case = evaluate(&eq.model, v, &f, &track)?;
        equivalent.push((case, eq));
    }
    let mut md = format!(
        "# Frequency response and PSD comfort prediction of `{}`\n\n",
        car.vehicle
    );
    md.push_str(&format!(
        "Track: {:?}, wavelengths {}–{} m, vertical profile {}, cross level {}, amplitude × {}. \
         Wheelsets follow the rails vertically (delays x_i/V), held laterally; ISO 2631-1 Wk \
         (analog, ISO 8041-1) on the vertical floor acceleration; {} log-spaced frequencies \
         {}–{} Hz.\n\n",
        track.spectrum,
        track.wavelength_band_m.0,
        track.wavelength_band_m.1,
        track.vertical,
        track.cross_level,
        track.amplitude_scale,
        args.points,
        args.f_min_hz,
        args.f_max_hz
    ));
    let sensor_names: Vec<String> = car.sensors.iter().map(|(_, n)| n.clone()).collect();
    let mut head = vec![
        "V [m/s]".to_string(),
        "orifices".into(),
        "δ [Pa]".into(),
        "bounce f_n [Hz]".into(),
        "bounce ζ".into(),
    ];
    head.extend(sensor_names.iter().map(|n| format!("a_w z {n} [m/s²]")));
    head.push(format!("RMS z {} unweighted [m/s²]", sensor_names[0]));
    head.push("σ_q orifice [g/s]".into());
    let mut t = Table::new(&head);
    let dp_of = |m: &BTreeMap<String, f64>| {
        let v: Vec<f64> = m.values().copied().collect();
        if v.is_empty() {
            "–".to_string()
        } else {
            let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = v.iter().copied().fold(0.0, f64::max);
            if hi / lo < 1.05 {
                sig(lo, 3)
            } else {
                format!("{}–{}", sig(lo, 3), sig(hi, 3))
            }
        }
    };
    let flow = |p: &PsdPrediction| {
        let q: Vec<f64> = p
            .orifice_flow_rms_kg_per_s
            .iter()
            .map(|(_, q)| 1e3 * q)
            .collect();
        let lo = q.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = q.iter().copied().fold(0.0, f64::max);
        if q.is_empty() {
            "–".to_string()
        } else if hi / lo < 1.01 {
            sig(lo, 3)
        } else {
            format!("{}–{}", sig(lo, 3), sig(hi, 3))
        }
    };
    let file_dp: BTreeMap<String, f64> = car
        .orifices
        .iter()
        .map(|o| (o.name.clone(), o.dp_small_pa))
        .collect();
    for (c, (ce, eq)) in plain.iter().zip(&equivalent) {
        let mut row = vec![
            sig(c.speed, 3),
            "as in the file (laminar below δ)".into(),
            dp_of(&file_dp),
            c.bounce.map(|b| sig(b.0, 4)).unwrap_or_default(),
            c.bounce.map(|b| sig(b.1, 3)).unwrap_or_default(),
        ];
        row.extend(aw_cells(&c.prediction));
        row.push(sig(c.prediction.rms_z_m_per_s2[0].1, 3));
        row.push(flow(&c.prediction));
        t.row(&row);
        let mut row = vec![
            sig(ce.speed, 3),
            format!(
                "equivalent at σ_q ({} iterations, Δ {:.1} %)",
                eq.iterations,
                100.0 * eq.last_change
            ),
            dp_of(&eq.dp_small_pa),
            ce.bounce.map(|b| sig(b.0, 4)).unwrap_or_default(),
            ce.bounce.map(|b| sig(b.1, 3)).unwrap_or_default(),
        ];
        row.extend(aw_cells(&ce.prediction));
        row.push(sig(ce.prediction.rms_z_m_per_s2[0].1, 3));
        row.push(flow(&ce.prediction));
        t.row(&row);
    }
    md.push_str("## Predicted weighted RMS\n\n");
    md.push_str(&t.render());
    md.push_str(&format!(
        "\nIn-phase bounce peak of the floor-centre acceleration (all wheelsets together): {} Hz.\n",
        sig(plain[0].in_phase_peak_hz, 4)
    ));
    if args.sensitivity {
        md.push_str("\n## Sensitivity to the linearised orifice damping\n\n");
        let mut head = vec![
            "δ [Pa]".to_string(),
            "bounce f_n [Hz]".into(),
            "bounce ζ".into(),
        ];
        for &v in &args.speed_m_per_s {
            head.push(format!("a_w z centre at {v} m/s"));
        }
        let mut t = Table::new(&head);
        for dp in [1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6] {
            let o = LinearModelOptions {
                orifice_dp_small_pa: car.orifices.iter().map(|o| (o.name.clone(), dp)).collect(),
                ..opts.clone()
            };
            let m = CarLinearModel::build(&spec, &o).map_err(failed)?;
            let b = m.bounce_mode();
            let mut row = vec![
                sig(dp, 3),
                b.map(|b| sig(b.0, 4)).unwrap_or_default(),
                b.map(|b| sig(b.1, 3)).unwrap_or_default(),
            ];
            for &v in &args.speed_m_per_s {
                let c = evaluate(&m, v, &f, &track)?;
                row.push(sig(c.prediction.aw_z_m_per_s2[0].1, 3));
            }
            t.row(&row);
        }
        md.push_str(&t.render());
        md.push_str("\n## Sensitivity to the tank volume (bounce frequency), orifices equivalent-linearised\n\n");
        let mut head = vec![
            "tank volume × [1]".to_string(),
            "bounce f_n [Hz]".into(),
            "bounce ζ".into(),
        ];
        for &v in &args.speed_m_per_s {
            head.push(format!("a_w z centre at {v} m/s"));
        }
        let mut t = Table::new(&head);
        for scale in [0.25, 0.5, 1.0, 2.0, 4.0] {
            let o = LinearModelOptions {
                tank_volume_scale: Some(scale),
                ..opts.clone()
            };
            let mut row = vec![sig(scale, 3)];
            let mut cells = Vec::new();
            let mut bounce = None;
            for &v in &args.speed_m_per_s {
                let eq =
                    equivalent_linearisation(&spec, &o, v, &f, &track, &wk, FixedPoint::default())
                        .map_err(failed)?;
                bounce = eq.model.bounce_mode();
                cells.push(sig(eq.prediction.aw_z_m_per_s2[0].1, 3));
            }
            row.push(bounce.map(|b| sig(b.0, 4)).unwrap_or_default());
            row.push(bounce.map(|b| sig(b.1, 3)).unwrap_or_default());
            row.extend(cells);
            t.row(&row);
        }
        md.push_str(&t.render());
        md.push_str("\n(bounce f_n and ζ of the last speed's equivalent linearisation)\n");
        md.push_str("\n## Sensitivity to the track amplitude, orifices equivalent-linearised\n\n");
        md.push_str(
            "The equivalent orifice damping depends on the flow amplitude, so a_w is not \
             proportional to the track amplitude (ORE B176 high = low × 1.635 in amplitude).\n\n",
        );
        let mut head = vec!["amplitude × [1]".to_string()];
        for &v in &args.speed_m_per_s {
            head.push(format!("a_w z centre at {v} m/s"));
            head.push(format!("bounce ζ at {v} m/s"));
        }
        let mut t = Table::new(&head);
        for scale in [0.5, 1.0, 1.635, 2.0, 3.0, 4.0] {
            let tr = TrackSpectrum {
                amplitude_scale: track.amplitude_scale * scale,
                ..track
            };
            let mut row = vec![sig(scale, 4)];
            for &v in &args.speed_m_per_s {
                let eq =
                    equivalent_linearisation(&spec, &opts, v, &f, &tr, &wk, FixedPoint::default())
                        .map_err(failed)?;
                row.push(sig(eq.prediction.aw_z_m_per_s2[0].1, 3));
                row.push(
                    eq.model
                        .bounce_mode()
                        .map(|b| sig(b.1, 3))
                        .unwrap_or_default(),
                );
            }
            t.row(&row);
        }
        md.push_str(&t.render());
    }
    if !g.quiet || args.out.is_none() {
        print!("{md}");
    }
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).map_err(|e| failed(format!("{}: {e}", dir.display())))?;
        write_csv(&dir.join("frf.csv"), &plain.iter().collect::<Vec<_>>())?;
        write_csv(
            &dir.join("frf_equivalent.csv"),
            &equivalent.iter().map(|(c, _)| c).collect::<Vec<_>>(),
        )?;
        for (c, _) in &equivalent {
            plot(
                &dir.join(format!("frf_{}.svg", c.speed)),
                c,
                &format!(
                    "{}: floor vertical acceleration per m of vertical profile at {} m/s (orifices equivalent-linearised)",
                    car.vehicle, c.speed
                ),
            )?;
        }
        std::fs::write(dir.join("report.md"), &md)
            .map_err(|e| failed(format!("{}: {e}", dir.join("report.md").display())))?;
    }
    Ok(())
}
