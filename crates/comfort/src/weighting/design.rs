//! Discretisation of one analog second-order section at a sample rate.
//!
//! Poles: matched z-transform, z = exp(p T), which puts every digital pole where the analog
//! impulse response has it, whatever the ratio of the pole frequency to the sample rate (the
//! bilinear transform instead compresses the 100 Hz band-limiting low-pass towards Nyquist:
//! −88 % at 80 Hz for fs = 200 Hz, docs/standards.md#weighting-factors).
//!
//! Zeros: analog zeros at p = 0 (the band-limiting high-pass) map to z = 1 exactly, with the
//! gain matched at Nyquist. Every other numerator is fitted to the analog magnitude. The squared
//! magnitude of a digital numerator b0 + b1 z⁻¹ + b2 z⁻² is B0 φ0 + B1 φ1 + B2 φ2 with
//! φ1 = sin²(ω/2), φ0 = 1 − φ1, φ2 = 4 φ0 φ1, B0 = (b0 + b1 + b2)², B1 = (b0 − b1 + b2)²,
//! B2 = −4 b0 b2 (the parametrisation of Vicanek, "Matched second order digital filters", 2016),
//! so matching |H_digital|² = |H_analog|² is linear in (B0, B1, B2): B0 is fixed by the DC gain
//! and (B1, B2) minimise the relative error of |H|² on a logarithmic grid from well below the
//! section's natural frequency up to min(0.4·fs, 400 Hz). The minimum-phase numerator with that
//! magnitude is kept.
//!
//! A cascade of such sections leads the analog one by about one sample (relative degree 0
//! against 1–2 for the analog low-pass and transition). [`super::WeightingFilter`] appends a
//! whole-sample delay section that takes the nearest integer part of that lead out; a time shift
//! leaves r.m.s., running r.m.s., MTVV, VDV and peaks unchanged in any case.

use std::f64::consts::PI;

use super::analog::AnalogSection;
use super::biquad::Biquad;

/// Upper end of the magnitude fit, as a fraction of the sample rate.
pub const FIT_UPPER_FRACTION_OF_FS: f64 = 0.4;
/// Upper end of the magnitude fit in Hz at high sample rates (top of ISO 8041-1 Annex B).
pub const FIT_UPPER_HZ: f64 = 400.0;
/// Number of frequencies of the fit grid.
const FIT_POINTS: usize = 400;

/// Digital poles of a section, kept for accurate evaluation of |A(e^{jω})|².
#[derive(Debug, Clone, Copy)]
enum Poles {
    /// Complex pair r·e^{±jθ}.
    Pair { r: f64, theta: f64 },
    /// Two real poles (the second is 0 for a first-order denominator).
    Real(f64, f64),
}

impl Poles {
    /// Matched z-transform of the roots of d0 + d1 p + d2 p².
    fn from_analog(den: &[f64; 3], t: f64) -> Poles {
        let [d0, d1, d2] = *den;
        if d2 == 0.0 {
            return Poles::Real((-d0 / d1 * t).exp(), 0.0);
        }
        let disc = d1 * d1 - 4.0 * d2 * d0;
        if disc < 0.0 {
            let sigma = -d1 / (2.0 * d2);
            let omega_d = (-disc).sqrt() / (2.0 * d2);
            Poles::Pair {
                r: (sigma * t).exp(),
                theta: omega_d * t,
            }
        } else {
            let q = -0.5 * (d1 + d1.signum() * disc.sqrt());
            Poles::Real((q / d2 * t).exp(), (d0 / q * t).exp())
        }
    }

    /// Denominator coefficients (a1, a2).
    fn coefficients(&self) -> [f64; 2] {
        match *self {
            Poles::Pair { r, theta } => [-2.0 * r * theta.cos(), r * r],
            Poles::Real(z1, z2) => [-(z1 + z2), z1 * z2],
        }
    }

    /// |A(e^{jω})|² in factored form, free of cancellation near DC.
    fn magnitude_squared(&self, omega: f64) -> f64 {
        let factor = |r: f64, angle: f64| {
            let s = (0.5 * angle).sin();
            (1.0 - r) * (1.0 - r) + 4.0 * r * s * s
        };
        match *self {
            Poles::Pair { r, theta } => factor(r, omega - theta) * factor(r, omega + theta),
            Poles::Real(z1, z2) => factor(z1, omega) * factor(z2, omega),
        }
    }
}

/// The section's natural angular frequency in rad/s: √(d0/d2) of the denominator, or of the
/// numerator when the denominator is constant.
fn natural_frequency(section: &AnalogSection) -> f64 {
    let natural = |c: &[f64; 3]| {
        if c[2] != 0.0 && c[0] != 0.0 {
            Some((c[0] / c[2]).abs().sqrt())
        } else if c[1] != 0.0 && c[0] != 0.0 {
            Some((c[0] / c[1]).abs())
        } else {
            None
        }
    };
    natural(&section.denominator)
        .or_else(|| natural(&section.numerator))
        .unwrap_or(1.0)
}

/// Digital realisation of `section` at the sample period `t` (s).
pub fn discretise(section: &AnalogSection, t: f64) -> Biquad {
    let poles = Poles::from_analog(&section.denominator, t);
    let a = poles.coefficients();
    // Analog |H|² at the digital frequency ω (rad/sample).
    let target = |omega: f64| section.magnitude_squared(omega / t);
    let [n0, n1, _] = section.numerator;

    if n0 == 0.0 && n1 == 0.0 {
        // n2 p²: double zero at DC → g (1 − z⁻¹)², gain matched at Nyquist where
        // |1 − z⁻¹|² = 4.
        let g = (target(PI) * poles.magnitude_squared(PI)).sqrt() / 4.0;
        return Biquad {
            b: [g, -2.0 * g, g],
            a,
        };
    }

    // DC: B0 = |H(0)|² |A(1)|².
    let big_b0 = target(0.0) * poles.magnitude_squared(0.0);
    let (big_b1, big_b2) =
        fit_numerator(big_b0, &target, &poles, natural_frequency(section) * t, t);
    numerator_from_magnitude(big_b0, big_b1.max(0.0), big_b2, a)
}

/// Least-squares fit of (B1, B2) for a fixed B0: minimises Σ (N(ω)/(|H_a|²|A|²) − 1)² on a
/// logarithmic grid. The numerator is written N = B0 + c1 φ1 + c2 φ1² (c1 = B1 − B0 + 4 B2,
/// c2 = −4 B2), whose columns stay well conditioned at any ratio of fs to the section frequency.
fn fit_numerator(
    big_b0: f64,
    target: &dyn Fn(f64) -> f64,
    poles: &Poles,
    natural_omega: f64,
    t: f64,
) -> (f64, f64) {
    let fs = 1.0 / t;
    let w_hi = 2.0 * PI * (FIT_UPPER_FRACTION_OF_FS * fs).min(FIT_UPPER_HZ) * t;
    let w_lo = (natural_omega / 30.0).min(w_hi / 1000.0);
    let row = |i: usize| {
        let w = w_lo * (w_hi / w_lo).powf(i as f64 / (FIT_POINTS - 1) as f64);
        let td = target(w) * poles.magnitude_squared(w);
        let phi1 = (0.5 * w).sin().powi(2);
        (phi1 / td, phi1 * phi1 / td, 1.0 - big_b0 / td)
    };
    // Column scaling, then the 2×2 normal equations.
    let (mut q1, mut q2) = (0.0, 0.0);
    for i in 0..FIT_POINTS {
        let (c1, c2, _) = row(i);
        q1 += c1 * c1;
        q2 += c2 * c2;
    }
    let (q1, q2) = (q1.sqrt(), q2.sqrt());
    let (mut s11, mut s12, mut s22, mut r1, mut r2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for i in 0..FIT_POINTS {
        let (c1, c2, rhs) = row(i);
        let (c1, c2) = (c1 / q1, c2 / q2);
        s11 += c1 * c1;
        s12 += c1 * c2;
        s22 += c2 * c2;
        r1 += c1 * rhs;
        r2 += c2 * rhs;
    }
    let det = s11 * s22 - s12 * s12;
    let c1 = (r1 * s22 - r2 * s12) / det / q1;
    let c2 = (s11 * r2 - s12 * r1) / det / q2;
    let big_b2 = -0.25 * c2;
    (c1 + big_b0 - 4.0 * big_b2, big_b2)
}

/// The minimum-phase numerator (b0, b1, b2) with squared-magnitude coefficients (B0, B1, B2):
/// b0 + b2 = (√B0 + √B1)/2, b1 = (√B0 − √B1)/2, b0 b2 = −B2/4.
fn numerator_from_magnitude(big_b0: f64, big_b1: f64, big_b2: f64, a: [f64; 2]) -> Biquad {
    let s0 = big_b0.sqrt();
    let s1 = big_b1.sqrt();
    let w = 0.5 * (s0 + s1);
    let b1 = 0.5 * (s0 - s1);
    let disc = w * w + big_b2;
    let (b0, b2) = if disc >= 0.0 {
        let b0 = 0.5 * (w + disc.sqrt());
        (b0, if b0 != 0.0 { -big_b2 / (4.0 * b0) } else { 0.0 })
    } else {
        // No real numerator has exactly these magnitudes; take the closest real one.
        (0.5 * w, 0.5 * w)
    };
    Biquad { b: [b0, b1, b2], a }
}
