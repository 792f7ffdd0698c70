//! A fitted model as written to the diagnosis: estimates, standard errors and units by
//! parameter name, and the statistics of the fit.

use super::gof::Gof;
use super::model_fit::ModelFit;
use crate::stats::least_squares::CORRELATION_FLAG;
use serde::Serialize;
use std::collections::BTreeMap;

/// A fitted model as written to the report.
#[derive(Clone, Debug, Serialize)]
pub struct FitSummary {
    /// Estimate of each parameter, in its unit.
    pub parameters: BTreeMap<String, f64>,
    /// Standard error of each parameter, in its unit.
    pub se: BTreeMap<String, f64>,
    /// SI unit of each parameter.
    pub units: BTreeMap<String, String>,
    pub fit: FitStats,
}

/// Statistics of a fit.
#[derive(Clone, Debug, Serialize)]
pub struct FitStats {
    /// Objective J(θ̂) = Σ r², dimensionless.
    pub objective: f64,
    pub n_residuals: usize,
    pub n_params: usize,
    /// Bayesian information criterion, dimensionless.
    pub bic: f64,
    pub converged: bool,
    pub gof: Gof,
    /// Why each non-identifiable parameter is so, by name.
    pub non_identifiable: BTreeMap<String, String>,
    /// Pairs of parameters (names, correlation) whose |correlation| exceeds 0.95.
    pub high_correlations: Vec<(String, String, f64)>,
    /// Condition number of the Jacobian with unit-norm columns, dimensionless.
    pub condition: f64,
}

/// The summary of fit `f` with its goodness of fit.
pub fn summarise(f: &ModelFit, gof: Gof) -> FitSummary {
    let mut parameters = BTreeMap::new();
    let mut se = BTreeMap::new();
    let mut units = BTreeMap::new();
    let mut ni = BTreeMap::new();
    let mut hc = Vec::new();
    for (k, n) in f.names.iter().enumerate() {
        parameters.insert(n.clone(), f.theta[k]);
        se.insert(n.clone(), f.uncertainty.se[k]);
        units.insert(n.clone(), f.units[k].clone());
        if f.uncertainty.non_identifiable[k] {
            ni.insert(n.clone(), f.uncertainty.reasons[k].clone());
        }
        for j in k + 1..f.names.len() {
            let c = f.uncertainty.correlation[k][j];
            if c.abs() > CORRELATION_FLAG {
                hc.push((n.clone(), f.names[j].clone(), c));
            }
        }
    }
    FitSummary {
        parameters,
        se,
        units,
        fit: FitStats {
            objective: f.objective,
            n_residuals: f.residuals.len(),
            n_params: f.theta.len(),
            bic: f.bic,
            converged: f.converged,
            gof,
            non_identifiable: ni,
            high_correlations: hc,
            condition: f.uncertainty.condition,
        },
    }
}
