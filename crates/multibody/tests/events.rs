//! A switched bumpstop through the BDF integrator (MultibodyDae): a mass in free fall onto a
//! stop beyond its clearance. The contact event must be located at t = √(2c/g) (free fall over
//! the clearance c), the rebound is elastic (the mass comes back to its release height), and the
//! contact lasts half a period of the contact spring, π √(m/k). Undamped, the stop's force is
//! zero at the clearance and the switches keep the BDF history (`ContinueSwitched`); damped,
//! the force jumps and the model re-initialises its accelerations (and multipliers) itself.

use pneumetro_dae::{Bdf, Dae, SolveOutcome, SolverOptions, Tolerance};
use pneumetro_multibody::constraints::DistanceConstraint;
use pneumetro_multibody::forces::{Bumpstop, BumpstopLaw, PointPair};
use pneumetro_multibody::spatial::{Pose, Vec3};
use pneumetro_multibody::*;

/// A switched vertical bumpstop between the ground and `body`: compression clearance `c` (m),
/// stiffness `k` (N/m), damping `d` (N·s/m).
fn ground_stop(body: BodyId, c: f64, k: f64, d: f64) -> Box<Bumpstop> {
    Box::new(Bumpstop {
        name: "stop".into(),
        points: PointPair {
            a: BodyPoint::new(BodyId::GROUND, Vec3::zeros()),
            b: BodyPoint::new(body, Vec3::zeros()),
        },
        axis: Vec3::z(),
        reference_m: Vec3::zeros(),
        compression_clearance_m: c,
        extension_clearance_m: 1.0,
        stiffness_n_per_m: k,
        damping_n_s_per_m: d,
        law: BumpstopLaw::Switched,
    })
}

#[test]
fn drop_onto_a_switched_bumpstop() {
    let (m, k, c, g) = (
        100.0,
        1.0e6,
        0.02,
        pneumetro_multibody::model::STANDARD_GRAVITY,
    );
    let mut tb = TreeBuilder::new();
    tb.add(BodySpec::rigid(
        "mass",
        "ground",
        Joint::Prismatic { axis: Vec3::z() },
        Pose::IDENTITY,
        m,
        [1.0, 1.0, 1.0],
    ));
    let mut mb = ModelBuilder::new(tb.build().unwrap());
    let body = mb.tree().id("mass").unwrap();
    mb.add_force(ground_stop(body, c, k, 0.0));
    let dae = MultibodyDae::new(mb.build().unwrap(), Vec::new());
    let mut opts = SolverOptions::with_tolerances(1e-10, Tolerance::Scalar(1e-12));
    opts.return_on_events = true;
    let mut solver = Bdf::new(&dae, opts).unwrap();
    // released at rest at z = 0 (free), gravity pulls it down
    solver.init(0.0, &[0.0, 0.0], &[0.0, -g]).unwrap();
    let mut events: Vec<(f64, i8)> = Vec::new();
    let mut z_max_after: f64 = f64::NEG_INFINITY;
    let t_free = (2.0 * c / g).sqrt();
    let t_contact = std::f64::consts::PI * (m / k).sqrt();
    let t_end = 2.0 * t_free + t_contact + 0.01;
    let n = (t_end / 1e-4) as usize;
    for i in 1..=n {
        let t_out = i as f64 * 1e-4;
        while let SolveOutcome::Event { t, .. } = solver.solve_to(t_out).unwrap() {
            events.push((t, solver.workspace().modes[0]));
        }
        if events.len() >= 2 {
            z_max_after = z_max_after.max(solver.y()[0]);
        }
    }
    println!(
        "events {events:?}; free fall {t_free:.9} s, contact {t_contact:.9} s; peak after rebound {z_max_after:.3e} m; {}",
        solver.stats()
    );
    assert!(events.len() >= 2, "{events:?}");
    // zero force at the clearance: both switches continuous, no re-initialisation
    let stats = solver.stats();
    assert_eq!(stats.continuous_switches, stats.events, "{stats}");
    assert_eq!((stats.restarts, stats.event_ic_failures), (0, 0), "{stats}");
    assert_eq!(dae.root_names().len(), 2);
    // contact starts after the free fall over the clearance, in compression mode
    assert!(
        (events[0].0 - t_free).abs() < 1e-7,
        "contact at {} vs {t_free}",
        events[0].0
    );
    assert_eq!(events[0].1, -1);
    // and ends half a contact period later (the linear spring preloaded by the weight:
    // x'' = −(k/m)(x + c) − g, released at x = −c with the free-fall speed)
    let v0 = g * t_free;
    let w = (k / m).sqrt();
    let x_eq = -g / (w * w); // static sag below the contact point
    // x(τ) = x_eq (1 − cos wτ) − (v0/w) sin wτ relative to the contact point
    let dt_contact = events[1].0 - events[0].0;
    let x = |s: f64| x_eq * (1.0 - (w * s).cos()) - v0 / w * (w * s).sin();
    assert!(
        x(dt_contact).abs() < 1e-8,
        "separation at {dt_contact} s, x = {}",
        x(dt_contact)
    );
    assert_eq!(events[1].1, 0);
    // elastic: back up to the release height
    assert!(z_max_after.abs() < 1e-6, "peak {z_max_after}");
}

/// A mass (or two masses joined by a rigid vertical rod, a GGL index-2 state with one
/// multiplier) on a prismatic joint above a switched stop with clearance `c`.
fn drop_model(m: f64, k: f64, d: f64, c: f64, rod_mass: Option<f64>) -> MultibodyDae {
    let mut tb = TreeBuilder::new();
    tb.add(BodySpec::rigid(
        "mass",
        "ground",
        Joint::Prismatic { axis: Vec3::z() },
        Pose::IDENTITY,
        m,
        [1.0, 1.0, 1.0],
    ));
    if let Some(m2) = rod_mass {
        tb.add(BodySpec::rigid(
            "upper",
            "ground",
            Joint::Prismatic { axis: Vec3::z() },
            Pose::translation(Vec3::new(0.0, 0.0, 1.0)),
            m2,
            [1.0, 1.0, 1.0],
        ));
    }
    let mut mb = ModelBuilder::new(tb.build().unwrap());
    let body = mb.tree().id("mass").unwrap();
    if rod_mass.is_some() {
        let upper = mb.tree().id("upper").unwrap();
        mb.add_constraint(Box::new(DistanceConstraint {
            name: "rod".into(),
            a: BodyPoint::new(body, Vec3::zeros()),
            b: BodyPoint::new(upper, Vec3::zeros()),
            length_m: 1.0,
        }));
    }
    mb.add_force(ground_stop(body, c, k, d));
    MultibodyDae::new(mb.build().unwrap(), Vec::new())
}

/// State right after each handled event: (t, mode, y).
type EventLog = Vec<(f64, i8, Vec<f64>)>;

/// Releases the model at rest at z = 0 and integrates to `t_end` at tight tolerances.
fn drop_run(dae: &MultibodyDae, t_end: f64) -> (EventLog, pneumetro_dae::SolverStats) {
    let g = pneumetro_multibody::model::STANDARD_GRAVITY;
    let n = dae.dim();
    let nv = dae.model().nv();
    let mut opts = SolverOptions::with_tolerances(1e-10, Tolerance::Scalar(1e-12));
    opts.return_on_events = true;
    let mut solver = Bdf::new(dae, opts).unwrap();
    let y0 = vec![0.0; n];
    let mut yp0 = vec![0.0; n];
    for i in 0..nv {
        yp0[nv + i] = -g;
    }
    solver.init(0.0, &y0, &yp0).unwrap();
    let mut events = Vec::new();
    let steps = (t_end / 1e-4).ceil() as usize;
    for i in 1..=steps {
        let t_out = i as f64 * 1e-4;
        while let SolveOutcome::Event { t, .. } = solver.solve_to(t_out).unwrap() {
            events.push((t, solver.workspace().modes[0], solver.y().to_vec()));
        }
    }
    (events, solver.stats())
}

/// With contact damping d the stop's force jumps by d |ż| when it touches (thesis §4.1.2 stops
/// with a Kelvin–Voigt contact): the handler re-initialises v' and λ itself, the solver's own
/// initialisation never runs (and never fails), and the motion follows the damped oscillator
/// in closed form: M x'' + d x' + k x = −M g from x = 0, x' = −v₀ (x = z + c), contact ending
/// when x returns to 0. With a second mass m₂ hung on a rigid rod (index-2 multiplier λ, the
/// rod compression), λ jumps at the touch from 0 (free fall) to m₂ d v₀ / M.
#[test]
fn damped_stop_restarts_from_consistent_accelerations() {
    let g = pneumetro_multibody::model::STANDARD_GRAVITY;
    let (m, k, d, c) = (100.0, 1.0e6, 2.0e3, 0.02);
    for rod_mass in [None, Some(50.0)] {
        let dae = drop_model(m, k, d, c, rod_mass);
        let big_m = m + rod_mass.unwrap_or(0.0);
        let t_free = (2.0 * c / g).sqrt();
        let v0 = g * t_free;
        let w = (k / big_m).sqrt();
        let zeta = d / (2.0 * (k * big_m).sqrt());
        let wd = w * (1.0 - zeta * zeta).sqrt();
        let x_eq = -g / (w * w);
        let (a, b) = (-x_eq, (-v0 + zeta * w * (-x_eq)) / wd);
        let x = |s: f64| x_eq + (-zeta * w * s).exp() * (a * (wd * s).cos() + b * (wd * s).sin());
        let xdot = |s: f64| {
            let e = (-zeta * w * s).exp();
            e * ((-zeta * w * a + wd * b) * (wd * s).cos()
                + (-zeta * w * b - wd * a) * (wd * s).sin())
        };
        let (events, stats) = drop_run(&dae, t_free + 2.0 * std::f64::consts::PI / wd);
        println!(
            "rod {rod_mass:?}: events {:?}; {stats}",
            events.iter().map(|e| (e.0, e.1)).collect::<Vec<_>>()
        );
        assert!(events.len() >= 2, "{events:?}");
        assert_eq!(stats.event_ic_failures, 0);
        assert_eq!(stats.continuous_switches, 0);
        assert!(stats.restarts >= 2, "{stats}");
        assert!(
            (events[0].0 - t_free).abs() < 1e-7,
            "contact at {}",
            events[0].0
        );
        assert_eq!((events[0].1, events[1].1), (-1, 0));
        let dt = events[1].0 - events[0].0;
        assert!(x(dt).abs() < 1e-8, "separation after {dt} s, x = {}", x(dt));
        // rebound speed: closed form, below v₀ (the damper dissipated energy)
        let nv = dae.model().nv();
        let v_sep = events[1].2[nv];
        assert!(
            (v_sep - xdot(dt)).abs() < 1e-5 * v0,
            "{v_sep} vs {}",
            xdot(dt)
        );
        assert!(v_sep > 0.0 && v_sep < 0.99 * v0);
        if let Some(m2) = rod_mass {
            // y = (q, v, μ, λ): λ right after the touch, rod compression
            let lambda = events[0].2[2 * nv + 1];
            let expected = m2 * d * v0 / big_m;
            assert!(
                (lambda - expected).abs() < 1e-6 * expected,
                "rod force {lambda} N vs {expected} N"
            );
        }
    }
}
