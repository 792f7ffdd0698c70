//! `compare`: the morphology comparison as one command (thesis §4.4–4.5). It runs the embedded
//! batch `batches/compare.toml` (curve, ΔQ/Q and comfort for every morphology) through the batch
//! runner, in parallel, into its output directory (`runs/`, the batch table), then gathers one
//! row per morphology: carbody roll angle in curve (maximum and at the end of the arc), air
//! injected in curve entry (Table 4.3), ΔQ/Q maximum (Figs. 4.16–4.34) and the Wk-weighted RMS
//! vertical acceleration at the carbody centre at each comfort speed beside the thesis's value
//! (Tables 4.5 and 4.8). Written as `comparison.md`, `comparison.csv` and `comparison.json`.
//!
//! The batch's vehicle paths are relative to `crates/experiment/batches/`: they are resolved in
//! the working directory when it holds `vehicles/` (the repository root), else in the source
//! tree this program was built from. `quick = true` shortens every run (curve 1 s, ΔQ/Q 0.6 s
//! with the lift over 0.1–0.5 s, comfort 1 s with 0.5 s warm-up), to check the pipeline:
//! those numbers are not the study's.

use crate::batch::{BatchOptions, BatchRow, ProgressMode, plan_batch, run_batch};
use crate::error::{InputError, RunError};
use crate::params::{ParamDefault, ParameterSpec};
use crate::registry::{Registry, ScenarioRunner, VehicleUse};
use crate::run::{OutputDir, ResolvedRun};
use pneumetro_output::markdown::{Align, Table, sig};
use pneumetro_output::{OutputError, Summary, Value};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The batch file the comparison runs (paths relative to `crates/experiment/batches/`).
pub const COMPARE_BATCH: &str = include_str!("../../../batches/compare.toml");

/// Where the batch file sits in the repository.
const BATCH_PATH: &str = "crates/experiment/batches/compare.toml";

const QUICK: ParameterSpec = ParameterSpec::switch(
    "quick",
    "shorten every run (curve 1 s, ΔQ/Q 0.6 s, comfort 1 s) to check the pipeline; the numbers are then not the study's",
)
.with_default(ParamDefault::Bool(false));

const JOBS: ParameterSpec =
    ParameterSpec::integer("jobs", "runs in parallel (0: one per core)", 0, 1024)
        .with_default(ParamDefault::Number(0.0));

/// The comparison scenario.
pub struct Compare;

impl ScenarioRunner for Compare {
    fn name(&self) -> &'static str {
        "compare"
    }
    fn description(&self) -> &'static str {
        "morphology comparison (thesis §4.4–4.5): curve, ΔQ/Q and comfort for every morphology of batches/compare.toml in parallel, one table like Table 4.8 with ΔQ/Q max, roll angle max and steady, air injected"
    }
    fn vehicle(&self) -> VehicleUse {
        VehicleUse::None
    }
    fn parameters(&self) -> Vec<ParameterSpec> {
        vec![QUICK, JOBS]
    }
    fn run(&self, run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError> {
        let quick = run.flag("quick")?;
        let jobs = match run.number("jobs")? as usize {
            0 => std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1),
            n => n,
        };
        let path = batch_path();
        let text = if quick {
            shortened(COMPARE_BATCH, &path)?
        } else {
            COMPARE_BATCH.to_string()
        };
        let registry = Registry::builtin();
        let plan = plan_batch(&text, &path, &registry).map_err(|e| match e {
            crate::batch::PlanError::Input(e) => RunError::Input(e),
            crate::batch::PlanError::NotAvailable(m) => RunError::NotAvailable(m),
        })?;
        let options = BatchOptions {
            jobs,
            progress: ProgressMode::Quiet,
            ..Default::default()
        };
        let outcome = run_batch(&registry, &plan, out.path(), &options)?;
        let comparison = Comparison::gather(&outcome.table.rows);
        write(out.file("comparison.md"), &comparison.markdown(quick))?;
        write(out.file("comparison.csv"), &comparison.csv())?;
        comparison
            .json(quick)
            .write_file(&out.file("comparison.json"))?;
        let mut s = Summary::new();
        s.set("morphologies", comparison.rows.len() as f64);
        s.set("runs", outcome.table.rows.len() as f64);
        s.set("runs_failed", outcome.failed() as f64);
        s.set("wall_time_s", outcome.wall_s);
        s.set("jobs", jobs as f64);
        s.set("quick", quick);
        for r in &comparison.rows {
            for (k, v) in r.metrics() {
                if let Some(v) = v {
                    s.set(&format!("{}.{k}", r.morphology), v);
                }
            }
        }
        if outcome.failed() > 0 {
            let failed: Vec<String> = outcome
                .table
                .rows
                .iter()
                .filter(|r| r.status.is_failed())
                .map(|r| format!("{} {}", r.scenario, r.vehicle.clone().unwrap_or_default()))
                .collect();
            return Err(RunError::failed(format!(
                "{} of {} runs failed ({}); the table marks them",
                failed.len(),
                outcome.table.rows.len(),
                failed.join(", ")
            ))
            .with_partial_summary(s));
        }
        Ok(s)
    }
}

/// The batch file's path: in the working directory if it holds the vehicles, else in the
/// source tree of this build.
fn batch_path() -> PathBuf {
    if Path::new("vehicles").is_dir() {
        PathBuf::from(BATCH_PATH)
    } else {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("batches/compare.toml")
    }
}

fn write(path: PathBuf, text: &str) -> Result<(), OutputError> {
    std::fs::write(&path, text).map_err(|e| OutputError::Io { path, source: e })
}

/// The batch text with every group's runs shortened (`quick`).
fn shortened(text: &str, path: &Path) -> Result<String, RunError> {
    let bad =
        |m: String| RunError::Input(InputError::invalid(Some(path.to_path_buf()), "group", m));
    let mut doc: toml::Table = toml::from_str(text).map_err(|e| bad(e.to_string()))?;
    let groups = doc
        .get_mut("group")
        .and_then(|g| g.as_array_mut())
        .ok_or_else(|| bad("no [[group]]".into()))?;
    for g in groups {
        let g = g
            .as_table_mut()
            .ok_or_else(|| bad("[[group]] must be tables".into()))?;
        let scenarios: Vec<String> = g
            .get("scenarios")
            .and_then(|s| s.as_array())
            .map(|a| {
                a.iter()
                    .filter_map(|s| s.as_str().map(str::to_string))
                    .collect()
            })
            .unwrap_or_default();
        let set = g
            .entry("set")
            .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            .as_table_mut()
            .ok_or_else(|| bad("`set` must be a table".into()))?;
        let values: &[(&str, f64)] = match scenarios.first().map(String::as_str) {
            Some("curve") => &[("t_end_s", 1.0)],
            Some("dqq") => &[("t_end_s", 0.6), ("rig_start_s", 0.1), ("rig_end_s", 0.5)],
            Some("comfort") => &[("t_end_s", 1.0), ("warm_up_s", 0.5)],
            _ => &[],
        };
        for (k, v) in values {
            set.insert((*k).into(), toml::Value::Float(*v));
        }
    }
    toml::to_string(&doc).map_err(|e| bad(e.to_string()))
}

/// A morphology's cells: each metric with the run directory it comes from.
#[derive(Clone, Debug, Default)]
struct Row {
    morphology: String,
    roll_max_rad: Option<f64>,
    roll_end_of_curve_rad: Option<f64>,
    air_injected_kg: Option<f64>,
    dqq_max: Option<f64>,
    /// (speed m/s, our aw_z, the thesis's value).
    comfort: Vec<(f64, Option<f64>, Option<f64>)>,
    /// Vehicle file of each scenario, and runs that failed.
    vehicles: BTreeMap<String, String>,
    failed: Vec<String>,
}

impl Row {
    fn metrics(&self) -> Vec<(String, Option<f64>)> {
        let mut m = vec![
            ("roll_angle_max_rad".to_string(), self.roll_max_rad),
            (
                "roll_angle_end_of_curve_rad".to_string(),
                self.roll_end_of_curve_rad,
            ),
            ("air_injected_kg".to_string(), self.air_injected_kg),
            ("dqq_max".to_string(), self.dqq_max),
        ];
        for (v, ours, _) in &self.comfort {
            m.push((format!("aw_z_centre_m_per_s2_at_{v}_m_per_s"), *ours));
        }
        m
    }
}

/// The morphology of a vehicle file: its stem without `metro_` and without the variant
/// suffixes the batch uses for the ΔQ/Q runs (`_no_valves`, `_low_stiffness`).
fn morphology(vehicle: &str) -> String {
    let stem = vehicle.strip_suffix(".toml").unwrap_or(vehicle);
    let stem = stem.strip_prefix("metro_").unwrap_or(stem);
    let stem = stem.strip_suffix("_no_valves").unwrap_or(stem);
    let stem = stem.strip_suffix("_low_stiffness").unwrap_or(stem);
    stem.to_string()
}

/// The comparison table.
struct Comparison {
    rows: Vec<Row>,
    speeds: Vec<f64>,
}

impl Comparison {
    fn gather(runs: &[BatchRow]) -> Self {
        let mut rows: Vec<Row> = Vec::new();
        let mut speeds: Vec<f64> = Vec::new();
        for run in runs {
            let vehicle = run.vehicle.clone().unwrap_or_default();
            let name = morphology(&vehicle);
            let k = match rows.iter().position(|r| r.morphology == name) {
                Some(k) => k,
                None => {
                    rows.push(Row {
                        morphology: name,
                        ..Default::default()
                    });
                    rows.len() - 1
                }
            };
            let row = &mut rows[k];
            let s = &run.summary;
            let ok = !run.status.is_failed();
            let get = |m: &str| if ok { s.number(m) } else { None };
            let speed = run.parameters.get("speed_m_per_s").and_then(Value::as_f64);
            let label = match (run.scenario.as_str(), speed) {
                ("comfort", Some(v)) => format!("comfort {v} m/s"),
                (sc, _) => sc.to_string(),
            };
            row.vehicles.insert(label.clone(), vehicle);
            if !ok {
                row.failed.push(label);
            }
            match run.scenario.as_str() {
                "curve" => {
                    row.roll_max_rad = get("roll_angle_max_rad");
                    row.roll_end_of_curve_rad = get("roll_angle_end_of_curve_rad");
                    row.air_injected_kg = get("air_injected_kg");
                }
                "dqq" => row.dqq_max = get("dqq_max"),
                "comfort" => {
                    let v = speed.unwrap_or(f64::NAN);
                    let published = run.references.get("aw_z_centre_m_per_s2").map(|r| r.value);
                    row.comfort
                        .push((v, get("aw_z_centre_m_per_s2"), published));
                    if !speeds.contains(&v) {
                        speeds.push(v);
                    }
                }
                _ => {}
            }
        }
        speeds.sort_by(f64::total_cmp);
        for r in &mut rows {
            r.comfort.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        Self { rows, speeds }
    }

    fn comfort_at(row: &Row, v: f64) -> (Option<f64>, Option<f64>) {
        row.comfort
            .iter()
            .find(|c| c.0 == v)
            .map(|c| (c.1, c.2))
            .unwrap_or((None, None))
    }

    fn headers(&self) -> Vec<String> {
        let mut h: Vec<String> = [
            "morphology",
            "roll max (mrad)",
            "roll end of curve (mrad)",
            "air injected curve (g)",
            "ΔQ/Q max",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        for v in &self.speeds {
            h.push(format!("a_wz centre {v} m/s (m/s²)"));
            h.push(format!("thesis {v} m/s (m/s²)"));
        }
        h
    }

    fn cells(&self, row: &Row, fmt: &dyn Fn(Option<f64>, f64) -> String) -> Vec<String> {
        let mut c = vec![
            row.morphology.clone(),
            fmt(row.roll_max_rad, 1e3),
            fmt(row.roll_end_of_curve_rad, 1e3),
            fmt(row.air_injected_kg, 1e3),
            fmt(row.dqq_max, 1.0),
        ];
        for &v in &self.speeds {
            let (ours, thesis) = Self::comfort_at(row, v);
            c.push(fmt(ours, 1.0));
            c.push(fmt(thesis, 1.0));
        }
        c
    }

    fn markdown(&self, quick: bool) -> String {
        let headers = self.headers();
        let mut t = Table::new(&headers);
        for col in 1..headers.len() {
            t.align(col, Align::Right);
        }
        let fmt = |x: Option<f64>, scale: f64| x.map(|x| sig(x * scale, 3)).unwrap_or("—".into());
        for r in &self.rows {
            t.row(&self.cells(r, &fmt));
        }
        let mut s =
            String::from("# Morphology comparison (thesis §4.4–4.5, Tables 4.3, 4.5 and 4.8)\n\n");
        if quick {
            s.push_str(
                "**Quick run: every scenario shortened, the numbers are not the study's.**\n\n",
            );
        }
        s.push_str(&t.render());
        s.push_str(
            "\nCurve: 10 m/s into R 100 m (§4.2.2), roll angle of the carbody and air supplied by the levelling valves. \
             ΔQ/Q: twist test (§4.2.1), largest |ΔQ/Q| over wheels and time, as set in the batch file. \
             Comfort: ISO 2631-1 Wk-weighted RMS vertical acceleration at the carbody centre (§4.2.4). \
             — : not run for this morphology, or failed.\n\n",
        );
        let mut files = Table::new(&["morphology", "runs (vehicle file)", "failed"]);
        for r in &self.rows {
            let runs: Vec<String> = r
                .vehicles
                .iter()
                .map(|(k, v)| format!("{k}: {v}"))
                .collect();
            files.row(&[r.morphology.clone(), runs.join("; "), r.failed.join(", ")]);
        }
        s.push_str(&files.render());
        s
    }

    fn csv(&self) -> String {
        let mut h: Vec<String> = vec![
            "morphology".into(),
            "roll_angle_max_rad".into(),
            "roll_angle_end_of_curve_rad".into(),
            "air_injected_kg".into(),
            "dqq_max".into(),
        ];
        for v in &self.speeds {
            h.push(format!("aw_z_centre_m_per_s2_at_{v}_m_per_s"));
            h.push(format!("thesis_aw_z_centre_m_per_s2_at_{v}_m_per_s"));
        }
        let mut s = h.join(",");
        s.push('\n');
        let fmt = |x: Option<f64>, _: f64| x.map(|x| format!("{x:e}")).unwrap_or_default();
        for r in &self.rows {
            s.push_str(&self.cells(r, &fmt).join(","));
            s.push('\n');
        }
        s
    }

    fn json(&self, quick: bool) -> Value {
        let rows: Vec<Value> = self
            .rows
            .iter()
            .map(|r| {
                let mut m: BTreeMap<String, Value> = BTreeMap::new();
                m.insert("morphology".into(), r.morphology.clone().into());
                for (k, v) in r.metrics() {
                    m.insert(k, v.into());
                }
                let thesis: BTreeMap<String, Value> = r
                    .comfort
                    .iter()
                    .map(|(v, _, t)| (format!("aw_z_centre_m_per_s2_at_{v}_m_per_s"), (*t).into()))
                    .collect();
                m.insert("thesis".into(), thesis.into());
                let vehicles: BTreeMap<String, Value> = r
                    .vehicles
                    .iter()
                    .map(|(k, v)| (k.clone(), v.clone().into()))
                    .collect();
                m.insert("vehicles".into(), vehicles.into());
                let failed: Vec<Value> = r.failed.iter().map(|f| f.clone().into()).collect();
                m.insert("failed".into(), failed.into());
                Value::Object(m)
            })
            .collect();
        let mut top: BTreeMap<String, Value> = BTreeMap::new();
        top.insert("quick".into(), quick.into());
        top.insert("comfort_speeds_m_per_s".into(), self.speeds.clone().into());
        top.insert("morphologies".into(), rows.into());
        Value::Object(top)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn morphology_drops_the_dqq_variant_suffixes() {
        assert_eq!(morphology("metro_two_point_no_valves.toml"), "two_point");
        assert_eq!(
            morphology("metro_pneumatic_h2_low_stiffness.toml"),
            "pneumatic_h2"
        );
        assert_eq!(morphology("metro_reference.toml"), "reference");
    }

    #[test]
    fn quick_text_sets_short_durations_in_every_group() {
        let text = shortened(COMPARE_BATCH, Path::new(BATCH_PATH)).unwrap();
        let doc: toml::Table = toml::from_str(&text).unwrap();
        let groups = doc["group"].as_array().unwrap();
        assert_eq!(groups.len(), 3);
        for g in groups {
            let t_end = g["set"]["t_end_s"].as_float().unwrap();
            assert!(t_end <= 1.0);
        }
        // the dqq group keeps its valve setting
        assert_eq!(groups[1]["set"]["valves"].as_str(), Some("none"));
    }
}
