//! The library facade: an experiment run through the API writes what `pneumetro run` writes,
//! under the same configuration hash; parameters set by name are checked against their
//! declared ranges; runs by name refuse bad input.

use pneumetro::experiments::{Dqq, DqqParams, Loading, LoadingParams, ValveSet};
use pneumetro::{Experiment, Parameters, RawValue, Vehicle};
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir()
        .join("pneumetro-library-tests")
        .join(format!("{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn reference_car() -> Vehicle {
    Vehicle::load(root().join("vehicles/metro_reference.toml")).unwrap()
}

fn json(path: &Path) -> pneumetro::crates::output::Value {
    pneumetro::crates::output::Value::read_file(path).unwrap()
}

/// A short twist test without valves: the lift from 1 s to 2 s, run to 3 s.
fn short_twist() -> DqqParams {
    let mut p = DqqParams {
        valves: ValveSet::None,
        ..Default::default()
    };
    p.set("t_end_s", 3.0).unwrap();
    p.set("rig_start_s", 1.0).unwrap();
    p.set("rig_end_s", 2.0).unwrap();
    p
}

#[test]
fn an_api_run_writes_what_the_command_line_writes() {
    let dir = scratch("api-vs-cli");
    let car = reference_car();
    let api = dir.join("api");
    let record = Dqq.write_to(&car, &short_twist(), &api).unwrap();
    assert!(record.status.is_ok(), "{}", record.status.describe());
    let cli = dir.join("cli");
    let vehicle = root().join("vehicles/metro_reference.toml");
    let out = Command::new(env!("CARGO_BIN_EXE_pneumetro"))
        .args(["run", "dqq", "--vehicle"])
        .arg(&vehicle)
        .args(["--set", "valves=none", "--set", "t_end_s=3"])
        .args(["--set", "rig_start_s=1", "--set", "rig_end_s=2", "--out"])
        .arg(&cli)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let hash = |d: &Path| json(&d.join("done.json")).as_object().unwrap()["config_hash"].clone();
    assert_eq!(
        hash(&api),
        hash(&cli),
        "the same run has the same configuration hash"
    );
    for file in ["config.json", "time_history.csv"] {
        assert_eq!(
            std::fs::read(api.join(file)).unwrap(),
            std::fs::read(cli.join(file)).unwrap(),
            "{file} differs"
        );
    }
    let (a, c) = (
        json(&api.join("summary.json")),
        json(&cli.join("summary.json")),
    );
    let metrics = |v: &pneumetro::crates::output::Value| {
        let mut m = v.as_object().unwrap()["metrics"]
            .as_object()
            .unwrap()
            .clone();
        m.remove("real_time_factor"); // wall time
        m
    };
    assert_eq!(metrics(&a), metrics(&c));
    for file in ["dqq.svg", "lever.svg", "log.mcap", "status.json"] {
        assert!(api.join(file).is_file(), "{file} missing");
    }
}

#[test]
fn an_in_memory_run_records_what_the_time_history_holds() {
    let dir = scratch("memory-vs-file");
    let car = reference_car();
    let params = short_twist();
    let run = Dqq.run(&car, &params).unwrap();
    Dqq.write_to(&car, &params, &dir).unwrap();
    let csv = std::fs::read_to_string(dir.join("time_history.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header
        .iter()
        .position(|h| h.starts_with("wheelset_front_1.right.q_n"))
        .expect("a wheel-load column");
    let from_file: Vec<f64> = lines
        .map(|l| l.split(',').nth(col).unwrap().parse().unwrap())
        .collect();
    let in_memory = run.channel("wheelset_front_1.right.q_n").unwrap();
    assert_eq!(from_file.len(), in_memory.len());
    for (f, m) in from_file.iter().zip(&in_memory) {
        assert!((f - m).abs() <= 1e-9 * m.abs(), "{f} vs {m}");
    }
    // raising the right rail under the front bogie loads the front-right wheel and unloads
    // the front-left one (without valves, the twist stays in the wheel loads)
    let q0 = in_memory[0];
    assert!(
        *in_memory.last().unwrap() > 1.01 * q0,
        "{q0} → {:?}",
        in_memory.last()
    );
    let left = run.channel("wheelset_front_1.left.q_n").unwrap();
    assert!(
        *left.last().unwrap() < 0.99 * left[0],
        "{} → {:?}",
        left[0],
        left.last()
    );
    assert!(run.metric("dqq_max").unwrap() > 0.01);
}

#[test]
fn parameters_set_by_name_are_checked_against_their_ranges() {
    let mut p = LoadingParams::default();
    assert_eq!(p.passenger_mass_kg, 70.0);
    p.set("passenger_mass_kg", 85.0).unwrap();
    assert_eq!(p.passenger_mass_kg, 85.0);
    let e = p.set("passenger_mass_kg", -1.0).unwrap_err().to_string();
    assert!(e.contains("passenger_mass_kg") && e.contains("500"), "{e}");
    let e = p.set("passenger_mas_kg", 80.0).unwrap_err().to_string();
    assert!(e.contains("unknown parameter"), "{e}");
    let mut d = DqqParams::default();
    let e = d.set("valves", "some").unwrap_err().to_string();
    assert!(e.contains("all, none, no_safety, no_differential"), "{e}");
    d.set("valves", "no_safety").unwrap();
    assert_eq!(d.valves, ValveSet::NoSafety);
    // a field set in code outside its range is refused when the run starts
    d.t_end_s = f64::NAN;
    let e = Dqq.run(&reference_car(), &d).unwrap_err().to_string();
    assert!(e.contains("t_end_s"), "{e}");
    let e = Loading
        .run(
            &reference_car(),
            &LoadingParams {
                exit_density_per_m2: 5.0,
                ..Default::default()
            },
        )
        .unwrap_err()
        .to_string();
    assert!(e.contains("exit_density_per_m2"), "{e}");
}

#[test]
fn a_run_by_name_refuses_bad_input_and_names_the_parameter() {
    let dir = scratch("by-name");
    let vehicle = root().join("vehicles/metro_reference.toml");
    let e = pneumetro::run_named(
        "dqq",
        Some(&vehicle),
        &[("rig_height_m", RawValue::Float(0.5))],
        &dir.join("bad"),
    )
    .unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("rig_height_m") && text.contains("0.2"),
        "{text}"
    );
    assert!(pneumetro::run_named("no_such", None, &[], &dir.join("x")).is_err());
    let r = pneumetro::run_named(
        "dqq",
        Some(&vehicle),
        &[
            ("t_end_s", RawValue::Float(0.5)),
            ("valves", RawValue::Text("none".into())),
        ],
        &dir.join("ok"),
    )
    .unwrap();
    assert!(r.status.is_ok());
    assert!(r.summary.number("dqq_max").unwrap() < 1e-3);
}
