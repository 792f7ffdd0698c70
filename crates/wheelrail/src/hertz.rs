//! Hertz contact ellipse from the relative curvatures and the normal load
//! (docs/wheel-rail.md#hertz; closed form of CONTACT `m_hertz.f90::hzcalc3d`).
//!
//! The gap between the bodies near the contact point is h = A x² + B y² with x the rolling
//! and y the lateral direction. The semi-axis ratio g = minor/major (≤ 1) follows from
//! max(A,B)/min(A,B) = [E(e)/g² − K(e)]/[K(e) − E(e)], e² = 1 − g² (Johnson, *Contact
//! Mechanics*, §4.2); then with ρ = 2/(A+B) and E* = G/(1 − ν) for two equal materials,
//! c = √(ab) = (3 N ρ E(e)/(4π E* √g))^{1/3} and the approach δ = 2 (c√g)² K(e)/(ρ E(e)).

use std::f64::consts::PI;

/// Complete elliptic integrals of the first and second kind K(k), E(k) of modulus k < 1, by
/// the arithmetic-geometric mean.
pub fn elliptic_k_e(k: f64) -> (f64, f64) {
    let mut a = 1.0;
    let mut b = (1.0 - k * k).sqrt();
    let mut c = k;
    let mut sum = 0.5 * c * c;
    let mut pow = 0.5;
    for _ in 0..40 {
        if c.abs() < 1e-17 {
            break;
        }
        let an = 0.5 * (a + b);
        c = 0.5 * (a - b);
        b = (a * b).sqrt();
        a = an;
        pow *= 2.0;
        sum += pow * c * c;
    }
    let kk = PI / (2.0 * a);
    (kk, kk * (1.0 - sum))
}

/// Curvature ratio max/min of the gap function that gives the semi-axis ratio g ≤ 1.
pub fn curvature_ratio(g: f64) -> f64 {
    if g >= 1.0 - 1e-9 {
        return 1.0;
    }
    let e = (1.0 - g * g).sqrt();
    let (k, ee) = elliptic_k_e(e);
    (ee / (g * g) - k) / (k - ee)
}

/// The shape of a Hertz contact, which depends on geometry only; sizes scale with N^{1/3}.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HertzShape {
    /// Rolling over lateral semi-axis a/b.
    pub ab_ratio: f64,
    /// √(ab) per N^{1/3} (m N^{-1/3}).
    pub size_coef: f64,
    /// Approach δ per N^{2/3} (m N^{-2/3}).
    pub approach_coef: f64,
}

impl HertzShape {
    /// Shape from the relative curvatures A (rolling) and B (lateral) (1/m, A + B > 0, both
    /// ≥ 0) and the contact modulus E* = G/(1 − ν) (Pa).
    pub fn new(a_curv: f64, b_curv: f64, e_star_pa: f64) -> Self {
        let (lo, hi) = if a_curv <= b_curv {
            (a_curv, b_curv)
        } else {
            (b_curv, a_curv)
        };
        let ratio = if lo > 0.0 { hi / lo } else { f64::INFINITY };
        // bisection on ln g: curvature_ratio decreases monotonically from ∞ (g → 0) to 1
        let g = if ratio <= 1.0 + 1e-12 {
            1.0
        } else {
            let (mut x0, mut x1) = ((1e-5f64).ln(), 0.0);
            for _ in 0..80 {
                let xm = 0.5 * (x0 + x1);
                let before = (x0, x1);
                if curvature_ratio(xm.exp()) > ratio {
                    x0 = xm;
                } else {
                    x1 = xm;
                }
                // the bracket is one ulp wide and the update changed nothing: every further
                // iteration would repeat it (stopping here gives the same bits as 80)
                if (x0, x1) == before {
                    break;
                }
            }
            (0.5 * (x0 + x1)).exp()
        };
        let e = (1.0 - g * g).max(0.0).sqrt();
        let (k, ee) = elliptic_k_e(e);
        let rho = 2.0 / (a_curv + b_curv);
        let size_coef = (3.0 * rho * ee / (4.0 * PI * e_star_pa * g.sqrt())).cbrt();
        let approach_coef = 2.0 * g * size_coef * size_coef * k / (rho * ee);
        // the major axis lies along the direction of the smaller curvature
        let ab_ratio = if a_curv <= b_curv { 1.0 / g } else { g };
        Self {
            ab_ratio,
            size_coef,
            approach_coef,
        }
    }

    /// Semi-axes (a rolling, b lateral) (m) under the normal load `n` (N).
    #[inline]
    pub fn semi_axes(&self, n: f64) -> (f64, f64) {
        let c = self.size_coef * n.max(0.0).cbrt();
        let r = self.ab_ratio.sqrt();
        (c * r, c / r)
    }

    /// Approach δ (m) under the normal load `n` (N).
    #[inline]
    pub fn approach(&self, n: f64) -> f64 {
        self.approach_coef * n.max(0.0).cbrt().powi(2)
    }

    /// Normal load (N) for the approach `delta` (m): N = (δ/δ₁)^{3/2}.
    #[inline]
    pub fn load(&self, delta: f64) -> f64 {
        if delta <= 0.0 {
            0.0
        } else {
            (delta / self.approach_coef).powf(1.5)
        }
    }
}
