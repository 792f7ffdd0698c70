//! Cross-checks between the two dynamics code paths (a habit of Pinocchio's unit tests):
//! column i of the CRBA mass matrix equals RNEA(q, v, e_i) − RNEA(q, v, 0), since the RNEA is
//! affine in the accelerations; M is symmetric positive definite.

mod common;

use common::{Lcg, WavyTrack, mixed_tree};
use pneumetro_multibody::track::Progression;
use pneumetro_multibody::{Data, ModelBuilder, TreeBuilder, crba, forward_kinematics, rnea};
use std::sync::Arc;

#[test]
fn crba_columns_equal_rnea_differences() {
    let mut rng = Lcg(7);
    for trial in 0..5 {
        let mut tb = TreeBuilder::new();
        for s in mixed_tree(&mut rng) {
            tb.add(s);
        }
        let tree = tb.build().unwrap();
        let mut mb = ModelBuilder::new(tree);
        // moving, accelerating frames on a curved, pitched, canted track
        mb.track(
            Arc::new(WavyTrack),
            Progression {
                s0_m: 20.0,
                speed_m_per_s: 15.0,
                accel_m_per_s2: 0.7,
            },
        );
        let model = mb.build().unwrap();
        let mut data = Data::new(&model);
        let nv = model.nv();
        let q: Vec<f64> = (0..nv).map(|_| rng.range(-0.8, 0.8)).collect();
        let v: Vec<f64> = (0..nv).map(|_| rng.range(-2.0, 2.0)).collect();
        let t = rng.range(0.0, 3.0);
        forward_kinematics(&model, &mut data, t, &q, &v);
        crba(&model, &mut data);
        let m = data.mass_matrix.clone();
        let zero = vec![0.0; nv];
        rnea(&model, &mut data, &zero, true);
        let bias = data.tau.clone();
        let scale = m.amax();
        let mut worst = 0.0f64;
        for i in 0..nv {
            let mut e = zero.clone();
            e[i] = 1.0;
            rnea(&model, &mut data, &e, true);
            for k in 0..nv {
                worst = worst.max((data.tau[k] - bias[k] - m[(k, i)]).abs() / scale);
            }
        }
        println!(
            "trial {trial}: nv = {nv}, max |M e_i − (RNEA(e_i) − RNEA(0))| / max|M| = {worst:.2e}"
        );
        assert!(
            worst < 1e-12,
            "trial {trial}: max |M e_i − (RNEA(e_i) − RNEA(0))| / max|M| = {worst:e}"
        );
        assert!(
            (&m - m.transpose()).amax() < 1e-12 * scale,
            "M not symmetric"
        );
        assert!(m.clone().cholesky().is_some(), "M not positive definite");
    }
}
