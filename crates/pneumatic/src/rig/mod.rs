//! The air-spring rig (thesis §2.2, §3.1): a bellows driven by a displacement-controlled actuator,
//! connected or not to an auxiliary tank by one of several lines, simulated with any of the
//! models of chapter 2. Sine dwells give the dynamic stiffness, phase and damping (Fig. 2.2);
//! step and quasi-static tests give time histories.

pub mod build;
pub mod command;
pub mod dwell;
pub mod extension;
pub mod harmonic;
pub mod history;
pub mod model;
pub mod motion;
pub mod solve;
pub mod spec;
pub mod system;

pub use build::{CompiledRig, RigKind, RigOptions};
pub use command::{RigCommand, RigReport, RigTest, parse_amplitudes, parse_models, run};
pub use dwell::{DwellPoint, DwellSettings, parse_frequencies, sine_dwell};
pub use extension::{MaxwellBranch, RigExtension, RigSignals};
pub use harmonic::{Harmonic, analyse};
pub use history::{History, system_history, time_history};
pub use model::RigModel;
pub use motion::Motion;
pub use solve::{RigError, RigRun, SolveSettings};
pub use spec::RigSpec;
pub use system::{OUTPUTS, Plant, RigSystem, RigWorkspace};
