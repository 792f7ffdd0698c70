//! Sine dwells (thesis §2.2): the rig is excited by z = A sin(2πft) until the force is
//! periodic, then K_dyn, φ and D_z come from the first harmonic of whole periods (Fig. 2.2).

use std::time::Instant;

use pneumetro_dae::SolverStats;

use super::extension::RigExtension;
use super::harmonic::{Harmonic, analyse};
use super::motion::Motion;
use super::solve::{RigError, RigRun, SolveSettings};
use super::system::{OUTPUTS, Plant, RigSystem};
use std::sync::Arc;

/// When a dwell is steady.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DwellSettings {
    /// Samples per period for the harmonic analysis.
    pub samples_per_period: usize,
    /// Periods simulated before the first analysis window.
    pub min_settle_periods: usize,
    /// Periods per analysis window.
    pub window_periods: usize,
    /// The dwell is steady when two consecutive windows differ by less than this relative change
    /// of K_dyn …
    pub relative_tolerance: f64,
    /// … and this change of phase [deg].
    pub phase_tolerance_deg: f64,
    /// Settling time as a multiple of the slowest thermal time constant of the chambers.
    pub thermal_settle_factor: f64,
    /// Upper bound of the settling time [s].
    pub max_settle_time_s: f64,
    /// Upper bound of the simulated time [s] (the dwell is then reported as not converged).
    pub max_time_s: f64,
    /// Upper bound of the number of periods.
    pub max_periods: usize,
    /// Fade-in of the excitation [periods] (avoids the velocity jump of a sine started at
    /// t = 0; the steady state does not depend on it).
    pub ramp_periods: f64,
}

impl Default for DwellSettings {
    fn default() -> Self {
        Self {
            samples_per_period: 64,
            min_settle_periods: 4,
            window_periods: 2,
            relative_tolerance: 1e-3,
            phase_tolerance_deg: 0.05,
            thermal_settle_factor: 5.0,
            max_settle_time_s: 30.0,
            max_time_s: 120.0,
            max_periods: 400,
            ramp_periods: 1.0,
        }
    }
}

/// One dwell's result.
#[derive(Clone, Debug, PartialEq)]
pub struct DwellPoint {
    /// Excitation frequency [Hz].
    pub frequency_hz: f64,
    /// Excitation amplitude [m].
    pub amplitude_m: f64,
    /// First-harmonic result of the last window.
    pub harmonic: Harmonic,
    /// Whether the last two windows agreed within the tolerances.
    pub converged: bool,
    /// Simulated time [s].
    pub simulated_s: f64,
    /// Wall-clock time [s].
    pub wall_s: f64,
    /// Integrator work.
    pub stats: SolverStats,
    /// Mean bellows temperature over the last window [K] (NaN for mechanical models).
    pub mean_bellows_temperature_k: f64,
}

/// Runs one sine dwell of `plant` (with `extensions`).
pub fn sine_dwell(
    plant: &Plant,
    extensions: &[Arc<dyn RigExtension>],
    amplitude_m: f64,
    frequency_hz: f64,
    solve: &SolveSettings,
    dwell: &DwellSettings,
) -> Result<DwellPoint, RigError> {
    if !(frequency_hz > 0.0 && frequency_hz.is_finite()) {
        return Err(RigError::Usage(format!(
            "frequency {frequency_hz} Hz must be > 0"
        )));
    }
    let wall = Instant::now();
    let motion = Motion::Sine {
        amplitude_m,
        frequency_hz,
        ramp_periods: dwell.ramp_periods,
    };
    let system = RigSystem::new(plant.clone(), motion, extensions.to_vec());
    let period = 1.0 / frequency_hz;
    let context = format!("sine dwell {frequency_hz} Hz, {amplitude_m} m");
    // Settling: enough periods and a few thermal time constants.
    let mut ws = pneumetro_dae::Dae::workspace(&system);
    let (y0, _) = system.initial_state(&mut ws).map_err(|e| RigError::Model {
        context: context.clone(),
        message: e.to_string(),
    })?;
    let tau = system
        .circuit()
        .map(|c| {
            c.thermal_time_constants(&y0[..c.n_unknowns()])
                .into_iter()
                .fold(0.0, f64::max)
        })
        .unwrap_or(0.0);
    let settle_time = (dwell.thermal_settle_factor * tau).min(dwell.max_settle_time_s);
    let settle_periods = ((settle_time / period).ceil() as usize).max(dwell.min_settle_periods);
    let max_periods = dwell
        .max_periods
        .min((dwell.max_time_s / period).floor() as usize)
        .max(settle_periods + 2 * dwell.window_periods);
    let mut run = RigRun::start(
        system,
        solve,
        solve.max_step_fraction_of_period * period,
        &context,
    )?;
    // One call per period keeps each call's step count bounded.
    for k in 1..=settle_periods {
        run.advance_to(k as f64 * period)?;
    }
    let spp = dwell.samples_per_period;
    let n = spp * dwell.window_periods;
    let mut force = vec![0.0; n];
    let mut z = vec![0.0; n];
    let mut out = vec![0.0; OUTPUTS.len()];
    let mut done = settle_periods;
    let mut previous: Option<Harmonic> = None;
    let mut converged = false;
    let mut harmonic;
    let mut mean_t;
    loop {
        let t0 = done as f64 * period;
        mean_t = 0.0;
        for k in 0..n {
            let t = t0 + k as f64 * period / spp as f64;
            if k > 0 {
                run.advance_to(t)?;
            }
            run.outputs(&mut out)?;
            force[k] = out[0];
            z[k] = out[1];
            mean_t += out[4] / n as f64;
        }
        done += dwell.window_periods;
        run.advance_to(done as f64 * period)?;
        harmonic = analyse(&force, &z, spp, frequency_hz);
        if let Some(p) = previous {
            let dk = (harmonic.kdyn_n_per_m - p.kdyn_n_per_m).abs() / harmonic.kdyn_n_per_m;
            let dphi = (harmonic.phase_deg - p.phase_deg).abs();
            if dk < dwell.relative_tolerance && dphi < dwell.phase_tolerance_deg {
                converged = true;
                break;
            }
        }
        if done + dwell.window_periods > max_periods {
            break;
        }
        previous = Some(harmonic);
    }
    Ok(DwellPoint {
        frequency_hz,
        amplitude_m,
        harmonic,
        converged,
        simulated_s: done as f64 * period,
        wall_s: wall.elapsed().as_secs_f64(),
        stats: run.stats(),
        mean_bellows_temperature_k: mean_t,
    })
}

/// Frequencies from a list `a,b,c` or `START:STOP:COUNT` (log-spaced, both ends included) [Hz].
pub fn parse_frequencies(text: &str) -> Result<Vec<f64>, RigError> {
    let bad = |why: &str| RigError::Usage(format!("--frequencies `{text}`: {why}"));
    let parts: Vec<&str> = text.split(':').collect();
    let list: Vec<f64> = if parts.len() == 3 {
        let a: f64 = parts[0]
            .trim()
            .parse()
            .map_err(|_| bad("START is not a number"))?;
        let b: f64 = parts[1]
            .trim()
            .parse()
            .map_err(|_| bad("STOP is not a number"))?;
        let n: usize = parts[2]
            .trim()
            .parse()
            .map_err(|_| bad("COUNT is not a whole number"))?;
        if !(a > 0.0 && b > a) {
            return Err(bad("needs 0 < START < STOP"));
        }
        if n < 2 {
            return Err(bad("COUNT must be at least 2"));
        }
        (0..n)
            .map(|i| a * (b / a).powf(i as f64 / (n - 1) as f64))
            .collect()
    } else if parts.len() == 1 {
        text.split(',')
            .map(|s| {
                s.trim()
                    .parse::<f64>()
                    .map_err(|_| bad(&format!("`{}` is not a number", s.trim())))
            })
            .collect::<Result<_, _>>()?
    } else {
        return Err(bad("expected a comma-separated list or START:STOP:COUNT"));
    };
    if list.is_empty() || list.iter().any(|f| !(*f > 0.0 && f.is_finite())) {
        return Err(bad("frequencies must be finite and > 0 Hz"));
    }
    Ok(list)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frequency_lists() {
        assert_eq!(
            parse_frequencies("1,2.5, 10").unwrap(),
            vec![1.0, 2.5, 10.0]
        );
        let f = parse_frequencies("0.1:10:3").unwrap();
        assert!((f[1] - 1.0).abs() < 1e-12 && (f[2] - 10.0).abs() < 1e-12);
        assert!(parse_frequencies("1:0.5:4").is_err());
        assert!(parse_frequencies("1,x").is_err());
        assert!(parse_frequencies("0").is_err());
        assert!(parse_frequencies("1:2").is_err());
    }
}
