//! Scenario parameters: their values, their declared ranges, and the catalogue of parameters
//! shared by several scenarios (so `speed_m_per_s` means the same thing everywhere).

use pneumetro_output::Value;
use pneumetro_output::json::format_f64;
use pneumetro_output::markdown::sig;

/// A parameter value after checking.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamValue {
    /// A real number in the parameter's SI unit.
    Number(f64),
    /// A name (a model, a line configuration).
    Text(String),
    /// A switch.
    Bool(bool),
    /// A file, resolved against the batch or scenario file that named it.
    File(InputFile),
}

/// A file a run reads, with the digest of its content (part of the run's hash).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputFile {
    /// Path as resolved (relative paths are resolved against the referring file's folder).
    pub path: std::path::PathBuf,
    /// SHA-256 of the content, hex.
    pub sha256: String,
}

impl InputFile {
    /// The file name shown in tables and hashed (the folder is not: a batch moved to another
    /// machine keeps its run hashes).
    pub fn name(&self) -> String {
        self.path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    }
}

impl ParamValue {
    /// The number, if the value is one.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            ParamValue::Number(x) => Some(*x),
            _ => None,
        }
    }

    /// The canonical JSON form used in `config.json` and in the run hash.
    pub fn canonical(&self) -> Value {
        match self {
            ParamValue::Number(x) => Value::Number(*x),
            ParamValue::Text(s) => Value::Text(s.clone()),
            ParamValue::Bool(b) => Value::Bool(*b),
            ParamValue::File(f) => {
                let mut m = std::collections::BTreeMap::new();
                m.insert("file".to_string(), Value::from(f.name()));
                m.insert("sha256".to_string(), Value::from(f.sha256.as_str()));
                Value::Object(m)
            }
        }
    }

    /// Short form for labels and tables: whole numbers without `.0`, files by name.
    pub fn display(&self) -> String {
        match self {
            ParamValue::Number(x) if x.fract() == 0.0 && x.abs() < 1e15 => {
                format!("{}", *x as i64)
            }
            ParamValue::Number(x) => format_f64(*x),
            ParamValue::Text(s) => s.clone(),
            ParamValue::Bool(b) => b.to_string(),
            ParamValue::File(f) => f.name(),
        }
    }
}

/// A value as written by a person, before checking.
#[derive(Clone, Debug, PartialEq)]
pub enum RawValue {
    /// A whole number as written (`10`).
    Integer(i64),
    /// A real number (`1e4`, `0.5`).
    Float(f64),
    /// A string.
    Text(String),
    /// `true` / `false`.
    Bool(bool),
    /// Anything else (table, date, list): its type name.
    Other(&'static str),
}

impl RawValue {
    /// Converts a TOML value.
    pub fn from_toml(v: &toml::Value) -> Self {
        match v {
            toml::Value::Integer(i) => RawValue::Integer(*i),
            toml::Value::Float(x) => RawValue::Float(*x),
            toml::Value::String(s) => RawValue::Text(s.clone()),
            toml::Value::Boolean(b) => RawValue::Bool(*b),
            toml::Value::Datetime(_) => RawValue::Other("a date"),
            toml::Value::Array(_) => RawValue::Other("a list"),
            toml::Value::Table(_) => RawValue::Other("a table"),
        }
    }

    /// Reads a command-line value: a number, `true`/`false`, or else a text.
    pub fn from_cli(s: &str) -> Self {
        let t = s.trim();
        if let Ok(i) = t.parse::<i64>() {
            RawValue::Integer(i)
        } else if let Ok(x) = t.parse::<f64>() {
            RawValue::Float(x)
        } else if t == "true" || t == "false" {
            RawValue::Bool(t == "true")
        } else {
            RawValue::Text(t.to_string())
        }
    }

    /// As written, for error messages.
    pub fn shown(&self) -> String {
        match self {
            RawValue::Integer(i) => i.to_string(),
            RawValue::Float(x) => format_f64(*x),
            RawValue::Text(s) => format!("\"{s}\""),
            RawValue::Bool(b) => b.to_string(),
            RawValue::Other(t) => t.to_string(),
        }
    }
}

impl From<f64> for RawValue {
    fn from(x: f64) -> Self {
        RawValue::Float(x)
    }
}

impl From<i64> for RawValue {
    fn from(i: i64) -> Self {
        RawValue::Integer(i)
    }
}

impl From<i32> for RawValue {
    fn from(i: i32) -> Self {
        RawValue::Integer(i as i64)
    }
}

impl From<bool> for RawValue {
    fn from(b: bool) -> Self {
        RawValue::Bool(b)
    }
}

impl From<&str> for RawValue {
    fn from(s: &str) -> Self {
        RawValue::Text(s.to_string())
    }
}

impl From<String> for RawValue {
    fn from(s: String) -> Self {
        RawValue::Text(s)
    }
}

/// What values a parameter takes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamKind {
    /// A real number in `min..max`; an open end excludes the bound itself.
    Number {
        /// Lower bound.
        min: f64,
        /// Upper bound.
        max: f64,
        /// Whether `min` itself is excluded.
        min_open: bool,
        /// Whether `max` itself is excluded.
        max_open: bool,
    },
    /// A whole number in `min..=max` (stored as a number).
    Integer {
        /// Lower bound.
        min: i64,
        /// Upper bound.
        max: i64,
    },
    /// One of the listed names.
    Choice(&'static [&'static str]),
    /// `true` or `false`.
    Bool,
    /// A path to an existing file (relative to the file that names it).
    File,
}

/// The default of a parameter a run does not set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamDefault {
    /// Every run must set it.
    Required,
    /// Absent unless set; the scenario knows what absence means.
    Optional,
    /// This number.
    Number(f64),
    /// This name.
    Text(&'static str),
    /// This switch.
    Bool(bool),
}

/// The declaration of a parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterSpec {
    /// Name with its unit (`speed_m_per_s`).
    pub name: &'static str,
    /// SI unit (`m/s`; `1` for dimensionless; `""` for names and files).
    pub unit: &'static str,
    /// What it sets, for `--help` and error messages.
    pub description: &'static str,
    /// Allowed values.
    pub kind: ParamKind,
    /// Value when not set.
    pub default: ParamDefault,
}

impl ParameterSpec {
    /// A real number in the closed range `min ≤ x ≤ max`, required.
    pub const fn number(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        min: f64,
        max: f64,
    ) -> Self {
        ParameterSpec {
            name,
            unit,
            description,
            kind: ParamKind::Number {
                min,
                max,
                min_open: false,
                max_open: false,
            },
            default: ParamDefault::Required,
        }
    }

    /// A positive number `0 < x ≤ max`, required.
    pub const fn positive(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        max: f64,
    ) -> Self {
        ParameterSpec {
            name,
            unit,
            description,
            kind: ParamKind::Number {
                min: 0.0,
                max,
                min_open: true,
                max_open: false,
            },
            default: ParamDefault::Required,
        }
    }

    /// A whole number `min ≤ n ≤ max`, required.
    pub const fn integer(
        name: &'static str,
        description: &'static str,
        min: i64,
        max: i64,
    ) -> Self {
        ParameterSpec {
            name,
            unit: "1",
            description,
            kind: ParamKind::Integer { min, max },
            default: ParamDefault::Required,
        }
    }

    /// One of `choices`, required.
    pub const fn choice(
        name: &'static str,
        description: &'static str,
        choices: &'static [&'static str],
    ) -> Self {
        ParameterSpec {
            name,
            unit: "",
            description,
            kind: ParamKind::Choice(choices),
            default: ParamDefault::Required,
        }
    }

    /// A switch, required.
    pub const fn switch(name: &'static str, description: &'static str) -> Self {
        ParameterSpec {
            name,
            unit: "",
            description,
            kind: ParamKind::Bool,
            default: ParamDefault::Required,
        }
    }

    /// A file path, required.
    pub const fn file(name: &'static str, description: &'static str) -> Self {
        ParameterSpec {
            name,
            unit: "",
            description,
            kind: ParamKind::File,
            default: ParamDefault::Required,
        }
    }

    /// The same parameter with another default.
    pub const fn with_default(mut self, default: ParamDefault) -> Self {
        self.default = default;
        self
    }

    /// The allowed values in words: `0 ≤ speed_m_per_s ≤ 100 m/s`.
    pub fn allowed(&self) -> String {
        let unit = if self.unit.is_empty() || self.unit == "1" {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        match self.kind {
            ParamKind::Number {
                min,
                max,
                min_open,
                max_open,
            } => {
                let lo = if min_open { "<" } else { "≤" };
                let hi = if max_open { "<" } else { "≤" };
                if max.is_infinite() {
                    let ge = if min_open { ">" } else { "≥" };
                    format!("{} {ge} {}{unit}", self.name, sig(min, 10))
                } else {
                    format!(
                        "{} {lo} {} {hi} {}{unit}",
                        sig(min, 10),
                        self.name,
                        sig(max, 10)
                    )
                }
            }
            ParamKind::Integer { min, max } => {
                format!("a whole number {min} ≤ {} ≤ {max}", self.name)
            }
            ParamKind::Choice(c) => format!("one of {}", c.join(", ")),
            ParamKind::Bool => "true or false".to_string(),
            ParamKind::File => "a path to an existing file".to_string(),
        }
    }

    /// Checks a value written by a person. Files are checked by the caller (they need the
    /// referring file's folder); here a file parameter only has to be a string.
    pub fn check(&self, raw: &RawValue) -> Result<ParamValue, String> {
        let bad = || {
            Err(format!(
                "{} = {} is not allowed; allowed: {} ({})",
                self.name,
                raw.shown(),
                self.allowed(),
                self.description
            ))
        };
        match (self.kind, raw) {
            (
                ParamKind::Number {
                    min,
                    max,
                    min_open,
                    max_open,
                },
                RawValue::Integer(_) | RawValue::Float(_),
            ) => {
                let x = match raw {
                    RawValue::Integer(i) => *i as f64,
                    RawValue::Float(x) => *x,
                    _ => return bad(),
                };
                let above = if min_open { x > min } else { x >= min };
                let below = if max_open { x < max } else { x <= max };
                if x.is_finite() && above && below {
                    Ok(ParamValue::Number(x))
                } else {
                    bad()
                }
            }
            (ParamKind::Integer { min, max }, RawValue::Integer(i)) => {
                if (min..=max).contains(i) {
                    Ok(ParamValue::Number(*i as f64))
                } else {
                    bad()
                }
            }
            (ParamKind::Integer { min, max }, RawValue::Float(x))
                if x.fract() == 0.0 && *x >= min as f64 && *x <= max as f64 =>
            {
                Ok(ParamValue::Number(*x))
            }
            (ParamKind::Choice(c), RawValue::Text(s)) if c.contains(&s.as_str()) => {
                Ok(ParamValue::Text(s.clone()))
            }
            (ParamKind::Bool, RawValue::Bool(b)) => Ok(ParamValue::Bool(*b)),
            (ParamKind::File, RawValue::Text(s)) => Ok(ParamValue::Text(s.clone())),
            _ => bad(),
        }
    }

    /// The default as a value, if there is one.
    pub fn default_value(&self) -> Option<ParamValue> {
        match self.default {
            ParamDefault::Number(x) => Some(ParamValue::Number(x)),
            ParamDefault::Text(s) => Some(ParamValue::Text(s.to_string())),
            ParamDefault::Bool(b) => Some(ParamValue::Bool(b)),
            ParamDefault::Required | ParamDefault::Optional => None,
        }
    }
}

/// Parameters shared by several scenarios. A scenario lists those it takes (possibly with its
/// own default); a value outside these ranges is refused whatever the scenario.
pub mod known {
    use super::ParameterSpec;

    /// Vehicle speed along the track.
    pub const SPEED_M_PER_S: ParameterSpec = ParameterSpec::number(
        "speed_m_per_s",
        "m/s",
        "vehicle speed along the track",
        0.0,
        100.0,
    );
    /// Equivalent heat-transfer coefficient of every chamber.
    pub const HEAT_TRANSFER_W_PER_K: ParameterSpec = ParameterSpec::number(
        "heat_transfer_w_per_k",
        "W/K",
        "equivalent heat-transfer coefficient h_eq of every chamber (thesis Eq. 2.13): 0 adiabatic, 1e4 nearly isothermal",
        0.0,
        1e9,
    );
    /// Opening pressure difference of the differential-pressure valves.
    pub const DIFF_VALVE_SET_POINT_PA: ParameterSpec = ParameterSpec::positive(
        "diff_valve_set_point_pa",
        "Pa",
        "opening pressure difference of the differential-pressure valves (thesis §2.6: 2.25 bar)",
        1e6,
    );
    /// Length of the bellows–tank pipe.
    pub const PIPE_LENGTH_M: ParameterSpec = ParameterSpec::positive(
        "pipe_length_m",
        "m",
        "length of the pipe between bellows and auxiliary tank",
        1000.0,
    );
    /// Inner diameter of the bellows–tank pipe.
    pub const PIPE_DIAMETER_M: ParameterSpec = ParameterSpec::positive(
        "pipe_diameter_m",
        "m",
        "inner diameter of the pipe between bellows and auxiliary tank",
        1.0,
    );
    /// Sonic conductance of a leak.
    pub const LEAK_SONIC_CONDUCTANCE: ParameterSpec = ParameterSpec::number(
        "leak_sonic_conductance",
        "m³/(s·Pa)",
        "ISO 6358 sonic conductance C of the leak to atmosphere (C = 1e-8 passes about 8.3 g/s choked at 7 bar)",
        0.0,
        1e-5,
    );
    /// Amplitude of an imposed sine displacement.
    pub const AMPLITUDE_M: ParameterSpec = ParameterSpec::positive(
        "amplitude_m",
        "m",
        "amplitude of the imposed sine displacement",
        0.5,
    );
    /// Frequency of an imposed sine.
    pub const FREQUENCY_HZ: ParameterSpec = ParameterSpec::positive(
        "frequency_hz",
        "Hz",
        "frequency of the imposed sine",
        1000.0,
    );
    /// Simulated duration.
    pub const T_END_S: ParameterSpec =
        ParameterSpec::positive("t_end_s", "s", "simulated duration", 1e6);
    /// Interval between logged samples.
    pub const LOG_INTERVAL_S: ParameterSpec = ParameterSpec::positive(
        "log_interval_s",
        "s",
        "interval between samples in the MCAP log and the CSV time history",
        1e3,
    );
    /// Seed of the random generators (track irregularities, synthetic data).
    pub const SEED: ParameterSpec = ParameterSpec::integer(
        "seed",
        "seed of the random generators (track irregularities, synthetic data)",
        0,
        1 << 53,
    );
    /// Relative tolerance of the integrator.
    pub const RTOL: ParameterSpec = ParameterSpec::positive(
        "rtol",
        "1",
        "relative tolerance of the integrator's local error test",
        0.1,
    );
    /// Track file.
    pub const TRACK: ParameterSpec = ParameterSpec::file(
        "track",
        "track file (TOML), relative to the file that names it",
    );

    /// Every parameter of the catalogue.
    pub const ALL: &[ParameterSpec] = &[
        SPEED_M_PER_S,
        HEAT_TRANSFER_W_PER_K,
        DIFF_VALVE_SET_POINT_PA,
        PIPE_LENGTH_M,
        PIPE_DIAMETER_M,
        LEAK_SONIC_CONDUCTANCE,
        AMPLITUDE_M,
        FREQUENCY_HZ,
        T_END_S,
        LOG_INTERVAL_S,
        SEED,
        RTOL,
        TRACK,
    ];

    /// The catalogue entry `name`.
    pub fn find(name: &str) -> Option<&'static ParameterSpec> {
        ALL.iter().find(|p| p.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_checked_and_explained() {
        let s = known::SPEED_M_PER_S;
        assert_eq!(
            s.check(&RawValue::Integer(10)),
            Ok(ParamValue::Number(10.0))
        );
        let e = s.check(&RawValue::Float(-5.0)).unwrap_err();
        assert_eq!(
            e,
            "speed_m_per_s = -5.0 is not allowed; allowed: 0 ≤ speed_m_per_s ≤ 100 m/s (vehicle speed along the track)"
        );
        assert!(s.check(&RawValue::Text("fast".into())).is_err());
        let p = known::PIPE_LENGTH_M;
        assert!(p.check(&RawValue::Integer(0)).is_err());
        assert!(p.allowed().starts_with("0 < pipe_length_m ≤ 1000 m"));
        let seed = known::SEED;
        assert_eq!(
            seed.check(&RawValue::Integer(3)),
            Ok(ParamValue::Number(3.0))
        );
        assert!(seed.check(&RawValue::Float(1.5)).is_err());
        assert!(seed.check(&RawValue::Integer(-1)).is_err());
    }

    #[test]
    fn cli_values_are_typed() {
        assert_eq!(RawValue::from_cli("10"), RawValue::Integer(10));
        assert_eq!(RawValue::from_cli("1e4"), RawValue::Float(1e4));
        assert_eq!(RawValue::from_cli("true"), RawValue::Bool(true));
        assert_eq!(
            RawValue::from_cli("iso6358"),
            RawValue::Text("iso6358".into())
        );
    }

    #[test]
    fn display_drops_trailing_zero_of_whole_numbers() {
        assert_eq!(ParamValue::Number(10000.0).display(), "10000");
        assert_eq!(ParamValue::Number(0.5).display(), "0.5");
        assert_eq!(ParamValue::Number(1e-8).display(), "1e-8");
    }
}
