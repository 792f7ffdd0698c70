//! Forward kinematics: poses, twists and velocity-product accelerations of every body.

use crate::data::{Data, TrackFrameMemo};
use crate::model::{Joint, Model};
use crate::spatial::Motion;
use crate::track::TrackFrameState;
use std::sync::Arc;

/// Computes, for time `t`, coordinates `q` and velocities `v` (length nv), each body's pose,
/// twist v_i = X v_λ + S q̇ and bias c_i = c_J + v_i × v_J (RBDA Table 5.1). Track joints take
/// the pose of the track frame at s(t) + offset with twist ṡ ξ(s) and bias s̈ ξ + ṡ² ξ'(s).
pub fn forward_kinematics(model: &Model, data: &mut Data, t: f64, q: &[f64], v: &[f64]) {
    debug_assert!(data.fits(model));
    debug_assert_eq!(q.len(), model.nv());
    debug_assert_eq!(v.len(), model.nv());
    let (s, sd, sdd) = model.progression.at(t);
    let Data {
        kin, track_frames, ..
    } = data;
    kin.t = t;
    kin.s = [s, sd, sdd];
    // the track frames depend on t only: the memo skips the track sampling for the Newton
    // iterations and finite-difference columns at the time of the previous call
    let track_id = Arc::as_ptr(&model.track) as *const () as usize;
    for (i, body) in model.tree.bodies().iter().enumerate().skip(1) {
        let (joint_m_child, s_cols, v_j, c_j) = match body.joint {
            Joint::Track { offset_m } => {
                let s_body = s + offset_m;
                let st = match track_frames[i] {
                    Some(m) if m.track == track_id && m.s_bits == s_body.to_bits() => m.state,
                    _ => {
                        let state = TrackFrameState::from_sample(&model.track.sample(s_body));
                        track_frames[i] = Some(TrackFrameMemo {
                            track: track_id,
                            s_bits: s_body.to_bits(),
                            state,
                        });
                        state
                    }
                };
                (
                    st.world_m_track,
                    [Motion::ZERO; 6],
                    st.xi * sd,
                    st.xi * sdd + st.dxi * (sd * sd),
                )
            }
            joint => {
                let r = body.v_offset..body.v_offset + body.nv;
                let m = joint.motion(&q[r.clone()], &v[r]);
                (m.joint_m_child, m.s, m.v_j, m.c_j)
            }
        };
        let parent_m_body = body.parent_m_joint * joint_m_child;
        let p = body.parent.0;
        let world = kin.world_m_body[p] * parent_m_body;
        let vi = parent_m_body.motion_to_child(&kin.v[p]) + v_j;
        kin.parent_m_body[i] = parent_m_body;
        kin.world_m_body[i] = world;
        kin.v[i] = vi;
        kin.s_cols[i] = s_cols;
        kin.c[i] = c_j + vi.cross_motion(&v_j);
    }
}
