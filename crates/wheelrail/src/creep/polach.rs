//! Polach's method (Polach 1999/2000, "A fast wheel-rail forces calculation computer code",
//! VSD 33 Suppl.), as in OpenVSD `Polach_Creepforce` (docs/wheel-rail.md#creep-laws).
//!
//! s_yC = η + φ a if |η + φ a| > |η| else η; s_C = |(ξ, s_yC)|, s = |(ξ, η)|;
//! c_jj = |(C11 ξ/s, C22 η/s)|; ε = π G a b c_jj s_C/(4 Q μ);
//! F = (2Qμ/π)[ε/(1+ε²) + arctan ε]; spin: K_S = 1 + 6.3(1 − e^{−a/b}),
//! ε_M = (8/3)(G b √(ab)/(Qμ)) C23 s_yC/K_S, δ = (ε_M² − 1)/(ε_M² + 1),
//! K_M = |ε_M|(δ³/3 − δ²/2 + 1/6) − (1/3)√((1 − δ²)³), F_yS = −(9/16) a μ Q K_M K_S.
//! In Polach's convention the forces point along the creepages, F_x = F ξ/s_C and
//! F_y = F η/s_C + F_yS φ/s_C; here they are returned on the wheel (opposite sign). Polach gives
//! no spin moment: the linear-theory M_z is scaled by F/(G a b c_jj s_C).

use super::{CreepForces, CreepInput, linear::kalker_linear};
use std::f64::consts::PI;

pub(crate) fn polach(i: &CreepInput) -> CreepForces {
    let (a, b) = (i.a_m, i.b_m);
    let q = i.normal_force_n;
    let f = i.friction;
    let g = i.shear_modulus_pa;
    let k = &i.kalker;
    let (sx, sy, psi) = (i.xi, i.eta, i.spin_per_m);
    let shifted = sy + psi * a;
    let syc = if shifted.abs() > sy.abs() {
        shifted
    } else {
        sy
    };
    let sc = (sx * sx + syc * syc).sqrt();
    if sc <= 0.0 || q * f <= 0.0 {
        return CreepForces::default();
    }
    let s = (sx * sx + sy * sy).sqrt();
    let cjj = if s > 0.0 {
        ((k.c11 * sx).powi(2) + (k.c22 * sy).powi(2)).sqrt() / s
    } else {
        k.c22
    };
    let eps = PI * g * a * b * cjj * sc / (4.0 * q * f);
    let force = 2.0 * q * f / PI * (eps / (1.0 + eps * eps) + eps.atan());
    let ks = 1.0 + 6.3 * (1.0 - (-a / b).exp());
    let em = 8.0 / 3.0 * (g * b * (a * b).sqrt() / (q * f)) * k.c23 * syc / ks;
    let d = (em * em - 1.0) / (em * em + 1.0);
    let km = em.abs() * (d * d * d / 3.0 - d * d / 2.0 + 1.0 / 6.0)
        - ((1.0 - d * d).max(0.0).powi(3)).sqrt() / 3.0;
    let fys = -9.0 / 16.0 * a * f * q * km * ks;
    let linear_force = g * a * b * cjj * sc;
    let saturation = if linear_force > 0.0 {
        force / linear_force
    } else {
        1.0
    };
    CreepForces {
        fx_n: -force * sx / sc,
        fy_n: -(force * sy / sc + fys * psi / sc),
        mz_nm: saturation * kalker_linear(i).mz_nm,
    }
}
