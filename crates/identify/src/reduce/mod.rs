//! Data reduction with uncertainties (docs/identification.md#workflow, step 1): sine dwells, step relaxations,
//! quasi-static branches and deflate force–pressure lines.

pub mod complex_stats;
pub mod deflate;
pub mod harmonic;
pub mod noise;
pub mod quasi_static;
pub mod sine;
pub mod step;

pub use complex_stats::ComplexEstimate;
pub use deflate::{DeflateReduction, reduce_deflate};
pub use noise::{NoiseEstimate, correlation_model, estimate_noise, mean_variance};
pub use quasi_static::{QuasiStaticChannels, QuasiStaticReduction, Stroke, reduce_quasi_static};
pub use sine::{SineChannels, SineReduction, reduce_sine};
pub use step::{StepChannels, StepReduction, reduce_step};
pub mod dataset_reduction;
pub use dataset_reduction::{ReduceError, TestReduction, reduce_dataset, reduce_test};
