//! The 60E1 (UIC60) rail head (EN 13674-1): R300 crown, R80 and R13 arcs, 1:20 flanks
//! (docs/wheel-rail.md#profiles, after `rohrbecka/EN13674`).

use super::{PROFILE_STEP_M, ProfileCurve, RailProfile};

/// Crown radius, half-width of the R300 part, second radius, half-width of the R80 part,
/// corner radius (mm).
const R1: f64 = 300.0;
const W1: f64 = 20.456 / 2.0;
const R2: f64 = 80.0;
const W2: f64 = 52.053 / 2.0;
const R3: f64 = 13.0;
/// Flank slope dz/dy (1:20 from vertical).
const FLANK: f64 = 20.0;
/// Depth down to which the flank is described (mm below the crown).
const DEPTH: f64 = 40.0;

/// An arc of the head: centre (y, z) and the y where it ends (mm).
type Arc = (f64, f64, f64);

/// Arc geometry: the three arcs, and the flank start (y, z), mm.
fn head_geometry() -> ([Arc; 3], (f64, f64)) {
    // R300 centred below the crown
    let c1 = (0.0, -R1);
    let p1 = (W1, c1.1 + (R1 * R1 - W1 * W1).sqrt());
    // R80 tangent at p1: centre on the normal through p1
    let n1 = ((p1.0 - c1.0) / R1, (p1.1 - c1.1) / R1);
    let c2 = (p1.0 - R2 * n1.0, p1.1 - R2 * n1.1);
    let p2 = (W2, c2.1 + (R2 * R2 - (W2 - c2.0).powi(2)).sqrt());
    let n2 = ((p2.0 - c2.0) / R2, (p2.1 - c2.1) / R2);
    let c3 = (p2.0 - R3 * n2.0, p2.1 - R3 * n2.1);
    // flank tangent where the outward normal is (20, 1)/√401
    let norm = (FLANK * FLANK + 1.0).sqrt();
    let p3 = (c3.0 + R3 * FLANK / norm, c3.1 + R3 / norm);
    ([(c1.0, c1.1, W1), (c2.0, c2.1, W2), (c3.0, c3.1, p3.0)], p3)
}

/// Head height ζ (mm, 0 at the crown) and dζ/dη of the upright 60E1 at the lateral coordinate
/// η (mm from the rail axis); symmetric.
pub fn rail_60e1_height_mm(eta: f64) -> (f64, f64) {
    let (arcs, p3) = head_geometry();
    let a = eta.abs();
    let sign = if eta < 0.0 { -1.0 } else { 1.0 };
    let radii = [R1, R2, R3];
    for (k, (cy, cz, end)) in arcs.iter().enumerate() {
        if a <= *end {
            let u = a - cy;
            let r = (radii[k] * radii[k] - u * u).sqrt();
            return (cz + r, -sign * u / r);
        }
    }
    (p3.1 - FLANK * (a - p3.0), -sign * FLANK)
}

/// The upright 60E1 head from the crown down to 40 mm below it (the inclination is applied
/// when the rail is placed in the track).
pub fn rail_60e1() -> RailProfile {
    let (_, p3) = head_geometry();
    let half = p3.0 + (p3.1 + DEPTH) / FLANK;
    let curve = ProfileCurve::from_fn(
        |eta_m| {
            let (z, d) = rail_60e1_height_mm(1e3 * eta_m);
            (1e-3 * z, d)
        },
        -1e-3 * half,
        1e-3 * half,
        PROFILE_STEP_M,
    );
    RailProfile::new("60E1", curve)
}
