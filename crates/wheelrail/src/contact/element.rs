//! Creep forces (and elastic normal forces) of a wheelset as a multibody force element.

use super::cache::ContactCache;
use super::constraint::relative_pose;
use super::evaluate::{WheelsetEvaluation, WheelsetKinematics, WheelsetPose};
use super::model::{RailInput, WheelsetContactModel};
use pneumetro_multibody::BodyId;
use pneumetro_multibody::forces::{EvalError, ForceContext, ForceElement, WrenchSink};
use std::sync::Arc;

/// Logged quantities per wheel (`<wheelset>.wheel_rail.<left|right>.<output>`): vertical load Q and
/// lateral force Y of the rail on the wheel (track axes), creep forces and creepages of the
/// most loaded zone, its contact angle, rolling radius and Hertz semi-axes.
pub const WHEEL_OUTPUTS: [&str; 12] = [
    "q_n",
    "y_n",
    "fx_n",
    "fy_n",
    "mz_nm",
    "xi",
    "eta",
    "spin_per_m",
    "contact_angle_rad",
    "rolling_radius_m",
    "a_m",
    "b_m",
];

/// The wheel/rail force element of one wheelset.
#[derive(Debug)]
pub struct WheelRailForces {
    name: String,
    wheelset: BodyId,
    track_frame: BodyId,
    offset_m: f64,
    model: Arc<WheelsetContactModel>,
    rails: Arc<dyn RailInput>,
    load_rows: Option<[usize; 2]>,
    cache: Arc<ContactCache>,
}

impl WheelRailForces {
    /// The element of `wheelset` on `track_frame`; `load_rows` are the global constraint rows
    /// of Q_L, Q_R (constraint contact) or None (elastic contact).
    pub fn new(
        name: &str,
        wheelset: BodyId,
        track_frame: BodyId,
        offset_m: f64,
        model: Arc<WheelsetContactModel>,
        rails: Arc<dyn RailInput>,
        load_rows: Option<[usize; 2]>,
    ) -> Self {
        Self {
            name: format!("{name}.wheel_rail"),
            wheelset,
            track_frame,
            offset_m,
            model,
            rails,
            load_rows,
            cache: Arc::default(),
        }
    }

    /// Shares the rail offsets and table lookups with the wheelset's contact constraint
    /// through `cache` (evaluated once per state instead of once per user).
    pub fn sharing(mut self, cache: Arc<ContactCache>) -> Self {
        self.cache = cache;
        self
    }

    /// Element name.
    pub fn element_name(&self) -> &str {
        &self.name
    }

    /// The contact at the current state of `ctx`.
    pub fn evaluate(&self, ctx: &ForceContext<'_>) -> WheelsetEvaluation {
        let kin = ctx.kin;
        let rel = relative_pose(kin, self.wheelset, self.track_frame);
        let s = kin.s[0] + self.offset_m + rel.pose.x_m;
        let rails = self
            .cache
            .rails(s, ctx.t, || self.rails.rail_offsets(s, ctx.t));
        let tf = &kin.world_m_body[self.track_frame.0];
        let velocity = kin.velocity_at_world_point(self.wheelset, &rel.centre_world);
        let omega = kin.angular_velocity(self.wheelset);
        // rates of the pose relative to the track frame
        let v_rel = tf.rot.transpose()
            * (velocity - kin.velocity_at_world_point(self.track_frame, &rel.centre_world));
        let w_rel = tf.rot.transpose() * (omega - kin.angular_velocity(self.track_frame));
        let roll_rate = WheelsetPose::roll_rate_direction(&rel.axle_track).dot(&w_rel);
        let loads = match self.load_rows {
            Some([l, r]) => [ctx.multipliers[l], ctx.multipliers[r]],
            None => [0.0; 2],
        };
        self.model.evaluate_cached(
            &rel.pose,
            &rails,
            &WheelsetKinematics {
                track_rot: tf.rot,
                centre: rel.centre_world,
                velocity,
                omega,
                pose_rates: [v_rel.y, v_rel.z, roll_rate],
            },
            loads,
            kin.s[1],
            Some(&self.cache),
        )
    }
}

impl ForceElement for WheelRailForces {
    fn name(&self) -> &str {
        &self.name
    }

    fn bodies(&self) -> Vec<BodyId> {
        vec![self.wheelset, self.track_frame]
    }

    fn multiplier_rows(&self) -> Vec<usize> {
        self.load_rows.map_or_else(Vec::new, |r| r.to_vec())
    }

    fn apply(&self, ctx: &ForceContext<'_>, sink: &mut WrenchSink<'_>) -> Result<(), EvalError> {
        let ev = self.evaluate(ctx);
        if ev.clamped {
            return Err(EvalError::Recoverable(format!(
                "{}: wheelset at y = {:.1} mm, roll = {:.1} mrad is outside the contact tables",
                self.name,
                1e3 * ev.pose.y_m,
                1e3 * ev.pose.roll_rad
            )));
        }
        let centre = ctx.kin.world_m_body[self.wheelset.0].pos;
        sink.add_force_at_world_point(self.wheelset, &centre, &ev.force);
        sink.add_moment(self.wheelset, &ev.moment);
        Ok(())
    }

    fn output_names(&self) -> Vec<String> {
        ["left", "right"]
            .iter()
            .flat_map(|side| WHEEL_OUTPUTS.iter().map(move |o| format!("{side}.{o}")))
            .collect()
    }

    fn outputs(&self, ctx: &ForceContext<'_>, out: &mut [f64]) {
        let ev = self.evaluate(ctx);
        for k in 0..2 {
            // the most loaded zone describes the contact
            let zones = &ev.zones[k];
            let mut z = 0;
            for i in 1..ev.sides[k].lookup.zones {
                if zones[i].normal_n > zones[z].normal_n {
                    z = i;
                }
            }
            let zf = &zones[z];
            let f = &mut out[k * WHEEL_OUTPUTS.len()..(k + 1) * WHEEL_OUTPUTS.len()];
            let fx: f64 = zones.iter().map(|q| q.creep.fx_n).sum();
            let fy: f64 = zones.iter().map(|q| q.creep.fy_n).sum();
            let mz: f64 = zones.iter().map(|q| q.creep.mz_nm).sum();
            f.copy_from_slice(&[
                ev.q_n[k],
                ev.y_n[k],
                fx,
                fy,
                mz,
                zf.creepage[0],
                zf.creepage[1],
                zf.creepage[2],
                zf.contact_angle_rad,
                zf.rolling_radius_m,
                zf.semi_axes_m[0],
                zf.semi_axes_m[1],
            ]);
        }
    }
}
