//! One resolved run: a scenario, a vehicle file and every parameter value, with its hash.

use crate::error::{InputError, RunError};
use crate::params::{InputFile, ParamValue};
use pneumetro_output::Value;
use pneumetro_output::log::{LogOptions, LogSchema, McapLog};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Version of the canonical configuration layout; part of every run hash.
pub const CONFIG_FORMAT: i64 = 1;

/// Everything a scenario needs to run, fully resolved (defaults filled in, files hashed).
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedRun {
    /// Position in the batch (expansion order); decides shards and table order.
    pub index: usize,
    /// Name of the batch group it comes from.
    pub group: String,
    /// Scenario name.
    pub scenario: String,
    /// Vehicle (or rig) file, if the scenario takes one.
    pub vehicle: Option<InputFile>,
    /// Every parameter with a value, by name.
    pub parameters: BTreeMap<String, ParamValue>,
    hash: String,
}

/// SHA-256 of `bytes`, hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    let digest = Sha256::digest(bytes);
    let mut s = String::with_capacity(64);
    for b in digest {
        s.push_str(&format!("{b:02x}"));
    }
    s
}

/// Reads `path` and hashes it; `field` and `referenced_from` name it in the error.
pub fn input_file(
    path: &Path,
    field: &str,
    referenced_from: Option<&Path>,
) -> Result<InputFile, InputError> {
    let bytes = std::fs::read(path).map_err(|e| InputError::MissingFile {
        path: path.to_path_buf(),
        referenced_from: referenced_from.map(Path::to_path_buf),
        field: field.to_string(),
        reason: e.to_string(),
    })?;
    Ok(InputFile {
        path: path.to_path_buf(),
        sha256: sha256_hex(&bytes),
    })
}

impl ResolvedRun {
    /// A run; its hash is computed from its canonical configuration.
    pub fn new(
        index: usize,
        group: &str,
        scenario: &str,
        vehicle: Option<InputFile>,
        parameters: BTreeMap<String, ParamValue>,
    ) -> Self {
        let mut run = ResolvedRun {
            index,
            group: group.to_string(),
            scenario: scenario.to_string(),
            vehicle,
            parameters,
            hash: String::new(),
        };
        run.hash = sha256_hex(run.config_value().to_json_compact().as_bytes());
        run
    }

    /// The canonical configuration (written to `config.json`, hashed for the directory name):
    /// scenario, vehicle file name and content digest, parameter values. Neither folders nor
    /// the group name nor the index enter it, so the same run has the same hash in any batch
    /// and on any machine.
    pub fn config_value(&self) -> Value {
        let mut m = BTreeMap::new();
        m.insert("format".to_string(), Value::Integer(CONFIG_FORMAT));
        m.insert("scenario".to_string(), Value::from(self.scenario.as_str()));
        m.insert(
            "vehicle".to_string(),
            match &self.vehicle {
                Some(v) => ParamValue::File(v.clone()).canonical(),
                None => Value::Null,
            },
        );
        m.insert(
            "parameters".to_string(),
            Value::Object(
                self.parameters
                    .iter()
                    .map(|(k, v)| (k.clone(), v.canonical()))
                    .collect(),
            ),
        );
        Value::Object(m)
    }

    /// SHA-256 of the canonical configuration, hex.
    pub fn config_hash(&self) -> &str {
        &self.hash
    }

    /// Directory name of the run: `scenario-vehicle-<16 hex digits of the hash>`.
    pub fn dir_name(&self) -> String {
        let vehicle = self
            .vehicle
            .as_ref()
            .and_then(|v| v.path.file_stem())
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "none".to_string());
        let clean = |s: &str| -> String {
            s.chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                        c
                    } else {
                        '_'
                    }
                })
                .collect()
        };
        format!(
            "{}-{}-{}",
            clean(&self.scenario),
            clean(&vehicle),
            &self.hash[..16]
        )
    }

    /// One line for a person: scenario, vehicle and the given parameters.
    pub fn label(&self, parameters: &[String]) -> String {
        let mut s = self.scenario.clone();
        if let Some(v) = &self.vehicle {
            s.push(' ');
            s.push_str(&v.name());
        }
        for p in parameters {
            if let Some(v) = self.parameters.get(p) {
                s.push_str(&format!(" {p}={}", v.display()));
            }
        }
        s
    }

    fn missing(&self, name: &str, what: &str) -> RunError {
        RunError::Input(InputError::invalid(
            None,
            name,
            format!(
                "scenario `{}` needs {what} parameter `{name}`",
                self.scenario
            ),
        ))
    }

    /// Parameter `name` as a number.
    pub fn number(&self, name: &str) -> Result<f64, RunError> {
        self.optional_number(name)
            .ok_or_else(|| self.missing(name, "the number"))
    }

    /// Parameter `name` as a number, if set.
    pub fn optional_number(&self, name: &str) -> Option<f64> {
        self.parameters.get(name).and_then(ParamValue::as_f64)
    }

    /// Parameter `name` as a name.
    pub fn text(&self, name: &str) -> Result<&str, RunError> {
        match self.parameters.get(name) {
            Some(ParamValue::Text(s)) => Ok(s),
            _ => Err(self.missing(name, "the text")),
        }
    }

    /// Parameter `name` as a switch.
    pub fn flag(&self, name: &str) -> Result<bool, RunError> {
        match self.parameters.get(name) {
            Some(ParamValue::Bool(b)) => Ok(*b),
            _ => Err(self.missing(name, "the switch")),
        }
    }

    /// Parameter `name` as a file.
    pub fn file(&self, name: &str) -> Result<&InputFile, RunError> {
        match self.parameters.get(name) {
            Some(ParamValue::File(f)) => Ok(f),
            _ => Err(self.missing(name, "the file")),
        }
    }

    /// The run's identity as text, for the log's `run` metadata record: scenario, vehicle,
    /// config hash and every parameter.
    pub fn log_metadata(&self) -> BTreeMap<String, String> {
        let mut m = BTreeMap::new();
        m.insert("scenario".to_string(), self.scenario.clone());
        m.insert("config_hash".to_string(), self.hash.clone());
        if let Some(v) = &self.vehicle {
            m.insert("vehicle".to_string(), v.name());
            m.insert("vehicle_sha256".to_string(), v.sha256.clone());
        }
        for (k, v) in &self.parameters {
            m.insert(format!("parameter.{k}"), v.display());
        }
        m
    }

    /// Creates the run's MCAP log (`out/log.mcap`) with `schema`, writes the `run` metadata
    /// record and attaches the vehicle file, so a log says on its own what produced it.
    pub fn create_log(&self, out: &OutputDir, schema: &LogSchema) -> Result<McapLog, RunError> {
        let mut log = McapLog::create(&out.file(OutputDir::LOG), schema, LogOptions::default())?;
        log.write_metadata("run", &self.log_metadata())?;
        if let Some(v) = &self.vehicle {
            let bytes = std::fs::read(&v.path).map_err(|e| {
                RunError::Output(pneumetro_output::OutputError::Io {
                    path: v.path.clone(),
                    source: e,
                })
            })?;
            log.attach(&v.name(), "application/toml", &bytes)?;
        }
        Ok(log)
    }

    /// The vehicle file.
    pub fn vehicle_file(&self) -> Result<&InputFile, RunError> {
        self.vehicle.as_ref().ok_or_else(|| {
            RunError::Input(InputError::invalid(
                None,
                "vehicle",
                format!("scenario `{}` needs a vehicle file", self.scenario),
            ))
        })
    }
}

/// The directory a scenario writes its files into (a temporary directory, renamed into place
/// when the run ends).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OutputDir {
    path: PathBuf,
}

impl OutputDir {
    /// Standard name of the MCAP log.
    pub const LOG: &'static str = "log.mcap";
    /// Standard name of the time-history CSV.
    pub const TIME_HISTORY: &'static str = "time_history.csv";

    /// Wraps an existing directory.
    pub fn new(path: impl Into<PathBuf>) -> Self {
        OutputDir { path: path.into() }
    }

    /// The directory.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// A file in the directory.
    pub fn file(&self, name: &str) -> PathBuf {
        self.path.join(name)
    }
}
