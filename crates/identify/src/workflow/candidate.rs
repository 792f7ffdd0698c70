//! One candidate mechanism of a round (docs/identification.md#workflow, step 5): refitted as
//! an extension of the current model, then tested — BIC gain, held-out gain, each magnitude
//! parameter away from its null and inside its bounds, and the likelihood-ratio p-value whose
//! Holm adjustment the round applies.

use super::heldout::{HeldoutObjective, heldout, heldout_ratio};
use super::identify::RunContext;
use super::model_fit::{ModelFit, fit_model, transforms};
use super::null::{lr_null, p_value};
use super::objective::Objective;
use super::round::RoundInput;
use super::run_log::RunLog;
use super::scoring::SignatureScore;
use super::thresholds::{AT_BOUND_FRACTION, DELTA_BIC_MIN, HELDOUT_RATIO_MAX};
use crate::mechanism::Mechanism;
use serde::Serialize;
use std::collections::BTreeMap;

/// A scored candidate, refitted or not.
#[derive(Clone, Debug, Serialize)]
pub struct CandidateReport {
    pub mechanism: String,
    /// Selection round (from 1).
    pub round: usize,
    /// Linearised objective decrease along the mechanism's signature (ranking),
    /// dimensionless.
    pub score: f64,
    pub refitted: bool,
    /// Objective decrease J(current) − J(extended), dimensionless.
    pub delta_j: f64,
    /// BIC decrease BIC(current) − BIC(extended), dimensionless.
    pub delta_bic: f64,
    /// Bootstrap p-value of the likelihood-ratio statistic ΔJ.
    pub lr_p_value: f64,
    /// `lr_p_value` adjusted by Holm over the refitted candidates of the round.
    pub lr_p_holm: f64,
    /// Held-out error ratio J_heldout(extended)/J_heldout(current), dimensionless.
    pub heldout_error_ratio: f64,
    /// Estimates of the mechanism's parameters, each in its unit.
    pub parameters: BTreeMap<String, f64>,
    /// 95 % intervals (estimate ± 1.96 standard errors), each in its parameter's unit.
    pub ci95: BTreeMap<String, [f64; 2]>,
    pub accepted: bool,
    /// Conditions that failed (empty when accepted).
    pub failed: Vec<String>,
}

impl CandidateReport {
    /// The report of a candidate of round `round` that is not refitted, and why.
    pub fn not_refitted(mechanism: &str, round: usize, score: f64, reason: String) -> Self {
        Self {
            mechanism: mechanism.into(),
            round,
            score,
            refitted: false,
            delta_j: 0.0,
            delta_bic: f64::NAN,
            lr_p_value: f64::NAN,
            lr_p_holm: f64::NAN,
            heldout_error_ratio: f64::NAN,
            parameters: BTreeMap::new(),
            ci95: BTreeMap::new(),
            accepted: false,
            failed: vec![reason],
        }
    }
}

/// A refitted candidate of a round: its report, its fit and its held-out objectives (one
/// per fold of the run).
pub struct RefittedCandidate {
    pub report: CandidateReport,
    pub fit: ModelFit,
    pub heldout: Vec<HeldoutObjective>,
}

/// Seed of the LR null of library mechanism `mi` in round `round`.
fn lr_seed(seed: u64, mi: usize, round: usize) -> u64 {
    seed.wrapping_add(mi as u64 * 104729 + round as u64)
}

/// Start of the extended fit: the current estimate, then the mechanism's probe values with
/// its magnitude (first parameter) moved from its null by the score's linearised step
/// (within 0.05–20 probe steps), each kept inside its bounds by 0.1 % of their range.
fn extended_start(current_theta: &[f64], m: &Mechanism, s: &SignatureScore) -> Vec<f64> {
    let mut th = current_theta.to_vec();
    for (k, ps) in m.params.iter().enumerate() {
        let mut v = s.probe[k];
        if k == 0 && ps.null.is_finite() {
            v = ps.null + (s.probe[0] - ps.null) * s.step.clamp(0.05, 20.0);
        }
        th.push(v.clamp(
            ps.lower + 1e-3 * (ps.upper - ps.lower),
            ps.upper - 1e-3 * (ps.upper - ps.lower),
        ));
    }
    th
}

/// The extension's parameter estimates with their 95 % intervals, and the parameter
/// conditions they fail.
struct ParameterCheck {
    /// Estimate of each parameter of the mechanism, in its unit.
    parameters: BTreeMap<String, f64>,
    /// 95 % interval of each, in its unit.
    ci95: BTreeMap<String, [f64; 2]>,
    failed: Vec<String>,
}

/// Checks the parameters of mechanism `m` in the extended fit `ef` of `ext_obj`, where they
/// follow the `n_base` parameters of the current model: each magnitude's 95 % interval
/// excludes its null and the estimate is not at a bound; every standard error is finite;
/// the mechanism has a magnitude parameter.
fn check_parameters(
    ext_obj: &Objective<'_>,
    m: &Mechanism,
    ef: &ModelFit,
    n_base: usize,
) -> ParameterCheck {
    let tr = transforms(ext_obj);
    let mut parameters = BTreeMap::new();
    let mut ci95 = BTreeMap::new();
    let mut failed = Vec::new();
    for (k, ps) in m.params.iter().enumerate() {
        let i = n_base + k;
        let v = ef.theta[i];
        let se = ef.uncertainty.se[i];
        parameters.insert(ps.name.to_string(), v);
        ci95.insert(ps.name.to_string(), [v - 1.96 * se, v + 1.96 * se]);
        if ps.null.is_finite() {
            let away = if ps.null <= ps.lower {
                v - 1.96 * se > ps.null
            } else {
                (v - ps.null).abs() > 1.96 * se
            };
            if !away {
                failed.push(format!(
                    "{} = {v:.4e} ± {:.2e}: 95 % interval includes its null {}",
                    ps.name,
                    1.96 * se,
                    ps.null
                ));
            }
            // a magnitude whose null is its lower bound is checked against its upper bound only
            // (closeness to the null is what the interval test above is for)
            let at_bound = if ps.null <= ps.lower {
                v > ps.upper - AT_BOUND_FRACTION * (ps.upper - ps.lower)
            } else {
                tr[i].near_bound(v, AT_BOUND_FRACTION)
            };
            if at_bound && away {
                failed.push(format!(
                    "{} = {v:.4e} at a bound of [{}, {}]",
                    ps.name, ps.lower, ps.upper
                ));
            }
        }
        if !se.is_finite() {
            failed.push(format!("{} not identifiable", ps.name));
        }
    }
    if m.params.iter().all(|ps| !ps.null.is_finite()) {
        failed.push("no magnitude parameter".into());
    }
    ParameterCheck {
        parameters,
        ci95,
        failed,
    }
}

/// Refits the scored candidate `s` as an extension of the round's current model and tests
/// it (all but the Holm adjustment, which needs the whole round); `None` when the extended
/// model cannot be evaluated at its start.
pub fn refit_candidate(
    run: &RunContext<'_, '_>,
    input: &RoundInput<'_>,
    s: &SignatureScore,
    log: &mut RunLog,
) -> Option<RefittedCandidate> {
    let round = input.round;
    let current = &input.current.fit;
    let mi = s.mechanism;
    let mut active = current.active.clone();
    active.push(mi);
    let ext_obj = run.objective(&active);
    let m = &ext_obj.mechanisms[mi];
    let th = extended_start(&current.theta, m, s);
    let refit = fit_model(&ext_obj, &th, run.opts.candidate_iterations, &active);
    log.lap(format!("round {round}: {} refit", m.name));
    let Some(ef) = refit else {
        log.note(format!("round {round}: {} could not be refitted", m.name));
        return None;
    };
    log.progress(&format!(
        "round {round}: refitted {} (J = {:.1}, {} parameters, {})",
        m.name,
        ef.objective,
        ef.theta.len(),
        if ef.converged {
            "converged"
        } else {
            "iteration limit reached"
        }
    ));
    let n_base = current.theta.len();
    let dj = current.objective - ef.objective;
    let dbic = current.bic - ef.bic;
    let bcol = (m.params[0].null <= m.params[0].lower).then_some(n_base);
    let lr = lr_null(
        &ext_obj,
        &ef.jacobian,
        &(0..n_base).collect::<Vec<_>>(),
        bcol,
        run.opts.lr_replicates,
        lr_seed(run.opts.seed, mi, round),
    );
    let p = p_value(dj, &lr);
    log.lap(format!("round {round}: {} LR null", m.name));
    let ho = heldout(&ext_obj, &ef, input.folds);
    log.lap(format!("round {round}: {} held-out folds", m.name));
    let ratio = heldout_ratio(&ho, &input.current.heldout);
    let ParameterCheck {
        parameters,
        ci95,
        mut failed,
    } = check_parameters(&ext_obj, m, &ef, n_base);
    if dbic <= DELTA_BIC_MIN {
        failed.push(format!("ΔBIC {dbic:.1} ≤ {DELTA_BIC_MIN}"));
    }
    if ratio > HELDOUT_RATIO_MAX {
        failed.push(format!(
            "held-out error ratio {ratio:.3} > {HELDOUT_RATIO_MAX}"
        ));
    }
    Some(RefittedCandidate {
        report: CandidateReport {
            mechanism: m.name.into(),
            round,
            score: s.score,
            refitted: true,
            delta_j: dj,
            delta_bic: dbic,
            lr_p_value: p,
            lr_p_holm: f64::NAN,
            heldout_error_ratio: ratio,
            parameters,
            ci95,
            accepted: false,
            failed,
        },
        fit: ef,
        heldout: ho,
    })
}
