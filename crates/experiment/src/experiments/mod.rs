//! The experiments a user runs, one folder each.

pub mod comfort;
pub mod compare;
pub mod cosim_study;
pub mod curve;
pub mod dqq;
pub mod leak;
pub mod loading;
pub mod running_car;
pub mod synthetic;
pub mod vehicle_run;
