//! Ranking of the library mechanisms by their signature score (docs/identification.md#workflow,
//! step 4): how much of the current fit's residual each mechanism's own direction can
//! remove, and the shortlist of plausible ones to refit.

use super::candidate::CandidateReport;
use super::model_fit::ModelFit;
use super::objective::Objective;
use super::thresholds::{MAX_REFITS_PER_ROUND, SCORE_MIN, SCORE_RELATIVE_MIN};
use crate::dataset::Manifest;
use nalgebra::DVector;

/// Signature score of one library mechanism at the current fit.
#[derive(Clone, Debug)]
pub struct SignatureScore {
    /// Library index of the mechanism.
    pub mechanism: usize,
    /// Linearised objective decrease along the mechanism's direction once the fitted
    /// parameters' directions are projected out (a score statistic), dimensionless.
    pub score: f64,
    /// The mechanism's parameter values (each in its unit) of the probe that scored best.
    pub probe: Vec<f64>,
    /// Multiple of the step from the mechanism's null to `probe` that minimises the
    /// linearised objective, dimensionless.
    pub step: f64,
}

/// Shape-parameter probes of the signature score: full parameter vectors of the mechanism,
/// each in its units.
fn shape_probes(name: &str, start: &[f64]) -> Vec<Vec<f64>> {
    match name {
        "rubber_friction" => [2e-4, 1e-3, 4e-3]
            .iter()
            .map(|&x2| vec![start[0], x2])
            .collect(),
        "rubber_viscoelastic" => [-0.3, 0.0, 0.3]
            .iter()
            .map(|&a| vec![start[0], a])
            .collect(),
        "emergency_spring_contact" => [0.75, 0.9, 1.0]
            .iter()
            .map(|&g| vec![start[0], start[1] * g / 0.9])
            .collect(),
        _ => vec![start.to_vec()],
    }
}

/// Signature score of mechanism `mi` at the fit `f` of `obj`: the objective decrease
/// achievable along its direction (from its null to its probe values) once the fitted
/// parameters' directions are projected out.
pub fn score(obj: &Objective<'_>, f: &ModelFit, mi: usize) -> SignatureScore {
    let m = &obj.mechanisms[mi];
    let start: Vec<f64> = m.params.iter().map(|p| p.start).collect();
    let base_p = obj.rig_params(&f.theta);
    let r0 = DVector::from_column_slice(&f.residuals);
    // orthonormal basis of the fitted directions
    let q = f.jacobian.clone().qr().q();
    let mut best = SignatureScore {
        mechanism: mi,
        score: 0.0,
        probe: start.clone(),
        step: 0.0,
    };
    for probe in shape_probes(m.name, &start) {
        let mut p = base_p.clone();
        m.apply(&probe, &mut p);
        let Some(r1) = obj.residuals_for_params(&p) else {
            continue;
        };
        let g = DVector::from_column_slice(&r1) - &r0;
        let g_perp = &g - &q * (q.transpose() * &g);
        let gg = g_perp.norm_squared();
        if gg <= 0.0 {
            continue;
        }
        let c = g_perp.dot(&r0);
        let delta = -c / gg; // multiple of the probe step that minimises |r0 + δ g⊥|
        let two_sided = m.params[0].null > m.params[0].lower;
        if delta <= 0.0 && !two_sided {
            continue;
        }
        let s = c * c / gg;
        if s > best.score {
            best = SignatureScore {
                mechanism: mi,
                score: s,
                probe,
                step: delta,
            };
        }
    }
    best
}

/// Scores every library mechanism that is not active in `current` and applies to the
/// dataset of `manifest`, best first.
pub fn rank(obj: &Objective<'_>, current: &ModelFit, manifest: &Manifest) -> Vec<SignatureScore> {
    let mut scored: Vec<SignatureScore> = (0..obj.mechanisms.len())
        .filter(|mi| !current.active.contains(mi) && obj.mechanisms[*mi].applicable(manifest))
        .map(|mi| score(obj, current, mi))
        .collect();
    scored.sort_by(|a, b| b.score.partial_cmp(&a.score).unwrap());
    scored
}

/// The candidates of a round split by their signature score.
pub struct Shortlist {
    /// The plausible candidates, best score first, to be refitted.
    pub plausible: Vec<SignatureScore>,
    /// Reports of the others (not refitted), in score order.
    pub passed_over: Vec<CandidateReport>,
}

/// Shortlists the ranked scores of round `round`: at most the best few whose score reaches
/// both the absolute minimum and a fraction of the round's best.
pub fn shortlist(obj: &Objective<'_>, ranked: &[SignatureScore], round: usize) -> Shortlist {
    let top = ranked.first().map(|s| s.score).unwrap_or(0.0);
    let plausible: Vec<SignatureScore> = ranked
        .iter()
        .filter(|s| s.score >= SCORE_MIN && s.score >= SCORE_RELATIVE_MIN * top)
        .take(MAX_REFITS_PER_ROUND)
        .cloned()
        .collect();
    let passed_over = ranked
        .iter()
        .filter(|s| {
            s.score < SCORE_MIN || !plausible.iter().any(|p| p.mechanism == s.mechanism)
        })
        .map(|s| {
            let reason = if s.score < SCORE_MIN {
                format!("signature score {:.1} below {SCORE_MIN}", s.score)
            } else {
                format!(
                    "signature score below {SCORE_RELATIVE_MIN} of the round's best, or not among the best {MAX_REFITS_PER_ROUND}"
                )
            };
            CandidateReport::not_refitted(obj.mechanisms[s.mechanism].name, round, s.score, reason)
        })
        .collect();
    Shortlist {
        plausible,
        passed_over,
    }
}
