//! Least-squares harmonic fit over one period (docs/identification.md#harmonic-fit):
//! y(t) ≈ c₀ + Σ_k (a_k cos kωt + b_k sin kωt), k = 1…N_HARMONICS. A drift term is not
//! fitted per period (over one period a ramp is nearly collinear with sin ωt and would inflate
//! the variance of the fundamental about five-fold); slow drift is removed beforehand by
//! [`crate::reduce::sine`] from the period means.
//! The complex amplitude of harmonic k is Y_k = a_k − j b_k, so that
//! y = Re(Y_k e^{jkωt}); a force leading the displacement has arg(F₁/X₁) > 0.

use nalgebra::{Complex, DMatrix, DVector};

/// Harmonics fitted per period (1 = fundamental).
pub const N_HARMONICS: usize = 3;
const N_REG: usize = 1 + 2 * N_HARMONICS;

/// Result of the fit of one channel over one period.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodHarmonics {
    /// Mean value over the period (unit of the channel).
    pub mean: f64,
    /// Complex amplitudes of harmonics 1…N (index 0 = fundamental).
    pub harmonics: [Complex<f64>; N_HARMONICS],
    /// Root-mean-square residual of the fit (unit of the channel).
    pub rms_residual: f64,
}

/// A factorised design matrix for one period's sample times, shared by all channels.
pub struct PeriodDesign {
    t: Vec<f64>,
    a: DMatrix<f64>,
    /// Cholesky factor of AᵀA (or `None` when singular).
    chol: Option<nalgebra::Cholesky<f64, nalgebra::Dyn>>,
}

impl PeriodDesign {
    /// Builds the design for samples at times `t` (s) and angular frequency `omega_rad_s`.
    pub fn new(t: &[f64], omega_rad_s: f64) -> Self {
        let n = t.len();
        let mut a = DMatrix::zeros(n, N_REG);
        for (i, &ti) in t.iter().enumerate() {
            a[(i, 0)] = 1.0;
            for k in 1..=N_HARMONICS {
                let ph = k as f64 * omega_rad_s * ti;
                a[(i, 2 * k - 1)] = ph.cos();
                a[(i, 2 * k)] = ph.sin();
            }
        }
        let ata = a.transpose() * &a;
        let chol = if n > N_REG { ata.cholesky() } else { None };
        Self {
            t: t.to_vec(),
            a,
            chol,
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }
    /// Whether there is no sample.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Fits channel values `y` (same length as the design's times). Returns `None` when the
    /// design is singular or `y` holds a non-finite value.
    pub fn fit(&self, y: &[f64]) -> Option<PeriodHarmonics> {
        let chol = self.chol.as_ref()?;
        if y.len() != self.t.len() || y.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let yv = DVector::from_column_slice(y);
        let rhs = self.a.transpose() * &yv;
        let c = chol.solve(&rhs);
        let res = &yv - &self.a * &c;
        let mut harmonics = [Complex::new(0.0, 0.0); N_HARMONICS];
        for (k, h) in harmonics.iter_mut().enumerate() {
            *h = Complex::new(c[2 * k + 1], -c[2 * k + 2]);
        }
        Some(PeriodHarmonics {
            mean: c[0],
            harmonics,
            rms_residual: (res.norm_squared() / y.len() as f64).sqrt(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A synthetic signal with known harmonics is recovered to round-off.
    #[test]
    fn recovers_known_harmonics() {
        let f = 2.0;
        let w = 2.0 * std::f64::consts::PI * f;
        let t: Vec<f64> = (0..250).map(|i| 10.0 + i as f64 / 500.0).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| {
                5.0 + 2.0 * (w * t + 0.4).cos()
                    + 0.1 * (2.0 * w * t - 1.0).cos()
                    + 0.05 * (3.0 * w * t).sin()
            })
            .collect();
        let d = PeriodDesign::new(&t, w);
        let h = d.fit(&y).unwrap();
        assert!((h.mean - 5.0).abs() < 1e-9);
        assert!((h.harmonics[0] - Complex::from_polar(2.0, 0.4)).norm() < 1e-9);
        assert!((h.harmonics[1] - Complex::from_polar(0.1, -1.0)).norm() < 1e-9);
        // 0.05 sin(3wt) = Re(0.05 e^{-jπ/2} e^{j3wt})
        assert!((h.harmonics[2] - Complex::new(0.0, -0.05)).norm() < 1e-9);
        assert!(h.rms_residual < 1e-9);
    }
}
