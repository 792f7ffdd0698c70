//! The S1002 wheel profile (EN 13715 / UIC 510-2), from its analytic sections
//! (docs/wheel-rail.md#profiles, after the DLR `s1002.py` of H. Netter).

use super::{PROFILE_STEP_M, ProfileCurve, WheelProfile};

/// Section B polynomial, s¹ … s⁸.
const B: [f64; 8] = [
    -3.358537058e-2,
    1.565681624e-3,
    -2.810427944e-5,
    5.844240864e-8,
    -1.562379023e-8,
    5.309217349e-15,
    -5.957839843e-12,
    2.646656573e-13,
];
/// Section C polynomial, s⁰ … s⁷.
const C: [f64; 8] = [
    -4.320221063e3,
    -1.038384026e3,
    -1.065501873e2,
    -6.051367875,
    -2.054332446e-1,
    -4.169739389e-3,
    -4.687195829e-5,
    -2.252755540e-7,
];

/// Radius offset F(s) (mm) and dF/ds of S1002 at the lateral coordinate s (mm), measured from
/// the nominal rolling circle 70 mm from the wheel back, negative towards the flange; valid on
/// [−70, 60] mm. F(0) = 0; the flange tip F(−55) = 28 mm.
pub fn s1002_offset_mm(s: f64) -> (f64, f64) {
    if s >= 32.157_96 {
        (1.364_323_640 - 0.066_666_667 * s, -0.066_666_667)
    } else if s >= -26.0 {
        let (mut f, mut d, mut p) = (0.0, 0.0, 1.0);
        for (i, b) in B.iter().enumerate() {
            d += (i + 1) as f64 * b * p;
            p *= s;
            f += b * p;
        }
        (f, d)
    } else if s >= -35.0 {
        let (mut f, mut d, mut p) = (0.0, 0.0, 1.0);
        for (i, c) in C.iter().enumerate() {
            f += c * p;
            if i + 1 < C.len() {
                d += (i + 1) as f64 * C[i + 1] * p;
            }
            p *= s;
        }
        (f, d)
    } else if s >= -38.426_669_071 {
        let u = s + 26.210_665;
        let r = (13.0f64 * 13.0 - u * u).sqrt();
        (16.446 - r, u / r)
    } else if s >= -39.764_473_993 {
        (-93.576_667_419 - 2.747_477_419 * s, -2.747_477_419)
    } else if s >= -49.662_510_381 {
        let u = s + 58.558_326_413;
        let r = (20.0f64 * 20.0 - u * u).sqrt();
        (8.834_924_130 + r, -u / r)
    } else if s >= -62.764_705_882 {
        let u = s + 55.0;
        let r = (12.0f64 * 12.0 - u * u).sqrt();
        (16.0 + r, -u / r)
    } else {
        let u = s + 49.5;
        let r = (20.5f64 * 20.5 - u * u).max(1e-12).sqrt();
        (9.519_259_302 + r, -u / r)
    }
}

/// The S1002 wheel with nominal rolling radius `nominal_radius_m`. The profile is sampled from
/// s = −68 mm (flange back, beyond which it turns vertical and never meets the rail head) to
/// +60 mm; the flange back face is at s = −70 mm.
pub fn s1002(nominal_radius_m: f64) -> WheelProfile {
    let curve = ProfileCurve::from_fn(
        |s_m| {
            let (f, d) = s1002_offset_mm(1e3 * s_m);
            (1e-3 * f, d)
        },
        -0.068,
        0.060,
        PROFILE_STEP_M,
    );
    WheelProfile::new("S1002", curve, nominal_radius_m, -0.070)
        .expect("S1002 parameters are valid")
        .with_zone_boundaries(vec![-0.035])
}
