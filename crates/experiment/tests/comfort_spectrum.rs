//! The comfort scenario's `spectrum` parameter replaces the track file's irregularity spectrum
//! (the thesis, §4.2.4, does not state its spectrum; the default track uses ORE B176 low).
//! Short runs (1 s evaluated after 5 s) keep the test quick: ORE B176 high has 2.68 times the
//! PSD of the low level (docs/standards.md#ore-b176: A_v 1.080e-6 against 4.032e-7 m²·rad/m, the
//! same knees), so with the same seed every amplitude is 1.64 times larger and the weighted floor
//! acceleration grows with it.

mod common;

use pneumetro_experiment::batch::{CliValue, execute_into, plan_single};
use pneumetro_experiment::{RawValue, Registry};
use pneumetro_output::RunStatus;
use std::path::PathBuf;

fn set(name: &str, value: &str) -> CliValue {
    CliValue {
        option: format!("--set {name}={value}"),
        name: name.into(),
        raw: RawValue::from_cli(value),
    }
}

fn vehicle() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    ))
}

fn aw_centre(spectrum: Option<&str>) -> f64 {
    let registry = Registry::builtin();
    let mut values = vec![set("t_end_s", "6"), set("warm_up_s", "5"), set("seed", "7")];
    if let Some(s) = spectrum {
        values.push(set("spectrum", s));
    }
    let v = vehicle();
    let run = plan_single(&registry, "comfort", Some(&v), &values).unwrap();
    let dir = common::scratch(&format!("comfort-{}", spectrum.unwrap_or("file"))).join("out");
    let record = execute_into(&registry, &run, &dir).unwrap();
    assert_eq!(record.status, RunStatus::Ok);
    let aw = record.summary.number("aw_z_centre_m_per_s2").unwrap();
    println!("spectrum {spectrum:?}: a_w z centre {aw:.4} m/s² (1 s evaluated)");
    aw
}

#[test]
fn spectrum_parameter_replaces_the_track_spectrum() {
    let file = aw_centre(None);
    let low = aw_centre(Some("ore_b176_low"));
    let high = aw_centre(Some("ore_b176_high"));
    // the default track is ORE B176 low: naming it changes nothing
    assert_eq!(file, low);
    let ratio = high / low;
    assert!(ratio > 1.2 && ratio < 2.5, "high/low {ratio}");
}

#[test]
fn unknown_spectrum_is_refused_with_the_choices() {
    let registry = Registry::builtin();
    let v = vehicle();
    let err = plan_single(
        &registry,
        "comfort",
        Some(&v),
        &[set("spectrum", "ore_b176_medium")],
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("spectrum") && err.contains("ore_b176_high") && err.contains("fra_6"),
        "{err}"
    );
}
