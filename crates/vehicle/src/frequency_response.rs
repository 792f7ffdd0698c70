//! Linear frequency response of the car to vertical track input and the PSD prediction of the
//! ISO 2631-1 weighted floor acceleration (thesis §4.2.4 comfort test, Table 4.5): an
//! independent, frequency-domain check of the time-domain comfort chain.
//!
//! The full vehicle DAE F(t, y, y') = 0 (mechanics, every pneumatic state) is linearised about
//! the static equilibrium, A δy + E δy' + (input terms) = 0 with A = ∂F/∂y and E = ∂F/∂y'
//! ([`crate::modes::jacobians`]). The track input is imposed as in the comfort run, whose
//! wheel/rail normal contact is a constraint (the wheels follow the rails vertically): the
//! vertical displacement z_i and the roll angle φ_i of every wheelset are prescribed,
//! z_i = z_v(s_i), φ_i = h(s_i)/(2b₀) with z_v the vertical profile, h the cross level (height
//! difference of the rails) and s_i = V t + x_i the abscissa of wheelset i. The wheelset rows
//! (whose reactions are the wheel loads) are dropped, the wheelset coordinates and rates move to
//! the right-hand side, and for a harmonic input e^{jωt} the descriptor system
//! (A + jω E) Y = −Σ_i w_i (a_i + jω e_i + jω a'_i − ω² e'_i) is solved for Y, with
//! w_i = e^{jω x_i/V} the delay of wheelset i, (a_i, e_i) the columns of A and E of its
//! coordinate and (a'_i, e'_i) those of its rate. The lateral wheelset motion (creep forces) is
//! not part of this linear model: the wheelsets are held laterally.
//!
//! Outputs: the vertical floor acceleration at each sensor of the vehicle file, −ω² ∂z_P/∂q Q
//! (first order in carbody axes: gravity projects on x and y only), and the mass flow into
//! each auxiliary tank through its orifice, jω m̂_tank.
//!
//! The orifices of the circuit follow the turbulent law q = k √|Δp| sign Δp (thesis Eq. 2.17)
//! regularised below δ (`dp_small_pa`, default 10 Pa) to q = k Δp/√δ: the linearised orifice
//! is this laminar conductance k/√δ, whatever the flow amplitude. The amplitude dependence is
//! represented by statistical (equivalent) linearisation of the quadratic law Δp = q|q|/k² at
//! the RMS flow σ_q of a Gaussian random flow: R_eq = E[dΔp/dq] = 2√(2/π) σ_q/k², the same
//! rule as for a quadratic damper F = c v|v| → c_eq = √(8/π) c σ_v (Roberts & Spanos, Random
//! Vibration and Statistical Linearization, §5). It is imposed through the regularisation
//! width, δ_eq = (k R_eq)² = (8/π) σ_q²/k², and iterated to a fixed point with σ_q from the
//! PSD of the linear model ([`equivalent_linearisation`]).

use crate::contact::{ContactProvider, WheelsetInfo};
use crate::equilibrium::{EquilibriumOptions, solve_equilibrium};
use crate::modes::{ModalAnalysis, jacobians, modes};
use crate::secondary::{LinearAirSprings, PneumaticOptions, PneumaticSecondary, Secondary};
use crate::{BuildOptions, Vehicle, VehicleDae, VehicleError, VehicleSpec};
use nalgebra::{Complex, DMatrix, DVector};
use pneumetro_dae::Dae;
use pneumetro_multibody::ModelBuilder;
pub use pneumetro_track::irregularity::{Component, Spectrum};
use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::sync::Arc;

/// Complex number of the responses.
pub type C64 = Complex<f64>;

/// How one prescribed input u(t) enters the linearised residual:
/// F ≈ A y + E y' + a u + e u' + a' u̇ + e' ü (u is a coordinate, u̇ its rate unknown).
#[derive(Clone, Debug, PartialEq)]
pub struct BaseInput {
    /// Name, e.g. `wheelset_front_1.z`.
    pub name: String,
    /// ∂F/∂u (column of A of the coordinate).
    pub a_coordinate: DVector<f64>,
    /// ∂F/∂u' (column of E of the coordinate).
    pub e_coordinate: DVector<f64>,
    /// ∂F/∂v_u (column of A of the rate).
    pub a_rate: DVector<f64>,
    /// ∂F/∂v_u' (column of E of the rate).
    pub e_rate: DVector<f64>,
}

impl BaseInput {
    /// Right-hand-side contribution −(a + jωe + jωa' − ω²e') of a unit harmonic input.
    fn forcing(&self, omega: f64) -> DVector<C64> {
        let jw = C64::new(0.0, omega);
        DVector::from_fn(self.a_coordinate.len(), |i, _| {
            -(C64::from(self.a_coordinate[i])
                + jw * self.e_coordinate[i]
                + jw * self.a_rate[i]
                + jw * jw * self.e_rate[i])
        })
    }
}

/// A linear descriptor system A y + E y' + Σ inputs = 0 with outputs c·y.
#[derive(Clone, Debug, PartialEq)]
pub struct DescriptorSystem {
    /// A = ∂F/∂y on the free unknowns.
    pub a: DMatrix<f64>,
    /// E = ∂F/∂y' on the free unknowns.
    pub e: DMatrix<f64>,
    /// Prescribed inputs.
    pub inputs: Vec<BaseInput>,
    /// Output functionals (rows over the free unknowns) and their names.
    pub outputs: Vec<(String, DVector<f64>)>,
}

/// Failure of a frequency response.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FrequencyResponseError {
    /// A + jωE is singular (ω on a pole of the system).
    #[error("A + jωE is singular at {frequency_hz} Hz")]
    Singular {
        /// Frequency, Hz.
        frequency_hz: f64,
    },
    /// Bad argument.
    #[error("{0}")]
    Parameter(String),
}

impl DescriptorSystem {
    /// Outputs c·Y for each excitation case at ω (rad/s): case k drives input i with the
    /// complex weight `cases[k][i]` (one entry per input). Returns `[case][output]`.
    pub fn response(
        &self,
        omega: f64,
        cases: &[Vec<C64>],
    ) -> Result<Vec<Vec<C64>>, FrequencyResponseError> {
        let n = self.a.nrows();
        let jw = C64::new(0.0, omega);
        let m = DMatrix::from_fn(n, n, |i, j| C64::from(self.a[(i, j)]) + jw * self.e[(i, j)]);
        let forcing: Vec<DVector<C64>> = self.inputs.iter().map(|b| b.forcing(omega)).collect();
        let mut rhs = DMatrix::<C64>::zeros(n, cases.len());
        for (k, w) in cases.iter().enumerate() {
            if w.len() != self.inputs.len() {
                return Err(FrequencyResponseError::Parameter(format!(
                    "excitation case {k} has {} weights for {} inputs",
                    w.len(),
                    self.inputs.len()
                )));
            }
            for (wi, f) in w.iter().zip(&forcing) {
                if *wi != C64::from(0.0) {
                    for i in 0..n {
                        rhs[(i, k)] += *wi * f[i];
                    }
                }
            }
        }
        let x = m.lu().solve(&rhs).ok_or(FrequencyResponseError::Singular {
            frequency_hz: omega / (2.0 * PI),
        })?;
        Ok((0..cases.len())
            .map(|k| {
                self.outputs
                    .iter()
                    .map(|(_, c)| (0..n).map(|i| x[(i, k)] * c[i]).sum())
                    .collect()
            })
            .collect())
    }
}

/// ∫ g(f) df by the trapezoidal rule on the increasing grid `f_hz`.
pub fn trapezoid(f_hz: &[f64], g: &[f64]) -> f64 {
    f_hz.windows(2)
        .zip(g.windows(2))
        .map(|(f, g)| 0.5 * (g[0] + g[1]) * (f[1] - f[0]))
        .sum()
}

/// `n` frequencies spaced logarithmically from `f_min_hz` to `f_max_hz` (both included).
pub fn log_grid(f_min_hz: f64, f_max_hz: f64, n: usize) -> Vec<f64> {
    let n = n.max(2);
    let r = (f_max_hz / f_min_hz).ln();
    (0..n)
        .map(|k| f_min_hz * (r * k as f64 / (n - 1) as f64).exp())
        .collect()
}

/// One-sided temporal PSD (per Hz) at frequency f of a one-sided spatial PSD S(Ω)
/// (m²/(rad/m)) travelled at speed V: G(f) = S(2πf/V)·2π/V, zero outside the wavelength band
/// [λ_min, λ_max] (f ∈ [V/λ_max, V/λ_min]).
pub fn temporal_psd(
    spectrum: Spectrum,
    component: Component,
    speed_m_per_s: f64,
    wavelength_band_m: (f64, f64),
    f_hz: f64,
) -> f64 {
    let (l_min, l_max) = wavelength_band_m;
    if f_hz < speed_m_per_s / l_max || f_hz > speed_m_per_s / l_min {
        return 0.0;
    }
    let omega_spatial = 2.0 * PI * f_hz / speed_m_per_s;
    spectrum
        .psd(component, omega_spatial)
        .map(|s| s * 2.0 * PI / speed_m_per_s)
        .unwrap_or(0.0)
}

/// A wheelset whose vertical motion and roll are prescribed by the track.
#[derive(Clone, Debug, PartialEq)]
pub struct PrescribedWheelset {
    /// Wheelset name.
    pub name: String,
    /// Abscissa relative to the vehicle reference point, m (positive ahead).
    pub offset_m: f64,
    /// Lateral semi-distance of the contact points b₀, m (roll = cross level / 2b₀).
    pub contact_semi_distance_m: f64,
    /// Index in [`DescriptorSystem::inputs`] of its vertical displacement.
    pub vertical_input: usize,
    /// Index of its roll angle.
    pub roll_input: usize,
}

/// The car linearised about its static equilibrium with the wheelsets' vertical motion and
/// roll as inputs.
#[derive(Clone, Debug)]
pub struct CarLinearModel {
    /// Vehicle name.
    pub vehicle: String,
    /// The descriptor system; outputs: `SENSOR.z_m` (vertical position of each floor sensor),
    /// then `TANK.mass_kg` (air mass of each orifice's tank).
    pub system: DescriptorSystem,
    /// The wheelsets.
    pub wheelsets: Vec<PrescribedWheelset>,
    /// Floor sensors (output index, name).
    pub sensors: Vec<(usize, String)>,
    /// Orifices (output index of the tank mass, orifice name, flow coefficient k of
    /// q = k√Δp in kg/(s·√Pa), regularisation width δ in Pa).
    pub orifices: Vec<OrificeOutput>,
    /// Eigenmodes of the same linearisation with the wheelsets fixed ([`crate::modes::modes`]).
    pub modes: ModalAnalysis,
}

impl CarLinearModel {
    /// The carbody bounce mode (the lowest underdamped mode, ζ < 0.9, whose dominant
    /// coordinate is `carbody.z`; a strongly restricted orifice adds a near-critical slow
    /// mode of the bellows–tank air exchange that the carbody also dominates): (f_n in Hz, ζ).
    pub fn bounce_mode(&self) -> Option<(f64, f64)> {
        self.modes
            .modes
            .iter()
            .find(|m| m.dominant == "carbody.z" && m.frequency_hz > 0.0 && m.damping_ratio < 0.9)
            .map(|m| (m.natural_frequency_hz, m.damping_ratio))
    }
}

/// An orifice of the circuit between a bellows and its tank.
#[derive(Clone, Debug, PartialEq)]
pub struct OrificeOutput {
    /// Orifice name.
    pub name: String,
    /// Output index of the mass of the chamber downstream (the tank).
    pub output: usize,
    /// k of q = k √|Δp| sign Δp (thesis Eq. 2.17, k = A √(2ρ/ξ)) at the equilibrium density,
    /// kg/(s·√Pa).
    pub flow_coefficient: f64,
    /// Regularisation width δ of the model, Pa (linearised conductance k/√δ).
    pub dp_small_pa: f64,
}

/// Options of [`CarLinearModel::build`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LinearModelOptions {
    /// h_eq of every chamber, W/K (None: the circuit file's).
    pub heat_transfer_w_per_k: Option<f64>,
    /// Regularisation width δ (Pa) of named orifices, overriding the circuit file's.
    pub orifice_dp_small_pa: BTreeMap<String, f64>,
    /// Scale on the volume of every tank downstream of an orifice (1 = the file's).
    pub tank_volume_scale: Option<f64>,
}

/// A contact provider that adds nothing: the wheelsets keep their 6 dof, which the
/// linearisation prescribes.
struct PrescribedWheelsets;

impl ContactProvider for PrescribedWheelsets {
    fn attach(&self, _: &mut ModelBuilder, _: &[WheelsetInfo]) -> Result<(), String> {
        Ok(())
    }
}

/// Orifice data read from the circuit table.
struct OrificeEntry {
    name: String,
    /// Downstream chamber (the tank).
    to: String,
    tank_volume_m3: f64,
    diameter_m: f64,
    loss_coefficient: f64,
    dp_small_pa: f64,
}

fn table_f64(t: &toml::Table, key: &str) -> Option<f64> {
    t.get(key)
        .and_then(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
}

/// Applies the options to the circuit table and lists its incompressible orifices.
fn prepare_circuit(
    spec: &VehicleSpec,
    opts: &LinearModelOptions,
) -> Result<(VehicleSpec, Vec<OrificeEntry>), VehicleError> {
    if spec.pneumatic.is_none() {
        return Ok((spec.clone(), Vec::new()));
    }
    let mut table = spec.circuit_table()?;
    let default_dp = table
        .get("options")
        .and_then(|o| o.as_table())
        .and_then(|o| table_f64(o, "dp_small_pa"))
        .unwrap_or(10.0);
    let mut entries = Vec::new();
    let mut tanks = Vec::new();
    if let Some(list) = table.get_mut("orifice").and_then(|o| o.as_array_mut()) {
        for o in list.iter_mut().filter_map(|o| o.as_table_mut()) {
            if o.get("model").and_then(|m| m.as_str()) != Some("incompressible") {
                continue;
            }
            let name = o
                .get("name")
                .and_then(|n| n.as_str())
                .unwrap_or("")
                .to_string();
            if let Some(dp) = opts.orifice_dp_small_pa.get(&name) {
                o.insert("dp_small_pa".into(), toml::Value::Float(*dp));
            }
            let (Some(to), Some(d), Some(xi)) = (
                o.get("to").and_then(|n| n.as_str()).map(str::to_string),
                table_f64(o, "diameter_m"),
                table_f64(o, "loss_coefficient"),
            ) else {
                continue;
            };
            tanks.push(to.clone());
            entries.push(OrificeEntry {
                tank_volume_m3: f64::NAN,
                dp_small_pa: table_f64(o, "dp_small_pa").unwrap_or(default_dp),
                name,
                to,
                diameter_m: d,
                loss_coefficient: xi,
            });
        }
    }
    if let Some(scale) = opts.tank_volume_scale {
        if !(scale.is_finite() && scale > 0.0) {
            return Err(VehicleError::invalid(
                &spec.file,
                "frequency response, tank_volume_scale",
                format!("{scale} must be a positive number"),
            ));
        }
        if let Some(list) = table.get_mut("chamber").and_then(|o| o.as_array_mut()) {
            for c in list.iter_mut().filter_map(|o| o.as_table_mut()) {
                let is_tank = c
                    .get("name")
                    .and_then(|n| n.as_str())
                    .is_some_and(|n| tanks.iter().any(|t| t == n));
                if let (true, Some(v)) = (is_tank, table_f64(c, "volume_m3")) {
                    c.insert("volume_m3".into(), toml::Value::Float(v * scale));
                }
            }
        }
    }
    // tank volumes (after scaling) for the equilibrium density
    if let Some(list) = table.get("chamber").and_then(|o| o.as_array()) {
        for c in list.iter().filter_map(|o| o.as_table()) {
            let name = c.get("name").and_then(|n| n.as_str());
            for e in entries.iter_mut().filter(|e| Some(e.to.as_str()) == name) {
                e.tank_volume_m3 = table_f64(c, "volume_m3").unwrap_or(f64::NAN);
            }
        }
    }
    Ok((spec.with_inline_circuit(table), entries))
}

impl CarLinearModel {
    /// Linearises the car of `spec` about its static equilibrium (pneumatic circuit of the
    /// file, or its linear air springs without a circuit).
    pub fn build(spec: &VehicleSpec, opts: &LinearModelOptions) -> Result<Self, VehicleError> {
        for (name, dp) in &opts.orifice_dp_small_pa {
            if !(dp.is_finite() && *dp > 0.0) {
                return Err(VehicleError::invalid(
                    &spec.file,
                    format!("frequency response, orifice `{name}` dp_small_pa"),
                    format!("{dp} must be a positive pressure in Pa"),
                ));
            }
        }
        let (spec, orifices) = prepare_circuit(spec, opts)?;
        let fixed = Vehicle::build(
            &spec,
            &BuildOptions {
                fix_wheelsets: true,
                ..Default::default()
            },
        )?;
        let free = Vehicle::build(
            &spec,
            &BuildOptions {
                contact: Some(Arc::new(PrescribedWheelsets)),
                ..Default::default()
            },
        )?;
        let file = spec.file.clone();
        if fixed.pneumatic.is_some() {
            let po = PneumaticOptions {
                heat_transfer_w_per_k: opts.heat_transfer_w_per_k,
            };
            let sf = PneumaticSecondary::from_vehicle(&fixed, &po)?;
            let sv = PneumaticSecondary::from_vehicle(&free, &po)?;
            linearise(
                &VehicleDae::new(fixed, sf),
                &VehicleDae::new(free, sv),
                &orifices,
            )
        } else {
            let missing = || {
                VehicleError::invalid(
                    &file,
                    "air springs",
                    "without a [pneumatic] circuit every air spring needs a `linear` model",
                )
            };
            let sf = LinearAirSprings::from_vehicle(&fixed).ok_or_else(missing)?;
            let sv = LinearAirSprings::from_vehicle(&free).ok_or_else(missing)?;
            linearise(&VehicleDae::new(fixed, sf), &VehicleDae::new(free, sv), &[])
        }
        .map_err(|m| VehicleError::invalid(&file, "frequency response", m))
    }

    /// Responses at speed V on the frequency grid `f_hz`: per frequency, for the vertical
    /// profile and the cross level, the floor accelerations (m/s² per m of irregularity) and
    /// the tank inflows (kg/s per m).
    pub fn track_response(
        &self,
        speed_m_per_s: f64,
        f_hz: &[f64],
    ) -> Result<TrackResponse, FrequencyResponseError> {
        if !(speed_m_per_s.is_finite() && speed_m_per_s > 0.0) {
            return Err(FrequencyResponseError::Parameter(format!(
                "speed_m_per_s = {speed_m_per_s} must be positive"
            )));
        }
        let ni = self.system.inputs.len();
        let mut out = TrackResponse {
            speed_m_per_s,
            f_hz: f_hz.to_vec(),
            sensors: self.sensors.iter().map(|(_, n)| n.clone()).collect(),
            orifices: self.orifices.iter().map(|o| o.name.clone()).collect(),
            acceleration: vec![[Vec::new(), Vec::new()]; self.sensors.len()],
            orifice_flow: vec![[Vec::new(), Vec::new()]; self.orifices.len()],
        };
        for &f in f_hz {
            let omega = 2.0 * PI * f;
            let mut vertical = vec![C64::from(0.0); ni];
            let mut cross = vec![C64::from(0.0); ni];
            for w in &self.wheelsets {
                let delay = C64::from_polar(1.0, omega * w.offset_m / speed_m_per_s);
                vertical[w.vertical_input] = delay;
                cross[w.roll_input] = delay / (2.0 * w.contact_semi_distance_m);
            }
            let r = self.system.response(omega, &[vertical, cross])?;
            for (case, rc) in r.iter().enumerate() {
                for (k, (o, _)) in self.sensors.iter().enumerate() {
                    out.acceleration[k][case].push(rc[*o] * (-omega * omega));
                }
                for (k, o) in self.orifices.iter().enumerate() {
                    out.orifice_flow[k][case].push(rc[o.output] * C64::new(0.0, omega));
                }
            }
        }
        Ok(out)
    }
}

impl CarLinearModel {
    /// Frequency (Hz) of the largest vertical acceleration of `sensor` on the grid `f_hz`
    /// when the wheelsets all move vertically together (no delay between them): the carbody
    /// bounce resonance as the floor sees it.
    pub fn in_phase_peak_hz(
        &self,
        sensor: &str,
        f_hz: &[f64],
    ) -> Result<f64, FrequencyResponseError> {
        let out = self
            .sensors
            .iter()
            .find(|(_, n)| n == sensor)
            .ok_or_else(|| FrequencyResponseError::Parameter(format!("no sensor `{sensor}`")))?
            .0;
        let mut w = vec![C64::from(0.0); self.system.inputs.len()];
        for ws in &self.wheelsets {
            w[ws.vertical_input] = C64::from(1.0);
        }
        let mut best = (0.0, f64::NAN);
        for &f in f_hz {
            let om = 2.0 * PI * f;
            let a = self.system.response(om, std::slice::from_ref(&w))?[0][out].norm() * om * om;
            if a > best.0 {
                best = (a, f);
            }
        }
        Ok(best.1)
    }
}

/// Frequency responses to the track (index 0: vertical profile, 1: cross level).
#[derive(Clone, Debug, PartialEq)]
pub struct TrackResponse {
    /// Speed, m/s.
    pub speed_m_per_s: f64,
    /// Frequencies, Hz.
    pub f_hz: Vec<f64>,
    /// Sensor names.
    pub sensors: Vec<String>,
    /// Orifice names.
    pub orifices: Vec<String>,
    /// Vertical floor acceleration per m of irregularity, `[sensor][component][frequency]`.
    pub acceleration: Vec<[Vec<C64>; 2]>,
    /// Mass flow into the tank per m of irregularity, kg/(s·m), `[orifice][component][f]`.
    pub orifice_flow: Vec<[Vec<C64>; 2]>,
}

/// Irregularity spectrum travelled by the car.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackSpectrum {
    /// Published spectrum.
    pub spectrum: Spectrum,
    /// Wavelength band (λ_min, λ_max), m.
    pub wavelength_band_m: (f64, f64),
    /// Whether the vertical profile is excited.
    pub vertical: bool,
    /// Whether the cross level is excited.
    pub cross_level: bool,
    /// Factor on the amplitudes (1 = the published level).
    pub amplitude_scale: f64,
}

impl TrackSpectrum {
    /// The irregularity spectrum, band, components and amplitude scale of a track file.
    pub fn of_track_file(path: &std::path::Path) -> Result<Self, String> {
        let track = pneumetro_track::Track::from_file(path).map_err(|e| e.to_string())?;
        let p = track
            .irregularity()
            .ok_or_else(|| format!("{}: the track has no [irregularities]", path.display()))?
            .params();
        Ok(Self {
            spectrum: p.spectrum,
            wavelength_band_m: (p.wavelength_min_m, p.wavelength_max_m),
            vertical: p.components.contains(Component::Vertical),
            cross_level: p.components.contains(Component::CrossLevel),
            amplitude_scale: p.amplitude_scale,
        })
    }

    /// One-sided temporal PSDs (per Hz) of (vertical profile, cross level) at f.
    pub fn temporal(&self, speed_m_per_s: f64, f_hz: f64) -> [f64; 2] {
        let s2 = self.amplitude_scale * self.amplitude_scale;
        let g = |c| {
            s2 * temporal_psd(
                self.spectrum,
                c,
                speed_m_per_s,
                self.wavelength_band_m,
                f_hz,
            )
        };
        [
            if self.vertical {
                g(Component::Vertical)
            } else {
                0.0
            },
            if self.cross_level {
                g(Component::CrossLevel)
            } else {
                0.0
            },
        ]
    }
}

/// RMS predicted from a response and the track spectrum.
#[derive(Clone, Debug, PartialEq)]
pub struct PsdPrediction {
    /// Weighted RMS of the vertical floor acceleration per sensor, m/s² (name, value).
    pub aw_z_m_per_s2: Vec<(String, f64)>,
    /// RMS (unweighted) of the vertical floor acceleration per sensor, m/s².
    pub rms_z_m_per_s2: Vec<(String, f64)>,
    /// RMS mass flow through each orifice, kg/s.
    pub orifice_flow_rms_kg_per_s: Vec<(String, f64)>,
}

impl TrackResponse {
    /// a_w = √(∫ |W(f)|² Σ_c |H_c(f)|² G_c(f) df) for each sensor (vertical profile and cross
    /// level independent), with `weighting` the magnitude |W(f)| (ISO 2631-1 W_k from
    /// crates/comfort), and the unweighted RMS of the accelerations and orifice flows.
    pub fn predict(&self, track: &TrackSpectrum, weighting: &dyn Fn(f64) -> f64) -> PsdPrediction {
        let psd: Vec<[f64; 2]> = self
            .f_hz
            .iter()
            .map(|&f| track.temporal(self.speed_m_per_s, f))
            .collect();
        let rms = |h: &[Vec<C64>; 2], w: &dyn Fn(f64) -> f64| {
            let g: Vec<f64> = (0..self.f_hz.len())
                .map(|k| {
                    let w2 = w(self.f_hz[k]).powi(2);
                    w2 * (h[0][k].norm_sqr() * psd[k][0] + h[1][k].norm_sqr() * psd[k][1])
                })
                .collect();
            trapezoid(&self.f_hz, &g).sqrt()
        };
        let one = |_: f64| 1.0;
        PsdPrediction {
            aw_z_m_per_s2: self
                .sensors
                .iter()
                .zip(&self.acceleration)
                .map(|(n, h)| (n.clone(), rms(h, weighting)))
                .collect(),
            rms_z_m_per_s2: self
                .sensors
                .iter()
                .zip(&self.acceleration)
                .map(|(n, h)| (n.clone(), rms(h, &one)))
                .collect(),
            orifice_flow_rms_kg_per_s: self
                .orifices
                .iter()
                .zip(&self.orifice_flow)
                .map(|(n, h)| (n.clone(), rms(h, &one)))
                .collect(),
        }
    }
}

/// Equivalent regularisation width δ_eq = (8/π) σ_q²/k² (Pa) that makes the linearised
/// orifice conductance k/√δ equal to the statistical linearisation of Δp = q|q|/k² at the RMS
/// flow σ_q (kg/s): R_eq = E[dΔp/dq] = 2√(2/π) σ_q/k² for a Gaussian flow.
pub fn equivalent_dp_small_pa(flow_rms_kg_per_s: f64, flow_coefficient: f64) -> f64 {
    8.0 / PI * (flow_rms_kg_per_s / flow_coefficient).powi(2)
}

/// Result of [`equivalent_linearisation`].
#[derive(Clone, Debug)]
pub struct EquivalentLinearisation {
    /// The linear model at the fixed point.
    pub model: CarLinearModel,
    /// Its response.
    pub response: TrackResponse,
    /// Its prediction.
    pub prediction: PsdPrediction,
    /// δ_eq per orifice at the fixed point, Pa.
    pub dp_small_pa: BTreeMap<String, f64>,
    /// Iterations made.
    pub iterations: usize,
    /// Largest relative change of δ in the last iteration.
    pub last_change: f64,
}

/// Stopping rule of [`equivalent_linearisation`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedPoint {
    /// Largest relative change of δ accepted as converged.
    pub tolerance: f64,
    /// Iterations at most.
    pub max_iterations: usize,
}

impl Default for FixedPoint {
    /// 2 % in δ (1 % in conductance), 25 iterations.
    fn default() -> Self {
        Self {
            tolerance: 0.02,
            max_iterations: 25,
        }
    }
}

/// Statistical linearisation of the orifices at the RMS flow of the random track input:
/// starting from the model's own δ, σ_q is predicted from the PSD of the linear model, δ is
/// set to [`equivalent_dp_small_pa`] and the model rebuilt, until δ changes by less than
/// `stop.tolerance` (relative) or after `stop.max_iterations`.
pub fn equivalent_linearisation(
    spec: &VehicleSpec,
    opts: &LinearModelOptions,
    speed_m_per_s: f64,
    f_hz: &[f64],
    track: &TrackSpectrum,
    weighting: &dyn Fn(f64) -> f64,
    stop: FixedPoint,
) -> Result<EquivalentLinearisation, String> {
    let FixedPoint {
        tolerance,
        max_iterations,
    } = stop;
    let mut opts = opts.clone();
    let mut iterations = 0;
    loop {
        let model = CarLinearModel::build(spec, &opts).map_err(|e| e.to_string())?;
        let response = model
            .track_response(speed_m_per_s, f_hz)
            .map_err(|e| e.to_string())?;
        let prediction = response.predict(track, weighting);
        let dp: BTreeMap<String, f64> = model
            .orifices
            .iter()
            .zip(&prediction.orifice_flow_rms_kg_per_s)
            .map(|(o, (_, q))| {
                // a damped step (geometric mean) against the period-2 oscillation of the
                // plain fixed-point iteration
                let target = equivalent_dp_small_pa(*q, o.flow_coefficient).max(1e-6);
                (o.name.clone(), (target * o.dp_small_pa).sqrt())
            })
            .collect();
        let change = model
            .orifices
            .iter()
            .map(|o| (dp[&o.name] / o.dp_small_pa - 1.0).abs())
            .fold(0.0, f64::max);
        if model.orifices.is_empty() || change < tolerance || iterations >= max_iterations {
            let dp_small_pa = model
                .orifices
                .iter()
                .map(|o| (o.name.clone(), o.dp_small_pa))
                .collect();
            return Ok(EquivalentLinearisation {
                model,
                response,
                prediction,
                dp_small_pa,
                iterations,
                last_change: change,
            });
        }
        opts.orifice_dp_small_pa = dp;
        iterations += 1;
    }
}

/// Linearises `free` (wheelsets with 6 dof, no contact) about the equilibrium of `fixed` (the
/// same car with its wheelsets fixed to their track frames), the wheelsets at their nominal
/// position.
fn linearise<S: Secondary>(
    fixed: &VehicleDae<S>,
    free: &VehicleDae<S>,
    orifices: &[OrificeEntry],
) -> Result<CarLinearModel, String> {
    let eq = solve_equilibrium(fixed, &EquilibriumOptions::default()).map_err(|e| e.to_string())?;
    let modal = modes(fixed, &eq).map_err(|e| e.to_string())?;
    let fixed_index: BTreeMap<String, usize> = fixed
        .unknown_names()
        .into_iter()
        .enumerate()
        .map(|(i, n)| (n, i))
        .collect();
    let names = free.unknown_names();
    let n = free.dim();
    let (mut y, mut yp) = (vec![0.0; n], vec![0.0; n]);
    for (i, name) in names.iter().enumerate() {
        if let Some(&j) = fixed_index.get(name) {
            y[i] = eq.y[j];
            yp[i] = eq.yp[j];
        }
    }
    let (a, e) = jacobians(free, &y, &yp).map_err(|e| e.to_string())?;
    let vehicle = free.vehicle();
    let model = &vehicle.model;
    let tree = model.tree();
    let layout = *free.layout();
    let nv = model.nv();
    // wheelset coordinates: prescribed (vertical, roll) or held (the others)
    let mut prescribed = vec![false; n];
    let mut inputs = Vec::new();
    let mut wheelset_dofs = Vec::new();
    for (w, fixed_flag) in vehicle.wheelsets.iter().zip(&vehicle.wheelset_fixed) {
        if *fixed_flag {
            continue;
        }
        let dofs: Vec<usize> = (0..nv).filter(|&k| tree.dof_body(k) == w.body).collect();
        for &k in &dofs {
            prescribed[layout.q + k] = true;
            prescribed[layout.v + k] = true;
        }
        wheelset_dofs.push((w.clone(), dofs));
    }
    let keep: Vec<usize> = (0..n).filter(|&i| !prescribed[i]).collect();
    let sub =
        |m: &DMatrix<f64>| DMatrix::from_fn(keep.len(), keep.len(), |i, j| m[(keep[i], keep[j])]);
    let col = |m: &DMatrix<f64>, j: usize| DVector::from_fn(keep.len(), |i, _| m[(keep[i], j)]);
    let mut wheelsets = Vec::new();
    for (w, dofs) in &wheelset_dofs {
        let find = |c: &str| {
            dofs.iter()
                .copied()
                .find(|&k| tree.coordinate_name(k) == format!("{}.{c}", tree.body(w.body).name))
                .ok_or_else(|| format!("wheelset `{}` has no coordinate `{c}`", w.name))
        };
        let mut index = [0; 2];
        for (slot, c) in ["z", "rx"].iter().enumerate() {
            let k = find(c)?;
            index[slot] = inputs.len();
            inputs.push(BaseInput {
                name: tree.coordinate_name(k),
                a_coordinate: col(&a, layout.q + k),
                e_coordinate: col(&e, layout.q + k),
                a_rate: col(&a, layout.v + k),
                e_rate: col(&e, layout.v + k),
            });
        }
        wheelsets.push(PrescribedWheelset {
            name: w.name.clone(),
            offset_m: track_offset(free, w.track_frame, &y),
            contact_semi_distance_m: w.contact_semi_distance_m,
            vertical_input: index[0],
            roll_input: index[1],
        });
    }
    // outputs: sensor heights (derivative of the world z of the point by each coordinate)
    let position = |k: usize| keep.iter().position(|&i| i == k);
    let mut outputs = Vec::new();
    let mut sensors = Vec::new();
    let (q0, _, _, _) = layout.split(model, &y);
    let q0 = q0.to_vec();
    let mut data = pneumetro_multibody::Data::new(model);
    let zero_v = vec![0.0; nv];
    for s in &vehicle.sensors {
        let mut c = DVector::zeros(keep.len());
        let mut q = q0.clone();
        for k in 0..nv {
            let h = 1e-6;
            q[k] = q0[k] + h;
            pneumetro_multibody::forward_kinematics(model, &mut data, 0.0, &q, &zero_v);
            let zp = data.kin.point_position(&s.point).z;
            q[k] = q0[k] - h;
            pneumetro_multibody::forward_kinematics(model, &mut data, 0.0, &q, &zero_v);
            let zm = data.kin.point_position(&s.point).z;
            q[k] = q0[k];
            let d = (zp - zm) / (2.0 * h);
            if d != 0.0 {
                match position(layout.q + k) {
                    Some(p) => c[p] = d,
                    // the wheelsets carry no floor sensor; a sensor on a wheelset would
                    // need its prescribed motion added
                    None => return Err(format!("sensor `{}` moves with a wheelset", s.name)),
                }
            }
        }
        sensors.push((outputs.len(), s.name.clone()));
        outputs.push((format!("{}.z_m", s.name), c));
    }
    let mut orifice_outputs = Vec::new();
    for o in orifices {
        let mass = format!("{}.mass_kg", o.to);
        let Some(p) = names.iter().position(|nm| *nm == mass).and_then(position) else {
            continue;
        };
        // density of the tank air at equilibrium, ρ = m/V (bellows and tank share p and T)
        let rho = y[keep[p]] / o.tank_volume_m3;
        let area = PI * o.diameter_m * o.diameter_m / 4.0;
        let k = area * (2.0 * rho / o.loss_coefficient).sqrt();
        let mut c = DVector::zeros(keep.len());
        c[p] = 1.0;
        orifice_outputs.push(OrificeOutput {
            name: o.name.clone(),
            output: outputs.len(),
            flow_coefficient: k,
            dp_small_pa: o.dp_small_pa,
        });
        outputs.push((mass, c));
    }
    Ok(CarLinearModel {
        vehicle: vehicle.name.clone(),
        system: DescriptorSystem {
            a: sub(&a),
            e: sub(&e),
            inputs,
            outputs,
        },
        wheelsets,
        sensors,
        orifices: orifice_outputs,
        modes: modal,
    })
}

/// Longitudinal position of a track frame relative to the vehicle reference point at t = 0, m.
fn track_offset<S: Secondary>(
    dae: &VehicleDae<S>,
    frame: pneumetro_multibody::BodyId,
    y: &[f64],
) -> f64 {
    let model = &dae.vehicle().model;
    let (q, _, _, _) = dae.layout().split(model, y);
    let mut data = pneumetro_multibody::Data::new(model);
    pneumetro_multibody::forward_kinematics(model, &mut data, 0.0, q, &vec![0.0; model.nv()]);
    let (s, _, _) = model.progression().at(0.0);
    data.kin.world_m_body[frame.0].pos.x - s
}
