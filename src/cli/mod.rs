//! The subcommands of `pneumetro`, one module each.

pub mod batch;
pub mod common;
pub mod frf;
pub mod identify;
pub mod merge;
pub mod modes;
pub mod perf;
pub mod rig;
pub mod run;
pub mod synth;
