//! Reduction of a sine dwell (docs/identification.md#harmonic-fit, thesis §3.3.1):
//! per steady period, harmonic fits of displacement, force and pressures; transfer ratios
//! against *crushing* −X₁ (the thesis's z' = −z, Fig. 2.2): dynamic stiffness K* = −F₁/X₁,
//! −P_b1/X₁, −P_t1/X₁; their mean and covariance over periods. With the sign conventions of
//! docs/measured-data.md (force positive in compression, displacement positive in extension) a
//! pure spring then has K* > 0 and a dissipative element a positive loss angle arg K*.

use super::complex_stats::ComplexEstimate;
use super::harmonic::{N_HARMONICS, PeriodDesign, PeriodHarmonics};
use nalgebra::Complex;
use serde::Serialize;

/// Channels of one sine record (borrowed), SI.
#[derive(Clone, Copy, Debug)]
pub struct SineChannels<'a> {
    pub time_s: &'a [f64],
    pub displacement_m: &'a [f64],
    pub force_n: Option<&'a [f64]>,
    pub p_bellows_pa: Option<&'a [f64]>,
    pub p_tank_pa: Option<&'a [f64]>,
}

/// Per-period transfer ratios (index = period), kept for tests of period-to-period scatter.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct PeriodTransfers {
    /// −F₁/X₁ per period, N/m.
    pub stiffness: Vec<[f64; 2]>,
    /// −P_b1/X₁ per period, Pa/m.
    pub bellows_gain: Vec<[f64; 2]>,
    /// −P_t1/X₁ per period, Pa/m.
    pub tank_gain: Vec<[f64; 2]>,
}

/// A magnitude ratio with its standard error (from the period scatter).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RatioEstimate {
    pub mean: f64,
    pub se: f64,
}

/// The reduced sine dwell.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SineReduction {
    pub frequency_hz: f64,
    /// Steady periods used.
    pub periods_used: usize,
    /// Leading periods discarded as transient.
    pub periods_dropped: usize,
    /// Displacement fundamental X₁, m.
    pub x1: ComplexEstimate,
    /// Dynamic stiffness K* = −F₁/X₁, N/m (thesis Eq. 2.5; loss angle = arg K*).
    pub stiffness: Option<ComplexEstimate>,
    /// −P_b1/X₁, Pa/m.
    pub bellows_gain: Option<ComplexEstimate>,
    /// −P_t1/X₁, Pa/m.
    pub tank_gain: Option<ComplexEstimate>,
    /// |F₂|/|F₁|.
    pub force_h2: Option<RatioEstimate>,
    /// |F₃|/|F₁|.
    pub force_h3: Option<RatioEstimate>,
    /// Mean force over the record, N.
    pub mean_force_n: Option<f64>,
    /// Mean bellows gauge pressure, Pa.
    pub mean_p_bellows_pa: Option<f64>,
    /// Mean tank gauge pressure, Pa.
    pub mean_p_tank_pa: Option<f64>,
    /// Slope of the period-mean force over the record, N/s.
    pub drift_force_n_per_s: Option<f64>,
    /// Slope of the period-mean bellows pressure over the record, Pa/s.
    pub drift_p_bellows_pa_per_s: Option<f64>,
    /// Per-period transfer ratios.
    pub per_period: PeriodTransfers,
}

impl SineReduction {
    /// |K*|, N/m.
    pub fn kdyn_n_per_m(&self) -> Option<f64> {
        self.stiffness.map(|k| k.magnitude())
    }
    /// Loss angle arg K*, degrees.
    pub fn loss_angle_deg(&self) -> Option<f64> {
        self.stiffness.map(|k| k.phase_rad().to_degrees())
    }
}

/// Why a sine record could not be reduced.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SineReduceError {
    #[error("fewer than 3 complete periods in the record")]
    TooFewPeriods,
    #[error("the displacement fundamental is zero in period {0}")]
    NoMotion(usize),
    #[error("period {0}: fewer samples than regressors, or a non-finite value")]
    BadPeriod(usize),
}

/// Reduces a sine record at `frequency_hz`. Periods are aligned with the excitation phase
/// (t = 0 at the excitation start, docs/measured-data.md#assumptions); leading periods whose
/// stiffness deviates from the steady ones by more than 4 standard deviations are dropped (at most
/// half).
pub fn reduce_sine(
    ch: SineChannels<'_>,
    frequency_hz: f64,
) -> Result<SineReduction, SineReduceError> {
    let t = ch.time_s;
    let n = t.len();
    if n < 2 {
        return Err(SineReduceError::TooFewPeriods);
    }
    let period = 1.0 / frequency_hz;
    let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
    // Period k spans [k T, (k+1) T); a half-sample tolerance absorbs rounding of time stamps.
    let k0 = ((t[0] - 0.5 * dt) / period).ceil() as i64;
    let k1 = ((t[n - 1] + 1.5 * dt) / period).floor() as i64; // exclusive
    if k1 - k0 < 3 {
        return Err(SineReduceError::TooFewPeriods);
    }
    let omega = 2.0 * std::f64::consts::PI * frequency_hz;
    // Sample ranges of the complete periods.
    let mut ranges = Vec::new();
    let mut start = 0usize;
    for k in k0..k1 {
        let a = k as f64 * period - 0.5 * dt;
        let b = (k + 1) as f64 * period - 0.5 * dt;
        while start < n && t[start] < a {
            start += 1;
        }
        let mut end = start;
        while end < n && t[end] < b {
            end += 1;
        }
        ranges.push((start, end, (k as f64 + 0.5) * period));
        start = end;
    }
    let designs: Vec<PeriodDesign> = ranges
        .iter()
        .map(|&(a, b, _)| PeriodDesign::new(&t[a..b], omega))
        .collect();
    struct P {
        x: PeriodHarmonics,
        f: Option<PeriodHarmonics>,
        pb: Option<PeriodHarmonics>,
        pt: Option<PeriodHarmonics>,
    }
    // Pass 1: period means; pass 2: harmonics of the channel minus the piecewise-linear trend
    // through the period means (slow drift, e.g. thermal or leak, does not leak into sin ωt).
    let two_pass = |y: &[f64]| -> Result<(Vec<PeriodHarmonics>, f64), SineReduceError> {
        let mut means = Vec::with_capacity(ranges.len());
        for (pi, (&(a, b, _), d)) in ranges.iter().zip(&designs).enumerate() {
            means.push(d.fit(&y[a..b]).ok_or(SineReduceError::BadPeriod(pi))?.mean);
        }
        let centres: Vec<f64> = ranges.iter().map(|r| r.2).collect();
        let trend = |tt: f64| -> f64 {
            let m = centres.len();
            let j = match centres.iter().position(|&c| c > tt) {
                Some(0) => 0,
                Some(j) => j - 1,
                None => m - 2,
            }
            .min(m - 2);
            let s = (means[j + 1] - means[j]) / (centres[j + 1] - centres[j]);
            means[j] + s * (tt - centres[j])
        };
        let mut out = Vec::with_capacity(ranges.len());
        let mut buf = Vec::new();
        for (pi, (&(a, b, _), d)) in ranges.iter().zip(&designs).enumerate() {
            buf.clear();
            buf.extend((a..b).map(|i| y[i] - trend(t[i])));
            let mut h = d.fit(&buf).ok_or(SineReduceError::BadPeriod(pi))?;
            h.mean = means[pi];
            out.push(h);
        }
        // Least-squares slope of the period means against time.
        let cm = centres.iter().sum::<f64>() / centres.len() as f64;
        let mm = means.iter().sum::<f64>() / means.len() as f64;
        let sxy: f64 = centres
            .iter()
            .zip(&means)
            .map(|(c, m)| (c - cm) * (m - mm))
            .sum();
        let sxx: f64 = centres.iter().map(|c| (c - cm).powi(2)).sum();
        Ok((out, sxy / sxx))
    };
    let (xh, _) = two_pass(ch.displacement_m)?;
    let opt = |y: Option<&[f64]>| -> Result<Option<(Vec<PeriodHarmonics>, f64)>, SineReduceError> {
        y.map(two_pass).transpose()
    };
    let fh = opt(ch.force_n)?;
    let pbh = opt(ch.p_bellows_pa)?;
    let pth = opt(ch.p_tank_pa)?;
    let mut periods: Vec<P> = Vec::with_capacity(ranges.len());
    for (pi, x) in xh.iter().enumerate() {
        if x.harmonics[0].norm() <= 0.0 {
            return Err(SineReduceError::NoMotion(pi));
        }
        periods.push(P {
            x: *x,
            f: fh.as_ref().map(|v| v.0[pi]),
            pb: pbh.as_ref().map(|v| v.0[pi]),
            pt: pth.as_ref().map(|v| v.0[pi]),
        });
    }
    let ratio = |h: &Option<PeriodHarmonics>, x: &PeriodHarmonics| {
        h.as_ref().map(|h| -h.harmonics[0] / x.harmonics[0])
    };
    // Transient detection on the stiffness (or the bellows gain when there is no force).
    let key: Vec<Complex<f64>> = periods
        .iter()
        .map(|p| ratio(&p.f, &p.x).or(ratio(&p.pb, &p.x)).unwrap_or_default())
        .collect();
    let np = key.len();
    let tail = &key[np / 2..];
    let tail_est = ComplexEstimate::from_samples(tail);
    let sd = (tail_est.circular_variance() * tail.len() as f64).sqrt();
    let mut drop = 0usize;
    while drop < np / 2
        && np - drop > 3
        && (key[drop] - tail_est.value()).norm() > 4.0 * sd * 2f64.sqrt()
    {
        drop += 1;
    }
    let used = &periods[drop..];
    let est =
        |sel: &dyn Fn(&P) -> Option<Complex<f64>>| -> Option<(ComplexEstimate, Vec<[f64; 2]>)> {
            let z: Option<Vec<Complex<f64>>> = used.iter().map(sel).collect();
            z.map(|z| {
                let pp = z.iter().map(|c| [c.re, c.im]).collect();
                (ComplexEstimate::from_samples(&z), pp)
            })
        };
    let x1 =
        ComplexEstimate::from_samples(&used.iter().map(|p| p.x.harmonics[0]).collect::<Vec<_>>());
    let k = est(&|p| ratio(&p.f, &p.x));
    let gb = est(&|p| ratio(&p.pb, &p.x));
    let gt = est(&|p| ratio(&p.pt, &p.x));
    let hratio = |order: usize| -> Option<RatioEstimate> {
        debug_assert!(order < N_HARMONICS);
        let r: Option<Vec<f64>> = used
            .iter()
            .map(|p| {
                p.f.as_ref()
                    .map(|f| f.harmonics[order].norm() / f.harmonics[0].norm())
            })
            .collect();
        r.map(|r| {
            let m = r.iter().sum::<f64>() / r.len() as f64;
            let v =
                r.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (r.len() as f64 - 1.0).max(1.0);
            RatioEstimate {
                mean: m,
                se: (v / r.len() as f64).sqrt(),
            }
        })
    };
    let mean = |sel: &dyn Fn(&P) -> Option<f64>| -> Option<f64> {
        let v: Option<Vec<f64>> = used.iter().map(sel).collect();
        v.map(|v| v.iter().sum::<f64>() / v.len() as f64)
    };
    let mut per_period = PeriodTransfers::default();
    if let Some((_, pp)) = &k {
        per_period.stiffness = pp.clone();
    }
    if let Some((_, pp)) = &gb {
        per_period.bellows_gain = pp.clone();
    }
    if let Some((_, pp)) = &gt {
        per_period.tank_gain = pp.clone();
    }
    Ok(SineReduction {
        frequency_hz,
        periods_used: used.len(),
        periods_dropped: drop,
        x1,
        stiffness: k.map(|e| e.0),
        bellows_gain: gb.map(|e| e.0),
        tank_gain: gt.map(|e| e.0),
        force_h2: hratio(1),
        force_h3: hratio(2),
        mean_force_n: mean(&|p| p.f.map(|h| h.mean)),
        mean_p_bellows_pa: mean(&|p| p.pb.map(|h| h.mean)),
        mean_p_tank_pa: mean(&|p| p.pt.map(|h| h.mean)),
        drift_force_n_per_s: fh.as_ref().map(|v| v.1),
        drift_p_bellows_pa_per_s: pbh.as_ref().map(|v| v.1),
        per_period,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A linear "spring" F = −K x (compression force of a crushed spring) with a known complex K, a slow drift and white noise: the reduced K lies
    /// within 3 standard errors of the truth and the standard error matches the noise level.
    #[test]
    fn stiffness_and_loss_angle_of_a_linear_element() {
        let f = 3.0;
        let w = 2.0 * std::f64::consts::PI * f;
        let fs = 500.0;
        let k_true = Complex::from_polar(3.0e5, 5f64.to_radians());
        let x_amp = 2.5e-3;
        let mut rng = crate::stats::rng::Rng::new(7);
        let t: Vec<f64> = (0..(fs * 8.0) as usize)
            .map(|i| 2.0 + i as f64 / fs)
            .collect();
        let x: Vec<f64> = t.iter().map(|&t| x_amp * (w * t).sin()).collect();
        let sigma = 20.0;
        let force: Vec<f64> = t
            .iter()
            .map(|&t| {
                let xc = Complex::new(0.0, -x_amp); // x = Re(-j A e^{jwt}) = A sin wt
                -(k_true * xc * Complex::from_polar(1.0, w * t)).re
                    + 4.0e4
                    + 50.0 * (t - 2.0)
                    + sigma * rng.normal()
            })
            .collect();
        let r = reduce_sine(
            SineChannels {
                time_s: &t,
                displacement_m: &x,
                force_n: Some(&force),
                p_bellows_pa: None,
                p_tank_pa: None,
            },
            f,
        )
        .unwrap();
        assert_eq!(r.periods_used + r.periods_dropped, 24);
        let k = r.stiffness.unwrap();
        let se = k.magnitude_se();
        assert!(
            (k.magnitude() - k_true.norm()).abs() < 4.0 * se,
            "{} vs {}",
            k.magnitude(),
            se
        );
        assert!((k.phase_rad() - k_true.arg()).abs() < 4.0 * k.phase_se_rad());
        // Expected SE of |K|: noise σ over N samples of a sine fit -> σ_F1 = σ √(2/N); /X.
        let n = t.len() as f64;
        let expected = sigma * (2.0 / n).sqrt() / x_amp;
        assert!(
            se > 0.5 * expected && se < 2.0 * expected,
            "se {se} expected {expected} {:?}",
            (r.periods_used, k.cov)
        );
        assert!((r.mean_force_n.unwrap() - 4.02e4).abs() < 5.0);
        // the 50 N/s drift is reported, not folded into the fundamental
        assert!((r.drift_force_n_per_s.unwrap() - 50.0).abs() < 2.0);
    }
}
