//! The null distribution of the fit statistics by parametric bootstrap with the estimated
//! noise model (docs/identification.md#criteria and step 3 of #workflow), linearised at the fit:
//! each replicate draws noise as the bench would (P periods per sine line, AR(1) sample noise per
//! time-domain channel), re-estimates the noise level with the same estimators as the data
//! (so the weights are as uncertain as the data's), and refits the linearised model. A
//! parametric bootstrap through the full simulator would cost B full refits; the linearised
//! one is exact for a model linear in its parameters near θ̂ and is what makes B = 200–1000
//! affordable.

use super::objective::{BlockData, Objective, noise_from_differences, profile_offset_and_drift};
use crate::reduce::{estimate_noise, mean_variance};
use crate::stats::rng::Rng;
use nalgebra::{DMatrix, DVector};

/// One replicate: weighted noise e* and the factor by which each Jacobian row is rescaled
/// (data weight → replicate weight).
pub struct Replicate {
    pub e: DVector<f64>,
    pub row_scale: Vec<f64>,
}

/// Unit-variance noise with r(k) = A·φ^k: white of variance 1 − A plus AR(1) of variance A.
fn noise_series(rng: &mut Rng, n: usize, share: f64, rho: f64) -> Vec<f64> {
    let s = (1.0 - rho * rho).sqrt();
    let (ws, as_) = ((1.0 - share).max(0.0).sqrt(), share.sqrt());
    let mut v = Vec::with_capacity(n);
    let mut x = rng.normal();
    for _ in 0..n {
        v.push(ws * rng.normal() + as_ * x);
        x = rho * x + s * rng.normal();
    }
    v
}

/// Draws one replicate of the noise in the objective's units.
pub fn draw_replicate(obj: &Objective<'_>, rng: &mut Rng) -> Replicate {
    let mut e = vec![0.0; obj.n_residuals];
    let mut sc = vec![1.0; obj.n_residuals];
    for b in &obj.blocks {
        if obj.excluded[b.test] {
            continue;
        }
        let rec = &obj.ds.records[b.test];
        match &b.data {
            BlockData::Sine {
                periods, channels, ..
            } => {
                let p = (*periods).max(2);
                let pf = p as f64;
                for (ci, _) in channels.iter().enumerate() {
                    let mut re = Vec::with_capacity(p);
                    let mut im = Vec::with_capacity(p);
                    for _ in 0..p {
                        re.push(rng.normal() * pf.sqrt());
                        im.push(rng.normal() * pf.sqrt());
                    }
                    let mr = re.iter().sum::<f64>() / pf;
                    let mi = im.iter().sum::<f64>() / pf;
                    let vr = re.iter().map(|x| (x - mr).powi(2)).sum::<f64>() / (pf - 1.0);
                    let vi = im.iter().map(|x| (x - mi).powi(2)).sum::<f64>() / (pf - 1.0);
                    let s = (0.5 * (vr + vi) / pf).sqrt().max(1e-12);
                    let k = b.offset + 2 * ci;
                    e[k] = mr / s;
                    e[k + 1] = mi / s;
                    sc[k] = 1.0 / s;
                    sc[k + 1] = 1.0 / s;
                }
            }
            BlockData::Series { windows, channels } => {
                let n = rec.len();
                for (ci, c) in channels.iter().enumerate() {
                    let y = noise_series(rng, n, c.noise_ar_share, c.noise_ar1);
                    let (s_hat, (share_hat, rho_hat)) = if c.noise_from_quiet {
                        let q = c.noise_n.min(n);
                        estimate_noise(&rec.time_s[..q], &y[..q])
                            .map(|ne| (ne.sigma, ne.correlation_model()))
                            .unwrap_or((1.0, (c.noise_ar_share, c.noise_ar1)))
                    } else {
                        let (s, r) = noise_from_differences(&y);
                        (s, (1.0, r))
                    };
                    let off = b.offset + ci * windows.len();
                    let mut sig = Vec::with_capacity(windows.len());
                    for (w, &(a, bb)) in windows.iter().enumerate() {
                        let m = y[a..bb].iter().sum::<f64>() / (bb - a) as f64;
                        let sw = s_hat.max(1e-9) * mean_variance(bb - a, share_hat, rho_hat).sqrt();
                        let sw_true = mean_variance(bb - a, c.noise_ar_share, c.noise_ar1).sqrt();
                        e[off + w] = m / sw;
                        sc[off + w] = sw_true / sw;
                        sig.push(sw);
                    }
                    if c.profile_offset {
                        profile_offset_and_drift(
                            &mut e[off..off + windows.len()],
                            &sig,
                            windows,
                            &rec.time_s,
                            c.profile_drift,
                        );
                    }
                }
            }
        }
    }
    Replicate {
        e: DVector::from_vec(e),
        row_scale: sc,
    }
}

/// The least-squares solution of a linearised model.
pub struct LinearRefit {
    /// Remaining objective |e − J δ|², in the units of e².
    pub objective: f64,
    /// The minimising step δ, one entry a column of J.
    pub step: DVector<f64>,
}

/// Least-squares projection: min_δ |e − J δ|², by SVD with a relative singular-value cut.
pub fn linear_refit(j: &DMatrix<f64>, e: &DVector<f64>) -> LinearRefit {
    if j.ncols() == 0 {
        return LinearRefit {
            objective: e.norm_squared(),
            step: DVector::zeros(0),
        };
    }
    let svd = j.clone().svd(true, true);
    let smax = svd.singular_values.max();
    let delta = svd
        .solve(e, 1e-10 * smax.max(1e-300))
        .unwrap_or_else(|_| DVector::zeros(j.ncols()));
    let r = e - j * &delta;
    LinearRefit {
        objective: r.norm_squared(),
        step: delta,
    }
}

fn scaled(j: &DMatrix<f64>, s: &[f64], cols: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(j.nrows(), cols.len(), |i, k| j[(i, cols[k])] * s[i])
}

/// Null distribution of the goodness-of-fit statistic J(θ̂) for a fit with weighted
/// Jacobian `jac` (all columns fitted).
pub fn gof_null(obj: &Objective<'_>, jac: &DMatrix<f64>, replicates: usize, seed: u64) -> Vec<f64> {
    use rayon::prelude::*;
    let cols: Vec<usize> = (0..jac.ncols()).collect();
    (0..replicates)
        .into_par_iter()
        .map(|b| {
            let mut rng = Rng::stream(seed, b as u64);
            let rep = draw_replicate(obj, &mut rng);
            linear_refit(&scaled(jac, &rep.row_scale, &cols), &rep.e).objective
        })
        .collect()
}

/// Null distribution of the likelihood-ratio statistic J₀ − J₁ for a nested extension: the
/// Jacobian of the extended fit, the columns of the baseline parameters, and the column of
/// the extension's magnitude parameter when its null sits on a bound (then a replicate whose
/// estimate points outside the bound gives 0, as the constrained fit would).
pub fn lr_null(
    obj: &Objective<'_>,
    jac_ext: &DMatrix<f64>,
    base_cols: &[usize],
    boundary_col: Option<usize>,
    replicates: usize,
    seed: u64,
) -> Vec<f64> {
    use rayon::prelude::*;
    let all: Vec<usize> = (0..jac_ext.ncols()).collect();
    (0..replicates)
        .into_par_iter()
        .map(|b| {
            let mut rng = Rng::stream(seed ^ 0x5151, b as u64);
            let rep = draw_replicate(obj, &mut rng);
            let extended = linear_refit(&scaled(jac_ext, &rep.row_scale, &all), &rep.e);
            let base = linear_refit(&scaled(jac_ext, &rep.row_scale, base_cols), &rep.e);
            match boundary_col {
                Some(c) if extended.step[c] < 0.0 => 0.0,
                _ => (base.objective - extended.objective).max(0.0),
            }
        })
        .collect()
}

/// Upper-tail p-value of an observed statistic against replicates, (1 + #{≥ obs})/(B + 1).
pub fn p_value(observed: f64, null: &[f64]) -> f64 {
    let k = null.iter().filter(|&&v| v >= observed).count();
    (1 + k) as f64 / (null.len() + 1) as f64
}

/// Quantile q of replicates.
pub fn quantile(null: &[f64], q: f64) -> f64 {
    let mut v = null.to_vec();
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    if v.is_empty() {
        return f64::NAN;
    }
    let i = ((v.len() - 1) as f64 * q).round() as usize;
    v[i]
}
