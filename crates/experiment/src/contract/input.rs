//! What an experiment reads besides its parameters: a vehicle file, a rig file, or nothing.

use crate::params::InputFile;
use crate::{InputError, input_file};
use pneumetro_pneumatic::rig::spec::RigSpec;
use pneumetro_vehicle::VehicleSpec;
use std::path::Path;

/// Which file an experiment reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputKind {
    /// A vehicle file (`vehicles/*.toml`).
    Vehicle,
    /// An air-spring rig file (`vehicles/rigs/*.toml`).
    Rig,
    /// Nothing.
    None,
}

/// The input of an experiment, loaded from the run's file.
pub trait ExperimentInput: Sized + Send + Sync {
    /// Which file it is.
    const KIND: InputKind;
    /// Reads it from `file` (always `Some` unless [`ExperimentInput::KIND`] is `None`).
    fn read(file: Option<&InputFile>) -> Result<Self, InputError>;
    /// The file it was read from, with its digest.
    fn file(&self) -> Option<&InputFile>;
}

fn required(file: Option<&InputFile>, what: &str) -> Result<InputFile, InputError> {
    file.cloned().ok_or_else(|| {
        InputError::invalid(
            None,
            "vehicle",
            format!("this experiment needs a {what} file"),
        )
    })
}

/// A vehicle file and its parsed description.
#[derive(Clone, Debug)]
pub struct VehicleInput {
    /// The file and its SHA-256.
    pub file: InputFile,
    /// The vehicle (with its `extends` resolved).
    pub spec: VehicleSpec,
}

impl VehicleInput {
    /// Reads the vehicle file at `path`.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, InputError> {
        let file = input_file(path.as_ref(), "vehicle", None)?;
        <Self as ExperimentInput>::read(Some(&file))
    }
}

impl ExperimentInput for VehicleInput {
    const KIND: InputKind = InputKind::Vehicle;
    fn read(file: Option<&InputFile>) -> Result<Self, InputError> {
        let file = required(file, "vehicle")?;
        let spec = VehicleSpec::from_file(&file.path)
            .map_err(|e| InputError::invalid(None, "vehicle", e.to_string()))?;
        Ok(Self { file, spec })
    }
    fn file(&self) -> Option<&InputFile> {
        Some(&self.file)
    }
}

/// An air-spring rig file and its parsed description.
#[derive(Clone, Debug)]
pub struct RigInput {
    /// The file and its SHA-256.
    pub file: InputFile,
    /// The rig.
    pub spec: RigSpec,
}

impl RigInput {
    /// Reads the rig file at `path`.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, InputError> {
        let file = input_file(path.as_ref(), "rig", None)?;
        <Self as ExperimentInput>::read(Some(&file))
    }
}

impl ExperimentInput for RigInput {
    const KIND: InputKind = InputKind::Rig;
    fn read(file: Option<&InputFile>) -> Result<Self, InputError> {
        let file = required(file, "rig")?;
        let spec = RigSpec::from_file(&file.path)
            .map_err(|e| InputError::invalid(None, "rig", e.to_string()))?;
        Ok(Self { file, spec })
    }
    fn file(&self) -> Option<&InputFile> {
        Some(&self.file)
    }
}

/// No input file.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoInput;

impl ExperimentInput for NoInput {
    const KIND: InputKind = InputKind::None;
    fn read(_: Option<&InputFile>) -> Result<Self, InputError> {
        Ok(NoInput)
    }
    fn file(&self) -> Option<&InputFile> {
        None
    }
}
