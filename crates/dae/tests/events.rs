//! Event location, restarts, stop times and dense output.

use pneumetro_dae::problems::{BouncingBall, DampedRotation};
use pneumetro_dae::*;

/// Bouncing ball dropped from 10 m, restitution 0.8: the first four impact times are known in
/// closed form (`BouncingBall::impact_time`); each must be found to 1e-8 s.
#[test]
fn bouncing_ball_impacts_are_located_to_1e_8() {
    let model = BouncingBall::new(0.8);
    let h0 = 10.0;
    let mut opts = SolverOptions::with_tolerances(1e-10, Tolerance::Scalar(1e-10));
    opts.return_on_events = true;
    let mut s = Bdf::new(&model, opts).unwrap();
    s.init(0.0, &[h0, 0.0], &[0.0, -9.81]).unwrap();
    s.set_root_directions(&[-1]).unwrap();
    let mut impacts = Vec::new();
    while impacts.len() < 4 {
        match s.solve_to(20.0).unwrap() {
            SolveOutcome::Event { t, action } => {
                assert_eq!(action, EventAction::Restart);
                assert_eq!(s.last_roots_fired(), &[-1]);
                impacts.push(t);
            }
            other => panic!("unexpected {other:?}"),
        }
    }
    for (k, &t) in impacts.iter().enumerate() {
        let exact = model.impact_time(h0, k + 1);
        eprintln!(
            "impact {}: t = {t:.12} s, exact {exact:.12} s, error {:.2e}",
            k + 1,
            t - exact
        );
        assert!((t - exact).abs() < 1e-8, "impact {}: {t} vs {exact}", k + 1);
    }
    assert_eq!(*s.workspace(), 4);
    let st = s.stats();
    assert_eq!(st.events, 4);
    assert_eq!(st.restarts, 4);
    // after the restart the velocity jumped to +e·|v|
    let v_after = 0.8 * (2.0 * 9.81 * h0).sqrt() * 0.8f64.powi(3);
    assert!(
        (s.y()[1] - v_after).abs() < 1e-6,
        "v after 4th impact {}",
        s.y()[1]
    );
}

/// A stop time is hit exactly, outputs on a grid come from the interpolant (no extra steps),
/// and the interpolated values match the exact solution.
#[test]
fn stop_time_and_dense_output() {
    let model = DampedRotation::new();
    let opts = SolverOptions::with_tolerances(1e-9, Tolerance::Scalar(1e-11));
    let (y0, yp0) = DampedRotation::exact(0.0);
    // reference: steps taken to reach t = 3 without intermediate outputs
    let mut free = Bdf::new(&model, opts.clone()).unwrap();
    free.init(0.0, &y0, &yp0).unwrap();
    free.solve_to(3.0).unwrap();
    let free_steps = free.stats().steps;

    let mut s = Bdf::new(&model, opts).unwrap();
    s.init(0.0, &y0, &yp0).unwrap();
    s.set_stop_time(1.234_567).unwrap();
    assert_eq!(
        s.solve_to(3.0).unwrap(),
        SolveOutcome::StopTime { t: 1.234_567 }
    );
    assert_eq!(s.t(), 1.234_567);
    assert_eq!(
        s.t_internal(),
        1.234_567,
        "the step landed exactly on the stop time"
    );
    let mut worst = 0.0f64;
    for i in 1..=300 {
        let t = 1.234_567 + (3.0 - 1.234_567) * i as f64 / 300.0;
        assert_eq!(s.solve_to(t).unwrap(), SolveOutcome::Reached { t });
        let (e, ep) = DampedRotation::exact(t);
        for j in 0..3 {
            worst = worst
                .max((s.y()[j] - e[j]).abs())
                .max(1e-3 * (s.yp()[j] - ep[j]).abs());
        }
    }
    eprintln!(
        "dense output: worst error {worst:.2e}; steps {} (free run {free_steps})",
        s.stats().steps
    );
    assert!(worst < 1e-7);
    // 300 outputs cost at most a few steps more than none (the stop time restarts nothing)
    assert!(
        s.stats().steps <= free_steps + 10,
        "{} vs {free_steps}",
        s.stats().steps
    );
    // interpolation outside the last step is refused
    let mut y = [0.0; 3];
    let mut yp = [0.0; 3];
    assert!(matches!(
        s.interpolate(0.1, &mut y, &mut yp),
        Err(SolverError::OutsideLastStep { .. })
    ));
}

/// Index-1 pneumatic spring with a valve: consistent initialisation computes the algebraic
/// flow, and the bumpstop contact is located against the exact time of
/// docs/numerics.md#pneumatic-spring-benchmark.
#[test]
fn pneumatic_spring_contact_time() {
    use pneumetro_dae::problems::PneumaticSpring;
    let model = PneumaticSpring::new();
    for (rtol, tol) in [(1e-6, 1e-7), (1e-10, 1e-10)] {
        let atol = vec![1e-2 * rtol, 1e-2 * rtol, 1e4 * rtol, rtol];
        let mut s = Bdf::new(
            &model,
            SolverOptions::with_tolerances(rtol, Tolerance::PerComponent(atol)),
        )
        .unwrap();
        let (t0, y0, yp0) = PneumaticSpring::initial_guess();
        s.init(t0, &y0, &yp0).unwrap();
        s.calc_ic(InitialCondition::AlgebraicAndDerivatives, 2.0)
            .unwrap();
        assert!((s.y()[3] - 200.0).abs() < 1e-9, "w0 = {}", s.y()[3]);
        let o = s.solve_to(2.0).unwrap();
        assert_eq!(o, SolveOutcome::Reached { t: 2.0 });
        assert_eq!(s.stats().events, 1);
        // re-run with return_on_events to read the contact time
        let mut opts = s.options().clone();
        opts.return_on_events = true;
        let mut s = Bdf::new(&model, opts).unwrap();
        s.init(t0, &y0, &yp0).unwrap();
        s.calc_ic(InitialCondition::AlgebraicAndDerivatives, 2.0)
            .unwrap();
        let SolveOutcome::Event { t, .. } = s.solve_to(2.0).unwrap() else {
            panic!("no event")
        };
        eprintln!(
            "pneumatic contact at rtol {rtol:e}: error {:.2e} s; {}",
            t - PneumaticSpring::CONTACT_TIME,
            s.stats()
        );
        assert!((t - PneumaticSpring::CONTACT_TIME).abs() < tol, "t = {t}");
    }
}

/// `reinit` after a discontinuity the caller knows about: the state jumps at t = 1 s and the
/// solution afterwards is the exact one from the new state (order 1 restart, history dropped).
#[test]
fn reinit_after_a_known_jump() {
    let model = DampedRotation::new();
    let mut s = Bdf::new(
        &model,
        SolverOptions::with_tolerances(1e-9, Tolerance::Scalar(1e-11)),
    )
    .unwrap();
    let (y0, yp0) = DampedRotation::exact(0.0);
    s.init(0.0, &y0, &yp0).unwrap();
    s.set_stop_time(1.0).unwrap();
    assert_eq!(s.solve_to(2.0).unwrap(), SolveOutcome::StopTime { t: 1.0 });
    let steps_before = s.stats().steps;
    // jump: double the state (linear problem: the solution from 2·y(1) is 2·y(t))
    let y1: Vec<f64> = s.y().iter().map(|v| 2.0 * v).collect();
    let yp1: Vec<f64> = s.yp().iter().map(|v| 2.0 * v).collect();
    s.reinit(1.0, &y1, &yp1).unwrap();
    assert_eq!(s.solve_to(2.0).unwrap(), SolveOutcome::Reached { t: 2.0 });
    let (e, _) = DampedRotation::exact(2.0);
    for (got, exact) in s.y().iter().zip(e) {
        assert!((got - 2.0 * exact).abs() < 1e-7, "{:?}", s.y());
    }
    let st = s.stats();
    assert_eq!(st.restarts, 1);
    assert!(st.steps > steps_before);
}

/// Outputs on a fine grid leave the located events alone: the root search covers each step
/// once and a root beyond an output time is returned by the call that reaches it. Same
/// impact times as with a single far output (to 1e-9 s, the located roots' precision is
/// 1e-8 s above), and no root evaluation per output.
#[test]
fn dense_outputs_do_not_move_events() {
    let model = BouncingBall::new(0.8);
    let run = |dt: Option<f64>| {
        let mut opts = SolverOptions::with_tolerances(1e-10, Tolerance::Scalar(1e-10));
        opts.return_on_events = true;
        let mut s = Bdf::new(&model, opts).unwrap();
        s.init(0.0, &[10.0, 0.0], &[0.0, -9.81]).unwrap();
        s.set_root_directions(&[-1]).unwrap();
        let mut impacts = Vec::new();
        let mut outputs = 0usize;
        let mut t_next = dt.unwrap_or(20.0);
        while impacts.len() < 4 {
            match s.solve_to(t_next).unwrap() {
                SolveOutcome::Event { t, .. } => impacts.push(t),
                SolveOutcome::Reached { t } => {
                    assert!(t <= 20.0);
                    outputs += 1;
                    t_next += dt.unwrap();
                }
                other => panic!("unexpected {other:?}"),
            }
            // outputs come in order and never pass an event
            if let Some(&last) = impacts.last() {
                assert!(s.t() >= last);
            }
        }
        (impacts, outputs, s.stats())
    };
    let (far, _, st_far) = run(None);
    let (dense, outputs, st_dense) = run(Some(0.01));
    assert!(outputs > 500, "{outputs} outputs");
    for (a, b) in far.iter().zip(&dense) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
    assert_eq!(st_far.steps, st_dense.steps);
    assert_eq!(st_far.root_evals, st_dense.root_evals);
}
