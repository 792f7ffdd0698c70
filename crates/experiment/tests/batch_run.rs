//! Running batches: failures recorded and the batch going on, resume of complete runs,
//! atomic run directories, shards and merge, and determinism across thread counts.

mod common;

use pneumetro_experiment::batch::{
    BatchOptions, ProgressMode, RUNS_DIR, Shard, load_batch, merge, run_batch,
};
use std::path::{Path, PathBuf};

const BATCH: &str = r#"
name = "squares"
[[group]]
scenarios = ["square"]
[group.sweep]
x = [1, 2, 13, 4, 666, 6, 7]
"#;

fn options(jobs: usize) -> BatchOptions {
    BatchOptions {
        jobs,
        progress: ProgressMode::Quiet,
        ..BatchOptions::default()
    }
}

fn setup(name: &str, text: &str) -> (PathBuf, pneumetro_experiment::batch::BatchPlan) {
    let dir = common::scratch(name);
    let path = common::write(&dir, "batch.toml", text);
    let plan = load_batch(&path, &common::registry()).unwrap();
    (dir, plan)
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn failures_are_recorded_and_the_batch_goes_on() {
    let (dir, plan) = setup("failures", BATCH);
    let out = dir.join("out");
    let r = common::registry();
    let o = run_batch(&r, &plan, &out, &options(2)).unwrap();
    assert_eq!(o.ran, 7);
    assert_eq!(o.table.counts(), (5, 0, 2));
    let failed = &o.table.rows[2];
    assert_eq!(
        failed.status.describe(),
        "failed at t = 1.25 s: Newton did not converge (smallest step 1e-12 s; largest errors: bellows_fl.p_pa)"
    );
    let panicked = &o.table.rows[4];
    assert!(
        panicked
            .status
            .describe()
            .contains("panicked: scenario bug for x = 666"),
        "{}",
        panicked.status.describe()
    );
    assert_eq!(o.table.rows[6].summary.number("x_squared"), Some(49.0));
    // Every run has its directory with status and summary; no temporary directory is left.
    let names: Vec<String> = std::fs::read_dir(out.join(RUNS_DIR))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 7);
    assert!(names.iter().all(|n| !n.starts_with('.')), "{names:?}");
    let md = read(&out.join("batch.md"));
    assert!(
        md.contains("7 of 7 runs: 5 ok, 0 partial, 2 failed."),
        "{md}"
    );
    assert!(md.contains("Newton did not converge"), "{md}");
    let status = read(&out.join(&failed.dir).join("status.json"));
    assert!(status.contains("\"time_reached_s\": 1.25"), "{status}");
}

#[test]
fn a_second_run_skips_verified_runs_and_redoes_changed_ones() {
    let (dir, plan) = setup("resume", BATCH);
    let out = dir.join("out");
    let r = common::registry();
    let first = run_batch(&r, &plan, &out, &options(2)).unwrap();
    let table_before = read(&out.join("batch.json"));
    let second = run_batch(&r, &plan, &out, &options(2)).unwrap();
    assert_eq!((second.ran, second.skipped), (0, 7));
    assert_eq!(read(&out.join("batch.json")), table_before);
    assert_eq!(first.table, second.table);

    // A changed output, a missing done.json and a left-over temporary directory: those two
    // runs run again, the temporary directory goes.
    let d0 = out.join(&first.table.rows[0].dir);
    std::fs::write(d0.join("note.txt"), "edited\n").unwrap();
    let d1 = out.join(&first.table.rows[1].dir);
    std::fs::remove_file(d1.join("done.json")).unwrap();
    let stale = out
        .join(RUNS_DIR)
        .join(format!(".tmp-{}-99999-0", plan.runs[3].dir_name()));
    std::fs::create_dir_all(&stale).unwrap();
    let third = run_batch(&r, &plan, &out, &options(1)).unwrap();
    assert_eq!((third.ran, third.skipped), (2, 5));
    assert!(!stale.exists());
    assert_eq!(read(&d0.join("note.txt")), "x = 1\n");
    assert_eq!(read(&out.join("batch.json")), table_before);

    // Failed runs are kept unless asked to retry them.
    let retry = BatchOptions {
        retry_failed: true,
        ..options(2)
    };
    let fourth = run_batch(&r, &plan, &out, &retry).unwrap();
    assert_eq!((fourth.ran, fourth.skipped), (2, 5));
}

const SYNTHETIC: &str = r#"
name = "chains"
[[group]]
scenarios = ["synthetic"]
set = { t_end_s = 2, log_interval_s = 0.05 }
[group.sweep]
masses = [1, 3, 8]
damping_ratio = [0, 0.05]

[[group]]
name = "failing"
scenarios = ["synthetic"]
set = { t_end_s = 2, fail_at_s = 0.5 }
"#;

fn files_of(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let rel = p.strip_prefix(dir).unwrap().to_string_lossy().into_owned();
                out.push((rel, std::fs::read(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn one_and_two_jobs_give_byte_identical_summaries() {
    let (dir, plan) = setup("determinism", SYNTHETIC);
    let r = common::registry();
    let a = dir.join("jobs1");
    let b = dir.join("jobs2");
    run_batch(&r, &plan, &a, &options(1)).unwrap();
    run_batch(&r, &plan, &b, &options(2)).unwrap();
    let fa = files_of(&a);
    let fb = files_of(&b);
    assert_eq!(fa.len(), fb.len());
    let mut compared = 0;
    for ((na, ca), (nb, cb)) in fa.iter().zip(&fb) {
        assert_eq!(na, nb);
        // done.json holds the wall time; every other file (summaries, status, tables, CSV,
        // SVG, MCAP) must be identical.
        if !na.ends_with("done.json") {
            assert!(ca == cb, "{na} differs between --jobs 1 and --jobs 2");
            compared += 1;
        }
    }
    // 7 runs × (config, summary, status, log, csv, 2 svg) minus the failing run's plots,
    // plus the three table files.
    assert!(compared >= 7 * 5 + 3, "{compared}");
}

#[test]
fn shards_partition_the_batch_and_merge_back() {
    let (dir, plan) = setup("shards", BATCH);
    let r = common::registry();
    let whole = run_batch(&r, &plan, &dir.join("whole"), &options(2)).unwrap();
    let mut dirs = Vec::new();
    let mut covered = 0;
    for i in 1..=3 {
        let d = dir.join(format!("shard{i}"));
        let o = run_batch(
            &r,
            &plan,
            &d,
            &BatchOptions {
                shard: Shard { index: i, count: 3 },
                ..options(1)
            },
        )
        .unwrap();
        covered += o.table.rows.len();
        assert!(d.join(format!("batch-shard-{i}-of-3.json")).exists());
        dirs.push(d);
    }
    assert_eq!(covered, 7);
    let merged = merge(&dirs).unwrap();
    assert!(merged.missing.is_empty());
    assert_eq!(merged.table, whole.table);
    assert_eq!(merged.table.markdown(), whole.table.markdown());

    let partial = merge(&dirs[..2]).unwrap();
    assert_eq!(partial.missing, vec![2, 5]);

    // Tables of another batch are refused.
    let (other_dir, other_plan) = setup(
        "shards-other",
        "[[group]]\nscenarios = [\"square\"]\nset = { x = 1 }\n",
    );
    run_batch(&r, &other_plan, &other_dir.join("o"), &options(1)).unwrap();
    let e = merge(&[dirs[0].clone(), other_dir.join("o")]).unwrap_err();
    assert!(e.to_string().contains("another batch file"), "{e}");
}

#[test]
fn published_values_stand_beside_the_computed_ones() {
    let text = r#"
name = "with references"
[[group]]
scenarios = ["square"]
[group.sweep]
x = [1, 2, 3]

[[reference]]
source = "a table of squares, p. 1"
scenario = "square"
when = { x = 2 }
values = { x_squared = 4.0 }

[[reference]]
source = "a table of squares, p. 2"
when = { x = 3.0 }
values = { x_squared = 9.5 }
"#;
    let (dir, plan) = setup("references", text);
    assert_eq!(plan.references.len(), 2);
    let out = dir.join("out");
    let o = run_batch(&common::registry(), &plan, &out, &options(1)).unwrap();
    assert_eq!(o.table.rows[1].references["x_squared"].value, 4.0);
    assert!(o.table.rows[0].references.is_empty());
    let md = read(&out.join("batch.md"));
    assert!(md.contains("| x_squared (published) |"), "{md}");
    assert!(md.contains("|         4 |                     4 |"), "{md}");
    assert!(md.contains("|         9 |                   9.5 |"), "{md}");
    assert!(
        md.contains("Published values: a table of squares, p. 1; a table of squares, p. 2."),
        "{md}"
    );
    let csv = read(&out.join("batch.csv"));
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .contains("x_squared,x_squared_published"),
        "{csv}"
    );
    // The references survive the JSON table (merge reads it).
    let merged = merge(&[out]).unwrap();
    assert_eq!(merged.table, o.table);

    // A reference that matches nothing is a mistake in the batch file.
    let bad = text.replace("when = { x = 2 }", "when = { x = 20 }");
    let dir = common::scratch("references-bad");
    let path = common::write(&dir, "b.toml", &bad);
    let e = load_batch(&path, &common::registry())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("reference[0] (line 11, column 14): matches no run"),
        "{e}"
    );
}
