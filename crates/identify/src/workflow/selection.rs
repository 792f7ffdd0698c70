//! Forward selection of library mechanisms (docs/identification.md#workflow, steps 4–6): from
//! the baseline, one round after another adds the best passing candidate until the model
//! fits, a round accepts none, two candidates tie, or the rounds run out.

use super::baseline_fit::BaselineStage;
use super::candidate::CandidateReport;
use super::diagnosis::Accepted;
use super::gof::Gof;
use super::heldout::HeldoutObjective;
use super::identify::RunContext;
use super::model_fit::ModelFit;
use super::round::{Acceptance, RoundInput, RoundOutcome, run_round};
use super::run_log::RunLog;

/// The verdict of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// The baseline fits within the noise.
    NoSignificantDiscrepancy,
    /// The accepted mechanisms make the model fit within the noise.
    Explained,
    /// Two candidates tie.
    Ambiguous,
    /// The selection stopped with the model still misfitting.
    Unexplained,
}

impl Verdict {
    /// The name written to the diagnosis.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::NoSignificantDiscrepancy => "no_significant_discrepancy",
            Self::Explained => "explained",
            Self::Ambiguous => "ambiguous",
            Self::Unexplained => "unexplained",
        }
    }
}

/// A model the selection holds: its fit, its goodness of fit and its held-out objectives
/// (one per fold of the run).
#[derive(Clone, Debug)]
pub struct SelectedModel {
    pub fit: ModelFit,
    pub gof: Gof,
    pub heldout: Vec<HeldoutObjective>,
}

/// The outcome of the selection.
pub struct Selection {
    pub verdict: Verdict,
    /// Accepted mechanisms, in order of acceptance.
    pub accepted: Vec<Accepted>,
    /// Every candidate of every round, round by round.
    pub candidates: Vec<CandidateReport>,
    /// For `ambiguous`: the tied mechanisms, the better first.
    pub ambiguous_between: Vec<String>,
    /// For `ambiguous`: the test that would separate them.
    pub separating_test: Option<String>,
    /// The last accepted model (the baseline when none is).
    pub final_model: SelectedModel,
    /// The baseline fit, then the fit of each accepted model in order.
    pub fits: Vec<ModelFit>,
}

/// Runs the selection from the baseline.
pub fn select_mechanisms(
    run: &RunContext<'_, '_>,
    baseline: &BaselineStage<'_>,
    log: &mut RunLog,
) -> Selection {
    let mut sel = Selection {
        verdict: Verdict::Unexplained,
        accepted: Vec::new(),
        candidates: Vec::new(),
        ambiguous_between: Vec::new(),
        separating_test: None,
        final_model: baseline.model.clone(),
        fits: vec![baseline.model.fit.clone()],
    };
    if baseline.model.gof.passes {
        sel.verdict = Verdict::NoSignificantDiscrepancy;
        log.note("goodness of fit passes: stop".into());
        return sel;
    }
    for round in 1..=run.opts.max_rounds {
        let result = run_round(
            run,
            &RoundInput {
                round,
                current: &sel.final_model,
                folds: &baseline.folds,
            },
            log,
        );
        sel.candidates.extend(result.candidates);
        match result.outcome {
            RoundOutcome::NoneAccepted => break,
            RoundOutcome::Ambiguous(tie) => {
                sel.verdict = Verdict::Ambiguous;
                sel.separating_test = Some(tie.separating_test);
                sel.ambiguous_between = vec![tie.first, tie.second];
                break;
            }
            RoundOutcome::Accepted(acceptance) => {
                let Acceptance { mechanism, model } = *acceptance;
                sel.accepted.push(mechanism);
                sel.final_model = model;
                sel.fits.push(sel.final_model.fit.clone());
                if sel.final_model.gof.passes {
                    sel.verdict = Verdict::Explained;
                    break;
                }
            }
        }
    }
    sel
}
