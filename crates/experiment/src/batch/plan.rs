//! Expansion of a batch file (or of one `pneumetro run`) into resolved runs, with every value
//! checked against the scenario's declarations.

use super::file::{BatchFile, Combine, GroupSpec, ScenarioFile};
use crate::error::{InputError, RunError};
use crate::params::{ParamKind, ParamValue, ParameterSpec, RawValue, known};
use crate::registry::{Lookup, Registry, ScenarioRunner, VehicleUse};
use crate::run::{ResolvedRun, input_file, sha256_hex};
use crate::toml_input;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Most runs one group may expand to (a guard against a mistyped sweep).
pub const MAX_RUNS_PER_GROUP: usize = 100_000;

/// The runs of a batch, in expansion order.
#[derive(Clone, Debug, PartialEq)]
pub struct BatchPlan {
    /// Batch name.
    pub name: String,
    /// Batch file.
    pub source: PathBuf,
    /// SHA-256 of the batch file's content (shards of one batch share it).
    pub source_sha256: String,
    /// The runs; `runs[i].index == i`.
    pub runs: Vec<ResolvedRun>,
    /// Runs dropped because another run of the batch has the same configuration.
    pub duplicates: usize,
    /// Published values per run index: metric → value and source.
    pub references: BTreeMap<usize, BTreeMap<String, Reference>>,
}

/// A published value of a metric.
#[derive(Clone, Debug, PartialEq)]
pub struct Reference {
    /// The value.
    pub value: f64,
    /// Where it is published.
    pub source: String,
}

/// Why a plan could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    /// Bad input (exit code 2).
    #[error(transparent)]
    Input(#[from] InputError),
    /// A scenario whose physics is missing from this build (exit code 1).
    #[error("not available in this build: {0}")]
    NotAvailable(String),
}

impl PlanError {
    /// Exit code of the command line.
    pub fn exit_code(&self) -> i32 {
        match self {
            PlanError::Input(_) => 2,
            PlanError::NotAvailable(_) => 1,
        }
    }
}

impl From<PlanError> for RunError {
    fn from(e: PlanError) -> Self {
        match e {
            PlanError::Input(i) => RunError::Input(i),
            PlanError::NotAvailable(m) => RunError::NotAvailable(m),
        }
    }
}

/// A value to check: where it was written, the raw value and the span for line numbers.
struct Written<'a> {
    field: String,
    raw: RawValue,
    span: Option<std::ops::Range<usize>>,
    text: &'a str,
}

struct Context<'a> {
    file: Option<&'a Path>,
    base: PathBuf,
}

impl Context<'_> {
    fn file_buf(&self) -> Option<PathBuf> {
        self.file.map(Path::to_path_buf)
    }

    fn where_(&self, w: &Written<'_>) -> String {
        match &w.span {
            Some(s) => format!("{} ({})", w.field, toml_input::at(w.text, s.clone())),
            None => w.field.clone(),
        }
    }

    fn scenario<'r>(
        &self,
        registry: &'r Registry,
        name: &str,
    ) -> Result<&'r dyn ScenarioRunner, PlanError> {
        match registry.lookup(name) {
            Lookup::Ready(s) => Ok(s),
            Lookup::NotAvailable(m) => {
                Err(PlanError::NotAvailable(format!("scenario `{name}`: {m}")))
            }
            Lookup::Unknown => Err(InputError::UnknownScenario {
                file: self.file_buf(),
                name: name.to_string(),
                known: registry.known_names(),
            }
            .into()),
        }
    }

    /// Checks one value for one scenario.
    fn check(
        &self,
        scenario: &dyn ScenarioRunner,
        specs: &[ParameterSpec],
        name: &str,
        w: &Written<'_>,
    ) -> Result<ParamValue, InputError> {
        let value_error = |message: String| InputError::Value {
            file: self.file_buf(),
            field: self.where_(w),
            message,
        };
        let spec = match specs.iter().find(|s| s.name == name) {
            Some(s) => s,
            None => {
                // A known parameter out of its range is reported as such even for a scenario
                // that does not take it: the range is the more useful message.
                if let Some(k) = known::find(name) {
                    k.check(&w.raw).map_err(value_error)?;
                }
                let accepted: Vec<&str> = specs.iter().map(|s| s.name).collect();
                return Err(InputError::invalid(
                    self.file_buf(),
                    self.where_(w),
                    format!(
                        "scenario `{}` does not take parameter `{name}`; it takes: {}",
                        scenario.name(),
                        if accepted.is_empty() {
                            "none".to_string()
                        } else {
                            accepted.join(", ")
                        }
                    ),
                ));
            }
        };
        let v = spec.check(&w.raw).map_err(value_error)?;
        match (spec.kind, v) {
            (ParamKind::File, ParamValue::Text(p)) => {
                let path = self.base.join(&p);
                Ok(ParamValue::File(input_file(&path, &w.field, self.file)?))
            }
            (_, v) => Ok(v),
        }
    }
}

/// Reads and expands the batch file at `path`.
pub fn load_batch(path: &Path, registry: &Registry) -> Result<BatchPlan, PlanError> {
    let text = std::fs::read_to_string(path).map_err(|e| InputError::MissingFile {
        path: path.to_path_buf(),
        referenced_from: None,
        field: "batch file".into(),
        reason: e.to_string(),
    })?;
    plan_batch(&text, path, registry)
}

/// Expands batch-file `text` (the content of `path`, which locates relative paths).
pub fn plan_batch(text: &str, path: &Path, registry: &Registry) -> Result<BatchPlan, PlanError> {
    let file: BatchFile = toml_input::parse(text, path)?;
    let cx = Context {
        file: Some(path),
        base: path.parent().map(Path::to_path_buf).unwrap_or_default(),
    };
    if file.groups.is_empty() {
        return Err(InputError::invalid(
            Some(path.to_path_buf()),
            "group",
            "a batch file needs at least one [[group]] with `scenarios = [...]`",
        )
        .into());
    }
    let mut runs = Vec::new();
    for (gi, g) in file.groups.iter().enumerate() {
        expand_group(&cx, registry, text, gi, g, &mut runs)?;
    }
    let (runs, duplicates) = dedupe(runs);
    let references = attach_references(&cx, text, &file.references, &runs)?;
    Ok(BatchPlan {
        name: file.name.unwrap_or_else(|| {
            path.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "batch".into())
        }),
        source: path.to_path_buf(),
        source_sha256: sha256_hex(text.as_bytes()),
        runs,
        duplicates,
        references,
    })
}

/// Whether a parameter value equals what a reference's `when` says.
fn same_value(v: &ParamValue, raw: &RawValue) -> bool {
    match (v, raw) {
        (ParamValue::Number(x), RawValue::Integer(i)) => *x == *i as f64,
        (ParamValue::Number(x), RawValue::Float(y)) => x == y,
        (ParamValue::Text(a), RawValue::Text(b)) => a == b,
        (ParamValue::Bool(a), RawValue::Bool(b)) => a == b,
        (ParamValue::File(f), RawValue::Text(b)) => f.name() == *b,
        _ => false,
    }
}

fn attach_references(
    cx: &Context<'_>,
    text: &str,
    specs: &[super::file::ReferenceSpec],
    runs: &[ResolvedRun],
) -> Result<BTreeMap<usize, BTreeMap<String, Reference>>, InputError> {
    let mut out: BTreeMap<usize, BTreeMap<String, Reference>> = BTreeMap::new();
    for (i, r) in specs.iter().enumerate() {
        let field = format!("reference[{i}]");
        for (name, v) in &r.values {
            if !v.is_finite() {
                return Err(InputError::invalid(
                    cx.file_buf(),
                    format!("{field}.values.{name}"),
                    "a published value must be a finite number",
                ));
            }
        }
        let mut matched = 0;
        for run in runs {
            let scenario_ok = r.scenario.as_ref().is_none_or(|s| *s == run.scenario);
            let vehicle_ok = r
                .vehicle
                .as_ref()
                .is_none_or(|v| run.vehicle.as_ref().is_some_and(|f| f.name() == *v));
            let when_ok = r.when.iter().all(|(k, v)| {
                run.parameters
                    .get(k)
                    .is_some_and(|p| same_value(p, &RawValue::from_toml(v.get_ref())))
            });
            if scenario_ok && vehicle_ok && when_ok {
                matched += 1;
                let entry = out.entry(run.index).or_default();
                for (metric, value) in &r.values {
                    entry.insert(
                        metric.clone(),
                        Reference {
                            value: *value,
                            source: r.source.clone(),
                        },
                    );
                }
            }
        }
        if matched == 0 {
            let at = r
                .when
                .values()
                .next()
                .map(|v| format!(" ({})", toml_input::at(text, v.span())))
                .unwrap_or_default();
            return Err(InputError::invalid(
                cx.file_buf(),
                format!("{field}{at}"),
                "matches no run of the batch (check scenario, vehicle and `when` values)",
            ));
        }
    }
    Ok(out)
}

fn dedupe(runs: Vec<ResolvedRun>) -> (Vec<ResolvedRun>, usize) {
    let mut seen = BTreeSet::new();
    let mut out = Vec::with_capacity(runs.len());
    let mut dropped = 0;
    for mut r in runs {
        if seen.insert(r.config_hash().to_string()) {
            r.index = out.len();
            out.push(r);
        } else {
            dropped += 1;
        }
    }
    (out, dropped)
}

fn expand_group(
    cx: &Context<'_>,
    registry: &Registry,
    text: &str,
    gi: usize,
    g: &GroupSpec,
    runs: &mut Vec<ResolvedRun>,
) -> Result<(), PlanError> {
    let gname = g
        .name
        .clone()
        .unwrap_or_else(|| format!("group {}", gi + 1));
    let field = |rest: &str| format!("group[{gi}].{rest}");
    if g.scenarios.is_empty() {
        return Err(InputError::invalid(
            cx.file_buf(),
            field("scenarios"),
            "list at least one scenario",
        )
        .into());
    }
    for name in g.set.keys() {
        if g.sweep.contains_key(name) {
            return Err(InputError::invalid(
                cx.file_buf(),
                field(&format!("sweep.{name}")),
                format!("`{name}` is both set and swept; keep one"),
            )
            .into());
        }
    }
    for (name, list) in &g.sweep {
        if list.get_ref().is_empty() {
            return Err(InputError::invalid(
                cx.file_buf(),
                format!(
                    "{} ({})",
                    field(&format!("sweep.{name}")),
                    toml_input::at(text, list.span())
                ),
                "an empty list gives no run; give at least one value",
            )
            .into());
        }
    }
    if g.combine == Combine::Zip {
        let lens: BTreeSet<usize> = g.sweep.values().map(|l| l.get_ref().len()).collect();
        if lens.len() > 1 {
            return Err(InputError::invalid(
                cx.file_buf(),
                field("sweep"),
                format!(
                    "combine = \"zip\" needs lists of one length; lengths are {}",
                    g.sweep
                        .iter()
                        .map(|(k, l)| format!("{k}: {}", l.get_ref().len()))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )
            .into());
        }
    }
    let combos: f64 = match g.combine {
        Combine::Product => g.sweep.values().map(|l| l.get_ref().len() as f64).product(),
        Combine::Zip => g
            .sweep
            .values()
            .next()
            .map_or(1.0, |l| l.get_ref().len() as f64),
    };
    let total = combos * g.scenarios.len() as f64 * g.vehicles.len().max(1) as f64;
    if total > MAX_RUNS_PER_GROUP as f64 {
        return Err(InputError::invalid(
            cx.file_buf(),
            field("sweep"),
            format!(
                "the group expands to {total:.0} runs; at most {MAX_RUNS_PER_GROUP} are allowed (split the study into several batches)"
            ),
        )
        .into());
    }
    let mut vehicles = Vec::new();
    for (vi, v) in g.vehicles.iter().enumerate() {
        let path = cx.base.join(v.get_ref());
        vehicles.push(input_file(
            &path,
            &field(&format!("vehicles[{vi}]")),
            cx.file,
        )?);
    }
    for s in &g.scenarios {
        let scenario = cx.scenario(registry, s.get_ref())?;
        let specs = scenario.parameters();
        catalogue_ranges(cx, text, gi, g, &specs)?;
        let vehicle_choices: Vec<Option<_>> = match (scenario.vehicle(), vehicles.is_empty()) {
            (VehicleUse::Required, true) => {
                return Err(InputError::invalid(
                    cx.file_buf(),
                    field("vehicles"),
                    format!(
                        "scenario `{}` needs a vehicle file: add vehicles = [\"…/vehicle.toml\"]",
                        scenario.name()
                    ),
                )
                .into());
            }
            (VehicleUse::None, false) => {
                return Err(InputError::invalid(
                    cx.file_buf(),
                    field("vehicles"),
                    format!(
                        "scenario `{}` takes no vehicle file; move it to another group",
                        scenario.name()
                    ),
                )
                .into());
            }
            (_, true) => vec![None],
            (_, false) => vehicles.iter().cloned().map(Some).collect(),
        };
        let mut fixed = BTreeMap::new();
        for (name, v) in &g.set {
            let w = Written {
                field: field(&format!("set.{name}")),
                raw: RawValue::from_toml(v.get_ref()),
                span: Some(v.span()),
                text,
            };
            fixed.insert(name.clone(), cx.check(scenario, &specs, name, &w)?);
        }
        let mut lists: Vec<(String, Vec<ParamValue>)> = Vec::new();
        for (name, list) in &g.sweep {
            let mut values = Vec::new();
            for (i, v) in list.get_ref().iter().enumerate() {
                let w = Written {
                    field: field(&format!("sweep.{name}[{i}]")),
                    raw: RawValue::from_toml(v.get_ref()),
                    span: Some(v.span()),
                    text,
                };
                values.push(cx.check(scenario, &specs, name, &w)?);
            }
            lists.push((name.clone(), values));
        }
        for combo in combinations(&lists, g.combine) {
            let mut params = fixed.clone();
            params.extend(combo);
            let params = complete(cx, scenario, &specs, params, &field("set"))?;
            for v in &vehicle_choices {
                runs.push(ResolvedRun::new(
                    runs.len(),
                    &gname,
                    scenario.name(),
                    v.clone(),
                    params.clone(),
                ));
            }
        }
    }
    Ok(())
}

/// Checks every value of a catalogue parameter the scenario does not declare against the
/// catalogue's range first, so that an impossible value is reported as such (with its range)
/// before the scenario's refusal of the parameter.
fn catalogue_ranges(
    cx: &Context<'_>,
    text: &str,
    gi: usize,
    g: &GroupSpec,
    specs: &[ParameterSpec],
) -> Result<(), InputError> {
    let set = g
        .set
        .iter()
        .map(|(k, v)| (k, format!("group[{gi}].set.{k}"), v));
    let swept = g.sweep.iter().flat_map(|(k, l)| {
        l.get_ref()
            .iter()
            .enumerate()
            .map(move |(i, v)| (k, format!("group[{gi}].sweep.{k}[{i}]"), v))
    });
    for (name, field, v) in set.chain(swept) {
        if specs.iter().any(|s| s.name == name.as_str()) {
            continue;
        }
        if let Some(k) = known::find(name) {
            let w = Written {
                field,
                raw: RawValue::from_toml(v.get_ref()),
                span: Some(v.span()),
                text,
            };
            k.check(&w.raw).map_err(|message| InputError::Value {
                file: cx.file_buf(),
                field: cx.where_(&w),
                message,
            })?;
        }
    }
    Ok(())
}

/// Fills defaults in and checks required parameters.
fn complete(
    cx: &Context<'_>,
    scenario: &dyn ScenarioRunner,
    specs: &[ParameterSpec],
    mut params: BTreeMap<String, ParamValue>,
    field: &str,
) -> Result<BTreeMap<String, ParamValue>, PlanError> {
    for spec in specs {
        if params.contains_key(spec.name) {
            continue;
        }
        if let Some(d) = spec.default_value() {
            params.insert(spec.name.to_string(), d);
        } else if spec.default == crate::params::ParamDefault::Required {
            return Err(InputError::invalid(
                cx.file_buf(),
                field,
                format!(
                    "scenario `{}` needs parameter `{}` ({}; {})",
                    scenario.name(),
                    spec.name,
                    spec.description,
                    spec.allowed()
                ),
            )
            .into());
        }
    }
    Ok(params)
}

/// The combinations of the sweep lists, in a fixed order.
fn combinations(
    lists: &[(String, Vec<ParamValue>)],
    combine: Combine,
) -> Vec<Vec<(String, ParamValue)>> {
    match combine {
        Combine::Zip => {
            let n = lists.first().map_or(1, |(_, v)| v.len());
            (0..n)
                .map(|i| {
                    lists
                        .iter()
                        .map(|(k, v)| (k.clone(), v[i].clone()))
                        .collect()
                })
                .collect()
        }
        Combine::Product => {
            let mut out: Vec<Vec<(String, ParamValue)>> = vec![Vec::new()];
            for (k, values) in lists {
                out = out
                    .into_iter()
                    .flat_map(|prefix| {
                        values.iter().map(move |v| {
                            let mut c = prefix.clone();
                            c.push((k.clone(), v.clone()));
                            c
                        })
                    })
                    .collect();
            }
            out
        }
    }
}

/// A parameter given on the command line (`--set name=value`).
#[derive(Clone, Debug, PartialEq)]
pub struct CliValue {
    /// How the user wrote it, for messages (`--set speed_m_per_s=-5`).
    pub option: String,
    /// Parameter name.
    pub name: String,
    /// Value.
    pub raw: RawValue,
}

/// Resolves one run for `pneumetro run`: `scenario` is a registered name or the path of a
/// scenario file; command-line values override the file's.
pub fn plan_single(
    registry: &Registry,
    scenario: &str,
    vehicle: Option<&Path>,
    values: &[CliValue],
) -> Result<ResolvedRun, PlanError> {
    let looks_like_file = scenario.ends_with(".toml") || scenario.contains('/');
    let (name, file_vehicle, file_values, file_path, text) = if looks_like_file {
        let path = PathBuf::from(scenario);
        let text = std::fs::read_to_string(&path).map_err(|e| InputError::MissingFile {
            path: path.clone(),
            referenced_from: None,
            field: "scenario file".into(),
            reason: e.to_string(),
        })?;
        let f: ScenarioFile = toml_input::parse(&text, &path)?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let v = f
            .vehicle
            .as_ref()
            .map(|v| (base.join(v.get_ref()), "vehicle".to_string()));
        (
            f.scenario.get_ref().clone(),
            v,
            f.parameters,
            Some(path),
            text,
        )
    } else {
        (
            scenario.to_string(),
            None,
            BTreeMap::new(),
            None,
            String::new(),
        )
    };
    let cx = Context {
        file: file_path.as_deref(),
        base: file_path
            .as_deref()
            .and_then(Path::parent)
            .map(Path::to_path_buf)
            .unwrap_or_default(),
    };
    let runner = cx.scenario(registry, &name)?;
    let specs = runner.parameters();
    let mut params = BTreeMap::new();
    for (k, v) in &file_values {
        let w = Written {
            field: format!("parameters.{k}"),
            raw: RawValue::from_toml(v.get_ref()),
            span: Some(v.span()),
            text: &text,
        };
        params.insert(k.clone(), cx.check(runner, &specs, k, &w)?);
    }
    // Command-line values are relative to the working directory and name no file.
    let cli = Context {
        file: None,
        base: PathBuf::new(),
    };
    for v in values {
        let w = Written {
            field: v.option.clone(),
            raw: v.raw.clone(),
            span: None,
            text: "",
        };
        params.insert(v.name.clone(), cli.check(runner, &specs, &v.name, &w)?);
    }
    let params = complete(&cx, runner, &specs, params, "parameters")?;
    let vehicle = match (vehicle, file_vehicle) {
        (Some(p), _) => Some(input_file(p, "--vehicle", None)?),
        (None, Some((p, field))) => Some(input_file(&p, &field, cx.file)?),
        (None, None) => None,
    };
    match (runner.vehicle(), &vehicle) {
        (VehicleUse::Required, None) => {
            return Err(InputError::invalid(
                cx.file_buf(),
                "--vehicle",
                format!("scenario `{name}` needs a vehicle file (--vehicle FILE)"),
            )
            .into());
        }
        (VehicleUse::None, Some(_)) => {
            return Err(InputError::invalid(
                cx.file_buf(),
                "--vehicle",
                format!("scenario `{name}` takes no vehicle file"),
            )
            .into());
        }
        _ => {}
    }
    Ok(ResolvedRun::new(0, "run", &name, vehicle, params))
}
