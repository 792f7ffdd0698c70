//! Horizontal alignment and cant: curvature and cant height piecewise linear in `s` between
//! design points (a straight or arc has constant curvature, a clothoid transition has curvature
//! linear in `s`; the cant ramps linearly along the transitions).

use super::TrackFrame;
use crate::TrackError;

/// One design point: the curvature and the cant height reached at abscissa `s_m`; both vary
/// linearly to the next design point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignPoint {
    /// Abscissa (m).
    pub s_m: f64,
    /// Signed curvature (1/m), positive for a curve to the left.
    pub curvature_per_m: f64,
    /// Signed cant height (m): positive raises the right rail (the outer rail of a left curve).
    pub cant_m: f64,
}

/// Gauss–Legendre 5-point nodes on [−1, 1].
const GL5_X: [f64; 5] = [
    -0.906_179_845_938_664,
    -0.538_469_310_105_683,
    0.0,
    0.538_469_310_105_683,
    0.906_179_845_938_664,
];
/// Gauss–Legendre 5-point weights.
const GL5_W: [f64; 5] = [
    0.236_926_885_056_189,
    0.478_628_670_499_366,
    0.568_888_888_888_889,
    0.478_628_670_499_366,
    0.236_926_885_056_189,
];

/// Spacing of the stored centre-line positions (m).
const GRID_STEP_M: f64 = 1.0;

/// The design alignment of a track over `[0, length]`, extended beyond both ends with the end
/// curvature and cant held constant.
#[derive(Clone, Debug)]
pub struct Alignment {
    length_m: f64,
    cant_base_m: f64,
    s: Vec<f64>,
    curvature: Vec<f64>,
    cant: Vec<f64>,
    heading: Vec<f64>,
    grid_step_m: f64,
    grid_xy: Vec<[f64; 2]>,
}

impl Alignment {
    /// A straight track along world x.
    pub fn straight(length_m: f64) -> Self {
        Self::from_design_points(
            &[
                DesignPoint {
                    s_m: 0.0,
                    curvature_per_m: 0.0,
                    cant_m: 0.0,
                },
                DesignPoint {
                    s_m: length_m,
                    curvature_per_m: 0.0,
                    cant_m: 0.0,
                },
            ],
            1.5,
        )
        .expect("a straight alignment is always valid")
    }

    /// Builds the alignment from design points sorted by abscissa, the first at s = 0.
    /// `cant_base_m` is the lateral distance over which the cant height is measured (1.5 m for
    /// standard gauge: distance of the rail-head centres).
    pub fn from_design_points(
        points: &[DesignPoint],
        cant_base_m: f64,
    ) -> Result<Self, TrackError> {
        if points.len() < 2 {
            return Err(TrackError::invalid(
                "design_points",
                points.len(),
                "an alignment needs at least two design points",
                "≥ 2 points",
            ));
        }
        if !(cant_base_m.is_finite() && cant_base_m > 0.5 && cant_base_m < 3.0) {
            return Err(TrackError::invalid(
                "cant_base_m",
                cant_base_m,
                "not a plausible rail-head centre distance",
                "0.5 … 3.0 m",
            ));
        }
        if points[0].s_m != 0.0 {
            return Err(TrackError::invalid(
                "design_points[0].s_m",
                points[0].s_m,
                "the first design point must be at the track start",
                "0 m",
            ));
        }
        for (i, w) in points.windows(2).enumerate() {
            if w[1].s_m.partial_cmp(&w[0].s_m).is_none_or(|o| o.is_lt()) || !w[1].s_m.is_finite() {
                return Err(TrackError::invalid(
                    format!("design_points[{}].s_m", i + 1),
                    w[1].s_m,
                    "design points must be non-decreasing in s",
                    format!("≥ {} m", w[0].s_m),
                ));
            }
        }
        for (i, p) in points.iter().enumerate() {
            if !p.curvature_per_m.is_finite() || p.curvature_per_m.abs() > 0.2 {
                return Err(TrackError::invalid(
                    format!("design_points[{i}].curvature_per_m"),
                    p.curvature_per_m,
                    "curvature out of range",
                    "|κ| ≤ 0.2 1/m (radius ≥ 5 m)",
                ));
            }
            if !p.cant_m.is_finite() || p.cant_m.abs() >= 0.5 * cant_base_m {
                return Err(TrackError::invalid(
                    format!("design_points[{i}].cant_m"),
                    p.cant_m,
                    "cant height out of range",
                    format!("|cant| < {} m", 0.5 * cant_base_m),
                ));
            }
        }
        let s: Vec<f64> = points.iter().map(|p| p.s_m).collect();
        let curvature: Vec<f64> = points.iter().map(|p| p.curvature_per_m).collect();
        let cant: Vec<f64> = points.iter().map(|p| p.cant_m).collect();
        let mut heading = vec![0.0; s.len()];
        for i in 1..s.len() {
            let ds = s[i] - s[i - 1];
            heading[i] = heading[i - 1] + 0.5 * (curvature[i - 1] + curvature[i]) * ds;
        }
        let length_m = *s.last().unwrap();
        let n = (length_m / GRID_STEP_M).ceil().max(1.0) as usize;
        let grid_step_m = length_m / n as f64;
        let mut a = Alignment {
            length_m,
            cant_base_m,
            s,
            curvature,
            cant,
            heading,
            grid_step_m,
            grid_xy: Vec::with_capacity(n + 1),
        };
        let mut xy = [0.0, 0.0];
        a.grid_xy.push(xy);
        for j in 0..n {
            let d = a.integrate_tangent(j as f64 * grid_step_m, (j + 1) as f64 * grid_step_m);
            xy = [xy[0] + d[0], xy[1] + d[1]];
            a.grid_xy.push(xy);
        }
        Ok(a)
    }

    /// Track length (m).
    pub fn length_m(&self) -> f64 {
        self.length_m
    }

    /// Rail-head centre distance over which the cant height is measured (m).
    pub fn cant_base_m(&self) -> f64 {
        self.cant_base_m
    }

    /// Index i of the design interval [s_i, s_{i+1}] holding `s` (clamped to the ends).
    fn interval(&self, s: f64) -> usize {
        let k = self.s.partition_point(|&x| x <= s);
        k.saturating_sub(1).min(self.s.len() - 2)
    }

    /// Curvature κ(s) (1/m) and dκ/ds (1/m²).
    pub fn curvature(&self, s: f64) -> (f64, f64) {
        if s <= 0.0 {
            return (self.curvature[0], 0.0);
        }
        if s >= self.length_m {
            return (*self.curvature.last().unwrap(), 0.0);
        }
        let i = self.interval(s);
        let ds = self.s[i + 1] - self.s[i];
        let rate = (self.curvature[i + 1] - self.curvature[i]) / ds;
        (self.curvature[i] + rate * (s - self.s[i]), rate)
    }

    /// Signed cant height u(s) (m, positive raises the right rail) and du/ds.
    pub fn cant_height(&self, s: f64) -> (f64, f64) {
        if s <= 0.0 {
            return (self.cant[0], 0.0);
        }
        if s >= self.length_m {
            return (*self.cant.last().unwrap(), 0.0);
        }
        let i = self.interval(s);
        let ds = self.s[i + 1] - self.s[i];
        let rate = (self.cant[i + 1] - self.cant[i]) / ds;
        (self.cant[i] + rate * (s - self.s[i]), rate)
    }

    /// Heading ψ(s) (rad): the exact integral of the piecewise-linear curvature.
    pub fn heading(&self, s: f64) -> f64 {
        if s <= 0.0 {
            return self.heading[0] + self.curvature[0] * s;
        }
        if s >= self.length_m {
            let n = self.s.len() - 1;
            return self.heading[n] + self.curvature[n] * (s - self.length_m);
        }
        let i = self.interval(s);
        let ds = self.s[i + 1] - self.s[i];
        let x = s - self.s[i];
        let rate = (self.curvature[i + 1] - self.curvature[i]) / ds;
        self.heading[i] + self.curvature[i] * x + 0.5 * rate * x * x
    }

    /// ∫ (cos ψ, sin ψ) ds from `a` to `b` (both inside [0, length]), Gauss–Legendre on each
    /// smooth piece, in closed form on straight pieces.
    fn integrate_tangent(&self, a: f64, b: f64) -> [f64; 2] {
        let mut acc = [0.0, 0.0];
        let mut lo = a;
        while lo < b {
            // next design point strictly after lo bounds the smooth piece
            let k = self.s.partition_point(|&x| x <= lo);
            let hi = if k < self.s.len() {
                self.s[k].min(b)
            } else {
                b
            };
            let hi = hi.min(lo + GRID_STEP_M);
            if k >= 1
                && k < self.s.len()
                && self.curvature[k - 1] == 0.0
                && self.curvature[k] == 0.0
            {
                // straight piece: the heading is constant, the integral exact in closed form
                let (sn, cs) = self.heading[k - 1].sin_cos();
                acc[0] += (hi - lo) * cs;
                acc[1] += (hi - lo) * sn;
                lo = hi;
                continue;
            }
            let half = 0.5 * (hi - lo);
            let mid = 0.5 * (hi + lo);
            for (x, w) in GL5_X.iter().zip(GL5_W.iter()) {
                let (sn, cs) = self.heading(mid + half * x).sin_cos();
                acc[0] += w * half * cs;
                acc[1] += w * half * sn;
            }
            lo = hi;
        }
        acc
    }

    /// Centre-line position (x, y) in the world plane (m).
    pub fn position(&self, s: f64) -> [f64; 2] {
        if s < 0.0 {
            return arc_advance(self.grid_xy[0], self.heading[0], self.curvature[0], s);
        }
        if s > self.length_m {
            let n = self.s.len() - 1;
            return arc_advance(
                *self.grid_xy.last().unwrap(),
                self.heading[n],
                self.curvature[n],
                s - self.length_m,
            );
        }
        let j = ((s / self.grid_step_m) as usize).min(self.grid_xy.len() - 2);
        let s0 = j as f64 * self.grid_step_m;
        let d = self.integrate_tangent(s0, s);
        [self.grid_xy[j][0] + d[0], self.grid_xy[j][1] + d[1]]
    }

    /// Cant angle φ(s) = −asin(u/b) (rad) with its first and second derivatives in s.
    pub fn cant_angle(&self, s: f64) -> (f64, f64, f64) {
        let (u, du) = self.cant_height(s);
        let w = u / self.cant_base_m;
        let dw = du / self.cant_base_m;
        let c2 = 1.0 - w * w;
        let c = c2.sqrt();
        (-w.asin(), -dw / c, -dw * dw * w / (c2 * c))
    }

    /// The track frame at `s`.
    pub fn frame(&self, s: f64) -> TrackFrame {
        let xy = self.position(s);
        let (k, dk) = self.curvature(s);
        let (phi, dphi, ddphi) = self.cant_angle(s);
        TrackFrame {
            s_m: s,
            position_m: [xy[0], xy[1], 0.0],
            heading_rad: self.heading(s),
            cant_angle_rad: phi,
            curvature_per_m: k,
            curvature_rate_per_m2: dk,
            cant_angle_rate_per_m: dphi,
            cant_angle_rate2_per_m2: ddphi,
        }
    }
}

/// Advances a point at heading ψ0 along an arc of constant curvature κ by `ds` (may be negative).
fn arc_advance(p0: [f64; 2], psi0: f64, kappa: f64, ds: f64) -> [f64; 2] {
    let dpsi = kappa * ds;
    if dpsi.abs() < 1e-6 {
        // second-order series of the arc
        let (s0, c0) = psi0.sin_cos();
        return [
            p0[0] + ds * c0 - 0.5 * ds * dpsi * s0,
            p0[1] + ds * s0 + 0.5 * ds * dpsi * c0,
        ];
    }
    let psi1 = psi0 + dpsi;
    [
        p0[0] + (psi1.sin() - psi0.sin()) / kappa,
        p0[1] - (psi1.cos() - psi0.cos()) / kappa,
    ]
}
