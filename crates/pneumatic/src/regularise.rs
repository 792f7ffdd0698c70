//! Smooth replacements for the kinks of flow laws (√Δp at zero flow, upwind switches),
//! each with its derivative, after `Modelica.Fluid.Utilities` (`regRoot` and its kin).

/// Whether `x` is a number greater than zero (false for NaN).
pub fn is_positive(x: f64) -> bool {
    x > 0.0
}

/// Anti-symmetric square root with a finite slope at the origin:
/// `x / (x² + δ²)^¼` → `sign(x)·√|x|` for |x| ≫ δ. Returns (value, d value / dx).
pub fn reg_root(x: f64, delta: f64) -> (f64, f64) {
    let s = x * x + delta * delta;
    let q = s.powf(0.25);
    let v = x / q;
    // d/dx [x s^-1/4] = s^-1/4 − x·(1/4)s^-5/4·2x = s^-1/4 (1 − x²/(2s))
    (v, (1.0 - 0.5 * x * x / s) / q)
}

/// C¹ step from 0 (x ≤ −1) to 1 (x ≥ 1): ½ + ¾x − ¼x³ on [−1, 1].
pub fn smooth_step(x: f64) -> f64 {
    if x <= -1.0 {
        0.0
    } else if x >= 1.0 {
        1.0
    } else {
        0.5 + 0.75 * x - 0.25 * x * x * x
    }
}

/// C¹ ramp from 0 (x ≤ 0) to 1 (x ≥ 1): 3x² − 2x³ on [0, 1].
pub fn smooth_ramp(x: f64) -> f64 {
    if x <= 0.0 {
        0.0
    } else if x >= 1.0 {
        1.0
    } else {
        x * x * (3.0 - 2.0 * x)
    }
}

/// Regularised upwind weight of the "a" side for a flow `q` (positive from a to b):
/// ½(1 + tanh(q/q_small)), smooth, exponentially close to 1 (0) for q ≫ q_small (q ≪ −q_small).
pub fn upwind_weight(q: f64, q_small: f64) -> f64 {
    0.5 * (1.0 + (q / q_small).tanh())
}

/// Smooth q|q| for turbulent losses: q √(q² + q_small²), which differs from q|q| by less than
/// q_small²/2 and has a continuous second derivative at q = 0 (unlike q|q|), so a step-size
/// controller does not see a kink at every flow reversal.
pub fn smooth_square(q: f64, q_small: f64) -> f64 {
    q * (q * q + q_small * q_small).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reg_root_limits_and_derivative() {
        let d = 1.0;
        for &x in &[-1e4, -3.0, -0.1, 0.0, 0.2, 5.0, 1e6] {
            let (v, dv) = reg_root(x, d);
            let h = 1e-6 * (1.0 + x.abs());
            let fd = (reg_root(x + h, d).0 - reg_root(x - h, d).0) / (2.0 * h);
            assert!((dv - fd).abs() < 1e-6 * (1.0 + dv.abs()), "x={x}");
            if x.abs() > 1e3 {
                let exact = x.signum() * x.abs().sqrt();
                assert!((v / exact - 1.0).abs() < 1e-6);
            }
        }
        assert_eq!(reg_root(0.0, d).1, 1.0);
    }

    #[test]
    fn steps_are_c1() {
        {
            let f = smooth_step;
            assert_eq!(f(-1.0), 0.0);
            assert_eq!(f(1.0), 1.0);
            assert!((f(0.0) - 0.5).abs() < 1e-15);
            let h = 1e-7;
            assert!(((f(1.0) - f(1.0 - h)) / h).abs() < 1e-5);
            assert!(((f(-1.0 + h) - f(-1.0)) / h).abs() < 1e-5);
        }
        assert_eq!(smooth_ramp(0.0), 0.0);
        assert_eq!(smooth_ramp(1.0), 1.0);
        assert!((upwind_weight(0.0, 1e-6) - 0.5).abs() < 1e-15);
        assert!(upwind_weight(1e-4, 1e-6) == 1.0 && upwind_weight(-1e-4, 1e-6) == 0.0);
        let (q, qs) = (0.05, 1e-4);
        assert!((smooth_square(q, qs) - q * q).abs() <= 0.5 * qs * qs);
        assert!((smooth_square(-q, qs) + q * q).abs() <= 0.5 * qs * qs);
    }
}
