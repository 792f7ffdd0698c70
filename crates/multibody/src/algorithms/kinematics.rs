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
    kinematics_of(model, data, t, q, v, None);
}

/// [`forward_kinematics`] of the bodies marked in `needed` only (one flag per body, closed
/// under the parent: [`crate::model::Tree::kinematic_support`]); the other bodies keep the
/// values of the previous call. The marked bodies get the same bits as from
/// [`forward_kinematics`]. For evaluations that read a few bodies (root functions on the
/// suspension stroke, floor sensors).
pub fn forward_kinematics_of(
    model: &Model,
    data: &mut Data,
    t: f64,
    q: &[f64],
    v: &[f64],
    needed: &[bool],
) {
    debug_assert_eq!(needed.len(), model.tree.len());
    kinematics_of(model, data, t, q, v, Some(needed));
}

fn kinematics_of(
    model: &Model,
    data: &mut Data,
    t: f64,
    q: &[f64],
    v: &[f64],
    needed: Option<&[bool]>,
) {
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
        if needed.is_some_and(|n| !n[i]) {
            continue;
        }
        let (joint_m_child, v_j, c_j) = match body.joint {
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
                kin.s_cols[i] = [Motion::ZERO; 6];
                (
                    st.world_m_track,
                    st.xi * sd,
                    st.xi * sdd + st.dxi * (sd * sd),
                )
            }
            joint => {
                let r = body.v_offset..body.v_offset + body.nv;
                // the motion subspace goes straight into the workspace
                joint.motion_into(&q[r.clone()], &v[r], &mut kin.s_cols[i])
            }
        };
        let parent_m_body = body.parent_m_joint * joint_m_child;
        let p = body.parent.0;
        let world = kin.world_m_body[p] * parent_m_body;
        let vi = parent_m_body.motion_to_child(&kin.v[p]) + v_j;
        kin.parent_m_body[i] = parent_m_body;
        kin.world_m_body[i] = world;
        kin.v[i] = vi;
        kin.c[i] = c_j + vi.cross_motion(&v_j);
    }
}
