//! Curve passing (thesis §4.2.2; results §4.3.1, Fig. 4.11–4.12, Table 4.3) on the reference
//! car with wheel/rail contact and its four-point circuit, at 10 m/s on R = 100 m without cant.
//!
//! To keep the test short the track is the thesis curve with a shorter arc (150 m instead of
//! 470 m: 15 s in the arc instead of 47 s) and shorter straights; the full thesis track runs in
//! `cargo bench -p pneumetro-experiment --bench track_runs -- curve`.

use pneumetro_experiment::experiments::curve::curve_metrics::{
    CurveScenario, CurveSummary, run_curve,
};
use pneumetro_track::Track;
use pneumetro_vehicle::VehicleSpec;
use std::path::PathBuf;
use std::sync::Arc;

fn spec() -> VehicleSpec {
    vehicle("metro_reference.toml")
}

fn vehicle(file: &str) -> VehicleSpec {
    VehicleSpec::from_file(
        &PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../vehicles")).join(file),
    )
    .unwrap()
}

/// The thesis curve (15 m transitions, R 100 m, no cant) with a 150 m arc, entered 15 m after
/// the start by the car centre (its leading wheelset 9 m after it).
fn short_curve() -> Arc<Track> {
    Arc::new(
        Track::from_toml_str(
            r#"
            name = "thesis curve R100 with a 150 m arc"
            length_m = 260.0
            [[curves]]
            start_m = 15.0
            entry_transition_m = 15.0
            arc_m = 150.0
            exit_transition_m = 15.0
            radius_m = 100.0
            direction = "left"
            cant_m = 0.0
            "#,
        )
        .unwrap(),
    )
}

fn run(valves: bool, h: f64, t_end_s: f64) -> CurveSummary {
    let mut sc = CurveScenario::thesis(short_curve());
    sc.run.valves = valves;
    sc.run.heat_transfer_w_per_k = Some(h);
    sc.run.t_end_s = t_end_s;
    let (s, r) = run_curve(&spec(), &sc).unwrap();
    println!(
        "valves {valves:5}, h_eq {h:7.0e} W/K: roll at arc start {:.5} rad, at arc end {:.5} rad, max {:.5} rad; air injected to the arc end {:.4} kg; Y/Q max {:.2}; Q in [{:.0}, {:.0}] N; {:.1} x real time; {}",
        s.roll_angle_arc_start_rad,
        s.roll_angle_end_of_curve_rad,
        s.roll_angle_max_rad,
        s.air_injected_kg,
        s.y_over_q_max,
        s.wheel_load_range_n[0],
        s.wheel_load_range_n[1],
        t_end_s / r.wall_time_s,
        r.stats
    );
    // air accounting of the circuit: entered − exhausted − stored change = 0
    assert!(
        s.air_balance_error_kg.abs() < 1e-9,
        "{}",
        s.air_balance_error_kg
    );
    s
}

#[test]
fn without_valves_the_isothermal_car_rolls_more_than_the_adiabatic_one() {
    // Fig. 4.11 (valves disconnected): in the curve the roll angle is lower for h_eq = 0 W/K
    // (adiabatic, stiffer) than for h_eq = 1e4 W/K (close to isothermal).
    // the leading wheelset (6 m ahead of the centre) leaves the short arc at 17.4 s: the
    // run stops there
    let timing_end = 17.5;
    let adiabatic = run(false, 0.0, timing_end);
    let isothermal = run(false, 1e4, timing_end);
    assert!((adiabatic.timing.arc_end_s - 17.4).abs() < 0.05);
    let (a, i) = (
        adiabatic.roll_angle_end_of_curve_rad,
        isothermal.roll_angle_end_of_curve_rad,
    );
    // the car rolls outward by a few mrad (1 m/s² on a 17 t body on air springs)
    assert!(a > 1e-3 && a < 0.1, "adiabatic roll {a}");
    // adiabatic stiffness / isothermal stiffness of the volume term is γ = 1.4: expect a
    // clearly larger roll for the isothermal car
    assert!(i > 1.1 * a, "isothermal {i} vs adiabatic {a}");
    // and no air enters or leaves a circuit without valves
    assert!(adiabatic.air_injected_total_kg.abs() < 1e-12);
}

#[test]
fn with_valves_the_roll_is_reduced_and_air_use_grows_with_heat_transfer() {
    // Fig. 4.12 and Table 4.3: the levelling valves inflate the outer bellows and deflate the
    // inner ones, reducing the roll angle in the curve; the air injected during the curve
    // entry grows with h_eq: 0.049 < 0.052 < 0.067 < 0.072 kg for h_eq = 0, 1, 10, 1e4 W/K
    // (thesis, 47 s in the arc; here 15 s).
    let t_end = 17.5;
    let free = run(false, 10.0, t_end);
    let thesis = [0.049, 0.052, 0.067, 0.072];
    let mut air = Vec::new();
    for (h, reference) in [0.0, 1.0, 10.0, 1e4].into_iter().zip(thesis) {
        let s = run(true, h, t_end);
        println!(
            "  h_eq {h:7.0e}: air injected {:.4} kg (thesis {reference} kg on the full curve)",
            s.air_injected_kg
        );
        if h == 10.0 {
            assert!(
                s.roll_angle_end_of_curve_rad < free.roll_angle_end_of_curve_rad,
                "valves: {} rad, no valves: {} rad",
                s.roll_angle_end_of_curve_rad,
                free.roll_angle_end_of_curve_rad
            );
        }
        air.push(s.air_injected_kg);
    }
    assert!(
        air[0] > 0.0,
        "the valves must inject air in the curve: {air:?}"
    );
    for w in air.windows(2) {
        assert!(w[1] > w[0], "air injected must grow with h_eq: {air:?}");
    }
}

#[test]
fn in_the_steady_arc_every_body_keeps_its_yaw_relative_to_its_track_frame() {
    // Constant speed (thesis §4.2.2: "a 10 m/s constant speed"). In the constant-radius arc a
    // car curving steadily is at rest relative to its track frames, which turn at Ω = V/R: the
    // yaw of every body relative to its own frame must stay constant (zero relative yaw rate),
    // and so must the car's place along the track. A car free along the track is slowed by
    // the curving resistance of the creep forces, falls behind its frames and its relative
    // yaw then drifts as −Δx/R (here −0.02 rad between 8 s and 16 s).
    use pneumetro_experiment::experiments::curve::curve_metrics::CurveSetup;
    let mut sc = CurveScenario::thesis(short_curve());
    sc.run.valves = false;
    sc.run.t_end_s = 16.0;
    let setup = CurveSetup::new(&spec(), &sc).unwrap();
    let names = [
        "carbody.yaw_rad",
        "bogie_front.yaw_rad",
        "bogie_rear.yaw_rad",
        "wheelset_front_1.yaw_rad",
        "wheelset_rear_2.yaw_rad",
    ];
    let idx: Vec<usize> = names
        .iter()
        .map(|n| setup.run.channel(n).unwrap())
        .collect();
    // car centre in the arc from 3 s; its leading wheelset leaves it at 17.4 s
    assert!(setup.timing.arc_start_s < 4.0 && setup.timing.arc_end_s > 17.0);
    let mut at = [Vec::new(), Vec::new()];
    let res = setup.run.run(&mut |t, row| {
        for (k, tk) in [8.0, 16.0].into_iter().enumerate() {
            if (t - tk).abs() < 1e-9 {
                at[k] = idx.iter().map(|&i| row[i]).collect();
            }
        }
        Ok(())
    });
    res.unwrap();
    for (k, n) in names.iter().enumerate() {
        let (a, b) = (at[0][k], at[1][k]);
        println!("{n}: {a:.6} rad at 8 s, {b:.6} rad at 16 s");
        assert!(
            (b - a).abs() < 1e-3,
            "{n} drifts in the arc: {a} rad at 8 s, {b} rad at 16 s"
        );
        // steady angles of attack stay at the scale of the wheel/rail clearance over a
        // wheelbase (tens of mrad), nowhere near the 0.1 rad of a car left behind
        assert!(b.abs() < 0.03, "{n}: {b} rad");
    }
}

/// Left–right tank pressure difference of the rear (four-point) bogie at the end of the short
/// arc with valves, Pa, and the largest rear differential-valve flow of the run, kg/s.
fn rear_bogie_pressure_difference(file: &str, h: f64) -> (f64, f64) {
    use pneumetro_experiment::experiments::curve::curve_metrics::CurveSetup;
    let mut sc = CurveScenario::thesis(short_curve());
    sc.run.heat_transfer_w_per_k = Some(h);
    sc.run.t_end_s = 17.5;
    let setup = CurveSetup::new(&vehicle(file), &sc).unwrap();
    let ch = |n: &str| {
        setup
            .run
            .channel(n)
            .unwrap_or_else(|| panic!("no channel {n}"))
    };
    let (left, right) = (
        ch("tank_rear_left.pressure_pa"),
        ch("tank_rear_right.pressure_pa"),
    );
    // the differential valve passes air either way: one element per direction
    let flows = [
        ch("differential_valve_rear.a_to_b.mass_flow_kg_per_s"),
        ch("differential_valve_rear.b_to_a.mass_flow_kg_per_s"),
    ];
    let arc_end = setup.timing.arc_end_s;
    let (mut dp, mut flow_max) = (f64::NAN, 0.0_f64);
    setup
        .run
        .run(&mut |t, row| {
            if t <= arc_end + 1e-9 {
                dp = row[right] - row[left];
            }
            for &f in &flows {
                flow_max = flow_max.max(row[f].abs());
            }
            Ok(())
        })
        .unwrap();
    println!(
        "{file}, h_eq {h:.0e} W/K: rear bogie right − left tank pressure {dp:.0} Pa at the arc end, differential valve flow max {flow_max:.2e} kg/s"
    );
    (dp, flow_max)
}

#[test]
fn the_three_point_bogie_with_two_valves_doubles_the_pressure_difference_below_the_differential_valve_set()
 {
    // Thesis §4.4.3 (curve with valves): on the three-point car "the pressure difference will
    // also be more important" on the bogie with two levelling valves, which then compensates
    // for the whole roll moment alone (§1.3.2, §4.4.1), and this "can cause some problems when
    // considering a full carbody because the pressure differential valve can be engaged": in
    // the empty car of the curve runs (Table 4.1) the 2.25 bar differential valve (Table 4.2)
    // stays closed. A car sized to the air of Table 4.3 (about +70 kPa in each outer bellows
    // of the four-point car; bellows at ±0.8 m and the centre of mass 2.6 m above rail, see
    // docs/validation.md#curve-air) reaches 245 kPa on this bogie and opens it empty.
    let h = 1e4; // the largest air use of Table 4.3
    let (four_point, _) = rear_bogie_pressure_difference("metro_reference.toml", h);
    let (three_point, flow) = rear_bogie_pressure_difference("metro_three_point_front.toml", h);
    // outer (right, the curve turns left) bellows inflated, inner deflated
    assert!(four_point > 2.0e4, "four-point: {four_point} Pa");
    assert!(
        three_point > 1.6 * four_point && three_point < 2.4 * four_point,
        "three-point {three_point} Pa vs four-point {four_point} Pa: expected about twice"
    );
    // set pressure of the differential valve, Table 4.2
    assert!(three_point < 2.25e5, "{three_point} Pa");
    assert!(flow < 1e-6, "differential valve opened: {flow} kg/s");
}

/// Largest |z| of any air spring over a short-arc run without valves, m, and the largest roll.
fn largest_stroke_without_valves(file: &str, h: f64) -> (f64, f64) {
    use pneumetro_experiment::experiments::curve::curve_metrics::CurveSetup;
    let mut sc = CurveScenario::thesis(short_curve());
    sc.run.valves = false;
    sc.run.heat_transfer_w_per_k = Some(h);
    sc.run.t_end_s = 17.5;
    let setup = CurveSetup::new(&vehicle(file), &sc).unwrap();
    let strokes: Vec<usize> = ["front_left", "front_right", "rear_left", "rear_right"]
        .iter()
        .map(|n| setup.run.channel(&format!("{n}.z_m")).unwrap())
        .collect();
    let roll = setup.run.channel("carbody.roll_rad").unwrap();
    let (mut z_max, mut roll_max) = (0.0_f64, 0.0_f64);
    setup
        .run
        .run(&mut |_, row| {
            for &i in &strokes {
                z_max = z_max.max(row[i].abs());
            }
            roll_max = roll_max.max(row[roll].abs());
            Ok(())
        })
        .unwrap();
    println!(
        "{file}, no valves, h_eq {h:.0e} W/K: largest stroke {z_max:.4} m, largest roll {roll_max:.5} rad"
    );
    (z_max, roll_max)
}

#[test]
fn without_valves_only_the_three_point_car_reaches_the_bumpstop_clearance() {
    // Thesis §4.4.2 (Fig. 4.23, valves disconnected): "the roll angle for the three-point
    // morphology is larger since only the bogie equipped with two levelling valves compensates
    // for the lateral acceleration. In the present case, the bump stops are not taken into
    // account. Otherwise, the roll angle would have been more limited": the three-point car's
    // strokes reach the ±20 mm bumpstop clearance (§4.1.2), the four-point car's, of which
    // nothing of the kind is said, stay inside it. (A car sized to the air of Table 4.3 goes
    // beyond 20 mm on the four-point circuit, see docs/validation.md#curve-air.)
    let h = 1e4; // near-isothermal: the softest volume stiffness, the largest strokes
    let (z4, roll4) = largest_stroke_without_valves("metro_reference.toml", h);
    let (z3, roll3) = largest_stroke_without_valves("metro_three_point_front.toml", h);
    assert!(
        roll3 > 1.2 * roll4,
        "roll three-point {roll3} vs four-point {roll4}"
    );
    assert!(z4 < 0.020 && z4 > 0.010, "four-point stroke {z4} m");
    // our bumpstops are fitted (2 MN/m, smooth over 1 mm): the stroke stops at the clearance
    assert!(z3 > 0.019, "three-point stroke {z3} m");
}
