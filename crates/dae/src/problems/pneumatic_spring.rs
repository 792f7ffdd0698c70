//! A mass on a pneumatic spring fed through a valve, as an index-1 DAE
//! (docs/numerics.md#pneumatic-spring-benchmark):
//! x' = v, m v' = A (p − p0) − k x − c v, p' = β (w − A v), 0 = w − k_v (p_s − p), with a
//! bumpstop contact event at x = 0.15 m. The reduced system is linear, so the contact time
//! is known exactly: t* = 0.083092986650945 s (augmented matrix exponential + Brent's method).

use crate::{Dae, EvalError, Pattern, PatternBuilder, VarKind};

/// Mass (kg).
const M: f64 = 10.0;
/// Spring stiffness (N/m).
const K: f64 = 1.0e3;
/// Damping (N·s/m).
const C: f64 = 5.0;
/// Piston area (m²).
const A: f64 = 1.0e-2;
/// Ambient pressure (Pa).
const P0: f64 = 1.0e5;
/// Pressure stiffness of the chamber (Pa per unit of w).
const BETA: f64 = 1.0e4;
/// Valve conductance (1/Pa in the units of w).
const KV: f64 = 1.0e-3;
/// Supply pressure (Pa).
const PS: f64 = 3.0e5;

/// Unknowns (x m, v m/s, p Pa, w); w is algebraic.
pub struct PneumaticSpring {
    kinds: Vec<VarKind>,
    pattern: Pattern,
}

impl Default for PneumaticSpring {
    fn default() -> Self {
        Self::new()
    }
}

impl PneumaticSpring {
    /// Exact bumpstop contact time (s), docs/numerics.md#pneumatic-spring-benchmark.
    pub const CONTACT_TIME: f64 = 0.083092986650945;
    /// Contact height (m).
    pub const CONTACT_X: f64 = 0.15;

    /// The problem.
    pub fn new() -> Self {
        let mut b = PatternBuilder::new(4);
        b.add(0, 1)
            .add_block([1], [0, 2])
            .add_block([2], [1, 3])
            .add(3, 2);
        Self {
            kinds: vec![
                VarKind::Differential,
                VarKind::Differential,
                VarKind::Differential,
                VarKind::Algebraic,
            ],
            pattern: b.build(),
        }
    }

    /// At rest at ambient pressure; w (and y') left inconsistent for `calc_ic` to compute
    /// (w0 = k_v (p_s − p0) = 200).
    pub fn initial_guess() -> (f64, [f64; 4], [f64; 4]) {
        (0.0, [0.0, 0.0, P0, 0.0], [0.0; 4])
    }
}

impl Dae for PneumaticSpring {
    type Workspace = ();
    fn dim(&self) -> usize {
        4
    }
    fn var_kinds(&self) -> &[VarKind] {
        &self.kinds
    }
    fn pattern(&self) -> &Pattern {
        &self.pattern
    }
    fn workspace(&self) {}
    fn residual(
        &self,
        _t: f64,
        y: &[f64],
        yp: &[f64],
        _ws: &mut (),
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        r[0] = yp[0] - y[1];
        r[1] = yp[1] - (A * (y[2] - P0) - K * y[0] - C * y[1]) / M;
        r[2] = yp[2] - BETA * (y[3] - A * y[1]);
        r[3] = y[3] - KV * (PS - y[2]);
        Ok(())
    }
    fn num_roots(&self) -> usize {
        1
    }
    fn roots(&self, _t: f64, y: &[f64], _yp: &[f64], _ws: &mut (), g: &mut [f64]) {
        g[0] = y[0] - Self::CONTACT_X;
    }
}
