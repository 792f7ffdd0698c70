//! Finite-difference checks of every analytic derivative of the engine (a habit of
//! Pinocchio's `rnea-derivatives` tests): body and point velocities and accelerations against
//! differences of positions along a trajectory (this covers the joint subspaces S, the bias
//! terms c_J and the track-frame twist ξ(s), ξ'(s)); the constraint Jacobian against
//! differences of h; probe rates against differences of probe values; generalised forces of
//! conservative elements against −∂V/∂q.

mod common;

use common::{Lcg, WavyTrack, mixed_tree};
use pneumetro_multibody::constraints::DistanceConstraint;
use pneumetro_multibody::forces::{
    Bumpstop, BumpstopLaw, Bushing, ForceContext, PointPair, PortForce, TorsionSpring,
};
use pneumetro_multibody::spatial::{Mat3, Vec3, cardan_xyz};
use pneumetro_multibody::track::Progression;
use pneumetro_multibody::*;
use std::sync::Arc;

fn model_with_elements(rng: &mut Lcg) -> Model {
    let mut tb = TreeBuilder::new();
    for s in mixed_tree(rng) {
        tb.add(s);
    }
    let tree = tb.build().unwrap();
    let mut mb = ModelBuilder::new(tree);
    mb.track(
        Arc::new(WavyTrack),
        Progression {
            s0_m: 5.0,
            speed_m_per_s: 12.0,
            accel_m_per_s2: -0.4,
        },
    );
    let t = mb.tree().clone();
    let id = |n: &str| t.id(n).unwrap();
    let pp = |a: &str, pa: [f64; 3], b: &str, pb: [f64; 3]| PointPair {
        a: BodyPoint::new(id(a), Vec3::from(pa)),
        b: BodyPoint::new(id(b), Vec3::from(pb)),
    };
    let input = mb.add_input("port_force_n");
    let mut bushing = Bushing::new(
        "bushing",
        pp("box_a", [0.3, -0.2, 0.1], "box_b", [0.1, 0.4, -0.3]),
        Vec3::new(1.0e5, 2.0e5, 3.0e5),
        Vec3::zeros(),
        Vec3::new(0.2, -1.0, 0.4),
    );
    bushing.axes = cardan_xyz(0.3, -0.2, 0.5);
    bushing.preload_n = Vec3::new(100.0, -200.0, 300.0);
    mb.add_force(Box::new(bushing));
    mb.add_force(Box::new(Bumpstop {
        name: "bumpstop".into(),
        points: pp("box_b", [0.0, 0.0, 0.0], "slider", [0.2, 0.0, 0.1]),
        axis: Vec3::new(0.0, 0.6, 0.8),
        reference_m: Vec3::zeros(),
        compression_clearance_m: 0.01,
        extension_clearance_m: 0.01,
        stiffness_n_per_m: 2.0e6,
        damping_n_s_per_m: 0.0,
        law: BumpstopLaw::Smooth { width_m: 0.05 },
    }));
    // the arm turns relative to box_a about the revolute axis, expressed in box_a axes
    let arm = t.body(id("arm"));
    let axis_in_a = arm.parent_m_joint.rot * Vec3::new(0.3, 1.0, -0.2).normalize();
    mb.add_force(Box::new(TorsionSpring {
        name: "torsion".into(),
        a: id("box_a"),
        b: id("arm"),
        axis: axis_in_a,
        stiffness_n_m_per_rad: 5.0e4,
        damping_n_m_s_per_rad: 0.0,
        free_angle_rad: 0.1,
    }));
    mb.add_force(Box::new(PortForce {
        name: "port".into(),
        points: pp("lid", [0.1, 0.2, 0.0], "tip", [0.0, 0.3, 0.5]),
        axis: Vec3::new(0.0, 0.0, 1.0),
        input,
    }));
    mb.add_probe(Probe {
        name: "port_probe".into(),
        a: BodyPoint::new(id("lid"), Vec3::new(0.1, 0.2, 0.0)),
        b: BodyPoint::new(id("tip"), Vec3::new(0.0, 0.3, 0.5)),
        axis: Vec3::new(0.0, 0.0, 1.0),
        reference_m: 0.25,
    })
    .unwrap();
    mb.add_constraint(Box::new(DistanceConstraint {
        name: "rod".into(),
        a: BodyPoint::new(id("slider"), Vec3::new(0.1, 0.2, 0.3)),
        b: BodyPoint::new(id("tip"), Vec3::new(-0.2, 0.1, 0.0)),
        length_m: 1.0,
    }));
    mb.add_constraint(Box::new(DistanceConstraint {
        name: "rod_to_ground".into(),
        a: BodyPoint::new(BodyId::GROUND, Vec3::new(10.0, 2.0, 1.0)),
        b: BodyPoint::new(id("box_a"), Vec3::new(0.5, 0.0, 0.2)),
        length_m: 3.0,
    }));
    mb.build().unwrap()
}

struct Trajectory {
    q0: Vec<f64>,
    v0: Vec<f64>,
    a: Vec<f64>,
}

impl Trajectory {
    fn at(&self, dt: f64) -> (Vec<f64>, Vec<f64>) {
        let q = (0..self.q0.len())
            .map(|i| self.q0[i] + self.v0[i] * dt + 0.5 * self.a[i] * dt * dt)
            .collect();
        let v = (0..self.q0.len())
            .map(|i| self.v0[i] + self.a[i] * dt)
            .collect();
        (q, v)
    }
}

fn rel_err(a: &Vec3, b: &Vec3) -> f64 {
    (a - b).norm() / (1.0 + b.norm())
}

#[test]
fn velocities_and_accelerations_match_differences_of_positions() {
    let mut rng = Lcg(11);
    let model = model_with_elements(&mut rng);
    let mut data = Data::new(&model);
    let nv = model.nv();
    let tr = Trajectory {
        q0: (0..nv).map(|_| rng.range(-0.5, 0.5)).collect(),
        v0: (0..nv).map(|_| rng.range(-1.0, 1.0)).collect(),
        a: (0..nv).map(|_| rng.range(-2.0, 2.0)).collect(),
    };
    let t0 = 1.3;
    let h = 1e-5;
    let n = model.tree().len();
    let pts: Vec<BodyPoint> = (1..n)
        .map(|i| BodyPoint::new(BodyId(i), Vec3::new(0.3, -0.7, 0.45)))
        .collect();
    let state = |data: &mut Data, dt: f64| -> Vec<(Vec3, Vec3, Mat3, Vec3)> {
        let (q, v) = tr.at(dt);
        forward_kinematics(&model, data, t0 + dt, &q, &v);
        pts.iter()
            .map(|p| {
                (
                    data.kin.point_position(p),
                    data.kin.point_velocity(p),
                    data.kin.world_m_body[p.body.0].rot,
                    data.kin.angular_velocity(p.body),
                )
            })
            .collect()
    };
    let plus = state(&mut data, h);
    let minus = state(&mut data, -h);
    let now = state(&mut data, 0.0);
    body_accelerations(&model, &mut data, &tr.a);
    let mut worst = [0.0f64; 4];
    for (k, p) in pts.iter().enumerate() {
        let v_fd = (plus[k].0 - minus[k].0) / (2.0 * h);
        worst[0] = worst[0].max(rel_err(&now[k].1, &v_fd));
        let a_fd = (plus[k].1 - minus[k].1) / (2.0 * h);
        let a = point_acceleration(&data, p);
        worst[1] = worst[1].max(rel_err(&a, &a_fd));
        // angular velocity from Ṙ Rᵀ
        let rdot = (plus[k].2 - minus[k].2) / (2.0 * h);
        let w = rdot * now[k].2.transpose();
        let w_fd = Vec3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
        worst[2] = worst[2].max(rel_err(&now[k].3, &w_fd));
        let wdot_fd = (plus[k].3 - minus[k].3) / (2.0 * h);
        let wdot = data.kin.world_m_body[p.body.0].rot * data.a[p.body.0].ang;
        worst[3] = worst[3].max(rel_err(&wdot, &wdot_fd));
    }
    println!(
        "relative errors: point velocity {:.1e}, point acceleration {:.1e}, angular velocity {:.1e}, angular acceleration {:.1e}",
        worst[0], worst[1], worst[2], worst[3]
    );
    assert!(worst.iter().all(|&e| e < 1e-7), "{worst:?}");
}

#[test]
fn constraint_jacobian_and_probe_rates_match_differences() {
    let mut rng = Lcg(12);
    let model = model_with_elements(&mut rng);
    let mut data = Data::new(&model);
    let nv = model.nv();
    let nc = model.nc();
    let q: Vec<f64> = (0..nv).map(|_| rng.range(-0.5, 0.5)).collect();
    let v: Vec<f64> = (0..nv).map(|_| rng.range(-1.0, 1.0)).collect();
    let t = 0.7;
    forward_kinematics(&model, &mut data, t, &q, &v);
    eval_constraints(&model, &mut data, t).unwrap();
    let g = constraint_jacobian(&model, &data);
    let mut gv = vec![0.0; nc];
    velocity_constraints(&model, &data, &mut gv);
    let h = 1e-6;
    let mut worst: f64 = 0.0;
    for k in 0..nv {
        let mut qp = q.clone();
        let mut qm = q.clone();
        qp[k] += h;
        qm[k] -= h;
        forward_kinematics(&model, &mut data, t, &qp, &v);
        eval_constraints(&model, &mut data, t).unwrap();
        let hp = data.con_value.clone();
        forward_kinematics(&model, &mut data, t, &qm, &v);
        eval_constraints(&model, &mut data, t).unwrap();
        for j in 0..nc {
            let fd = (hp[j] - data.con_value[j]) / (2.0 * h);
            worst = worst.max((fd - g[(j, k)]).abs() / (1.0 + g[(j, k)].abs()));
        }
    }
    println!("constraint Jacobian: max relative FD error {worst:.1e}");
    assert!(worst < 1e-7);
    // the velocity constraint is the total rate ḣ = G v + ∂h/∂t, where ∂h/∂t comes from the
    // moving track frames: compare with differences of h along (q + v dt, t + dt)
    let hval = |data: &mut Data, dt: f64| {
        let qq: Vec<f64> = q.iter().zip(&v).map(|(a, b)| a + b * dt).collect();
        forward_kinematics(&model, data, t + dt, &qq, &v);
        eval_constraints(&model, data, t + dt).unwrap();
        data.con_value.clone()
    };
    let (hp, hm) = (hval(&mut data, h), hval(&mut data, -h));
    for j in 0..nc {
        let fd = (hp[j] - hm[j]) / (2.0 * h);
        assert!(
            (fd - gv[j]).abs() < 1e-7 * (1.0 + fd.abs()),
            "row {j}: FD {fd} vs {}",
            gv[j]
        );
    }
    // probe rate along q + v dt, t + dt
    let pid = model.probe_id("port_probe").unwrap();
    forward_kinematics(&model, &mut data, t, &q, &v);
    let (_, rate) = data.probe(&model, pid);
    let val = |data: &mut Data, dt: f64| {
        let qq: Vec<f64> = q.iter().zip(&v).map(|(a, b)| a + b * dt).collect();
        forward_kinematics(&model, data, t + dt, &qq, &v);
        data.probe(&model, pid).0
    };
    let fd = (val(&mut data, h) - val(&mut data, -h)) / (2.0 * h);
    println!("probe rate {rate:.9} vs FD {fd:.9}");
    assert!((fd - rate).abs() < 1e-7 * (1.0 + rate.abs()));
}

/// Σ V of the conservative elements; the port is treated as a constant force F on z, V = −F z.
fn potential(model: &Model, data: &Data, t: f64, inputs: &[f64], lam: &[f64]) -> f64 {
    let mut e = 0.0;
    for f in model.forces() {
        let ctx = ForceContext {
            t,
            model,
            kin: &data.kin,
            inputs,
            multipliers: lam,
            modes: &[],
        };
        e += f.potential_energy(&ctx);
    }
    let pid = model.probe_id("port_probe").unwrap();
    e - inputs[0] * data.probe(model, pid).0
}

#[test]
fn generalised_forces_of_conservative_elements_are_minus_gradient_of_energy() {
    let mut rng = Lcg(13);
    let model = model_with_elements(&mut rng);
    let mut data = Data::new(&model);
    let nv = model.nv();
    let q: Vec<f64> = (0..nv).map(|_| rng.range(-0.3, 0.3)).collect();
    let zero = vec![0.0; nv];
    let inputs = [1234.5];
    let lam = vec![0.0; model.nc()];
    let t = 0.4;
    forward_kinematics(&model, &mut data, t, &q, &zero);
    // the bumpstop must be in contact for the check to mean something
    let bump = model.force_index("bumpstop").unwrap();
    let ctx = ForceContext {
        t,
        model: &model,
        kin: &data.kin,
        inputs: &inputs,
        multipliers: &lam,
        modes: &[],
    };
    let mut out = [0.0; 2];
    model.forces()[bump].outputs(&ctx, &mut out);
    assert!(
        out[1].abs() > 0.0,
        "bumpstop not in contact: displacement {}",
        out[0]
    );
    apply_force_elements(&model, &mut data, t, &inputs, &lam).unwrap();
    let mut f = data.f_ext.clone();
    let mut qgen = vec![0.0; nv];
    generalized_forces(&model, &data, &mut f, &mut qgen);
    let h = 1e-6;
    let mut worst: f64 = 0.0;
    let scale = qgen.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for k in 0..nv {
        let mut qp = q.clone();
        let mut qm = q.clone();
        qp[k] += h;
        qm[k] -= h;
        forward_kinematics(&model, &mut data, t, &qp, &zero);
        let ep = potential(&model, &data, t, &inputs, &lam);
        forward_kinematics(&model, &mut data, t, &qm, &zero);
        let em = potential(&model, &data, t, &inputs, &lam);
        let fd = -(ep - em) / (2.0 * h);
        worst = worst.max((fd - qgen[k]).abs() / scale);
    }
    println!("max |Q + ∂V/∂q| / max|Q| = {worst:.1e} (max |Q| = {scale:.3e})");
    assert!(worst < 1e-6);
}
