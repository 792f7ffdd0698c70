//! The residual does not allocate after the workspace is created (docs/numerics.md#no-allocation):
//! a counting global allocator around 100 residual evaluations of a model with every element.

mod common;

use common::{Lcg, WavyTrack, mixed_tree};
use pneumetro_dae::Dae;
use pneumetro_multibody::constraints::DistanceConstraint;
use pneumetro_multibody::forces::*;
use pneumetro_multibody::spatial::Vec3;
use pneumetro_multibody::track::Progression;
use pneumetro_multibody::*;
use pneumetro_testkit::{CountingAllocator, allocations_on_this_thread};
use std::sync::Arc;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn residual_and_roots_do_not_allocate() {
    let mut rng = Lcg(5);
    let mut tb = TreeBuilder::new();
    for s in mixed_tree(&mut rng) {
        tb.add(s);
    }
    let mut mb = ModelBuilder::new(tb.build().unwrap());
    mb.track(Arc::new(WavyTrack), Progression::uniform(0.0, 10.0));
    let t = mb.tree().clone();
    let id = |n: &str| t.id(n).unwrap();
    let pp = PointPair {
        a: BodyPoint::new(id("box_a"), Vec3::zeros()),
        b: BodyPoint::new(id("box_b"), Vec3::zeros()),
    };
    let input = mb.add_input("f");
    mb.add_force(Box::new(Bushing::new(
        "b",
        pp,
        Vec3::repeat(1e5),
        Vec3::repeat(1e3),
        Vec3::zeros(),
    )));
    for (name, law) in [
        ("s1", BumpstopLaw::Switched),
        ("s2", BumpstopLaw::Smooth { width_m: 1e-3 }),
    ] {
        mb.add_force(Box::new(Bumpstop {
            name: name.into(),
            points: pp,
            axis: Vec3::z(),
            reference_m: Vec3::zeros(),
            compression_clearance_m: 0.02,
            extension_clearance_m: 0.02,
            stiffness_n_per_m: 1e6,
            damping_n_s_per_m: 1e3,
            law,
        }));
    }
    mb.add_force(Box::new(TorsionSpring {
        name: "t".into(),
        a: id("box_a"),
        b: id("arm"),
        axis: Vec3::y(),
        stiffness_n_m_per_rad: 1e4,
        damping_n_m_s_per_rad: 10.0,
        free_angle_rad: 0.0,
    }));
    mb.add_force(Box::new(PortForce {
        name: "p".into(),
        points: pp,
        axis: Vec3::z(),
        input,
    }));
    mb.add_force(Box::new(AppliedLoad {
        name: "load".into(),
        body: id("box_a"),
        direction: LoadDirection::World(-Vec3::z()),
        magnitude_n: Table1D::new(vec![0.0, 1.0, 2.0], vec![0.0, 5e3, 5e3]).unwrap(),
        point_m: [
            Table1D::constant(0.0),
            Table1D::new(vec![0.0, 1.0], vec![1.0, 0.0]).unwrap(),
            Table1D::constant(0.0),
        ],
    }));
    mb.add_constraint(Box::new(DistanceConstraint {
        name: "rod".into(),
        a: BodyPoint::new(id("slider"), Vec3::x()),
        b: BodyPoint::new(id("tip"), Vec3::y()),
        length_m: 1.0,
    }));
    let dae = MultibodyDae::new(mb.build().unwrap(), vec![2.0e4]);
    let n = dae.dim();
    let mut ws = dae.workspace();
    let y: Vec<f64> = (0..n).map(|_| rng.range(-0.3, 0.3)).collect();
    let yp: Vec<f64> = (0..n).map(|_| rng.range(-1.0, 1.0)).collect();
    let mut r = vec![0.0; n];
    let mut g = vec![0.0; dae.num_roots()];
    dae.residual(0.1, &y, &yp, &mut ws, &mut r).unwrap();
    let before = allocations_on_this_thread();
    for k in 0..100 {
        dae.residual(0.01 * k as f64, &y, &yp, &mut ws, &mut r)
            .unwrap();
        dae.roots(0.01 * k as f64, &y, &yp, &mut ws, &mut g);
    }
    let after = allocations_on_this_thread();
    assert_eq!(
        after - before,
        0,
        "allocations during 100 residual + root evaluations"
    );
    // the counter counts
    let v = std::hint::black_box(Vec::<u8>::with_capacity(10));
    assert!(allocations_on_this_thread() > after && v.capacity() >= 10);
}
