//! Physical validation of the rig model against published values.

use nalgebra::Complex;
use pneumetro_identify::model::air::MU_AIR;
use pneumetro_identify::model::predict::predict_sine;
use pneumetro_identify::model::{LineGeometry, Numerics, RigParameters, RigSetup};

/// Thesis Table 2.1 parameters (V_b0 11.6 dm³, dV_b/dz 0.13 m², A_e 0.13 m², dA_e/dz 0,
/// V_t 27 dm³, 1 m pipe of 18 mm, p0 = 4 bar absolute, 293 K).
fn table_2_1(h: f64, tank: bool) -> (RigSetup, RigParameters) {
    let mut p = RigParameters::baseline(1);
    p.v_b0_m3 = 0.0116;
    p.dvb_dz_m2 = 0.13;
    p.ae0_m2 = 0.13;
    p.dae_dz_m = 0.0;
    p.h_bellows_w_per_k = h;
    p.h_tank_w_per_k = h;
    p.line_loss = vec![1.98]; // thesis Table 2.4
    let line = LineGeometry {
        length_m: 1.0,
        diameter_m: 0.018,
        index: 0,
    };
    // The thesis adds half the pipe volume to each chamber in Table 2.2's formula implicitly
    // through V_b0 + V_t; remove it here so the chambers hold exactly 11.6 and 27 dm³.
    let half = 0.5 * line.volume_m3();
    if tank {
        p.v_b0_m3 -= half;
    }
    let setup = RigSetup {
        ambient_pa: 1.0e5,
        ambient_k: 293.0,
        tank: tank.then_some((0.027 - half, line)),
        p0_gauge_pa: 3.0e5,
        line_viscosity_pa_s: MU_AIR,
        vent: None,
    };
    (setup, p)
}

fn stiffness(setup: &RigSetup, p: &RigParameters, f: f64) -> Complex<f64> {
    let r = predict_sine(
        setup,
        p,
        Numerics::model(),
        Complex::new(0.0, -1e-4),
        f,
        4,
        8,
    )
    .unwrap();
    r.stiffness.unwrap().value()
}

/// Thesis Table 2.2: adiabatic bellows-tank 245 kN/m, bellows only 816 kN/m; isothermal
/// 175 and 583 kN/m (Eqs. 2.6–2.7). Small amplitude (0.1 mm), h = 0 at 0.2 Hz for the
/// adiabatic values, h = 10³ W/K at 0.02 Hz (ωτ ≈ 0.005) for the isothermal ones. Tolerance 1 %.
#[test]
fn quasi_static_stiffness_matches_table_2_2() {
    for (h, f, tank, expected) in [
        (0.0, 0.2, true, 245e3),
        (0.0, 0.2, false, 816e3),
        (1e3, 0.02, true, 175e3),
        (1e3, 0.02, false, 583e3),
    ] {
        let (s, p) = table_2_1(h, tank);
        let k = stiffness(&s, &p, f);
        assert!(
            (k.norm() / expected - 1.0).abs() < 0.01,
            "h={h} tank={tank}: |K| = {:.0}, Table 2.2: {expected}",
            k.norm()
        );
    }
}

/// Identification reference §1.4 table [calc]: V₁ = 60 L, V₂ = 100 L, d = 25 mm,
/// A_e = 0.2 m², 5 bar abs, 10 m pipe: the lumped pipe has one |K| peak near 1.98 Hz; the
/// distributed pipe adds one near 17.5 Hz (≈ c/2L). We check that the distributed model's
/// |K| peaks between 15 and 19 Hz while the lumped one decreases monotonically there.
#[test]
fn distributed_pipe_shows_the_second_resonance_of_a_long_pipe() {
    let mut p = RigParameters::baseline(1);
    p.v_b0_m3 = 0.060;
    p.dvb_dz_m2 = 0.2;
    p.ae0_m2 = 0.2;
    p.dae_dz_m = 0.0;
    p.h_bellows_w_per_k = 0.0;
    p.h_tank_w_per_k = 0.0;
    p.line_loss = vec![0.5];
    let line = LineGeometry {
        length_m: 10.0,
        diameter_m: 0.025,
        index: 0,
    };
    let setup = RigSetup {
        ambient_pa: 1.0e5,
        ambient_k: 293.0,
        tank: Some((0.100, line)),
        p0_gauge_pa: 4.0e5,
        line_viscosity_pa_s: MU_AIR,
        vent: None,
    };
    let freqs: Vec<f64> = (0..9).map(|i| 13.0 + i as f64).collect();
    let mut dist = p.clone();
    dist.pipe_distributed_fraction = 1.0;
    let kd: Vec<f64> = freqs
        .iter()
        .map(|&f| stiffness(&setup, &dist, f).norm())
        .collect();
    let kl: Vec<f64> = freqs
        .iter()
        .map(|&f| stiffness(&setup, &p, f).norm())
        .collect();
    let imax = (0..kd.len())
        .max_by(|&a, &b| kd[a].partial_cmp(&kd[b]).unwrap())
        .unwrap();
    assert!(
        freqs[imax] >= 15.0 && freqs[imax] <= 19.0 && imax > 0 && imax < kd.len() - 1,
        "distributed |K| = {kd:?}"
    );
    assert!(
        kl.windows(2).all(|w| w[1] <= w[0] * 1.001),
        "lumped |K| = {kl:?}"
    );
}

/// The slow-test step of the fitted model (up to `dt_max_samples_s` = 20 ms, held below a
/// fifth of the inverse line loss and oscillation rates) is as accurate as the 4 ms steps of
/// the sine dwells: an 18 mm step in 0.25 s on the bench short line (1.35 m, 13.7 mm,
/// ξ = 18) with the tank, sampled at 20 Hz and held 60 s, against 0.25 ms steps: the largest
/// pressure deviation (at the ramp) no worse than 1.5× that of 4 ms steps (measured: 85 Pa
/// against 64 Pa in the bellows, 32 against 24 Pa in the tank, where one 1 s window mean of
/// the bench's step tests scatters by ≥ 45 Pa).
#[test]
fn slow_test_steps_match_fine_steps() {
    use pneumetro_identify::model::predict::simulate_samples_gas;
    let mut p = RigParameters::baseline(1);
    p.v_b0_m3 = 0.015;
    p.dvb_dz_m2 = 0.14;
    p.h_bellows_w_per_k = 9.0;
    p.h_tank_w_per_k = 5.0;
    p.line_loss = vec![18.0];
    let setup = RigSetup {
        ambient_pa: 101_300.0,
        ambient_k: 294.4,
        tank: Some((
            0.024,
            LineGeometry {
                length_m: 1.35,
                diameter_m: 0.0137,
                index: 0,
            },
        )),
        p0_gauge_pa: 3.0e5,
        line_viscosity_pa_s: MU_AIR,
        vent: None,
    };
    let t: Vec<f64> = (0..1300).map(|k| k as f64 * 0.05).collect();
    let z: Vec<f64> = t
        .iter()
        .map(|&t| -0.018 * ((t - 2.0) / 0.25).clamp(0.0, 1.0))
        .collect();
    let with_dt = |dt: f64| Numerics {
        dt_max_samples_s: dt,
        ..Numerics::model()
    };
    let a = simulate_samples_gas(&setup, &p, Numerics::model(), &t, &z).unwrap();
    let b = simulate_samples_gas(&setup, &p, with_dt(2.5e-4), &t, &z).unwrap();
    let c = simulate_samples_gas(&setup, &p, with_dt(4e-3), &t, &z).unwrap();
    let dev = |u: &[f64], v: &[f64]| {
        u.iter()
            .zip(v)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let (db, dt) = (
        dev(&a.p_bellows_pa, &b.p_bellows_pa),
        dev(&a.p_tank_pa, &b.p_tank_pa),
    );
    let (cb, ct) = (
        dev(&c.p_bellows_pa, &b.p_bellows_pa),
        dev(&c.p_tank_pa, &b.p_tank_pa),
    );
    eprintln!(
        "largest deviation: bellows {db:.3} Pa, tank {dt:.3} Pa (4 ms steps: {cb:.3}, {ct:.3} Pa)"
    );
    assert!(
        db <= 1.5 * cb.max(1.0) && dt <= 1.5 * ct.max(1.0),
        "bellows {db} Pa, tank {dt} Pa (4 ms steps: {cb}, {ct} Pa)"
    );
}
