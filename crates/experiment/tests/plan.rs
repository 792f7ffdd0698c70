//! Expansion of batch files into runs, and bad input.

mod common;

use pneumetro_experiment::batch::{CliValue, PlanError, plan_batch, plan_single};
use pneumetro_experiment::{InputError, ParamValue, RawValue};

fn plan(text: &str) -> Result<pneumetro_experiment::batch::BatchPlan, PlanError> {
    let dir = common::scratch("plan");
    let path = common::write(&dir, "b.toml", text);
    plan_batch(text, &path, &common::registry())
}

fn input_error(text: &str) -> String {
    match plan(text) {
        Err(PlanError::Input(e)) => e.to_string(),
        Err(e) => panic!("expected bad input, got {e}"),
        Ok(_) => panic!("expected bad input, got a plan"),
    }
}

#[test]
fn product_and_zip_sweeps_expand_in_a_fixed_order() {
    let p = plan(
        r#"
name = "demo"
[[group]]
scenarios = ["square"]
[group.sweep]
x = [1, 2, 3]
offset = [0.5, -0.5]

[[group]]
name = "zipped"
scenarios = ["square"]
combine = "zip"
[group.sweep]
x = [10, 20]
offset = [1, 2]
"#,
    )
    .unwrap();
    assert_eq!(p.name, "demo");
    assert_eq!(p.runs.len(), 8);
    // Product: keys in alphabetical order, the last one (x) varying fastest.
    let pairs: Vec<(f64, f64)> = p
        .runs
        .iter()
        .map(|r| {
            (
                r.parameters["offset"].as_f64().unwrap(),
                r.parameters["x"].as_f64().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        pairs,
        vec![
            (0.5, 1.0),
            (0.5, 2.0),
            (0.5, 3.0),
            (-0.5, 1.0),
            (-0.5, 2.0),
            (-0.5, 3.0),
            (1.0, 10.0),
            (2.0, 20.0)
        ]
    );
    assert_eq!(p.runs[7].group, "zipped");
    assert_eq!(p.runs[0].group, "group 1");
    assert!(p.runs.iter().enumerate().all(|(i, r)| r.index == i));
}

#[test]
fn defaults_are_filled_and_duplicates_dropped() {
    let p = plan(
        r#"
[[group]]
scenarios = ["square"]
[group.sweep]
x = [2, 2.0, 3]
"#,
    )
    .unwrap();
    // `2` and `2.0` are the same configuration.
    assert_eq!(p.runs.len(), 2);
    assert_eq!(p.duplicates, 1);
    assert_eq!(p.runs[0].parameters["offset"], ParamValue::Number(0.0));
}

#[test]
fn the_hash_depends_on_the_configuration_only() {
    let a = plan("[[group]]\nscenarios = [\"square\"]\nset = { x = 10, offset = 1 }\n").unwrap();
    let b = plan("[[group]]\nname = \"other\"\nscenarios = [\"square\"]\n[group.set]\noffset = 1.0\nx = 10.0\n").unwrap();
    let c = plan("[[group]]\nscenarios = [\"square\"]\nset = { x = 10, offset = 2 }\n").unwrap();
    assert_eq!(a.runs[0].config_hash(), b.runs[0].config_hash());
    assert_ne!(a.runs[0].config_hash(), c.runs[0].config_hash());
    // The canonical form is frozen: changing it would orphan every stored run directory.
    assert_eq!(
        a.runs[0].config_value().to_json_compact(),
        r#"{"format":1,"parameters":{"offset":1.0,"x":10.0},"scenario":"square","vehicle":null}"#
    );
    assert_eq!(
        a.runs[0].dir_name(),
        format!("square-none-{}", &a.runs[0].config_hash()[..16])
    );
}

#[test]
fn vehicle_files_are_hashed_by_content_and_name() {
    let dir = common::scratch("vehicles");
    common::write(&dir, "cars/a.toml", "mass_kg = 17000\n");
    common::write(&dir, "cars/b.toml", "mass_kg = 34000\n");
    let text = "[[group]]\nscenarios = [\"ride\"]\nvehicles = [\"cars/a.toml\", \"cars/b.toml\"]\n[group.sweep]\nspeed_m_per_s = [10, 20]\n";
    let path = common::write(&dir, "b.toml", text);
    let p = plan_batch(text, &path, &common::registry()).unwrap();
    assert_eq!(p.runs.len(), 4);
    // Sweep values outside, vehicles inside.
    assert_eq!(p.runs[0].vehicle.as_ref().unwrap().name(), "a.toml");
    assert_eq!(p.runs[1].vehicle.as_ref().unwrap().name(), "b.toml");
    assert_ne!(p.runs[0].config_hash(), p.runs[1].config_hash());
    assert!(p.runs[0].dir_name().starts_with("ride-a-"));
}

#[test]
fn malformed_toml_gives_file_and_line() {
    let e = input_error("[[group]]\nscenarios = [\"square\"\nx = 1\n");
    assert!(e.contains("b.toml:3:"), "{e}");
}

#[test]
fn unknown_fields_are_errors_with_line_and_field() {
    let e = input_error("[[group]]\nscenarios = [\"square\"]\nvehicle = \"x.toml\"\n");
    assert!(e.contains("b.toml:3:1"), "{e}");
    assert!(e.contains("unknown field `vehicle`"), "{e}");
    assert!(e.contains("group"), "{e}");
}

#[test]
fn wrong_types_name_the_field() {
    let e = input_error("[[group]]\nscenarios = [\"square\"]\n[group.sweep]\nx = 5\n");
    assert!(e.contains("b.toml:4:5"), "{e}");
    assert!(e.contains("group[0].sweep.x"), "{e}");
}

#[test]
fn impossible_values_name_the_field_and_range() {
    let dir = common::scratch("negative-speed");
    common::write(&dir, "car.toml", "");
    let text = "[[group]]\nscenarios = [\"ride\"]\nvehicles = [\"car.toml\"]\n[group.sweep]\nspeed_m_per_s = [10, -5]\n";
    let path = common::write(&dir, "b.toml", text);
    let e = match plan_batch(text, &path, &common::registry()) {
        Err(PlanError::Input(e)) => e.to_string(),
        other => panic!("{other:?}"),
    };
    assert!(
        e.contains("group[0].sweep.speed_m_per_s[1] (line 5, column 22)"),
        "{e}"
    );
    assert!(e.contains("0 ≤ speed_m_per_s ≤ 100 m/s"), "{e}");
    // A known parameter out of range is reported as such even where it does not apply.
    let e =
        input_error("[[group]]\nscenarios = [\"square\"]\nset = { x = 1, speed_m_per_s = -3 }\n");
    assert!(e.contains("speed_m_per_s = -3 is not allowed"), "{e}");
}

#[test]
fn parameters_a_scenario_does_not_take_are_refused() {
    let e =
        input_error("[[group]]\nscenarios = [\"square\"]\nset = { x = 1, speed_m_per_s = 3 }\n");
    assert!(
        e.contains("does not take parameter `speed_m_per_s`; it takes: x, offset"),
        "{e}"
    );
    let e = input_error("[[group]]\nscenarios = [\"square\"]\n");
    assert!(e.contains("needs parameter `x`"), "{e}");
}

#[test]
fn missing_files_name_the_path() {
    let e = input_error("[[group]]\nscenarios = [\"ride\"]\nvehicles = [\"nowhere/car.toml\"]\n");
    assert!(e.contains("nowhere/car.toml"), "{e}");
    assert!(e.contains("group[0].vehicles[0]"), "{e}");
    assert!(e.contains("b.toml"), "{e}");
}

#[test]
fn scenarios_are_checked_against_the_registry() {
    let e = input_error("[[group]]\nscenarios = [\"warp\"]\n");
    assert!(e.contains("unknown scenario `warp`"), "{e}");
    assert!(e.contains("curve, ride, square, synthetic"), "{e}");
    match plan("[[group]]\nscenarios = [\"curve\"]\n") {
        Err(PlanError::NotAvailable(m)) => assert!(m.contains("vehicle model"), "{m}"),
        other => panic!("{other:?}"),
    }
    let e = input_error("[[group]]\nscenarios = [\"ride\"]\n");
    assert!(e.contains("needs a vehicle file"), "{e}");
    let e = input_error("name = \"empty\"\n");
    assert!(e.contains("at least one [[group]]"), "{e}");
}

#[test]
fn single_runs_take_command_line_values() {
    let r = common::registry();
    let run = plan_single(
        &r,
        "square",
        None,
        &[CliValue {
            option: "--set x=4".into(),
            name: "x".into(),
            raw: RawValue::from_cli("4"),
        }],
    )
    .unwrap();
    assert_eq!(run.parameters["x"], ParamValue::Number(4.0));
    let e = plan_single(
        &r,
        "square",
        None,
        &[CliValue {
            option: "--set x=2000".into(),
            name: "x".into(),
            raw: RawValue::from_cli("2000"),
        }],
    )
    .unwrap_err();
    assert!(matches!(e, PlanError::Input(InputError::Value { .. })));
    assert!(e.to_string().starts_with("--set x=2000: "), "{e}");
}

#[test]
fn scenario_files_resolve_paths_against_themselves() {
    let dir = common::scratch("scenario-file");
    common::write(&dir, "cars/a.toml", "");
    let path = common::write(
        &dir,
        "s/ride.toml",
        "scenario = \"ride\"\nvehicle = \"../cars/a.toml\"\n[parameters]\nspeed_m_per_s = 12\n",
    );
    let run = plan_single(&common::registry(), path.to_str().unwrap(), None, &[]).unwrap();
    assert_eq!(run.parameters["speed_m_per_s"], ParamValue::Number(12.0));
    assert_eq!(run.vehicle.unwrap().name(), "a.toml");
    let bad = common::write(&dir, "s/bad.toml", "scenario = \"ride\"\nspeed = 3\n");
    let e = plan_single(&common::registry(), bad.to_str().unwrap(), None, &[]).unwrap_err();
    assert!(e.to_string().contains("bad.toml:2:1"), "{e}");
}

#[test]
fn an_exploding_sweep_is_refused_before_expansion() {
    let list: Vec<String> = (0..20).map(|i| i.to_string()).collect();
    let l = list.join(", ");
    let e = input_error(&format!(
        "[[group]]\nscenarios = [\"synthetic\"]\n[group.sweep]\nmasses = [{l}]\nt_end_s = [{l}]\nstep_s = [{l}]\nlog_interval_s = [{l}]\n"
    ));
    assert!(e.contains("expands to 160000 runs; at most 100000"), "{e}");
}
