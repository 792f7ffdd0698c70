//! The hydraulic H2 system of thesis Fig. 4.29 / Table 4.6 as a circuit block: index-1 junction
//! pressures, the quasi-static roll stiffness of Eq. 4.3 from the static state, and a run with
//! prescribed cylinder strokes through the BDF in which the junction constraint holds to the
//! solver tolerance and the oil mass is conserved to round-off.

mod prescribed;

use pneumetro_dae::{Bdf, SolverOptions, Tolerance, VarKind};
use pneumetro_pneumatic::Circuit;
use pneumetro_pneumatic::h2::hydraulic_h2_roll_stiffness;
use prescribed::Prescribed;

const P_ATM: f64 = 101_325.0;

/// The H2 circuits of Fig. 4.29 with the low-stiffness parameters of Table 4.6 (p0 = 10 bar,
/// V0 = 1.7 dm³, bore 90 mm, rod 30 mm, lines 12 mm: 6 m to the cylinders, 0.85 m to the
/// accumulators); each circuit joins the left compression and right rebound chambers (or the
/// reverse) of both bogies at a junction in the carbody centre.
fn h2_text(p0_gauge: f64, v0: f64) -> String {
    let mut s = format!(
        r#"
name = "hydraulic H2 (Table 4.6)"
[hydraulic]
fill_gauge_pressure_pa = {p0_gauge}
fluid = {{ density_kg_per_m3 = 860.0, bulk_modulus_pa = 1.5e9, kinematic_viscosity_m2_per_s = 32e-6 }}
"#
    );
    for c in ["fl", "fr", "rl", "rr"] {
        s += &format!(
            "[[hydraulic.cylinder]]\nname = \"{c}\"\nbore_diameter_m = 0.090\nrod_diameter_m = 0.030\ncompression_volume_m3 = 0.4e-3\nrebound_volume_m3 = 0.4e-3\n"
        );
    }
    for (circ, comp, reb) in [
        ("a", ["fl", "rl"], ["fr", "rr"]),
        ("b", ["fr", "rr"], ["fl", "rl"]),
    ] {
        s += &format!(
            "[[hydraulic.accumulator]]\nname = \"acc_{circ}\"\ngas_volume_m3 = {v0}\n[[hydraulic.junction]]\nname = \"centre_{circ}\"\n"
        );
        s += &format!(
            "[[hydraulic.line]]\nname = \"line_acc_{circ}\"\nfrom = \"centre_{circ}\"\nto = \"acc_{circ}\"\nlength_m = 0.85\ndiameter_m = 0.012\nloss_coefficient = 1.0\n"
        );
        for (cyl, side) in comp
            .iter()
            .map(|c| (c, "compression"))
            .chain(reb.iter().map(|c| (c, "rebound")))
        {
            s += &format!(
                "[[hydraulic.line]]\nname = \"line_{cyl}_{side}\"\nfrom = \"{cyl}_{side}\"\nto = \"centre_{circ}\"\nlength_m = 6.0\ndiameter_m = 0.012\nloss_coefficient = 2.0\n"
            );
        }
    }
    s
}

/// Lateral position of each port's cylinder (left +1 m, right −1 m).
fn port_y(c: &Circuit, b: usize) -> f64 {
    if c.bellows_name(b).as_bytes()[1] == b'l' {
        1.0
    } else {
        -1.0
    }
}

/// Inputs for a carbody roll φ about x (z = y φ at each cylinder, b = 1 m) and a roll rate.
fn roll_inputs(c: &Circuit, phi: f64, phi_dot: f64, inputs: &mut [f64]) {
    for b in 0..c.n_bellows() {
        inputs[c.bellows_z_input(b)] = port_y(c, b) * phi;
        inputs[c.bellows_zdot_input(b)] = port_y(c, b) * phi_dot;
    }
}

#[test]
fn junction_pressures_are_index_1_unknowns_and_oil_chambers_are_force_ports() {
    let c = Circuit::from_toml_str(&h2_text(10e5, 1.7e-3), "h2.toml").unwrap();
    let h = c.hydraulic().unwrap();
    let kinds: Vec<(String, VarKind)> = c
        .unknown_names()
        .iter()
        .cloned()
        .zip(c.var_kinds().iter().copied())
        .collect();
    for (n, k) in &kinds {
        let junction = n.starts_with("centre_");
        assert_eq!(*k == VarKind::Algebraic, junction, "{n}: {k:?}");
    }
    assert_eq!(h.junction_names(), ["centre_a", "centre_b"]);
    // eight oil chambers as moving chambers (force ports), two inputs each
    assert_eq!(c.n_bellows(), 8);
    assert_eq!(c.n_inputs(), 16);
    let mut ws = c.workspace();
    let mut y = vec![0.0; c.n_unknowns()];
    let mut yp = vec![0.0; c.n_unknowns()];
    let inputs = vec![0.0; c.n_inputs()];
    c.initial_state(&inputs, &mut ws, &mut y, &mut yp).unwrap();
    // at the fill, F = A_s (p0 − p_a): bore area on the compression side, −annulus on the rebound
    let a_comp = std::f64::consts::PI * 0.09f64.powi(2) / 4.0;
    let a_reb = a_comp - std::f64::consts::PI * 0.03f64.powi(2) / 4.0;
    for b in 0..c.n_bellows() {
        let f = c.bellows_force(b, &y, &inputs);
        let a = if c.bellows_name(b).ends_with("compression") {
            a_comp
        } else {
            -a_reb
        };
        assert!(
            (f.force_n - a * 10e5).abs() < 1e-6,
            "{}: {}",
            c.bellows_name(b),
            f.force_n
        );
        assert_eq!(f.energy_unknown, c.bellows_force_unknown(b));
    }
    // Table 4.6 quotes A_comp = 6.4e-3 m², A_reb = 5.7e-3 m²
    assert!((a_comp - 6.4e-3).abs() < 0.05e-3 && (a_reb - 5.7e-3).abs() < 0.05e-3);
    // the static state is a rest point: differential rates and junction rows vanish
    let mut r = vec![0.0; c.n_unknowns()];
    c.residual(
        0.0,
        &y,
        &vec![0.0; c.n_unknowns()],
        &inputs,
        &mut ws,
        &mut r,
    )
    .unwrap();
    let scales = c.unknown_scales(&y);
    for (i, ri) in r.iter().enumerate() {
        assert!(
            ri.abs() < 1e-9 * scales[i].max(1.0),
            "{}: {ri}",
            c.unknown_names()[i]
        );
    }
}

/// Roll moment M_x = Σ y F of the static state at roll φ.
fn static_moment(c: &Circuit, phi: f64) -> f64 {
    let mut ws = c.workspace();
    let mut y = vec![0.0; c.n_unknowns()];
    let mut yp = vec![0.0; c.n_unknowns()];
    let mut inputs = vec![0.0; c.n_inputs()];
    roll_inputs(c, phi, 0.0, &mut inputs);
    c.initial_state(&inputs, &mut ws, &mut y, &mut yp).unwrap();
    (0..c.n_bellows())
        .map(|b| port_y(c, b) * c.bellows_force(b, &y, &inputs).force_n)
        .sum()
}

#[test]
fn static_roll_stiffness_follows_eq_4_3_for_both_cases_of_table_4_6() {
    // Table 4.6: low stiffness p0 = 10 bar, V0 = 1.7 dm³; high stiffness p0 = 20 bar, V0 = 0.85 dm³.
    // p0 is read as gauge; Eq. 4.3 takes the absolute pressure of the gas law.
    let mut ks = Vec::new();
    for (p0g, v0) in [(10e5, 1.7e-3), (20e5, 0.85e-3)] {
        let c = Circuit::from_toml_str(&h2_text(p0g, v0), "h2.toml").unwrap();
        let phi = 1e-4;
        let k = -(static_moment(&c, phi) - static_moment(&c, -phi)) / (2.0 * phi);
        let a_comp = std::f64::consts::PI * 0.09f64.powi(2) / 4.0;
        let a_reb = a_comp - std::f64::consts::PI * 0.03f64.powi(2) / 4.0;
        let eq43 = hydraulic_h2_roll_stiffness(1.0, p0g + P_ATM, a_comp, a_reb, 1.4, v0);
        println!(
            "p0 = {} bar gauge, V0 = {} dm³: K_roll static {:.1} kN·m/rad, Eq. 4.3 {:.1} kN·m/rad ({:+.3} %)",
            p0g / 1e5,
            v0 * 1e3,
            k / 1e3,
            eq43 / 1e3,
            100.0 * (k / eq43 - 1.0)
        );
        // the oil compliance (β = 1.5 GPa, 1.6 dm³ per circuit) in series with the gas lowers the
        // stiffness by about 0.1 %; Eq. 4.3 neglects it
        assert!(k < eq43 && (k / eq43 - 1.0).abs() < 5e-3, "{k} vs {eq43}");
        ks.push(k);
    }
    // twice the pressure on half the volume: four times the stiffness, as K_β 33 → 132 kN·m (§4.4.3)
    let ratio = ks[1] / ks[0];
    assert!((ratio - 4.0 * 21.01325 / 22.02650).abs() < 0.02, "{ratio}");
}

#[test]
fn prescribed_roll_keeps_the_junction_balance_and_the_oil_mass() {
    let c = Circuit::from_toml_str(&h2_text(10e5, 1.7e-3), "h2.toml").unwrap();
    // 1.5 Hz roll of 10 mrad amplitude (10 mm at the cylinders), ramped in over the first period
    fn roll(t: f64) -> (f64, f64) {
        let w = 2.0 * std::f64::consts::PI * 1.5;
        let ramp = (t * 1.5).min(1.0);
        let dramp = if t * 1.5 < 1.0 { 1.5 } else { 0.0 };
        (
            0.01 * ramp * (w * t).sin(),
            0.01 * (ramp * w * (w * t).cos() + dramp * (w * t).sin()),
        )
    }
    let dae = Prescribed::new(
        c,
        Box::new(|c: &Circuit, b: usize, t: f64| {
            let (phi, phi_dot) = roll(t);
            (port_y(c, b) * phi, port_y(c, b) * phi_dot)
        }),
    );
    let c = &dae.c;
    let mut ws = c.workspace();
    let mut y0 = vec![0.0; c.n_unknowns()];
    let mut yp0 = vec![0.0; c.n_unknowns()];
    c.initial_state(&vec![0.0; c.n_inputs()], &mut ws, &mut y0, &mut yp0)
        .unwrap();
    let h = c.hydraulic().unwrap();
    let oil0 = h.oil_mass_kg(&y0);
    let rtol = 1e-6;
    let atol: Vec<f64> = c.unknown_scales(&y0).iter().map(|s| rtol * s).collect();
    let flow_atol = (0..h.line_names().len())
        .map(|k| {
            atol[c
                .unknown_names()
                .iter()
                .position(|n| n == &format!("{}.mass_flow_kg_per_s", h.line_names()[k]))
                .unwrap()]
        })
        .fold(0.0, f64::max);
    let mut solver = Bdf::new(
        &dae,
        SolverOptions::with_tolerances(rtol, Tolerance::PerComponent(atol)),
    )
    .unwrap();
    solver.init(0.0, &y0, &yp0).unwrap();
    let (mut worst, mut q_max, mut oil_drift) = (0.0f64, 0.0f64, 0.0f64);
    let mut p_range = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 1..=100 {
        solver.solve_to(k as f64 * 0.02).unwrap();
        let y = solver.y();
        for j in 0..2 {
            worst = worst.max(h.junction_imbalance(j, y).abs());
        }
        for k in 0..h.line_names().len() {
            q_max = q_max.max(h.line_flow(k, y).abs());
        }
        oil_drift = oil_drift.max((h.oil_mass_kg(y) - oil0).abs() / oil0);
        let pa = h.pressure(h.node("acc_a").unwrap(), y, &[]);
        p_range = (p_range.0.min(pa), p_range.1.max(pa));
    }
    println!(
        "max |Σ q| at the junctions {worst:.2e} kg/s (flow atol {flow_atol:.1e}, max |q| {q_max:.3} kg/s); oil drift {oil_drift:.1e}; accumulator a {:.2}–{:.2} bar; {}",
        p_range.0 / 1e5,
        p_range.1 / 1e5,
        solver.stats()
    );
    // the roll moves oil: 2 (A_comp + A_reb) b φ̇ ≈ 2 · 12e-3 · 0.094 m³/s · 860 kg/m³ in the cylinder lines
    assert!(q_max > 0.3, "{q_max}");
    assert!(p_range.1 > 11.5e5 && p_range.0 < 10.5e5, "{p_range:?}");
    // Σ q stays at zero to the solver's flow tolerance
    assert!(worst < flow_atol, "{worst} vs {flow_atol}");
    // oil masses and accumulator volumes are linear invariants: conserved to round-off
    assert!(oil_drift < 1e-12, "{oil_drift}");
}

fn compile_err(text: &str) -> String {
    Circuit::from_toml_str(text, "bad_h2.toml")
        .unwrap_err()
        .to_string()
}

#[test]
fn bad_hydraulic_input_names_the_file_the_component_the_field_and_the_range() {
    let base = h2_text(10e5, 1.7e-3);
    // non-physical bulk modulus
    for beta in ["-1.0", "0.0", "1.0e12"] {
        let e = compile_err(&base.replace(
            "bulk_modulus_pa = 1.5e9",
            &format!("bulk_modulus_pa = {beta}"),
        ));
        assert!(
            e.contains("bad_h2.toml")
                && e.contains("bulk_modulus_pa")
                && e.contains("1e6 <= β <= 1e10"),
            "{e}"
        );
    }
    // negative volumes
    let e = compile_err(&base.replacen(
        "compression_volume_m3 = 0.4e-3",
        "compression_volume_m3 = -0.4e-3",
        1,
    ));
    assert!(
        e.contains("`fl`") && e.contains("compression_volume_m3") && e.contains("> 0"),
        "{e}"
    );
    let e = compile_err(&base.replacen("gas_volume_m3 = 0.0017", "gas_volume_m3 = -1e-3", 1));
    assert!(
        e.contains("`acc_a`") && e.contains("gas_volume_m3") && e.contains("> 0"),
        "{e}"
    );
    // a rod as wide as the bore
    let e = compile_err(&base.replacen("rod_diameter_m = 0.030", "rod_diameter_m = 0.090", 1));
    assert!(
        e.contains("rod_diameter_m") && e.contains("< bore_diameter_m"),
        "{e}"
    );
    // unknown port
    let e = compile_err(&base.replacen("to = \"acc_a\"", "to = \"acc_x\"", 1));
    assert!(
        e.contains("`line_acc_a`")
            && e.contains("`to`")
            && e.contains("`acc_x`")
            && e.contains("acc_a"),
        "{e}"
    );
    // a junction with one line
    let e = compile_err(
        &(base.clone()
            + "[[hydraulic.junction]]\nname = \"lonely\"\n[[hydraulic.line]]\nname = \"stub\"\nfrom = \"lonely\"\nto = \"acc_a\"\nlength_m = 1.0\ndiameter_m = 0.01\n"),
    );
    assert!(
        e.contains("`lonely`") && e.contains("at least two lines"),
        "{e}"
    );
    // no fill pressure
    let e = compile_err(&base.replace("fill_gauge_pressure_pa = 1000000", ""));
    assert!(
        e.contains("fill_gauge_pressure_pa") && e.contains("required"),
        "{e}"
    );
    // an unknown field
    let e = compile_err(&base.replace("rod_diameter_m = 0.030", "rod_diameter_mm = 30.0"));
    assert!(
        e.contains("bad_h2.toml") && e.contains("rod_diameter_mm"),
        "{e}"
    );
    // a hydraulic name taken by an air chamber
    let e =
        compile_err(&(base + "[[chamber]]\nname = \"acc_b\"\nkind = \"tank\"\nvolume_m3 = 1e-3\n"));
    assert!(e.contains("`acc_b`") && e.contains("used twice"), "{e}");
}
