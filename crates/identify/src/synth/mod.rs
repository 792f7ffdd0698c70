//! The generator of synthetic measured datasets (issue: `pneumetro synth`): the bench
//! protocol of thesis chapter 3 (quasi-static at two pressures, deflate, steps, sine dwells at
//! twelve frequencies 0.5–20 Hz, two amplitudes, long and short line, orifice, bellows only),
//! nuisance parameters drawn per seed, realistic artefacts (AR(1) plus white noise,
//! quantisation, thermocouple lag, force offset and its drift) and exactly one hidden
//! mechanism or none. It simulates with [`Numerics::generator`] — another Runge–Kutta
//! tableau, smaller steps, four times the pipe cells and relaxation branches of the fitted
//! model — so the identifier never fits data made by its own discrete model. The truth is
//! written to a separate file that the identifier never reads.

mod protocol;

pub use protocol::{Protocol, ProtocolOptions, TestPlan};

use crate::dataset::{Dataset, DatasetError, Manifest, Record};
use crate::model::air::MU_AIR;
use crate::model::force::load_cell_force;
use crate::model::predict::simulate_samples_gas;
use crate::model::{Excitation, LineGeometry, Numerics, RigParameters, RigSetup, simulate_gas};
use crate::stats::rng::Rng;
use nalgebra::Complex;
use serde::Serialize;
use std::path::Path;

/// Hidden effects the generator knows: the library names, an out-of-library fixture
/// resonance of the load cell, and none.
pub const EFFECTS: [&str; 10] = [
    "none",
    "wall_thermal_inertia",
    "pipe_wave",
    "rubber_friction",
    "rubber_viscoelastic",
    "leakage",
    "sensor_delay",
    "eff_area_nonlinearity",
    "emergency_spring_contact",
    "fixture_resonance",
];

/// What the generator used (written to `truth.json`, never read by the identifier).
#[derive(Clone, Debug, Serialize)]
pub struct Truth {
    pub effect: String,
    /// Factor applied to the hidden effect's magnitude parameters (1: the clear size of the
    /// hidden-effect tests).
    pub effect_size: f64,
    pub seed: u64,
    pub protocol: String,
    pub parameters: RigParameters,
    /// The hidden effect's parameters under the library's names.
    pub effect_parameters: Vec<(String, f64)>,
    /// Fixture resonance (out-of-library effect): natural frequency, Hz, and damping ratio.
    pub fixture_resonance: Option<(f64, f64)>,
    pub force_noise_white_n: f64,
    pub force_noise_ar_n: f64,
    pub pressure_noise_white_pa: f64,
    pub pressure_noise_ar_pa: f64,
    pub noise_ar1: f64,
    pub force_offset_n: f64,
    pub force_drift_n_per_s: f64,
    /// Initial gauge pressure of each test, Pa (the manifest states it rounded to 100 Pa, as
    /// a bench gauge would).
    pub initial_pressures_pa: Vec<f64>,
}

/// Why generation failed.
#[derive(Debug, thiserror::Error)]
pub enum SynthError {
    #[error("unknown effect \"{0}\"; allowed: {list}", list = EFFECTS.join(", "))]
    UnknownEffect(String),
    #[error("effect size {0}: must be a finite number > 0")]
    EffectSize(f64),
    #[error("simulation of test \"{0}\" failed: {1}")]
    Simulation(String, String),
    #[error("{path}: cannot write: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error(transparent)]
    Dataset(#[from] DatasetError),
}

struct Noise {
    white: f64,
    ar: f64,
    rho: f64,
    quantum: f64,
}

impl Noise {
    fn apply(&self, rng: &mut Rng, y: &mut [f64]) {
        let s = (1.0 - self.rho * self.rho).sqrt();
        let mut a = rng.normal();
        for v in y.iter_mut() {
            *v += self.white * rng.normal() + self.ar * a;
            a = self.rho * a + s * rng.normal();
            if self.quantum > 0.0 {
                *v = (*v / self.quantum).round() * self.quantum;
            }
        }
    }
}

/// First-order lag of a thermocouple (exact for a piecewise-linear input).
fn thermocouple(t: &[f64], y: &[f64], tau: f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(y.len());
    let mut s = y[0];
    out.push(s);
    for k in 1..y.len() {
        let h = t[k] - t[k - 1];
        let sl = (y[k] - y[k - 1]) / h;
        let e = (-h / tau).exp();
        s = y[k] - sl * tau + (s - y[k - 1] + sl * tau) * e;
        out.push(s);
    }
    out
}

/// Second-order fixture resonance on the force channel: m ẍ_f + ... as a low-pass
/// H(s) = ω²/(s² + 2ζωs + ω²), integrated with RK4 substeps and the input linear between
/// samples.
fn fixture_filter(t: &[f64], f: &[f64], fn_hz: f64, zeta: f64) -> Vec<f64> {
    let w = 2.0 * std::f64::consts::PI * fn_hz;
    let mut y = [f[0], 0.0];
    let mut out = vec![f[0]];
    for k in 1..f.len() {
        let h = t[k] - t[k - 1];
        let n = ((h * w / 0.1).ceil() as usize).max(1);
        let dt = h / n as f64;
        for i in 0..n {
            let u = |tt: f64| f[k - 1] + (f[k] - f[k - 1]) * (tt / h);
            let der = |y: [f64; 2], tt: f64| [y[1], w * w * (u(tt) - y[0]) - 2.0 * zeta * w * y[1]];
            let t0 = i as f64 * dt;
            let k1 = der(y, t0);
            let k2 = der(
                [y[0] + 0.5 * dt * k1[0], y[1] + 0.5 * dt * k1[1]],
                t0 + 0.5 * dt,
            );
            let k3 = der(
                [y[0] + 0.5 * dt * k2[0], y[1] + 0.5 * dt * k2[1]],
                t0 + 0.5 * dt,
            );
            let k4 = der([y[0] + dt * k3[0], y[1] + dt * k3[1]], t0 + dt);
            for j in 0..2 {
                y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
        }
        out.push(y[0]);
    }
    out
}

/// Draws the nuisance parameters and the hidden effect of a seed; the effect's magnitude
/// parameters (those whose null is 0: wall capacities, pipe fraction, leak conductance,
/// friction force, loss stiffness, delay, d²A_e/dz², contact stiffness) are multiplied by
/// `size` after the draw, so the same seed at another size differs only in the effect's
/// magnitude (the fixture resonance has no magnitude and ignores `size`).
fn draw_truth(
    effect: &str,
    seed: u64,
    size: f64,
    protocol: &Protocol,
) -> Result<Truth, SynthError> {
    if !EFFECTS.contains(&effect) {
        return Err(SynthError::UnknownEffect(effect.into()));
    }
    if !(size.is_finite() && size > 0.0) {
        return Err(SynthError::EffectSize(size));
    }
    let mut rng = Rng::stream(seed, 1);
    let mut p = RigParameters::baseline(protocol.lines.len());
    p.v_b0_m3 = rng.range(0.0135, 0.0165);
    p.dvb_dz_m2 = rng.range(0.125, 0.155);
    p.ae0_m2 = rng.range(0.128, 0.142);
    p.dae_dz_m = rng.range(-0.48, -0.30);
    p.h_bellows_w_per_k = rng.range(6.0, 12.0);
    p.h_tank_w_per_k = rng.range(3.0, 7.0);
    for (k, l) in protocol.lines.iter().enumerate() {
        p.line_loss[k] = rng.range(0.8, 1.2) * l.nominal_loss;
    }
    p.moving_mass_kg = protocol.base_mass_kg;
    let mut ep: Vec<(String, f64)> = Vec::new();
    let mut fixture = None;
    match effect {
        "wall_thermal_inertia" => {
            p.wall_bellows.capacity_j_per_k = rng.range(70.0, 130.0);
            p.wall_tank.capacity_j_per_k = rng.range(120.0, 220.0);
            p.wall_split = rng.range(0.3, 0.6);
            ep = vec![
                (
                    "wall_capacity_bellows_j_per_k".into(),
                    p.wall_bellows.capacity_j_per_k,
                ),
                (
                    "wall_capacity_tank_j_per_k".into(),
                    p.wall_tank.capacity_j_per_k,
                ),
                ("wall_gas_side_resistance_share".into(), p.wall_split),
            ];
        }
        "pipe_wave" => {
            p.pipe_distributed_fraction = 1.0;
            ep = vec![("distributed_compliance_fraction".into(), 1.0)];
        }
        "leakage" => {
            let g = rng.range(3.0, 6.0);
            p.leak_conductance = g * 1e-12;
            ep = vec![("leak_conductance_1e_12_kg_per_s_pa".into(), g)];
        }
        "rubber_friction" => {
            p.friction_force_n = rng.range(150.0, 250.0);
            p.friction_x2_m = rng.range(3e-4, 8e-4);
            ep = vec![
                ("friction_force_n".into(), p.friction_force_n),
                ("friction_x2_m".into(), p.friction_x2_m),
            ];
        }
        "rubber_viscoelastic" => {
            p.ve_stiffness_n_per_m = rng.range(2.0e4, 3.5e4);
            p.ve_exponent = rng.range(-0.15, 0.15);
            ep = vec![
                ("loss_stiffness_n_per_m".into(), p.ve_stiffness_n_per_m),
                ("spectrum_exponent".into(), p.ve_exponent),
            ];
        }
        "sensor_delay" => {
            p.force_delay_s = rng.range(4e-4, 8e-4);
            ep = vec![("force_delay_s".into(), p.force_delay_s)];
        }
        "eff_area_nonlinearity" => {
            p.d2ae_dz2 = rng.range(15.0, 30.0) * if rng.uniform() < 0.5 { -1.0 } else { 1.0 };
            ep = vec![("d2ae_dz2".into(), p.d2ae_dz2)];
        }
        "emergency_spring_contact" => {
            p.contact_stiffness_n_per_m = rng.range(3e5, 8e5);
            p.contact_gap_m = rng.range(0.014, 0.016);
            ep = vec![
                (
                    "contact_stiffness_n_per_m".into(),
                    p.contact_stiffness_n_per_m,
                ),
                ("contact_gap_m".into(), p.contact_gap_m),
            ];
        }
        "fixture_resonance" => fixture = Some((rng.range(12.0, 14.0), rng.range(0.05, 0.1))),
        _ => {}
    }
    if size != 1.0 {
        p.wall_bellows.capacity_j_per_k *= size;
        p.wall_tank.capacity_j_per_k *= size;
        p.pipe_distributed_fraction *= size;
        p.leak_conductance *= size;
        p.friction_force_n *= size;
        p.ve_stiffness_n_per_m *= size;
        p.force_delay_s *= size;
        p.d2ae_dz2 *= size;
        p.contact_stiffness_n_per_m *= size;
        for (name, v) in ep.iter_mut() {
            let magnitude = [
                "wall_capacity_bellows_j_per_k",
                "wall_capacity_tank_j_per_k",
                "distributed_compliance_fraction",
                "leak_conductance_1e_12_kg_per_s_pa",
                "friction_force_n",
                "loss_stiffness_n_per_m",
                "force_delay_s",
                "d2ae_dz2",
                "contact_stiffness_n_per_m",
            ];
            if magnitude.contains(&name.as_str()) {
                *v *= size;
            }
        }
    }
    Ok(Truth {
        effect: effect.into(),
        effect_size: size,
        seed,
        protocol: protocol.name.clone(),
        parameters: p,
        effect_parameters: ep,
        fixture_resonance: fixture,
        force_noise_white_n: rng.range(8.0, 14.0),
        force_noise_ar_n: rng.range(8.0, 16.0),
        pressure_noise_white_pa: rng.range(80.0, 140.0),
        pressure_noise_ar_pa: rng.range(80.0, 160.0),
        noise_ar1: rng.range(0.0, 0.9),
        force_offset_n: -protocol.base_mass_kg * 9.81 + rng.range(-60.0, 60.0),
        force_drift_n_per_s: rng.range(-0.05, 0.05),
        initial_pressures_pa: protocol
            .tests
            .iter()
            .map(|t| t.pressure_gauge_pa * (1.0 + 0.01 * (rng.uniform() - 0.5)))
            .collect(),
    })
}

/// Generates a dataset in memory: the manifest text, the manifest, the records, the truth.
pub fn generate(
    effect: &str,
    seed: u64,
    protocol: &Protocol,
) -> Result<(String, Manifest, Vec<Record>, Truth), SynthError> {
    generate_sized(effect, seed, 1.0, protocol)
}

/// [`generate`] with the hidden effect's magnitude multiplied by `size` (> 0).
pub fn generate_sized(
    effect: &str,
    seed: u64,
    size: f64,
    protocol: &Protocol,
) -> Result<(String, Manifest, Vec<Record>, Truth), SynthError> {
    use rayon::prelude::*;
    let truth = draw_truth(effect, seed, size, protocol)?;
    let manifest_text = protocol.manifest_toml(seed, &truth);
    let manifest = Manifest::parse(&manifest_text, Path::new("dataset.toml"))?;
    let numerics = Numerics::generator();
    let records: Result<Vec<Record>, SynthError> = protocol
        .tests
        .par_iter()
        .enumerate()
        .map(|(i, plan)| {
            let mut rng = Rng::stream(seed, 1000 + i as u64);
            let mut p = truth.parameters.clone();
            if plan.sine.is_none() {
                // The distributed pipe's cells are acoustic (isentropic, linearised about the
                // initial state): valid for the dwells' sub-per-cent density swings, not for
                // the slow tests' large pressure changes held for minutes, where the line's
                // gas follows the chambers' heat exchange and the waves have died out. There
                // the line is lumped, its volume shared by the chambers (as in the fitted
                // model).
                p.pipe_distributed_fraction = 0.0;
            }
            let p0 = truth.initial_pressures_pa[i];
            let setup = RigSetup {
                ambient_pa: protocol.ambient_pa,
                ambient_k: protocol.ambient_k,
                tank: plan.line.map(|k| {
                    let l = &protocol.lines[k];
                    (
                        protocol.tank_m3,
                        LineGeometry {
                            length_m: l.length_m,
                            diameter_m: l.diameter_m,
                            index: k,
                        },
                    )
                }),
                p0_gauge_pa: p0,
                line_viscosity_pa_s: MU_AIR,
                vent: plan.vent,
            };
            let (t, z) = plan.displacement(protocol);
            let fail =
                |e: crate::model::SimError| SynthError::Simulation(plan.id.clone(), e.to_string());
            let gas = if let Some((f, a)) = plan.sine {
                let exc = Excitation::Sine {
                    x1: Complex::new(0.0, -a),
                    frequency_hz: f,
                    ramp_periods: 2.0,
                };
                // fine internal grid: the generator's own steps, outputs at the sample times
                let mut g = simulate_gas(&setup, &p, numerics, &exc, &t).map_err(fail)?;
                g.zdd_m_per_s2 = t.iter().map(|&tt| exc.eval(tt).2).collect();
                g
            } else {
                simulate_samples_gas(&setup, &p, numerics, &t, &z).map_err(fail)?
            };
            if plan.vent.is_some() {
                p.friction_force_n = 0.0;
            }
            let mut force = load_cell_force(
                &p,
                numerics.ve_branches,
                &gas.time_s,
                &gas.z_m,
                &gas.zdd_m_per_s2,
                &gas.p_bellows_pa,
            );
            if p.force_delay_s != 0.0 {
                let f0 = force.clone();
                let n = t.len();
                for (k, fv) in force.iter_mut().enumerate() {
                    let tt = t[k] - p.force_delay_s;
                    let j = t.partition_point(|&x| x <= tt).clamp(1, n - 1);
                    // cubic (Catmull–Rom) interpolation keeps the delay accurate at 20 Hz
                    let (j0, j1) = (j.saturating_sub(2), (j + 1).min(n - 1));
                    let u = ((tt - t[j - 1]) / (t[j] - t[j - 1])).clamp(0.0, 1.0);
                    let (y0, y1, y2, y3) = (f0[j0], f0[j - 1], f0[j], f0[j1]);
                    *fv = y1
                        + 0.5
                            * u
                            * (y2 - y0
                                + u * (2.0 * y0 - 5.0 * y1 + 4.0 * y2 - y3
                                    + u * (3.0 * (y1 - y2) + y3 - y0)));
                }
            }
            if let Some((fn_hz, zeta)) = truth.fixture_resonance {
                force = fixture_filter(&t, &force, fn_hz, zeta);
            }
            let t_start = if plan.sine.is_some() {
                plan.record_start_s
            } else {
                0.0
            };
            let k0 = t.partition_point(|&x| x < t_start - 1e-9);
            let mut rec = Record {
                time_s: t[k0..].to_vec(),
                displacement_m: z[k0..].to_vec(),
                force_n: Some(
                    force[k0..]
                        .iter()
                        .zip(&t[k0..])
                        .map(|(f, tt)| f + truth.force_offset_n + truth.force_drift_n_per_s * tt)
                        .collect(),
                ),
                p_bellows_gauge_pa: Some(gas.p_bellows_pa[k0..].to_vec()),
                p_tank_gauge_pa: if gas.p_tank_pa.is_empty() {
                    None
                } else {
                    Some(gas.p_tank_pa[k0..].to_vec())
                },
                temp_bellows_k: Some(
                    thermocouple(&t, &gas.t_bellows_k, protocol.thermocouple_s)[k0..].to_vec(),
                ),
                temp_tank_k: if gas.t_tank_k.is_empty() {
                    None
                } else {
                    Some(thermocouple(&t, &gas.t_tank_k, protocol.thermocouple_s)[k0..].to_vec())
                },
            };
            let fnoise = Noise {
                white: truth.force_noise_white_n,
                ar: truth.force_noise_ar_n,
                rho: truth.noise_ar1,
                quantum: 3.05,
            };
            let pnoise = Noise {
                white: truth.pressure_noise_white_pa,
                ar: truth.pressure_noise_ar_pa,
                rho: truth.noise_ar1,
                quantum: 16.8,
            };
            let znoise = Noise {
                white: 2e-7,
                ar: 0.0,
                rho: 0.0,
                quantum: 1e-7,
            };
            if let Some(f) = rec.force_n.as_mut() {
                fnoise.apply(&mut rng, f);
            }
            if let Some(v) = rec.p_bellows_gauge_pa.as_mut() {
                pnoise.apply(&mut rng, v);
            }
            if let Some(v) = rec.p_tank_gauge_pa.as_mut() {
                pnoise.apply(&mut rng, v);
            }
            znoise.apply(&mut rng, &mut rec.displacement_m);
            let tn = Noise {
                white: 0.01,
                ar: 0.0,
                rho: 0.0,
                quantum: 0.003,
            };
            if let Some(v) = rec.temp_bellows_k.as_mut() {
                tn.apply(&mut rng, v);
            }
            if let Some(v) = rec.temp_tank_k.as_mut() {
                tn.apply(&mut rng, v);
            }
            Ok(rec)
        })
        .collect();
    Ok((manifest_text, manifest, records?, truth))
}

/// Generates a dataset and writes it to `dir` (`dataset.toml`, one CSV per test) and the
/// truth to `dir/truth.json`.
pub fn write_dataset(
    effect: &str,
    seed: u64,
    protocol: &Protocol,
    dir: &Path,
) -> Result<Truth, SynthError> {
    write_dataset_sized(effect, seed, 1.0, protocol, dir)
}

/// [`write_dataset`] with the hidden effect's magnitude multiplied by `size` (> 0).
pub fn write_dataset_sized(
    effect: &str,
    seed: u64,
    size: f64,
    protocol: &Protocol,
    dir: &Path,
) -> Result<Truth, SynthError> {
    let (text, manifest, records, truth) = generate_sized(effect, seed, size, protocol)?;
    fn io(path: &Path) -> impl FnOnce(std::io::Error) -> SynthError + '_ {
        move |source| SynthError::Io {
            path: path.display().to_string(),
            source,
        }
    }
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let mp = dir.join("dataset.toml");
    std::fs::write(&mp, text).map_err(io(&mp))?;
    for (t, r) in manifest.tests.iter().zip(&records) {
        let path = dir.join(&t.file);
        r.write_csv(&path).map_err(io(&path))?;
    }
    let tp = dir.join("truth.json");
    std::fs::write(
        &tp,
        serde_json::to_string_pretty(&truth).expect("truth serialises"),
    )
    .map_err(io(&tp))?;
    Ok(truth)
}

/// Generates a dataset straight into memory as a [`Dataset`] (tests).
pub fn generate_dataset(
    effect: &str,
    seed: u64,
    protocol: &Protocol,
) -> Result<(Dataset, Truth), SynthError> {
    generate_dataset_sized(effect, seed, 1.0, protocol)
}

/// [`generate_dataset`] with the hidden effect's magnitude multiplied by `size` (> 0).
pub fn generate_dataset_sized(
    effect: &str,
    seed: u64,
    size: f64,
    protocol: &Protocol,
) -> Result<(Dataset, Truth), SynthError> {
    let (_, manifest, records, truth) = generate_sized(effect, seed, size, protocol)?;
    let ds = Dataset::from_parts(Path::new("synthetic"), manifest, records)?;
    Ok((ds, truth))
}
