//! `extends`: a vehicle or circuit file written over base files. `extends = "base.toml"` or
//! `extends = ["base.toml", "parts/extra.toml", …]` reads the bases (each resolved from the
//! folder of the file that names it, and itself possibly extending others), merges them in order
//! and then this file over the result ([`super::merge_tables`]: tables recursively, arrays of
//! named tables by `name`, `remove = true` deletes). A file reached again while it is being read
//! is a cycle: the error names the chain of files.

use super::merge::merge_tables;
use crate::VehicleError;
use std::path::{Path, PathBuf};

/// Most nested levels of `extends`.
pub const MAX_EXTENDS_DEPTH: usize = 32;

/// Reads `path` with its `extends` chain resolved into one table (the `extends` key removed).
pub fn read_with_extends(path: &Path) -> Result<toml::Table, VehicleError> {
    read(path, &mut Vec::new())
}

fn chain(stack: &[PathBuf], last: &Path) -> String {
    stack
        .iter()
        .map(|p| p.display().to_string())
        .chain(std::iter::once(last.display().to_string()))
        .collect::<Vec<_>>()
        .join(" → ")
}

fn read(path: &Path, stack: &mut Vec<PathBuf>) -> Result<toml::Table, VehicleError> {
    let file = path.display().to_string();
    let canonical = std::fs::canonicalize(path).map_err(|e| VehicleError::Io {
        file: file.clone(),
        message: match stack.last() {
            Some(parent) => format!("{e} (named in `extends` of {})", parent.display()),
            None => e.to_string(),
        },
    })?;
    if stack.contains(&canonical) {
        return Err(VehicleError::invalid(
            &file,
            "field extends",
            format!("cycle of `extends`: {}", chain(stack, &canonical)),
        ));
    }
    if stack.len() >= MAX_EXTENDS_DEPTH {
        return Err(VehicleError::invalid(
            &file,
            "field extends",
            format!("more than {MAX_EXTENDS_DEPTH} nested `extends`"),
        ));
    }
    let text = std::fs::read_to_string(path).map_err(|e| VehicleError::Io {
        file: file.clone(),
        message: e.to_string(),
    })?;
    let mut table: toml::Table =
        text.parse()
            .map_err(|e: toml::de::Error| VehicleError::Parse {
                file: file.clone(),
                message: e.to_string(),
            })?;
    let Some(bases) = table.remove("extends") else {
        return Ok(table);
    };
    let names: Vec<String> = match bases {
        toml::Value::String(s) => vec![s],
        toml::Value::Array(a) => a
            .into_iter()
            .map(|v| match v {
                toml::Value::String(s) => Ok(s),
                _ => Err(VehicleError::invalid(
                    &file,
                    "field extends",
                    "must be a file path or an array of file paths",
                )),
            })
            .collect::<Result<_, _>>()?,
        _ => {
            return Err(VehicleError::invalid(
                &file,
                "field extends",
                "must be a file path or an array of file paths",
            ));
        }
    };
    if names.is_empty() {
        return Err(VehicleError::invalid(
            &file,
            "field extends",
            "an empty list (give at least one base file)",
        ));
    }
    let folder = path.parent().unwrap_or(Path::new("."));
    stack.push(canonical);
    let mut merged = toml::Table::new();
    for name in &names {
        let base = read(&folder.join(name), stack)?;
        merge_tables(&mut merged, base)
            .map_err(|m| VehicleError::invalid(&file, format!("extends `{name}`"), m))?;
    }
    stack.pop();
    merge_tables(&mut merged, table).map_err(|m| VehicleError::invalid(&file, "extends", m))?;
    Ok(merged)
}
