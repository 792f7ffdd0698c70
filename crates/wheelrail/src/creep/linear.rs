//! Kalker's linear theory (docs/wheel-rail.md#creep-laws):
//! F_x = −G ab C11 ξ, F_y = −G ab C22 η − G (ab)^{3/2} C23 φ,
//! M_z = G (ab)^{3/2} C23 η − G (ab)² C33 φ.

use super::{CreepForces, CreepInput};

pub(crate) fn kalker_linear(i: &CreepInput) -> CreepForces {
    let ab = i.a_m * i.b_m;
    let g = i.shear_modulus_pa;
    let k = &i.kalker;
    let c = ab.sqrt();
    CreepForces {
        fx_n: -g * ab * k.c11 * i.xi,
        fy_n: -g * ab * k.c22 * i.eta - g * ab * c * k.c23 * i.spin_per_m,
        mz_nm: g * ab * c * k.c23 * i.eta - g * ab * ab * k.c33 * i.spin_per_m,
    }
}
