//! The batch table: one row per run (configuration, status, metrics), written as JSON (exact),
//! CSV (exact numbers) and markdown (4 significant digits). Rows are in batch order and nothing
//! in the table depends on timing or thread count.

use super::plan::Reference;
use super::shard::Shard;
use crate::error::InputError;
use pneumetro_output::csv::{Cell, Column, CsvWriter};
use pneumetro_output::markdown::{Align, Table, sig};
use pneumetro_output::{OutputError, RunStatus, Summary, Value};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Version of the table layout.
pub const TABLE_FORMAT: i64 = 1;

/// One run in the batch table.
#[derive(Clone, Debug, PartialEq)]
pub struct BatchRow {
    /// Position in the batch.
    pub index: usize,
    /// Group name.
    pub group: String,
    /// Scenario.
    pub scenario: String,
    /// Vehicle file name.
    pub vehicle: Option<String>,
    /// Parameters in canonical form.
    pub parameters: BTreeMap<String, Value>,
    /// Run directory, relative to the batch output directory.
    pub dir: String,
    /// Config hash.
    pub config_hash: String,
    /// How the run ended.
    pub status: RunStatus,
    /// Its summary.
    pub summary: Summary,
    /// Published values of its metrics.
    pub references: BTreeMap<String, Reference>,
}

impl BatchRow {
    fn to_value(&self) -> Value {
        let mut m = BTreeMap::new();
        m.insert("index".into(), Value::from(self.index));
        m.insert("group".into(), Value::from(self.group.as_str()));
        m.insert("scenario".into(), Value::from(self.scenario.as_str()));
        m.insert("vehicle".into(), Value::from(self.vehicle.clone()));
        m.insert("parameters".into(), Value::Object(self.parameters.clone()));
        m.insert("dir".into(), Value::from(self.dir.as_str()));
        m.insert("config_hash".into(), Value::from(self.config_hash.as_str()));
        m.insert("status".into(), self.status.to_value());
        m.insert("summary".into(), self.summary.to_value());
        m.insert(
            "references".into(),
            Value::Object(
                self.references
                    .iter()
                    .map(|(k, r)| {
                        let mut o = BTreeMap::new();
                        o.insert("value".to_string(), Value::Number(r.value));
                        o.insert("source".to_string(), Value::from(r.source.as_str()));
                        (k.clone(), Value::Object(o))
                    })
                    .collect(),
            ),
        );
        Value::Object(m)
    }

    fn from_value(v: &Value) -> Result<Self, String> {
        let m = v.as_object().ok_or("a row must be an object")?;
        let text = |k: &str| -> Result<String, String> {
            m.get(k)
                .and_then(Value::as_str)
                .map(str::to_string)
                .ok_or_else(|| format!("row field `{k}` missing"))
        };
        let index = match m.get("index") {
            Some(Value::Integer(i)) if *i >= 0 => *i as usize,
            _ => return Err("row field `index` missing".into()),
        };
        Ok(BatchRow {
            index,
            group: text("group")?,
            scenario: text("scenario")?,
            vehicle: m.get("vehicle").and_then(Value::as_str).map(str::to_string),
            parameters: m
                .get("parameters")
                .and_then(Value::as_object)
                .cloned()
                .unwrap_or_default(),
            dir: text("dir")?,
            config_hash: text("config_hash")?,
            status: RunStatus::from_value(m.get("status").ok_or("row field `status` missing")?)?,
            summary: Summary::from_value(m.get("summary").ok_or("row field `summary` missing")?)?,
            references: match m.get("references") {
                Some(Value::Object(o)) => o
                    .iter()
                    .map(|(k, v)| {
                        let o = v.as_object().ok_or("a reference must be an object")?;
                        Ok((
                            k.clone(),
                            Reference {
                                value: o
                                    .get("value")
                                    .and_then(Value::as_f64)
                                    .ok_or("reference `value` missing")?,
                                source: o
                                    .get("source")
                                    .and_then(Value::as_str)
                                    .unwrap_or("")
                                    .to_string(),
                            },
                        ))
                    })
                    .collect::<Result<_, String>>()?,
                _ => BTreeMap::new(),
            },
        })
    }
}

/// The table of a batch or of one share of it.
#[derive(Clone, Debug, PartialEq)]
pub struct BatchTable {
    /// Batch name.
    pub name: String,
    /// SHA-256 of the batch file.
    pub batch_sha256: String,
    /// Share the table covers (`1/1` for a whole or merged batch).
    pub shard: Shard,
    /// Runs in the whole batch.
    pub total_runs: usize,
    /// Rows, by index.
    pub rows: Vec<BatchRow>,
}

/// A parameter value as shown in a table cell.
fn param_cell(v: &Value) -> String {
    match v {
        Value::Number(x) if x.fract() == 0.0 && x.abs() < 1e15 => format!("{}", *x as i64),
        Value::Object(o) => o.get("file").map(Value::to_cell).unwrap_or_default(),
        other => other.to_cell(),
    }
}

impl BatchTable {
    /// Base name of the table files: `batch`, or `batch-shard-I-of-N` for a share.
    pub fn stem(&self) -> String {
        if self.shard.is_all() {
            "batch".to_string()
        } else {
            format!("batch-shard-{}-of-{}", self.shard.index, self.shard.count)
        }
    }

    /// Rows by status: (ok, partial, failed).
    pub fn counts(&self) -> (usize, usize, usize) {
        let f = |l: &str| self.rows.iter().filter(|r| r.status.label() == l).count();
        (f("ok"), f("partial"), f("failed"))
    }

    /// The JSON value of the table.
    pub fn to_value(&self) -> Value {
        let mut shard = BTreeMap::new();
        shard.insert("index".to_string(), Value::from(self.shard.index));
        shard.insert("count".to_string(), Value::from(self.shard.count));
        let mut m = BTreeMap::new();
        m.insert("format".into(), Value::Integer(TABLE_FORMAT));
        m.insert("batch".into(), Value::from(self.name.as_str()));
        m.insert(
            "batch_sha256".into(),
            Value::from(self.batch_sha256.as_str()),
        );
        m.insert("shard".into(), Value::Object(shard));
        m.insert("total_runs".into(), Value::from(self.total_runs));
        m.insert(
            "runs".into(),
            Value::List(self.rows.iter().map(BatchRow::to_value).collect()),
        );
        Value::Object(m)
    }

    /// Reads a table written by [`BatchTable::write`] (its `.json` file).
    pub fn read(path: &Path) -> Result<Self, OutputError> {
        let v = Value::read_file(path)?;
        Self::from_value(&v).map_err(|message| OutputError::Parse {
            path: path.to_path_buf(),
            message,
        })
    }

    fn from_value(v: &Value) -> Result<Self, String> {
        let m = v.as_object().ok_or("a batch table must be an object")?;
        if m.get("format") != Some(&Value::Integer(TABLE_FORMAT)) {
            return Err(format!("not a batch table of format {TABLE_FORMAT}"));
        }
        let count = |k: &str, o: &BTreeMap<String, Value>| match o.get(k) {
            Some(Value::Integer(i)) if *i >= 0 => Ok(*i as usize),
            _ => Err(format!("`{k}` missing")),
        };
        let shard = m
            .get("shard")
            .and_then(Value::as_object)
            .ok_or("`shard` missing")?;
        let rows = match m.get("runs") {
            Some(Value::List(l)) => l
                .iter()
                .map(BatchRow::from_value)
                .collect::<Result<_, _>>()?,
            _ => return Err("`runs` missing".into()),
        };
        Ok(BatchTable {
            name: m
                .get("batch")
                .and_then(Value::as_str)
                .unwrap_or("")
                .to_string(),
            batch_sha256: m
                .get("batch_sha256")
                .and_then(Value::as_str)
                .unwrap_or("")
                .to_string(),
            shard: Shard {
                index: count("index", shard)?,
                count: count("count", shard)?,
            },
            total_runs: count("total_runs", m)?,
            rows,
        })
    }

    /// Parameters whose value differs between rows (those that tell the runs apart).
    fn varying_parameters(&self) -> Vec<String> {
        let mut all: BTreeMap<&String, BTreeSet<String>> = BTreeMap::new();
        for r in &self.rows {
            for (k, v) in &r.parameters {
                all.entry(k).or_default().insert(v.to_json_compact());
            }
        }
        let n = self.rows.len();
        all.into_iter()
            .filter(|(k, values)| {
                values.len() > 1
                    || self
                        .rows
                        .iter()
                        .filter(|r| r.parameters.contains_key(*k))
                        .count()
                        != n
            })
            .map(|(k, _)| k.clone())
            .collect()
    }

    /// Scalar metric names over every row, sorted.
    fn metric_names(&self) -> Vec<String> {
        let set: BTreeSet<&String> = self
            .rows
            .iter()
            .flat_map(|r| {
                r.summary
                    .metrics()
                    .iter()
                    .filter(|(_, v)| v.is_scalar())
                    .map(|(k, _)| k)
                    .chain(r.references.keys())
            })
            .collect();
        set.into_iter().cloned().collect()
    }

    /// Metrics with a published value in some row.
    fn referenced(&self) -> BTreeSet<String> {
        self.rows
            .iter()
            .flat_map(|r| r.references.keys().cloned())
            .collect()
    }

    /// The markdown table.
    pub fn markdown(&self) -> String {
        let params = self.varying_parameters();
        let metrics = self.metric_names();
        let referenced = self.referenced();
        let mut headers: Vec<String> = vec!["#".into(), "scenario".into(), "vehicle".into()];
        headers.extend(params.iter().cloned());
        headers.push("status".into());
        for m in &metrics {
            headers.push(m.clone());
            if referenced.contains(m) {
                headers.push(format!("{m} (published)"));
            }
        }
        let mut t = Table::new(&headers);
        t.align(0, Align::Right);
        for col in 3..headers.len() {
            if col != 3 + params.len() {
                t.align(col, Align::Right);
            }
        }
        for r in &self.rows {
            let mut cells = vec![
                r.index.to_string(),
                r.scenario.clone(),
                r.vehicle.clone().unwrap_or_default(),
            ];
            cells.extend(
                params
                    .iter()
                    .map(|p| r.parameters.get(p).map(param_cell).unwrap_or_default()),
            );
            cells.push(if r.status.is_ok() {
                "ok".into()
            } else {
                r.status.describe()
            });
            for m in &metrics {
                cells.push(match r.summary.get(m) {
                    Some(Value::Number(x)) => sig(*x, 4),
                    Some(v) => v.to_cell(),
                    None => String::new(),
                });
                if referenced.contains(m) {
                    cells.push(
                        r.references
                            .get(m)
                            .map(|v| sig(v.value, 4))
                            .unwrap_or_default(),
                    );
                }
            }
            t.row(&cells);
        }
        let (ok, partial, failed) = self.counts();
        let mut s = format!("# {}\n\n", self.name);
        if !self.shard.is_all() {
            s.push_str(&format!("Share {} of the batch.\n\n", self.shard));
        }
        s.push_str(&format!(
            "{} of {} runs: {ok} ok, {partial} partial, {failed} failed.\n\n",
            self.rows.len(),
            self.total_runs
        ));
        s.push_str(&t.render());
        let sources: BTreeSet<&str> = self
            .rows
            .iter()
            .flat_map(|r| r.references.values().map(|v| v.source.as_str()))
            .collect();
        if !sources.is_empty() {
            s.push_str(&format!(
                "\nPublished values: {}.\n",
                sources.into_iter().collect::<Vec<_>>().join("; ")
            ));
        }
        s
    }

    fn write_csv(&self, path: &Path) -> Result<(), OutputError> {
        let params: BTreeSet<String> = self
            .rows
            .iter()
            .flat_map(|r| r.parameters.keys().cloned())
            .collect();
        let metrics = self.metric_names();
        let mut cols = vec![
            Column::new("index", ""),
            Column::new("group", ""),
            Column::new("scenario", ""),
            Column::new("vehicle", ""),
        ];
        cols.extend(params.iter().map(|p| Column::new(p, "")));
        cols.push(Column::new("status", ""));
        cols.push(Column::new("reason", ""));
        let referenced = self.referenced();
        for m in &metrics {
            cols.push(Column::new(m, ""));
            if referenced.contains(m) {
                cols.push(Column::new(&format!("{m}_published"), ""));
            }
        }
        cols.push(Column::new("simulated_time_s", ""));
        cols.push(Column::new("steps", ""));
        cols.push(Column::new("residual_evaluations", ""));
        cols.push(Column::new("dir", ""));
        let mut w = CsvWriter::create(path, &cols)?;
        for r in &self.rows {
            let mut texts: Vec<String> = vec![
                r.index.to_string(),
                r.group.clone(),
                r.scenario.clone(),
                r.vehicle.clone().unwrap_or_default(),
            ];
            texts.extend(params.iter().map(|p| {
                r.parameters
                    .get(p)
                    .map(|v| match v {
                        Value::Object(_) => param_cell(v),
                        other => other.to_cell(),
                    })
                    .unwrap_or_default()
            }));
            texts.push(r.status.label().to_string());
            texts.push(
                r.status
                    .reason()
                    .map(|_| r.status.describe())
                    .unwrap_or_default(),
            );
            for m in &metrics {
                texts.push(r.summary.get(m).map(Value::to_cell).unwrap_or_default());
                if referenced.contains(m) {
                    texts.push(
                        r.references
                            .get(m)
                            .map(|v| Value::Number(v.value).to_cell())
                            .unwrap_or_default(),
                    );
                }
            }
            let solver = r.summary.solver();
            texts.push(
                solver
                    .map(|s| Value::Number(s.simulated_time_s).to_cell())
                    .unwrap_or_default(),
            );
            texts.push(solver.map(|s| s.steps.to_string()).unwrap_or_default());
            texts.push(
                solver
                    .map(|s| s.residual_evaluations.to_string())
                    .unwrap_or_default(),
            );
            texts.push(r.dir.clone());
            let cells: Vec<Cell<'_>> = texts.iter().map(|t| Cell::Text(t)).collect();
            w.write_cells(&cells)?;
        }
        w.finish()
    }

    /// Writes `<stem>.json`, `<stem>.csv` and `<stem>.md` into `dir`; returns their paths.
    pub fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, OutputError> {
        let stem = self.stem();
        let json = dir.join(format!("{stem}.json"));
        let csv = dir.join(format!("{stem}.csv"));
        let md = dir.join(format!("{stem}.md"));
        write_atomically(&json, self.to_value().to_json_pretty().as_bytes())?;
        let tmp_csv = dir.join(format!(".{stem}.csv.tmp"));
        self.write_csv(&tmp_csv)?;
        std::fs::rename(&tmp_csv, &csv).map_err(|e| OutputError::Io {
            path: csv.clone(),
            source: e,
        })?;
        write_atomically(&md, self.markdown().as_bytes())?;
        Ok(vec![json, csv, md])
    }
}

fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp"));
    std::fs::write(&tmp, bytes).map_err(|e| OutputError::Io {
        path: tmp.clone(),
        source: e,
    })?;
    std::fs::rename(&tmp, path).map_err(|e| OutputError::Io {
        path: path.to_path_buf(),
        source: e,
    })
}

/// The result of joining shard tables.
#[derive(Clone, Debug, PartialEq)]
pub struct Merged {
    /// The joined table (share `1/1`).
    pub table: BatchTable,
    /// Indices of runs no input table had.
    pub missing: Vec<usize>,
    /// Table files read.
    pub inputs: Vec<PathBuf>,
}

/// The table files in `dir`: `batch.json` and every `batch-shard-*.json`.
pub fn table_files(dir: &Path) -> Result<Vec<PathBuf>, InputError> {
    let entries = std::fs::read_dir(dir).map_err(|e| InputError::MissingFile {
        path: dir.to_path_buf(),
        referenced_from: None,
        field: "merge directory".into(),
        reason: e.to_string(),
    })?;
    let mut out: Vec<PathBuf> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            let n = p
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            n == "batch.json" || (n.starts_with("batch-shard-") && n.ends_with(".json"))
        })
        .collect();
    out.sort();
    if out.is_empty() {
        return Err(InputError::invalid(
            Some(dir.to_path_buf()),
            "merge directory",
            "holds no batch table (batch.json or batch-shard-I-of-N.json); give the --out directory of a batch",
        ));
    }
    Ok(out)
}

/// Joins the tables found in `dirs` (shards of one batch) into one table.
pub fn merge(dirs: &[PathBuf]) -> Result<Merged, InputError> {
    let mut inputs = Vec::new();
    for d in dirs {
        inputs.extend(table_files(d)?);
    }
    let mut tables = Vec::new();
    for p in &inputs {
        let t = BatchTable::read(p)
            .map_err(|e| InputError::invalid(Some(p.clone()), "batch table", e.to_string()))?;
        tables.push((p.clone(), t));
    }
    let (first_path, first) = &tables[0];
    let mut rows: BTreeMap<usize, BatchRow> = BTreeMap::new();
    for (p, t) in &tables {
        if t.batch_sha256 != first.batch_sha256 || t.total_runs != first.total_runs {
            return Err(InputError::invalid(
                Some(p.clone()),
                "batch_sha256",
                format!(
                    "comes from another batch file than {} (batch files differ); merge only shares of one batch",
                    first_path.display()
                ),
            ));
        }
        for r in &t.rows {
            if let Some(prev) = rows.get(&r.index)
                && prev.config_hash != r.config_hash
            {
                return Err(InputError::invalid(
                    Some(p.clone()),
                    format!("runs[{}]", r.index),
                    "run index holds another configuration than in another table",
                ));
            }
            rows.insert(r.index, r.clone());
        }
    }
    let missing = (0..first.total_runs)
        .filter(|i| !rows.contains_key(i))
        .collect();
    Ok(Merged {
        table: BatchTable {
            name: first.name.clone(),
            batch_sha256: first.batch_sha256.clone(),
            shard: Shard::ALL,
            total_runs: first.total_runs,
            rows: rows.into_values().collect(),
        },
        missing,
        inputs,
    })
}
