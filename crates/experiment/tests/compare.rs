//! `compare` runs the embedded morphology batch (curve, ΔQ/Q, comfort per morphology) and writes
//! one comparison table with a row per morphology. Quick mode (every run shortened) checks the
//! whole chain: batch runs, summaries gathered, markdown/CSV/JSON tables with every morphology
//! of `batches/compare.toml` and the thesis's Table 4.8 values beside ours.

mod common;

use pneumetro_experiment::batch::{CliValue, execute_into, plan_single};
use pneumetro_experiment::{RawValue, Registry};
use pneumetro_output::{RunStatus, Value};

#[test]
fn quick_comparison_tables_every_morphology() {
    let registry = Registry::builtin();
    let run = plan_single(
        &registry,
        "compare",
        None,
        &[CliValue {
            option: "--set quick=true".into(),
            name: "quick".into(),
            raw: RawValue::from_cli("true"),
        }],
    )
    .unwrap();
    let dir = common::scratch("compare").join("out");
    let record = execute_into(&registry, &run, &dir).unwrap();
    let md = std::fs::read_to_string(dir.join("comparison.md")).unwrap();
    println!("{md}");
    assert_eq!(record.status, RunStatus::Ok, "{md}");
    // the morphologies of batches/compare.toml (file stems without `metro_` and the ΔQ/Q variants)
    let morphologies = [
        "reference",
        "two_point",
        "three_point_front",
        "three_point_rear",
        "pneumatic_h2",
        "hydraulic_h2",
        "pipe_ch2",
        "pipe_ch3",
    ];
    for m in morphologies {
        assert!(md.contains(&format!("| {m} ")), "no row {m} in\n{md}");
    }
    assert_eq!(record.summary.number("morphologies"), Some(8.0));
    // 6 curve + 6 ΔQ/Q + 6 × 2 comfort runs
    assert_eq!(record.summary.number("runs"), Some(24.0));
    assert_eq!(record.summary.number("runs_failed"), Some(0.0));
    // thesis Table 4.8, four-point suspension at 10 m/s, carried beside our value
    assert!(md.contains("0.0836"), "{md}");
    let csv = std::fs::read_to_string(dir.join("comparison.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 8, "{csv}");
    let json = Value::read_file(&dir.join("comparison.json")).unwrap();
    let rows = match json.as_object().and_then(|o| o.get("morphologies")) {
        Some(Value::List(rows)) => rows.clone(),
        other => panic!("no morphologies list: {other:?}"),
    };
    assert_eq!(rows.len(), 8);
    // the reference car has every measured quantity, each a finite number
    let reference = rows
        .iter()
        .filter_map(Value::as_object)
        .find(|r| r.get("morphology").and_then(Value::as_str) == Some("reference"))
        .unwrap();
    for key in [
        "roll_angle_max_rad",
        "dqq_max",
        "air_injected_kg",
        "aw_z_centre_m_per_s2_at_10_m_per_s",
        "aw_z_centre_m_per_s2_at_20_m_per_s",
    ] {
        let v = reference.get(key).and_then(Value::as_f64);
        assert!(v.is_some_and(f64::is_finite), "{key}: {v:?}");
    }
    // the ΔQ/Q runs ran through the batch runner into runs/
    assert!(dir.join("runs").is_dir());
}
