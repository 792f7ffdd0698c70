//! `dataset.toml`: the manifest of a measured-data set (docs/measured-data.md#manifest),
//! read into raw serde structures and then validated into typed ones.

use super::DatasetError;
use serde::Deserialize;
use std::collections::HashSet;
use std::path::{Path, PathBuf};

/// Ambient conditions of the bench.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Ambient {
    /// Absolute atmospheric pressure, Pa.
    pub pressure_pa: f64,
    /// Ambient temperature, K.
    pub temperature_k: f64,
}

/// What a datasheet or a ruler gives about the bellows.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BellowsInfo {
    /// Upper-plate diameter, m.
    pub upper_plate_diameter_m: f64,
    /// Stroke (± from nominal), m.
    pub stroke_m: f64,
    /// Crushing at which the emergency spring touches, m (positive number).
    pub emergency_spring_gap_m: Option<f64>,
    /// Moving mass between load cell and bellows, kg.
    pub base_mass_kg: Option<f64>,
}

/// The auxiliary tank.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TankInfo {
    /// Volume measured by water filling, m³.
    pub volume_m3: f64,
}

/// One line configuration between bellows and tank.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LineInfo {
    pub name: String,
    /// Total length, hoses included, m.
    pub length_m: f64,
    /// Volume-conserving equivalent inner diameter, m.
    pub diameter_m: f64,
    #[serde(default)]
    pub elbows: u32,
    #[serde(default)]
    pub couplings: u32,
    #[serde(default)]
    pub orifices: u32,
    /// Wall roughness, m.
    pub wall_roughness_m: Option<f64>,
}

/// What the bench declares about its channels.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SensorInfo {
    pub sample_rate_hz: Option<f64>,
    /// Declared force noise (standard deviation), N.
    pub force_noise_n: Option<f64>,
    /// Declared pressure noise (standard deviation), Pa.
    pub pressure_noise_pa: Option<f64>,
    /// Thermocouple first-order time constant, s; absent = unknown.
    pub thermocouple_time_constant_s: Option<f64>,
}

/// The four test kinds of the thesis, chapter 3.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TestKind {
    /// Very slow displacement ramps (isothermal, §3.2.1).
    QuasiStatic,
    /// Displacement held, circuit vented (§3.2.1, "deflating test").
    Deflate,
    /// Displacement step then long hold (heat transfer, §3.2.2).
    Step,
    /// Sinusoidal dwell at one amplitude and frequency (§3.3).
    Sine,
}

impl TestKind {
    pub const ALLOWED: &'static str = "quasi_static, step, sine, deflate";
    fn parse(s: &str) -> Option<Self> {
        match s {
            "quasi_static" => Some(Self::QuasiStatic),
            "deflate" => Some(Self::Deflate),
            "step" => Some(Self::Step),
            "sine" => Some(Self::Sine),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Self::QuasiStatic => "quasi_static",
            Self::Deflate => "deflate",
            Self::Step => "step",
            Self::Sine => "sine",
        }
    }
}

/// Which chambers are connected during a test.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Assembly {
    Bellows,
    BellowsTank,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTest {
    id: String,
    file: Option<String>,
    kind: String,
    assembly: String,
    line: Option<String>,
    initial_pressure_gauge_pa: f64,
    amplitude_m: Option<f64>,
    frequency_hz: Option<f64>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawManifest {
    name: String,
    #[serde(default)]
    description: String,
    ambient: Ambient,
    bellows: BellowsInfo,
    tank: Option<TankInfo>,
    #[serde(default)]
    line: Vec<LineInfo>,
    #[serde(default)]
    sensors: SensorInfo,
    #[serde(default)]
    test: Vec<RawTest>,
}

/// One recorded test as declared in the manifest.
#[derive(Clone, Debug, PartialEq)]
pub struct TestSpec {
    pub id: String,
    /// CSV file, relative to the dataset folder.
    pub file: String,
    pub kind: TestKind,
    pub assembly: Assembly,
    /// Index into [`Manifest::lines`] when `assembly = bellows_tank`.
    pub line: Option<usize>,
    /// Gauge pressure before the test starts, Pa.
    pub initial_pressure_gauge_pa: f64,
    /// Sine only: commanded displacement amplitude, m.
    pub amplitude_m: Option<f64>,
    /// Sine only: excitation frequency, Hz.
    pub frequency_hz: Option<f64>,
}

/// A validated manifest.
#[derive(Clone, Debug, PartialEq)]
pub struct Manifest {
    pub name: String,
    pub description: String,
    pub ambient: Ambient,
    pub bellows: BellowsInfo,
    pub tank: Option<TankInfo>,
    pub lines: Vec<LineInfo>,
    pub sensors: SensorInfo,
    pub tests: Vec<TestSpec>,
}

fn field_err(path: &Path, field: impl Into<String>, message: impl Into<String>) -> DatasetError {
    DatasetError::ManifestField {
        path: path.to_path_buf(),
        field: field.into(),
        message: message.into(),
    }
}

fn check_range(path: &Path, field: &str, v: f64, lo: f64, hi: f64) -> Result<(), DatasetError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(field_err(
            path,
            field,
            format!("{v} is outside the allowed range [{lo}, {hi}]"),
        ))
    }
}

impl Manifest {
    /// Reads and validates `path` (a `dataset.toml`).
    pub fn read(path: &Path) -> Result<Self, DatasetError> {
        let text = std::fs::read_to_string(path).map_err(|source| DatasetError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, path)
    }

    /// Parses and validates manifest text; `path` is only used in messages.
    pub fn parse(text: &str, path: &Path) -> Result<Self, DatasetError> {
        let raw: RawManifest = toml::from_str(text).map_err(|e| DatasetError::ManifestSyntax {
            path: path.to_path_buf(),
            message: e.to_string().trim_end().to_string(),
        })?;
        check_range(
            path,
            "ambient.pressure_pa",
            raw.ambient.pressure_pa,
            5e4,
            1.2e5,
        )?;
        check_range(
            path,
            "ambient.temperature_k",
            raw.ambient.temperature_k,
            200.0,
            350.0,
        )?;
        let b = &raw.bellows;
        check_range(
            path,
            "bellows.upper_plate_diameter_m",
            b.upper_plate_diameter_m,
            0.05,
            2.0,
        )?;
        check_range(path, "bellows.stroke_m", b.stroke_m, 1e-3, 0.5)?;
        if let Some(g) = b.emergency_spring_gap_m {
            check_range(path, "bellows.emergency_spring_gap_m", g, 0.0, 0.5)?;
        }
        if let Some(m) = b.base_mass_kg {
            check_range(path, "bellows.base_mass_kg", m, 0.0, 1e4)?;
        }
        if let Some(t) = &raw.tank {
            check_range(path, "tank.volume_m3", t.volume_m3, 1e-4, 10.0)?;
        }
        let mut names = HashSet::new();
        for (i, l) in raw.line.iter().enumerate() {
            let f = |s: &str| format!("line[{i}] ({}).{s}", l.name);
            if !names.insert(l.name.clone()) {
                return Err(field_err(path, f("name"), "duplicated line name"));
            }
            check_range(path, &f("length_m"), l.length_m, 0.0, 200.0)?;
            check_range(path, &f("diameter_m"), l.diameter_m, 1e-3, 0.2)?;
            if let Some(r) = l.wall_roughness_m {
                check_range(path, &f("wall_roughness_m"), r, 0.0, 0.01)?;
            }
        }
        let s = &raw.sensors;
        if let Some(v) = s.sample_rate_hz {
            check_range(path, "sensors.sample_rate_hz", v, 0.1, 1e6)?;
        }
        if let Some(v) = s.force_noise_n {
            check_range(path, "sensors.force_noise_n", v, 0.0, 1e5)?;
        }
        if let Some(v) = s.pressure_noise_pa {
            check_range(path, "sensors.pressure_noise_pa", v, 0.0, 1e6)?;
        }
        if let Some(v) = s.thermocouple_time_constant_s {
            check_range(path, "sensors.thermocouple_time_constant_s", v, 0.0, 1e4)?;
        }
        let mut ids = HashSet::new();
        let mut tests = Vec::with_capacity(raw.test.len());
        for (i, t) in raw.test.iter().enumerate() {
            let f = |s: &str| format!("test[{i}] (id = \"{}\").{s}", t.id);
            if t.id.is_empty() {
                return Err(field_err(path, f("id"), "empty test id"));
            }
            if !ids.insert(t.id.clone()) {
                return Err(field_err(path, f("id"), "duplicated test id"));
            }
            let kind = TestKind::parse(&t.kind).ok_or_else(|| {
                field_err(
                    path,
                    f("kind"),
                    format!(
                        "unknown test kind \"{}\"; allowed: {}",
                        t.kind,
                        TestKind::ALLOWED
                    ),
                )
            })?;
            let assembly = match t.assembly.as_str() {
                "bellows" => Assembly::Bellows,
                "bellows_tank" => Assembly::BellowsTank,
                other => {
                    return Err(field_err(
                        path,
                        f("assembly"),
                        format!("unknown assembly \"{other}\"; allowed: bellows, bellows_tank"),
                    ));
                }
            };
            let line = match assembly {
                Assembly::Bellows => None,
                Assembly::BellowsTank => {
                    if raw.tank.is_none() {
                        return Err(field_err(
                            path,
                            f("assembly"),
                            "bellows_tank needs a [tank] section with volume_m3",
                        ));
                    }
                    let name = t.line.as_ref().ok_or_else(|| {
                        field_err(path, f("line"), "required when assembly = \"bellows_tank\"")
                    })?;
                    let k = raw
                        .line
                        .iter()
                        .position(|l| &l.name == name)
                        .ok_or_else(|| {
                            let known: Vec<_> = raw.line.iter().map(|l| l.name.as_str()).collect();
                            field_err(
                                path,
                                f("line"),
                                format!(
                                    "no [[line]] named \"{name}\"; known: {}",
                                    known.join(", ")
                                ),
                            )
                        })?;
                    Some(k)
                }
            };
            check_range(
                path,
                &f("initial_pressure_gauge_pa"),
                t.initial_pressure_gauge_pa,
                -1e5,
                5e6,
            )?;
            if kind == TestKind::Sine {
                let a = t
                    .amplitude_m
                    .ok_or_else(|| field_err(path, f("amplitude_m"), "required for a sine test"))?;
                check_range(path, &f("amplitude_m"), a, 1e-6, 0.5)?;
                let fr = t.frequency_hz.ok_or_else(|| {
                    field_err(path, f("frequency_hz"), "required for a sine test")
                })?;
                let nyq = s.sample_rate_hz.map(|r| r / 2.0).unwrap_or(1e4);
                check_range(path, &f("frequency_hz"), fr, 1e-3, nyq)?;
            }
            let file = t.file.clone().unwrap_or_else(|| format!("{}.csv", t.id));
            tests.push(TestSpec {
                id: t.id.clone(),
                file,
                kind,
                assembly,
                line,
                initial_pressure_gauge_pa: t.initial_pressure_gauge_pa,
                amplitude_m: t.amplitude_m,
                frequency_hz: t.frequency_hz,
            });
        }
        if tests.is_empty() {
            return Err(field_err(path, "test", "the manifest lists no [[test]]"));
        }
        Ok(Self {
            name: raw.name,
            description: raw.description,
            ambient: raw.ambient,
            bellows: raw.bellows,
            tank: raw.tank,
            lines: raw.line,
            sensors: raw.sensors,
            tests,
        })
    }

    /// The line of a test, if any.
    pub fn line_of(&self, t: &TestSpec) -> Option<&LineInfo> {
        t.line.map(|k| &self.lines[k])
    }

    /// Where the manifest expects the CSV of `t`, below dataset folder `dir`.
    pub fn csv_path(&self, dir: &Path, t: &TestSpec) -> PathBuf {
        dir.join(&t.file)
    }
}
