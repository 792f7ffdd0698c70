//! Joint kinds and their kinematics (joint transform, motion subspace S, bias c_J).

use crate::spatial::{Mat3, Motion, Pose, RotationSequence, Vec3};
use nalgebra::{Rotation3, Unit};

/// How a body moves relative to its parent. Every joint has as many velocities as coordinates
/// and the velocities are the coordinate rates (v = q̇).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Joint {
    /// Track-following frame (0 dof): the body frame is the track frame at abscissa
    /// s(t) + `offset_m`, with the prescribed speed of the model's [`crate::track::Progression`].
    /// The parent must be the ground. Its motion (curvature, cant, vertical alignment) enters
    /// the dynamics through the recursive algorithms.
    Track {
        /// Abscissa offset from the reference abscissa, m (positive ahead).
        offset_m: f64,
    },
    /// Six dof: translations (x, y, z) along the parent joint frame axes, then three rotation
    /// angles in the given body-fixed sequence. q = (x, y, z, a₁, a₂, a₃) in m and rad.
    Cardan {
        /// Rotation sequence (x-y-z by default; x-z-y for spinning wheelsets).
        sequence: RotationSequence,
    },
    /// One rotation (rad) about a unit axis of the joint frame.
    Revolute {
        /// Unit axis in joint-frame coordinates.
        axis: Vec3,
    },
    /// One translation (m) along a unit axis of the joint frame.
    Prismatic {
        /// Unit axis in joint-frame coordinates.
        axis: Vec3,
    },
    /// No relative motion.
    Fixed,
}

/// Maximum number of dof of one joint.
pub const MAX_JOINT_DOF: usize = 6;

/// Result of a joint evaluation: joint_m_child, motion subspace columns (child coordinates),
/// relative twist v_J = S q̇ and bias c_J = Ṡ q̇ (apparent derivative in child coordinates).
#[derive(Clone, Copy, Debug, Default)]
pub struct JointMotion {
    /// Pose of the child body frame in the joint frame.
    pub joint_m_child: Pose,
    /// Columns of S, the first `nv` entries are used.
    pub s: [Motion; MAX_JOINT_DOF],
    /// Relative twist, child coordinates.
    pub v_j: Motion,
    /// Velocity-product bias Ṡ q̇, child coordinates.
    pub c_j: Motion,
}

impl Joint {
    /// Number of coordinates (= velocities).
    pub fn nv(&self) -> usize {
        match self {
            Joint::Track { .. } | Joint::Fixed => 0,
            Joint::Cardan { .. } => 6,
            Joint::Revolute { .. } | Joint::Prismatic { .. } => 1,
        }
    }

    /// Short name used in messages and in coordinate names.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Joint::Track { .. } => "track",
            Joint::Cardan { .. } => "cardan",
            Joint::Revolute { .. } => "revolute",
            Joint::Prismatic { .. } => "prismatic",
            Joint::Fixed => "fixed",
        }
    }

    /// Name of joint coordinate `k` (x, y, z, rx, ry, rz, angle, displacement).
    pub fn coordinate_name(&self, k: usize) -> &'static str {
        const TRANS: [&str; 3] = ["x", "y", "z"];
        const ROT: [&str; 3] = ["rx", "ry", "rz"];
        match self {
            Joint::Cardan { .. } if k < 3 => TRANS[k],
            Joint::Cardan { sequence } => ROT[sequence.0[(k - 3).min(2)].min(2)],
            Joint::Revolute { .. } => "angle",
            Joint::Prismatic { .. } => "displacement",
            Joint::Track { .. } | Joint::Fixed => "",
        }
    }

    /// Kinematics of a joint with coordinates `q` and rates `qd` (length [`Joint::nv`]).
    /// The track joint is evaluated by the kinematics pass (it needs the track), not here.
    pub fn motion(&self, q: &[f64], qd: &[f64]) -> JointMotion {
        let mut s = [Motion::ZERO; MAX_JOINT_DOF];
        let (joint_m_child, v_j, c_j) = self.motion_into(q, qd, &mut s);
        JointMotion {
            joint_m_child,
            s,
            v_j,
            c_j,
        }
    }

    /// [`Joint::motion`] with the motion subspace written into `s` (all [`MAX_JOINT_DOF`]
    /// columns, unused ones zero); returns the joint transform, v_J and c_J.
    pub fn motion_into(
        &self,
        q: &[f64],
        qd: &[f64],
        s: &mut [Motion; MAX_JOINT_DOF],
    ) -> (Pose, Motion, Motion) {
        match *self {
            Joint::Track { .. } | Joint::Fixed => {
                *s = [Motion::ZERO; MAX_JOINT_DOF];
                (Pose::default(), Motion::default(), Motion::default())
            }
            Joint::Cardan { sequence } => {
                let p = Vec3::new(q[0], q[1], q[2]);
                let a = Vec3::new(q[3], q[4], q[5]);
                let pd = Vec3::new(qd[0], qd[1], qd[2]);
                let ad = Vec3::new(qd[3], qd[4], qd[5]);
                let kin = sequence.kinematics(&a, &ad);
                let rot = kin.rotation;
                let rt = rot.transpose();
                let e = kin.rate_matrix;
                for k in 0..3 {
                    s[k] = Motion::new(Vec3::zeros(), rt.column(k).into_owned());
                    s[3 + k] = Motion::new(e.column(k).into_owned(), Vec3::zeros());
                }
                let w = e * ad;
                let vl = rt * pd;
                (
                    Pose::new(rot, p),
                    Motion::new(w, vl),
                    Motion::new(kin.rate_matrix_derivative, -w.cross(&vl)),
                )
            }
            Joint::Revolute { axis } => {
                let rot: Mat3 =
                    Rotation3::from_axis_angle(&Unit::new_unchecked(axis), q[0]).into_inner();
                *s = [Motion::ZERO; MAX_JOINT_DOF];
                s[0] = Motion::new(axis, Vec3::zeros());
                (
                    Pose::new(rot, Vec3::zeros()),
                    s[0] * qd[0],
                    Motion::default(),
                )
            }
            Joint::Prismatic { axis } => {
                *s = [Motion::ZERO; MAX_JOINT_DOF];
                s[0] = Motion::new(Vec3::zeros(), axis);
                (
                    Pose::translation(axis * q[0]),
                    s[0] * qd[0],
                    Motion::default(),
                )
            }
        }
    }
}
