//! The baseline stage of a run (docs/identification.md#workflow, steps 2–3): fit the baseline
//! model, test it against its goodness-of-fit null, read the features of its residual and
//! set up the held-out folds with the baseline's held-out objectives.

use super::gof::goodness;
use super::heldout::{Fold, folds, heldout};
use super::identify::{IdentifyError, RunContext};
use super::model_fit::fit_model;
use super::objective::Objective;
use super::run_log::RunLog;
use super::selection::SelectedModel;
use super::signature::{Feature, features};

/// The fitted and tested baseline.
pub struct BaselineStage<'d> {
    /// The baseline objective (no mechanism active).
    pub objective: Objective<'d>,
    pub model: SelectedModel,
    /// Features of the baseline residual.
    pub signature: Vec<Feature>,
    /// The held-out folds of the run.
    pub folds: Vec<Fold>,
}

/// Fits and tests the baseline; fails when it cannot be evaluated at its start.
pub fn fit_baseline<'d>(
    run: &RunContext<'d, '_>,
    log: &mut RunLog,
) -> Result<BaselineStage<'d>, IdentifyError> {
    let objective = run.objective(&[]);
    let start: Vec<f64> = objective.defs.iter().map(|d| d.start).collect();
    let fit = fit_model(&objective, &start, run.opts.baseline_iterations, &[])
        .ok_or_else(|| IdentifyError::Evaluation("baseline".into()))?;
    log.lap("baseline fit");
    let gof = goodness(&objective, &fit, run.opts.gof_replicates, run.opts.seed, 0);
    log.lap("baseline goodness-of-fit null");
    log.note(format!(
        "baseline: J = {:.1} over {} residuals, {} parameters; bootstrap p = {:.4} (99 % null quantile {:.1})",
        fit.objective,
        fit.residuals.len(),
        fit.theta.len(),
        gof.p_value,
        gof.null_q99
    ));
    let signature = features(&objective, &fit.residuals).features;
    let folds = folds(&objective);
    let heldout = heldout(&objective, &fit, &folds);
    log.lap("baseline signature and held-out folds");
    Ok(BaselineStage {
        objective,
        model: SelectedModel { fit, gof, heldout },
        signature,
        folds,
    })
}
