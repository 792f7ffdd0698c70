//! Equivalent conicity by EN 15302 (docs/wheel-rail.md#conicity): Annex B, integration of the
//! nonlinear kinematic (Klingel) equation, and Annex C, linear regression of Δr.

use std::f64::consts::PI;

/// Equivalent conicity at one amplitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConicityResult {
    /// tan γ_e = 2π² e r0/λ².
    pub tan_gamma_e: f64,
    /// Wavelength λ of the kinematic oscillation (m).
    pub wavelength_m: f64,
    /// Turning points of the oscillation y_a < y_b, y_b − y_a = 2 ŷ (m).
    pub turning_points_m: (f64, f64),
}

/// P(y) = ∫_{y_0}^{y} Δr dy for piecewise-linear Δr samples (uniform, increasing y).
struct Potential<'a> {
    dr: &'a [(f64, f64)],
    h: f64,
    cum: Vec<f64>,
}

impl<'a> Potential<'a> {
    fn new(dr: &'a [(f64, f64)]) -> Self {
        let h = dr[1].0 - dr[0].0;
        let mut cum = vec![0.0; dr.len()];
        for i in 1..dr.len() {
            cum[i] = cum[i - 1] + 0.5 * h * (dr[i - 1].1 + dr[i].1);
        }
        Self { dr, h, cum }
    }

    fn eval(&self, y: f64) -> f64 {
        let x = ((y - self.dr[0].0) / self.h).clamp(0.0, (self.dr.len() - 1) as f64);
        let i = (x as usize).min(self.dr.len() - 2);
        let t = (x - i as f64) * self.h;
        let (d0, d1) = (self.dr[i].1, self.dr[i + 1].1);
        self.cum[i] + d0 * t + 0.5 * (d1 - d0) * t * t / self.h
    }
}

/// Annex B: equivalent conicity at amplitude ŷ from Δr(y) = r_L − r_R samples (uniform step
/// ≤ 0.1 mm, increasing y, covering the oscillation). `e` is the distance between the contact
/// points and `r0` the nominal radius (m); the result does not depend on them.
///
/// The kinematic wheelset obeys y'' = −Δr(y)/(e r0), so y'² = 2 (C − P(y))/(e r0) with
/// P = ∫Δr dy; the turning points satisfy P(y_a) = P(y_b) = C with y_b − y_a = 2ŷ, and the
/// half wavelength is ∫ dy/y' (evaluated with y = m + ŷ sin θ, which removes the end-point
/// singularities).
pub fn equivalent_conicity(dr: &[(f64, f64)], amplitude_m: f64, e: f64, r0: f64) -> ConicityResult {
    let pot = Potential::new(dr);
    // equilibrium: minimum of P
    let (mut i0, mut pmin) = (0, f64::INFINITY);
    for i in 0..dr.len() {
        if pot.cum[i] < pmin {
            pmin = pot.cum[i];
            i0 = i;
        }
    }
    let y0 = dr[i0].0;
    let w = 2.0 * amplitude_m;
    let f = |ya: f64| pot.eval(ya) - pot.eval(ya + w);
    let (mut a, mut b) = (y0 - w, y0);
    for _ in 0..80 {
        let c = 0.5 * (a + b);
        if f(c) > 0.0 {
            a = c;
        } else {
            b = c;
        }
    }
    let ya = 0.5 * (a + b);
    let yb = ya + w;
    let c = 0.5 * (pot.eval(ya) + pot.eval(yb));
    let m = 0.5 * (ya + yb);
    let n = 4000;
    let dth = PI / n as f64;
    let mut half = 0.0;
    for k in 0..n {
        let th = -0.5 * PI + (k as f64 + 0.5) * dth;
        let y = m + amplitude_m * th.sin();
        let q = (2.0 * (c - pot.eval(y)) / (e * r0)).max(1e-300);
        half += amplitude_m * th.cos() / q.sqrt() * dth;
    }
    let lambda = 2.0 * half;
    ConicityResult {
        tan_gamma_e: 2.0 * PI * PI * e * r0 / (lambda * lambda),
        wavelength_m: lambda,
        turning_points_m: (ya, yb),
    }
}

/// Annex C: half the slope of the least-squares line through Δr(y) for |y| ≤ ŷ.
pub fn equivalent_conicity_regression(dr: &[(f64, f64)], amplitude_m: f64) -> f64 {
    let pts: Vec<&(f64, f64)> = dr
        .iter()
        .filter(|p| p.0.abs() <= amplitude_m + 1e-12)
        .collect();
    let n = pts.len() as f64;
    let my = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let md = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = pts.iter().map(|p| (p.0 - my) * (p.1 - md)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - my).powi(2)).sum();
    0.5 * sxy / sxx
}
