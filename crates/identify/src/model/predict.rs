//! Model predictions in the reduced form of the data: a sine dwell is simulated over the
//! record's periods and reduced with the same harmonic code as the measurements; a
//! time-domain test is simulated at the record's sample times.

use super::force::{load_cell_force, load_cell_force_steady_sine};
use super::parameters::RigParameters;
use super::rig::{Excitation, GasTrajectory, Numerics, RigSetup, SimError, simulate_gas};
use crate::reduce::{SineChannels, SineReduction, reduce_sine};
use nalgebra::Complex;

/// Simulates a sine dwell with fundamental `x1` (m, complex, z = Re(X e^{jωt}) after a linear
/// two-period ramp from t = 0) and reduces periods [k0, k1) (t = k/f).
pub fn predict_sine(
    setup: &RigSetup,
    params: &RigParameters,
    numerics: Numerics,
    x1: Complex<f64>,
    frequency_hz: f64,
    k0: i64,
    k1: i64,
) -> Result<SineReduction, SimError> {
    let gas = simulate_sine_gas(setup, params, numerics, x1, frequency_hz, k0, k1)?;
    finish_sine(&gas, params, numerics, frequency_hz)
}

/// The gas part of [`predict_sine`]: the trajectory over the record window only
/// (`steps_per_period` samples per period, end point excluded).
pub fn simulate_sine_gas(
    setup: &RigSetup,
    params: &RigParameters,
    numerics: Numerics,
    x1: Complex<f64>,
    frequency_hz: f64,
    k0: i64,
    k1: i64,
) -> Result<GasTrajectory, SimError> {
    let period = 1.0 / frequency_hz;
    let per = numerics.steps_per_period.max(16);
    let exc = Excitation::Sine {
        x1,
        frequency_hz,
        ramp_periods: 2.0,
    };
    // Output grid: coarse before the record, `per` samples per period inside it.
    let t_rec = k0 as f64 * period;
    let mut times = Vec::new();
    let pre = (t_rec / (period / 8.0)).round() as usize;
    for i in 1..pre {
        times.push(i as f64 * t_rec / pre as f64);
    }
    let n_rec = (k1 - k0) as usize * per;
    for i in 0..=n_rec {
        times.push(t_rec + i as f64 * period / per as f64);
    }
    let gas = simulate_gas(setup, params, numerics, &exc, &times)?;
    // keep the record window, without its end point (as a record ending on t = k1 T)
    let start = gas.time_s.len() - n_rec - 1;
    let cut = |v: &Vec<f64>| {
        if v.is_empty() {
            Vec::new()
        } else {
            v[start..start + n_rec].to_vec()
        }
    };
    Ok(GasTrajectory {
        time_s: cut(&gas.time_s),
        z_m: cut(&gas.z_m),
        zdd_m_per_s2: cut(&gas.zdd_m_per_s2),
        p_bellows_pa: cut(&gas.p_bellows_pa),
        p_tank_pa: cut(&gas.p_tank_pa),
        t_bellows_k: cut(&gas.t_bellows_k),
        t_tank_k: cut(&gas.t_tank_k),
    })
}

/// The force part of [`predict_sine`]: load-cell force on a gas trajectory, reduction, and
/// the force-channel delay.
pub fn finish_sine(
    gas: &GasTrajectory,
    params: &RigParameters,
    numerics: Numerics,
    frequency_hz: f64,
) -> Result<SineReduction, SimError> {
    let force = load_cell_force_steady_sine(
        params,
        numerics.ve_branches,
        frequency_hz,
        &gas.time_s,
        &gas.z_m,
        &gas.zdd_m_per_s2,
        &gas.p_bellows_pa,
    );
    let mut red = reduce_sine(
        SineChannels {
            time_s: &gas.time_s,
            displacement_m: &gas.z_m,
            force_n: Some(&force),
            p_bellows_pa: Some(&gas.p_bellows_pa),
            p_tank_pa: if gas.p_tank_pa.is_empty() {
                None
            } else {
                Some(&gas.p_tank_pa)
            },
        },
        frequency_hz,
    )
    .map_err(|_| SimError::NonFinite(gas.time_s.first().copied().unwrap_or(0.0)))?;
    if params.force_delay_s != 0.0 {
        // A delayed periodic channel: each harmonic rotated by e^{−jωτ}.
        let rot = Complex::from_polar(
            1.0,
            -2.0 * std::f64::consts::PI * frequency_hz * params.force_delay_s,
        );
        if let Some(k) = red.stiffness.as_mut() {
            let v = k.value() * rot;
            k.re = v.re;
            k.im = v.im;
        }
        for pp in red.per_period.stiffness.iter_mut() {
            let v = Complex::new(pp[0], pp[1]) * rot;
            *pp = [v.re, v.im];
        }
    }
    Ok(red)
}

/// Simulates a test driven by measured displacement samples; returns the gas trajectory and
/// the load-cell force (without offset) at the sample times.
pub fn predict_samples(
    setup: &RigSetup,
    params: &RigParameters,
    numerics: Numerics,
    time_s: &[f64],
    z_m: &[f64],
) -> Result<(GasTrajectory, Vec<f64>), SimError> {
    let gas = simulate_samples_gas(setup, params, numerics, time_s, z_m)?;
    let force = finish_samples(&gas, params, numerics);
    Ok((gas, force))
}

/// The gas part of [`predict_samples`] (with z̈ from second differences of the samples).
pub fn simulate_samples_gas(
    setup: &RigSetup,
    params: &RigParameters,
    numerics: Numerics,
    time_s: &[f64],
    z_m: &[f64],
) -> Result<GasTrajectory, SimError> {
    let exc = Excitation::Samples { time_s, z_m };
    let mut gas = simulate_gas(setup, params, numerics, &exc, time_s)?;
    // second difference of the imposed displacement for the inertia term
    let n = time_s.len();
    for k in 1..n.saturating_sub(1) {
        let h0 = time_s[k] - time_s[k - 1];
        let h1 = time_s[k + 1] - time_s[k];
        gas.zdd_m_per_s2[k] =
            2.0 * ((z_m[k + 1] - z_m[k]) / h1 - (z_m[k] - z_m[k - 1]) / h0) / (h0 + h1);
    }
    Ok(gas)
}

/// The force part of [`predict_samples`].
pub fn finish_samples(gas: &GasTrajectory, params: &RigParameters, numerics: Numerics) -> Vec<f64> {
    let time_s = &gas.time_s;
    let n = time_s.len();
    let mut force = load_cell_force(
        params,
        numerics.ve_branches,
        &gas.time_s,
        &gas.z_m,
        &gas.zdd_m_per_s2,
        &gas.p_bellows_pa,
    );
    if params.force_delay_s != 0.0 {
        let f0 = force.clone();
        for (k, f) in force.iter_mut().enumerate() {
            let t = time_s[k] - params.force_delay_s;
            let j = time_s.partition_point(|&x| x <= t).clamp(1, n - 1);
            let w = ((t - time_s[j - 1]) / (time_s[j] - time_s[j - 1])).clamp(0.0, 1.0);
            *f = f0[j - 1] + w * (f0[j] - f0[j - 1]);
        }
    }
    force
}
