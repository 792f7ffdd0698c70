//! History kept across a continuous mode switch (`EventAction::ContinueSwitched`): the BDF
//! history is moved back from t_n to the event time instead of being dropped.

use super::{Bdf, MAX_ORDER};
use crate::{Dae, SolverError};

impl<D: Dae> Bdf<D> {
    /// Moves the integrator from t_n back to the event time `t` ∈ (t_n − h_used, t_n] of the
    /// last step and keeps its order. The interpolating polynomial p of the last step (degree
    /// k = k_used, built in the old mode, which held up to `t`) is sampled on the uniform grid
    /// t − j·h_used, j = 0..=k; k + 1 values determine p, so its backward differences
    /// φ_j = ∇^j p(t) are the same polynomial in the constant-step form (as
    /// [`Bdf::init_with_history`]). Nothing computed after `t` in the old mode is kept: the
    /// next step starts at `t`, in the new mode, with the same predictor, order and step size.
    pub(super) fn rebase_history(&mut self, t: f64) -> Result<(), SolverError> {
        let n = self.n;
        let k = self.kused.clamp(1, MAX_ORDER);
        let h = self.hused;
        // past values p(t − j h), j = 0..=k (an event is rare: this buffer is not in the
        // step loop)
        let mut past = vec![0.0; (k + 1) * n];
        let mut yp = std::mem::take(&mut self.tempv);
        for j in 0..=k {
            let tj = t - j as f64 * h;
            let (row, _) = past[j * n..].split_at_mut(n);
            self.interpolate_unchecked(tj, row, &mut yp);
        }
        self.tempv = yp;
        // φ_j = Σ_i (−1)^i C(j, i) p(t − i h)
        for j in 0..=k {
            let dst = &mut self.phi[j * n..(j + 1) * n];
            dst.fill(0.0);
            let mut binom = 1.0;
            for i in 0..=j {
                let c = if i % 2 == 0 { binom } else { -binom };
                for (d, v) in dst.iter_mut().zip(&past[i * n..(i + 1) * n]) {
                    *d += c * v;
                }
                binom = binom * (j - i) as f64 / (i + 1) as f64;
            }
        }
        if k < MAX_ORDER {
            self.phi[(k + 1) * n..(k + 2) * n].fill(0.0);
        }
        for i in 0..=MAX_ORDER {
            self.psi[i] = (i + 1) as f64 * h;
        }
        self.kk = k;
        self.kused = k;
        self.knew = k;
        self.hused = h;
        self.ns = 0;
        self.tn = t;
        self.tretlast = t;
        self.t_ret = t;
        self.jcur = false;
        self.jac_parts_valid &= self.opts.keep_jacobian_across_events;
        self.update_weights_from(0)
    }
}
