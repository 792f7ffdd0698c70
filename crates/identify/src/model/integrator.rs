//! Fixed-step explicit Runge–Kutta integration with a Butcher tableau. The fitted model uses
//! the classical fourth-order method; the data generator uses the Dormand–Prince fifth-order
//! stages with a smaller step, so that tests never fit data made by the identical discrete
//! model (the "inverse crime", docs/identification.md#hidden-effect-tests).

/// An explicit Runge–Kutta tableau.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RkMethod {
    /// Classical RK4.
    Rk4,
    /// Dormand–Prince 5(4), fifth-order solution, fixed step.
    DormandPrince5,
}

struct Tableau {
    c: &'static [f64],
    a: &'static [&'static [f64]],
    b: &'static [f64],
}

const RK4: Tableau = Tableau {
    c: &[0.0, 0.5, 0.5, 1.0],
    a: &[&[], &[0.5], &[0.0, 0.5], &[0.0, 0.0, 1.0]],
    b: &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
};

const DP5: Tableau = Tableau {
    c: &[0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0],
    a: &[
        &[],
        &[0.2],
        &[3.0 / 40.0, 9.0 / 40.0],
        &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
        &[
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
        ],
        &[
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
        ],
    ],
    b: &[
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
};

/// Scratch space of one integrator, sized once.
pub struct RkStepper {
    method: RkMethod,
    k: Vec<Vec<f64>>,
    tmp: Vec<f64>,
}

impl RkStepper {
    /// A stepper for states of dimension `n`.
    pub fn new(method: RkMethod, n: usize) -> Self {
        let stages = match method {
            RkMethod::Rk4 => 4,
            RkMethod::DormandPrince5 => 6,
        };
        Self {
            method,
            k: vec![vec![0.0; n]; stages],
            tmp: vec![0.0; n],
        }
    }

    /// Advances `y` from t to t + h; `f(t, y, dy)` writes the derivative. Returns false when
    /// the derivative is not finite.
    pub fn step(
        &mut self,
        f: &mut impl FnMut(f64, &[f64], &mut [f64]),
        t: f64,
        y: &mut [f64],
        h: f64,
    ) -> bool {
        let tab = match self.method {
            RkMethod::Rk4 => &RK4,
            RkMethod::DormandPrince5 => &DP5,
        };
        let n = y.len();
        for s in 0..tab.c.len() {
            self.tmp.copy_from_slice(y);
            for (j, a) in tab.a[s].iter().enumerate() {
                if *a != 0.0 {
                    for i in 0..n {
                        self.tmp[i] += h * a * self.k[j][i];
                    }
                }
            }
            let (head, tail) = self.k.split_at_mut(s);
            let _ = head;
            f(t + tab.c[s] * h, &self.tmp, &mut tail[0]);
        }
        let mut ok = true;
        for i in 0..n {
            let mut d = 0.0;
            for (s, b) in tab.b.iter().enumerate() {
                d += b * self.k[s][i];
            }
            if !d.is_finite() {
                ok = false;
            }
            y[i] += h * d;
        }
        ok
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y' = −y from 1 over [0, 1]: both methods reach e^{-1} with their order of accuracy.
    #[test]
    fn orders_of_accuracy() {
        for (m, order) in [(RkMethod::Rk4, 4.0), (RkMethod::DormandPrince5, 5.0)] {
            let err = |n: usize| {
                let mut s = RkStepper::new(m, 1);
                let mut y = [1.0];
                let h = 1.0 / n as f64;
                for i in 0..n {
                    s.step(&mut |_, y, d| d[0] = -y[0], i as f64 * h, &mut y, h);
                }
                (y[0] - (-1.0f64).exp()).abs()
            };
            let rate = (err(10) / err(20)).log2();
            assert!((rate - order).abs() < 0.3, "{m:?}: observed order {rate}");
        }
    }
}
