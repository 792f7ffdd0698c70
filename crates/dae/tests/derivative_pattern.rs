//! The y' pass of the split finite-difference Jacobian coloured on the model's structure of
//! dF/dy' alone (`Dae::derivative_pattern`).

use pneumetro_dae::problems::{Robertson, scd};
use pneumetro_dae::*;

/// Robertson's kinetics (r₁ = y₁' − f₁, r₂ = y₂' − f₂, r₃ = y₁ + y₂ + y₃ − 1) with finite
/// differences, declaring dF/dy' = diag(1, 1, 0) or a given structure.
struct WithDerivativePattern {
    inner: Robertson,
    derivative: Pattern,
}

impl WithDerivativePattern {
    fn new(dim: usize, entries: &[(usize, usize)]) -> Self {
        let mut b = PatternBuilder::new(dim);
        for &(r, c) in entries {
            b.add(r, c);
        }
        Self {
            inner: Robertson::new(false, false),
            derivative: b.build(),
        }
    }
}

impl Dae for WithDerivativePattern {
    type Workspace = <Robertson as Dae>::Workspace;
    fn dim(&self) -> usize {
        self.inner.dim()
    }
    fn var_kinds(&self) -> &[VarKind] {
        self.inner.var_kinds()
    }
    fn pattern(&self) -> &Pattern {
        self.inner.pattern()
    }
    fn derivative_pattern(&self) -> Option<&Pattern> {
        Some(&self.derivative)
    }
    fn workspace(&self) -> Self::Workspace {
        self.inner.workspace()
    }
    fn residual(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        ws: &mut Self::Workspace,
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        self.inner.residual(t, y, yp, ws, r)
    }
}

fn run<D: Dae>(model: &D) -> (Vec<f64>, SolverStats) {
    let (t0, y0, yp0) = Robertson::initial_state();
    let opts =
        SolverOptions::with_tolerances(1e-8, Tolerance::PerComponent(vec![1e-14, 1e-20, 1e-14]));
    let mut s = Bdf::new(model, opts).unwrap();
    s.init(t0, &y0, &yp0).unwrap();
    s.solve_to(1e3).unwrap();
    (s.y().to_vec(), s.stats().clone())
}

#[test]
fn derivative_pass_uses_its_own_colours_and_keeps_the_trajectory() {
    let (reference, _) = run(&Robertson::new(true, false));
    let (y, st) = run(&WithDerivativePattern::new(3, &[(0, 0), (1, 1)]));
    assert_eq!(st.jacobian_colours, 3);
    // y₁' and y₂' enter disjoint rows: one residual for the whole y' pass
    assert_eq!(st.jacobian_derivative_colours, 1);
    assert_eq!(st.jacobian_residual_evals, (3 + 1) * st.jacobian_evals);
    assert!(scd(&y, &reference) > 6.0, "{y:?} vs {reference:?}");
}

#[test]
fn a_derivative_structure_of_another_size_is_ignored() {
    // not a subset of the model's 3 × 3 pattern: the y' pass keeps the full colouring
    let (y, st) = run(&WithDerivativePattern::new(4, &[(0, 0), (1, 1), (3, 3)]));
    assert_eq!(st.jacobian_derivative_colours, st.jacobian_colours);
    let (reference, _) = run(&Robertson::new(true, false));
    assert!(scd(&y, &reference) > 6.0);
}
