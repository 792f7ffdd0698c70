//! The identification workflow (docs/identification.md#workflow): objective, baseline fit,
//! goodness of fit against a calibrated null, signature diagnosis, candidate refits, verdict.

pub mod baseline;
pub mod identify;
pub mod null;
pub mod objective;
pub mod signature;
pub mod thresholds;

pub use identify::{Diagnosis, IdentifyOptions, ModelFit, identify};
