//! One BDF step and the driver around it, following IDA (SUNDIALS v7 `ida.c`, `ida_nls.c`):
//! fixed-leading-coefficient coefficients, predictor from the modified divided differences
//! φ_j, modified Newton with the convergence-rate test, local error test, order/step
//! selection, and failure recovery.

use super::{Advance, Bdf, MAX_ORDER, StepFailure, Task, UROUND};
use crate::sparse_lu::LuFailure;
use crate::{Dae, EvalError, SolverError};
use std::time::Instant;

/// IDA's ONEPSM: 1 + a hair, for "h is at h_min" tests.
const ONEPSM: f64 = 1.000001;
/// Largest Newton convergence rate before the iteration is declared divergent (RATEMAX).
const RATE_MAX: f64 = 0.9;

impl<D: Dae> Bdf<D> {
    /// φ_j as a slice.
    pub(super) fn phi(&self, j: usize) -> &[f64] {
        &self.phi[j * self.n..(j + 1) * self.n]
    }

    /// The driver (IDASolve): first-call set-up, stop tests, steps, root checks.
    pub(super) fn advance(&mut self, task: Task) -> Result<Advance, SolverError> {
        let tout = task.t_out();
        if self.first_call {
            self.first_call_setup(tout)?;
        } else {
            // a root of the last step beyond the previous t_out
            if let Some(t) =
                self.roots
                    .take_pending(tout, self.hh, matches!(task, Task::OneStep(_)))
            {
                return self.root_return(t);
            }
            // roots in the last step other than the one just returned
            if self.roots.len() > 0 && !self.roots.has_pending() {
                let irfndp = self.roots.found_last();
                if let Some(t) = self.root_check_after_return()? {
                    return self.root_return(t);
                }
                let troundoff = 100.0 * UROUND * (self.tn.abs() + self.hh.abs());
                if (self.tn - self.tretlast).abs() > troundoff && !self.roots.searched_to(self.tn) {
                    match self.root_check_step(task)? {
                        Some(t) => return self.root_return(t),
                        None => {
                            if irfndp && matches!(task, Task::OneStep(_)) {
                                return self.return_at(self.tn, Advance::Step(self.tn));
                            }
                        }
                    }
                }
            }
            if let Some(a) = self.stop_test_before(task)? {
                return Ok(a);
            }
        }

        let mut nstloc = 0usize;
        loop {
            if nstloc >= self.opts.max_steps {
                let t = self.tn;
                self.return_at(t, Advance::Step(t))?;
                return Err(SolverError::TooManySteps {
                    t,
                    t_out: tout,
                    max_steps: self.opts.max_steps,
                });
            }
            if self.nst > 0 {
                self.update_weights_from(0)?;
            }
            let tolsf = UROUND * self.wrms_error(&self.phi[..self.n]);
            if tolsf > 1.0 {
                return Err(SolverError::TooMuchAccuracy {
                    t: self.tn,
                    factor: tolsf * 10.0,
                });
            }
            self.take_step()?;
            nstloc += 1;

            if let Some(ts) = self.tstop {
                let troundoff = 100.0 * UROUND * (self.tn.abs() + self.hh.abs());
                if (self.tn - ts).abs() <= troundoff {
                    self.tn = ts;
                }
            }
            if self.roots.len() > 0
                && let Some(t) = self.root_check_step(task)?
            {
                return self.root_return(t);
            }
            if let Some(a) = self.stop_test_after(task)? {
                return Ok(a);
            }
        }
    }

    /// Safety factor of the Newton test for this model.
    fn newton_coefficient(&self) -> f64 {
        if self.any_suppressed {
            self.opts.newton_conv_coef_index2
        } else {
            self.opts.newton_conv_coef
        }
    }

    /// Fills the output buffers at `t` and records it as the last returned time.
    pub(super) fn return_at(&mut self, t: f64, a: Advance) -> Result<Advance, SolverError> {
        let (mut y, mut yp) = (
            std::mem::take(&mut self.y_ret),
            std::mem::take(&mut self.yp_ret),
        );
        self.interpolate_unchecked(t, &mut y, &mut yp);
        self.y_ret = y;
        self.yp_ret = yp;
        self.t_ret = t;
        self.tretlast = t;
        Ok(a)
    }

    fn root_return(&mut self, t: f64) -> Result<Advance, SolverError> {
        self.return_at(t, Advance::Root(t))
    }

    /// First call after init/reinit: initial step size, stop-time approach, roots at t0,
    /// φ_1 = h y'_0, Newton constants.
    fn first_call_setup(&mut self, tout: f64) -> Result<(), SolverError> {
        let tdist = (tout - self.tn).abs();
        let troundoff = 2.0 * UROUND * (self.tn.abs() + tout.abs());
        if tdist == 0.0 || tdist < troundoff {
            return Err(SolverError::BadTime {
                what: "t_out",
                value: tout,
                t: self.tn,
                reason: "too close to the initial time to start",
            });
        }
        if self.opts.fixed_order.is_some() && self.kused > 0 {
            // history given by init_with_history: nothing to set up but the constants
            self.first_call = false;
            self.eps_newt = self.newton_coefficient();
            self.toldel = 1e-4 * self.eps_newt;
            return Ok(());
        }
        let mut hh = if let Some(h) = self.opts.fixed_step {
            h
        } else if let Some(h) = self.opts.h_init {
            h
        } else {
            let mut h = 0.001 * tdist;
            let ypnorm = self.wrms_error(self.phi(1));
            if ypnorm > 0.5 / h {
                h = 0.5 / ypnorm;
            }
            if let Some(cap) = self.h_restart_cap {
                h = h.min(cap);
            }
            h
        };
        self.h_restart_cap = None;
        if tout < self.tn {
            hh = -hh;
        }
        let rh = hh.abs() / self.opts.h_max;
        if rh > 1.0 {
            hh /= rh;
        }
        if hh.abs() < self.opts.h_min {
            hh *= self.opts.h_min / hh.abs();
        }
        if let Some(ts) = self.tstop {
            if (ts - self.tn) * hh <= 0.0 {
                return Err(SolverError::BadTime {
                    what: "t_stop",
                    value: ts,
                    t: self.tn,
                    reason: "the stop time is not ahead of the initial time",
                });
            }
            if (self.tn + hh - ts) * hh > 0.0 {
                hh = (ts - self.tn) * (1.0 - 4.0 * UROUND);
            }
        }
        self.hh = hh;
        self.stats.initial_step = hh;
        self.kk = 0;
        self.kused = 0;
        if self.roots.len() > 0 {
            self.root_check_initial();
        }
        let n = self.n;
        for v in &mut self.phi[n..2 * n] {
            *v *= hh;
        }
        self.eps_newt = self.newton_coefficient();
        self.toldel = 1e-4 * self.eps_newt;
        self.first_call = false;
        Ok(())
    }

    /// IDAStopTest1: before stepping on a later call.
    fn stop_test_before(&mut self, task: Task) -> Result<Option<Advance>, SolverError> {
        if let Some(a) = self.stop_time_test(task)? {
            return Ok(Some(a));
        }
        match task {
            Task::Normal(tout) => {
                if tout == self.tretlast {
                    return Ok(Some(Advance::Reached(tout)));
                }
                if (self.tn - tout) * self.hh >= 0.0 {
                    self.stats.interpolated_outputs += 1;
                    self.interpolate_checked_into_ret(tout)?;
                    return Ok(Some(Advance::Reached(tout)));
                }
                Ok(None)
            }
            Task::OneStep(_) => {
                if (self.tn - self.tretlast) * self.hh > 0.0 {
                    let t = self.tn;
                    return self.return_at(t, Advance::Step(t)).map(Some);
                }
                Ok(None)
            }
        }
    }

    /// IDAStopTest2: after a successful step.
    fn stop_test_after(&mut self, task: Task) -> Result<Option<Advance>, SolverError> {
        if let Some(a) = self.stop_time_test(task)? {
            return Ok(Some(a));
        }
        match task {
            Task::Normal(tout) => {
                if (self.tn - tout) * self.hh >= 0.0 {
                    self.stats.interpolated_outputs += 1;
                    return self.return_at(tout, Advance::Reached(tout)).map(Some);
                }
                Ok(None)
            }
            Task::OneStep(_) => {
                let t = self.tn;
                self.return_at(t, Advance::Step(t)).map(Some)
            }
        }
    }

    /// Stop-time part shared by both stop tests; shortens h when approaching t_stop.
    fn stop_time_test(&mut self, task: Task) -> Result<Option<Advance>, SolverError> {
        let Some(ts) = self.tstop else {
            return Ok(None);
        };
        if (self.tn - ts) * self.hh > 0.0 {
            return Err(SolverError::BadTime {
                what: "t_stop",
                value: ts,
                t: self.tn,
                reason: "the internal time is already past the stop time",
            });
        }
        let troundoff = 100.0 * UROUND * (self.tn.abs() + self.hh.abs());
        if (self.tn - ts).abs() <= troundoff {
            let tout = task.t_out();
            let to_stop = match task {
                Task::Normal(_) => (tout - ts) * self.hh >= 0.0 || (tout - ts).abs() <= troundoff,
                Task::OneStep(_) => true,
            };
            if to_stop {
                self.tstop = None;
                return self.return_at(ts, Advance::StopTime(ts)).map(Some);
            }
        } else if (self.tn + self.hh - ts) * self.hh > 0.0 {
            self.hh = (ts - self.tn) * (1.0 - 4.0 * UROUND);
            self.stats.steps_cut_by_stop_time += 1;
        }
        Ok(None)
    }

    fn interpolate_checked_into_ret(&mut self, t: f64) -> Result<(), SolverError> {
        let (mut y, mut yp) = (
            std::mem::take(&mut self.y_ret),
            std::mem::take(&mut self.yp_ret),
        );
        let r = self.interpolate_checked(t, &mut y, &mut yp);
        self.y_ret = y;
        self.yp_ret = yp;
        r?;
        self.t_ret = t;
        self.tretlast = t;
        Ok(())
    }

    /// IDAStep: attempts until a step is accepted or recovery is exhausted.
    fn take_step(&mut self) -> Result<(), SolverError> {
        let saved_t = self.tn;
        let (mut ncf, mut nef) = (0usize, 0usize);
        if self.nst == 0 {
            self.kk = 1;
            self.kused = 0;
            self.hused = 0.0;
            self.psi[0] = self.hh;
            self.cj = 1.0 / self.hh;
            self.initial_phase = true;
            self.ns = 0;
        }
        loop {
            let ck = self.set_coeffs();
            self.tn += self.hh;
            if let Some(ts) = self.tstop
                && (self.tn - ts) * self.hh > 0.0
            {
                self.tn = ts;
            }
            self.predict();
            let mut result = self.nonlinear_solve();
            if result.is_ok() {
                result = self.test_error(ck);
            }
            match result {
                Ok(()) => break,
                Err(failure) => {
                    self.restore(saved_t);
                    self.handle_failure(failure, ck, &mut ncf, &mut nef)?;
                    if self.nst == 0 {
                        // IDAReset: φ_1 = h y'_0 follows the new h (ψ_0 still holds the old h)
                        let n = self.n;
                        let eta = self.hh / self.psi[0];
                        for v in &mut self.phi[n..2 * n] {
                            *v *= eta;
                        }
                        self.psi[0] = self.hh;
                        self.stats.initial_step = self.hh;
                    }
                }
            }
        }
        self.complete_step();
        Ok(())
    }

    /// IDASetCoeffs: α, β, γ, σ, ψ for the current h and order; c_j; the error constant ck;
    /// φ → φ* rescaling. Returns ck.
    fn set_coeffs(&mut self) -> f64 {
        let kk = self.kk;
        if self.hh != self.hused || kk != self.kused {
            self.ns = 0;
        }
        self.ns = (self.ns + 1).min(self.kused + 2);
        if kk + 1 >= self.ns {
            self.beta[0] = 1.0;
            self.alpha[0] = 1.0;
            let mut temp1 = self.hh;
            self.gamma[0] = 0.0;
            self.sigma[0] = 1.0;
            for i in 1..=kk {
                let temp2 = self.psi[i - 1];
                self.psi[i - 1] = temp1;
                self.beta[i] = self.beta[i - 1] * self.psi[i - 1] / temp2;
                temp1 = temp2 + self.hh;
                self.alpha[i] = self.hh / temp1;
                self.sigma[i] = i as f64 * self.sigma[i - 1] * self.alpha[i];
                self.gamma[i] = self.gamma[i - 1] + self.alpha[i - 1] / self.hh;
            }
            self.psi[kk] = temp1;
        }
        let (mut alphas, mut alpha0) = (0.0, 0.0);
        for i in 0..kk {
            alphas -= 1.0 / (i + 1) as f64;
            alpha0 -= self.alpha[i];
        }
        self.cjlast = self.cj;
        self.cj = -alphas / self.hh;
        let ck = (self.alpha[kk] + alphas - alpha0).abs().max(self.alpha[kk]);
        if self.ns <= kk {
            let n = self.n;
            for j in self.ns..=kk {
                let b = self.beta[j];
                for v in &mut self.phi[j * n..(j + 1) * n] {
                    *v *= b;
                }
            }
        }
        ck
    }

    /// IDAPredict: y_pred = Σ_{j≤k} φ_j, y'_pred = Σ_{1≤j≤k} γ_j φ_j.
    fn predict(&mut self) {
        let n = self.n;
        let kk = self.kk;
        self.yy_predict.copy_from_slice(&self.phi[..n]);
        self.yp_predict.fill(0.0);
        for j in 1..=kk {
            let g = self.gamma[j];
            let p = &self.phi[j * n..(j + 1) * n];
            for i in 0..n {
                self.yy_predict[i] += p[i];
                self.yp_predict[i] += g * p[i];
            }
        }
    }

    /// Residual at y = y_pred + e, y' = y'_pred + c_j e into `delta`.
    fn newton_residual(&mut self) -> Result<(), StepFailure> {
        for i in 0..self.n {
            self.yy[i] = self.yy_predict[i] + self.ee[i];
            self.yp[i] = self.yp_predict[i] + self.cj * self.ee[i];
        }
        self.stats.residual_evals += 1;
        let started = Instant::now();
        let r = self
            .dae
            .residual(self.tn, &self.yy, &self.yp, &mut self.ws, &mut self.delta);
        self.profile.residual_s += started.elapsed().as_secs_f64();
        match r {
            Ok(()) => {
                if self.delta.iter().all(|v| v.is_finite()) {
                    Ok(())
                } else {
                    Err(StepFailure::Recoverable("residual is not finite".into()))
                }
            }
            Err(EvalError::Recoverable(m)) => Err(StepFailure::Recoverable(m)),
            Err(EvalError::Fatal(m)) => Err(StepFailure::Fatal(SolverError::Model {
                t: self.tn,
                message: m,
            })),
        }
    }

    /// Newton matrix and its LU at the current iterate (idaNlsLSetup); `delta` holds F there.
    fn newton_setup(&mut self) -> Result<(), StepFailure> {
        self.cjold = self.cj;
        self.cjratio = 1.0;
        self.ss = 20.0;
        let reuse = self.opts.reuse_model_jacobian
            && self.jac_parts_valid
            && !self.force_model_jacobian
            && self.jac_age < self.opts.max_jacobian_age;
        self.force_model_jacobian = false;
        if reuse {
            // only c_j changed: re-combine the stored parts, no model evaluation
            self.stats.jacobian_reuses += 1;
            for ((v, a), b) in self.values.iter_mut().zip(&self.fy).zip(&self.fyp) {
                *v = a + self.cj * b;
            }
            self.jcur = false;
        } else {
            self.stats.jacobian_evals += 1;
            let started = Instant::now();
            let r = if self.opts.reuse_model_jacobian {
                let r = self.jac.split_matrices(
                    &self.dae,
                    &mut self.ws,
                    self.tn,
                    &self.yy,
                    &self.yp,
                    &self.delta,
                    self.hh,
                    &self.ewt,
                    &mut self.fy,
                    &mut self.fyp,
                );
                for ((v, a), b) in self.values.iter_mut().zip(&self.fy).zip(&self.fyp) {
                    *v = a + self.cj * b;
                }
                r
            } else {
                self.jac.newton_matrix(
                    &self.dae,
                    &mut self.ws,
                    self.tn,
                    &self.yy,
                    &self.yp,
                    &self.delta,
                    self.cj,
                    self.hh,
                    &self.ewt,
                    &mut self.values,
                )
            };
            self.profile.jacobian_s += started.elapsed().as_secs_f64();
            self.jcur = true;
            match r {
                Ok(evals) => self.stats.jacobian_residual_evals += evals,
                Err(EvalError::Recoverable(m)) => {
                    self.jac_parts_valid = false;
                    return Err(StepFailure::Recoverable(m));
                }
                Err(EvalError::Fatal(m)) => {
                    return Err(StepFailure::Fatal(SolverError::Model {
                        t: self.tn,
                        message: m,
                    }));
                }
            }
            self.jac_parts_valid = self.opts.reuse_model_jacobian;
            self.jac_age = 0;
        }
        self.stats.lu_factorizations += 1;
        let started = Instant::now();
        let factorised = self.lu.factorise(&self.values);
        self.profile.lu_factor_s += started.elapsed().as_secs_f64();
        match factorised {
            Ok(()) => Ok(()),
            Err(LuFailure::StructurallySingular(column)) => {
                Err(StepFailure::Fatal(SolverError::StructurallySingular {
                    column,
                }))
            }
            Err(LuFailure::NonFinite) => {
                // a re-combined matrix may be the culprit: evaluate the model next time
                self.force_model_jacobian = true;
                Err(StepFailure::Convergence)
            }
        }
    }

    /// IDANls + SUNNonlinSol_Newton: modified Newton with the rate test; on a failure with a
    /// stale matrix, one retry with a fresh one.
    fn nonlinear_solve(&mut self) -> Result<(), StepFailure> {
        let mut call_setup = false;
        if self.nst == 0 {
            self.cjold = self.cj;
            self.ss = 20.0;
            call_setup = true;
        }
        self.cjratio = self.cj / self.cjold;
        let temp1 = (1.0 - self.opts.dcj) / (1.0 + self.opts.dcj);
        if self.cjratio < temp1 || self.cjratio > 1.0 / temp1 {
            call_setup = true;
        }
        if self.cj != self.cjlast {
            self.ss = 100.0;
        }
        self.ee.fill(0.0);
        let (mut tried_recombined, mut tried_fresh) = (false, false);
        loop {
            let attempt = self
                .newton_attempt(call_setup)
                .and_then(|()| self.polish_constraints());
            match attempt {
                Ok(()) => {
                    self.jcur = false;
                    for i in 0..self.n {
                        self.yy[i] = self.yy_predict[i] + self.ee[i];
                        self.yp[i] = self.yp_predict[i] + self.cj * self.ee[i];
                    }
                    return Ok(());
                }
                Err(StepFailure::Fatal(e)) => return Err(StepFailure::Fatal(e)),
                Err(f) => {
                    // retry with a fresh matrix when the failure may be the stale one's
                    // (IDA: one retry with a new Jacobian); with
                    // `recombine_before_new_jacobian` and a matrix stale only in c_j, first
                    // re-combined at the current c_j without evaluating the model
                    if !self.jcur && !tried_fresh {
                        let recombine = self.opts.recombine_before_new_jacobian
                            && !tried_recombined
                            && self.opts.reuse_model_jacobian
                            && self.jac_parts_valid
                            && !self.force_model_jacobian
                            && self.cjratio != 1.0;
                        if recombine {
                            tried_recombined = true;
                        } else {
                            tried_fresh = true;
                            self.force_model_jacobian = true;
                        }
                        self.stats.newton_retries += 1;
                        call_setup = true;
                        self.ee.fill(0.0);
                        continue;
                    }
                    return Err(f);
                }
            }
        }
    }

    fn newton_attempt(&mut self, call_setup: bool) -> Result<(), StepFailure> {
        self.newton_residual()?;
        if call_setup {
            self.newton_setup()?;
        }
        let mut m = 0usize;
        loop {
            self.stats.newton_iters += 1;
            for d in &mut self.delta {
                *d = -*d;
            }
            self.stats.linear_solves += 1;
            let started = Instant::now();
            let solved = self.lu.solve_in_place(&mut self.delta);
            self.profile.lu_solve_s += started.elapsed().as_secs_f64();
            if solved.is_err() {
                return Err(StepFailure::Convergence);
            }
            if self.opts.linear_solution_scaling && self.cjratio != 1.0 {
                let s = 2.0 / (1.0 + self.cjratio);
                for d in &mut self.delta {
                    *d *= s;
                }
            }
            for i in 0..self.n {
                self.ee[i] += self.delta[i];
            }
            let delnrm = self.wrms_newton(&self.delta);
            if m == 0 {
                self.oldnrm = delnrm;
                if delnrm <= 1e-4 * self.toldel {
                    return Ok(());
                }
                // a rate factor from earlier steps is trusted only down to this floor
                self.ss = self.ss.max(self.opts.newton_rate_factor_floor);
            } else {
                let rate = (delnrm / self.oldnrm).powf(1.0 / m as f64);
                if rate > RATE_MAX || !rate.is_finite() {
                    return Err(StepFailure::Convergence);
                }
                self.ss = rate / (1.0 - rate);
            }
            if self.ss * delnrm <= self.eps_newt {
                return Ok(());
            }
            m += 1;
            if m >= self.opts.max_newton_iters {
                return Err(StepFailure::Convergence);
            }
            self.newton_residual()?;
        }
    }

    /// Further corrections with the current matrix while a position-constraint row of the
    /// model (`Dae::constraint_rows`) exceeds `constraint_residual_tol`: GGL keeps g(q) = 0 as
    /// a residual row, so after an ordinary Newton solve it holds only to the Newton tolerance.
    fn polish_constraints(&mut self) -> Result<(), StepFailure> {
        let tol = self.opts.constraint_residual_tol;
        if self.dae.constraint_rows().is_empty() || !tol.is_finite() {
            return Ok(());
        }
        for iteration in 0..self.opts.max_constraint_iters {
            self.newton_residual()?;
            let worst = self
                .dae
                .constraint_rows()
                .iter()
                .fold(0.0f64, |m, &i| m.max(self.delta[i].abs()));
            if worst <= tol {
                return Ok(());
            }
            // a stale matrix contracts slowly on the multipliers: after one correction with
            // it, evaluate a fresh one (Newton then converges quadratically)
            if iteration == 1 && !self.jcur {
                self.force_model_jacobian = true;
                self.newton_setup()?;
            }
            self.stats.newton_iters += 1;
            self.stats.constraint_iters += 1;
            for d in &mut self.delta {
                *d = -*d;
            }
            self.stats.linear_solves += 1;
            let started = Instant::now();
            let solved = self.lu.solve_in_place(&mut self.delta);
            self.profile.lu_solve_s += started.elapsed().as_secs_f64();
            if solved.is_err() {
                return Err(StepFailure::Convergence);
            }
            if self.opts.linear_solution_scaling && self.cjratio != 1.0 {
                let s = 2.0 / (1.0 + self.cjratio);
                for d in &mut self.delta {
                    *d *= s;
                }
            }
            for i in 0..self.n {
                self.ee[i] += self.delta[i];
            }
        }
        Ok(())
    }

    /// IDATestError: local error estimates at orders k, k−1, k−2, order-lowering decision,
    /// and the test ck·‖e‖ ≤ 1 (skipped with a fixed step).
    fn test_error(&mut self, ck: f64) -> Result<(), StepFailure> {
        let kk = self.kk;
        let n = self.n;
        let enorm_k = self.wrms_error(&self.ee);
        self.err_k = self.sigma[kk] * enorm_k;
        let terr_k = (kk + 1) as f64 * self.err_k;
        self.knew = kk;
        if kk > 1 {
            for i in 0..n {
                self.tempv[i] = self.phi[kk * n + i] + self.ee[i];
            }
            let enorm_km1 = self.wrms_error(&self.tempv);
            self.err_km1 = self.sigma[kk - 1] * enorm_km1;
            let terr_km1 = kk as f64 * self.err_km1;
            if kk > 2 {
                for i in 0..n {
                    self.tempv[i] += self.phi[(kk - 1) * n + i];
                }
                let enorm_km2 = self.wrms_error(&self.tempv);
                let err_km2 = self.sigma[kk - 2] * enorm_km2;
                let terr_km2 = (kk - 1) as f64 * err_km2;
                if terr_km1.max(terr_km2) <= terr_k {
                    self.knew = kk - 1;
                }
            } else if terr_km1 <= 0.5 * terr_k {
                self.knew = kk - 1;
            }
        }
        if self.opts.fixed_step.is_some() {
            self.knew = kk;
            return Ok(());
        }
        if ck * enorm_k > 1.0 {
            Err(StepFailure::ErrorTest)
        } else {
            Ok(())
        }
    }

    /// IDARestore: undo the ψ shift and the φ* scaling of a failed attempt.
    fn restore(&mut self, saved_t: f64) {
        self.tn = saved_t;
        for j in 1..=self.kk {
            self.psi[j - 1] = self.psi[j] - self.hh;
        }
        if self.ns <= self.kk {
            let n = self.n;
            for j in self.ns..=self.kk {
                let b = 1.0 / self.beta[j];
                for v in &mut self.phi[j * n..(j + 1) * n] {
                    *v *= b;
                }
            }
        }
    }

    /// IDAHandleNFlag: new h (and order) after a failed attempt, or the error to return.
    fn handle_failure(
        &mut self,
        failure: StepFailure,
        ck: f64,
        ncf: &mut usize,
        nef: &mut usize,
    ) -> Result<(), SolverError> {
        self.initial_phase = false;
        let h_before = self.hh;
        let h_min = self.opts.h_min;
        let at_h_min = h_min > 0.0 && h_before.abs() <= h_min * ONEPSM;
        match failure {
            StepFailure::Fatal(e) => return Err(e),
            StepFailure::Convergence | StepFailure::Recoverable(_) => {
                *ncf += 1;
                self.stats.newton_conv_fails += 1;
                let message = match &failure {
                    StepFailure::Recoverable(m) => {
                        self.stats.recoverable_errors += 1;
                        Some(m.clone())
                    }
                    _ => None,
                };
                if self.opts.fixed_step.is_some() || *ncf >= self.opts.max_conv_fails || at_h_min {
                    if at_h_min {
                        return Err(SolverError::MinStep {
                            t: self.tn,
                            h: h_before,
                            h_min,
                            worst: self.worst_components(&self.delta, 1.0, false),
                        });
                    }
                    return Err(match message {
                        Some(message) => SolverError::RepeatedRecoverable {
                            t: self.tn,
                            h: h_before,
                            fails: *ncf,
                            message,
                        },
                        None => SolverError::ConvergenceFailures {
                            t: self.tn,
                            h: h_before,
                            fails: *ncf,
                            worst: self.worst_components(&self.delta, 1.0, false),
                        },
                    });
                }
                let eta = self.opts.eta_cf.max(h_min / self.hh.abs());
                self.hh *= eta;
            }
            StepFailure::ErrorTest => {
                *nef += 1;
                self.stats.error_test_fails += 1;
                if at_h_min || *nef >= self.opts.max_err_test_fails {
                    let worst = self.worst_components(&self.ee, ck, true);
                    if at_h_min {
                        return Err(SolverError::MinStep {
                            t: self.tn,
                            h: h_before,
                            h_min,
                            worst,
                        });
                    }
                    return Err(SolverError::ErrorTestFailures {
                        t: self.tn,
                        h: h_before,
                        fails: *nef,
                        worst,
                    });
                }
                if *nef == 1 {
                    let err_knew = if self.kk == self.knew {
                        self.err_k
                    } else {
                        self.err_km1
                    };
                    self.kk = self.knew;
                    let mut eta = 0.9 * (2.0 * err_knew + 1e-4).powf(-1.0 / (self.kk + 1) as f64);
                    eta = self.opts.eta_min_ef.max(self.opts.eta_low.min(eta));
                    eta = eta.max(h_min / self.hh.abs());
                    self.hh *= eta;
                } else if *nef == 2 {
                    self.kk = self.knew;
                    self.hh *= self.opts.eta_min_ef.max(h_min / self.hh.abs());
                } else {
                    self.kk = 1;
                    self.hh *= self.opts.eta_min_ef.max(h_min / self.hh.abs());
                }
            }
        }
        // round-off floor: a step that does not move t is no step
        let floor = (10.0 * UROUND * self.tn.abs()).max(h_min);
        if self.hh.abs() < floor || self.hh == 0.0 {
            let worst = self.worst_components(&self.ee, ck, true);
            return Err(SolverError::MinStep {
                t: self.tn,
                h: self.hh,
                h_min: floor,
                worst,
            });
        }
        Ok(())
    }

    /// IDACompleteStep: counters, order and step selection, φ update.
    fn complete_step(&mut self) {
        for i in 0..self.n {
            if self.in_error_test[i] {
                let e = self.ee[i] * self.ewt[i];
                self.profile.error_share[i] += e * e;
            }
        }
        self.nst += 1;
        self.stats.steps += 1;
        self.stats.steps_at_order[self.kk.min(MAX_ORDER)] += 1;
        self.jac_age += 1;
        let kdiff = self.kk as isize - self.kused as isize;
        self.kused = self.kk;
        self.hused = self.hh;
        let max_order = self.opts.max_order.min(MAX_ORDER);
        let n = self.n;

        if let Some(h) = self.opts.fixed_step {
            // convergence studies: order ramps up to its target, h never changes
            let target = self.opts.fixed_order.unwrap_or(max_order);
            if self.kk < target {
                self.kk += 1;
            }
            self.hh = h;
        } else {
            if self.knew + 1 == self.kk || self.kk == max_order {
                self.initial_phase = false;
            }
            if self.initial_phase {
                if self.nst > 1 {
                    self.kk += 1;
                    let mut hnew = 2.0 * self.hh;
                    let tmp = hnew.abs() / self.opts.h_max;
                    if tmp > 1.0 {
                        hnew /= tmp;
                    }
                    self.hh = hnew;
                }
            } else {
                #[derive(PartialEq)]
                enum Action {
                    Lower,
                    Maintain,
                    Raise,
                }
                let kk = self.kk;
                let mut err_kp1 = 0.0;
                let action = if self.knew + 1 == kk {
                    Action::Lower
                } else if kk == max_order || kk + 1 >= self.ns || kdiff == 1 {
                    Action::Maintain
                } else {
                    for i in 0..n {
                        self.tempv[i] = self.ee[i] - self.phi[(kk + 1) * n + i];
                    }
                    err_kp1 = self.wrms_error(&self.tempv) / (kk + 2) as f64;
                    let terr_k = (kk + 1) as f64 * self.err_k;
                    let terr_kp1 = (kk + 2) as f64 * err_kp1;
                    if kk == 1 {
                        if terr_kp1 >= 0.5 * terr_k {
                            Action::Maintain
                        } else {
                            Action::Raise
                        }
                    } else {
                        let terr_km1 = kk as f64 * self.err_km1;
                        if terr_km1 <= terr_k.min(terr_kp1) {
                            Action::Lower
                        } else if terr_kp1 >= terr_k {
                            Action::Maintain
                        } else {
                            Action::Raise
                        }
                    }
                };
                let err_knew = match action {
                    Action::Raise => {
                        self.kk += 1;
                        err_kp1
                    }
                    Action::Lower => {
                        self.kk -= 1;
                        self.err_km1
                    }
                    Action::Maintain => self.err_k,
                };
                let mut eta = 1.0;
                let tmp = (2.0 * err_knew + 1e-4).powf(-1.0 / (self.kk + 1) as f64);
                if tmp >= self.opts.eta_max_fx {
                    eta = tmp.min(self.opts.eta_max);
                    eta /= 1f64.max(eta * self.hh.abs() / self.opts.h_max);
                    self.stats.step_increases += 1;
                    self.stats.step_increases_capped += u64::from(eta < tmp);
                } else if tmp <= self.opts.eta_min_fx {
                    self.stats.step_decreases += 1;
                    eta = tmp.min(self.opts.eta_low);
                    eta = eta.max(self.opts.eta_min);
                    eta = eta.max(self.opts.h_min / self.hh.abs());
                }
                self.hh *= eta;
            }
        }

        // save e for a possible order increase, then update φ
        let kused = self.kused;
        if kused < max_order {
            self.phi[(kused + 1) * n..(kused + 2) * n].copy_from_slice(&self.ee);
        }
        for i in 0..n {
            self.phi[kused * n + i] += self.ee[i];
        }
        for j in (0..kused).rev() {
            for i in 0..n {
                self.phi[j * n + i] += self.phi[(j + 1) * n + i];
            }
        }
    }
}
