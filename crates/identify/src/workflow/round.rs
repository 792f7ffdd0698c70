//! One round of the forward selection (docs/identification.md#workflow, steps 4–6): rank the
//! inactive mechanisms by signature score, refit the plausible ones, adjust their LR tests
//! by Holm, and accept the best passing one unless the next ties with it.

use super::candidate::{CandidateReport, RefittedCandidate, refit_candidate};
use super::diagnosis::Accepted;
use super::gof::goodness;
use super::heldout::Fold;
use super::identify::RunContext;
use super::run_log::RunLog;
use super::scoring::{Shortlist, rank, shortlist};
use super::selection::SelectedModel;
use super::thresholds::{FAMILY_ALPHA, TIE_DELTA_BIC, TIE_Z};
use super::tie::{Tie, tie};
use crate::stats::criteria::holm_adjust;

/// What a round starts from.
pub struct RoundInput<'a> {
    /// Round number (from 1).
    pub round: usize,
    /// The model the round extends.
    pub current: &'a SelectedModel,
    /// The run's held-out folds.
    pub folds: &'a [Fold],
}

/// How a round ends.
pub enum RoundOutcome {
    /// No refitted candidate passes every condition.
    NoneAccepted,
    /// The two best passing candidates tie.
    Ambiguous(Tie),
    /// The best passing candidate is accepted.
    Accepted(Box<Acceptance>),
}

/// The accepted candidate of a round.
pub struct Acceptance {
    pub mechanism: Accepted,
    /// The extended model, tested against its own goodness-of-fit null.
    pub model: SelectedModel,
}

/// A finished round.
pub struct RoundResult {
    /// Every candidate of the round: those not refitted in score order, then the refitted
    /// ones (the accepted one first).
    pub candidates: Vec<CandidateReport>,
    pub outcome: RoundOutcome,
}

/// Holm-adjusts the LR p-values of a round's refitted candidates; those at or above the
/// family level fail.
fn apply_holm(refitted: &mut [RefittedCandidate]) {
    let adj = holm_adjust(
        &refitted
            .iter()
            .map(|r| r.report.lr_p_value)
            .collect::<Vec<_>>(),
    );
    for (r, a) in refitted.iter_mut().zip(&adj) {
        r.report.lr_p_holm = *a;
        if *a >= FAMILY_ALPHA {
            r.report
                .failed
                .push(format!("LR test Holm-adjusted p = {a:.4} ≥ {FAMILY_ALPHA}"));
        }
    }
}

/// Indices of the candidates that pass every condition, largest BIC decrease first.
fn passing_by_bic(refitted: &[RefittedCandidate]) -> Vec<usize> {
    let mut passing: Vec<usize> = (0..refitted.len())
        .filter(|&i| refitted[i].report.failed.is_empty())
        .collect();
    passing.sort_by(|&a, &b| {
        refitted[b]
            .report
            .delta_bic
            .partial_cmp(&refitted[a].report.delta_bic)
            .unwrap()
    });
    passing
}

/// Runs one round of the selection.
pub fn run_round(
    run: &RunContext<'_, '_>,
    input: &RoundInput<'_>,
    log: &mut RunLog,
) -> RoundResult {
    let round = input.round;
    let cur_obj = run.objective(&input.current.fit.active);
    // Step 4: rank by signature score.
    let ranked = rank(&cur_obj, &input.current.fit, &run.ds.manifest);
    log.lap(format!("round {round}: signature scores"));
    log.note(format!(
        "round {round}: signature scores {}",
        ranked
            .iter()
            .map(|s| format!("{} {:.1}", cur_obj.mechanisms[s.mechanism].name, s.score))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    let Shortlist {
        plausible,
        passed_over,
    } = shortlist(&cur_obj, &ranked, round);
    let mut candidates = passed_over;
    // Step 5: refit each plausible candidate.
    let mut refitted = Vec::new();
    for s in &plausible {
        if let Some(r) = refit_candidate(run, input, s, log) {
            refitted.push(r);
        }
    }
    apply_holm(&mut refitted);
    let passing = passing_by_bic(&refitted);
    for r in &refitted {
        let c = &r.report;
        log.note(format!(
            "round {round}: {} ΔJ = {:.1}, ΔBIC = {:.1}, LR p = {:.4} (Holm {:.4}), held-out ratio {:.3}{}",
            c.mechanism,
            c.delta_j,
            c.delta_bic,
            c.lr_p_value,
            c.lr_p_holm,
            c.heldout_error_ratio,
            if c.failed.is_empty() {
                ": passes".to_string()
            } else {
                format!(": fails ({})", c.failed.join("; "))
            }
        ));
    }
    let Some(&best) = passing.first() else {
        candidates.extend(refitted.into_iter().map(|r| r.report));
        log.note(format!("round {round}: no candidate accepted"));
        return RoundResult {
            candidates,
            outcome: RoundOutcome::NoneAccepted,
        };
    };
    // Step 6: a tie between the two best is ambiguous.
    if let Some(&second) = passing.get(1)
        && let Some(t) = tie(&refitted[best], &refitted[second], &cur_obj.mechanisms)
    {
        let (a, b, gap, limit) = (&t.first, &t.second, t.bic_gap, t.limit);
        log.note(format!(
            "round {round}: {a} and {b} tie (ΔBIC differ by {gap:.1} < {limit:.1} = max({TIE_DELTA_BIC}, {TIE_Z}·2·|r_a − r_b|)): ambiguous"
        ));
        candidates.extend(refitted.into_iter().map(|r| r.report));
        return RoundResult {
            candidates,
            outcome: RoundOutcome::Ambiguous(t),
        };
    }
    let RefittedCandidate {
        report: mut rep,
        fit: ef,
        heldout: ho,
    } = refitted.swap_remove(best);
    rep.accepted = true;
    let mi = *ef.active.last().expect("extended");
    let mechanism = Accepted {
        mechanism: rep.mechanism.clone(),
        parameters: rep.parameters.clone(),
        ci95: rep.ci95.clone(),
        explanation: cur_obj.mechanisms[mi].explanation.into(),
    };
    candidates.push(rep);
    candidates.extend(refitted.into_iter().map(|r| r.report));
    let ext_obj = run.objective(&ef.active);
    let gof = goodness(&ext_obj, &ef, run.opts.gof_replicates, run.opts.seed, round);
    log.lap(format!("round {round}: goodness-of-fit null"));
    log.note(format!(
        "round {round}: accepted {}; goodness of fit now p = {:.4}",
        mechanism.mechanism, gof.p_value
    ));
    RoundResult {
        candidates,
        outcome: RoundOutcome::Accepted(Box::new(Acceptance {
            mechanism,
            model: SelectedModel {
                fit: ef,
                gof,
                heldout: ho,
            },
        })),
    }
}
