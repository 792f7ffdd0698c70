//! The vehicle description as written in TOML (serde schema, unknown fields rejected).
//!
//! A vehicle is a set of named bodies, each with its joint (to its own track frame, or to a
//! parent body), its mass properties and named points (markers); force elements, rods and
//! anti-roll bars refer to points as `"body.point"` (or `"body"` for the body origin). The
//! secondary suspension is a set of air springs (force ports) and levers (probes) that a
//! pneumatic circuit connects to; without a circuit, air springs may be linear springs.
//! A file may start with `extends = "other.toml"` (or a list of files): the others are read
//! first and this one is merged over them (tables recursively, arrays of named tables by
//! `name`); see [`read_with_extends`]. Circuit files named by `[pneumatic] circuit_file` are
//! read the same way.
//!
//! Units are SI and in the field names. Frames: x forward, y left, z up; each body's joint
//! places its frame; with `type = "track"` the body moves with 6 dof relative to its own track
//! frame at the vehicle abscissa plus `offset_m`.

mod edits;
mod entries;
mod include;
mod merge;

pub use edits::{CircuitEdits, LeakEdit, with_circuit_option};
pub use entries::*;
pub use include::{MAX_EXTENDS_DEPTH, read_with_extends};
pub use merge::merge_tables;

use crate::VehicleError;
use std::path::Path;

impl VehicleSpec {
    /// Reads a vehicle file, resolving `extends` chains (relative to each file's folder).
    pub fn from_file(path: &Path) -> Result<VehicleSpec, VehicleError> {
        let table = read_with_extends(path)?;
        let file = path.display().to_string();
        let mut spec: VehicleSpec =
            table
                .try_into()
                .map_err(|e: toml::de::Error| VehicleError::Parse {
                    file: file.clone(),
                    message: e.to_string(),
                })?;
        spec.file = file;
        spec.folder = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Ok(spec)
    }

    /// Parses vehicle TOML text (no `extends`); `file` names it in errors, relative paths are
    /// resolved from `folder`.
    pub fn from_toml_str(
        text: &str,
        file: &str,
        folder: &Path,
    ) -> Result<VehicleSpec, VehicleError> {
        let mut spec: VehicleSpec = toml::from_str(text).map_err(|e| VehicleError::Parse {
            file: file.to_string(),
            message: e.to_string(),
        })?;
        if spec.extends.is_some() {
            return Err(VehicleError::invalid(
                file,
                "field extends",
                "`extends` needs a file (use VehicleSpec::from_file)",
            ));
        }
        spec.file = file.to_string();
        spec.folder = folder.to_path_buf();
        Ok(spec)
    }

    /// The pneumatic circuit as a TOML table: the circuit file with its `extends` chain
    /// resolved, or a copy of the inline table.
    pub fn circuit_table(&self) -> Result<toml::Table, VehicleError> {
        let file = self.file.as_str();
        let entry = self.pneumatic.as_ref().ok_or_else(|| {
            VehicleError::invalid(file, "pneumatic", "the vehicle has no [pneumatic] section")
        })?;
        match (&entry.circuit_file, &entry.circuit) {
            (Some(f), None) => read_with_extends(&self.folder.join(f)),
            (None, Some(t)) => Ok(t.clone()),
            _ => Err(VehicleError::invalid(
                file,
                "pneumatic",
                "give exactly one of circuit_file and circuit",
            )),
        }
    }

    /// This vehicle with `circuit` as its inline pneumatic circuit.
    pub fn with_inline_circuit(&self, circuit: toml::Table) -> VehicleSpec {
        let mut out = self.clone();
        out.pneumatic = Some(PneumaticEntry {
            circuit_file: None,
            circuit: Some(circuit),
        });
        out
    }
}
