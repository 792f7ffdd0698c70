//! A fitted model: the baseline objective extended by a set of library mechanisms, fitted
//! by weighted least squares (docs/identification.md#workflow, steps 2 and 5).

use super::objective::Objective;
use crate::stats::criteria::bic;
use crate::stats::{LmOptions, Transform, Uncertainty, levenberg_marquardt, uncertainty};
use nalgebra::DMatrix;

/// A fitted model (baseline or extended).
#[derive(Clone, Debug)]
pub struct ModelFit {
    /// Parameter names, in the objective's order.
    pub names: Vec<String>,
    /// SI unit of each parameter.
    pub units: Vec<String>,
    /// Estimate of each parameter, in its unit.
    pub theta: Vec<f64>,
    /// Weighted least-squares objective J(θ̂) = Σ r², dimensionless.
    pub objective: f64,
    /// Weighted residuals (model − data)/σ at θ̂, dimensionless.
    pub residuals: Vec<f64>,
    /// ∂r/∂θ at θ̂ (one row a residual, one column a parameter), per parameter unit.
    pub jacobian: DMatrix<f64>,
    pub uncertainty: Uncertainty,
    /// Library indices of the active mechanisms, in order of acceptance.
    pub active: Vec<usize>,
    /// Bayesian information criterion of the fit, dimensionless.
    pub bic: f64,
    /// Whether the Levenberg–Marquardt iteration converged before its iteration limit.
    pub converged: bool,
}

/// The bound transform of each parameter of an objective (unconstrained fitting space).
pub fn transforms(obj: &Objective<'_>) -> Vec<Transform> {
    obj.defs
        .iter()
        .map(|d| Transform::for_bounds(d.lower, d.upper))
        .collect()
}

/// Fits an objective from `start` (one value a parameter, in its unit) with at most
/// `iterations` Levenberg–Marquardt iterations; `active` is recorded in the fit. `None` when
/// the model cannot be evaluated at the start.
pub fn fit_model(
    obj: &Objective<'_>,
    start: &[f64],
    iterations: usize,
    active: &[usize],
) -> Option<ModelFit> {
    let tr = transforms(obj);
    let f = levenberg_marquardt(
        obj,
        &tr,
        start,
        &LmOptions {
            max_iterations: iterations,
            ..Default::default()
        },
    )?;
    let names: Vec<String> = obj.defs.iter().map(|d| d.name.clone()).collect();
    let u = uncertainty(&f.jacobian, &names);
    Some(ModelFit {
        units: obj.defs.iter().map(|d| d.unit.clone()).collect(),
        bic: bic(f.objective, names.len(), f.residuals.len()),
        names,
        theta: f.theta,
        objective: f.objective,
        residuals: f.residuals,
        jacobian: f.jacobian,
        uncertainty: u,
        active: active.to_vec(),
        converged: f.converged,
    })
}
