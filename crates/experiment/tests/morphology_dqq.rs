//! The ΔQ/Q twist test (thesis §4.2.1: the right rail under the front bogie raised by 50 mm
//! from 5 s to 10 s, then held; here 15 s in all) on the morphologies without valves, against
//! the thesis's findings: the three-point car limits the wheel-load variation against the four-
//! and two-point cars (§4.4.2, Fig. 4.24), and the H2 systems halve the rear wheelset's force
//! fluctuation (§4.5.3, Fig. 4.32); with the valves connected, the two-point car's valves do
//! not act and its stiffer bar raises the load variation (§4.4.3, Fig. 4.26), and the H2 cars'
//! load variation stays that of their no-valve case (§4.5.4, Fig. 4.34). Heat transfer of the
//! files (h_eq = 10 W/K).

use pneumetro_experiment::experiments::dqq::standing_car::{DqqRun, DqqScenario, run_dqq};
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::spec::{PneumaticEntry, read_with_extends};
use std::path::PathBuf;

fn spec(file: &str) -> VehicleSpec {
    let path = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../vehicles")).join(file);
    VehicleSpec::from_file(&path).unwrap()
}

/// The car with every valve of its circuit removed (the circuit read with its `extends`).
fn without_valves(mut s: VehicleSpec) -> VehicleSpec {
    let entry = s.pneumatic.as_ref().unwrap();
    let path = s.folder.join(entry.circuit_file.as_ref().unwrap());
    let mut table = read_with_extends(&path).unwrap();
    for key in ["levelling_valve", "safety_valve", "differential_valve"] {
        table.remove(key);
    }
    s.pneumatic = Some(PneumaticEntry {
        circuit_file: None,
        circuit: Some(table),
    });
    s
}

fn run(name: &str, s: &VehicleSpec) -> DqqRun {
    let r = run_with_valves(name, s);
    // no valve: no air enters or leaves
    assert!(r.air_injected_kg.abs() < 1e-12 && r.air_exhausted_kg.abs() < 1e-12);
    r
}

fn run_with_valves(name: &str, s: &VehicleSpec) -> DqqRun {
    let sc = DqqScenario {
        t_end_s: 15.0,
        output_interval_s: 0.1,
        ..Default::default()
    };
    let r = run_dqq(s, &sc).unwrap_or_else(|e| panic!("{name}: {e}"));
    println!(
        "{name}: ΔQ/Q max {:.4} at {:.1} s; first wheelset {:.4}, fourth wheelset {:.4}; air in {:.1e} kg; wall {:.1} s",
        r.dqq_max,
        r.dqq_max_time_s,
        wheelset_max(&r, "wheelset_front_1"),
        wheelset_max(&r, "wheelset_rear_2"),
        r.air_injected_kg,
        r.wall_time_s
    );
    // the air accounting closes: entered − exhausted − stored change = 0
    assert!(r.air_balance_error_kg().abs() < 1e-9, "{name}");
    r
}

/// max over time and both wheels of |ΔQ/Q| on one wheelset.
fn wheelset_max(r: &DqqRun, wheelset: &str) -> f64 {
    ["left", "right"]
        .iter()
        .flat_map(|side| r.history(&format!("{wheelset}.{side}.dqq")).unwrap())
        .fold(0.0, |m, v| m.max(v.abs()))
}

#[test]
fn three_point_and_h2_cars_limit_the_wheel_load_variation_in_twist() {
    let four = run("four-point", &spec("metro_no_valves.toml"));
    let two = run("two-point", &spec("metro_two_point_no_valves.toml"));
    let three_front = run(
        "three-point (front)",
        &without_valves(spec("metro_three_point_front.toml")),
    );
    let three_rear = run(
        "three-point (rear)",
        &without_valves(spec("metro_three_point_rear.toml")),
    );
    let pneumatic_h2 = run(
        "pneumatic H2",
        &spec("metro_pneumatic_h2_low_stiffness.toml"),
    );
    let hydraulic_h2 = run(
        "hydraulic H2",
        &spec("metro_hydraulic_h2_low_stiffness.toml"),
    );
    // Fig. 4.24: the three-point configuration limits the contact force in rail twist
    for three in [&three_front, &three_rear] {
        assert!(
            three.dqq_max < four.dqq_max,
            "{} vs {}",
            three.dqq_max,
            four.dqq_max
        );
    }
    assert!(three_front.dqq_max < two.dqq_max);
    // Fig. 4.32: "for the rear wheelset, the wheel force fluctuations are reduced by a factor
    // two with respect to classical topologies"
    let classical =
        wheelset_max(&four, "wheelset_rear_2").min(wheelset_max(&two, "wheelset_rear_2"));
    for (name, h2) in [("pneumatic", &pneumatic_h2), ("hydraulic", &hydraulic_h2)] {
        let rear = wheelset_max(h2, "wheelset_rear_2");
        println!(
            "{name} H2: fourth wheelset {rear:.4} vs classical {classical:.4} ({:.2}×)",
            rear / classical
        );
        assert!(rear < 0.6 * classical, "{name} H2: {rear} vs {classical}");
    }
    // §4.4.3 (Fig. 4.26): with valves, "the levelling valves do not operate because the
    // displacement in the bogie centre does not go over the valve engaging limit. However, load
    // variations are more important than for the situation without valves because the
    // anti-roll bar is stiffer" (132 against 33 kN·m)
    let two_valves = run_with_valves("two-point, valves", &spec("metro_two_point.toml"));
    assert!(two_valves.air_injected_kg.abs() < 1e-12 && two_valves.air_exhausted_kg.abs() < 1e-12);
    assert!(
        two_valves.dqq_max > two.dqq_max,
        "{} vs {}",
        two_valves.dqq_max,
        two.dqq_max
    );
    // §4.5.4 (Fig. 4.34): with valves and the stiffer H2, "the wheel load variations are the
    // same as without valves even though the system is stiffer": in twist the H2 fluid moves
    // between the cylinders without compressing the accumulators (Fig. 4.28b)
    for (name, file, low) in [
        (
            "pneumatic H2, valves",
            "metro_pneumatic_h2.toml",
            &pneumatic_h2,
        ),
        (
            "hydraulic H2, valves",
            "metro_hydraulic_h2.toml",
            &hydraulic_h2,
        ),
    ] {
        let high = run_with_valves(name, &spec(file));
        let ratio = high.dqq_max / low.dqq_max;
        println!(
            "{name}: ΔQ/Q max {:.4} against {:.4} without valves ({ratio:.2}×)",
            high.dqq_max, low.dqq_max
        );
        assert!((ratio - 1.0).abs() < 0.25, "{name}: {ratio}");
        assert!(high.dqq_max < two_valves.dqq_max);
    }
}

/// The solution does not depend on where the outputs fall: the pneumatic H2 car with its soft
/// warp mode, h_eq 0, no valves, sampled every 0.05 s and every 0.1 s (with mechanical
/// absolute tolerances of 1e-6 m the 0.05 s run left the solution from 6 s on and ended with
/// ΔQ/Q max 0.100 at 9.4 s instead of 0.079 at 10.4 s).
#[test]
fn pneumatic_h2_twist_does_not_depend_on_the_output_grid() {
    let s = without_valves(spec("metro_pneumatic_h2_low_stiffness.toml"));
    let at = |dt: f64| {
        let sc = DqqScenario {
            t_end_s: 15.0,
            output_interval_s: dt,
            heat_transfer_w_per_k: Some(0.0),
            ..Default::default()
        };
        run_dqq(&s, &sc).unwrap_or_else(|e| panic!("output every {dt} s: {e}"))
    };
    let (a, b) = (at(0.05), at(0.1));
    println!(
        "ΔQ/Q max {:.5} (0.05 s) / {:.5} (0.1 s)",
        a.dqq_max, b.dqq_max
    );
    assert!((a.dqq_max - b.dqq_max).abs() < 1e-3);
    for (x, y) in a.dqq_max_per_wheel.iter().zip(&b.dqq_max_per_wheel) {
        assert!((x - y).abs() < 2e-3, "{x} vs {y}");
    }
}
