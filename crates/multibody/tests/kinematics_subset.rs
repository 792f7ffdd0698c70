//! The shortcuts of the kinematics pass leave its results bit for bit alone: the track-frame
//! memo (a second pass at the same time on a reused workspace against a fresh workspace) and
//! the pass over a subset of bodies (`forward_kinematics_of`, against the full pass on the
//! marked bodies), on the random mixed tree (every joint kind, two track frames) over a wavy
//! track.

mod common;

use common::{Lcg, WavyTrack, mixed_tree};
use pneumetro_multibody::track::Progression;
use pneumetro_multibody::*;
use std::sync::Arc;

fn model(rng: &mut Lcg) -> Model {
    let mut tb = TreeBuilder::new();
    for s in mixed_tree(rng) {
        tb.add(s);
    }
    let mut mb = ModelBuilder::new(tb.build().unwrap());
    mb.track(
        Arc::new(WavyTrack),
        Progression {
            s0_m: 5.0,
            speed_m_per_s: 12.0,
            accel_m_per_s2: -0.4,
        },
    );
    mb.build().unwrap()
}

fn same_body(a: &Data, b: &Data, i: usize) -> bool {
    let (ka, kb) = (&a.kin, &b.kin);
    ka.world_m_body[i] == kb.world_m_body[i]
        && ka.parent_m_body[i] == kb.parent_m_body[i]
        && ka.v[i] == kb.v[i]
        && ka.c[i] == kb.c[i]
        && ka.s_cols[i] == kb.s_cols[i]
}

#[test]
fn memo_and_subset_give_the_bits_of_a_fresh_full_pass() {
    let mut rng = Lcg(17);
    let m = model(&mut rng);
    let nv = m.nv();
    let tip = m.tree().id("tip").unwrap();
    let needed = m.tree().kinematic_support(&[tip]);
    // tip → lid → box_b → track_b → ground: 5 of the bodies, not box_a's branch
    assert_eq!(needed.iter().filter(|&&n| n).count(), 5);
    assert!(!needed[m.tree().id("box_a").unwrap().0]);
    let mut reused = Data::new(&m);
    let mut partial = Data::new(&m);
    for step in 0..20 {
        // times repeat (as Newton iterations do) and change (as steps do)
        let t = 0.05 * (step / 2) as f64;
        let q: Vec<f64> = (0..nv).map(|_| rng.range(-0.3, 0.3)).collect();
        let v: Vec<f64> = (0..nv).map(|_| rng.range(-2.0, 2.0)).collect();
        let mut fresh = Data::new(&m);
        forward_kinematics(&m, &mut fresh, t, &q, &v);
        forward_kinematics(&m, &mut reused, t, &q, &v);
        forward_kinematics_of(&m, &mut partial, t, &q, &v, &needed);
        for (i, &n) in needed.iter().enumerate().skip(1) {
            assert!(same_body(&fresh, &reused, i), "memo, body {i}, step {step}");
            if n {
                assert!(
                    same_body(&fresh, &partial, i),
                    "subset, body {i}, step {step}"
                );
            }
        }
    }
}
