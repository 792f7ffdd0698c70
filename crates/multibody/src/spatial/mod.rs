//! Spatial (6-D) vector algebra in Featherstone's convention: a spatial vector is a pair
//! (angular; linear) expressed in the coordinates of a frame and referred to its origin.
//!
//! Frames are named in the identifiers: `a_m_b` is the pose of frame b in frame a (a point with
//! coordinates p in b has coordinates `a_m_b.rot * p + a_m_b.pos` in a).

mod force;
mod inertia;
mod motion;
mod pose;
mod rotation;

pub use force::Force;
pub use inertia::SpatialInertia;
pub use motion::Motion;
pub use pose::Pose;
pub use rotation::{CardanKinematics, RotationSequence, cardan_xyz, rot_x, rot_y, rot_z, skew};

/// 3-vector of f64 (SI units as documented at each use).
pub type Vec3 = nalgebra::Vector3<f64>;
/// 3 × 3 matrix of f64.
pub type Mat3 = nalgebra::Matrix3<f64>;
