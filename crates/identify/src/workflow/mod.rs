//! The identification workflow (docs/identification.md#workflow): objective, baseline fit,
//! goodness of fit against a calibrated null, signature diagnosis, candidate refits, verdict.
//!
//! The stages of a run, in order: [`identify`] reduces the dataset and drives them;
//! `baseline_fit` fits and tests the baseline; `selection` runs the forward selection, one
//! `round` at a time (`scoring` ranks, `candidate` refits and tests, `tie` separates the two
//! best); `diagnosis` concludes with the final model and the held-out gain.

pub mod baseline;
mod baseline_fit;
mod candidate;
mod diagnosis;
mod gof;
mod heldout;
pub mod identify;
mod model_fit;
pub mod null;
pub mod objective;
mod round;
mod run_log;
mod scoring;
mod selection;
pub mod signature;
mod summary;
pub mod thresholds;
mod tie;

pub use candidate::CandidateReport;
pub use diagnosis::{Accepted, Diagnosis, FoldGain, Gain, TestGain};
pub use gof::Gof;
pub use identify::{Identification, IdentifyError, IdentifyOptions, identify};
pub use model_fit::ModelFit;
pub use run_log::StageTime;
pub use summary::{FitStats, FitSummary};
