//! Work counters of a run, with IDA's meanings (IDA's names in parentheses).

/// Counters accumulated since [`crate::Bdf::new`] (they survive `reinit` and events).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SolverStats {
    /// Accepted steps (IDA: `nst`).
    pub steps: u64,
    /// Residual evaluations by the Newton iteration and the initialisation (IDA: `nre`).
    pub residual_evals: u64,
    /// Residual evaluations spent on finite-difference Jacobians (IDA: `nreDQ`).
    pub jacobian_residual_evals: u64,
    /// Newton matrix evaluations (analytic or finite-difference) (IDA: `nje`).
    pub jacobian_evals: u64,
    /// Matrix refreshes that re-combined the stored dF/dy, dF/dy' for a new c_j instead of
    /// evaluating the model.
    pub jacobian_reuses: u64,
    /// Numeric LU factorisations (the symbolic one is done once in `new`) (IDA: `nsetups`).
    pub lu_factorizations: u64,
    /// Triangular solves with the LU factors.
    pub linear_solves: u64,
    /// Newton iterations (IDA: `nni`).
    pub newton_iters: u64,
    /// Of `newton_iters`, the corrections made after convergence to bring position-constraint
    /// rows below `SolverOptions::constraint_residual_tol`.
    pub constraint_iters: u64,
    /// Step attempts whose Newton iteration failed with a stale matrix and was retried with
    /// a refreshed one (not counted in `newton_conv_fails` when the retry converged).
    pub newton_retries: u64,
    /// Newton convergence failures, including recoverable model errors (IDA: `ncfn`).
    pub newton_conv_fails: u64,
    /// Local error-test failures (IDA: `netf`).
    pub error_test_fails: u64,
    /// Recoverable model errors that made the solver back off.
    pub recoverable_errors: u64,
    /// Root-function evaluations (IDA: `nge`).
    pub root_evals: u64,
    /// Events located and handed to the model.
    pub events: u64,
    /// Restarts at order 1 (events with `Restart*` and calls of `reinit`).
    pub restarts: u64,
    /// Events whose handler switched a mode continuously (`EventAction::ContinueSwitched`):
    /// the BDF history, order and step were kept.
    pub continuous_switches: u64,
    /// Restarts after an event (`EventAction::Restart`) whose consistent re-initialisation
    /// failed with `SolverError::InitialConditions` and that went on from the values as
    /// given (the model's handler left them consistent, e.g. an index-2 multibody state the
    /// initialisation cannot treat): counted so a run can report it.
    pub event_ic_failures: u64,
    /// Per root function (indexed as `Dae::root_names`): how many located events it fired in.
    pub root_firings: Vec<u64>,
    /// Newton iterations of the consistent initialisation.
    pub ic_newton_iters: u64,
    /// Colours (= residual evaluations per FD Jacobian); 0 with an analytic Jacobian.
    pub jacobian_colours: usize,
    /// Residual evaluations of the y' pass when dF/dy and dF/dy' are evaluated separately
    /// (`SolverOptions::reuse_model_jacobian`): the colours of [`crate::Dae::derivative_pattern`]
    /// if the model gives it, else `jacobian_colours`; 0 with an analytic Jacobian.
    pub jacobian_derivative_colours: usize,
    /// Order used on the last step (IDA: `kused`).
    pub last_order: usize,
    /// Order to be tried on the next step (IDA: `kk`).
    pub current_order: usize,
    /// Size of the first step (s) (IDA: `h0u`).
    pub initial_step: f64,
    /// Size of the last step (s) (IDA: `hused`).
    pub last_step: f64,
    /// Size of the next step to be tried (s) (IDA: `hh`).
    pub current_step: f64,
    /// Accepted steps per BDF order used (index = order, 1..=5; IDA has no such counter).
    pub steps_at_order: [u64; 6],
    /// Accepted steps after which the step size grew (the estimate reached `eta_max_fx`).
    pub step_increases: u64,
    /// Of `step_increases`, those where `eta_max` or `h_max` limited the growth.
    pub step_increases_capped: u64,
    /// Accepted steps after which the step size was reduced (estimate below `eta_min_fx`).
    pub step_decreases: u64,
    /// Step attempts shortened to land on the stop time (`Bdf::set_stop_time`).
    pub steps_cut_by_stop_time: u64,
    /// Output times served by interpolation inside the last step (`solve_to` stepping past
    /// t_out, IDA_NORMAL), without shortening any step.
    pub interpolated_outputs: u64,
}

impl std::fmt::Display for SolverStats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "steps {} | res {} (+{} FD) | jac {} | LU {} | Newton {} (retries {}) | conv fails {} | err fails {} | roots {} | events {} (restarts {}, continuous {}, IC failed {}) | steps at order 1–5 {:?} | h up {} (capped {}), down {} | stop-time cuts {} | interpolated outputs {}",
            self.steps,
            self.residual_evals,
            self.jacobian_residual_evals,
            self.jacobian_evals,
            self.lu_factorizations,
            self.newton_iters,
            self.newton_retries,
            self.newton_conv_fails,
            self.error_test_fails,
            self.root_evals,
            self.events,
            self.restarts,
            self.continuous_switches,
            self.event_ic_failures,
            &self.steps_at_order[1..],
            self.step_increases,
            self.step_increases_capped,
            self.step_decreases,
            self.steps_cut_by_stop_time,
            self.interpolated_outputs
        )
    }
}

/// Where the wall time of a run went, and which components set the step size: filled by
/// every [`crate::Bdf`] (timers cost two clock reads per timed call, the error sums one
/// multiply-add per component and accepted step). Not part of [`SolverStats`], whose
/// counters are deterministic.
#[derive(Clone, Debug, Default)]
pub struct SolverProfile {
    /// Wall time in residual evaluations of the Newton iteration (s).
    pub residual_s: f64,
    /// Wall time in finite-difference or analytic model Jacobians (s).
    pub jacobian_s: f64,
    /// Wall time in numeric LU factorisations (s).
    pub lu_factor_s: f64,
    /// Wall time in triangular solves (s).
    pub lu_solve_s: f64,
    /// Wall time in event handling: the model's handler and the consistent re-initialisation
    /// after a restart, with its own matrices (s).
    pub events_s: f64,
    /// Wall time in root-function evaluations (event detection and location) (s).
    pub roots_s: f64,
    /// Per component, Σ over accepted steps of (e_i · w_i)², e the local error estimate at the
    /// step's order and w the error weight: the components with the largest sums are those
    /// the error test (‖e‖_WRMS ≤ 1) is spent on.
    pub error_share: Vec<f64>,
}

impl SolverProfile {
    /// The `count` components with the largest share of the error sums, as (index, fraction
    /// of the total), largest first.
    pub fn worst_error_components(&self, count: usize) -> Vec<(usize, f64)> {
        let total: f64 = self.error_share.iter().sum();
        let mut v: Vec<(usize, f64)> = self
            .error_share
            .iter()
            .enumerate()
            .map(|(i, s)| (i, if total > 0.0 { s / total } else { 0.0 }))
            .collect();
        v.sort_by(|a, b| b.1.total_cmp(&a.1));
        v.truncate(count);
        v
    }
}

impl std::fmt::Display for SolverProfile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "residual {:.2} s | jacobian {:.2} s | LU factor {:.2} s | LU solve {:.2} s | events {:.2} s | roots {:.2} s",
            self.residual_s,
            self.jacobian_s,
            self.lu_factor_s,
            self.lu_solve_s,
            self.events_s,
            self.roots_s
        )
    }
}
