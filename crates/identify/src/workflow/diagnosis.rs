//! The final stage of a run (docs/identification.md#workflow, step 6): the final model against
//! the baseline — per test, per held-out fold, the held-out error ratio — where a residual
//! remains, and the diagnosis (`diagnosis.json`) that gathers every stage.

use super::baseline_fit::BaselineStage;
use super::candidate::CandidateReport;
use super::heldout::{block_objective, heldout_ratio};
use super::identify::RunContext;
use super::run_log::{RunLog, StageTime};
use super::selection::{Selection, Verdict};
use super::signature::{Feature, GroupMisfit, features};
use super::summary::{FitSummary, summarise};
use crate::dataset::TestSpec;
use serde::Serialize;
use std::collections::BTreeMap;

/// An accepted mechanism.
#[derive(Clone, Debug, Serialize)]
pub struct Accepted {
    pub mechanism: String,
    /// Estimates of its parameters, each in its unit.
    pub parameters: BTreeMap<String, f64>,
    /// 95 % intervals, each in its parameter's unit.
    pub ci95: BTreeMap<String, [f64; 2]>,
    /// What the mechanism is, in plain words.
    pub explanation: String,
}

/// Per-test objective before and after.
#[derive(Clone, Debug, Serialize)]
pub struct TestGain {
    pub test: String,
    /// Σ r² of the test under the baseline fit, dimensionless.
    pub baseline_j: f64,
    /// Σ r² of the test under the final fit, dimensionless.
    pub final_j: f64,
    /// Number of the test's residuals.
    pub n: usize,
}

/// Held-out gain of the final model over the baseline.
#[derive(Clone, Debug, Serialize)]
pub struct Gain {
    /// J_heldout(final)/J_heldout(baseline) over the folds the change moves, dimensionless.
    pub heldout_error_ratio: f64,
    pub folds: Vec<FoldGain>,
    pub per_test: Vec<TestGain>,
}

/// One held-out fold.
#[derive(Clone, Debug, Serialize)]
pub struct FoldGain {
    pub fold: String,
    /// Held-out Σ r² of the fold under the baseline, dimensionless.
    pub baseline_j: f64,
    /// Held-out Σ r² of the fold under the final model, dimensionless.
    pub final_j: f64,
    /// Number of the fold's residuals.
    pub n: usize,
}

/// The result of a run (`diagnosis.json`).
#[derive(Clone, Debug, Serialize)]
pub struct Diagnosis {
    pub verdict: String,
    pub accepted: Vec<Accepted>,
    pub candidates: Vec<CandidateReport>,
    pub baseline: FitSummary,
    #[serde(rename = "final")]
    pub final_model: FitSummary,
    pub gain: Gain,
    /// For `ambiguous`: the tied names and the test that would separate them.
    pub ambiguous_between: Vec<String>,
    pub separating_test: Option<String>,
    /// For `unexplained` (or a remainder after acceptance): where the residual lives.
    pub remainder: Vec<GroupMisfit>,
    pub signature: Vec<Feature>,
    pub decision_path: Vec<String>,
    /// Wall time of each stage (reduction, fits, bootstrap nulls, held-out checks), s.
    pub stage_times: Vec<StageTime>,
    /// Wall time of the whole run, s.
    pub wall_time_s: f64,
    pub dataset: String,
}

/// Residual groups of largest mean square reported as the remainder.
const REMAINDER_GROUPS: usize = 6;

/// The final model against the baseline, test by test and fold by fold.
/// `tests` are the manifest's tests.
fn gain(baseline: &BaselineStage<'_>, selection: &Selection, tests: &[TestSpec]) -> Gain {
    let (base, fin) = (&baseline.model, &selection.final_model);
    let per_test = baseline
        .objective
        .blocks
        .iter()
        .map(|b| TestGain {
            test: tests[b.test].id.clone(),
            baseline_j: block_objective(b, &base.fit.residuals),
            final_j: block_objective(b, &fin.fit.residuals),
            n: b.len,
        })
        .collect();
    let folds = baseline
        .folds
        .iter()
        .zip(base.heldout.iter().zip(&fin.heldout))
        .map(|(fold, (b, f))| FoldGain {
            fold: fold.name.clone(),
            baseline_j: b.objective,
            final_j: f.objective,
            n: b.n_residuals,
        })
        .collect();
    Gain {
        heldout_error_ratio: heldout_ratio(&fin.heldout, &base.heldout),
        folds,
        per_test,
    }
}

/// Concludes the run: the final model's summary and remainder, the gain over the baseline,
/// and the record of the run.
pub fn conclude(
    run: &RunContext<'_, '_>,
    baseline: &BaselineStage<'_>,
    selection: &Selection,
    mut log: RunLog,
) -> Diagnosis {
    let fin = &selection.final_model;
    let remainder = if selection.verdict == Verdict::Unexplained
        || (selection.verdict == Verdict::Explained && !fin.gof.passes)
    {
        let final_obj = run.objective(&fin.fit.active);
        let mut g = features(&final_obj, &fin.fit.residuals).groups;
        g.sort_by(|a, b| b.mean_square.partial_cmp(&a.mean_square).unwrap());
        g.into_iter().take(REMAINDER_GROUPS).collect()
    } else {
        Vec::new()
    };
    let gain = gain(baseline, selection, &run.ds.manifest.tests);
    log.lap("final summary");
    let record = log.finish();
    Diagnosis {
        verdict: selection.verdict.as_str().into(),
        accepted: selection.accepted.clone(),
        candidates: selection.candidates.clone(),
        baseline: summarise(&baseline.model.fit, baseline.model.gof.clone()),
        final_model: summarise(&fin.fit, fin.gof.clone()),
        gain,
        ambiguous_between: selection.ambiguous_between.clone(),
        separating_test: selection.separating_test.clone(),
        remainder,
        signature: baseline.signature.clone(),
        decision_path: record.decision_path,
        stage_times: record.stage_times,
        wall_time_s: record.wall_time_s,
        dataset: run.ds.manifest.name.clone(),
    }
}
