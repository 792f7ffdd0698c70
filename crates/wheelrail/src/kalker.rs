//! Kalker's linear-theory creep coefficients C11, C22, C23 (= −C32) and C33 as functions of
//! the semi-axis ratio and Poisson's ratio (docs/wheel-rail.md#kalker-coefficients).
//!
//! Table values for ν = 0, 0.25, 0.5: Kalker's Table E.3 as transcribed in CONTACT
//! `src/m_hertz.f90::linrol` (C11, C22, C23) and OpenVSD `WRcontForce.cpp` (C33). Interpolation
//! follows CONTACT: linear in g = min(a/b, b/a) inside the table, quadratic Lagrange of 1/C in
//! ν through 0, 0.25, 0.5; below g = 0.1 the asymptotes of `linrol` (C33: held at g = 0.1),
//! corrected by their offset from the table at g = 0.1 with a weight falling linearly to zero
//! at g = 0.05, so that the coefficients are continuous in a/b. `a` is the semi-axis in the
//! rolling direction.

#![allow(clippy::approx_constant)] // table values such as 3.14 are Kalker's, not π

use std::f64::consts::PI;

/// C11, C22, C23, C33 at one (a/b, ν).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KalkerCoefficients {
    /// Longitudinal.
    pub c11: f64,
    /// Lateral.
    pub c22: f64,
    /// Lateral–spin coupling.
    pub c23: f64,
    /// Spin.
    pub c33: f64,
}

/// g = a/b = 0.1 … 1.0 (a/b ≤ 1); per g the values at ν = 0, 0.25, 0.5.
const SMALL_C11: [[f64; 3]; 10] = [
    [2.51, 3.31, 4.85],
    [2.59, 3.37, 4.81],
    [2.68, 3.44, 4.80],
    [2.78, 3.53, 4.82],
    [2.88, 3.62, 4.83],
    [2.98, 3.72, 4.91],
    [3.09, 3.81, 4.97],
    [3.19, 3.91, 5.05],
    [3.29, 4.01, 5.12],
    [3.40, 4.12, 5.20],
];
const SMALL_C22: [[f64; 3]; 10] = [
    [2.51, 2.52, 2.53],
    [2.59, 2.63, 2.66],
    [2.68, 2.75, 2.81],
    [2.78, 2.88, 2.98],
    [2.88, 3.01, 3.14],
    [2.98, 3.14, 3.31],
    [3.09, 3.28, 3.48],
    [3.19, 3.41, 3.65],
    [3.29, 3.54, 3.82],
    [3.40, 3.67, 3.98],
];
const SMALL_C23: [[f64; 3]; 10] = [
    [0.334, 0.473, 0.731],
    [0.483, 0.603, 0.809],
    [0.607, 0.715, 0.889],
    [0.720, 0.823, 0.977],
    [0.827, 0.929, 1.07],
    [0.930, 1.03, 1.18],
    [1.03, 1.14, 1.29],
    [1.13, 1.25, 1.40],
    [1.23, 1.36, 1.51],
    [1.33, 1.47, 1.63],
];
const SMALL_C33: [[f64; 3]; 10] = [
    [6.42, 8.28, 11.7],
    [3.46, 4.27, 5.66],
    [2.49, 2.96, 3.72],
    [2.02, 2.32, 2.77],
    [1.74, 1.93, 2.22],
    [1.56, 1.68, 1.86],
    [1.43, 1.50, 1.60],
    [1.34, 1.37, 1.42],
    [1.27, 1.27, 1.27],
    [1.21, 1.19, 1.16],
];
/// g = b/a = 0.1 … 0.9 (a/b > 1), increasing g; per g the values at ν = 0, 0.25, 0.5.
const LARGE_C11: [[f64; 3]; 9] = [
    [10.7, 11.7, 12.9],
    [6.96, 7.78, 8.82],
    [5.57, 6.34, 7.34],
    [4.84, 5.57, 6.57],
    [4.37, 5.10, 6.11],
    [4.06, 4.78, 5.80],
    [3.82, 4.54, 5.58],
    [3.65, 4.36, 5.42],
    [3.51, 4.22, 5.30],
];
const LARGE_C22: [[f64; 3]; 9] = [
    [10.7, 12.8, 16.0],
    [6.96, 8.14, 9.79],
    [5.57, 6.40, 7.51],
    [4.84, 5.48, 6.31],
    [4.37, 4.90, 5.56],
    [4.06, 4.50, 5.04],
    [3.82, 4.21, 4.67],
    [3.65, 3.99, 4.39],
    [3.51, 3.81, 4.16],
];
const LARGE_C23: [[f64; 3]; 9] = [
    [12.2, 14.6, 18.0],
    [5.72, 6.63, 7.89],
    [3.79, 4.32, 5.01],
    [2.88, 3.24, 3.70],
    [2.35, 2.62, 2.96],
    [2.01, 2.23, 2.50],
    [1.76, 1.95, 2.18],
    [1.58, 1.75, 1.94],
    [1.44, 1.59, 1.77],
];
const LARGE_C33: [[f64; 3]; 9] = [
    [0.795, 0.526, 0.228],
    [0.828, 0.601, 0.341],
    [0.868, 0.674, 0.446],
    [0.912, 0.747, 0.549],
    [0.958, 0.819, 0.650],
    [1.01, 0.892, 0.751],
    [1.05, 0.965, 0.852],
    [1.10, 1.04, 0.954],
    [1.16, 1.11, 1.06],
];

/// Quadratic Lagrange interpolation of 1/C through ν = 0, 0.25, 0.5 (CONTACT's rule).
fn in_poisson(c: [f64; 3], nu: f64) -> f64 {
    let inv = 8.0 * (nu - 0.25) * (nu - 0.5) / c[0] - 16.0 * (nu - 0.5) * nu / c[1]
        + 8.0 * nu * (nu - 0.25) / c[2];
    1.0 / inv
}

/// Table lookup, linear in g between rows.
fn lookup(rows: &[[f64; 3]], g0: f64, g: f64, nu: f64) -> f64 {
    let x = ((g - g0) / 0.1).clamp(0.0, (rows.len() - 1) as f64);
    let i = (x as usize).min(rows.len() - 2);
    let t = x - i as f64;
    let lo = in_poisson(rows[i], nu);
    let hi = in_poisson(rows[i + 1], nu);
    lo + t * (hi - lo)
}

/// a/b → 0 asymptotes of C11, C22, C23 (linrol).
fn small_asymptote(g: f64, nu: f64) -> [f64; 3] {
    [
        PI * PI / (4.0 * (1.0 - nu)),
        PI * PI / 4.0,
        PI * g.sqrt() / (3.0 * (1.0 - nu)) * (1.0 + nu * ((16.0 / g).ln() - 5.0)),
    ]
}

/// b/a → 0 asymptotes of C11, C22, C23 (linrol), Λ = ln(16/g²).
fn large_asymptote(g: f64, nu: f64) -> [f64; 3] {
    let lam = (16.0 / (g * g)).ln();
    let k = 3.0 - 4f64.ln();
    let c11 = 2.0 * PI / ((lam - 2.0 * nu) * g) * (1.0 + k / (lam - 2.0 * nu));
    let den = (1.0 - nu) * lam + 2.0 * nu;
    let c22 = 2.0 * PI / g * (1.0 + (1.0 - nu) * k / den) / den;
    let c23 = 2.0 * PI / (3.0 * g.powf(1.5) * ((1.0 - nu) * lam - 2.0 + 4.0 * nu));
    [c11, c22, c23]
}

/// Asymptote at g < 0.1 joined continuously to the table value at g = 0.1.
fn blended(asym: impl Fn(f64) -> [f64; 3], table: [f64; 3], g: f64) -> [f64; 3] {
    let a = asym(g);
    let a0 = asym(0.1);
    let w = ((g - 0.05) / 0.05).clamp(0.0, 1.0);
    [
        a[0] + w * (table[0] - a0[0]),
        a[1] + w * (table[1] - a0[1]),
        a[2] + w * (table[2] - a0[2]),
    ]
}

impl KalkerCoefficients {
    /// Coefficients for the semi-axis ratio a/b (a rolling) and Poisson's ratio ν ∈ [0, 0.5].
    pub fn new(ab_ratio: f64, nu: f64) -> Self {
        let nu = nu.clamp(0.0, 0.5);
        if ab_ratio <= 1.0 {
            let g = ab_ratio.max(1e-6);
            if g < 0.1 {
                let t = [
                    lookup(&SMALL_C11, 0.1, 0.1, nu),
                    lookup(&SMALL_C22, 0.1, 0.1, nu),
                    lookup(&SMALL_C23, 0.1, 0.1, nu),
                ];
                let [c11, c22, c23] = blended(|x| small_asymptote(x, nu), t, g);
                return Self {
                    c11,
                    c22,
                    c23,
                    c33: lookup(&SMALL_C33, 0.1, 0.1, nu),
                };
            }
            Self {
                c11: lookup(&SMALL_C11, 0.1, g, nu),
                c22: lookup(&SMALL_C22, 0.1, g, nu),
                c23: lookup(&SMALL_C23, 0.1, g, nu),
                c33: lookup(&SMALL_C33, 0.1, g, nu),
            }
        } else {
            let g = (1.0 / ab_ratio).max(1e-6);
            if g < 0.1 {
                let t = [
                    lookup(&LARGE_C11, 0.1, 0.1, nu),
                    lookup(&LARGE_C22, 0.1, 0.1, nu),
                    lookup(&LARGE_C23, 0.1, 0.1, nu),
                ];
                let [c11, c22, c23] = blended(|x| large_asymptote(x, nu), t, g);
                return Self {
                    c11,
                    c22,
                    c23,
                    c33: lookup(&LARGE_C33, 0.1, 0.1, nu),
                };
            }
            // rows g = 0.1 … 0.9, then the a/b = 1 row closes the interval [0.9, 1]
            if g > 0.9 {
                let t = (g - 0.9) / 0.1;
                let mix = |large: &[[f64; 3]], small: &[[f64; 3]]| {
                    let lo = in_poisson(large[8], nu);
                    let hi = in_poisson(small[9], nu);
                    lo + t * (hi - lo)
                };
                return Self {
                    c11: mix(&LARGE_C11, &SMALL_C11),
                    c22: mix(&LARGE_C22, &SMALL_C22),
                    c23: mix(&LARGE_C23, &SMALL_C23),
                    c33: mix(&LARGE_C33, &SMALL_C33),
                };
            }
            Self {
                c11: lookup(&LARGE_C11, 0.1, g, nu),
                c22: lookup(&LARGE_C22, 0.1, g, nu),
                c23: lookup(&LARGE_C23, 0.1, g, nu),
                c33: lookup(&LARGE_C33, 0.1, g, nu),
            }
        }
    }
}
