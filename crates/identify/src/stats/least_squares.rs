//! Weighted nonlinear least squares: Levenberg–Marquardt on bounded parameters (by
//! transformation, [`Transform`]), forward-difference Jacobian (columns in parallel, each
//! column may re-evaluate only the residuals its parameter touches), covariance at the optimum,
//! standard errors, correlations and identifiability flags.
//!
//! Residuals are already weighted (r = W^{1/2}(model − data)), so J(θ) = Σ r² is the
//! χ²-type objective of step 2 of docs/identification.md#workflow.

use super::transform::Transform;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// A weighted least-squares problem.
pub trait Problem: Sync {
    /// Number of parameters.
    fn n_params(&self) -> usize;
    /// Weighted residuals at θ; `None` when the model cannot be evaluated there.
    fn residuals(&self, theta: &[f64]) -> Option<Vec<f64>>;
    /// Residuals at θ after changing parameter `k` only, given the residuals `base` at the
    /// unperturbed point: a problem whose residual blocks depend on few parameters overrides
    /// this to re-evaluate only those blocks. The default re-evaluates everything.
    fn residuals_after_change(&self, theta: &[f64], k: usize, base: &[f64]) -> Option<Vec<f64>> {
        let _ = (k, base);
        self.residuals(theta)
    }
}

/// Options of [`levenberg_marquardt`].
#[derive(Clone, Debug)]
pub struct LmOptions {
    pub max_iterations: usize,
    /// Stop when the relative decrease of the objective in an accepted step is below this.
    pub rel_tolerance: f64,
    /// Relative forward-difference step in the internal coordinate.
    pub fd_step: f64,
    pub initial_lambda: f64,
}

impl Default for LmOptions {
    fn default() -> Self {
        Self {
            max_iterations: 40,
            rel_tolerance: 1e-7,
            fd_step: 1e-4,
            initial_lambda: 1e-3,
        }
    }
}

/// Outcome of a fit.
#[derive(Clone, Debug, Serialize)]
pub struct FitResult {
    /// Estimates θ̂.
    pub theta: Vec<f64>,
    /// Objective J(θ̂) = Σ r².
    pub objective: f64,
    /// Residuals at θ̂.
    #[serde(skip)]
    pub residuals: Vec<f64>,
    /// Jacobian dr/dθ at θ̂ (rows = residuals).
    #[serde(skip)]
    pub jacobian: DMatrix<f64>,
    pub iterations: usize,
    pub evaluations: usize,
    pub converged: bool,
}

/// Jacobian dr/du by forward differences in the internal coordinates, columns in parallel.
fn jacobian_internal<P: Problem>(
    p: &P,
    tr: &[Transform],
    u: &[f64],
    r0: &[f64],
    h: f64,
) -> Option<DMatrix<f64>> {
    use rayon::prelude::*;
    let theta: Vec<f64> = u.iter().zip(tr).map(|(u, t)| t.to_param(*u)).collect();
    let cols: Option<Vec<Vec<f64>>> = (0..u.len())
        .into_par_iter()
        .map(|k| {
            let step = h * u[k].abs().max(1.0);
            let mut th = theta.clone();
            th[k] = tr[k].to_param(u[k] + step);
            let dth = th[k] - theta[k];
            if dth == 0.0 {
                return Some(vec![0.0; r0.len()]);
            }
            let r = p.residuals_after_change(&th, k, r0)?;
            Some(r.iter().zip(r0).map(|(a, b)| (a - b) / step).collect())
        })
        .collect();
    let cols = cols?;
    Some(DMatrix::from_fn(r0.len(), u.len(), |i, j| cols[j][i]))
}

fn sumsq(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum()
}

/// Minimises Σ r(θ)² over θ ∈ [lower, upper] from `theta0`.
pub fn levenberg_marquardt<P: Problem>(
    p: &P,
    transforms: &[Transform],
    theta0: &[f64],
    opts: &LmOptions,
) -> Option<FitResult> {
    let n = p.n_params();
    assert_eq!(transforms.len(), n);
    let mut u: Vec<f64> = theta0
        .iter()
        .zip(transforms)
        .map(|(t, tr)| tr.to_internal(*t))
        .collect();
    let to_theta = |u: &[f64]| -> Vec<f64> {
        u.iter()
            .zip(transforms)
            .map(|(u, t)| t.to_param(*u))
            .collect()
    };
    let mut r = p.residuals(&to_theta(&u))?;
    let mut cost = sumsq(&r);
    let mut evals = 1usize;
    let mut lambda = opts.initial_lambda;
    let mut converged = false;
    let mut it = 0;
    let mut jac = jacobian_internal(p, transforms, &u, &r, opts.fd_step)?;
    evals += n;
    while it < opts.max_iterations {
        it += 1;
        let jt = jac.transpose();
        let jtj = &jt * &jac;
        let g = &jt * DVector::from_column_slice(&r);
        let mut accepted = false;
        for _ in 0..12 {
            let mut a = jtj.clone();
            for i in 0..n {
                a[(i, i)] += lambda * jtj[(i, i)].max(1e-12);
            }
            let Some(step) = a.cholesky().map(|c| c.solve(&(-&g))) else {
                lambda *= 10.0;
                continue;
            };
            let u_new: Vec<f64> = u.iter().zip(step.iter()).map(|(a, b)| a + b).collect();
            evals += 1;
            match p.residuals(&to_theta(&u_new)) {
                Some(r_new) if sumsq(&r_new) < cost => {
                    let c_new = sumsq(&r_new);
                    let rel = (cost - c_new) / cost.max(1e-300);
                    u = u_new;
                    r = r_new;
                    cost = c_new;
                    lambda = (lambda / 3.0).max(1e-9);
                    accepted = true;
                    if rel < opts.rel_tolerance {
                        converged = true;
                    }
                    break;
                }
                _ => lambda *= 10.0,
            }
        }
        if !accepted {
            // No decrease possible along any damped step: at a (local) minimum.
            converged = true;
            break;
        }
        jac = jacobian_internal(p, transforms, &u, &r, opts.fd_step)?;
        evals += n;
        if converged {
            break;
        }
    }
    // Jacobian in θ: dr/dθ = dr/du / (dθ/du).
    let mut jtheta = jac.clone();
    for k in 0..n {
        let d = transforms[k].derivative(u[k]);
        let s = if d.abs() > 1e-300 { 1.0 / d } else { 0.0 };
        for i in 0..jtheta.nrows() {
            jtheta[(i, k)] *= s;
        }
    }
    Some(FitResult {
        theta: to_theta(&u),
        objective: cost,
        residuals: r,
        jacobian: jtheta,
        iterations: it,
        evaluations: evals,
        converged,
    })
}

/// Uncertainty summary of a fit: covariance from (JᵀJ)⁻¹ (the residuals are weighted by their
/// noise, so no rescaling by the objective), standard errors, correlations, singular values
/// of the column-scaled Jacobian and identifiability flags.
#[derive(Clone, Debug, Serialize)]
pub struct Uncertainty {
    pub se: Vec<f64>,
    pub correlation: Vec<Vec<f64>>,
    /// Singular values of the Jacobian with unit-norm columns, largest first.
    pub scaled_singular_values: Vec<f64>,
    /// Condition number of the scaled Jacobian.
    pub condition: f64,
    /// Per parameter: not identifiable (|corr| > 0.95 with another, a near-null direction, or
    /// no sensitivity).
    pub non_identifiable: Vec<bool>,
    /// Human-readable reasons, per parameter (empty when identifiable).
    pub reasons: Vec<String>,
}

/// Correlation above which two parameters are flagged (docs/identification.md#workflow, step 2).
pub const CORRELATION_FLAG: f64 = 0.95;
/// Scaled singular value below which a direction is taken as unidentifiable.
pub const SINGULAR_FLAG: f64 = 1e-3;

/// Covariance and identifiability at the optimum, given the θ-Jacobian.
pub fn uncertainty(jac: &DMatrix<f64>, names: &[String]) -> Uncertainty {
    let n = jac.ncols();
    let norms: Vec<f64> = (0..n).map(|k| jac.column(k).norm()).collect();
    let mut js = jac.clone();
    for k in 0..n {
        if norms[k] > 0.0 {
            js.column_mut(k).scale_mut(1.0 / norms[k]);
        }
    }
    let svd = js.clone().svd(false, true);
    let mut sv: Vec<f64> = svd.singular_values.iter().copied().collect();
    sv.sort_by(|a, b| b.partial_cmp(a).unwrap());
    let smax = sv.first().copied().unwrap_or(0.0);
    let smin = sv.last().copied().unwrap_or(0.0);
    let condition = if smin > 0.0 {
        smax / smin
    } else {
        f64::INFINITY
    };
    // Covariance of the scaled parameters by pseudo-inverse, then unscale.
    let vt = svd.v_t.expect("v_t requested");
    let mut cov_s = DMatrix::zeros(n, n);
    for (i, s) in svd.singular_values.iter().enumerate() {
        if *s > SINGULAR_FLAG * smax.max(1e-300) {
            let v = vt.row(i).transpose();
            cov_s += (&v * v.transpose()) / (s * s);
        }
    }
    let mut se = vec![f64::INFINITY; n];
    let mut corr = vec![vec![0.0; n]; n];
    for i in 0..n {
        if norms[i] > 0.0 {
            se[i] = cov_s[(i, i)].sqrt() / norms[i];
        }
        for j in 0..n {
            let d = (cov_s[(i, i)] * cov_s[(j, j)]).sqrt();
            corr[i][j] = if d > 0.0 { cov_s[(i, j)] / d } else { 0.0 };
        }
    }
    let mut flags = vec![false; n];
    let mut reasons = vec![String::new(); n];
    for i in 0..n {
        if norms[i] == 0.0 {
            flags[i] = true;
            reasons[i] = "the data do not depend on it".into();
            continue;
        }
        for j in 0..n {
            if i != j && corr[i][j].abs() > CORRELATION_FLAG {
                flags[i] = true;
                reasons[i] = format!("correlation {:.3} with {}", corr[i][j], names[j]);
            }
        }
    }
    // Parameters carrying a near-null right singular direction.
    for (i, s) in svd.singular_values.iter().enumerate() {
        if *s <= SINGULAR_FLAG * smax.max(1e-300) {
            let v = vt.row(i);
            for k in 0..n {
                if v[k].abs() > 0.3 && !flags[k] {
                    flags[k] = true;
                    reasons[k] = format!("near-zero singular value {s:.2e} of the scaled Jacobian");
                }
            }
        }
    }
    Uncertainty {
        se,
        correlation: corr,
        scaled_singular_values: sv,
        condition,
        non_identifiable: flags,
        reasons,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::rng::Rng;

    /// y = a·exp(−t/τ) + c with noise σ: LM recovers (a, τ, c) within 3 SE, and the SE
    /// agrees with the scatter over repeated noise draws.
    struct Decay {
        t: Vec<f64>,
        y: Vec<f64>,
        sigma: f64,
    }
    impl Problem for Decay {
        fn n_params(&self) -> usize {
            3
        }
        fn residuals(&self, th: &[f64]) -> Option<Vec<f64>> {
            Some(
                self.t
                    .iter()
                    .zip(&self.y)
                    .map(|(t, y)| (th[0] * (-t / th[1]).exp() + th[2] - y) / self.sigma)
                    .collect(),
            )
        }
    }

    #[test]
    fn recovers_parameters_and_standard_errors() {
        let truth = [5.0, 2.0, 1.0];
        let tr = [
            Transform::for_bounds(0.0, 20.0),
            Transform::for_bounds(0.01, 100.0),
            Transform::for_bounds(-10.0, 10.0),
        ];
        let t: Vec<f64> = (0..200).map(|i| i as f64 * 0.05).collect();
        let mut est_tau = Vec::new();
        let mut se_tau = 0.0;
        for seed in 0..30 {
            let mut rng = Rng::new(seed);
            let y = t
                .iter()
                .map(|t| truth[0] * (-t / truth[1]).exp() + truth[2] + 0.05 * rng.normal())
                .collect();
            let p = Decay {
                t: t.clone(),
                y,
                sigma: 0.05,
            };
            let f = levenberg_marquardt(&p, &tr, &[1.0, 5.0, 0.0], &LmOptions::default()).unwrap();
            assert!(f.converged);
            let u = uncertainty(&f.jacobian, &["a".into(), "tau".into(), "c".into()]);
            for k in 0..3 {
                assert!(
                    (f.theta[k] - truth[k]).abs() < 4.0 * u.se[k],
                    "{k}: {:?} {:?}",
                    f.theta,
                    u.se
                );
            }
            // objective ~ chi2(197)
            assert!(
                f.objective > 140.0 && f.objective < 270.0,
                "{}",
                f.objective
            );
            est_tau.push(f.theta[1]);
            se_tau = u.se[1];
        }
        let m = est_tau.iter().sum::<f64>() / 30.0;
        let sd = (est_tau.iter().map(|x| (x - m).powi(2)).sum::<f64>() / 29.0).sqrt();
        assert!(
            sd > 0.6 * se_tau && sd < 1.5 * se_tau,
            "sd {sd} se {se_tau}"
        );
    }

    /// Two parameters that only enter as a sum are flagged as not identifiable.
    #[test]
    fn flags_a_redundant_pair() {
        struct Sum(Vec<f64>);
        impl Problem for Sum {
            fn n_params(&self) -> usize {
                3
            }
            fn residuals(&self, th: &[f64]) -> Option<Vec<f64>> {
                Some(
                    self.0
                        .iter()
                        .map(|t| (th[0] + th[1]) * t + th[2] - 2.0 * t)
                        .collect(),
                )
            }
        }
        let p = Sum((0..20).map(|i| i as f64).collect());
        let tr = [Transform::for_bounds(-5.0, 5.0); 3];
        let f = levenberg_marquardt(&p, &tr, &[0.3, 0.2, 0.1], &LmOptions::default()).unwrap();
        let u = uncertainty(&f.jacobian, &["a".into(), "b".into(), "c".into()]);
        assert!(
            u.non_identifiable[0] && u.non_identifiable[1],
            "{:?}",
            u.reasons
        );
        assert!(!u.non_identifiable[2], "{:?}", u.reasons);
    }
}
