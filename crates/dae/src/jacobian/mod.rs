//! The Newton iteration matrix J = dF/dy + c_j dF/dy' on the model's fixed pattern: analytic
//! from the model, or finite differences grouped by Curtis–Powell–Reid colouring with IDA's
//! combined perturbation (y_j += σ_j, y'_j += c_j σ_j, so one residual evaluation per colour
//! gives the whole iteration matrix; IDA guide, "Mathematical Considerations").

mod colouring;

pub(crate) use colouring::Colouring;

use crate::{Dae, EvalError, Pattern};

/// √(unit round-off): relative size of finite-difference increments (IDA's `srur`).
pub(crate) const SQRT_UROUND: f64 = 1.4901161193847656e-8;

/// How a column of the consistent-initialisation matrix is perturbed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum IcColumn {
    /// dF/dy_j (the unknown is y_j).
    Y,
    /// dF/dy'_j (the unknown is y'_j).
    Yp,
}

/// The colouring of the y' pass of [`JacobianEngine::split_matrices`] on the structure of
/// dF/dy' alone ([`Dae::derivative_pattern`]).
struct DerivativeColouring {
    colouring: Colouring,
    /// Per slot of the full pattern: whether it belongs to the dF/dy' structure (the others
    /// are exact zeros of dF/dy').
    in_structure: Vec<bool>,
}

impl DerivativeColouring {
    /// `None` when `derivative` is not a subset of `pattern` (then the full colouring is used).
    fn new(pattern: &Pattern, derivative: &Pattern) -> Option<Self> {
        let n = pattern.dim();
        if derivative.dim() != n {
            return None;
        }
        let (cp, ri) = (pattern.col_ptr(), pattern.row_idx());
        let (dcp, dri) = (derivative.col_ptr(), derivative.row_idx());
        let mut in_structure = vec![false; pattern.nnz()];
        // slot_of[r] = slot of row r in the current column + 1 (0: not in the pattern)
        let mut slot_of = vec![0usize; n];
        for j in 0..n {
            for p in cp[j]..cp[j + 1] {
                slot_of[ri[p]] = p + 1;
            }
            for &r in &dri[dcp[j]..dcp[j + 1]] {
                if slot_of[r] == 0 {
                    return None;
                }
                in_structure[slot_of[r] - 1] = true;
            }
            for p in cp[j]..cp[j + 1] {
                slot_of[ri[p]] = 0;
            }
        }
        Some(Self {
            colouring: Colouring::new(derivative),
            in_structure,
        })
    }
}

/// Builds Newton matrices; all buffers are allocated once.
pub(crate) struct JacobianEngine {
    analytic: bool,
    colouring: Colouring,
    derivative: Option<DerivativeColouring>,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    increments: Vec<f64>,
    y_pert: Vec<f64>,
    yp_pert: Vec<f64>,
    r_pert: Vec<f64>,
    values_aux: Vec<f64>,
}

impl JacobianEngine {
    /// `derivative`: the structure of dF/dy' alone, if the model gives it (a subset of
    /// `pattern`; otherwise it is ignored).
    pub(crate) fn new(pattern: &Pattern, derivative: Option<&Pattern>, analytic: bool) -> Self {
        let n = pattern.dim();
        Self {
            analytic,
            colouring: Colouring::new(pattern),
            derivative: derivative.and_then(|d| DerivativeColouring::new(pattern, d)),
            col_ptr: pattern.col_ptr().to_vec(),
            row_idx: pattern.row_idx().to_vec(),
            increments: vec![0.0; n],
            y_pert: vec![0.0; n],
            yp_pert: vec![0.0; n],
            r_pert: vec![0.0; n],
            values_aux: vec![0.0; pattern.nnz()],
        }
    }

    /// Residual evaluations per finite-difference Jacobian (0 when analytic).
    pub(crate) fn colours(&self) -> usize {
        if self.analytic {
            0
        } else {
            self.colouring.len()
        }
    }

    /// Residual evaluations of the y' pass of [`Self::split_matrices`] (0 when analytic).
    pub(crate) fn derivative_colours(&self) -> usize {
        match (&self.derivative, self.analytic) {
            (_, true) => 0,
            (Some(d), false) => d.colouring.len(),
            (None, false) => self.colouring.len(),
        }
    }

    /// J = dF/dy + cj dF/dy' at (t, y, y') into `values`; `r0` = F(t, y, y'), `h` the step and
    /// `ewt` the error weights (they set the FD increments as IDA does). Returns the number of
    /// residual evaluations spent.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn newton_matrix<D: Dae>(
        &mut self,
        dae: &D,
        ws: &mut D::Workspace,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r0: &[f64],
        cj: f64,
        h: f64,
        ewt: &[f64],
        values: &mut [f64],
    ) -> Result<u64, EvalError> {
        if self.analytic {
            values.fill(0.0);
            dae.jacobian(t, y, yp, cj, ws, values)?;
            return Ok(0);
        }
        self.y_pert.copy_from_slice(y);
        self.yp_pert.copy_from_slice(yp);
        for c in 0..self.colouring.len() {
            for &j in self.colouring.group(c) {
                let mut inc = (SQRT_UROUND * y[j].abs().max((h * yp[j]).abs())).max(1.0 / ewt[j]);
                if h * yp[j] < 0.0 {
                    inc = -inc;
                }
                inc = (y[j] + inc) - y[j];
                self.increments[j] = inc;
                self.y_pert[j] += inc;
                self.yp_pert[j] += cj * inc;
            }
            dae.residual(t, &self.y_pert, &self.yp_pert, ws, &mut self.r_pert)?;
            for &j in self.colouring.group(c) {
                let inv = 1.0 / self.increments[j];
                for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                    let i = self.row_idx[p];
                    values[p] = (self.r_pert[i] - r0[i]) * inv;
                }
                self.y_pert[j] = y[j];
                self.yp_pert[j] = yp[j];
            }
        }
        Ok(self.colouring.len() as u64)
    }

    /// dF/dy and dF/dy' separately at (t, y, y'), for re-combining J = F_y + c_j F_y' when
    /// only c_j changes. Analytic: J(0) and J(1) − J(0). Finite differences: one coloured pass
    /// perturbing y, one perturbing y' (increments as in IDA, the y' one scaled by 1/h).
    /// Returns the residual evaluations spent.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn split_matrices<D: Dae>(
        &mut self,
        dae: &D,
        ws: &mut D::Workspace,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r0: &[f64],
        h: f64,
        ewt: &[f64],
        fy: &mut [f64],
        fyp: &mut [f64],
    ) -> Result<u64, EvalError> {
        if self.analytic {
            fy.fill(0.0);
            dae.jacobian(t, y, yp, 0.0, ws, fy)?;
            fyp.fill(0.0);
            dae.jacobian(t, y, yp, 1.0, ws, fyp)?;
            for (b, a) in fyp.iter_mut().zip(fy.iter()) {
                *b -= a;
            }
            return Ok(0);
        }
        let mut evals = 0;
        for (which, out) in [(IcColumn::Y, fy), (IcColumn::Yp, fyp)] {
            // the y' pass on the structure of dF/dy' alone when the model gives it: columns
            // are then grouped only by the rows where their y' enters, and the other slots of
            // the column are exact zeros
            let (colouring, in_structure) = match (which, &self.derivative) {
                (IcColumn::Yp, Some(d)) => (&d.colouring, Some(d.in_structure.as_slice())),
                _ => (&self.colouring, None),
            };
            self.y_pert.copy_from_slice(y);
            self.yp_pert.copy_from_slice(yp);
            for c in 0..colouring.len() {
                for &j in colouring.group(c) {
                    let inc = match which {
                        IcColumn::Y => {
                            let inc =
                                (SQRT_UROUND * y[j].abs().max((h * yp[j]).abs())).max(1.0 / ewt[j]);
                            let inc = (y[j] + inc) - y[j];
                            self.y_pert[j] += inc;
                            inc
                        }
                        IcColumn::Yp => {
                            let inc = (SQRT_UROUND * yp[j].abs()).max(1.0 / (ewt[j] * h.abs()));
                            let inc = (yp[j] + inc) - yp[j];
                            self.yp_pert[j] += inc;
                            inc
                        }
                    };
                    self.increments[j] = inc;
                }
                dae.residual(t, &self.y_pert, &self.yp_pert, ws, &mut self.r_pert)?;
                evals += 1;
                for &j in colouring.group(c) {
                    let inv = 1.0 / self.increments[j];
                    for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                        let i = self.row_idx[p];
                        out[p] = match in_structure {
                            Some(m) if !m[p] => 0.0,
                            _ => (self.r_pert[i] - r0[i]) * inv,
                        };
                    }
                    self.y_pert[j] = y[j];
                    self.yp_pert[j] = yp[j];
                }
            }
        }
        Ok(evals)
    }

    /// Matrix of the consistent-initialisation Newton iteration: column j is dF/dy_j or
    /// dF/dy'_j as `columns[j]` says. `yp_scale` converts a y' increment to y units (IDA's
    /// h_ic). Returns (residual evaluations, Jacobian calls).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn ic_matrix<D: Dae>(
        &mut self,
        dae: &D,
        ws: &mut D::Workspace,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r0: &[f64],
        columns: &[IcColumn],
        yp_scale: f64,
        ewt: &[f64],
        values: &mut [f64],
    ) -> Result<(u64, u64), EvalError> {
        if self.analytic {
            // J(cj) is affine in cj: J(0) = dF/dy, J(1) − J(0) = dF/dy'
            values.fill(0.0);
            dae.jacobian(t, y, yp, 0.0, ws, values)?;
            self.values_aux.fill(0.0);
            dae.jacobian(t, y, yp, 1.0, ws, &mut self.values_aux)?;
            for (j, col) in columns.iter().enumerate() {
                if *col == IcColumn::Yp {
                    for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                        values[p] = self.values_aux[p] - values[p];
                    }
                }
            }
            return Ok((0, 2));
        }
        self.y_pert.copy_from_slice(y);
        self.yp_pert.copy_from_slice(yp);
        for c in 0..self.colouring.len() {
            for &j in self.colouring.group(c) {
                match columns[j] {
                    IcColumn::Y => {
                        let mut inc = (SQRT_UROUND * y[j].abs()).max(1.0 / ewt[j]);
                        inc = (y[j] + inc) - y[j];
                        self.increments[j] = inc;
                        self.y_pert[j] += inc;
                    }
                    IcColumn::Yp => {
                        let mut inc = (SQRT_UROUND * yp[j].abs()).max(1.0 / (ewt[j] * yp_scale));
                        inc = (yp[j] + inc) - yp[j];
                        self.increments[j] = inc;
                        self.yp_pert[j] += inc;
                    }
                }
            }
            dae.residual(t, &self.y_pert, &self.yp_pert, ws, &mut self.r_pert)?;
            for &j in self.colouring.group(c) {
                let inv = 1.0 / self.increments[j];
                for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                    let i = self.row_idx[p];
                    values[p] = (self.r_pert[i] - r0[i]) * inv;
                }
                self.y_pert[j] = y[j];
                self.yp_pert[j] = yp[j];
            }
        }
        Ok((self.colouring.len() as u64, 0))
    }
}
