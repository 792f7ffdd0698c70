//! The identification workflow (docs/identification.md#workflow), stage by
//! stage: reduce the dataset; fit the baseline and test it against a calibrated null; rank
//! library mechanisms by how much of the residual their signature explains, refit the
//! plausible ones with the extended model and accept by LR (bootstrap null, Holm) + BIC +
//! held-out gain + a physical parameter away from its null, forward selection up to three
//! mechanisms; conclude with the final model, the held-out gain and the verdict.

use super::baseline::{activate, baseline_objective};
use super::baseline_fit::fit_baseline;
use super::diagnosis::{Diagnosis, conclude};
use super::model_fit::ModelFit;
use super::objective::Objective;
use super::run_log::RunLog;
use super::selection::select_mechanisms;
use super::thresholds::{GOF_REPLICATES, LR_REPLICATES, MAX_ROUNDS};
use crate::dataset::Dataset;
use crate::model::Numerics;
use crate::reduce::{ReduceError, TestReduction, reduce_dataset};

/// Options of a run.
#[derive(Clone, Debug)]
pub struct IdentifyOptions {
    pub numerics: Numerics,
    /// Bootstrap replicates of each goodness-of-fit null.
    pub gof_replicates: usize,
    /// Bootstrap replicates of each likelihood-ratio null.
    pub lr_replicates: usize,
    /// Seed of the parametric bootstrap.
    pub seed: u64,
    /// Forward-selection rounds at most.
    pub max_rounds: usize,
    /// Levenberg–Marquardt iterations of the baseline fit at most.
    pub baseline_iterations: usize,
    /// Levenberg–Marquardt iterations of each candidate refit at most.
    pub candidate_iterations: usize,
    /// Print each decision to stderr as it is taken.
    pub verbose: bool,
}

impl Default for IdentifyOptions {
    fn default() -> Self {
        Self {
            numerics: Numerics::model(),
            gof_replicates: GOF_REPLICATES,
            lr_replicates: LR_REPLICATES,
            seed: 20260,
            max_rounds: MAX_ROUNDS,
            baseline_iterations: 30,
            candidate_iterations: 8,
            verbose: false,
        }
    }
}

/// Why identification could not run.
#[derive(Debug, thiserror::Error)]
pub enum IdentifyError {
    #[error(transparent)]
    Reduce(#[from] ReduceError),
    #[error("the {0} model could not be evaluated at its starting point (simulation failed)")]
    Evaluation(String),
}

/// What every stage of a run reads: the dataset, its reduction and the options. Every model
/// of the run is the baseline plus a list of active library mechanisms.
#[derive(Clone, Copy)]
pub(crate) struct RunContext<'d, 'r> {
    pub ds: &'d Dataset,
    /// Reduction of each test of `ds`, in manifest order.
    pub reductions: &'r [TestReduction],
    pub opts: &'r IdentifyOptions,
}

impl<'d> RunContext<'d, '_> {
    /// The objective of the baseline extended by the mechanisms `active` (library indices,
    /// in order of acceptance; their parameters follow the baseline's in that order).
    pub fn objective(&self, active: &[usize]) -> Objective<'d> {
        let mut o = baseline_objective(self.ds, self.reductions, self.opts.numerics);
        for &mi in active {
            activate(&mut o, mi);
        }
        o
    }
}

/// The result of a run.
#[derive(Clone, Debug)]
pub struct Identification {
    pub diagnosis: Diagnosis,
    /// Reduction of each test of the dataset, in manifest order.
    pub reductions: Vec<TestReduction>,
    /// The baseline fit, then the fit of each accepted model in order of acceptance.
    pub fits: Vec<ModelFit>,
}

impl Identification {
    /// The baseline fit.
    pub fn baseline_fit(&self) -> &ModelFit {
        self.fits.first().expect("a run holds its baseline fit")
    }

    /// The fit of the final model (the baseline when no mechanism is accepted).
    pub fn final_fit(&self) -> &ModelFit {
        self.fits.last().expect("a run holds its baseline fit")
    }
}

/// Runs the whole workflow on a dataset.
pub fn identify(ds: &Dataset, opts: &IdentifyOptions) -> Result<Identification, IdentifyError> {
    let mut log = RunLog::new(opts.verbose);
    let reductions = reduce_dataset(ds)?;
    log.lap("reduction");
    let run = RunContext {
        ds,
        reductions: &reductions,
        opts,
    };
    let baseline = fit_baseline(&run, &mut log)?;
    let selection = select_mechanisms(&run, &baseline, &mut log);
    let diagnosis = conclude(&run, &baseline, &selection, log);
    Ok(Identification {
        diagnosis,
        reductions,
        fits: selection.fits,
    })
}
