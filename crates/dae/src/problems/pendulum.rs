//! Planar pendulum (point mass m = 1 kg on a massless rod L = 1 m, g = 9.81 m/s²) in Cartesian
//! coordinates, Gear–Gupta–Leimkuhler stabilised index-2 form (docs/numerics.md#ggl):
//! x' = u − 2xμ, y' = v − 2yμ, u' = −2xλ, v' = −g − 2yλ, 0 = x² + y² − 1, 0 = xu + yv.

use crate::{Dae, EvalError, Pattern, PatternBuilder, VarKind};

/// Gravity (m/s²).
pub const G: f64 = 9.81;

/// GGL pendulum; unknowns (x, y, u, v, λ, μ), λ and μ excluded from the error test.
pub struct PendulumGgl {
    kinds: Vec<VarKind>,
    pattern: Pattern,
}

impl Default for PendulumGgl {
    fn default() -> Self {
        Self::new()
    }
}

impl PendulumGgl {
    /// The problem.
    pub fn new() -> Self {
        let mut b = PatternBuilder::new(6);
        b.add_block([0, 2, 5], [0, 5]);
        b.add_block([1, 3, 5], [1, 5]);
        b.add_block([0, 4, 5], [0]);
        b.add_block([1, 4, 5], [1]);
        b.add_block([2, 3], [4])
            .add_block([0, 1], [5])
            .add_block([5], [2, 3]);
        b.add(0, 2).add(1, 3);
        Self {
            kinds: vec![
                VarKind::Differential,
                VarKind::Differential,
                VarKind::Differential,
                VarKind::Differential,
                VarKind::AlgebraicIndex2,
                VarKind::AlgebraicIndex2,
            ],
            pattern: b.build(),
        }
    }

    /// Consistent state at rest at angle θ0 from the downward vertical: x = sin θ0,
    /// y = −cos θ0, λ = −g y / 2 (from the acceleration-level constraint), μ = 0.
    pub fn initial_state(theta0: f64) -> (f64, [f64; 6], [f64; 6]) {
        let (x, y) = (theta0.sin(), -theta0.cos());
        let lam = -G * y / 2.0;
        (
            0.0,
            [x, y, 0.0, 0.0, lam, 0.0],
            [0.0, 0.0, -2.0 * x * lam, -G - 2.0 * y * lam, 0.0, 0.0],
        )
    }

    /// Period (s) for amplitude θ0: T = 4 √(L/g) K(sin(θ0/2)), K the complete elliptic
    /// integral of the first kind, by the arithmetic–geometric mean K(k) = π / (2 AGM(1, √(1−k²))).
    pub fn period(theta0: f64) -> f64 {
        let k = (theta0 / 2.0).sin();
        let (mut a, mut b) = (1.0f64, (1.0 - k * k).sqrt());
        for _ in 0..40 {
            let (an, bn) = ((a + b) / 2.0, (a * b).sqrt());
            a = an;
            b = bn;
        }
        4.0 * (1.0 / G).sqrt() * std::f64::consts::PI / (2.0 * a)
    }

    /// Energy per unit mass (J/kg): ½(u² + v²) + g y.
    pub fn energy(y: &[f64]) -> f64 {
        0.5 * (y[2] * y[2] + y[3] * y[3]) + G * y[1]
    }
}

impl Dae for PendulumGgl {
    type Workspace = ();
    fn dim(&self) -> usize {
        6
    }
    fn var_kinds(&self) -> &[VarKind] {
        &self.kinds
    }
    fn pattern(&self) -> &Pattern {
        &self.pattern
    }
    fn workspace(&self) {}
    fn constraint_rows(&self) -> &[usize] {
        &[4]
    }
    fn residual(
        &self,
        _t: f64,
        y: &[f64],
        yp: &[f64],
        _ws: &mut (),
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        let (x, yy, u, v, lam, mu) = (y[0], y[1], y[2], y[3], y[4], y[5]);
        r[0] = yp[0] - (u - 2.0 * x * mu);
        r[1] = yp[1] - (v - 2.0 * yy * mu);
        r[2] = yp[2] + 2.0 * x * lam;
        r[3] = yp[3] + G + 2.0 * yy * lam;
        r[4] = x * x + yy * yy - 1.0;
        r[5] = x * u + yy * v;
        Ok(())
    }
}
