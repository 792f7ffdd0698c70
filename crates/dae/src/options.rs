//! Solver options. Defaults are IDA's (SUNDIALS v7), so runs are comparable with the reference
//! solver; every constant IDA exposes through `IDASet*` is a field here.

use crate::SolverError;

/// Absolute tolerance of the local error test, in the unit of each unknown.
#[derive(Clone, Debug, PartialEq)]
pub enum Tolerance {
    /// One value for every unknown.
    Scalar(f64),
    /// One value per unknown (length n).
    PerComponent(Vec<f64>),
}

/// Where the Newton iteration matrix dF/dy + c_j dF/dy' comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum JacobianSource {
    /// [`crate::Dae::jacobian`] when [`crate::Dae::has_analytic_jacobian`] says so, otherwise
    /// coloured finite differences.
    #[default]
    Auto,
    /// Always [`crate::Dae::jacobian`].
    Analytic,
    /// Always Curtis–Powell–Reid coloured finite differences on the pattern, with IDA's
    /// combined perturbation y_j += σ_j, y'_j += c_j σ_j.
    FiniteDifference,
}

/// Linear solver of the Newton iteration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum LinearSolverKind {
    /// Dense LU for n ≤ 40, or n ≤ 200 with a pattern at least 25 % full; faer sparse LU
    /// otherwise.
    #[default]
    Auto,
    /// faer sparse LU (symbolic analysis once, numeric refactorisation).
    Sparse,
    /// Dense LU with partial pivoting.
    Dense,
}

/// How `VarKind::AlgebraicIndex2` unknowns (Lagrange and GGL multipliers) enter the norm of
/// the Newton convergence test. Their Newton corrections grow like 1/h, so at small steps the
/// full norm (IDA's choice) can refuse to converge; Hairer, Lubich & Roche (1989) scale them by h.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Index2NewtonNorm {
    /// Same weights as every other unknown (IDA).
    Full,
    /// Weights multiplied by |h| (in seconds).
    ScaledByStep,
    /// Left out of the convergence test (still solved for): the differential unknowns they
    /// act on are in it. Best work–precision on the GGL pendulum and Andrews' mechanism.
    #[default]
    Excluded,
}

/// Integration options (IDA's setter and default in parentheses).
#[derive(Clone, Debug, PartialEq)]
pub struct SolverOptions {
    /// Relative tolerance of the local error test, > 0 (IDA: `IDASStolerances`).
    pub rtol: f64,
    /// Absolute tolerance, ≥ 0 and not all zero where rtol·|y| can vanish.
    pub atol: Tolerance,
    /// Maximum BDF order, 1..=5 (IDA: `IDASetMaxOrd`, 5).
    pub max_order: usize,
    /// First step size (s); `None` = IDA's estimate 0.001·(t_out − t0) limited by ‖y'‖
    /// (IDA: `IDASetInitStep`).
    pub h_init: Option<f64>,
    /// Smallest step size (s) before the run stops with [`SolverError::MinStep`]; 0 = only the
    /// round-off limit (IDA: `IDASetMinStep`, 0).
    pub h_min: f64,
    /// Largest step size (s) (IDA: `IDASetMaxStep`, ∞).
    pub h_max: f64,
    /// Internal steps allowed per call of `solve_to` / `step` (IDA: `IDASetMaxNumSteps`, 500;
    /// here 100 000 because long railway runs ask for few outputs).
    pub max_steps: usize,
    /// Newton iterations per step attempt (IDA: `IDASetMaxNonlinIters`, 4).
    pub max_newton_iters: usize,
    /// Newton convergence failures (or recoverable model errors) per step (IDA: `IDASetMaxConvFails`, 10).
    pub max_conv_fails: usize,
    /// Error-test failures per step (IDA: `IDASetMaxErrTestFails`, 10).
    pub max_err_test_fails: usize,
    /// Safety factor of the Newton convergence test (IDA: `IDASetNonlinConvCoef`, 0.33).
    pub newton_conv_coef: f64,
    /// Safety factor of the Newton convergence test used instead of `newton_conv_coef` when
    /// the model has `AlgebraicIndex2` unknowns: there the Newton error goes straight into the
    /// constraint residuals and the multipliers, and a tighter iteration pays for itself in
    /// fewer error-test failures (GGL pendulum at rtol 1e-6: 5217 residual evaluations at 0.1
    /// against 5576 at 0.33, and 0.7 more correct digits).
    pub newton_conv_coef_index2: f64,
    /// Largest accepted |F_i| on the model's `Dae::constraint_rows` after a Newton solve: when a
    /// converged iterate leaves a larger position-constraint residual, up to
    /// `max_constraint_iters` further corrections with the current matrix follow (each one
    /// residual evaluation and one solve; a fresh matrix after the first if the residual is still
    /// too large). `f64::INFINITY` (the default) disables it and keeps IDA's behaviour.
    pub constraint_residual_tol: f64,
    /// Further Newton corrections allowed by `constraint_residual_tol` per step attempt.
    pub max_constraint_iters: usize,
    /// Lower bound on the rate factor S = R/(1 − R) that accepts a Newton iterate after its
    /// first correction (S‖δ‖ ≤ `newton_conv_coef`). IDA carries S over from earlier steps
    /// without bound (0 here reproduces IDA); a tiny S from an easy step then accepts large
    /// first corrections, which on index-2 multibody systems leaves constraint residuals of the
    /// size of the tolerance and causes error-test failures. 1 (the default) halves the steps of
    /// the GGL pendulum at rtol 1e-6 compared with 0.
    pub newton_rate_factor_floor: f64,
    /// Refresh the Newton matrix when c_j / c̄_j leaves [(1−dcj)/(1+dcj), (1+dcj)/(1−dcj)]
    /// (IDA: `IDASetDeltaCjLSetup`, 0.25).
    pub dcj: f64,
    /// Scale the Newton correction by 2/(1 + c_j/c̄_j) when the matrix is stale
    /// (IDA: `IDASetLinearSolutionScaling`, true).
    pub linear_solution_scaling: bool,
    /// Step growth happens only when the estimated ratio reaches this (IDA: `IDASetEtaFixedStepBounds`, 2).
    pub eta_max_fx: f64,
    /// Largest step growth factor (IDA: `IDASetEtaMax`, 2).
    pub eta_max: f64,
    /// Step reduction happens only when the estimated ratio is below this (IDA: `IDASetEtaFixedStepBounds`, 1).
    pub eta_min_fx: f64,
    /// Smallest reduction factor after a successful step (IDA: `IDASetEtaMin`, 0.5).
    pub eta_min: f64,
    /// Largest reduction factor after a successful step (IDA: `IDASetEtaLow`, 0.9).
    pub eta_low: f64,
    /// Smallest reduction factor after an error-test failure (IDA: `IDASetEtaMinErrFail`, 0.25).
    pub eta_min_ef: f64,
    /// Reduction factor after a Newton failure (IDA: `IDASetEtaConvFail`, 0.25).
    pub eta_cf: f64,
    /// Jacobian source.
    pub jacobian: JacobianSource,
    /// Linear solver.
    pub linear_solver: LinearSolverKind,
    /// Keep dF/dy and dF/dy' of the last model Jacobian apart, so that a matrix refresh
    /// caused only by a change of c_j (new step size or order) re-combines
    /// J = F_y + c_j F_y' and refactorises without evaluating the model
    /// (docs/numerics.md#jacobian-reuse).
    /// The model Jacobian is re-evaluated after a Newton failure with a re-combined matrix,
    /// after a restart, and when it is `max_jacobian_age` steps old. `false` = IDA (every
    /// refresh evaluates the model, FD with the combined perturbation).
    pub reuse_model_jacobian: bool,
    /// Steps after which the model Jacobian is re-evaluated at the next refresh.
    pub max_jacobian_age: u64,
    /// With `reuse_model_jacobian`, a Newton failure with a matrix built for an earlier c_j is
    /// first retried with the stored parts re-combined at the current c_j, and only then
    /// (if it fails again) with a new model Jacobian (IDA retries once, with a new Jacobian).
    /// Off by default; the vehicle runs switch it on (docs/performance.md#solver-settings).
    pub recombine_before_new_jacobian: bool,
    /// With `reuse_model_jacobian`, keep the stored dF/dy, dF/dy' across an event restart
    /// (they are re-evaluated as usual when Newton fails with them or they grow old). For
    /// models whose events switch a few terms (valve zones, contact flags), the first step
    /// after the event then costs no model Jacobian. `false`: a restart evaluates a new one.
    pub keep_jacobian_across_events: bool,
    /// Treatment of index-2 multipliers in the Newton convergence test (no effect on models
    /// without `VarKind::AlgebraicIndex2` unknowns).
    pub index2_newton_norm: Index2NewtonNorm,
    /// Fixed BDF order for convergence studies (requires `fixed_step`); `None` = variable order.
    pub fixed_order: Option<usize>,
    /// Fixed step size (s) for convergence studies: no error test, no step control; `None` =
    /// variable step.
    pub fixed_step: Option<f64>,
    /// Return from `solve_to` after every handled event (`SolveOutcome::Event`), not only at
    /// t_out, a stop time or an `EventAction::Stop`.
    pub return_on_events: bool,
    /// After an event with `EventAction::Restart`, fail with the initialisation's
    /// `SolverError::InitialConditions` when the consistent re-initialisation does not
    /// converge. `false`: go on from the handler's values and count the case in
    /// `SolverStats::event_ic_failures` (models whose singular algebraic block the
    /// initialisation cannot treat, while their handler leaves the values consistent).
    pub fail_on_event_ic_failure: bool,
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: Tolerance::Scalar(1e-8),
            max_order: 5,
            h_init: None,
            h_min: 0.0,
            h_max: f64::INFINITY,
            max_steps: 100_000,
            max_newton_iters: 4,
            max_conv_fails: 10,
            max_err_test_fails: 10,
            newton_conv_coef: 0.33,
            newton_conv_coef_index2: 0.1,
            newton_rate_factor_floor: 1.0,
            constraint_residual_tol: f64::INFINITY,
            max_constraint_iters: 3,
            dcj: 0.25,
            linear_solution_scaling: true,
            eta_max_fx: 2.0,
            eta_max: 2.0,
            eta_min_fx: 1.0,
            eta_min: 0.5,
            eta_low: 0.9,
            eta_min_ef: 0.25,
            eta_cf: 0.25,
            jacobian: JacobianSource::Auto,
            linear_solver: LinearSolverKind::Auto,
            reuse_model_jacobian: true,
            max_jacobian_age: 50,
            recombine_before_new_jacobian: false,
            keep_jacobian_across_events: false,
            index2_newton_norm: Index2NewtonNorm::default(),
            fixed_order: None,
            fixed_step: None,
            return_on_events: false,
            fail_on_event_ic_failure: false,
        }
    }
}

impl SolverOptions {
    /// Options with the given tolerances and IDA's defaults otherwise.
    pub fn with_tolerances(rtol: f64, atol: Tolerance) -> Self {
        Self {
            rtol,
            atol,
            ..Self::default()
        }
    }

    /// Checks every field against its allowed range for a system of `n` unknowns.
    pub fn validate(&self, n: usize) -> Result<(), SolverError> {
        fn bad(field: &'static str, value: impl ToString, allowed: &'static str) -> SolverError {
            SolverError::InvalidOption {
                field,
                value: value.to_string(),
                allowed,
            }
        }
        if !(self.rtol.is_finite() && self.rtol > 0.0) {
            return Err(bad("rtol", self.rtol, "finite and > 0"));
        }
        match &self.atol {
            Tolerance::Scalar(a) => {
                if !(a.is_finite() && *a >= 0.0) {
                    return Err(bad("atol", a, "finite and >= 0"));
                }
            }
            Tolerance::PerComponent(v) => {
                if v.len() != n {
                    return Err(SolverError::WrongLength {
                        what: "atol",
                        got: v.len(),
                        expected: n,
                    });
                }
                if let Some((i, a)) = v
                    .iter()
                    .enumerate()
                    .find(|(_, a)| !(a.is_finite() && **a >= 0.0))
                {
                    return Err(SolverError::InvalidOption {
                        field: "atol",
                        value: format!("atol[{i}] = {a}"),
                        allowed: "finite and >= 0",
                    });
                }
            }
        }
        if !(1..=5).contains(&self.max_order) {
            return Err(bad("max_order", self.max_order, "1..=5"));
        }
        if let Some(h) = self.h_init
            && !(h.is_finite() && h > 0.0)
        {
            return Err(bad("h_init", h, "finite and > 0"));
        }
        if !(self.h_min.is_finite() && self.h_min >= 0.0) {
            return Err(bad("h_min", self.h_min, "finite and >= 0"));
        }
        if !(self.h_max > 0.0 && self.h_max >= self.h_min) {
            return Err(bad("h_max", self.h_max, "> 0 and >= h_min"));
        }
        if self.max_steps == 0 {
            return Err(bad("max_steps", 0, ">= 1"));
        }
        if self.max_newton_iters == 0 {
            return Err(bad("max_newton_iters", 0, ">= 1"));
        }
        if self.max_conv_fails == 0 {
            return Err(bad("max_conv_fails", 0, ">= 1"));
        }
        if self.max_err_test_fails == 0 {
            return Err(bad("max_err_test_fails", 0, ">= 1"));
        }
        if !(self.newton_conv_coef > 0.0 && self.newton_conv_coef.is_finite()) {
            return Err(bad(
                "newton_conv_coef",
                self.newton_conv_coef,
                "finite and > 0",
            ));
        }
        if !(self.newton_conv_coef_index2 > 0.0 && self.newton_conv_coef_index2.is_finite()) {
            return Err(bad(
                "newton_conv_coef_index2",
                self.newton_conv_coef_index2,
                "finite and > 0",
            ));
        }
        if self.constraint_residual_tol.is_nan() || self.constraint_residual_tol <= 0.0 {
            return Err(bad(
                "constraint_residual_tol",
                self.constraint_residual_tol,
                "> 0 (f64::INFINITY disables)",
            ));
        }
        if !(self.newton_rate_factor_floor >= 0.0 && self.newton_rate_factor_floor.is_finite()) {
            return Err(bad(
                "newton_rate_factor_floor",
                self.newton_rate_factor_floor,
                "finite and >= 0",
            ));
        }
        if !(self.dcj > 0.0 && self.dcj < 1.0) {
            return Err(bad("dcj", self.dcj, "0 < dcj < 1"));
        }
        if !(self.eta_max_fx >= 1.0 && self.eta_max >= self.eta_max_fx) {
            return Err(bad(
                "eta_max_fx / eta_max",
                format!("{} / {}", self.eta_max_fx, self.eta_max),
                "1 <= eta_max_fx <= eta_max",
            ));
        }
        if !(self.eta_min > 0.0
            && self.eta_min <= self.eta_low
            && self.eta_low <= 1.0
            && self.eta_min_fx > 0.0
            && self.eta_min_fx <= 1.0)
        {
            return Err(bad(
                "eta_min / eta_low / eta_min_fx",
                format!("{} / {} / {}", self.eta_min, self.eta_low, self.eta_min_fx),
                "0 < eta_min <= eta_low <= 1 and 0 < eta_min_fx <= 1",
            ));
        }
        if !(self.eta_min_ef > 0.0 && self.eta_min_ef < 1.0) {
            return Err(bad("eta_min_ef", self.eta_min_ef, "0 < eta_min_ef < 1"));
        }
        if !(self.eta_cf > 0.0 && self.eta_cf < 1.0) {
            return Err(bad("eta_cf", self.eta_cf, "0 < eta_cf < 1"));
        }
        match (self.fixed_order, self.fixed_step) {
            (Some(k), Some(h)) => {
                if !(1..=5).contains(&k) {
                    return Err(bad("fixed_order", k, "1..=5"));
                }
                if !(h.is_finite() && h > 0.0) {
                    return Err(bad("fixed_step", h, "finite and > 0"));
                }
            }
            (None, None) => {}
            (Some(_), None) => {
                return Err(bad("fixed_order", "set", "only together with fixed_step"));
            }
            (None, Some(h)) => {
                if !(h.is_finite() && h > 0.0) {
                    return Err(bad("fixed_step", h, "finite and > 0"));
                }
            }
        }
        Ok(())
    }
}
