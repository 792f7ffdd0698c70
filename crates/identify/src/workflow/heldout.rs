//! Held-out checks (docs/identification.md#workflow, step 5 condition 3): the tests are split
//! into folds, each fold is predicted from a fit to the others, and a model's held-out error
//! is compared with a reference model's.

use super::model_fit::{ModelFit, transforms};
use super::null::linear_refit;
use super::objective::{Block, BlockData, Objective};
use super::thresholds::HELDOUT_DAMPING;
use crate::dataset::TestKind;
use nalgebra::{DMatrix, DVector};

/// A held-out fold: a named group of tests.
#[derive(Clone, Debug)]
pub struct Fold {
    pub name: String,
    /// Per test of the manifest: whether it is held out.
    pub held_out: Vec<bool>,
}

/// The held-out objective of a model on one fold.
#[derive(Clone, Copy, Debug)]
pub struct HeldoutObjective {
    /// Σ r² over the fold's residuals predicted from the training estimate, dimensionless.
    pub objective: f64,
    /// Number of the fold's residuals.
    pub n_residuals: usize,
}

/// Σ r² of block `b` in the residual vector `r`, dimensionless.
pub fn block_objective(b: &Block, r: &[f64]) -> f64 {
    r[b.offset..b.offset + b.len]
        .iter()
        .map(|v| v * v)
        .sum::<f64>()
}

/// Held-out folds: among the sine tests each line configuration, each amplitude, and the
/// bands below and above 3 Hz; among the step and quasi-static tests each initial pressure
/// (only categories with at least two groups).
pub fn folds(obj: &Objective<'_>) -> Vec<Fold> {
    let m = &obj.ds.manifest;
    let n = m.tests.len();
    // categories: line configuration, amplitude, frequency band, initial pressure
    let mut cats: Vec<Vec<Fold>> = vec![Vec::new(), Vec::new(), Vec::new(), Vec::new()];
    let mut push = |cat: usize, name: String, t: usize| {
        let list = &mut cats[cat];
        if let Some(e) = list.iter_mut().find(|e| e.name == name) {
            e.held_out[t] = true;
        } else {
            let mut held_out = vec![false; n];
            held_out[t] = true;
            list.push(Fold { name, held_out });
        }
    };
    for b in &obj.blocks {
        let spec = &m.tests[b.test];
        if spec.kind == TestKind::Step || spec.kind == TestKind::QuasiStatic {
            push(
                3,
                format!(
                    "slow tests at {:.0} bar",
                    spec.initial_pressure_gauge_pa / 1e5
                ),
                b.test,
            );
        }
        if let BlockData::Sine { frequency_hz, .. } = &b.data {
            let cfg = spec
                .line
                .map(|k| m.lines[k].name.clone())
                .unwrap_or_else(|| "bellows".into());
            push(0, format!("configuration {cfg}"), b.test);
            push(
                1,
                format!("amplitude {:.1} mm", spec.amplitude_m.unwrap_or(0.0) * 1e3),
                b.test,
            );
            push(
                2,
                if *frequency_hz < 3.0 {
                    "band below 3 Hz".into()
                } else {
                    "band from 3 Hz".into()
                },
                b.test,
            );
        }
    }
    cats.into_iter()
        .filter(|c| c.len() >= 2)
        .flatten()
        .collect()
}

/// Held-out objective of a fitted model per fold: one Gauss–Newton step on the training rows
/// from θ̂, then the held-out blocks re-simulated at the training estimate.
pub fn heldout(obj: &Objective<'_>, f: &ModelFit, folds: &[Fold]) -> Vec<HeldoutObjective> {
    let tr = transforms(obj);
    folds
        .iter()
        .map(|fold| {
            let held = &fold.held_out;
            let mut rows = Vec::new();
            for b in &obj.blocks {
                if !held[b.test] {
                    rows.extend(b.offset..b.offset + b.len);
                }
            }
            let j = DMatrix::from_fn(rows.len(), f.theta.len(), |i, k| f.jacobian[(rows[i], k)]);
            let r = DVector::from_iterator(rows.len(), rows.iter().map(|&i| f.residuals[i]));
            // Levenberg-damped Gauss–Newton step (μ = 1 % of each diagonal of JᵀJ), so that
            // directions the training rows barely determine do not jump.
            let jt = j.transpose();
            let mut a = &jt * &j;
            for k in 0..a.nrows() {
                a[(k, k)] *= 1.0 + HELDOUT_DAMPING;
                a[(k, k)] += 1e-300;
            }
            let g = &jt * (-&r);
            let delta = a
                .clone()
                .cholesky()
                .map(|c| c.solve(&g))
                .unwrap_or_else(|| linear_refit(&j, &(-r.clone())).step);
            let theta: Vec<f64> = f
                .theta
                .iter()
                .zip(delta.iter())
                .zip(&tr)
                .map(|((t, d), tr)| {
                    let v = t + d;
                    let lo = tr.to_param(-30.0);
                    let hi = tr.to_param(30.0);
                    v.clamp(lo, hi)
                })
                .collect();
            let p = obj.rig_params(&theta);
            let rr = obj
                .residuals_for_tests(&p, held, &f.residuals)
                .unwrap_or_else(|| f.residuals.clone());
            let mut jh = 0.0;
            let mut n = 0;
            for b in &obj.blocks {
                if held[b.test] {
                    jh += block_objective(b, &rr);
                    n += b.len;
                }
            }
            HeldoutObjective {
                objective: jh,
                n_residuals: n,
            }
        })
        .collect()
}

/// Held-out error ratio of a model against a reference (fold by fold, the same folds), over
/// the folds whose held-out prediction the change moves beyond the noise (|ΔJ| > 3·√(2n)):
/// the geometric mean of the per-fold ratios J_heldout(model)/J_heldout(reference), so that
/// no single fold of large misfit dominates; 1 when no fold moves.
pub fn heldout_ratio(model: &[HeldoutObjective], reference: &[HeldoutObjective]) -> f64 {
    let mut s = 0.0;
    let mut k = 0usize;
    for (m, r) in model.iter().zip(reference) {
        if (m.objective - r.objective).abs() > 3.0 * (2.0 * r.n_residuals as f64).sqrt()
            && m.objective > 0.0
            && r.objective > 0.0
        {
            s += (m.objective / r.objective).ln();
            k += 1;
        }
    }
    if k == 0 { 1.0 } else { (s / k as f64).exp() }
}
