//! The suspension morphologies of thesis §4.4–4.5 as complete vehicle files: each car loads,
//! finds its static equilibrium on fixed wheelsets, and shows the physics its layout implies
//! (which pressures are free, which levers are centred, what carries the roll).
//!
//! Every file in `vehicles/` is also loaded and brought to equilibrium, so that none rots.
//!
//! Roll stiffness: the H2 cars are checked against Eqs. 4.3–4.4 from the car's own compiled
//! circuit at its equilibrium (a quasi-static roll of the ports: adiabatic closed gas for the
//! pneumatic H2, the hydraulic system's static state for the hydraulic one); the whole cars
//! are compared through their carbody roll mode (linearised DAE) against a hand formula of the
//! secondary roll stiffness in series with the primary, as in tests/modes.rs. Through the BDF,
//! each equilibrium is a steady state of the monolithic DAE, and a roll kick shows the H2 cars
//! stiffer and better damped in roll than the four-point car (§4.5.3).

use pneumetro_pneumatic::h2::{hydraulic_h2_roll_stiffness, pneumatic_h2_roll_stiffness};
use pneumetro_vehicle::equilibrium::{Equilibrium, EquilibriumOptions, solve_equilibrium};
use pneumetro_vehicle::modes::{ModalAnalysis, modes};
use pneumetro_vehicle::secondary::{PneumaticOptions, PneumaticSecondary};
use pneumetro_vehicle::{BuildOptions, Vehicle, VehicleDae, VehicleSpec};
use std::f64::consts::PI;
use std::path::PathBuf;

const G: f64 = 9.80665;
const P_ATM: f64 = 101325.0;
/// Effective area A_e and its gradient dA_e/dz, Table 4.2.
const A_E: f64 = 0.134;
const DAE_DZ: f64 = -0.352;
/// Carbody mass, Table 4.1.
const CARBODY_KG: f64 = 17000.0;
const GAMMA: f64 = 1.4;

fn vehicles() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../vehicles"))
}

fn car(file: &str, h: Option<f64>) -> VehicleDae<PneumaticSecondary> {
    let spec = VehicleSpec::from_file(&vehicles().join(file)).unwrap();
    let vehicle = Vehicle::build(
        &spec,
        &BuildOptions {
            fix_wheelsets: true,
            ..Default::default()
        },
    )
    .unwrap_or_else(|e| panic!("{file}: {e}"));
    let sec = PneumaticSecondary::from_vehicle(
        &vehicle,
        &PneumaticOptions {
            heat_transfer_w_per_k: h,
        },
    )
    .unwrap_or_else(|e| panic!("{file}: {e}"));
    VehicleDae::new(vehicle, sec)
}

fn equilibrium(dae: &VehicleDae<PneumaticSecondary>, file: &str) -> Equilibrium {
    let eq = solve_equilibrium(dae, &EquilibriumOptions::default())
        .unwrap_or_else(|e| panic!("{file}: {e}"));
    let weight = dae.vehicle().model.total_mass_kg() * G;
    let sum: f64 = eq.wheel_loads.iter().map(|w| w.left_n + w.right_n).sum();
    assert!(
        (sum - weight).abs() < 1e-8 * weight,
        "{file}: Σ Q = {sum} vs {weight}"
    );
    eq
}

fn print_eq(file: &str, dae: &VehicleDae<PneumaticSecondary>, eq: &Equilibrium) {
    for (name, p) in &eq.parameters {
        println!("{file}: {name} = {:.4} bar gauge", (p - P_ATM) / 1e5);
    }
    let v = dae.vehicle();
    for (k, a) in v.air_springs.iter().enumerate() {
        println!(
            "{file}: {} z = {:+.3} mm, F = {:.1} N",
            a.name,
            eq.bellows_z_m[k] * 1e3,
            eq.bellows_force_n[k]
        );
    }
    for (k, l) in v.levers.iter().enumerate() {
        println!("{file}: lever {} = {:+.4} mm", l.name, eq.lever_m[k] * 1e3);
    }
}

/// Gauge pressure of every bellows of the circuit at the equilibrium state.
fn bellows_gauge(dae: &VehicleDae<PneumaticSecondary>, eq: &Equilibrium) -> Vec<(String, f64)> {
    let sec = dae.secondary();
    let c = sec.circuit();
    let y = &eq.y[dae.secondary_offset()..dae.secondary_offset() + c.n_unknowns()];
    let mut inputs = vec![0.0; c.n_inputs()];
    for (k, _) in dae.vehicle().air_springs.iter().enumerate() {
        inputs[c.bellows_z_input(sec.bellows_of(k))] = eq.bellows_z_m[k];
    }
    (0..c.n_chambers())
        .map(|i| {
            (
                c.chamber_name(i).to_string(),
                c.chamber_pressure(i, y, &inputs) - P_ATM,
            )
        })
        .collect()
}

fn roll_mode_hz(m: &ModalAnalysis) -> f64 {
    m.modes
        .iter()
        .find(|md| md.dominant == "carbody.rx")
        .expect("a carbody roll mode")
        .natural_frequency_hz
}

#[test]
fn every_vehicle_file_loads_and_stands_in_static_equilibrium() {
    let mut files: Vec<String> = std::fs::read_dir(vehicles())
        .unwrap()
        .filter_map(|e| {
            let n = e.unwrap().file_name().to_string_lossy().to_string();
            n.ends_with(".toml").then_some(n)
        })
        .collect();
    files.sort();
    assert!(files.len() >= 14, "{files:?}");
    for file in &files {
        let dae = car(file, None);
        let eq = equilibrium(&dae, file);
        print_eq(file, &dae, &eq);
        // every level-controlled or free bellows group is at a positive gauge pressure that
        // carries a share of the carbody of the order of a quarter (Eq. 2.2)
        for (name, p) in &eq.parameters {
            let gauge = p - P_ATM;
            assert!((1.0e5..8.0e5).contains(&gauge), "{file}: {name} {gauge}");
        }
        assert!(eq.report.scaled_residual < 1e-6, "{file}: {:?}", eq.report);
    }
}

/// Rod area of the H2 cylinders (30 mm rod, Tables 4.6–4.7): the net push of a cylinder is
/// A_rod (p − p_a).
fn rod_area_m2() -> f64 {
    PI * 0.03 * 0.03 / 4.0
}

#[test]
fn each_morphology_fixes_its_pressures_by_its_own_valves() {
    // (file, free bellows-group pressures, levers centred by the equilibrium, H2 fill gauge)
    // §4.1.3: four-point, one group per bellows and tank; §4.4.1: two-point, one group per
    // bogie (left and right joined by the additional tank); three-point, one joined bogie and
    // two separate air springs; §4.5: the H2 circuits are closed, their air (or oil) is not a
    // free parameter and pushes with the rod area.
    let cases: [(&str, usize, &[&str], f64); 12] = [
        (
            "metro_reference.toml",
            4,
            &["front_left", "front_right", "rear_left", "rear_right"],
            0.0,
        ),
        ("metro_no_valves.toml", 4, &[], 0.0),
        (
            "metro_diff_valve_to_atmosphere.toml",
            4,
            &["front_left", "front_right", "rear_left", "rear_right"],
            0.0,
        ),
        ("metro_two_point.toml", 2, &["front", "rear"], 0.0),
        ("metro_two_point_no_valves.toml", 2, &[], 0.0),
        (
            "metro_three_point_front.toml",
            3,
            &["front", "rear_left", "rear_right"],
            0.0,
        ),
        (
            "metro_three_point_rear.toml",
            3,
            &["front_left", "front_right", "rear"],
            0.0,
        ),
        ("metro_pneumatic_h2.toml", 2, &["front", "rear"], 3.11e5),
        ("metro_pneumatic_h2_low_stiffness.toml", 2, &[], 3.11e5),
        ("metro_hydraulic_h2.toml", 2, &["front", "rear"], 20.0e5),
        (
            "metro_pipe_ch2.toml",
            4,
            &["front_left", "front_right", "rear_left", "rear_right"],
            0.0,
        ),
        (
            "metro_pipe_ch3.toml",
            4,
            &["front_left", "front_right", "rear_left", "rear_right"],
            0.0,
        ),
    ];
    for (file, n_free, centred, h2_fill) in cases {
        let dae = car(file, None);
        let eq = equilibrium(&dae, file);
        let v = dae.vehicle();
        assert_eq!(eq.parameters.len(), n_free, "{file}: {:?}", eq.parameters);
        let lever_names: Vec<&str> = v.levers.iter().map(|l| l.name.as_str()).collect();
        for name in centred {
            let k = lever_names
                .iter()
                .position(|l| l == name)
                .unwrap_or_else(|| panic!("{file}: no lever {name} in {lever_names:?}"));
            assert!(eq.lever_m[k].abs() < 1e-9, "{file}: lever {name}");
        }
        // the car is symmetric: every air spring at the same stroke, at nominal height when no
        // valve fixes it (without valves the fill is chosen so)
        for z in &eq.bellows_z_m {
            assert!(z.abs() < 1e-6, "{file}: z {z}");
        }
        // Eq. 2.2 at z = 0 with the H2 cylinders' push: A_e (p − p_a) = M_c g / 4 − A_rod p_h2
        let expected = (CARBODY_KG * G / 4.0 - rod_area_m2() * h2_fill) / A_E;
        for (name, p) in &eq.parameters {
            let gauge = p - P_ATM;
            println!(
                "{file}: {name} = {:.4} bar gauge (expected {:.4})",
                gauge / 1e5,
                expected / 1e5
            );
            assert!((gauge / expected - 1.0).abs() < 1e-6, "{file}: {name}");
        }
        // the pneumatic H2 circuits keep their fill (3.11 bar gauge, §4.5.2) at z = 0
        if file.contains("pneumatic_h2") {
            for (n, p) in bellows_gauge(&dae, &eq) {
                if n.starts_with("h2_") {
                    assert!((p - h2_fill).abs() < 1e-3 * h2_fill, "{file}: {n} {p}");
                }
            }
        }
    }
}

#[test]
fn the_differential_valves_of_fig_4_19b_vent_to_the_atmosphere() {
    // Fig. 4.19b: the differential valve exhausts the higher-pressure tank to the atmosphere,
    // (whichever side is higher: one vent per side), so the circuit counts the air each vent
    // exhausts; the reference valve only moves air across
    let exhausts = |file: &str| -> Vec<String> {
        let dae = car(file, None);
        dae.secondary()
            .circuit()
            .log_channels()
            .iter()
            .map(|c| c.name.clone())
            .filter(|n| n.starts_with("differential_valve") && n.ends_with("exhausted_kg"))
            .collect()
    };
    let vented = exhausts("metro_diff_valve_to_atmosphere.toml");
    println!("{vented:?}");
    assert_eq!(vented.len(), 4, "{vented:?}");
    assert!(exhausts("metro_reference.toml").is_empty());
    // the equilibrium is that of the reference car (the valves are closed below 2.25 bar)
    let a = equilibrium(&car("metro_reference.toml", None), "reference");
    let b = equilibrium(&car("metro_diff_valve_to_atmosphere.toml", None), "diff");
    for ((_, pa), (_, pb)) in a.parameters.iter().zip(&b.parameters) {
        assert!((pa - pb).abs() < 1e-6 * pa);
    }
}

/// Lateral position of an H2 port (cylinders at the air springs, b = ±1 m).
fn port_y(name: &str) -> f64 {
    if name.contains("_left") { 1.0 } else { -1.0 }
}

/// Roll moment Σ y F of the H2 cylinders of a pneumatic H2 car rolled by φ from its equilibrium,
/// each H2 circuit compressed adiabatically as one closed gas volume (slow roll, no exchange).
fn pneumatic_h2_moment(dae: &VehicleDae<PneumaticSecondary>, eq: &Equilibrium, phi: f64) -> f64 {
    let sec = dae.secondary();
    let c = sec.circuit();
    let off = dae.secondary_offset();
    let mut y = eq.y[off..off + c.n_unknowns()].to_vec();
    let names: Vec<String> = dae
        .vehicle()
        .air_springs
        .iter()
        .map(|a| a.name.clone())
        .collect();
    let mut inputs = vec![0.0; c.n_inputs()];
    let fill = |inputs: &mut [f64], roll: f64| {
        for (k, n) in names.iter().enumerate() {
            let dz = if n.starts_with("h2_") {
                port_y(n) * roll
            } else {
                0.0
            };
            inputs[c.bellows_z_input(sec.bellows_of(k))] = eq.bellows_z_m[k] + dz;
        }
    };
    let volume = |i: usize, y: &mut [f64], inputs: &[f64]| {
        let (_, u) = c.chamber_unknowns(i);
        let keep = y[u];
        y[u] = 1.0;
        let v = (GAMMA - 1.0) / c.chamber_pressure(i, y, inputs);
        y[u] = keep;
        v
    };
    // circuit a: left compression, right rebound, accumulators a; circuit b: the reverse
    let circuit_of = |n: &str| -> Option<char> {
        if !n.starts_with("h2_") {
            return None;
        }
        Some(
            if n.starts_with("h2_accumulator_a")
                || (n.contains("_left_") && n.ends_with("compression"))
                || (n.contains("_right_") && n.ends_with("rebound"))
            {
                'a'
            } else {
                'b'
            },
        )
    };
    fill(&mut inputs, 0.0);
    let before: Vec<(f64, f64)> = (0..c.n_chambers())
        .map(|i| {
            (
                c.chamber_pressure(i, &y, &inputs),
                volume(i, &mut y, &inputs),
            )
        })
        .collect();
    fill(&mut inputs, phi);
    for circ in ['a', 'b'] {
        let members: Vec<usize> = (0..c.n_chambers())
            .filter(|&i| circuit_of(c.chamber_name(i)) == Some(circ))
            .collect();
        assert_eq!(
            members.len(),
            6,
            "circuit {circ}: 4 cylinder chambers + 2 tanks"
        );
        let p0 = before[members[0]].0;
        let v0: f64 = members.iter().map(|&i| before[i].1).sum();
        let v1: f64 = members.iter().map(|&i| volume(i, &mut y, &inputs)).sum();
        let p1 = p0 * (v0 / v1).powf(GAMMA);
        for &i in &members {
            let v = volume(i, &mut y, &inputs);
            y[c.chamber_unknowns(i).1] = p1 * v / (GAMMA - 1.0);
        }
    }
    names
        .iter()
        .enumerate()
        .filter(|(_, n)| n.starts_with("h2_"))
        .map(|(k, n)| port_y(n) * c.bellows_force(sec.bellows_of(k), &y, &inputs).force_n)
        .sum()
}

#[test]
fn pneumatic_h2_roll_stiffness_follows_eq_4_4_for_both_cases_of_table_4_7() {
    // Table 4.7: (file, bore, V_comp,0, V_reb, V_0 of a circuit's accumulators)
    for (file, bore, vc, vr, v0) in [
        ("metro_pneumatic_h2.toml", 0.250, 2.0e-3, 1.9e-3, 3.5e-3),
        (
            "metro_pneumatic_h2_low_stiffness.toml",
            0.180,
            1.0e-3,
            0.99e-3,
            7.0e-3,
        ),
    ] {
        let dae = car(file, Some(0.0));
        let eq = equilibrium(&dae, file);
        let phi = 1e-4;
        let k = -(pneumatic_h2_moment(&dae, &eq, phi) - pneumatic_h2_moment(&dae, &eq, -phi))
            / (2.0 * phi);
        let a_comp = PI * bore * bore / 4.0;
        let a_reb = a_comp - rod_area_m2();
        // p0 of Eq. 4.4 is the absolute pressure of the gas law
        let p0 = 3.11e5 + P_ATM;
        let eq44 = pneumatic_h2_roll_stiffness(1.0, p0, a_comp, a_reb, GAMMA, v0, vc, vr);
        println!(
            "{file}: K_roll of the H2 cylinders {:.1} kN·m/rad, Eq. 4.4 {:.1} kN·m/rad ({:+.3} %)",
            k / 1e3,
            eq44 / 1e3,
            100.0 * (k / eq44 - 1.0)
        );
        assert!((k / eq44 - 1.0).abs() < 1e-3, "{file}: {k} vs {eq44}");
    }
}

#[test]
fn hydraulic_h2_roll_stiffness_follows_eq_4_3_for_both_cases_of_table_4_6() {
    // Table 4.6: (file, p0 gauge, V_0 per accumulator)
    for (file, p0g, v0) in [
        ("metro_hydraulic_h2.toml", 20.0e5, 0.85e-3),
        ("metro_hydraulic_h2_low_stiffness.toml", 10.0e5, 1.7e-3),
    ] {
        let dae = car(file, None);
        let eq = equilibrium(&dae, file);
        let sec = dae.secondary();
        let c = sec.circuit();
        let names: Vec<String> = dae
            .vehicle()
            .air_springs
            .iter()
            .map(|a| a.name.clone())
            .collect();
        // the hydraulic system's static state at the rolled strokes (oil and gas conserved)
        let moment = |phi: f64| -> f64 {
            let mut inputs = vec![0.0; c.n_inputs()];
            for (k, n) in names.iter().enumerate() {
                let dz = if n.starts_with("h2_") {
                    port_y(n) * phi
                } else {
                    0.0
                };
                inputs[c.bellows_z_input(sec.bellows_of(k))] = eq.bellows_z_m[k] + dz;
            }
            let mut ws = c.workspace();
            let mut y = vec![0.0; c.n_unknowns()];
            let mut yp = vec![0.0; c.n_unknowns()];
            c.initial_state(&inputs, &mut ws, &mut y, &mut yp).unwrap();
            names
                .iter()
                .enumerate()
                .filter(|(_, n)| n.starts_with("h2_"))
                .map(|(k, n)| port_y(n) * c.bellows_force(sec.bellows_of(k), &y, &inputs).force_n)
                .sum()
        };
        let phi = 1e-4;
        let k = -(moment(phi) - moment(-phi)) / (2.0 * phi);
        let a_comp = PI * 0.09 * 0.09 / 4.0;
        let a_reb = a_comp - rod_area_m2();
        let eq43 = hydraulic_h2_roll_stiffness(1.0, p0g + P_ATM, a_comp, a_reb, GAMMA, v0);
        println!(
            "{file}: K_roll {:.1} kN·m/rad, Eq. 4.3 {:.1} kN·m/rad ({:+.3} %)",
            k / 1e3,
            eq43 / 1e3,
            100.0 * (k / eq43 - 1.0)
        );
        // Eq. 4.3 neglects the oil compliance in series with the gas (β = 1.5 GPa): a little
        // below it
        assert!(
            k < eq43 && (k / eq43 - 1.0).abs() < 5e-3,
            "{file}: {k} vs {eq43}"
        );
    }
}

/// Lower eigenfrequency (Hz) of the carbody sway–roll pair (tests/modes.rs): lateral spring
/// k a height h below the centre of mass, roll stiffness K_rot, weight M g on the springs.
fn coupled_lower(k: f64, h: f64, k_rot: f64, m: f64, i: f64) -> f64 {
    let (k11, k12, k22) = (k, k * h, k * h * h + k_rot - m * G * h);
    let a = m * i;
    let b = -(k11 * i + k22 * m);
    let c = k11 * k22 - k12 * k12;
    ((-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a)).sqrt() / (2.0 * PI)
}

fn series(a: f64, b: f64) -> f64 {
    1.0 / (1.0 / a + 1.0 / b)
}

#[test]
fn roll_modes_of_the_cars_without_valves_follow_their_roll_stiffness() {
    // Adiabatic (h_eq = 0) linearised cars on fixed wheelsets. Per bogie secondary roll
    // stiffness at b = 1 m with p the bellows pressure:
    //   separate bellows+tank (four-point): 2 k_s, k_s = γ p A_e²/(V_b + V_t) − (p − p_a) dA_e/dz;
    //   joined left–right (two-point, three-point connected bogie): only the area term
    //     −2 (p − p_a) dA_e/dz (no volume change in roll);
    //   anti-roll bar K_α = (l/a)² K_β (Eq. 4.1); pneumatic H2 Eq. 4.4 split over both bogies;
    // in series with the primary 4 k_pz b², per car the sum over the bogies. The formula
    // neglects the bogies' mass and the primary/secondary coupling (5–6 % on the frequency, as
    // in tests/modes.rs).
    let (ksy, kpy, kpz) = (500.0e3, 4.5e6, 1.0e6);
    let tilt = 0.38f64 * 0.38 / (4.0 * kpz);
    let ky = 2.0 / (1.0 / (2.0 * ksy) + 1.0 / (4.0 * kpy) + tilt);
    let mut freq = std::collections::HashMap::new();
    for file in [
        "metro_no_valves.toml",
        "metro_two_point_no_valves.toml",
        "metro_three_point_front.toml",
        "metro_three_point_rear.toml",
        "metro_pneumatic_h2_low_stiffness.toml",
    ] {
        let dae = car(file, Some(0.0));
        let eq = equilibrium(&dae, file);
        let gauge = eq.parameters[0].1 - P_ATM;
        let p = gauge + P_ATM;
        let separate = 2.0 * (GAMMA * p * A_E * A_E / (14.9e-3 + 27.0e-3) - gauge * DAE_DZ);
        let joined = -2.0 * gauge * DAE_DZ;
        let bar = (1.0f64 / 0.3).powi(2) * 33.0e3;
        let a_comp = PI * 0.18 * 0.18 / 4.0;
        let h2 = pneumatic_h2_roll_stiffness(
            1.0,
            3.11e5 + P_ATM,
            a_comp,
            a_comp - rod_area_m2(),
            GAMMA,
            7.0e-3,
            1.0e-3,
            0.99e-3,
        );
        let (front, rear) = match file {
            "metro_no_valves.toml" => (separate, separate),
            "metro_two_point_no_valves.toml" => (joined + bar, joined + bar),
            "metro_three_point_front.toml" => (joined, separate),
            "metro_three_point_rear.toml" => (separate, joined),
            _ => (joined + h2 / 2.0, joined + h2 / 2.0),
        };
        let k_rot = series(front, 4.0 * kpz) + series(rear, 4.0 * kpz);
        let hand = coupled_lower(ky, 0.8, k_rot, CARBODY_KG, 35.0e3);
        let m = modes(&dae, &eq).unwrap();
        let f = roll_mode_hz(&m);
        println!(
            "{file}: roll {f:.4} Hz, hand {hand:.4} Hz ({:+.1} %), K_roll per car {:.0} kN·m/rad",
            100.0 * (f / hand - 1.0),
            k_rot / 1e3
        );
        assert!((f / hand - 1.0).abs() < 0.06, "{file}: {f} vs {hand}");
        freq.insert(file, f);
    }
    // §4.4.2 (Fig. 4.23): the three-point car rolls more than the four- and two-point cars,
    // and the side of the connection does not matter
    let three = freq["metro_three_point_front.toml"];
    assert!((three / freq["metro_three_point_rear.toml"] - 1.0).abs() < 1e-3);
    assert!(three < freq["metro_no_valves.toml"] && three < freq["metro_two_point_no_valves.toml"]);
}

#[test]
fn every_morphology_rests_at_its_equilibrium_in_the_monolithic_dae() {
    // The equilibrium of each car is a steady state of the whole DAE (mechanics, air, oil,
    // hydraulic junction constraints) through the project's BDF: 2 s without excitation.
    use pneumetro_dae::{Bdf, SolverOptions, Tolerance};
    use pneumetro_experiment::experiments::loading::passenger_load::absolute_tolerances;
    for file in [
        "metro_no_valves.toml",
        "metro_diff_valve_to_atmosphere.toml",
        "metro_two_point.toml",
        "metro_three_point_front.toml",
        "metro_pneumatic_h2.toml",
        "metro_hydraulic_h2.toml",
        "metro_pipe_ch2.toml",
        "metro_pipe_ch3.toml",
    ] {
        let dae = car(file, None);
        let eq = equilibrium(&dae, file);
        let rtol = 1e-6;
        let atol = absolute_tolerances(&dae, &eq.y, rtol);
        let mut solver = Bdf::new(
            &dae,
            SolverOptions::with_tolerances(rtol, Tolerance::PerComponent(atol)),
        )
        .unwrap();
        solver.init(0.0, &eq.y, &eq.yp).unwrap();
        dae.init_modes(0.0, &eq.y, solver.workspace_mut()).unwrap();
        solver
            .solve_to(2.0)
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        let nv = dae.vehicle().model.nv();
        let drift = (0..nv)
            .map(|k| (solver.y()[k] - eq.y[k]).abs())
            .fold(0.0, f64::max);
        println!(
            "{file}: max |q(2 s) − q_eq| = {drift:.2e}; {}",
            solver.stats()
        );
        assert!(drift < 1e-7, "{file}: drift {drift}");
    }
}

#[test]
fn a_roll_kick_is_resisted_as_the_roll_stiffness_of_each_morphology_says() {
    // Carbody given a roll rate of 0.02 rad/s at its equilibrium, 3 s of free motion, adiabatic
    // (h_eq = 0). The first roll peak scales as φ̇₀/ω_roll: the H2 cars, designed to match the
    // two-point car's 132 kN·m bars (§4.4.3, §4.5.1–4.5.2), roll less than the four-point car
    // without valves (the dead band of their centre valves is not reached: a roll moves the
    // traverse centre by nothing), the three-point car more (§4.4.2); every motion decays.
    // (The anti-roll bar's rods are constraints: a kick of the carbody alone is not a
    // consistent initial state for the two-point car, hence not here.) The H2 lines damp the
    // roll: the remaining amplitude after 2 s relative to the first peak is smaller.
    use pneumetro_dae::{Bdf, SolverOptions, Tolerance};
    use pneumetro_experiment::experiments::loading::passenger_load::absolute_tolerances;
    let mut peaks = std::collections::HashMap::new();
    let mut decay = std::collections::HashMap::new();
    for file in [
        "metro_no_valves.toml",
        "metro_three_point_front.toml",
        "metro_pneumatic_h2.toml",
        "metro_hydraulic_h2.toml",
    ] {
        let dae = car(file, Some(0.0));
        let eq = equilibrium(&dae, file);
        let names = dae.unknown_names();
        let rx = names.iter().position(|n| n == "carbody.rx").unwrap();
        let rate = names.iter().position(|n| n == "carbody.rx.rate").unwrap();
        let mut y0 = eq.y.clone();
        let mut yp0 = eq.yp.clone();
        y0[rate] = 0.02;
        yp0[rx] = 0.02;
        let rtol = 1e-6;
        let atol = absolute_tolerances(&dae, &y0, rtol);
        let mut solver = Bdf::new(
            &dae,
            SolverOptions::with_tolerances(rtol, Tolerance::PerComponent(atol)),
        )
        .unwrap();
        solver.init(0.0, &y0, &yp0).unwrap();
        dae.init_modes(0.0, &y0, solver.workspace_mut()).unwrap();
        let (mut peak, mut late) = (0.0f64, 0.0f64);
        for k in 1..=300 {
            let t = k as f64 * 0.01;
            solver
                .solve_to(t)
                .unwrap_or_else(|e| panic!("{file} at {t} s: {e}"));
            let phi = (solver.y()[rx] - eq.y[rx]).abs();
            peak = peak.max(phi);
            if t > 2.0 {
                late = late.max(phi);
            }
        }
        println!(
            "{file}: first-second peak roll {:.3} mrad, after 2 s {:.3} mrad; {}",
            peak * 1e3,
            late * 1e3,
            solver.stats()
        );
        assert!(late < peak, "{file}: the roll does not decay");
        peaks.insert(file, peak);
        decay.insert(file, late / peak);
    }
    // §4.5.3: "the oscillations are more rapidly damped with the H2 configurations, especially
    // with the hydraulic version"
    assert!(decay["metro_pneumatic_h2.toml"] < decay["metro_no_valves.toml"]);
    assert!(decay["metro_hydraulic_h2.toml"] < decay["metro_pneumatic_h2.toml"]);
    let four = peaks["metro_no_valves.toml"];
    for stiff in ["metro_pneumatic_h2.toml", "metro_hydraulic_h2.toml"] {
        assert!(peaks[stiff] < four, "{stiff}: {} vs {four}", peaks[stiff]);
    }
    assert!(peaks["metro_three_point_front.toml"] > four);
}
