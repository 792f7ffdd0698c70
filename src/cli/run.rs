//! `pneumetro run`: one scenario into one directory.

use crate::cli::common::{CliError, Global};
use pneumetro_experiment::batch::{CliValue, DONE_FILE, execute_into, plan_single};
use pneumetro_experiment::{ParamDefault, ParamKind, RawValue, Registry, VehicleUse};
use pneumetro_output::Value;
use pneumetro_output::markdown::sig;
use std::path::{Path, PathBuf};

/// Run one scenario and write its results into a directory
#[derive(clap::Args)]
#[command(long_about = "Run one scenario and write its results into a directory.

Inputs:
  SCENARIO        a scenario name (`pneumetro run --list` shows them with their parameters,
                  units, ranges and defaults) or a scenario TOML file:
                      scenario = \"synthetic\"
                      vehicle = \"../vehicles/metro_reference.toml\"   # if the scenario takes one
                      [parameters]
                      t_end_s = 5
                  Paths in the file are relative to it; command-line values override it.
  --vehicle FILE  vehicle (or rig) TOML file, for scenarios that take one
  --set NAME=VALUE  any parameter, in its SI unit (repeatable), e.g. --set t_end_s=60

Outputs (in --out DIR, written atomically: a temporary directory renamed at the end):
  summary.json    named metrics (names carry their SI unit) and solver totals
  status.json     ok / partial / failed, with the reason and the simulated time reached
  config.json     the resolved configuration (every parameter, file digests)
  done.json       checksums of every file of the run
  log.mcap        MCAP log (JSON channels with units, simulation time as log time; open in Foxglove)
  *.csv, *.svg    time histories (header `name [unit]`) and plots

A run that fails keeps its log up to the failure and exits with 1.")]
pub struct Args {
    /// Scenario name or scenario TOML file
    #[arg(required_unless_present = "list")]
    scenario: Option<String>,
    /// Vehicle (or rig) TOML file
    #[arg(long, value_name = "FILE")]
    vehicle: Option<PathBuf>,
    /// Output directory (replaced if it holds an earlier run; refused if it holds anything else)
    #[arg(long, value_name = "DIR", required_unless_present = "list")]
    out: Option<PathBuf>,
    /// Parameter value NAME=VALUE in SI units (repeatable)
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Vehicle speed, m/s (same as --set speed_m_per_s=V)
    #[arg(long, value_name = "V", allow_negative_numbers = true)]
    speed_m_per_s: Option<f64>,
    /// Heat-transfer coefficient h_eq of every chamber, W/K (same as --set heat_transfer_w_per_k=H)
    #[arg(long, value_name = "H", allow_negative_numbers = true)]
    heat_transfer_w_per_k: Option<f64>,
    /// List the scenarios of this build with their parameters, then exit
    #[arg(long)]
    list: bool,
}

/// Parses `--set NAME=VALUE` options.
pub fn cli_values(set: &[String]) -> Result<Vec<CliValue>, CliError> {
    set.iter()
        .map(|s| {
            let (k, v) = s.split_once('=').ok_or_else(|| {
                CliError::BadInput(format!(
                    "--set {s}: write NAME=VALUE, e.g. --set t_end_s=60"
                ))
            })?;
            Ok(CliValue {
                option: format!("--set {s}"),
                name: k.trim().to_string(),
                raw: RawValue::from_cli(v),
            })
        })
        .collect()
}

/// The `--list` text: every scenario with its parameters.
pub fn listing(registry: &Registry) -> String {
    let mut s = String::new();
    for sc in registry.scenarios() {
        let vehicle = match sc.vehicle() {
            VehicleUse::Required => "needs --vehicle",
            VehicleUse::Optional => "--vehicle optional",
            VehicleUse::None => "no vehicle",
        };
        s.push_str(&format!(
            "{} ({vehicle}): {}\n",
            sc.name(),
            sc.description()
        ));
        for p in sc.parameters() {
            let default = match p.default {
                ParamDefault::Required => "required".to_string(),
                ParamDefault::Optional => "optional".to_string(),
                _ => format!(
                    "default {}",
                    p.default_value().map(|v| v.display()).unwrap_or_default()
                ),
            };
            let unit = match p.kind {
                ParamKind::Number { .. } if !p.unit.is_empty() => format!(" [{}]", p.unit),
                _ => String::new(),
            };
            s.push_str(&format!(
                "    {}{unit}: {}; {}; {default}\n",
                p.name,
                p.description,
                p.allowed()
            ));
        }
    }
    for (name, missing) in registry.planned() {
        s.push_str(&format!("{name}: not available in this build: {missing}\n"));
    }
    s
}

/// Whether `dir` may be replaced by a run: absent, empty, or an earlier run.
pub fn check_replaceable(dir: &Path, option: &str) -> Result<(), CliError> {
    if !dir.exists() {
        return Ok(());
    }
    let empty = std::fs::read_dir(dir)
        .map(|mut d| d.next().is_none())
        .unwrap_or(false);
    if empty || dir.join(DONE_FILE).exists() {
        Ok(())
    } else {
        Err(CliError::BadInput(format!(
            "{option} {}: the directory exists and is not a pneumetro run directory (no {DONE_FILE}); choose another one",
            dir.display()
        )))
    }
}

/// Runs the subcommand.
pub fn run(args: Args, _g: &Global) -> Result<(), CliError> {
    let registry = Registry::builtin();
    if args.list {
        print!("{}", listing(&registry));
        return Ok(());
    }
    let (Some(scenario), Some(out)) = (args.scenario, args.out) else {
        return Err(CliError::BadInput("give SCENARIO and --out DIR".into()));
    };
    let mut values = cli_values(&args.set)?;
    for (name, flag, v) in [
        ("speed_m_per_s", "--speed-m-per-s", args.speed_m_per_s),
        (
            "heat_transfer_w_per_k",
            "--heat-transfer-w-per-k",
            args.heat_transfer_w_per_k,
        ),
    ] {
        if let Some(v) = v {
            values.push(CliValue {
                option: format!("{flag} {v}"),
                name: name.into(),
                raw: RawValue::Float(v),
            });
        }
    }
    let resolved = plan_single(&registry, &scenario, args.vehicle.as_deref(), &values)?;
    check_replaceable(&out, "--out")?;
    let record = execute_into(&registry, &resolved, &out)?;
    println!("{}: {}", out.display(), record.status.describe());
    for (k, v) in record.summary.metrics() {
        let shown = match v {
            Value::Number(x) => sig(*x, 6),
            other if other.is_scalar() => other.to_cell(),
            _ => continue,
        };
        println!("  {k} = {shown}");
    }
    if record.bad_input {
        let why = record.status.reason().unwrap_or("bad input").to_string();
        Err(CliError::BadInput(why))
    } else if record.status.is_failed() {
        Err(CliError::Failed(format!(
            "the run failed; its files are in {}",
            out.display()
        )))
    } else {
        Ok(())
    }
}
