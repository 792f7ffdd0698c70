//! Energy of the coupled mechanics and air: the car with every damper off and air springs made
//! of closed adiabatic bellows (no tank, no valve, no orifice: no pneumatic loss), with
//! A_e = dV_b/dz so that the bellows are conservative. The air-spring port delivers F ż to the
//! plates and the air loses p dV/dt, so E = E_mech + Σ (U + p_a V_b) is conserved
//! (Eqs. 2.2, 2.11 with no flow and no heat): a check of the assembly's power consistency.

use pneumetro_dae::{Bdf, Dae, SolverOptions, Tolerance};
use pneumetro_multibody::mechanical_energy;
use pneumetro_vehicle::equilibrium::{EquilibriumOptions, solve_equilibrium};
use pneumetro_vehicle::secondary::{PneumaticOptions, PneumaticSecondary};
use pneumetro_vehicle::spec::PneumaticEntry;
use pneumetro_vehicle::{BuildOptions, Vehicle, VehicleDae, VehicleSpec};
use std::path::PathBuf;

const CIRCUIT: &str = r#"
name = "closed adiabatic bellows"
[initial]
gauge_pressure_pa = 3.0e5
"#;

fn bellows(name: &str) -> String {
    format!(
        "\n[[chamber]]\nname = \"{name}\"\nkind = \"bellows\"\nvolume_m3 = 41.9e-3\nvolume_gradient_m2 = 0.135\neffective_area_m2 = 0.135\neffective_area_gradient_m = 0.0\nheat_transfer = {{ model = \"adiabatic\" }}\n"
    )
}

#[test]
fn undamped_car_on_closed_adiabatic_bellows_conserves_energy() {
    let path = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    ));
    let mut spec = VehicleSpec::from_file(&path).unwrap();
    for b in &mut spec.bushings {
        b.damping_n_s_per_m = [0.0; 3];
    }
    let mut text = CIRCUIT.to_string();
    for n in ["front_left", "front_right", "rear_left", "rear_right"] {
        text.push_str(&bellows(n));
    }
    spec.pneumatic = Some(PneumaticEntry {
        circuit_file: None,
        circuit: Some(text.parse().unwrap()),
    });
    let vehicle = Vehicle::build(
        &spec,
        &BuildOptions {
            fix_wheelsets: true,
            ..Default::default()
        },
    )
    .unwrap();
    let sec = PneumaticSecondary::from_vehicle(&vehicle, &PneumaticOptions::default()).unwrap();
    let dae = VehicleDae::new(vehicle, sec);
    let eq = solve_equilibrium(&dae, &EquilibriumOptions::default()).unwrap();
    let model = &dae.vehicle().model;
    let so = dae.secondary_offset();
    let p_a = dae.secondary().circuit().ambient().pressure_pa;
    let energy = |y: &[f64], ws: &mut <VehicleDae<PneumaticSecondary> as Dae>::Workspace| -> f64 {
        dae.ports(0.0, y, ws).unwrap();
        let l = dae.layout().lambda;
        let mut e = mechanical_energy(model, &ws.data, 0.0, &ws.inputs, &y[l..l + model.nc()]);
        e += dae.secondary().circuit().stored_energy_j(&y[so..]);
        e +=
            ws.z.iter()
                .map(|z| p_a * (41.9e-3 + 0.135 * z))
                .sum::<f64>();
        e
    };
    let mut ws = dae.workspace();
    let tree = model.tree();
    let cb = tree.body(tree.id("carbody").unwrap()).v_offset;
    let mut y0 = eq.y.clone();
    y0[cb + 2] -= 0.010;
    y0[cb + 3] += 0.004;
    y0[cb + 4] -= 0.002;
    let e_eq = energy(&eq.y, &mut ws);
    let e0 = energy(&y0, &mut ws);
    let mut opts = SolverOptions::with_tolerances(1e-9, Tolerance::Scalar(1e-11));
    opts.atol = Tolerance::PerComponent(
        pneumetro_experiment::experiments::loading::passenger_load::absolute_tolerances(
            &dae, &y0, 1e-9,
        )
        .iter()
        .map(|a| a.min(1e-9))
        .collect(),
    );
    let mut solver = Bdf::new(&dae, opts).unwrap();
    solver.init(0.0, &y0, &eq.yp).unwrap();
    dae.init_modes(0.0, &y0, solver.workspace_mut()).unwrap();
    let _ = e_eq;
    let mut worst = 0.0f64;
    // scale: the largest kinetic energy reached, i.e. the energy going back and forth between
    // the masses and the air (the perturbed start keeps the air state of the equilibrium)
    let mut kinetic_max = 0.0f64;
    for k in 1..=200 {
        solver.solve_to(0.05 * k as f64).unwrap();
        let y = solver.y().to_vec();
        worst = worst.max((energy(&y, &mut ws) - e0).abs());
        kinetic_max = kinetic_max.max(pneumetro_multibody::kinetic_energy(model, &ws.data));
    }
    println!(
        "largest kinetic energy {kinetic_max:.3} J; max |E − E0| over 10 s = {worst:.3e} J ({:.2e} relative); {}",
        worst / kinetic_max,
        solver.stats()
    );
    // the air holds U ≈ 1.7e5 J integrated at rtol 1e-9: the drift is at that level
    let u_air = dae.secondary().circuit().stored_energy_j(&eq.y[so..]);
    println!(
        "internal energy of the air {u_air:.0} J (drift {:.1e} of it)",
        worst / u_air
    );
    assert!(kinetic_max > 50.0);
    assert!(worst < 1e-7 * u_air && worst < 1e-4 * kinetic_max);
}
