//! The synthetic scenario against the closed-form damped oscillator, its log read back, and its
//! failure path.

mod common;

use pneumetro_experiment::batch::{CliValue, execute_into, plan_single};
use pneumetro_experiment::experiments::synthetic::damped_oscillator_m;
use pneumetro_experiment::{RawValue, Registry};
use pneumetro_output::log::read_log;

fn run_with(
    name: &str,
    values: &[(&str, &str)],
) -> (std::path::PathBuf, pneumetro_experiment::batch::RunRecord) {
    let r = Registry::builtin();
    let values: Vec<CliValue> = values
        .iter()
        .map(|(k, v)| CliValue {
            option: format!("--set {k}={v}"),
            name: k.to_string(),
            raw: RawValue::from_cli(v),
        })
        .collect();
    let run = plan_single(&r, "synthetic", None, &values).unwrap();
    let dir = common::scratch(name).join("run");
    let record = execute_into(&r, &run, &dir).unwrap();
    (dir, record)
}

#[test]
fn one_mass_follows_the_closed_form_solution() {
    // ω₀ = √(k/m) = 10 rad/s, ζ = 0.05, h = 1e-4 s: RK4's global error is of order
    // (ω₀h)⁴·x₀·ω₀t ≈ 1e-12 m; 1e-9 m leaves room without hiding a wrong scheme
    // (a first-order scheme would be off by ~1e-4 m).
    let (dir, record) = run_with("closed-form", &[("t_end_s", "5")]);
    assert!(record.status.is_ok(), "{}", record.status.describe());
    let err = record.summary.number("max_error_vs_closed_form_m").unwrap();
    assert!(err < 1e-9, "max error {err} m");
    let x_end = record.summary.number("final_displacement_first_m").unwrap();
    assert!((x_end - damped_oscillator_m(5.0, 0.01, 10.0, 0.05)).abs() < 1e-9);

    // The log: 4 channels, 501 samples each (every 0.01 s from 0 to 5 s), x(0) = x₀.
    let log = read_log(&dir.join("log.mcap")).unwrap();
    assert!(log.finalised);
    assert_eq!(log.channels.len(), 4);
    assert_eq!(log.message_count(), 4 * 501);
    let x = log.series("/chain/first_mass", "x_m").unwrap();
    assert_eq!(x[0], (0.0, 0.01));
    assert_eq!(log.metadata["run_status"]["status"], "ok");
    assert_eq!(log.metadata["run"]["scenario"], "synthetic");
    assert_eq!(log.metadata["run"]["parameter.t_end_s"], "5");
    let csv = std::fs::read_to_string(dir.join("time_history.csv")).unwrap();
    assert!(
        csv.starts_with("t [s],x_first [m],x_last [m],energy [J]\n0.0,0.01,0.01,5.0"),
        "{}",
        &csv[..80]
    );
    assert_eq!(csv.lines().count(), 502);
    assert!(dir.join("displacement.svg").exists());
}

#[test]
fn an_undamped_chain_keeps_its_energy() {
    // E₀ = ½ k x₀² in the ground spring + ½ k x₀² in the spring to the second mass = 10 J. RK4 loses energy at order (ω h)⁴ per unit ωt: far below 1e-8
    // over 10 s for ω ≤ 20 rad/s and h = 1e-4 s.
    let (_, record) = run_with("energy", &[("masses", "10"), ("damping_ratio", "0")]);
    let ratio = record.summary.number("energy_ratio").unwrap();
    assert!((ratio - 1.0).abs() < 1e-8, "energy ratio {ratio}");
    assert_eq!(record.summary.number("initial_energy_j"), Some(10.0));
    let solver = record.summary.solver().unwrap();
    assert_eq!(solver.steps, 100_000);
    assert_eq!(solver.residual_evaluations, 400_000);
}

#[test]
fn a_failing_run_keeps_a_valid_log_up_to_the_failure() {
    let (dir, record) = run_with("failing", &[("fail_at_s", "0.5")]);
    assert!(record.status.is_failed());
    assert_eq!(
        record.status.describe(),
        "failed at t = 0.5 s: simulated solver failure requested by fail_at_s (smallest step 0.0001 s; largest errors: x1_m)"
    );
    assert_eq!(record.summary.solver().unwrap().steps, 5000);
    let log = read_log(&dir.join("log.mcap")).unwrap();
    assert!(log.finalised);
    assert_eq!(log.channels["/chain/first_mass"].messages.len(), 51);
    assert_eq!(log.metadata["run_status"]["status"], "failed");
}

#[test]
fn an_unstable_step_is_bad_input() {
    let r = Registry::builtin();
    let run = plan_single(
        &r,
        "synthetic",
        None,
        &[CliValue {
            option: "--set step_s=0.5".into(),
            name: "step_s".into(),
            raw: RawValue::Float(0.5),
        }],
    )
    .unwrap();
    let dir = common::scratch("unstable").join("run");
    let record = execute_into(&r, &run, &dir).unwrap();
    assert!(record.bad_input);
    assert!(
        record
            .status
            .describe()
            .starts_with("failed: bad input: step_s: step_s = 0.5 s is too large for RK4"),
        "{}",
        record.status.describe()
    );
}
