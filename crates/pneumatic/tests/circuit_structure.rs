//! Structure of compiled circuits without time integration: unknown layout, sparsity pattern
//! against finite differences, conservation of mass and energy by construction, bellows force
//! derivatives, valve zones.

mod common;

use common::{FULL_CIRCUIT, Rng};
use pneumetro_pneumatic::Circuit;
use pneumetro_pneumatic::circuit::Column;

fn perturbed_state(
    c: &Circuit,
    rng: &mut Rng,
) -> (Vec<f64>, Vec<f64>, pneumetro_pneumatic::CircuitWorkspace) {
    let n = c.n_unknowns();
    let mut inputs = vec![0.0; c.n_inputs()];
    for (i, name) in c.input_names().iter().enumerate() {
        inputs[i] = if name.ends_with("lever_m") {
            0.01 * (rng.next() - 0.5) * 4.0
        } else {
            0.02 * (rng.next() - 0.5)
        };
    }
    let mut ws = c.workspace();
    let mut y = vec![0.0; n];
    let mut yp = vec![0.0; n];
    c.initial_state(&inputs, &mut ws, &mut y, &mut yp).unwrap();
    for (i, name) in c.unknown_names().iter().enumerate() {
        if name.ends_with("mass_flow_kg_per_s") {
            y[i] = 0.02 * (rng.next() - 0.5);
        } else if name.ends_with("_kg") && !name.contains("supplied") && !name.contains("exhausted")
        {
            y[i] *= 1.0 + 0.05 * (rng.next() - 0.5);
        } else if name.ends_with("energy_j") || name.ends_with("temperature_k") {
            y[i] *= 1.0 + 0.03 * (rng.next() - 0.5);
        }
    }
    (y, inputs, ws)
}

#[test]
fn layout_of_the_full_circuit() {
    let c = Circuit::from_toml_str(FULL_CIRCUIT, "full.toml").unwrap();
    // 6 chambers × (M, U) + 1 wall; 2 differential flows; 5-cell pipe: 3·5 + 1;
    // accounting: lv.supply, lv.exhaust, sv, leak, check; energy accounting 6 × 2.
    assert_eq!(c.n_chambers(), 6);
    assert_eq!(c.n_unknowns(), 12 + 1 + 2 + 16 + 5 + 12);
    assert_eq!(c.n_bellows(), 3);
    assert_eq!(c.n_inputs(), 2 * 3 + 1);
    assert_eq!(c.lever_input("lever_l"), Some(6));
    // Zones: lv supply/exhaust, sv, dv a→b / b→a, check valve.
    assert_eq!(c.num_roots(), 6);
    for name in [
        "lv.supply",
        "lv.exhaust",
        "sv",
        "dv.a_to_b",
        "dv.b_to_a",
        "check",
        "leak",
        "pipe_m",
    ] {
        assert!(c.element_index(name).is_some(), "{name}");
    }
    assert!(c.log_channel_index("bellows_l.force_n").is_some());
    assert!(c.log_channel_index("pipe_m.cell2.pressure_pa").is_some());
    assert!(c.log_channel_index("lv.supply.supplied_kg").is_some());
    assert!(c.log_channel_index("lv.exhaust.exhausted_kg").is_some());
}

/// Every dependency of every residual row found by finite differences is in the declared pattern.
#[test]
fn pattern_covers_finite_difference_dependencies() {
    let c = Circuit::from_toml_str(FULL_CIRCUIT, "full.toml").unwrap();
    let n = c.n_unknowns();
    let mut declared = std::collections::HashSet::new();
    for &(r, col) in c.pattern_entries() {
        declared.insert((r, col));
    }
    let mut rng = Rng(0x9e3779b97f4a7c15);
    for trial in 0..4 {
        let (y, inputs, mut ws) = perturbed_state(&c, &mut rng);
        // Open every zone so that every flow law is active.
        let all_open = vec![1i8; c.num_roots()];
        c.handle_roots(&all_open, &mut ws);
        let mut f0 = vec![0.0; n];
        c.rhs(0.0, &y, &inputs, &mut ws, &mut f0).unwrap();
        let mut check = |col: Column, y2: &[f64], in2: &[f64]| {
            let mut f1 = vec![0.0; n];
            c.rhs(0.0, y2, in2, &mut ws, &mut f1).unwrap();
            for r in 0..n {
                let d = (f1[r] - f0[r]).abs();
                if d > 1e-12 * (1.0 + f0[r].abs()) {
                    assert!(
                        declared.contains(&(r, col)),
                        "trial {trial}: row {} depends on {col:?} ({})",
                        c.unknown_names()[r],
                        d
                    );
                }
            }
        };
        for j in 0..n {
            let mut y2 = y.clone();
            y2[j] += 1e-6 * (1.0 + y[j].abs());
            check(Column::Unknown(j), &y2, &inputs);
        }
        for k in 0..c.n_inputs() {
            let mut in2 = inputs.clone();
            in2[k] += 1e-5;
            check(Column::Input(k), &y, &in2);
        }
    }
}

/// Mass is a linear invariant: Σ dM/dt over chambers and pipe cells equals supplied − exhausted
/// rates exactly, for any state (Eq. 2.10 with antisymmetric element flows).
#[test]
fn mass_balance_closes_by_construction() {
    let c = Circuit::from_toml_str(FULL_CIRCUIT, "full.toml").unwrap();
    let n = c.n_unknowns();
    let mut rng = Rng(12345);
    for _ in 0..20 {
        let (y, inputs, mut ws) = perturbed_state(&c, &mut rng);
        let mut f = vec![0.0; n];
        c.rhs(0.0, &y, &inputs, &mut ws, &mut f).unwrap();
        // d/dt of stored mass, supplied and exhausted by linearity.
        let stored_rate = c.stored_mass_kg(&f);
        let supplied_rate = c.air_supplied_kg(&f);
        let exhausted_rate = c.air_exhausted_kg(&f);
        let scale: f64 = f
            .iter()
            .filter(|v| v.abs() < 10.0)
            .map(|v| v.abs())
            .fold(0.0, f64::max);
        assert!(
            (stored_rate - supplied_rate + exhausted_rate).abs() < 1e-14 * scale.max(1e-3),
            "{stored_rate} {supplied_rate} {exhausted_rate}"
        );
    }
}

/// Closed adiabatic circuit with upstream entry temperature: Σ dU/dt + Σ p dV/dt = 0 exactly
/// (energy balance of Eq. 2.11), whatever the losses.
#[test]
fn energy_balance_closes_for_adiabatic_upstream_flows() {
    let text = r#"
[initial]
pressure_pa = 4.0e5
[options]
energy_accounting = true
[[chamber]]
name = "b"
kind = "bellows"
volume_m3 = 11.6e-3
volume_gradient_m2 = 0.13
effective_area_m2 = 0.13
[[chamber]]
name = "t1"
kind = "tank"
volume_m3 = 27e-3
initial_temperature_k = 320.0
[[chamber]]
name = "t2"
kind = "tank"
volume_m3 = 5e-3
initial_pressure_pa = 3e5
[[pipe]]
name = "p1"
from = "b"
to = "t1"
model = "incompressible-algebraic"
length_m = 1.0
diameter_m = 0.018
total_loss_coefficient = 1.98
[[pipe]]
name = "p2"
from = "t1"
to = "t2"
model = "discretised"
length_m = 2.0
diameter_m = 0.01
friction_factor = 0.03
cells = 4
[[orifice]]
name = "o"
from = "t2"
to = "b"
model = "iso6358"
conductance_m3_per_s_pa = 3e-8
"#;
    let c = Circuit::from_toml_str(text, "closed.toml").unwrap();
    let mut rng = Rng(777);
    for _ in 0..10 {
        let (y, inputs, mut ws) = perturbed_state(&c, &mut rng);
        let mut f = vec![0.0; c.n_unknowns()];
        c.rhs(0.0, &y, &inputs, &mut ws, &mut f).unwrap();
        let du = c.stored_energy_j(&f);
        let (dw, dq) = c.work_and_heat_j(&f).unwrap();
        assert_eq!(dq, 0.0);
        assert!(
            (du + dw).abs() < 1e-9 * (du.abs() + dw.abs()).max(1.0),
            "dU/dt = {du}, dW/dt = {dw}"
        );
        assert!(c.stored_mass_kg(&f).abs() < 1e-16);
    }
}

/// Eq. 2.2 and its derivatives against finite differences.
#[test]
fn bellows_force_and_derivatives() {
    let c = Circuit::from_toml_str(FULL_CIRCUIT, "full.toml").unwrap();
    let mut rng = Rng(99);
    let (y, inputs, _) = perturbed_state(&c, &mut rng);
    for b in 0..c.n_bellows() {
        let f = c.bellows_force(b, &y, &inputs);
        let ch = c.bellows_chamber(b);
        let p = c.chamber_pressure(ch, &y, &inputs);
        assert!(p > 1e5);
        let zi = c.bellows_z_input(b);
        let h = 1e-7;
        let mut ip = inputs.clone();
        ip[zi] += h;
        let mut im = inputs.clone();
        im[zi] -= h;
        let fd_z =
            (c.bellows_force(b, &y, &ip).force_n - c.bellows_force(b, &y, &im).force_n) / (2.0 * h);
        assert!(
            (fd_z - f.d_force_d_z).abs() < 1e-5 * fd_z.abs().max(1.0),
            "{fd_z} vs {}",
            f.d_force_d_z
        );
        let mut yp = y.clone();
        let hu = 1e-3;
        yp[f.energy_unknown] += hu;
        let fd_u = (c.bellows_force(b, &yp, &inputs).force_n - f.force_n) / hu;
        assert!((fd_u - f.d_force_d_energy).abs() < 1e-6 * fd_u.abs());
    }
    // Linear bellows at rest at z = 0: F = A_e0 (p0 − p_a).
    let mut ws = c.workspace();
    let mut y0 = vec![0.0; c.n_unknowns()];
    let mut yp0 = vec![0.0; c.n_unknowns()];
    let inputs = vec![0.0; c.n_inputs()];
    c.initial_state(&inputs, &mut ws, &mut y0, &mut yp0)
        .unwrap();
    let f = c.bellows_force(0, &y0, &inputs).force_n;
    assert!((f - 0.134 * (4.0e5 - 101_325.0)).abs() < 1e-6 * f);
    // Rod-side cylinder chamber pulls.
    let cyl = c.bellows_index("cyl").unwrap();
    assert!(c.bellows_force(cyl, &y0, &inputs).force_n < 0.0);
}

/// Dead-band edges and set points become zone thresholds; flags follow the root signs.
#[test]
fn valve_zones_follow_the_lever() {
    let c = Circuit::from_toml_str(FULL_CIRCUIT, "full.toml").unwrap();
    let info = c.root_info();
    let supply = info.iter().position(|r| r.element == "lv.supply").unwrap();
    let exhaust = info.iter().position(|r| r.element == "lv.exhaust").unwrap();
    let safety = info.iter().position(|r| r.element == "sv").unwrap();
    let mut ws = c.workspace();
    let n = c.n_unknowns();
    let mut y = vec![0.0; n];
    let mut yp = vec![0.0; n];
    let mut inputs = vec![0.0; c.n_inputs()];
    let lever = c.lever_input("lever_l").unwrap();
    c.initial_state(&inputs, &mut ws, &mut y, &mut yp).unwrap();
    let mut g = vec![0.0; c.num_roots()];
    for (e, s_open, x_open, sv_open) in [
        (0.0, false, false, false),
        (0.004, true, false, false),
        (-0.004, false, true, false),
        (-0.015, false, true, true),
    ] {
        inputs[lever] = e;
        c.roots(&y, &inputs, &mut ws, &mut g);
        assert_eq!(g[supply] > 0.0, s_open, "lever {e}");
        assert_eq!(g[exhaust] > 0.0, x_open, "lever {e}");
        assert_eq!(g[safety] > 0.0, sv_open, "lever {e}");
    }
    assert!((g[supply] - (-0.015 - 0.003)).abs() < 1e-15);
    // Supply flow only when open; air supplied counted.
    inputs[lever] = 0.01;
    c.update_modes(&y, &inputs, &mut ws);
    let mut f = vec![0.0; n];
    c.rhs(0.0, &y, &inputs, &mut ws, &mut f).unwrap();
    let e = c.element_index("lv.supply").unwrap();
    let q = ws.element_flow(e);
    assert!(q > 1e-3, "admission flow {q}");
    assert!(
        (c.air_supplied_kg(&f) - q - ws.element_flow(c.element_index("check").unwrap())).abs()
            < 1e-15
    );
    let mut fired = vec![0i8; c.num_roots()];
    fired[supply] = -1;
    assert!(c.handle_roots(&fired, &mut ws));
    c.rhs(0.0, &y, &inputs, &mut ws, &mut f).unwrap();
    assert_eq!(ws.element_flow(e), 0.0);
}

/// Helpers for equilibrium searches: a chamber set to (p, T) reads back (p, T); pipes settle
/// between their ends.
#[test]
fn chamber_state_and_settled_pipes() {
    let c = Circuit::from_toml_str(FULL_CIRCUIT, "full.toml").unwrap();
    let mut rng = Rng(5);
    let (mut y, inputs, mut ws) = perturbed_state(&c, &mut rng);
    let tl = c.chamber_index("tank_l").unwrap();
    let tm = c.chamber_index("tank_m").unwrap();
    c.set_chamber_state(tl, 5.0e5, 300.0, &inputs, &mut y);
    c.set_chamber_state(tm, 4.0e5, 290.0, &inputs, &mut y);
    assert!((c.chamber_pressure(tl, &y, &inputs) / 5.0e5 - 1.0).abs() < 1e-14);
    assert!((c.chamber_temperature(tl, &y) - 300.0).abs() < 1e-10);
    let b = c.bellows_index("bellows_l").unwrap();
    let v = c.chamber_volume_m3(c.bellows_chamber(b), &inputs);
    assert!((v - (14.9e-3 + 0.135 * inputs[c.bellows_z_input(b)])).abs() < 1e-15);
    c.settle_pipes(&mut y, &inputs);
    let mut logs = vec![0.0; c.log_channels().len()];
    c.log_values(0.0, &y, &inputs, &mut ws, &mut logs).unwrap();
    let cell = |k: usize| {
        logs[c
            .log_channel_index(&format!("pipe_m.cell{k}.pressure_pa"))
            .unwrap()]
    };
    // 5 cells between 5 bar and 4 bar: centres at 0.1, 0.3, … of the length.
    for k in 0..5 {
        let expected = 5.0e5 - 1.0e5 * (k as f64 + 0.5) / 5.0;
        assert!(
            (cell(k) / expected - 1.0).abs() < 1e-12,
            "cell {k}: {}",
            cell(k)
        );
    }
    assert_eq!(
        logs[c.log_channel_index("pipe_m.mass_flow_a_kg_per_s").unwrap()],
        0.0
    );
}
