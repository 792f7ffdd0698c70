//! Goodness of fit of a model against the bootstrap null of its objective (docs/identification.md#workflow,
//! step 3: J(θ̂) above the null's 99th percentile is a significant
//! discrepancy).

use super::model_fit::ModelFit;
use super::null::{gof_null, p_value, quantile};
use super::objective::Objective;
use super::thresholds::GOF_ALPHA;
use serde::Serialize;

/// Goodness of fit against the bootstrap null.
#[derive(Clone, Debug, Serialize)]
pub struct Gof {
    /// Objective J(θ̂) of the fit, dimensionless.
    pub objective: f64,
    pub n_residuals: usize,
    pub n_params: usize,
    /// Upper-tail bootstrap p-value of J(θ̂).
    pub p_value: f64,
    /// Median of the null replicates of J, dimensionless.
    pub null_median: f64,
    /// 99th percentile of the null replicates of J, dimensionless.
    pub null_q99: f64,
    pub replicates: usize,
    /// Whether p ≥ the goodness-of-fit level (no significant discrepancy).
    pub passes: bool,
}

/// Seed of the goodness-of-fit null of round `round` (0: the baseline).
fn gof_seed(seed: u64, round: usize) -> u64 {
    seed.wrapping_add(round as u64 * 7919)
}

/// Tests the fit `f` of `obj` against `replicates` bootstrap replicates of its null, drawn
/// from the run's `seed` and the selection round (0: the baseline).
pub fn goodness(
    obj: &Objective<'_>,
    f: &ModelFit,
    replicates: usize,
    seed: u64,
    round: usize,
) -> Gof {
    let null = gof_null(obj, &f.jacobian, replicates, gof_seed(seed, round));
    let p = p_value(f.objective, &null);
    Gof {
        objective: f.objective,
        n_residuals: f.residuals.len(),
        n_params: f.theta.len(),
        p_value: p,
        null_median: quantile(&null, 0.5),
        null_q99: quantile(&null, 0.99),
        replicates: null.len(),
        passes: p >= GOF_ALPHA,
    }
}
