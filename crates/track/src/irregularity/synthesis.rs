//! Sum of cosines with random phases (Rice/Shinozuka), docs/standards.md#irregularity-synthesis:
//! z(s) = Σ_k a_k cos(Ω_k s + φ_k), a_k = √(2 S(Ω_k) ΔΩ), φ_k ~ U(0, 2π).

use super::SplitMix64;
use std::f64::consts::TAU;

/// A band-limited random profile as a finite sum of cosines.
#[derive(Clone, Debug)]
pub struct SumOfCosines {
    omega: Vec<f64>,
    amplitude: Vec<f64>,
    phase: Vec<f64>,
}

impl SumOfCosines {
    /// `n` harmonics over [Ω_min, Ω_max] (rad/m) with ΔΩ = (Ω_max − Ω_min)/n. With `jitter`,
    /// each Ω_k is drawn uniformly inside its bin (no periodicity,
    /// docs/standards.md#irregularity-synthesis item 2);
    /// without, Ω_k is the bin midpoint. Draw order per harmonic: jitter, then phase.
    pub fn new(
        psd: impl Fn(f64) -> f64,
        omega_min: f64,
        omega_max: f64,
        n: usize,
        rng: &mut SplitMix64,
        jitter: bool,
    ) -> Self {
        let d_omega = (omega_max - omega_min) / n as f64;
        let mut omega = Vec::with_capacity(n);
        let mut amplitude = Vec::with_capacity(n);
        let mut phase = Vec::with_capacity(n);
        for k in 0..n {
            let u = if jitter { rng.next_f64() } else { 0.5 };
            let w = omega_min + (k as f64 + u) * d_omega;
            omega.push(w);
            amplitude.push((2.0 * psd(w) * d_omega).sqrt());
            phase.push(TAU * rng.next_f64());
        }
        Self {
            omega,
            amplitude,
            phase,
        }
    }

    /// Number of harmonics.
    pub fn len(&self) -> usize {
        self.omega.len()
    }

    /// Whether there is no harmonic.
    pub fn is_empty(&self) -> bool {
        self.omega.is_empty()
    }

    /// Variance of the profile, Σ a_k²/2 (m²).
    pub fn variance(&self) -> f64 {
        self.amplitude.iter().map(|a| 0.5 * a * a).sum()
    }

    /// Value, first and second derivative at `s` by direct summation (slow; for checks).
    pub fn eval(&self, s: f64) -> (f64, f64, f64) {
        let mut v = (0.0, 0.0, 0.0);
        for k in 0..self.omega.len() {
            let (sn, cs) = (self.omega[k] * s + self.phase[k]).sin_cos();
            let a = self.amplitude[k];
            let w = self.omega[k];
            v.0 += a * cs;
            v.1 -= a * w * sn;
            v.2 -= a * w * w * cs;
        }
        v
    }

    /// Values and slopes on the grid s_j = s0 + j ds, j < n, accumulated into `value` and
    /// `slope` (which must have length n). Harmonics advance by complex rotation in lanes of 8
    /// (independent recurrences the compiler can vectorise), re-anchored exactly every 1024
    /// samples to bound round-off.
    pub fn accumulate_grid(&self, s0: f64, ds: f64, value: &mut [f64], slope: &mut [f64]) {
        const ANCHOR: usize = 1024;
        const LANES: usize = 8;
        let n = value.len();
        let m = self.omega.len();
        let mut k0 = 0;
        while k0 < m {
            let lanes = (m - k0).min(LANES);
            let mut a = [0.0; LANES];
            let mut aw = [0.0; LANES];
            let mut rc = [1.0; LANES];
            let mut rs = [0.0; LANES];
            for l in 0..lanes {
                let k = k0 + l;
                a[l] = self.amplitude[k];
                aw[l] = self.amplitude[k] * self.omega[k];
                let (sn, cs) = (self.omega[k] * ds).sin_cos();
                rs[l] = sn;
                rc[l] = cs;
            }
            let mut j0 = 0;
            while j0 < n {
                let mut cs = [0.0; LANES];
                let mut sn = [0.0; LANES];
                for l in 0..lanes {
                    let k = k0 + l;
                    let (s_, c_) =
                        (self.omega[k] * (s0 + j0 as f64 * ds) + self.phase[k]).sin_cos();
                    sn[l] = s_;
                    cs[l] = c_;
                }
                let j1 = (j0 + ANCHOR).min(n);
                for j in j0..j1 {
                    let mut v = 0.0;
                    let mut d = 0.0;
                    for l in 0..LANES {
                        v += a[l] * cs[l];
                        d -= aw[l] * sn[l];
                        let c2 = cs[l] * rc[l] - sn[l] * rs[l];
                        sn[l] = sn[l] * rc[l] + cs[l] * rs[l];
                        cs[l] = c2;
                    }
                    value[j] += v;
                    slope[j] += d;
                }
                j0 = j1;
            }
            k0 += lanes;
        }
    }
}
