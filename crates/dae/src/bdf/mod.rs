//! The integrator: variable-order (1–5), variable-step BDF in fixed-leading-coefficient form
//! (Brenan, Campbell & Petzold 1996; the algorithm of SUNDIALS IDA, whose constants and
//! decisions are copied so runs are comparable), with a modified Newton iteration on a sparse
//! LU of dF/dy + c_j dF/dy'.
//!
//! One file per concept: `step.rs` (coefficients, predictor, Newton, error test, step and order
//! selection, failure recovery), `interpolate.rs` (dense output), `roots.rs` (event location), `rebase.rs` (history kept
//! across a continuous mode switch),
//! `initial.rs` (consistent initial conditions); this file holds the state and the public API.

mod initial;
mod interpolate;
mod rebase;
mod roots;
mod step;

pub use initial::InitialCondition;

use crate::error::WeightedComponent;
use crate::jacobian::JacobianEngine;
use crate::linear::LinearSolver;
use crate::{
    Dae, EventAction, Index2NewtonNorm, JacobianSource, SolverError, SolverOptions, SolverProfile,
    SolverStats, Tolerance,
};
use roots::RootFinder;

/// Largest BDF order.
pub(crate) const MAX_ORDER: usize = 5;
/// Unit round-off of f64.
pub(crate) const UROUND: f64 = f64::EPSILON;

/// What ended a call of [`Bdf::solve_to`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SolveOutcome {
    /// `t_out` was reached; `y()` holds the interpolated solution there.
    Reached {
        /// The output time (s).
        t: f64,
    },
    /// The stop time set by [`Bdf::set_stop_time`] was hit exactly (it is then cleared).
    StopTime {
        /// The stop time (s).
        t: f64,
    },
    /// An event whose handler returned [`EventAction::Stop`].
    Stopped {
        /// Event time (s).
        t: f64,
    },
    /// An event was handled and integration may go on (only with
    /// `SolverOptions::return_on_events`).
    Event {
        /// Event time (s).
        t: f64,
        /// What the handler asked for.
        action: EventAction,
    },
}

/// What ended a call of [`Bdf::step`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepOutcome {
    /// One internal step was taken; `y()` holds the solution at its end.
    Step {
        /// End of the step (s).
        t: f64,
    },
    /// The stop time was hit exactly (it is then cleared).
    StopTime {
        /// The stop time (s).
        t: f64,
    },
    /// An event was located and handled.
    Event {
        /// Event time (s).
        t: f64,
        /// What the handler asked for.
        action: EventAction,
    },
}

/// Result of the internal driver (IDASolve's returns).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Advance {
    Reached(f64),
    Step(f64),
    Root(f64),
    StopTime(f64),
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Task {
    /// Integrate to t_out and interpolate there (IDA_NORMAL).
    Normal(f64),
    /// One internal step; the argument only sets the first step size (IDA_ONE_STEP).
    OneStep(f64),
}

impl Task {
    fn t_out(self) -> f64 {
        match self {
            Task::Normal(t) | Task::OneStep(t) => t,
        }
    }
}

/// Why a step attempt failed (IDA's `nflag` values).
#[derive(Clone, Debug, PartialEq)]
enum StepFailure {
    /// Newton did not converge (rate > 0.9, too many iterations, singular matrix).
    Convergence,
    /// The model returned `Recoverable` during the Newton iteration or the Jacobian.
    Recoverable(String),
    /// The local error test failed.
    ErrorTest,
    /// Unrecoverable.
    Fatal(SolverError),
}

/// A variable-order BDF integrator for one [`Dae`].
///
/// The solver owns the model (pass `&model` to borrow it), one workspace of the model, and
/// every buffer it needs; nothing is allocated per step.
pub struct Bdf<D: Dae> {
    dae: D,
    ws: D::Workspace,
    opts: SolverOptions,
    n: usize,
    atol: Vec<f64>,
    in_error_test: Vec<bool>,
    is_differential: Vec<bool>,
    any_suppressed: bool,

    lu: LinearSolver,
    jac: JacobianEngine,
    values: Vec<f64>,
    /// Stored dF/dy and dF/dy' (when `reuse_model_jacobian`).
    fy: Vec<f64>,
    fyp: Vec<f64>,
    /// The stored parts belong to the current mode and history.
    jac_parts_valid: bool,
    /// Steps since the model Jacobian was evaluated.
    jac_age: u64,
    /// The next matrix refresh must evaluate the model.
    force_model_jacobian: bool,

    // BDF history and coefficients (IDA's names)
    phi: Vec<f64>,
    psi: [f64; MAX_ORDER + 1],
    alpha: [f64; MAX_ORDER + 1],
    beta: [f64; MAX_ORDER + 1],
    sigma: [f64; MAX_ORDER + 1],
    gamma: [f64; MAX_ORDER + 1],
    kk: usize,
    kused: usize,
    knew: usize,
    initial_phase: bool,
    ns: usize,
    hh: f64,
    hused: f64,
    tn: f64,
    cj: f64,
    cjlast: f64,
    cjold: f64,
    cjratio: f64,
    ss: f64,
    oldnrm: f64,
    eps_newt: f64,
    toldel: f64,
    jcur: bool,
    /// Steps since the last `init`/`reinit` (IDA's nst, which drives start-up logic).
    nst: u64,
    /// The next `advance` call is the first since `init`/`reinit`.
    first_call: bool,
    /// Cap on the first step after an event restart (the step used before the event).
    h_restart_cap: Option<f64>,
    err_k: f64,
    err_km1: f64,

    // work vectors
    ewt: Vec<f64>,
    yy: Vec<f64>,
    yp: Vec<f64>,
    yy_predict: Vec<f64>,
    yp_predict: Vec<f64>,
    ee: Vec<f64>,
    delta: Vec<f64>,
    tempv: Vec<f64>,

    initialised: bool,
    tstop: Option<f64>,
    tretlast: f64,
    t_ret: f64,
    y_ret: Vec<f64>,
    yp_ret: Vec<f64>,
    last_fired: Vec<i8>,
    roots: RootFinder,
    stats: SolverStats,
    profile: SolverProfile,
}

impl<D: Dae> Bdf<D> {
    /// A solver for `dae` with `options`: checks the model and the options, colours the pattern
    /// and runs the symbolic LU once. Call [`Bdf::init`] next.
    pub fn new(dae: D, options: SolverOptions) -> Result<Self, SolverError> {
        let n = dae.dim();
        if n == 0 {
            return Err(SolverError::BadModel("the DAE has no unknowns".into()));
        }
        let kinds = dae.var_kinds();
        if kinds.len() != n {
            return Err(SolverError::BadModel(format!(
                "var_kinds has length {} but the DAE has {n} unknowns",
                kinds.len()
            )));
        }
        let pattern = dae.pattern();
        if pattern.dim() != n {
            return Err(SolverError::BadModel(format!(
                "the pattern is {0} × {0} but the DAE has {n} unknowns",
                pattern.dim()
            )));
        }
        options.validate(n)?;
        let analytic = match options.jacobian {
            JacobianSource::Auto => dae.has_analytic_jacobian(),
            JacobianSource::Analytic => {
                if !dae.has_analytic_jacobian() {
                    return Err(SolverError::InvalidOption {
                        field: "jacobian",
                        value: "Analytic".into(),
                        allowed: "Auto or FiniteDifference: the model has no analytic Jacobian",
                    });
                }
                true
            }
            JacobianSource::FiniteDifference => false,
        };
        let atol = match &options.atol {
            Tolerance::Scalar(a) => vec![*a; n],
            Tolerance::PerComponent(v) => v.clone(),
        };
        let in_error_test: Vec<bool> = kinds.iter().map(|k| k.in_error_test()).collect();
        let is_differential: Vec<bool> = kinds.iter().map(|k| k.is_differential()).collect();
        let any_suppressed = in_error_test.iter().any(|b| !b);
        let lu = LinearSolver::new(pattern, options.linear_solver)?;
        let jac = JacobianEngine::new(pattern, dae.derivative_pattern(), analytic);
        let nnz = pattern.nnz();
        let split = options.reuse_model_jacobian;
        let n_roots = dae.num_roots();
        let ws = dae.workspace();
        let mut stats = SolverStats {
            jacobian_colours: jac.colours(),
            jacobian_derivative_colours: jac.derivative_colours(),
            ..SolverStats::default()
        };
        stats.current_order = 1;
        stats.root_firings = vec![0; n_roots];
        Ok(Self {
            ws,
            opts: options,
            n,
            atol,
            in_error_test,
            is_differential,
            any_suppressed,
            lu,
            jac,
            values: vec![0.0; nnz],
            fy: if split { vec![0.0; nnz] } else { Vec::new() },
            fyp: if split { vec![0.0; nnz] } else { Vec::new() },
            jac_parts_valid: false,
            jac_age: 0,
            force_model_jacobian: false,
            phi: vec![0.0; (MAX_ORDER + 1) * n],
            psi: [0.0; MAX_ORDER + 1],
            alpha: [0.0; MAX_ORDER + 1],
            beta: [0.0; MAX_ORDER + 1],
            sigma: [0.0; MAX_ORDER + 1],
            gamma: [0.0; MAX_ORDER + 1],
            kk: 0,
            kused: 0,
            knew: 0,
            initial_phase: true,
            ns: 0,
            hh: 0.0,
            hused: 0.0,
            tn: 0.0,
            cj: 0.0,
            cjlast: 0.0,
            cjold: 0.0,
            cjratio: 1.0,
            ss: 20.0,
            oldnrm: 0.0,
            eps_newt: 0.33,
            toldel: 0.33e-4,
            jcur: false,
            nst: 0,
            first_call: true,
            h_restart_cap: None,
            err_k: 0.0,
            err_km1: 0.0,
            ewt: vec![0.0; n],
            yy: vec![0.0; n],
            yp: vec![0.0; n],
            yy_predict: vec![0.0; n],
            yp_predict: vec![0.0; n],
            ee: vec![0.0; n],
            delta: vec![0.0; n],
            tempv: vec![0.0; n],
            initialised: false,
            tstop: None,
            tretlast: 0.0,
            t_ret: 0.0,
            y_ret: vec![0.0; n],
            yp_ret: vec![0.0; n],
            last_fired: vec![0; n_roots],
            roots: RootFinder::new(n_roots),
            stats,
            profile: SolverProfile {
                error_share: vec![0.0; n],
                ..Default::default()
            },
            dae,
        })
    }

    /// Sets the initial state (t0, y0, y'0). The values should be consistent
    /// (F(t0, y0, y'0) ≈ 0); [`Bdf::calc_ic`] computes consistent values from a partial guess.
    pub fn init(&mut self, t0: f64, y0: &[f64], yp0: &[f64]) -> Result<(), SolverError> {
        self.check_state_input(t0, y0, yp0)?;
        self.set_initial_state(t0, y0, yp0)?;
        self.tstop = None;
        self.roots.reset_directions();
        Ok(())
    }

    /// Starts from a known equidistant history instead of a single point, for convergence
    /// studies of the fixed-order, fixed-step method: `past[j]` = y(t − j·h), j = 0..=k, and the
    /// options must have `fixed_step = Some(h)` and `fixed_order = Some(k)`. The history becomes
    /// the backward differences φ_j = ∇^j y_n of the constant-step BDF.
    pub fn init_with_history(
        &mut self,
        t: f64,
        h: f64,
        past: &[Vec<f64>],
    ) -> Result<(), SolverError> {
        let k = past.len().saturating_sub(1);
        if self.opts.fixed_step != Some(h) || self.opts.fixed_order != Some(k) || k == 0 {
            return Err(SolverError::InvalidOption {
                field: "fixed_step / fixed_order",
                value: format!(
                    "{:?} / {:?} with h = {h} and {} past values",
                    self.opts.fixed_step,
                    self.opts.fixed_order,
                    past.len()
                ),
                allowed: "fixed_step = Some(h) and fixed_order = Some(past.len() - 1) >= 1",
            });
        }
        for p in past {
            self.check_state_input(t, p, p)?;
        }
        let n = self.n;
        self.set_initial_state(t, &past[0], &past[0])?;
        // φ_j = Σ_i (−1)^i C(j, i) y_{n−i}
        for j in 0..=k {
            let dst = &mut self.phi[j * n..(j + 1) * n];
            dst.fill(0.0);
            let mut binom = 1.0;
            for (i, p) in past.iter().enumerate().take(j + 1) {
                let c = if i % 2 == 0 { binom } else { -binom };
                for (d, v) in dst.iter_mut().zip(p) {
                    *d += c * v;
                }
                binom = binom * (j - i) as f64 / (i + 1) as f64;
            }
        }
        for i in 0..=MAX_ORDER {
            self.psi[i] = (i + 1) as f64 * h;
        }
        self.kk = k;
        self.kused = k;
        self.knew = k;
        self.hh = h;
        self.hused = h;
        self.ns = 0;
        self.nst = k as u64;
        self.initial_phase = false;
        self.cj = 0.0;
        self.cjold = 0.0;
        self.first_call = true;
        let (mut y, mut yp) = (
            std::mem::take(&mut self.y_ret),
            std::mem::take(&mut self.yp_ret),
        );
        self.interpolate_unchecked(t, &mut y, &mut yp);
        self.y_ret = y;
        self.yp_ret = yp;
        Ok(())
    }

    /// Restarts at order 1 from (t, y, y') after a discontinuity the caller knows about (a
    /// changed input, a mode switched by hand): the BDF history is dropped, counters and the
    /// stop time are kept. Call [`Bdf::calc_ic`] afterwards if the values are not consistent.
    pub fn reinit(&mut self, t: f64, y: &[f64], yp: &[f64]) -> Result<(), SolverError> {
        if !self.initialised {
            return Err(SolverError::NotInitialised);
        }
        self.check_state_input(t, y, yp)?;
        if let Some(ts) = self.tstop
            && ts <= t
        {
            self.tstop = None;
        }
        self.set_initial_state(t, y, yp)?;
        self.stats.restarts += 1;
        Ok(())
    }

    /// Integration stops exactly at `t_stop` (the step is shortened to land on it); `solve_to`
    /// and `step` then return `StopTime`. Cleared when reached (IDASetStopTime).
    pub fn set_stop_time(&mut self, t_stop: f64) -> Result<(), SolverError> {
        if !self.initialised {
            return Err(SolverError::NotInitialised);
        }
        if !t_stop.is_finite() || t_stop <= self.tn {
            return Err(SolverError::BadTime {
                what: "t_stop",
                value: t_stop,
                t: self.tn,
                reason: "must be finite and after the internal time",
            });
        }
        self.tstop = Some(t_stop);
        Ok(())
    }

    /// Removes the stop time.
    pub fn clear_stop_time(&mut self) {
        self.tstop = None;
    }

    /// Only roots crossing in these directions are reported: +1 rising, −1 falling, 0 both
    /// (IDASetRootDirection). Length = `Dae::num_roots`.
    pub fn set_root_directions(&mut self, directions: &[i8]) -> Result<(), SolverError> {
        if directions.len() != self.roots.len() {
            return Err(SolverError::WrongLength {
                what: "root directions",
                got: directions.len(),
                expected: self.roots.len(),
            });
        }
        self.roots.set_directions(directions);
        Ok(())
    }

    /// Integrates to `t_out` (> current time) and leaves the interpolated solution at the
    /// returned time in [`Bdf::y`] / [`Bdf::yp`]. Events are located, handed to
    /// [`Dae::handle_event`] and acted upon on the way.
    pub fn solve_to(&mut self, t_out: f64) -> Result<SolveOutcome, SolverError> {
        if !self.initialised {
            return Err(SolverError::NotInitialised);
        }
        if !t_out.is_finite() || t_out < self.t_ret {
            return Err(SolverError::BadTime {
                what: "t_out",
                value: t_out,
                t: self.t_ret,
                reason: "must be finite and not before the last output time (integration runs forward)",
            });
        }
        if t_out == self.t_ret {
            return Ok(SolveOutcome::Reached { t: t_out });
        }
        loop {
            match self.advance(Task::Normal(t_out))? {
                Advance::Reached(t) => return Ok(SolveOutcome::Reached { t }),
                Advance::StopTime(t) => return Ok(SolveOutcome::StopTime { t }),
                Advance::Step(_) => unreachable!("normal mode does not return single steps"),
                Advance::Root(t) => {
                    let action = self.process_event(t, t_out)?;
                    if action == EventAction::Stop {
                        return Ok(SolveOutcome::Stopped { t });
                    }
                    if self.opts.return_on_events {
                        return Ok(SolveOutcome::Event { t, action });
                    }
                    if t >= t_out {
                        return Ok(SolveOutcome::Reached { t });
                    }
                }
            }
        }
    }

    /// Takes one internal step (or stops at an event or the stop time). `t_end` is the end of
    /// the run: it only sets the first step size (IDA_ONE_STEP's tout).
    pub fn step(&mut self, t_end: f64) -> Result<StepOutcome, SolverError> {
        if !self.initialised {
            return Err(SolverError::NotInitialised);
        }
        if !t_end.is_finite() || t_end <= self.tn {
            return Err(SolverError::BadTime {
                what: "t_end",
                value: t_end,
                t: self.tn,
                reason: "must be finite and after the internal time",
            });
        }
        match self.advance(Task::OneStep(t_end))? {
            Advance::Step(t) | Advance::Reached(t) => Ok(StepOutcome::Step { t }),
            Advance::StopTime(t) => Ok(StepOutcome::StopTime { t }),
            Advance::Root(t) => {
                let action = self.process_event(t, t_end)?;
                Ok(StepOutcome::Event { t, action })
            }
        }
    }

    /// Dense output: y(t) and y'(t) from the BDF interpolating polynomial of the last step,
    /// for t in [t_n − h_last, t_n] (IDAGetSolution). Slices of length n.
    pub fn interpolate(
        &self,
        t: f64,
        y_out: &mut [f64],
        yp_out: &mut [f64],
    ) -> Result<(), SolverError> {
        if !self.initialised {
            return Err(SolverError::NotInitialised);
        }
        for (what, len) in [("y_out", y_out.len()), ("yp_out", yp_out.len())] {
            if len != self.n {
                return Err(SolverError::WrongLength {
                    what,
                    got: len,
                    expected: self.n,
                });
            }
        }
        self.interpolate_checked(t, y_out, yp_out)
    }

    /// Time of the current output (the last returned time).
    pub fn t(&self) -> f64 {
        self.t_ret
    }
    /// Solution at [`Bdf::t`].
    pub fn y(&self) -> &[f64] {
        &self.y_ret
    }
    /// Derivative at [`Bdf::t`].
    #[allow(clippy::misnamed_getters)]
    pub fn yp(&self) -> &[f64] {
        &self.yp_ret
    }
    /// Internal time t_n reached by the last step (≥ [`Bdf::t`]).
    pub fn t_internal(&self) -> f64 {
        self.tn
    }
    /// Work counters since [`Bdf::new`].
    pub fn stats(&self) -> SolverStats {
        let mut s = self.stats.clone();
        s.last_order = self.kused;
        s.current_order = self.kk.max(1);
        s.last_step = self.hused;
        s.current_step = self.hh;
        s
    }
    /// Wall time per solver part and error-test shares per component since [`Bdf::new`].
    pub fn profile(&self) -> &SolverProfile {
        &self.profile
    }
    /// The model.
    pub fn dae(&self) -> &D {
        &self.dae
    }
    /// The model's workspace (discrete modes live here). After changing a mode by hand, call
    /// [`Bdf::reinit`].
    pub fn workspace(&self) -> &D::Workspace {
        &self.ws
    }
    /// Mutable access to the model's workspace.
    pub fn workspace_mut(&mut self) -> &mut D::Workspace {
        &mut self.ws
    }
    /// Root functions that fired at the last event: +1 rising, −1 falling, 0 not.
    pub fn last_roots_fired(&self) -> &[i8] {
        &self.last_fired
    }
    /// The options in force.
    pub fn options(&self) -> &SolverOptions {
        &self.opts
    }
    /// Whether the Newton matrix is factorised densely (see `SolverOptions::linear_solver`).
    pub fn uses_dense_lu(&self) -> bool {
        self.lu.is_dense()
    }
    /// Number of unknowns.
    pub fn dim(&self) -> usize {
        self.n
    }

    // ----- internal helpers shared by the submodules -----

    fn check_state_input(&self, t: f64, y: &[f64], yp: &[f64]) -> Result<(), SolverError> {
        if !t.is_finite() {
            return Err(SolverError::BadTime {
                what: "t0",
                value: t,
                t: self.tn,
                reason: "must be finite",
            });
        }
        for (what, v) in [("y0", y), ("yp0", yp)] {
            if v.len() != self.n {
                return Err(SolverError::WrongLength {
                    what,
                    got: v.len(),
                    expected: self.n,
                });
            }
            if let Some((index, &value)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(SolverError::NonFinite { what, index, value });
            }
        }
        Ok(())
    }

    /// IDAInit / IDAReInit: history of order 0 at (t, y, y').
    fn set_initial_state(&mut self, t: f64, y: &[f64], yp: &[f64]) -> Result<(), SolverError> {
        let n = self.n;
        self.phi[..n].copy_from_slice(y);
        self.phi[n..2 * n].copy_from_slice(yp);
        self.tn = t;
        self.tretlast = t;
        self.t_ret = t;
        self.y_ret.copy_from_slice(y);
        self.yp_ret.copy_from_slice(yp);
        self.nst = 0;
        self.kk = 0;
        self.kused = 0;
        self.hused = 0.0;
        self.first_call = true;
        self.initial_phase = true;
        self.jcur = false;
        self.jac_parts_valid = false;
        self.initialised = true;
        self.roots.clear_found();
        self.update_weights_from(0)?;
        Ok(())
    }

    /// Error weights W_i = 1/(rtol |y_i| + atol_i) from phi[j] (IDAEwtSet).
    fn update_weights_from(&mut self, j: usize) -> Result<(), SolverError> {
        let n = self.n;
        let y = &self.phi[j * n..(j + 1) * n];
        for i in 0..n {
            let tol = self.opts.rtol * y[i].abs() + self.atol[i];
            if tol <= 0.0 {
                return Err(SolverError::InvalidOption {
                    field: "atol",
                    value: format!("atol[{i}] = {} while y[{i}] = {}", self.atol[i], y[i]),
                    allowed: "> 0 wherever rtol·|y| can vanish",
                });
            }
            self.ewt[i] = 1.0 / tol;
        }
        Ok(())
    }

    /// WRMS norm over all components (N_VWrmsNorm).
    fn wrms(&self, x: &[f64]) -> f64 {
        let s: f64 = x
            .iter()
            .zip(&self.ewt)
            .map(|(a, w)| (a * w) * (a * w))
            .sum();
        (s / self.n as f64).sqrt()
    }

    /// Norm of a Newton correction (IDA's full WRMS norm, with the index-2 multipliers treated
    /// as `SolverOptions::index2_newton_norm` says).
    fn wrms_newton(&self, x: &[f64]) -> f64 {
        let scale = match self.opts.index2_newton_norm {
            _ if !self.any_suppressed => return self.wrms(x),
            Index2NewtonNorm::Full => return self.wrms(x),
            Index2NewtonNorm::ScaledByStep => self.hh.abs(),
            Index2NewtonNorm::Excluded => 0.0,
        };
        let s: f64 = x
            .iter()
            .zip(&self.ewt)
            .zip(&self.in_error_test)
            .map(|((a, w), m)| {
                let e = if *m { a * w } else { a * w * scale };
                e * e
            })
            .sum();
        (s / self.n as f64).sqrt()
    }

    /// WRMS norm over the components in the error test, divided by n (N_VWrmsNormMask with
    /// IDASetSuppressAlg for the `AlgebraicIndex2` unknowns).
    fn wrms_error(&self, x: &[f64]) -> f64 {
        if !self.any_suppressed {
            return self.wrms(x);
        }
        let s: f64 = x
            .iter()
            .zip(&self.ewt)
            .zip(&self.in_error_test)
            .filter(|(_, m)| **m)
            .map(|((a, w), _)| (a * w) * (a * w))
            .sum();
        (s / self.n as f64).sqrt()
    }

    /// The `count` components of `x` with the largest weighted magnitude.
    fn worst_components(
        &self,
        x: &[f64],
        scale: f64,
        only_error_test: bool,
    ) -> Vec<WeightedComponent> {
        let mut v: Vec<WeightedComponent> = x
            .iter()
            .zip(&self.ewt)
            .enumerate()
            .filter(|(i, _)| !only_error_test || self.in_error_test[*i])
            .map(|(index, (a, w))| WeightedComponent {
                index,
                weighted_error: (a * w * scale).abs(),
            })
            .collect();
        v.sort_by(|a, b| b.weighted_error.total_cmp(&a.weighted_error));
        v.truncate(5);
        v
    }

    /// Hands a located root to the model and acts on its answer.
    fn process_event(&mut self, t: f64, t_out: f64) -> Result<EventAction, SolverError> {
        let started = std::time::Instant::now();
        let r = self.process_event_untimed(t, t_out);
        self.profile.events_s += started.elapsed().as_secs_f64();
        r
    }

    fn process_event_untimed(&mut self, t: f64, t_out: f64) -> Result<EventAction, SolverError> {
        self.stats.events += 1;
        self.last_fired.copy_from_slice(self.roots.fired());
        for (count, &f) in self.stats.root_firings.iter_mut().zip(&self.last_fired) {
            *count += u64::from(f != 0);
        }
        // y_ret / yp_ret hold the interpolated state at t (set by the driver)
        self.tempv.copy_from_slice(&self.y_ret);
        self.delta.copy_from_slice(&self.yp_ret);
        let action = self
            .dae
            .handle_event(
                t,
                &mut self.y_ret,
                &mut self.yp_ret,
                &self.last_fired,
                &mut self.ws,
            )
            .map_err(|e| SolverError::Model {
                t,
                message: e.to_string(),
            })?;
        let changed = self.tempv != self.y_ret || self.delta != self.yp_ret;
        match action {
            EventAction::Stop => {}
            EventAction::Continue if !changed => {}
            EventAction::ContinueSwitched if !changed && self.kused > 0 && self.hused > 0.0 => {
                self.rebase_history(t)?;
                self.stats.continuous_switches += 1;
            }
            EventAction::Continue
            | EventAction::ContinueSwitched
            | EventAction::Restart
            | EventAction::RestartConsistent => {
                let cap = self.hused;
                self.tempv.copy_from_slice(&self.y_ret);
                self.delta.copy_from_slice(&self.yp_ret);
                let (y, yp) = (
                    std::mem::take(&mut self.tempv),
                    std::mem::take(&mut self.delta),
                );
                let parts_valid = self.jac_parts_valid;
                let r = self.set_initial_state(t, &y, &yp);
                self.jac_parts_valid = parts_valid && self.opts.keep_jacobian_across_events;
                self.tempv = y;
                self.delta = yp;
                r?;
                self.stats.restarts += 1;
                self.h_restart_cap = (cap > 0.0).then_some(cap);
                if action != EventAction::RestartConsistent {
                    let t_next = if t_out > t {
                        t_out
                    } else {
                        t + cap.max(1e-6 * t.abs().max(1.0))
                    };
                    match self.calc_ic(InitialCondition::AlgebraicAndDerivatives, t_next) {
                        Ok(()) => {}
                        // index-2 structure (singular algebraic block): restart from the
                        // values as given, counted in `SolverStats::event_ic_failures`, or
                        // fail if the options say so
                        Err(e @ SolverError::InitialConditions { .. }) => {
                            self.stats.event_ic_failures += 1;
                            if self.opts.fail_on_event_ic_failure {
                                return Err(e);
                            }
                            // (calc_ic works on copies: the history still holds the
                            // handler's values)
                        }
                        Err(e) => return Err(e),
                    }
                }
            }
        }
        Ok(action)
    }
}
