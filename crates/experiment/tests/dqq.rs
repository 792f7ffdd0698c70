//! ΔQ/Q twist test on the reference car (thesis §4.2.1, results §4.3.4), shortened to 15 s
//! (the rig moves from 5 s to 10 s; the full 60 s run is `examples/dqq.rs`, which prints the
//! real-time factor).

use pneumetro_experiment::experiments::dqq::standing_car::{DqqRun, DqqScenario, run_dqq};
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::spec::CircuitEdits;
use std::path::Path;

fn reference() -> VehicleSpec {
    VehicleSpec::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    )))
    .unwrap()
}

fn run(circuit: CircuitEdits) -> DqqRun {
    let sc = DqqScenario {
        t_end_s: 15.0,
        output_interval_s: 0.1,
        circuit,
        ..Default::default()
    };
    run_dqq(&reference(), &sc).unwrap()
}

fn at(r: &DqqRun, name: &str, t: f64) -> f64 {
    let h = r.history(name).unwrap();
    let k = r.times.iter().position(|&x| x >= t - 1e-9).unwrap();
    h[k]
}

#[test]
fn valves_raise_dqq_above_the_no_valve_case_and_air_is_conserved() {
    let with = run(CircuitEdits::default());
    let without = run(CircuitEdits::no_valves());
    println!(
        "ΔQ/Q max: all valves {:.4} (t = {:.1} s), no valves {:.4} (t = {:.1} s)",
        with.dqq_max, with.dqq_max_time_s, without.dqq_max, without.dqq_max_time_s
    );
    for r in [&with, &without] {
        // Eq. 4.2 is relative to the static load: the car is symmetric, Q₀ ≈ weight / 8
        let total: f64 = r.q0_n.iter().sum();
        for q in &r.q0_n {
            assert!((q / (total / 8.0) - 1.0).abs() < 0.02, "Q0 {q}");
        }
        // air mass accounting: entered − exhausted − stored change = 0 (issue: 1e-9 kg)
        assert!(
            r.air_balance_error_kg().abs() < 1e-9,
            "air balance {:e}",
            r.air_balance_error_kg()
        );
        // thesis §4.3.4: the overloaded diagonal is front right – rear left, the unloaded one
        // front left – rear right
        for (w, sign) in [
            ("wheelset_front_1.right", 1.0),
            ("wheelset_front_1.left", -1.0),
            ("wheelset_rear_2.left", 1.0),
            ("wheelset_rear_2.right", -1.0),
        ] {
            let v = at(r, &format!("{w}.dqq"), 12.0);
            assert!(v * sign > 0.02, "{w}: ΔQ/Q = {v} at 12 s");
        }
    }
    // Figs. 4.16–4.17: without valves the bellows act as springs and an equilibrium is reached
    // rapidly after the ramp; no air enters or leaves. The car still relaxes a little after
    // 12 s: the rear-left wheel goes from 0.1346 to 0.1247 by 15 s, the same to 1e-4 with
    // mechanical absolute tolerances of 1e-8 and 1e-6, so the bound is 0.0125 rather than
    // the 0.01 that change sits on.
    for w in &without.wheels {
        let name = format!("{w}.dqq");
        let (a, b) = (at(&without, &name, 12.0), at(&without, &name, 15.0));
        assert!((a - b).abs() < 0.0125, "{w}: {a} at 12 s, {b} at 15 s");
    }
    assert!(without.air_injected_kg.abs() < 1e-12 && without.air_exhausted_kg.abs() < 1e-12);
    // with the valves, the levelling valves inflate the crushed diagonal and deflate the
    // extended one (air enters and leaves), and ΔQ/Q exceeds the no-valve case
    assert!(with.air_injected_kg > 1e-3 && with.air_exhausted_kg > 1e-3);
    assert!(
        with.dqq_max > 1.5 * without.dqq_max,
        "with valves {} vs without {}",
        with.dqq_max,
        without.dqq_max
    );
}

#[test]
fn circuit_edits_reject_a_negative_leak() {
    let edits = CircuitEdits {
        leaks: vec![pneumetro_vehicle::spec::LeakEdit {
            chamber: "front_right".into(),
            conductance_m3_per_s_pa: -1e-9,
        }],
        ..Default::default()
    };
    let e = edits.apply(&reference()).unwrap_err().to_string();
    assert!(e.contains("leak"), "{e}");
}

#[test]
fn circuit_edits_read_circuits_written_over_base_files() {
    // metro_pipe_ch3's circuit `extends` the four-point circuit (vehicles/circuits/): the edit
    // must see the base file's valves and compile without them.
    let spec = VehicleSpec::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_pipe_ch3.toml"
    )))
    .unwrap();
    let edited = CircuitEdits::no_valves().apply(&spec).unwrap();
    let table = edited.pneumatic.as_ref().unwrap().circuit.as_ref().unwrap();
    assert!(table.get("extends").is_none());
    assert!(table.get("pipe").is_some() || table.get("chamber").is_some());
    for key in ["levelling_valve", "safety_valve", "differential_valve"] {
        assert!(table.get(key).is_none(), "{key} left in the edited circuit");
    }
    let sc = DqqScenario {
        t_end_s: 0.5,
        output_interval_s: 0.1,
        circuit: CircuitEdits::no_valves(),
        ..Default::default()
    };
    run_dqq(&spec, &sc).unwrap();
}
