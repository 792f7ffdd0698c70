//! Kalker's simplified theory, FASTSIM (Kalker 1982, VSD 11:1–13), with the three
//! flexibilities of CONTACT `m_hertz.f90::simpflex` so that the small-creep limit is Kalker's
//! linear theory (docs/wheel-rail.md#creep-laws): L1 = 8a/(3 C11 G), L2 = 8a/(3 C22 G),
//! L3 = π a²/(4 C23 G √(ab)).
//!
//! The ellipse is cut into `ny` strips in y, each strip into `nx` elements over its chord.
//! Material enters at the leading edge x = a(y) traction-free and moves rearwards; in adhesion
//! the traction on the wheel changes by −∫ w dx with the rigid slip w = (ξ/L1 − φ y/L3,
//! η/L2 + φ x/L3) (exact increments between element centres); where |p| exceeds μ p_n the
//! element slips and p is scaled to the bound.

use super::{CreepForces, CreepInput};
use crate::WheelRailError;
use std::f64::consts::PI;

/// Normal pressure used as the traction bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TractionBound {
    /// Hertz (elliptical) pressure 3N/(2πab) √(1 − x²/a² − y²/b²): advised by CONTACT.
    Elliptic,
    /// FASTSIM's consistent parabolic pressure 2N/(πab) (1 − x²/a² − y²/b²).
    Parabolic,
}

/// FASTSIM with its discretisation.
#[derive(Clone, Debug)]
pub struct Fastsim {
    nx: usize,
    ny: usize,
    bound: TractionBound,
    /// Σ f(x̂, ŷ) ΔÂ of the pressure shape over the discretised unit ellipse, so that the
    /// discrete normal pressure sums exactly to N.
    shape_integral: f64,
    /// Pressure shape f at every element centre of the unit ellipse, element-major (nx × ny:
    /// the ny strips' values of element n are contiguous, as the march reads them).
    shape_at: Vec<f64>,
}

impl Fastsim {
    /// `nx` × `ny` elements (each 2 … 200).
    pub fn new(nx: usize, ny: usize, bound: TractionBound) -> Result<Self, WheelRailError> {
        for (name, n) in [("nx", nx), ("ny", ny)] {
            if !(2..=200).contains(&n) {
                return Err(WheelRailError::invalid(
                    "FASTSIM",
                    name,
                    n,
                    "element count out of range",
                    "2 … 200",
                ));
            }
        }
        let mut shape_integral = 0.0;
        let mut shape_at = vec![0.0; nx * ny];
        let dy = 2.0 / ny as f64;
        for j in 0..ny {
            let y = -1.0 + (j as f64 + 0.5) * dy;
            let ay = (1.0 - y * y).max(0.0).sqrt();
            let dx = 2.0 * ay / nx as f64;
            for n in 0..nx {
                let x = ay - (n as f64 + 0.5) * dx;
                let f = Self::shape(bound, 1.0 - x * x - y * y);
                shape_integral += f * dx * dy;
                shape_at[n * ny + j] = f;
            }
        }
        Ok(Self {
            nx,
            ny,
            bound,
            shape_integral,
            shape_at,
        })
    }

    /// Pressure shape f(1 − x̂² − ŷ²).
    #[inline]
    fn shape(bound: TractionBound, r2: f64) -> f64 {
        match bound {
            TractionBound::Elliptic => r2.max(0.0).sqrt(),
            TractionBound::Parabolic => r2.max(0.0),
        }
    }

    /// Elements along the rolling direction and across it.
    pub fn grid(&self) -> (usize, usize) {
        (self.nx, self.ny)
    }

    /// The traction bound.
    pub fn bound(&self) -> TractionBound {
        self.bound
    }

    /// Forces on the wheel. Does not allocate.
    pub fn forces(&self, i: &CreepInput) -> CreepForces {
        // the per-strip lanes live on the stack, sized for the grid: a 10-strip grid zeroes
        // 10 × 16 values per call instead of 10 × 200 (same arithmetic, same result)
        match self.ny {
            0..=16 => self.forces_in::<16>(i),
            17..=64 => self.forces_in::<64>(i),
            _ => self.forces_in::<200>(i),
        }
    }

    /// [`Fastsim::forces`] with lanes of length `MAX` ≥ `ny`.
    fn forces_in<const MAX: usize>(&self, i: &CreepInput) -> CreepForces {
        let (a, b) = (i.a_m, i.b_m);
        let g = i.shear_modulus_pa;
        let k = &i.kalker;
        let l1 = 8.0 * a / (3.0 * k.c11 * g);
        let l2 = 8.0 * a / (3.0 * k.c22 * g);
        let l3 = PI * a * a / (4.0 * k.c23 * g * (a * b).sqrt());
        let (kx, ky, kp) = (i.xi / l1, i.eta / l2, i.spin_per_m / l3);
        let mu = i.friction;
        // 3N/(2πab) (elliptic) or 2N/(πab) (parabolic), normalised on the discrete grid
        let p_scale = i.normal_force_n / (a * b * self.shape_integral);
        let dy = 2.0 * b / self.ny as f64;
        let mu_p = mu * p_scale;
        // all strips march from their leading edge together: independent lanes (one per strip)
        // that the compiler can pipeline and vectorise; the slip test is branch-free
        // (scale = √min(1, (μp_n)²/|p|²))
        let ny = self.ny;
        let nx = self.nx;
        let mut dx = [0.0; MAX];
        let mut x_prev = [0.0; MAX];
        let mut wx = [0.0; MAX];
        let mut yv = [0.0; MAX];
        let mut ay = [0.0; MAX];
        for j in 0..ny {
            let y = -b + (j as f64 + 0.5) * dy;
            ay[j] = a * (1.0 - (y / b) * (y / b)).max(0.0).sqrt();
            dx[j] = 2.0 * ay[j] / nx as f64;
            x_prev[j] = ay[j];
            wx[j] = kx - kp * y;
            yv[j] = y;
        }
        let mut px = [0.0; MAX];
        let mut py = [0.0; MAX];
        let mut sx = [0.0; MAX];
        let mut sy = [0.0; MAX];
        let mut sm = [0.0; MAX];
        {
            // lanes cut to the ny strips: every index below is in bounds by construction, so
            // the strip loop has no bounds checks and vectorises
            let (ay, dxs, wx, yv) = (&ay[..ny], &dx[..ny], &wx[..ny], &yv[..ny]);
            let x_prev = &mut x_prev[..ny];
            let (px, py) = (&mut px[..ny], &mut py[..ny]);
            let (sx, sy, sm) = (&mut sx[..ny], &mut sy[..ny], &mut sm[..ny]);
            for (n, shape) in self.shape_at.chunks_exact(ny).take(nx).enumerate() {
                let c = n as f64 + 0.5;
                for j in 0..ny {
                    let x = ay[j] - c * dxs[j];
                    // adhesion increments from the previous centre (leading edge for n = 0)
                    let step = x_prev[j] - x;
                    let mut pxj = px[j] - wx[j] * step;
                    let mut pyj = py[j] - (ky * step + 0.5 * kp * step * (x_prev[j] + x));
                    x_prev[j] = x;
                    let limit = mu_p * shape[j];
                    let mag2 = pxj * pxj + pyj * pyj;
                    let scale = ((limit * limit) / mag2.max(1e-300)).min(1.0).sqrt();
                    pxj *= scale;
                    pyj *= scale;
                    px[j] = pxj;
                    py[j] = pyj;
                    sx[j] += pxj;
                    sy[j] += pyj;
                    sm[j] += x * pyj - yv[j] * pxj;
                }
            }
        }
        let mut f = CreepForces::default();
        for j in 0..ny {
            let da = dx[j] * dy;
            f.fx_n += sx[j] * da;
            f.fy_n += sy[j] * da;
            f.mz_nm += sm[j] * da;
        }
        f
    }
}
