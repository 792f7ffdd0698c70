//! The two normal-contact constraints of a wheelset as a multibody constraint (thesis §4.1.2).

use super::cache::ContactCache;
use super::evaluate::WheelsetPose;
use super::model::{RailInput, WheelsetContactModel};
use pneumetro_multibody::BodyId;
use pneumetro_multibody::constraints::{Constraint, ConstraintContext, ConstraintRows, EvalError};
use pneumetro_multibody::data::Kinematics;
use pneumetro_multibody::spatial::Vec3;
use pneumetro_track::RailPairOffsets;
use std::sync::Arc;

/// Rows g_L, g_R = z' + H(u, φ') of one wheelset (pose in the rail-pair frame); multipliers:
/// the wheel loads normal to the rail-pair plane (N), Q_L and Q_R on level rails.
///
/// The rates enter through the relative motion of the wheelset and its track frame:
/// ġ = ∂g/∂y ẏ + ∂g/∂z ż + ∂g/∂φ φ̇ + ∂g/∂t, with ẏ, ż the velocity of the wheelset centre
/// relative to the track-frame point at the same place (track axes), φ̇ = d·ω_rel with d free
/// of the spin, and ∂g/∂t from the rail slopes times the track speed and the rig's rail
/// velocity.
#[derive(Debug)]
pub struct WheelRailConstraint {
    name: String,
    rows: [String; 2],
    wheelset: BodyId,
    track_frame: BodyId,
    offset_m: f64,
    model: Arc<WheelsetContactModel>,
    rails: Arc<dyn RailInput>,
    cache: Arc<ContactCache>,
}

/// Pose of `wheelset` relative to `track_frame`, with the world centre and the world rotation
/// of the track frame.
pub(crate) struct RelativePose {
    pub pose: WheelsetPose,
    pub axle_track: Vec3,
    pub centre_world: Vec3,
}

pub(crate) fn relative_pose(
    kin: &Kinematics,
    wheelset: BodyId,
    track_frame: BodyId,
) -> RelativePose {
    let tf = &kin.world_m_body[track_frame.0];
    let ws = &kin.world_m_body[wheelset.0];
    let p = tf.rot.transpose() * (ws.pos - tf.pos);
    let axle_track = tf.rot.transpose() * ws.rot.column(1).into_owned();
    RelativePose {
        pose: WheelsetPose::from_relative(&p, &axle_track),
        axle_track,
        centre_world: ws.pos,
    }
}

impl WheelRailConstraint {
    /// The constraint of the wheelset `wheelset` on its track frame `track_frame` at abscissa
    /// offset `offset_m` from the vehicle reference.
    pub fn new(
        name: &str,
        wheelset: BodyId,
        track_frame: BodyId,
        offset_m: f64,
        model: Arc<WheelsetContactModel>,
        rails: Arc<dyn RailInput>,
    ) -> Self {
        Self {
            name: format!("{name}.contact"),
            rows: [format!("{name}.left.q_n"), format!("{name}.right.q_n")],
            wheelset,
            track_frame,
            offset_m,
            model,
            rails,
            cache: Arc::default(),
        }
    }

    /// Shares the rail offsets and table lookups with the wheelset's creep-force element
    /// through `cache` (evaluated once per state instead of once per user).
    pub fn sharing(mut self, cache: Arc<ContactCache>) -> Self {
        self.cache = cache;
        self
    }

    pub(crate) fn rails_at(
        &self,
        kin: &Kinematics,
        pose: &WheelsetPose,
        t: f64,
    ) -> (RailPairOffsets, f64) {
        let s = kin.s[0] + self.offset_m + pose.x_m;
        let rails = self.cache.rails(s, t, || self.rails.rail_offsets(s, t));
        (rails, kin.s[1])
    }
}

impl Constraint for WheelRailConstraint {
    fn name(&self) -> &str {
        &self.name
    }

    fn dim(&self) -> usize {
        2
    }

    fn bodies(&self) -> Vec<BodyId> {
        vec![self.wheelset, self.track_frame]
    }

    fn row_name(&self, j: usize) -> String {
        self.rows[j.min(1)].clone()
    }

    fn eval(
        &self,
        ctx: &ConstraintContext<'_>,
        rows: &mut ConstraintRows<'_>,
    ) -> Result<(), EvalError> {
        let kin = ctx.kin;
        let rel = relative_pose(kin, self.wheelset, self.track_frame);
        let (rails, speed) = self.rails_at(kin, &rel.pose, ctx.t);
        let sides = self
            .model
            .sides_cached(&rel.pose, &rails, Some(&self.cache));
        if sides[0].lookup.clamped || sides[1].lookup.clamped {
            return Err(EvalError::Recoverable(format!(
                "{}: wheelset at y = {:.1} mm, roll = {:.1} mrad is outside the contact tables",
                self.name,
                1e3 * rel.pose.y_m,
                1e3 * rel.pose.roll_rad
            )));
        }
        let g = self.model.constraint_rows(&rel.pose, &rails, speed, &sides);
        let rot = kin.world_m_body[self.track_frame.0].rot;
        let d_roll = rot * WheelsetPose::roll_rate_direction(&rel.axle_track);
        for (j, row) in g.iter().enumerate() {
            rows.set(j, row.value_m, row.d_time);
            let dir = rot * Vec3::new(0.0, row.d_lateral, row.d_vertical);
            rows.add_point(j, self.wheelset, &rel.centre_world, &dir);
            rows.add_point(j, self.track_frame, &rel.centre_world, &-dir);
            let ang = d_roll * row.d_roll;
            rows.add_angular(j, self.wheelset, &ang);
            rows.add_angular(j, self.track_frame, &-ang);
        }
        Ok(())
    }
}
