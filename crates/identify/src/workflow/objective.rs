//! The weighted least-squares objective of docs/identification.md#workflow, step 2: every test becomes a block of
//! weighted residuals — sine dwells in the frequency domain (transfer ratios, weighted by
//! their period-to-period scatter), step, quasi-static and deflate tests in the time domain
//! (window means, weighted by the noise estimated from a quiet segment, with the per-test
//! force offset profiled out). The model is simulated per test, in parallel.

use crate::dataset::{Assembly, Dataset, TestKind, TestSpec};
use crate::mechanism::Mechanism;
use crate::model::GasTrajectory;
use crate::model::air::MU_AIR;
use crate::model::predict::{finish_samples, finish_sine, simulate_samples_gas, simulate_sine_gas};
use crate::model::{LineGeometry, Numerics, RigParameters, RigSetup};
use crate::reduce::{TestReduction, estimate_noise, mean_variance};
use crate::stats::Problem;
use nalgebra::Complex;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// Which tests a parameter can change.
#[derive(Clone, Debug, PartialEq)]
pub enum Affects {
    All,
    /// Tests with the tank connected.
    Tank,
    /// Tests using line k.
    Line(usize),
    /// Tests a mechanism touches (index into the mechanism list).
    Mechanism(usize),
    /// Tests whose force channel is used (sine and time-domain force).
    NonDeflate,
}

/// One fitted parameter.
#[derive(Clone, Debug)]
pub struct ParamDef {
    pub name: String,
    pub unit: String,
    pub lower: f64,
    pub upper: f64,
    pub start: f64,
    /// Null value (mechanism parameters) or NaN.
    pub null: f64,
    pub affects: Affects,
    /// Which mechanism owns it (None = baseline).
    pub mechanism: Option<usize>,
}

/// A measured channel reduced to window means.
#[derive(Clone, Debug)]
pub struct SeriesChannel {
    pub name: &'static str,
    pub means: Vec<f64>,
    /// Standard deviation of each window mean, in the channel unit.
    pub sigma: Vec<f64>,
    /// Per-sample noise σ and AR(1) ρ behind `sigma`, and the samples the estimate used.
    pub noise_sigma: f64,
    pub noise_ar1: f64,
    /// Share A of the correlated part: r(k) = A·φ^k with φ = `noise_ar1`.
    pub noise_ar_share: f64,
    pub noise_n: usize,
    /// Whether σ came from a quiet segment (the first `noise_n` samples) or, when the record
    /// has none, from first differences of the whole record.
    pub noise_from_quiet: bool,
    /// Whether the per-test offset is profiled out (force channel).
    pub profile_offset: bool,
    /// Whether a linear drift is profiled out with the offset (force channel); pressure
    /// channels profile an offset only (the initial pressure is stated to 100 Pa, coarser
    /// than the precision of the window means).
    pub profile_drift: bool,
}

/// A sine-dwell transfer ratio with its uncertainty.
#[derive(Clone, Copy, Debug)]
pub struct SineChannel {
    pub name: &'static str,
    pub value: Complex<f64>,
    /// Standard deviation of each component of the mean (circular).
    pub sigma: f64,
}

/// The reduced data of one test, as the objective sees it.
#[derive(Clone, Debug)]
pub enum BlockData {
    Sine {
        x1: Complex<f64>,
        frequency_hz: f64,
        k0: i64,
        k1: i64,
        periods: usize,
        channels: Vec<SineChannel>,
    },
    Series {
        windows: Vec<(usize, usize)>,
        channels: Vec<SeriesChannel>,
    },
}

/// One block of residuals.
#[derive(Clone, Debug)]
pub struct Block {
    pub test: usize,
    pub data: BlockData,
    pub offset: usize,
    pub len: usize,
}

/// The whole objective: data blocks, rig set-ups, parameter definitions.
pub struct Objective<'a> {
    pub ds: &'a Dataset,
    pub blocks: Vec<Block>,
    pub setups: Vec<RigSetup>,
    pub defs: Vec<ParamDef>,
    pub mechanisms: Vec<Mechanism>,
    /// Active mechanisms (indices into `mechanisms`) with the offset of their first parameter.
    pub active: Vec<(usize, usize)>,
    /// Fixed values used when a baseline parameter is not fitted.
    pub fixed: RigParameters,
    pub numerics: Numerics,
    pub n_residuals: usize,
    /// Tests left out of the objective (held-out validation): their blocks give zeros.
    pub excluded: Vec<bool>,
    /// Gas trajectories by (test, gas-parameter key): force-side parameters (effective area,
    /// moving mass, rubber, delay, contact) then cost no new simulation.
    pub gas_cache: GasCache,
}

/// Cache of simulated gas trajectories.
#[derive(Default)]
pub struct GasCache(Mutex<HashMap<(usize, u64), Arc<GasTrajectory>>>);

/// Entries kept before the cache is emptied.
const GAS_CACHE_LIMIT: usize = 1500;

impl GasCache {
    fn get_or(
        &self,
        key: (usize, u64),
        f: impl FnOnce() -> Option<GasTrajectory>,
    ) -> Option<Arc<GasTrajectory>> {
        if let Some(g) = self.0.lock().expect("cache lock").get(&key) {
            return Some(g.clone());
        }
        let g = Arc::new(f()?);
        let mut m = self.0.lock().expect("cache lock");
        if m.len() >= GAS_CACHE_LIMIT {
            m.clear();
        }
        m.insert(key, g.clone());
        Some(g)
    }
    /// Drops every entry.
    pub fn clear(&self) {
        self.0.lock().expect("cache lock").clear();
    }
}

/// Variance of the mean of n AR(1) samples with unit variance.
pub fn ar1_mean_variance(n: usize, rho: f64) -> f64 {
    let rho = rho.clamp(0.0, 0.99);
    let nf = n as f64;
    let mut s = 1.0;
    let mut rk = 1.0;
    for k in 1..n {
        rk *= rho;
        if rk < 1e-12 {
            break;
        }
        s += 2.0 * (1.0 - k as f64 / nf) * rk;
    }
    s / nf
}

/// Noise of a slowly varying channel from its first differences: for AR(1) noise,
/// var(Δy) = 2σ²(1 − ρ) and corr(Δy_k, Δy_{k+1}) = −(1 − ρ)/2.
pub fn noise_from_differences(y: &[f64]) -> (f64, f64) {
    let d: Vec<f64> = y.windows(2).map(|w| w[1] - w[0]).collect();
    let n = d.len() as f64;
    let m = d.iter().sum::<f64>() / n;
    let v = d.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0);
    let c = d.windows(2).map(|w| (w[0] - m) * (w[1] - m)).sum::<f64>() / (n - 2.0);
    let r1 = (c / v).clamp(-0.5, 0.0);
    let rho = (1.0 + 2.0 * r1).clamp(0.0, 0.98);
    ((v / (2.0 * (1.0 - rho))).sqrt(), rho)
}

fn windows_of(t: &[f64], width_s: f64, from: usize) -> Vec<(usize, usize)> {
    let mut w = Vec::new();
    let mut a = from;
    while a < t.len() {
        let b = t.partition_point(|&x| x < t[a] + width_s).max(a + 1);
        if b - a >= 2 {
            w.push((a, b));
        }
        a = b;
    }
    w
}

/// Removes from weighted window residuals the weighted least-squares fit of an offset and,
/// with `drift`, a linear drift in time (the load-cell offset and its slow thermal drift, or
/// the pressure offset of a coarsely stated initial pressure: nuisances per test).
pub fn profile_offset_and_drift(
    r: &mut [f64],
    sigma: &[f64],
    windows: &[(usize, usize)],
    t: &[f64],
    drift: bool,
) {
    let n = windows.len();
    if n < 3 {
        return;
    }
    let tc: Vec<f64> = windows
        .iter()
        .map(|&(a, b)| 0.5 * (t[a] + t[b - 1]))
        .collect();
    let tm = tc.iter().sum::<f64>() / n as f64;
    let span = (tc[n - 1] - tc[0]).max(1e-9);
    // columns (1/σ, τ/σ) with τ = (t − t_m)/span; 2 × 2 normal equations
    let (mut a11, mut a12, mut a22, mut b1, mut b2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for w in 0..n {
        let c1 = 1.0 / sigma[w];
        let c2 = (tc[w] - tm) / span / sigma[w];
        a11 += c1 * c1;
        a12 += c1 * c2;
        a22 += c2 * c2;
        b1 += c1 * r[w];
        b2 += c2 * r[w];
    }
    let (o, d) = if drift {
        let det = a11 * a22 - a12 * a12;
        if det.abs() < 1e-300 {
            return;
        }
        ((a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det)
    } else {
        (b1 / a11, 0.0)
    };
    for w in 0..n {
        r[w] -= (o + d * (tc[w] - tm) / span) / sigma[w];
    }
}

/// Builds the data blocks of a dataset from its reductions.
pub fn build_blocks(ds: &Dataset, red: &[TestReduction]) -> Vec<Block> {
    let mut blocks = Vec::new();
    let mut offset = 0;
    for (i, ((spec, rec), r)) in ds.tests().zip(red).enumerate() {
        let data = match r {
            TestReduction::Sine(s) => {
                let f = s.frequency_hz;
                let t0 = rec.time_s[0];
                let dt = (rec.time_s[rec.len() - 1] - t0) / (rec.len() - 1) as f64;
                let k0 = ((t0 - 0.5 * dt) * f).ceil() as i64 + s.periods_dropped as i64;
                let k1 = k0 + s.periods_used as i64;
                let mut ch = Vec::new();
                for (name, e) in [
                    ("stiffness", s.stiffness),
                    ("bellows_gain", s.bellows_gain),
                    ("tank_gain", s.tank_gain),
                ] {
                    if let Some(e) = e {
                        ch.push(SineChannel {
                            name,
                            value: e.value(),
                            sigma: e.circular_variance().sqrt().max(1e-9 * e.magnitude()),
                        });
                    }
                }
                // measured X1 with the sign of the excitation: X = Re(X1 e^{jωt})
                BlockData::Sine {
                    x1: s.x1.value(),
                    frequency_hz: f,
                    k0,
                    k1,
                    periods: s.periods_used,
                    channels: ch,
                }
            }
            _ => {
                let (width, quiet_end) = match r {
                    TestReduction::Step(st) => (1.0, Some(st.first_motion)),
                    TestReduction::Deflate(d) => (
                        1.0,
                        Some(rec.time_s.partition_point(|&t| t < d.vent_time_s - 0.5)),
                    ),
                    _ => {
                        // quasi-static: the rest before the first motion, if long enough
                        let z0 = rec.displacement_m[0];
                        let first = rec
                            .displacement_m
                            .iter()
                            .position(|z| (z - z0).abs() > 2e-4)
                            .unwrap_or(0);
                        let t_first = rec.time_s[first];
                        (
                            5.0,
                            Some(rec.time_s.partition_point(|&t| t < t_first - 1.0)),
                        )
                    }
                };
                let windows = windows_of(&rec.time_s, width, 0);
                // Deflate: the model uses the measured pressure, so the residual noise is that
                // of F − A_e·p (A_e from the deflate line of the reduction).
                let noise_area = match r {
                    TestReduction::Deflate(d) => Some(d.effective_area_m2),
                    _ => None,
                };
                let pb_rec = rec.p_bellows_gauge_pa.clone();
                let mut channels = Vec::new();
                let mut add = |name: &'static str, y: Option<&[f64]>, profile: bool| {
                    let Some(y) = y else { return };
                    let combined: Option<Vec<f64>> = match (noise_area, &pb_rec) {
                        (Some(a), Some(p)) if name == "force" => {
                            Some(y.iter().zip(p).map(|(f, p)| f - a * p).collect())
                        }
                        _ => None,
                    };
                    let yn: &[f64] = combined.as_deref().unwrap_or(y);
                    let (sigma, (share, rho), n, quiet) = match quiet_end {
                        Some(q) if q >= 20 => {
                            let q = q.min(y.len());
                            match estimate_noise(&rec.time_s[..q], &yn[..q]) {
                                Some(e) => (e.sigma, e.correlation_model(), e.n, true),
                                None => {
                                    let (s, r) = noise_from_differences(yn);
                                    (s, (1.0, r), y.len(), false)
                                }
                            }
                        }
                        _ => {
                            let (s, r) = noise_from_differences(yn);
                            (s, (1.0, r), y.len(), false)
                        }
                    };
                    let sigma = sigma.max(1e-6);
                    let means = windows
                        .iter()
                        .map(|&(a, b)| y[a..b].iter().sum::<f64>() / (b - a) as f64)
                        .collect();
                    let sig = windows
                        .iter()
                        .map(|&(a, b)| sigma * mean_variance(b - a, share, rho).sqrt())
                        .collect();
                    channels.push(SeriesChannel {
                        name,
                        means,
                        sigma: sig,
                        noise_sigma: sigma,
                        noise_ar1: rho,
                        noise_ar_share: share,
                        noise_n: n,
                        noise_from_quiet: quiet,
                        profile_offset: true,
                        profile_drift: profile,
                    });
                };
                if spec.kind == TestKind::Deflate {
                    add("force", rec.force_n.as_deref(), true);
                } else {
                    add("p_bellows", rec.p_bellows_gauge_pa.as_deref(), false);
                    add("p_tank", rec.p_tank_gauge_pa.as_deref(), false);
                    add("force", rec.force_n.as_deref(), true);
                }
                BlockData::Series { windows, channels }
            }
        };
        let len = match &data {
            BlockData::Sine { channels, .. } => 2 * channels.len(),
            BlockData::Series { windows, channels } => windows.len() * channels.len(),
        };
        blocks.push(Block {
            test: i,
            data,
            offset,
            len,
        });
        offset += len;
    }
    blocks
}

/// Rig set-up of a test.
pub fn setup_of(ds: &Dataset, spec: &TestSpec) -> RigSetup {
    let m = &ds.manifest;
    RigSetup {
        ambient_pa: m.ambient.pressure_pa,
        ambient_k: m.ambient.temperature_k,
        tank: match spec.assembly {
            Assembly::Bellows => None,
            Assembly::BellowsTank => {
                let k = spec.line.expect("validated");
                let l = &m.lines[k];
                Some((
                    m.tank.as_ref().expect("validated").volume_m3,
                    LineGeometry {
                        length_m: l.length_m,
                        diameter_m: l.diameter_m,
                        index: k,
                    },
                ))
            }
        },
        p0_gauge_pa: spec.initial_pressure_gauge_pa,
        line_viscosity_pa_s: MU_AIR,
        vent: None,
    }
}

impl<'a> Objective<'a> {
    /// Rig parameters for a parameter vector.
    pub fn rig_params(&self, theta: &[f64]) -> RigParameters {
        let mut p = self.fixed.clone();
        for (d, &v) in self.defs.iter().zip(theta) {
            match d.name.as_str() {
                "v_b0_m3" => p.v_b0_m3 = v,
                "dvb_dz_m2" => p.dvb_dz_m2 = v,
                "ae0_m2" => p.ae0_m2 = v,
                "dae_dz_m" => p.dae_dz_m = v,
                "h_bellows_w_per_k" => p.h_bellows_w_per_k = v,
                "h_tank_w_per_k" => p.h_tank_w_per_k = v,
                "moving_mass_kg" => p.moving_mass_kg = v,
                n if n.starts_with("line_loss_") => {
                    if let Affects::Line(k) = d.affects {
                        p.line_loss[k] = v;
                    }
                }
                _ => {}
            }
        }
        for &(mi, off) in &self.active {
            let m = &self.mechanisms[mi];
            m.apply(&theta[off..off + m.params.len()], &mut p);
        }
        p
    }

    fn affected(&self, k: usize, test: usize) -> bool {
        let spec = &self.ds.manifest.tests[test];
        match &self.defs[k].affects {
            Affects::All => true,
            Affects::Tank => spec.assembly == Assembly::BellowsTank,
            Affects::Line(l) => spec.line == Some(*l),
            Affects::Mechanism(mi) => self.mechanisms[*mi].touches(spec),
            Affects::NonDeflate => spec.kind != TestKind::Deflate,
        }
    }

    /// Weighted residuals of one block at rig parameters `p`.
    pub fn block_residuals(&self, b: &Block, p: &RigParameters) -> Option<Vec<f64>> {
        if self.excluded[b.test] {
            return Some(vec![0.0; b.len]);
        }
        let spec = &self.ds.manifest.tests[b.test];
        let rec = &self.ds.records[b.test];
        let setup = &self.setups[b.test];
        // Pipe waves only in the dynamic tests: slow tests keep the lumped line (equivalent
        // there, and far cheaper than the distributed pipe's acoustic time step).
        let lumped;
        let p = if p.pipe_distributed_fraction > 0.0 && spec.kind != TestKind::Sine {
            lumped = RigParameters {
                pipe_distributed_fraction: 0.0,
                ..p.clone()
            };
            &lumped
        } else {
            p
        };
        match &b.data {
            BlockData::Sine {
                x1,
                frequency_hz,
                k0,
                k1,
                channels,
                ..
            } => {
                let key = (b.test, p.gas_key(spec.line));
                let gas = self.gas_cache.get_or(key, || {
                    simulate_sine_gas(setup, p, self.numerics, *x1, *frequency_hz, *k0, *k1).ok()
                })?;
                let pred = finish_sine(&gas, p, self.numerics, *frequency_hz).ok()?;
                let mut r = Vec::with_capacity(b.len);
                for c in channels {
                    let m = match c.name {
                        "stiffness" => pred.stiffness,
                        "bellows_gain" => pred.bellows_gain,
                        _ => pred.tank_gain,
                    }?
                    .value();
                    r.push((m.re - c.value.re) / c.sigma);
                    r.push((m.im - c.value.im) / c.sigma);
                }
                Some(r)
            }
            BlockData::Series { windows, channels } => {
                let (gas_p, gas_t, force) = if spec.kind == TestKind::Deflate {
                    // Displacement held, pressure measured: F = A_e(z) p_g (+ contact), algebraic.
                    let pb = rec.p_bellows_gauge_pa.as_deref()?;
                    let f: Vec<f64> = rec
                        .displacement_m
                        .iter()
                        .zip(pb)
                        .map(|(&z, &pg)| {
                            let x = -z;
                            let mut f = p.effective_area(z) * pg;
                            if p.contact_stiffness_n_per_m > 0.0 && x > p.contact_gap_m {
                                f += p.contact_stiffness_n_per_m * (x - p.contact_gap_m);
                            }
                            f
                        })
                        .collect();
                    (Vec::new(), Vec::new(), f)
                } else {
                    let key = (b.test, p.gas_key(spec.line));
                    let gas = self.gas_cache.get_or(key, || {
                        simulate_samples_gas(
                            setup,
                            p,
                            self.numerics,
                            &rec.time_s,
                            &rec.displacement_m,
                        )
                        .ok()
                    })?;
                    let f = finish_samples(&gas, p, self.numerics);
                    (gas.p_bellows_pa.clone(), gas.p_tank_pa.clone(), f)
                };
                let mut r = Vec::with_capacity(b.len);
                for c in channels {
                    let y: &[f64] = match c.name {
                        "p_bellows" => &gas_p,
                        "p_tank" => &gas_t,
                        _ => &force,
                    };
                    if y.is_empty() {
                        return None;
                    }
                    let start = r.len();
                    for (w, &(a, e)) in windows.iter().enumerate() {
                        let m = y[a..e].iter().sum::<f64>() / (e - a) as f64;
                        r.push((m - c.means[w]) / c.sigma[w]);
                    }
                    if c.profile_offset {
                        profile_offset_and_drift(
                            &mut r[start..],
                            &c.sigma,
                            windows,
                            &rec.time_s,
                            c.profile_drift,
                        );
                    }
                }
                Some(r)
            }
        }
    }

    fn assemble(
        &self,
        p: &RigParameters,
        which: &(dyn Fn(usize) -> bool + Sync),
        base: Option<&[f64]>,
    ) -> Option<Vec<f64>> {
        use rayon::prelude::*;
        let parts: Option<Vec<Option<Vec<f64>>>> = self
            .blocks
            .par_iter()
            .map(|b| {
                if which(b.test) {
                    self.block_residuals(b, p).map(Some)
                } else {
                    Some(None)
                }
            })
            .collect();
        let parts = parts?;
        let mut r = Vec::with_capacity(self.n_residuals);
        for (b, part) in self.blocks.iter().zip(parts) {
            match part {
                Some(v) => r.extend(v),
                None => {
                    r.extend_from_slice(&base.expect("base residuals")[b.offset..b.offset + b.len])
                }
            }
        }
        Some(r)
    }

    /// Offset of the first residual and length of each test's block.
    pub fn block_of_test(&self, test: usize) -> &Block {
        &self.blocks[test]
    }
}

impl Objective<'_> {
    /// Residuals for explicit rig parameters (all blocks).
    pub fn residuals_for_params(&self, p: &RigParameters) -> Option<Vec<f64>> {
        self.assemble(p, &|_| true, None)
    }
    /// Residuals of the blocks of the given tests only (others copied from `base`).
    pub fn residuals_for_tests(
        &self,
        p: &RigParameters,
        tests: &[bool],
        base: &[f64],
    ) -> Option<Vec<f64>> {
        self.assemble(p, &|t| tests[t], Some(base))
    }
}

impl Problem for Objective<'_> {
    fn n_params(&self) -> usize {
        self.defs.len()
    }
    fn residuals(&self, theta: &[f64]) -> Option<Vec<f64>> {
        let p = self.rig_params(theta);
        self.assemble(&p, &|_| true, None)
    }
    fn residuals_after_change(&self, theta: &[f64], k: usize, base: &[f64]) -> Option<Vec<f64>> {
        let p = self.rig_params(theta);
        self.assemble(&p, &|t| self.affected(k, t), Some(base))
    }
}
