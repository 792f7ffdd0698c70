//! The `pneumetro` binary: exit codes, bad-input messages, help texts, and the commands that
//! run with the synthetic scenario.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};

static COUNTER: AtomicUsize = AtomicUsize::new(0);

fn scratch(name: &str) -> PathBuf {
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let dir = std::env::temp_dir()
        .join("pneumetro-cli-tests")
        .join(format!("{}-{n}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn pneumetro(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pneumetro"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

fn code(o: &Output) -> i32 {
    o.status.code().unwrap_or(-1)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Runs `pneumetro batch FILE` on a batch file with `text`; expects exit code 2 and returns
/// stderr.
fn bad_batch(text: &str) -> String {
    let dir = scratch("bad");
    std::fs::write(dir.join("study.toml"), text).unwrap();
    let o = pneumetro(&dir, &["batch", "study.toml", "--out", "out"]);
    assert_eq!(code(&o), 2, "stderr: {}", stderr(&o));
    assert!(
        !dir.join("out").exists(),
        "bad input must not start a batch"
    );
    stderr(&o)
}

#[test]
fn malformed_toml_gives_file_line_and_column() {
    let e = bad_batch("[[group]]\nscenarios = [\"synthetic\"\nset = { t_end_s = 1 }\n");
    assert!(e.contains("study.toml:3:1:"), "{e}");
}

#[test]
fn a_type_error_names_file_line_and_field() {
    let e = bad_batch("[[group]]\nscenarios = [\"synthetic\"]\n[group.sweep]\nmasses = 4\n");
    assert!(e.contains("study.toml:4:10:"), "{e}");
    assert!(e.contains("`group[0].sweep.masses`"), "{e}");
}

#[test]
fn an_unknown_field_is_an_error() {
    let e = bad_batch("[[group]]\nscenarios = [\"synthetic\"]\nsweeps = { masses = [1] }\n");
    assert!(e.contains("study.toml:3:1:"), "{e}");
    assert!(e.contains("unknown field `sweeps`"), "{e}");
    let e = bad_batch("title = \"x\"\n[[group]]\nscenarios = [\"synthetic\"]\n");
    assert!(e.contains("unknown field `title`"), "{e}");
}

#[test]
fn an_impossible_value_names_the_field_and_its_range() {
    let e = bad_batch(
        "[[group]]\nscenarios = [\"synthetic\"]\n[group.sweep]\nspeed_m_per_s = [10, -5]\n",
    );
    assert!(
        e.contains("group[0].sweep.speed_m_per_s[1] (line 4, column 22)"),
        "{e}"
    );
    assert!(e.contains("allowed: 0 ≤ speed_m_per_s ≤ 100 m/s"), "{e}");
    let e = bad_batch("[[group]]\nscenarios = [\"synthetic\"]\n[group.sweep]\nmasses = [0, 2]\n");
    assert!(e.contains("group[0].sweep.masses[0]"), "{e}");
    assert!(e.contains("a whole number 1 ≤ masses ≤ 10000"), "{e}");
}

#[test]
fn a_missing_referenced_file_names_the_path() {
    let e = bad_batch(
        "[[group]]\nscenarios = [\"synthetic\"]\nvehicles = [\"cars/missing_car.toml\"]\n",
    );
    assert!(e.contains("cars/missing_car.toml"), "{e}");
    assert!(e.contains("group[0].vehicles[0]"), "{e}");
    let dir = scratch("missing-batch");
    let o = pneumetro(&dir, &["batch", "no_such_batch.toml"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("no_such_batch.toml"), "{}", stderr(&o));
    let o = pneumetro(
        &dir,
        &["run", "synthetic", "--vehicle", "no_car.toml", "--out", "o"],
    );
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("no_car.toml"), "{}", stderr(&o));
}

#[test]
fn usage_errors_exit_with_2() {
    let dir = scratch("usage");
    for args in [
        vec![],
        vec!["frobnicate"],
        vec!["run", "--bogus"],
        vec!["--jobs", "0", "batch", "x.toml"],
        vec!["batch", "x.toml", "--shard", "5/4"],
        vec!["run", "synthetic", "--out", "o", "--set", "masses"],
        vec!["run", "synthetic", "--out", "o", "--speed-m-per-s", "-3"],
        vec!["run", "warp_drive", "--out", "o"],
    ] {
        let o = pneumetro(&dir, &args);
        assert_eq!(code(&o), 2, "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn every_subcommand_explains_inputs_outputs_and_units() {
    let dir = scratch("help");
    let o = pneumetro(&dir, &["--help"]);
    assert_eq!(code(&o), 0);
    assert!(stdout(&o).contains("Exit codes:"), "{}", stdout(&o));
    for (cmd, needles) in [
        ("run", vec!["Inputs:", "Outputs", "summary.json", "SI unit"]),
        (
            "batch",
            vec!["[group.sweep]", "Outputs", "--shard", "resumes"],
        ),
        ("merge", vec!["Inputs:", "Outputs", "batch.md"]),
        (
            "rig",
            vec!["--amplitude-m", ", m", "W/K", "Hz", "dynamic_stiffness.csv"],
        ),
        ("modes", vec!["Input:", "Output:", "Hz", "damping ratio"]),
        ("identify", vec!["Input:", "Outputs", "diagnosis.json"]),
        ("synth", vec!["Inputs:", "Outputs", "--seed"]),
        (
            "perf",
            vec!["real-time factor", "residual evaluations", "speed-up"],
        ),
    ] {
        let o = pneumetro(&dir, &[cmd, "--help"]);
        assert_eq!(code(&o), 0, "{cmd}");
        let text = stdout(&o);
        for n in needles {
            assert!(text.contains(n), "`{cmd} --help` lacks `{n}`:\n{text}");
        }
    }
}

#[test]
fn batch_without_a_file_plans_the_default_study() {
    // run from elsewhere than the repository root: the study is found in the source tree
    let dir = scratch("default-study");
    let o = pneumetro(&dir, &["batch", "--dry-run"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let text = stdout(&o);
    for scenario in ["loading-", "dqq-", "leak-", "curve-", "comfort-"] {
        assert!(text.contains(scenario), "no {scenario} run in:\n{text}");
    }
    assert_eq!(text.lines().count(), 45, "{text}");
}

#[test]
fn compare_is_a_scenario_that_checks_its_parameters() {
    // `run compare` runs the morphology batch (see crates/experiment/tests/compare.rs for a
    // quick run); a bad value is refused before any run starts
    let dir = scratch("compare");
    let args = ["run", "compare", "--set", "jobs=-1", "--out", "o"];
    let o = pneumetro(&dir, &args);
    assert_eq!(code(&o), 2, "{args:?}");
    let e = stderr(&o);
    assert!(e.contains("jobs"), "{args:?} must name the parameter: {e}");
    assert!(!dir.join("o").exists());
}

#[test]
fn dqq_solver_settings_are_checked_against_their_range() {
    // the standing car's tolerance and regularisation are scenario parameters; a value outside
    // the range is refused with the field and the range named, before any run starts
    let dir = scratch("dqq_settings");
    let car = concat!(env!("CARGO_MANIFEST_DIR"), "/vehicles/metro_reference.toml");
    for (set, range) in [
        (
            "orifice_dp_small_pa=-1",
            "0 ≤ orifice_dp_small_pa ≤ 10000 Pa",
        ),
        ("atol_mechanics_m=0.1", "atol_mechanics_m ≤ 0.001 m"),
    ] {
        let args = ["run", "dqq", "--vehicle", car, "--set", set, "--out", "o"];
        let o = pneumetro(&dir, &args);
        assert_eq!(code(&o), 2, "{args:?}");
        let e = stderr(&o);
        assert!(
            e.contains(range),
            "{args:?} must name the field and range: {e}"
        );
        assert!(!dir.join("o").exists());
    }
}

#[test]
fn modes_of_the_reference_car_and_of_a_missing_file() {
    let dir = scratch("modes");
    let car = concat!(env!("CARGO_MANIFEST_DIR"), "/vehicles/metro_reference.toml");
    let o = pneumetro(&dir, &["modes", car, "--out", "m"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let text = stdout(&o);
    // empty car: each bellows carries a quarter of 17 t on A_e = 0.134 m² (Tables 4.1, 4.2)
    assert!(text.contains("3.1103 bar gauge"), "{text}");
    for dof in ["carbody.z", "carbody.rx", "carbody.ry", "bogie_front.z"] {
        assert!(text.contains(dof), "no mode dominated by {dof}:\n{text}");
    }
    assert!(dir.join("m/modes.json").exists() && dir.join("m/modes.md").exists());
    let o = pneumetro(&dir, &["modes", "car.toml"]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("car.toml"));
}

#[test]
fn loading_scenario_writes_its_files_and_accounts_for_the_air() {
    let dir = scratch("loading");
    let car = concat!(env!("CARGO_MANIFEST_DIR"), "/vehicles/metro_reference.toml");
    let o = pneumetro(
        &dir,
        &[
            "run",
            "loading",
            "--vehicle",
            car,
            "--out",
            "l",
            "--set",
            "t_end_s=40",
            "--heat-transfer-w-per-k",
            "10",
        ],
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    for f in [
        "summary.json",
        "log.mcap",
        "time_history.csv",
        "bellows_displacement.svg",
    ] {
        assert!(dir.join("l").join(f).exists(), "{f}");
    }
    let summary = std::fs::read_to_string(dir.join("l/summary.json")).unwrap();
    for key in [
        "air_injected_kg",
        "bellows_displacement_min_m",
        "air_balance_error_kg",
    ] {
        assert!(summary.contains(key), "{key}: {summary}");
    }
}

#[test]
fn run_writes_a_complete_directory_and_fails_with_1() {
    let dir = scratch("run");
    let o = pneumetro(
        &dir,
        &["run", "synthetic", "--out", "ok", "--set", "t_end_s=1"],
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stdout(&o).contains("ok: ok"), "{}", stdout(&o));
    for f in [
        "summary.json",
        "status.json",
        "config.json",
        "done.json",
        "log.mcap",
        "time_history.csv",
        "displacement.svg",
    ] {
        assert!(dir.join("ok").join(f).exists(), "missing {f}");
    }
    // Running again into the same directory replaces it.
    let o = pneumetro(
        &dir,
        &["run", "synthetic", "--out", "ok", "--set", "t_end_s=1"],
    );
    assert_eq!(code(&o), 0);
    let o = pneumetro(
        &dir,
        &[
            "run",
            "synthetic",
            "--out",
            "bad",
            "--set",
            "t_end_s=1",
            "--set",
            "fail_at_s=0.3",
        ],
    );
    assert_eq!(code(&o), 1);
    let status = std::fs::read_to_string(dir.join("bad/status.json")).unwrap();
    assert!(status.contains("\"time_reached_s\": 0.3"), "{status}");
    assert!(dir.join("bad/log.mcap").exists());
    // A directory that is not a run is never overwritten.
    std::fs::create_dir_all(dir.join("precious")).unwrap();
    std::fs::write(dir.join("precious/thesis.tex"), "x").unwrap();
    let o = pneumetro(&dir, &["run", "synthetic", "--out", "precious"]);
    assert_eq!(code(&o), 2);
    assert!(dir.join("precious/thesis.tex").exists());
}

const BATCH: &str = r#"
name = "chains"
[[group]]
scenarios = ["synthetic"]
set = { t_end_s = 1, log_interval_s = 0.05 }
[group.sweep]
masses = [1, 2, 5]
damping_ratio = [0, 0.1]
"#;

#[test]
fn batch_resumes_shards_merge_and_is_independent_of_jobs() {
    let dir = scratch("batch");
    std::fs::write(dir.join("chains.toml"), BATCH).unwrap();
    let o = pneumetro(
        &dir,
        &["--jobs", "1", "batch", "chains.toml", "--out", "j1"],
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    // Not a terminal: one plain line per run on stderr.
    assert_eq!(
        stderr(&o)
            .lines()
            .filter(|l| l.contains("-> runs/"))
            .count(),
        6,
        "{}",
        stderr(&o)
    );
    let o = pneumetro(
        &dir,
        &[
            "--jobs",
            "2",
            "--quiet",
            "batch",
            "chains.toml",
            "--out",
            "j2",
        ],
    );
    assert_eq!(code(&o), 0);
    assert_eq!(stderr(&o), "");
    for f in ["batch.json", "batch.csv", "batch.md"] {
        let a = std::fs::read(dir.join("j1").join(f)).unwrap();
        let b = std::fs::read(dir.join("j2").join(f)).unwrap();
        assert!(a == b, "{f} differs between --jobs 1 and --jobs 2");
    }
    let o = pneumetro(&dir, &["batch", "chains.toml", "--out", "j1"]);
    assert!(
        stdout(&o).contains("(0 run now, 6 already complete)"),
        "{}",
        stdout(&o)
    );

    for i in 1..=2 {
        let shard = format!("{i}/2");
        let o = pneumetro(
            &dir,
            &[
                "-q",
                "batch",
                "chains.toml",
                "--out",
                "shared",
                "--shard",
                &shard,
            ],
        );
        assert_eq!(code(&o), 0, "{}", stderr(&o));
    }
    let o = pneumetro(&dir, &["merge", "shared", "--out", "merged"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert_eq!(
        std::fs::read(dir.join("merged/batch.json")).unwrap(),
        std::fs::read(dir.join("j1/batch.json")).unwrap()
    );
    // Half the shards: the merge lists what is missing and exits with 1.
    let o = pneumetro(
        &dir,
        &[
            "-q",
            "batch",
            "chains.toml",
            "--out",
            "half",
            "--shard",
            "1/3",
        ],
    );
    assert_eq!(code(&o), 0);
    let o = pneumetro(&dir, &["merge", "half", "--out", "merged-half"]);
    assert_eq!(code(&o), 1);
    assert!(stderr(&o).contains("indices 1, 2, 4, 5"), "{}", stderr(&o));
}

#[test]
fn a_failed_run_is_in_the_table_and_the_batch_goes_on() {
    let dir = scratch("batch-fail");
    std::fs::write(
        dir.join("b.toml"),
        "[[group]]\nscenarios = [\"synthetic\"]\nset = { t_end_s = 1 }\n[group.sweep]\nfail_at_s = [0.2, 5]\nmasses = [1, 2]\n",
    )
    .unwrap();
    let o = pneumetro(&dir, &["-q", "batch", "b.toml", "--out", "out"]);
    assert_eq!(code(&o), 1);
    let md = std::fs::read_to_string(dir.join("out/batch.md")).unwrap();
    assert!(
        md.contains("4 of 4 runs: 2 ok, 0 partial, 2 failed."),
        "{md}"
    );
    assert!(md.contains("failed at t = 0.2 s"), "{md}");
}

#[test]
fn perf_prints_the_benchmark_table_and_the_speedup() {
    let dir = scratch("perf");
    let o = pneumetro(&dir, &["--jobs", "2", "perf", "--runs", "2"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.contains("| scenario ")
            && text.contains("real-time factor")
            && text.contains("residual evaluations"),
        "{text}"
    );
    assert!(
        text.contains("| 200000 |") && text.contains(" 800000 |"),
        "{text}"
    );
    assert!(text.contains("batch speed-up, 2 runs"), "{text}");
    let o = pneumetro(&dir, &["perf", "--filter", "nothing-matches"]);
    assert_eq!(code(&o), 2);
}

#[test]
fn identify_of_a_missing_dataset_is_bad_input_naming_the_file() {
    let dir = scratch("identify-missing");
    let o = pneumetro(&dir, &["identify", "no_such_dataset", "--out", "o"]);
    assert_eq!(code(&o), 2);
    let e = stderr(&o);
    assert!(
        e.contains("no_such_dataset") && e.contains("dataset.toml"),
        "{e}"
    );
    assert!(!dir.join("o").exists());
}

#[test]
fn synth_of_an_unknown_effect_is_bad_input_listing_the_effects() {
    let dir = scratch("synth-unknown");
    let o = pneumetro(
        &dir,
        &["synth", "--effect", "magic", "--seed", "1", "--out", "o"],
    );
    assert_eq!(code(&o), 2);
    let e = stderr(&o);
    assert!(e.contains("magic") && e.contains("rubber_friction"), "{e}");
    assert!(!dir.join("o").exists());
}
