//! Wheel/rail contact of a wheelset in the multibody model.
//!
//! A wheelset body moves with 6 dof relative to its own track frame (a massless body on the
//! track at the wheelset's abscissa). The displaced rails form a rigid rail-pair frame (mean
//! lateral and vertical offset, cross-level tilt θ, plus a gauge widening); in it the wheelset
//! has the pose (y', z', φ' = φ − θ). Per wheel the contact is either
//! * a constraint g = z' + H(u, φ') = 0 (thesis §4.1.2): the vertical position and roll of the
//!   wheelset follow the contact geometry and the rail irregularity, and the multiplier of each
//!   row is the wheel load normal to the rail-pair plane (N), the vertical load Q on level
//!   rails; or
//! * elastic: a Hertz force N = (δ/δ₁)^{3/2} from the penetration δ = −g of each zone.
//!
//! H is the gap of the contact tables ([`crate::geometry`]); where a wheel touches in several
//! zones (tread and flange), H is their soft minimum over a blending length ε and the load is
//! shared with the weights w_k = exp(−(h_k − h_min)/ε)/Σ (a regularised two-point contact,
//! smooth for the integrator; ε → 0 is the rigid switch). The creep forces of every loaded zone
//! follow from the creepages of the wheel material point relative to the rail.

mod cache;
mod constraint;
mod element;
mod evaluate;
mod model;

pub use cache::ContactCache;
pub use constraint::WheelRailConstraint;
pub use element::{WHEEL_OUTPUTS, WheelRailForces};
pub use evaluate::{
    ConstraintRow, RAIL_HALF_BASE_M, RailPairFrame, SideContact, WheelsetEvaluation,
    WheelsetKinematics, WheelsetPose, ZoneForces,
};
pub use model::{
    AttachedWheelset, ContactSettings, NormalContact, PerfectRails, RailInput, WheelsetBodies,
    WheelsetContactModel, attach,
};
