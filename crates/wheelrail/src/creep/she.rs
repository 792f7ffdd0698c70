//! Shen–Hedrick–Elkins (1983), as in DYTSI `WheelSetComponent.cpp::SHE` and OpenVSD
//! `SHE_Creepforce` (docs/wheel-rail.md#creep-laws): F_R = |(F_x, F_y)| of linear theory,
//! u = F_R/(μN), F'_R = μN (u − u²/3 + u³/27) for u < 3, μN beyond; F_x, F_y scaled by F'_R/F_R.

use super::{CreepForces, CreepInput, linear::kalker_linear};

pub(crate) fn she(i: &CreepInput, scale_spin_moment: bool) -> CreepForces {
    let lin = kalker_linear(i);
    let fr = (lin.fx_n * lin.fx_n + lin.fy_n * lin.fy_n).sqrt();
    let limit = i.friction * i.normal_force_n;
    if fr <= 0.0 || limit <= 0.0 {
        return CreepForces {
            mz_nm: if scale_spin_moment && limit <= 0.0 {
                0.0
            } else {
                lin.mz_nm
            },
            ..CreepForces::default()
        };
    }
    let u = fr / limit;
    let fr_sat = if u < 3.0 {
        limit * (u - u * u / 3.0 + u * u * u / 27.0)
    } else {
        limit
    };
    let eps = fr_sat / fr;
    CreepForces {
        fx_n: eps * lin.fx_n,
        fy_n: eps * lin.fy_n,
        mz_nm: if scale_spin_moment {
            eps * lin.mz_nm
        } else {
            lin.mz_nm
        },
    }
}
