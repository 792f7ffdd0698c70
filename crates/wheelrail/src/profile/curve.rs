//! A profile as a sampled graph z(y) with cubic Hermite interpolation.

/// z(y) on [y_min, y_max], stored as values and slopes on a uniform grid.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfileCurve {
    y0: f64,
    step: f64,
    z: Vec<f64>,
    dz: Vec<f64>,
}

impl ProfileCurve {
    /// Samples `f(y) = (z, dz/dy)` on [y_min, y_max] with at most `step` spacing.
    pub fn from_fn(f: impl Fn(f64) -> (f64, f64), y_min: f64, y_max: f64, step: f64) -> Self {
        let n = ((y_max - y_min) / step).ceil().max(1.0) as usize;
        let h = (y_max - y_min) / n as f64;
        let mut z = Vec::with_capacity(n + 1);
        let mut dz = Vec::with_capacity(n + 1);
        for j in 0..=n {
            let (v, d) = f(y_min + j as f64 * h);
            z.push(v);
            dz.push(d);
        }
        Self {
            y0: y_min,
            step: h,
            z,
            dz,
        }
    }

    /// Lower end of the domain (m).
    pub fn y_min(&self) -> f64 {
        self.y0
    }

    /// Upper end of the domain (m).
    pub fn y_max(&self) -> f64 {
        self.y0 + self.step * (self.z.len() - 1) as f64
    }

    /// Grid step (m).
    pub fn step(&self) -> f64 {
        self.step
    }

    /// z, dz/dy and d²z/dy² at `y`, or None outside the domain.
    #[inline]
    pub fn eval(&self, y: f64) -> Option<(f64, f64, f64)> {
        let x = (y - self.y0) / self.step;
        if !(x >= 0.0 && x <= (self.z.len() - 1) as f64) {
            return None;
        }
        let j = (x as usize).min(self.z.len() - 2);
        let t = x - j as f64;
        let h = self.step;
        let (v0, m0, v1, m1) = (self.z[j], self.dz[j], self.z[j + 1], self.dz[j + 1]);
        let t2 = t * t;
        let t3 = t2 * t;
        let value = (2.0 * t3 - 3.0 * t2 + 1.0) * v0
            + (t3 - 2.0 * t2 + t) * h * m0
            + (-2.0 * t3 + 3.0 * t2) * v1
            + (t3 - t2) * h * m1;
        let d1 = (6.0 * t2 - 6.0 * t) / h * (v0 - v1)
            + (3.0 * t2 - 4.0 * t + 1.0) * m0
            + (3.0 * t2 - 2.0 * t) * m1;
        let d2 = (12.0 * t - 6.0) / (h * h) * (v0 - v1)
            + (6.0 * t - 4.0) / h * m0
            + (6.0 * t - 2.0) / h * m1;
        Some((value, d1, d2))
    }

    /// z and dz/dy at `y`, or None outside the domain.
    #[inline]
    pub fn value_slope(&self, y: f64) -> Option<(f64, f64)> {
        self.eval(y).map(|(v, d, _)| (v, d))
    }

    /// Curvature d²z/dy² averaged over ±`half_window` (m) by a central difference of slopes:
    /// robust to the slight slope and value mismatches at the joins of analytic sections and to
    /// measurement noise (docs/wheel-rail.md#profiles: the analytic sections join to 1e-4 mm
    /// only).
    pub fn smoothed_second_derivative(&self, y: f64, half_window: f64) -> f64 {
        let lo = (y - half_window).max(self.y_min());
        let hi = (y + half_window).min(self.y_max());
        if hi <= lo {
            return 0.0;
        }
        let a = self.value_slope(lo).map_or(0.0, |v| v.1);
        let b = self.value_slope(hi).map_or(0.0, |v| v.1);
        (b - a) / (hi - lo)
    }

    /// Maximum of z over the domain and its location (sampled, then refined on the grid).
    pub fn max(&self) -> (f64, f64) {
        let (j, _) = self
            .z
            .iter()
            .enumerate()
            .fold(
                (0, f64::NEG_INFINITY),
                |acc, (i, &v)| if v > acc.1 { (i, v) } else { acc },
            );
        // refine: slope zero inside the neighbouring cells
        let mut best = (self.y0 + j as f64 * self.step, self.z[j]);
        let lo = j.saturating_sub(1);
        let hi = (j + 1).min(self.z.len() - 1);
        for k in lo..hi {
            let (m0, m1) = (self.dz[k], self.dz[k + 1]);
            if m0 >= 0.0 && m1 <= 0.0 && m0 != m1 {
                let mut a = self.y0 + k as f64 * self.step;
                let mut b = a + self.step;
                for _ in 0..60 {
                    let c = 0.5 * (a + b);
                    if self.eval(c).unwrap().1 > 0.0 {
                        a = c;
                    } else {
                        b = c;
                    }
                }
                let y = 0.5 * (a + b);
                let v = self.eval(y).unwrap().0;
                if v > best.1 {
                    best = (y, v);
                }
            }
        }
        best
    }
}
