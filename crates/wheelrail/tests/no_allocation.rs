//! The contact does not allocate in the residual (docs/numerics.md#no-allocation): a counting
//! global allocator around 100 residual evaluations of a wheelset on irregular track with FASTSIM.

use pneumetro_dae::Dae;
use pneumetro_multibody::model::BodySpec;
use pneumetro_multibody::spatial::{Pose, RotationSequence, Vec3};
use pneumetro_multibody::track::Progression;
use pneumetro_multibody::{Joint, ModelBuilder, MultibodyDae, TreeBuilder};
use pneumetro_testkit::{CountingAllocator, allocations_on_this_thread};
use pneumetro_track::Track;
use pneumetro_wheelrail::contact::{ContactSettings, WheelsetBodies, WheelsetContactModel, attach};
use pneumetro_wheelrail::{
    CreepLaw, Fastsim, TractionBound, WheelsetGeometry, WheelsetGeometrySpec,
};
use std::sync::Arc;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn wheelset_contact_residual_does_not_allocate() {
    let track = Arc::new(
        Track::from_file(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../tracks/ore_b176_low_100m.toml"
        ))
        .unwrap(),
    );
    let mut tb = TreeBuilder::new();
    tb.add(BodySpec::frame(
        "ws@track",
        "ground",
        Joint::Track { offset_m: 0.0 },
        Pose::IDENTITY,
    ));
    tb.add(BodySpec::rigid(
        "ws",
        "ws@track",
        Joint::Cardan {
            sequence: RotationSequence::XZY,
        },
        Pose::translation(Vec3::new(0.0, 0.0, 0.42)),
        800.0,
        [450.0, 45.0, 450.0],
    ));
    let tree = tb.build().unwrap();
    let (ws, tf) = (tree.id("ws").unwrap(), tree.id("ws@track").unwrap());
    let mut mb = ModelBuilder::new(tree);
    mb.gravity(Vec3::new(0.0, 0.0, -9.81));
    mb.track(track.clone(), Progression::uniform(60.0, 20.0));
    let geometry =
        Arc::new(WheelsetGeometry::build(&WheelsetGeometrySpec::s1002_60e1(0.42)).unwrap());
    let settings = ContactSettings {
        creep_law: CreepLaw::Fastsim(Fastsim::new(10, 10, TractionBound::Elliptic).unwrap()),
        ..ContactSettings::default()
    };
    let model = Arc::new(WheelsetContactModel::new(geometry.clone(), settings).unwrap());
    attach(
        &mut mb,
        &[WheelsetBodies {
            name: "ws".into(),
            wheelset: ws,
            track_frame: tf,
        }],
        model,
        track,
    )
    .unwrap();
    let dae = MultibodyDae::new(mb.build().unwrap(), Vec::new());
    let n = dae.dim();
    let mut y = vec![0.0; n];
    let c = geometry.rigid_contact(1e-3);
    y[1] = 1e-3;
    y[2] = c.z_m - 0.42;
    y[3] = c.roll_rad;
    y[6 + 1] = 0.01;
    y[6 + 5] = 20.0 / 0.42;
    y[12 + 2] = 3000.0;
    y[12 + 3] = 3000.0;
    let yp = vec![0.0; n];
    let mut ws = dae.workspace();
    let mut r = vec![0.0; n];
    dae.residual(0.0, &y, &yp, &mut ws, &mut r).unwrap();
    let before = allocations_on_this_thread();
    for k in 0..100 {
        dae.residual(1e-3 * k as f64, &y, &yp, &mut ws, &mut r)
            .unwrap();
    }
    assert_eq!(allocations_on_this_thread() - before, 0);
    assert!(r.iter().all(|v| v.is_finite()));
}
