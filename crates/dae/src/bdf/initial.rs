//! Consistent initial conditions (the job of IDACalcIC; Brown, Hindmarsh & Petzold 1998):
//! a damped Newton iteration on F(t0, y, y') = 0 for the unknowns the mode selects, with the
//! exact matrix of those unknowns (dF/dy_j or dF/dy'_j column by column) and a backtracking
//! line search on ‖J⁻¹F‖. Index-1 only: with index-2 multipliers the algebraic block is
//! singular and the model must supply consistent values itself (docs/numerics.md#ggl).

use super::{Bdf, UROUND};
use crate::jacobian::IcColumn;
use crate::sparse_lu::LuFailure;
use crate::{Dae, EvalError, SolverError};

/// Which unknowns the initialisation computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InitialCondition {
    /// Keep the differential y; compute the algebraic y and the differential y'
    /// (IDA_YA_YDP_INIT). y' of algebraic unknowns is left as given.
    AlgebraicAndDerivatives,
    /// Keep y'; compute all of y (IDA_Y_INIT).
    AllFromDerivatives,
}

/// Convergence constant of the initialisation: 0.01 × the Newton coefficient (IDA's epiccon).
const EPICCON_FACTOR: f64 = 0.01;
/// Newton iterations allowed (IDA: maxnit 10 per Jacobian × up to 4 Jacobians).
const MAX_ITERS: usize = 40;
/// Backtracking steps per Newton step (IDA's maxbacks).
const MAX_BACKS: usize = 100;
/// Sufficient-decrease constant of the line search (IDA's ALPHALS).
const ALPHA_LS: f64 = 1e-4;

impl<D: Dae> Bdf<D> {
    /// Makes the initial state consistent: call after [`Bdf::init`] or [`Bdf::reinit`] and
    /// before the first step. `t_next` is the first output time; as in IDACalcIC it only sets
    /// the scale h = 0.001·|t_next − t0| (limited by ‖y'‖) of the y' corrections in the
    /// convergence norm. On failure the state is left as it was.
    pub fn calc_ic(&mut self, mode: InitialCondition, t_next: f64) -> Result<(), SolverError> {
        if !self.initialised {
            return Err(SolverError::NotInitialised);
        }
        if !self.first_call {
            return Err(SolverError::BadTime {
                what: "calc_ic",
                value: self.tn,
                t: self.tn,
                reason: "consistent initialisation must come right after init or reinit",
            });
        }
        let t0 = self.tn;
        let tdist = (t_next - t0).abs();
        if !t_next.is_finite() || tdist <= 2.0 * UROUND * (t0.abs() + t_next.abs()) {
            return Err(SolverError::BadTime {
                what: "t_next",
                value: t_next,
                t: t0,
                reason: "must be finite and distinct from the initial time",
            });
        }
        let n = self.n;
        let mut h_ic = 0.001 * tdist;
        let ypnorm = self.wrms_error(&self.phi[n..2 * n]);
        if ypnorm > 0.5 / h_ic {
            h_ic = 0.5 / ypnorm;
        }
        let columns: Vec<IcColumn> = (0..n)
            .map(|j| match mode {
                InitialCondition::AlgebraicAndDerivatives if self.is_differential[j] => {
                    IcColumn::Yp
                }
                _ => IcColumn::Y,
            })
            .collect();
        let scale: Vec<f64> = columns
            .iter()
            .map(|c| if *c == IcColumn::Yp { h_ic } else { 1.0 })
            .collect();
        let eps = EPICCON_FACTOR * self.opts.newton_conv_coef;

        // u = (y, y') being iterated; start from the given values
        let mut y = self.phi[..n].to_vec();
        let mut yp = self.phi[n..2 * n].to_vec();
        let mut r = vec![0.0; n];
        let mut d = vec![0.0; n];
        let mut y_try = vec![0.0; n];
        let mut yp_try = vec![0.0; n];
        let mut r_try = vec![0.0; n];
        let mut d_try = vec![0.0; n];

        let fail = |this: &Self, reason: String, d: &[f64]| SolverError::InitialConditions {
            t: t0,
            reason,
            worst: this.worst_components_scaled(d, &scale_ref(&columns, h_ic)),
        };

        self.eval_ic_residual(t0, &y, &yp, &mut r).map_err(|m| {
            fail(
                self,
                format!("the residual fails at the initial guess: {m}"),
                &d,
            )
        })?;
        for it in 0.. {
            if it >= MAX_ITERS {
                return Err(fail(
                    self,
                    format!("no convergence in {MAX_ITERS} Newton iterations"),
                    &d,
                ));
            }
            // matrix of the chosen unknowns at the current iterate
            self.stats.jacobian_evals += 1;
            let (res_evals, _) = self
                .jac
                .ic_matrix(
                    &self.dae,
                    &mut self.ws,
                    t0,
                    &y,
                    &yp,
                    &r,
                    &columns,
                    h_ic,
                    &self.ewt,
                    &mut self.values,
                )
                .map_err(|e| fail(self, format!("the Jacobian fails: {e}"), &d))?;
            self.stats.jacobian_residual_evals += res_evals;
            self.stats.lu_factorizations += 1;
            match self.lu.factorise(&self.values) {
                Ok(()) => {}
                Err(LuFailure::StructurallySingular(c)) => {
                    return Err(fail(
                        self,
                        format!(
                            "the matrix of the unknowns to compute is structurally singular (column {c}); \
                             with index-2 multipliers supply consistent values instead"
                        ),
                        &d,
                    ));
                }
                Err(LuFailure::NonFinite) => {
                    return Err(fail(
                        self,
                        "the matrix of the unknowns to compute is singular".into(),
                        &d,
                    ));
                }
            }
            d.copy_from_slice(&r);
            self.stats.linear_solves += 1;
            if self.lu.solve_in_place(&mut d).is_err() {
                return Err(fail(
                    self,
                    "the matrix of the unknowns to compute is numerically singular (is the algebraic block regular?)".into(),
                    &d,
                ));
            }
            for v in &mut d {
                *v = -*v;
            }
            let fnorm = self.scaled_norm(&d, &scale);
            self.stats.ic_newton_iters += 1;
            if it == 0 && fnorm <= eps * 1e-2 {
                break; // already consistent
            }
            // line search: u + λ d, accepted on sufficient decrease of ‖J⁻¹ F‖
            let mut lambda = 1.0;
            let mut accepted = false;
            let steptol = UROUND.powf(2.0 / 3.0);
            for _ in 0..MAX_BACKS {
                for j in 0..n {
                    y_try[j] = y[j];
                    yp_try[j] = yp[j];
                    match columns[j] {
                        IcColumn::Y => y_try[j] += lambda * d[j],
                        IcColumn::Yp => yp_try[j] += lambda * d[j],
                    }
                }
                match self.eval_ic_residual(t0, &y_try, &yp_try, &mut r_try) {
                    Ok(()) => {
                        d_try.copy_from_slice(&r_try);
                        self.stats.linear_solves += 1;
                        if self.lu.solve_in_place(&mut d_try).is_ok() {
                            let fnew = self.scaled_norm(&d_try, &scale);
                            if fnew * fnew <= fnorm * fnorm * (1.0 - 2.0 * ALPHA_LS * lambda)
                                || fnew <= eps
                            {
                                accepted = true;
                                if fnew <= eps {
                                    y.copy_from_slice(&y_try);
                                    yp.copy_from_slice(&yp_try);
                                    r.copy_from_slice(&r_try);
                                    return self.accept_ic(t0, &y, &yp);
                                }
                                break;
                            }
                        }
                    }
                    Err(IcEvalFailure::Recoverable(_)) => {}
                    Err(IcEvalFailure::Fatal(m)) => {
                        return Err(SolverError::Model { t: t0, message: m });
                    }
                }
                lambda *= 0.5;
                if lambda * fnorm < steptol {
                    break;
                }
            }
            if !accepted {
                return Err(fail(
                    self,
                    "the line search could not reduce the residual".into(),
                    &d,
                ));
            }
            y.copy_from_slice(&y_try);
            yp.copy_from_slice(&yp_try);
            r.copy_from_slice(&r_try);
        }
        self.accept_ic(t0, &y, &yp)
    }

    fn accept_ic(&mut self, t0: f64, y: &[f64], yp: &[f64]) -> Result<(), SolverError> {
        let n = self.n;
        self.phi[..n].copy_from_slice(y);
        self.phi[n..2 * n].copy_from_slice(yp);
        self.y_ret.copy_from_slice(y);
        self.yp_ret.copy_from_slice(yp);
        self.t_ret = t0;
        self.update_weights_from(0)
    }

    fn eval_ic_residual(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), IcEvalFailure> {
        self.stats.residual_evals += 1;
        match self.dae.residual(t, y, yp, &mut self.ws, r) {
            Ok(()) if r.iter().all(|v| v.is_finite()) => Ok(()),
            Ok(()) => Err(IcEvalFailure::Recoverable("residual is not finite".into())),
            Err(EvalError::Recoverable(m)) => Err(IcEvalFailure::Recoverable(m)),
            Err(EvalError::Fatal(m)) => Err(IcEvalFailure::Fatal(m)),
        }
    }

    /// WRMS of x with per-component scale factors.
    fn scaled_norm(&self, x: &[f64], scale: &[f64]) -> f64 {
        let s: f64 = x
            .iter()
            .zip(scale)
            .zip(&self.ewt)
            .map(|((a, c), w)| (a * c * w) * (a * c * w))
            .sum();
        (s / self.n as f64).sqrt()
    }

    fn worst_components_scaled(
        &self,
        x: &[f64],
        scale: &[f64],
    ) -> Vec<crate::error::WeightedComponent> {
        let scaled: Vec<f64> = x.iter().zip(scale).map(|(a, s)| a * s).collect();
        self.worst_components(&scaled, 1.0, false)
    }
}

fn scale_ref(columns: &[IcColumn], h_ic: f64) -> Vec<f64> {
    columns
        .iter()
        .map(|c| if *c == IcColumn::Yp { h_ic } else { 1.0 })
        .collect()
}

enum IcEvalFailure {
    Recoverable(String),
    Fatal(String),
}

impl std::fmt::Display for IcEvalFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IcEvalFailure::Recoverable(m) => write!(f, "recoverable model error: {m}"),
            IcEvalFailure::Fatal(m) => write!(f, "fatal model error: {m}"),
        }
    }
}
