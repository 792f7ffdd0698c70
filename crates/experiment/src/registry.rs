//! Scenarios plug into the runner through [`ScenarioRunner`] and a [`Registry`].

use crate::error::RunError;
use crate::params::{ParameterSpec, RawValue};
use crate::run::{OutputDir, ResolvedRun};
use pneumetro_output::Summary;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;

/// Whether a scenario reads a vehicle (or rig) file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VehicleUse {
    /// Every run needs one.
    Required,
    /// Runs may name one.
    Optional,
    /// The scenario takes none.
    None,
}

/// A scenario: resolved configuration in, files in its output directory and a summary out.
///
/// The runner writes `config.json`, `summary.json` (what `run` returns), `status.json` and
/// `done.json`; the scenario writes everything else (MCAP log, CSV, SVG) into `out`. A failure
/// returns [`RunError::Failed`] (with the time reached and, if any, a partial summary); the
/// files written so far are kept. Panics are caught and recorded as failures.
pub trait ScenarioRunner: Send + Sync {
    /// Name used in batch files and on the command line.
    fn name(&self) -> &'static str;
    /// One sentence: what the scenario simulates.
    fn description(&self) -> &'static str;
    /// Whether runs need a vehicle file.
    fn vehicle(&self) -> VehicleUse {
        VehicleUse::Required
    }
    /// The parameters the scenario takes, with ranges and defaults.
    fn parameters(&self) -> Vec<ParameterSpec>;
    /// Runs one configuration.
    fn run(&self, run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError>;
}

/// The function form of a scenario.
pub type RunFn = dyn Fn(&ResolvedRun, &OutputDir) -> Result<Summary, RunError> + Send + Sync;

/// A scenario made of a function and its declarations.
pub struct FnScenario {
    /// Name.
    pub name: &'static str,
    /// Description.
    pub description: &'static str,
    /// Vehicle use.
    pub vehicle: VehicleUse,
    /// Parameters.
    pub parameters: Vec<ParameterSpec>,
    /// The run.
    pub run: Box<RunFn>,
}

impl ScenarioRunner for FnScenario {
    fn name(&self) -> &'static str {
        self.name
    }
    fn description(&self) -> &'static str {
        self.description
    }
    fn vehicle(&self) -> VehicleUse {
        self.vehicle
    }
    fn parameters(&self) -> Vec<ParameterSpec> {
        self.parameters.clone()
    }
    fn run(&self, run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError> {
        (self.run)(run, out)
    }
}

/// A benchmark for `pneumetro perf`: one run of a registered scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Benchmark {
    /// Row name in the perf table.
    pub name: String,
    /// Scenario name.
    pub scenario: String,
    /// Vehicle file, if the scenario needs one.
    pub vehicle: Option<PathBuf>,
    /// Parameter values (others take their defaults).
    pub parameters: Vec<(String, RawValue)>,
}

/// The study `pneumetro batch` runs when given no batch file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DefaultStudy {
    /// Batch file, relative to the working directory (the repository root).
    pub batch_file: PathBuf,
    /// Output directory unless `--out` is given.
    pub out_dir: PathBuf,
}

/// What a name refers to.
pub enum Lookup<'a> {
    /// A scenario that runs.
    Ready(&'a dyn ScenarioRunner),
    /// A planned scenario whose physics is not in this build; the text says what is missing.
    NotAvailable(&'a str),
    /// No such scenario.
    Unknown,
}

/// The scenarios and benchmarks a build knows.
#[derive(Clone, Default)]
pub struct Registry {
    scenarios: BTreeMap<String, Arc<dyn ScenarioRunner>>,
    planned: BTreeMap<String, String>,
    benchmarks: Vec<Benchmark>,
    default_study: Option<DefaultStudy>,
}

impl Registry {
    /// An empty registry.
    pub fn new() -> Self {
        Self::default()
    }

    /// The scenarios of this build: the synthetic pipeline check, plus the thesis scenarios
    /// marked as not available until their physics lands.
    pub fn builtin() -> Self {
        let mut r = Registry::new();
        r.register(crate::experiments::synthetic::Synthetic);
        r.register_benchmark(crate::experiments::synthetic::benchmark());
        r.register_experiment(crate::experiments::loading::Loading);
        r.register_experiment(crate::experiments::dqq::Dqq);
        r.register(crate::experiments::curve::Curve);
        r.register(crate::experiments::comfort::Comfort);
        r.register_experiment(crate::experiments::leak::Leak);
        r.register(crate::experiments::compare::Compare);
        r.set_default_study(DefaultStudy {
            batch_file: PathBuf::from("crates/experiment/batches/default_study.toml"),
            out_dir: PathBuf::from("results/default_study"),
        });
        let vehicle = "the full-car model (crates/vehicle assembling multibody, wheel/rail and pneumatic circuit)";
        r.plan(
            "dqq",
            &format!("the ΔQ/Q twist-rig scenario (thesis §4.2.1) needs {vehicle}"),
        );
        r.plan(
            "curve",
            &format!("the curve-negotiation scenario (thesis §4.2.2) needs {vehicle} and the track geometry (crates/track)"),
        );
        r.plan(
            "loading",
            &format!("the loading/unloading scenario (thesis §4.2.3) needs {vehicle}"),
        );
        r.plan(
            "comfort",
            &format!("the comfort scenario (thesis §4.2.4) needs {vehicle}, track irregularities (crates/track) and the ISO 2631-1 weightings (crates/comfort)"),
        );
        r.plan(
            "leak",
            &format!("the leak failure sweep (thesis §4.3.5) needs {vehicle}"),
        );
        r
    }

    /// Adds (or replaces) a scenario; a planned entry of the same name is dropped.
    pub fn register(&mut self, scenario: impl ScenarioRunner + 'static) {
        let name = scenario.name().to_string();
        self.planned.remove(&name);
        self.scenarios.insert(name, Arc::new(scenario));
    }

    /// Adds (or replaces) an experiment of the contract ([`crate::contract::Experiment`]).
    pub fn register_experiment<E: crate::contract::Experiment>(&mut self, experiment: E) {
        self.register(crate::runner::Registered(experiment));
    }

    /// Declares a scenario name whose physics is missing from this build.
    pub fn plan(&mut self, name: &str, what_is_missing: &str) {
        if !self.scenarios.contains_key(name) {
            self.planned
                .insert(name.to_string(), what_is_missing.to_string());
        }
    }

    /// Adds a benchmark for `pneumetro perf`.
    pub fn register_benchmark(&mut self, benchmark: Benchmark) {
        self.benchmarks.push(benchmark);
    }

    /// Looks a name up.
    pub fn lookup(&self, name: &str) -> Lookup<'_> {
        if let Some(s) = self.scenarios.get(name) {
            Lookup::Ready(s.as_ref())
        } else if let Some(m) = self.planned.get(name) {
            Lookup::NotAvailable(m)
        } else {
            Lookup::Unknown
        }
    }

    /// The runnable scenario `name`.
    pub fn get(&self, name: &str) -> Option<&dyn ScenarioRunner> {
        self.scenarios.get(name).map(|s| s.as_ref())
    }

    /// Runnable scenarios, by name.
    pub fn scenarios(&self) -> impl Iterator<Item = &dyn ScenarioRunner> {
        self.scenarios.values().map(|s| s.as_ref())
    }

    /// Planned names and what they miss.
    pub fn planned(&self) -> impl Iterator<Item = (&str, &str)> {
        self.planned.iter().map(|(k, v)| (k.as_str(), v.as_str()))
    }

    /// Every known name (runnable and planned), sorted.
    pub fn known_names(&self) -> Vec<String> {
        let mut v: Vec<String> = self
            .scenarios
            .keys()
            .chain(self.planned.keys())
            .cloned()
            .collect();
        v.sort();
        v
    }

    /// Sets the study `pneumetro batch` runs without a batch file.
    pub fn set_default_study(&mut self, study: DefaultStudy) {
        self.default_study = Some(study);
    }

    /// The default study, once its scenarios exist.
    pub fn default_study(&self) -> Option<&DefaultStudy> {
        self.default_study.as_ref()
    }

    /// The registered benchmarks.
    pub fn benchmarks(&self) -> &[Benchmark] {
        &self.benchmarks
    }
}
