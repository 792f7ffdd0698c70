//! pneumetro-dae: an implicit, variable-order (1–5), variable-step BDF integrator in
//! fixed-leading-coefficient form (the DASSL/IDA family) for differential-algebraic equations
//! written in residual form F(t, y, y') = 0, with sparse Newton matrices factorised by faer.
//!
//! The crate knows no physics. A model implements [`Dae`]; the integrator [`Bdf`] owns the
//! state. The algorithm and its default constants are SUNDIALS IDA's (v7), so results and work
//! counters are comparable with the reference solver:
//!
//! - predictor/corrector on modified divided differences, c_j = α_s/h;
//! - modified Newton, matrix refreshed when c_j/c̄_j leaves [0.6, 1.67] or after a failure with a
//!   stale matrix, correction scaled by 2/(1 + c_j/c̄_j), rate test R > 0.9 ⇒ failure;
//! - local error test on the WRMS norm (`VarKind::AlgebraicIndex2` unknowns excluded), order
//!   1–5 and step selection, recovery from Newton failures, error-test failures and
//!   `EvalError::Recoverable`;
//! - faer sparse LU, symbolic once, numeric refactorisation in reused storage (or a dense LU
//!   for small or nearly full patterns), finite check after every solve; up to 1000 unknowns
//!   the simplicial factors are copied once per factorisation and solved by plain column
//!   sweeps (same bits as faer's solve, fewer instructions);
//! - analytic Jacobian or CPR-coloured finite differences;
//! - events by root functions (Illinois method), restart at order 1, stop times hit exactly,
//!   dense output on the BDF interpolant.
//!
//! # Where the defaults differ from IDA
//!
//! Each difference is an option; setting it back gives IDA's algorithm (the
//! `reproduces_the_ida_golden_output` test runs that way and matches `idaRoberts_dns` step for
//! step):
//!
//! - `reuse_model_jacobian` (IDA: off): dF/dy and dF/dy' are stored apart and re-combined when
//!   only c_j changes, so most matrix refreshes cost no model evaluation;
//! - `newton_rate_factor_floor` (IDA: 0) and, for models with `AlgebraicIndex2` unknowns,
//!   `index2_newton_norm` = `Excluded` and `newton_conv_coef_index2` = 0.1 (IDA: full norm,
//!   0.33): IDA's test fails on Andrews' mechanism at rtol ≤ 1e-6 and is slower on the GGL
//!   pendulum;
//! - `linear_solver` = `Auto`: dense LU for small or nearly full patterns.
//!
//! # Cost per step
//!
//! [`SolverStats`] counts, besides IDA's counters, the accepted steps per order, the step-size
//! increases (and those the growth cap `eta_max` limited), decreases, steps cut by a stop
//! time, outputs served by interpolation and Newton retries; [`SolverProfile`] times the
//! residuals, matrices, LU factorisations and solves, events and root functions. On the
//! running car (comfort 20 m/s, 105 s, n = 128, 2376 non-zeros): 25 644 steps, 92 % of them
//! at order 5, two Newton iterations per step with the default rate-factor floor, 145 LU
//! factorisations for 52 000 solves; the 21 000 sensor outputs (200 Hz) cut no step
//! (`solve_to` steps past t_out and interpolates, IDA_NORMAL). Callgrind on comfort 10 m/s:
//! of 13.8 G instructions in the integrator, 6.9 G residuals, 3.2 G triangular solves (faer,
//! 61 000 per solve; 44 000 with the compact copies), 1.4 G matrix refreshes, 1.1 G root
//! functions and 0.7 G the integrator's own vector work (predictor, norms, history, dense
//! output).
//!
//! `cargo bench -p pneumetro-dae` prints the work–precision table; `--features ida` adds the
//! same residuals solved by SUNDIALS IDA.
//!
//! # Example
//!
//! A damped oscillator x'' = −x − 0.1 x' with an algebraic energy-like unknown
//! e = x² + v², written as F(t, y, y') = 0 with y = (x, v, e):
//!
//! ```
//! use pneumetro_dae::*;
//!
//! struct Oscillator { kinds: Vec<VarKind>, pattern: Pattern }
//!
//! impl Dae for Oscillator {
//!     type Workspace = ();
//!     fn dim(&self) -> usize { 3 }
//!     fn var_kinds(&self) -> &[VarKind] { &self.kinds }
//!     fn pattern(&self) -> &Pattern { &self.pattern }
//!     fn workspace(&self) {}
//!     fn residual(&self, _t: f64, y: &[f64], yp: &[f64], _ws: &mut (), r: &mut [f64])
//!         -> Result<(), EvalError> {
//!         r[0] = yp[0] - y[1];
//!         r[1] = yp[1] + y[0] + 0.1 * y[1];
//!         r[2] = y[2] - (y[0] * y[0] + y[1] * y[1]);
//!         Ok(())
//!     }
//! }
//!
//! let model = Oscillator {
//!     kinds: vec![VarKind::Differential, VarKind::Differential, VarKind::Algebraic],
//!     pattern: Pattern::dense(3),
//! };
//! let mut solver = Bdf::new(&model, SolverOptions::with_tolerances(1e-8, Tolerance::Scalar(1e-10)))?;
//! // y' and the algebraic e are computed from the differential x, v
//! solver.init(0.0, &[1.0, 0.0, 0.0], &[0.0; 3])?;
//! solver.calc_ic(InitialCondition::AlgebraicAndDerivatives, 1.0)?;
//! for k in 1..=10 {
//!     solver.solve_to(k as f64)?;            // dense output: no step is forced by the grid
//! }
//! let x_exact = (-0.05f64 * 10.0).exp()
//!     * ((0.9975f64.sqrt() * 10.0).cos() + 0.05 / 0.9975f64.sqrt() * (0.9975f64.sqrt() * 10.0).sin());
//! assert!((solver.y()[0] - x_exact).abs() < 1e-6);
//! println!("{}", solver.stats());
//! # Ok::<(), SolverError>(())
//! ```

// numeric kernels index several arrays in step, as the formulas do
#![allow(clippy::needless_range_loop)]

mod bdf;
mod dense_lu;
mod error;
mod jacobian;
mod linear;
mod options;
mod pattern;
mod problem;
pub mod problems;
mod sparse_lu;
mod stats;
mod triangular;

pub use bdf::{Bdf, InitialCondition, SolveOutcome, StepOutcome};
pub use error::{SolverError, WeightedComponent};
pub use options::{Index2NewtonNorm, JacobianSource, LinearSolverKind, SolverOptions, Tolerance};
pub use pattern::{Pattern, PatternBuilder};
pub use problem::{Dae, EvalError, EventAction, VarKind};
pub use stats::{SolverProfile, SolverStats};
