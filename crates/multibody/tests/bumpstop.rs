//! Bumpstop laws: the smooth law is C¹ and equals k·p beyond its transition (offset by w/2);
//! the switched law follows its modes through the events (docs/numerics.md#discontinuities: a
//! smooth law within each mode, switched at located roots).

use pneumetro_multibody::forces::{Bumpstop, BumpstopLaw, ForceContext, ForceElement, PointPair};
use pneumetro_multibody::spatial::{Pose, Vec3};
use pneumetro_multibody::*;

fn stop(law: BumpstopLaw) -> Bumpstop {
    Bumpstop {
        name: "stop".into(),
        points: PointPair {
            a: BodyPoint::new(BodyId::GROUND, Vec3::zeros()),
            b: BodyPoint::new(BodyId(1), Vec3::zeros()),
        },
        axis: Vec3::z(),
        reference_m: Vec3::zeros(),
        // secondary vertical bumpstops of the thesis: 20 mm in compression and extension (§4.1.2)
        compression_clearance_m: 0.02,
        extension_clearance_m: 0.02,
        stiffness_n_per_m: 5.0e6,
        damping_n_s_per_m: 0.0,
        law,
    }
}

#[test]
fn smooth_law_is_c1_and_zero_inside_the_clearance() {
    let w = 0.002;
    let s = stop(BumpstopLaw::Smooth { width_m: w });
    let k = s.stiffness_n_per_m;
    assert_eq!(s.force(0.0199, 0.0, 0), 0.0);
    assert_eq!(s.force(-0.0199, 0.0, 0), 0.0);
    // beyond the transition: k (p − w/2), opposing the penetration
    assert!((s.force(0.03, 0.0, 0) + k * (0.01 - 0.5 * w)).abs() < 1e-6);
    assert!((s.force(-0.03, 0.0, 0) - k * (0.01 - 0.5 * w)).abs() < 1e-6);
    // C¹: one-sided slopes agree at the contact point and at the end of the transition
    for x in [0.02, 0.02 + w, -0.02, -0.02 - w] {
        let h = 1e-9;
        let left = (s.force(x, 0.0, 0) - s.force(x - h, 0.0, 0)) / h;
        let right = (s.force(x + h, 0.0, 0) - s.force(x, 0.0, 0)) / h;
        assert!(
            (left - right).abs() < 1e-3 * k,
            "slope jump at {x}: {left} vs {right}"
        );
    }
}

#[test]
fn switched_law_follows_its_events() {
    let s = stop(BumpstopLaw::Switched);
    let k = s.stiffness_n_per_m;
    assert_eq!((s.num_modes(), s.num_roots()), (1, 2));
    let mut tb = TreeBuilder::new();
    tb.add(BodySpec::rigid(
        "b",
        "ground",
        Joint::Prismatic { axis: Vec3::z() },
        Pose::IDENTITY,
        1.0,
        [1.0, 1.0, 1.0],
    ));
    let model = ModelBuilder::new(tb.build().unwrap()).build().unwrap();
    let mut data = Data::new(&model);
    let ctx_at = |data: &mut Data, z: f64| {
        forward_kinematics(&model, data, 0.0, &[z], &[0.0]);
    };
    let mut g = [0.0; 2];
    let mut mode = [0i8];
    // free at z = 0; both roots non-zero with opposite signs
    ctx_at(&mut data, 0.0);
    {
        let ctx = ForceContext {
            t: 0.0,
            model: &model,
            kin: &data.kin,
            inputs: &[],
            multipliers: &[],
            modes: &mode,
        };
        s.roots(&ctx, &mut g);
        let mut m = [5i8];
        s.init_modes(&ctx, &mut m);
        assert_eq!(m[0], 0);
    }
    assert!(g[0] < 0.0 && g[1] > 0.0);
    // extension root rises: contact in extension, force −k (δ − c)
    assert!(s.handle_event(
        &ForceContext {
            t: 0.0,
            model: &model,
            kin: &data.kin,
            inputs: &[],
            multipliers: &[],
            modes: &[]
        },
        &[1, 0],
        &mut mode
    ));
    assert_eq!(mode[0], 1);
    assert!((s.force(0.025, 0.0, 1) + k * 0.005).abs() < 1e-6);
    // the mode keeps the smooth extension of the contact law until the root falls back
    assert!(s.force(0.019, 0.0, 1) > 0.0);
    assert!(s.handle_event(
        &ForceContext {
            t: 0.0,
            model: &model,
            kin: &data.kin,
            inputs: &[],
            multipliers: &[],
            modes: &[]
        },
        &[-1, 0],
        &mut mode
    ));
    assert_eq!(mode[0], 0);
    assert_eq!(s.force(0.019, 0.0, 0), 0.0);
    // compression root falls: contact in compression
    assert!(s.handle_event(
        &ForceContext {
            t: 0.0,
            model: &model,
            kin: &data.kin,
            inputs: &[],
            multipliers: &[],
            modes: &[]
        },
        &[0, -1],
        &mut mode
    ));
    assert_eq!(mode[0], -1);
    assert!((s.force(-0.03, 0.0, -1) - k * 0.01).abs() < 1e-6);
    // init from a state in compression contact
    ctx_at(&mut data, -0.03);
    let ctx = ForceContext {
        t: 0.0,
        model: &model,
        kin: &data.kin,
        inputs: &[],
        multipliers: &[],
        modes: &mode,
    };
    let mut m = [0i8];
    s.init_modes(&ctx, &mut m);
    assert_eq!(m[0], -1);
}
