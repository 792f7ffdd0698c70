//! The double-acting pneumatic cylinder ("double cushion", thesis §4.5.2) and the pneumatic H2
//! circuit of Fig. 4.30 / Table 4.7: chamber areas and volumes, the pair's force, and the roll
//! stiffness of a slow adiabatic roll against Eq. 4.4 for both stiffness cases.

mod prescribed;

use pneumetro_dae::{Bdf, SolverOptions, Tolerance};
use pneumetro_pneumatic::Circuit;
use pneumetro_pneumatic::h2::pneumatic_h2_roll_stiffness;
use prescribed::Prescribed;

const P_ATM: f64 = 101_325.0;
const P0_GAUGE: f64 = 3.1e5;

/// Table 4.7 cases: (bore, compression volume, rebound volume, V0 of each circuit's accumulators).
/// The low-stiffness rebound volume is printed 9.9 dm³ in the table; with A_reb/A_comp = 0.97 and
/// V_comp,0 = 1.0 dm³ it is read 0.99 dm³ (the high case has 1.9 for 2.0).
const LOW: (f64, f64, f64, f64) = (0.180, 1.0e-3, 0.99e-3, 7.0e-3);
const HIGH: (f64, f64, f64, f64) = (0.250, 2.0e-3, 1.9e-3, 3.5e-3);

/// The circuit of Fig. 4.30: per circuit and bogie one accumulator tank (V0/2), joined to the
/// compression chamber of one side and the rebound chamber of the other by 2 m lines of 26 mm,
/// the two tanks of a circuit joined by the 10 m front–rear line. Adiabatic.
fn h2_text(case: (f64, f64, f64, f64)) -> String {
    let (bore, vc, vr, v0) = case;
    let mut s = String::from("name = \"pneumatic H2 (Table 4.7)\"\n");
    for c in ["fl", "fr", "rl", "rr"] {
        s += &format!(
            "[[double_acting_cylinder]]\nname = \"{c}\"\nbore_diameter_m = {bore}\nrod_diameter_m = 0.030\ncompression_volume_m3 = {vc}\nrebound_volume_m3 = {vr}\ninitial_gauge_pressure_pa = {P0_GAUGE}\n"
        );
    }
    let pipe = |name: &str, from: &str, to: &str, len: f64| {
        format!(
            "[[pipe]]\nname = \"{name}\"\nfrom = \"{from}\"\nto = \"{to}\"\nmodel = \"incompressible-differential\"\nlength_m = {len}\ndiameter_m = 0.026\nroughness_m = 0.15e-3\n"
        )
    };
    for (circ, comp_side, reb_side) in [("a", 'l', 'r'), ("b", 'r', 'l')] {
        for bogie in ['f', 'r'] {
            let tank = format!("acc_{circ}_{bogie}");
            s += &format!(
                "[[chamber]]\nname = \"{tank}\"\nkind = \"tank\"\nvolume_m3 = {}\ninitial_gauge_pressure_pa = {P0_GAUGE}\n",
                0.5 * v0
            );
            s += &pipe(
                &format!("line_{bogie}{comp_side}_c"),
                &format!("{bogie}{comp_side}_compression"),
                &tank,
                2.0,
            );
            s += &pipe(
                &format!("line_{bogie}{reb_side}_r"),
                &format!("{bogie}{reb_side}_rebound"),
                &tank,
                2.0,
            );
        }
        s += &pipe(
            &format!("line_{circ}_front_rear"),
            &format!("acc_{circ}_f"),
            &format!("acc_{circ}_r"),
            10.0,
        );
    }
    s
}

fn side(c: &Circuit, b: usize) -> f64 {
    if c.bellows_name(b).as_bytes()[1] == b'l' {
        1.0
    } else {
        -1.0
    }
}

#[test]
fn cylinder_chambers_have_the_areas_and_volumes_of_table_4_7() {
    // Table 4.7: A_comp 25.4e-3 / 49.1e-3 m², A_reb 24.7e-3 / 48.4e-3 m²
    for (case, a_comp_t, a_reb_t) in [(LOW, 25.4e-3, 24.7e-3), (HIGH, 49.1e-3, 48.4e-3)] {
        let c = Circuit::from_toml_str(&h2_text(case), "h2.toml").unwrap();
        assert_eq!(c.n_bellows(), 8);
        let mut ws = c.workspace();
        let mut y = vec![0.0; c.n_unknowns()];
        let mut yp = vec![0.0; c.n_unknowns()];
        let mut inputs = vec![0.0; c.n_inputs()];
        c.initial_state(&inputs, &mut ws, &mut y, &mut yp).unwrap();
        let gauge = P0_GAUGE;
        let f = |b: usize, y: &[f64], i: &[f64]| c.bellows_force(b, y, i).force_n;
        let comp = c.bellows_index("fl_compression").unwrap();
        let reb = c.bellows_index("fl_rebound").unwrap();
        let (a_comp, a_reb) = (f(comp, &y, &inputs) / gauge, -f(reb, &y, &inputs) / gauge);
        println!(
            "bore {} m: A_comp {a_comp:.4e} m² (table {a_comp_t:.2e}), A_reb {a_reb:.4e} m² (table {a_reb_t:.2e})",
            case.0
        );
        assert!((a_comp - a_comp_t).abs() < 0.05e-3 && (a_reb - a_reb_t).abs() < 0.05e-3);
        // the pair pushes with the rod area only
        let rod = std::f64::consts::PI * 0.03f64.powi(2) / 4.0;
        assert!(((a_comp - a_reb) - rod).abs() < 1e-12);
        // volumes V_comp,0 + A_comp z and V_reb,0 − A_reb z (negative rebound gradient, §4.5.2)
        let vol = |name: &str, i: &[f64], ws: &mut _| {
            let mut out = vec![0.0; c.log_channels().len()];
            c.log_values(0.0, &y, i, ws, &mut out).unwrap();
            out[c.log_channel_index(&format!("{name}.volume_m3")).unwrap()]
        };
        assert!((vol("fl_compression", &inputs, &mut ws) - case.1).abs() < 1e-15);
        inputs[c.bellows_z_input(comp)] = 0.01;
        inputs[c.bellows_z_input(reb)] = 0.01;
        assert!((vol("fl_compression", &inputs, &mut ws) - (case.1 + 0.01 * a_comp)).abs() < 1e-12);
        assert!((vol("fl_rebound", &inputs, &mut ws) - (case.2 - 0.01 * a_reb)).abs() < 1e-12);
    }
}

#[test]
fn slow_adiabatic_roll_stiffness_follows_eq_4_4() {
    for (label, case) in [("low", LOW), ("high", HIGH)] {
        let c = Circuit::from_toml_str(&h2_text(case), "h2.toml").unwrap();
        let phi_max = 1e-3;
        // smooth ramp to φ_max over 2 s, then held
        let phi = move |t: f64| -> (f64, f64) {
            let s = (t / 2.0).min(1.0);
            let ds = if t < 2.0 { 0.5 } else { 0.0 };
            (
                phi_max * s * s * (3.0 - 2.0 * s),
                phi_max * 6.0 * s * (1.0 - s) * ds,
            )
        };
        let dae = Prescribed::new(
            c,
            Box::new(move |c: &Circuit, b: usize, t: f64| {
                let (p, pd) = phi(t);
                (side(c, b) * p, side(c, b) * pd)
            }),
        );
        let c = &dae.c;
        let mut ws = c.workspace();
        let mut y0 = vec![0.0; c.n_unknowns()];
        let mut yp0 = vec![0.0; c.n_unknowns()];
        c.initial_state(&vec![0.0; c.n_inputs()], &mut ws, &mut y0, &mut yp0)
            .unwrap();
        let m0 = c.stored_mass_kg(&y0);
        let rtol = 1e-7;
        let atol: Vec<f64> = c.unknown_scales(&y0).iter().map(|s| rtol * s).collect();
        let mut solver = Bdf::new(
            &dae,
            SolverOptions::with_tolerances(rtol, Tolerance::PerComponent(atol)),
        )
        .unwrap();
        solver.init(0.0, &y0, &yp0).unwrap();
        solver.solve_to(4.0).unwrap();
        let y = solver.y().to_vec();
        let mut inputs = vec![0.0; c.n_inputs()];
        dae.inputs(4.0, &mut inputs);
        let moment: f64 = (0..c.n_bellows())
            .map(|b| side(c, b) * c.bellows_force(b, &y, &inputs).force_n)
            .sum();
        let k = -moment / phi_max;
        let (bore, vc, vr, v0) = case;
        let a_comp = std::f64::consts::PI * bore * bore / 4.0;
        let a_reb = a_comp - std::f64::consts::PI * 0.03f64.powi(2) / 4.0;
        let eq44 =
            pneumatic_h2_roll_stiffness(1.0, P0_GAUGE + P_ATM, a_comp, a_reb, 1.4, v0, vc, vr);
        let drift = (c.stored_mass_kg(&y) - m0).abs() / m0;
        println!(
            "{label} stiffness: K_roll {:.1} kN·m/rad, Eq. 4.4 {:.1} kN·m/rad ({:+.2} %); air drift {drift:.1e}; {}",
            k / 1e3,
            eq44 / 1e3,
            100.0 * (k / eq44 - 1.0),
            solver.stats()
        );
        assert!((k / eq44 - 1.0).abs() < 0.02, "{k} vs {eq44}");
        assert!(drift < 1e-12, "{drift}");
    }
}

fn compile_err(text: &str) -> String {
    Circuit::from_toml_str(text, "bad_cyl.toml")
        .unwrap_err()
        .to_string()
}

#[test]
fn bad_cylinder_input_is_refused_with_the_field_and_range() {
    let base = h2_text(HIGH);
    let e = compile_err(&base.replacen("rod_diameter_m = 0.030", "rod_diameter_m = 0.3", 1));
    assert!(
        e.contains("bad_cyl.toml")
            && e.contains("`fl`")
            && e.contains("rod_diameter_m")
            && e.contains("< bore_diameter_m"),
        "{e}"
    );
    let e = compile_err(&base.replacen(
        "rebound_volume_m3 = 0.0019",
        "rebound_volume_m3 = -0.0019",
        1,
    ));
    assert!(e.contains("rebound_volume_m3") && e.contains("> 0"), "{e}");
    // the cylinder itself is not a node: its chambers are
    let e = compile_err(&base.replacen("from = \"fl_compression\"", "from = \"fl\"", 1));
    assert!(
        e.contains("unknown node `fl`") && e.contains("fl_compression"),
        "{e}"
    );
    // a chamber named like one of the expanded chambers
    let e = compile_err(
        &(base + "[[chamber]]\nname = \"rr_rebound\"\nkind = \"tank\"\nvolume_m3 = 1e-3\n"),
    );
    assert!(
        e.contains("`rr_rebound`") && e.contains("used twice"),
        "{e}"
    );
}
