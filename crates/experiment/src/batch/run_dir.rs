//! One run's directory: written in a temporary directory, completed by `done.json` (config hash
//! and SHA-256 of every file), then renamed into place. A directory whose `done.json` matches
//! its files and configuration is complete and verified; anything else is run again.

use crate::error::RunError;
use crate::registry::Registry;
use crate::run::{OutputDir, ResolvedRun, sha256_hex};
use pneumetro_output::{OutputError, RunStatus, Summary, Value};
use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// Canonical configuration of the run.
pub const CONFIG_FILE: &str = "config.json";
/// Metrics returned by the scenario.
pub const SUMMARY_FILE: &str = "summary.json";
/// Run status record.
pub const STATUS_FILE: &str = "status.json";
/// Completion record, written last.
pub const DONE_FILE: &str = "done.json";

/// What a run ended with.
#[derive(Clone, Debug, PartialEq)]
pub struct RunRecord {
    /// Status.
    pub status: RunStatus,
    /// Summary (empty for a failure without partial results).
    pub summary: Summary,
    /// Wall time of the run, s (from `done.json`; not part of any summary).
    pub wall_s: f64,
    /// Whether the scenario refused its input ([`RunError::Input`]); only known for a run
    /// executed now, `false` when read back.
    pub bad_input: bool,
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |e| OutputError::Io {
        path: path.to_path_buf(),
        source: e,
    }
}

/// Every file under `dir`, as `/`-separated relative paths, sorted.
fn files_under(dir: &Path) -> Result<Vec<String>, OutputError> {
    let mut out = Vec::new();
    let mut stack = vec![(dir.to_path_buf(), String::new())];
    while let Some((d, prefix)) = stack.pop() {
        for entry in std::fs::read_dir(&d).map_err(io(&d))? {
            let entry = entry.map_err(io(&d))?;
            let name = entry.file_name().to_string_lossy().into_owned();
            let rel = if prefix.is_empty() {
                name
            } else {
                format!("{prefix}/{name}")
            };
            let ft = entry.file_type().map_err(io(&d))?;
            if ft.is_dir() {
                stack.push((entry.path(), rel));
            } else {
                out.push(rel);
            }
        }
    }
    out.sort();
    Ok(out)
}

fn file_digest(path: &Path) -> Result<String, OutputError> {
    Ok(sha256_hex(&std::fs::read(path).map_err(io(path))?))
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// Prefix of the temporary directories of the run whose final directory is `name`.
pub fn temp_prefix(name: &str) -> String {
    format!(".tmp-{name}-")
}

/// Runs `run` with the scenario the registry holds under its name and leaves its complete
/// directory at `final_dir` (replacing what was there).
pub fn execute_into(
    registry: &Registry,
    run: &ResolvedRun,
    final_dir: &Path,
) -> Result<RunRecord, OutputError> {
    execute_with(
        run,
        final_dir,
        &|run, out| match registry.get(&run.scenario) {
            Some(s) => s.run(run, out),
            None => Err(RunError::NotAvailable(format!(
                "scenario `{}` is not registered in this build",
                run.scenario
            ))),
        },
    )
}

/// How a run fills its directory: the scenario's files and its summary.
pub type RunBody<'a> = dyn Fn(&ResolvedRun, &OutputDir) -> Result<Summary, RunError> + Sync + 'a;

/// Runs `body` for `run` in a temporary directory — `config.json` first, then the body's
/// files, `summary.json`, `status.json` and `done.json` — and renames it to `final_dir`
/// (replacing what was there). A panic of the body is recorded as a failure.
pub fn execute_with(
    run: &ResolvedRun,
    final_dir: &Path,
    body: &RunBody<'_>,
) -> Result<RunRecord, OutputError> {
    let parent = final_dir.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(io(parent))?;
    let name = final_dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".into());
    let temp = parent.join(format!(
        "{}{}-{}",
        temp_prefix(&name),
        std::process::id(),
        TEMP_COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    if temp.exists() {
        std::fs::remove_dir_all(&temp).map_err(io(&temp))?;
    }
    std::fs::create_dir_all(&temp).map_err(io(&temp))?;
    let start = Instant::now();
    let record = execute_in(body, run, &temp, start);
    let record = match record {
        Ok(r) => r,
        Err(e) => {
            let _ = std::fs::remove_dir_all(&temp);
            return Err(e);
        }
    };
    if final_dir.exists() {
        std::fs::remove_dir_all(final_dir).map_err(io(final_dir))?;
    }
    std::fs::rename(&temp, final_dir).map_err(io(final_dir))?;
    Ok(record)
}

fn execute_in(
    body: &RunBody<'_>,
    run: &ResolvedRun,
    dir: &Path,
    start: Instant,
) -> Result<RunRecord, OutputError> {
    run.config_value().write_file(&dir.join(CONFIG_FILE))?;
    let out = OutputDir::new(dir);
    let result = match catch_unwind(AssertUnwindSafe(|| body(run, &out))) {
        Ok(r) => r,
        Err(payload) => Err(RunError::failed(format!(
            "the scenario panicked: {}",
            panic_message(payload.as_ref())
        ))),
    };
    let bad_input = matches!(result, Err(RunError::Input(_)));
    let (status, summary) = match result {
        Ok(summary) => (RunStatus::Ok, summary),
        Err(e) => {
            let status = e.status();
            let summary = match e {
                RunError::Failed {
                    partial_summary: Some(s),
                    ..
                } => *s,
                _ => Summary::new(),
            };
            (status, summary)
        }
    };
    summary.write(&dir.join(SUMMARY_FILE))?;
    status.write(&dir.join(STATUS_FILE))?;
    let wall_s = start.elapsed().as_secs_f64();
    let mut files = BTreeMap::new();
    for rel in files_under(dir)? {
        if rel != DONE_FILE {
            files.insert(rel.clone(), Value::from(file_digest(&dir.join(&rel))?));
        }
    }
    let mut done = BTreeMap::new();
    done.insert("config_hash".into(), Value::from(run.config_hash()));
    done.insert("status".into(), Value::from(status.label()));
    done.insert("files".into(), Value::Object(files));
    done.insert(
        "pneumetro_version".into(),
        Value::from(env!("CARGO_PKG_VERSION")),
    );
    done.insert("wall_time_s".into(), Value::Number(wall_s));
    Value::Object(done).write_file(&dir.join(DONE_FILE))?;
    Ok(RunRecord {
        status,
        summary,
        wall_s,
        bad_input,
    })
}

/// Checks that `dir` holds the complete result of `run`: `done.json` names the run's config
/// hash, every file it lists has its recorded digest, no file was added, and `config.json` is
/// the run's configuration. Returns what the run ended with, or why the directory is not
/// complete.
pub fn verify(dir: &Path, run: &ResolvedRun) -> Result<RunRecord, String> {
    let done_path = dir.join(DONE_FILE);
    let done = Value::read_file(&done_path).map_err(|e| e.to_string())?;
    let done = done.as_object().ok_or("done.json is not an object")?;
    if done.get("config_hash").and_then(Value::as_str) != Some(run.config_hash()) {
        return Err("done.json belongs to another configuration".into());
    }
    let listed = done
        .get("files")
        .and_then(Value::as_object)
        .ok_or("done.json lists no files")?;
    let present = files_under(dir).map_err(|e| e.to_string())?;
    let present: Vec<&String> = present.iter().filter(|f| *f != DONE_FILE).collect();
    if present.len() != listed.len() || present.iter().any(|f| !listed.contains_key(*f)) {
        return Err("the files differ from those listed in done.json".into());
    }
    for (rel, digest) in listed {
        let actual = file_digest(&dir.join(rel)).map_err(|e| e.to_string())?;
        if Some(actual.as_str()) != digest.as_str() {
            return Err(format!("{rel} changed since the run"));
        }
    }
    let config = std::fs::read_to_string(dir.join(CONFIG_FILE)).map_err(|e| e.to_string())?;
    if config != run.config_value().to_json_pretty() {
        return Err("config.json differs from the run's configuration".into());
    }
    let status = RunStatus::read(&dir.join(STATUS_FILE)).map_err(|e| e.to_string())?;
    let summary = Summary::read(&dir.join(SUMMARY_FILE)).map_err(|e| e.to_string())?;
    let wall_s = done
        .get("wall_time_s")
        .and_then(Value::as_f64)
        .unwrap_or(0.0);
    Ok(RunRecord {
        status,
        summary,
        wall_s,
        bad_input: false,
    })
}

/// Removes the temporary directories left in `runs_dir` by interrupted attempts at the runs
/// named in `names` (temporary directories of other runs, e.g. of another share writing to the
/// same directory, are left alone). One scan of the directory.
pub fn remove_stale_temps(runs_dir: &Path, names: &std::collections::BTreeSet<String>) {
    let Ok(entries) = std::fs::read_dir(runs_dir) else {
        return;
    };
    for e in entries.flatten() {
        let file_name = e.file_name().to_string_lossy().into_owned();
        // `.tmp-<name>-<pid>-<counter>`
        let Some(rest) = file_name.strip_prefix(".tmp-") else {
            continue;
        };
        let mut parts = rest.rsplitn(3, '-');
        let (_counter, _pid, name) = (parts.next(), parts.next(), parts.next());
        if name.is_some_and(|n| names.contains(n)) {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}

/// The final directory of `run` under `runs_dir`.
pub fn run_dir(runs_dir: &Path, run: &ResolvedRun) -> PathBuf {
    runs_dir.join(run.dir_name())
}
