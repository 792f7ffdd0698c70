//! The contract between a model and the integrator: a DAE in residual form
//! F(t, y, y') = 0 (thesis Eq. 1.3 once the vehicle is assembled).

use crate::Pattern;

/// Role of an unknown in the local error test and in consistent initialisation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarKind {
    /// y' appears in the residual; kept in the error test.
    Differential,
    /// Index-1 algebraic unknown (y' absent): kept in the error test (IDA's advice for index 1).
    Algebraic,
    /// Lagrange or GGL multiplier of an index-2 formulation: excluded from the error test.
    AlgebraicIndex2,
}

impl VarKind {
    /// Whether the unknown's derivative enters the residual.
    pub fn is_differential(self) -> bool {
        matches!(self, VarKind::Differential)
    }
    /// Whether the unknown takes part in the local error test.
    pub fn in_error_test(self) -> bool {
        !matches!(self, VarKind::AlgebraicIndex2)
    }
}

/// Failure of a model evaluation.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EvalError {
    /// The trial point is outside the model's domain (e.g. a chamber pressure ≤ 0): the integrator
    /// cuts the step and tries again.
    #[error("recoverable model error: {0}")]
    Recoverable(String),
    /// The model cannot go on: the run stops with this message.
    #[error("fatal model error: {0}")]
    Fatal(String),
}

/// What the integrator must do after [`Dae::handle_event`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EventAction {
    /// Nothing changed that invalidates the BDF history; integration continues.
    Continue,
    /// The discrete mode or the state changed: recompute consistent initial values and
    /// restart the BDF at order 1.
    Restart,
    /// The discrete mode or the state changed and the model has already made `y`, `y'`
    /// consistent (e.g. its own kinematic projection of an index-2 multibody state): restart
    /// the BDF at order 1 from the values as given, without the solver's initialisation.
    RestartConsistent,
    /// The discrete mode changed but the residual is continuous across the switch: the
    /// switched term vanishes at the root (a valve zone opening or closing at the edge of its
    /// dead band, where the flow characteristic is zero, thesis Fig. 2.22). y and y' stay
    /// consistent, so no re-initialisation is needed and the BDF history is kept: the solver
    /// moves back from t_n to the event time on the interpolating polynomial of the last step
    /// (which held in the old mode up to the event) and goes on from there in the new mode
    /// with the same order and step size. The handler must not change y or y' (if it does,
    /// the solver restarts as for [`EventAction::Restart`]).
    ContinueSwitched,
    /// Stop the integration at the event time.
    Stop,
}

/// A differential-algebraic system F(t, y, y') = 0 with a fixed sparsity pattern.
///
/// The model is immutable and shareable (`Sync`); everything that changes during a run —
/// scratch arrays and the discrete mode (valve state, bumpstop contact) — lives in the
/// [`Dae::Workspace`], created once per run and never reallocated in the residual.
pub trait Dae: Sync {
    /// Mutable per-run data: scratch space and discrete modes.
    type Workspace: Send;

    /// Number of unknowns n (= number of residual rows).
    fn dim(&self) -> usize;

    /// Kind of each unknown, length n.
    fn var_kinds(&self) -> &[VarKind];

    /// Structural non-zeros of dF/dy + c_j dF/dy' over every discrete mode.
    fn pattern(&self) -> &Pattern;

    /// A fresh workspace (allocates; called once per run).
    fn workspace(&self) -> Self::Workspace;

    /// Residual r = F(t, y, y'), all slices of length n. Must not allocate.
    fn residual(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        ws: &mut Self::Workspace,
        r: &mut [f64],
    ) -> Result<(), EvalError>;

    /// Structure of dF/dy' alone, a subset of [`Dae::pattern`] (structural: an entry may be
    /// zero at some states, but no entry outside it may ever be non-zero). `None` (the default)
    /// means the whole pattern. Finite-difference Jacobians colour their y' pass on it, which
    /// costs far fewer residual evaluations when y' enters only a few rows (r = y' − f).
    fn derivative_pattern(&self) -> Option<&Pattern> {
        None
    }

    /// Whether [`Dae::jacobian`] is implemented; otherwise the integrator uses coloured finite
    /// differences on [`Dae::pattern`].
    fn has_analytic_jacobian(&self) -> bool {
        false
    }

    /// Iteration matrix dF/dy + c_j dF/dy' written into `values`, aligned with the slots of
    /// [`Dae::pattern`] (values are zeroed by the caller). Called only when
    /// [`Dae::has_analytic_jacobian`] is true.
    fn jacobian(
        &self,
        _t: f64,
        _y: &[f64],
        _yp: &[f64],
        _cj: f64,
        _ws: &mut Self::Workspace,
        _values: &mut [f64],
    ) -> Result<(), EvalError> {
        Err(EvalError::Fatal(
            "analytic Jacobian requested but not implemented".into(),
        ))
    }

    /// Residual rows that are holonomic position constraints g(q) = 0 of a GGL index-2
    /// formulation (their residual is the constraint violation itself, in the unknowns' units).
    /// After Newton convergence the integrator iterates further on these rows until they are
    /// below `SolverOptions::constraint_residual_tol`, so that the constraint holds to that
    /// tolerance rather than to the Newton tolerance, a fraction of rtol. Empty by default.
    fn constraint_rows(&self) -> &[usize] {
        &[]
    }

    /// Number of root (event) functions g(t, y, y').
    fn num_roots(&self) -> usize {
        0
    }

    /// Root functions, length [`Dae::num_roots`]; an event is a sign change of one of them.
    /// They may depend on the discrete mode held in `ws` and must be continuous within a mode.
    fn roots(&self, _t: f64, _y: &[f64], _yp: &[f64], _ws: &mut Self::Workspace, _g: &mut [f64]) {}

    /// What each root function is (length [`Dae::num_roots`]), for diagnostics: the solver
    /// counts the firings of each one (`SolverStats::root_firings`). Default `g[i]`.
    fn root_names(&self) -> Vec<String> {
        (0..self.num_roots()).map(|i| format!("g[{i}]")).collect()
    }

    /// Called at a located root. `fired[i]` is +1 (g_i rose through zero), −1 (fell) or 0.
    /// May change the discrete mode in `ws` and the state `y`, `yp` in place.
    fn handle_event(
        &self,
        _t: f64,
        _y: &mut [f64],
        _yp: &mut [f64],
        _fired: &[i8],
        _ws: &mut Self::Workspace,
    ) -> Result<EventAction, EvalError> {
        Ok(EventAction::Continue)
    }
}

macro_rules! forward_dae {
    ($($ptr:ty where $($bound:path),*;)*) => {$(
        /// A shared or boxed model is a model: `Bdf::new(&model, ..)` borrows instead of owning.
        impl<D: Dae + ?Sized $(+ $bound)*> Dae for $ptr {
            type Workspace = D::Workspace;
            fn dim(&self) -> usize {
                (**self).dim()
            }
            fn var_kinds(&self) -> &[VarKind] {
                (**self).var_kinds()
            }
            fn pattern(&self) -> &Pattern {
                (**self).pattern()
            }
            fn workspace(&self) -> Self::Workspace {
                (**self).workspace()
            }
            fn residual(
                &self,
                t: f64,
                y: &[f64],
                yp: &[f64],
                ws: &mut Self::Workspace,
                r: &mut [f64],
            ) -> Result<(), EvalError> {
                (**self).residual(t, y, yp, ws, r)
            }
            fn derivative_pattern(&self) -> Option<&Pattern> {
                (**self).derivative_pattern()
            }
            fn has_analytic_jacobian(&self) -> bool {
                (**self).has_analytic_jacobian()
            }
            fn jacobian(
                &self,
                t: f64,
                y: &[f64],
                yp: &[f64],
                cj: f64,
                ws: &mut Self::Workspace,
                values: &mut [f64],
            ) -> Result<(), EvalError> {
                (**self).jacobian(t, y, yp, cj, ws, values)
            }
            fn constraint_rows(&self) -> &[usize] {
                (**self).constraint_rows()
            }
            fn num_roots(&self) -> usize {
                (**self).num_roots()
            }
            fn roots(&self, t: f64, y: &[f64], yp: &[f64], ws: &mut Self::Workspace, g: &mut [f64]) {
                (**self).roots(t, y, yp, ws, g)
            }
            fn root_names(&self) -> Vec<String> {
                (**self).root_names()
            }
            fn handle_event(
                &self,
                t: f64,
                y: &mut [f64],
                yp: &mut [f64],
                fired: &[i8],
                ws: &mut Self::Workspace,
            ) -> Result<EventAction, EvalError> {
                (**self).handle_event(t, y, yp, fired, ws)
            }
        }
    )*};
}

forward_dae!(&D where ; Box<D> where ; std::sync::Arc<D> where Send;);
