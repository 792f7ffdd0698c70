//! The contact of a wheelset at one state: constraint rows, zone loads, creepages and forces.
//! Everything on the stack; nothing allocates.

use super::cache::ContactCache;
use super::model::{NormalContact, WheelsetContactModel};
use crate::creep::{CreepForces, CreepInput, CreepLaw};
use crate::geometry::{MAX_ZONES, SideLookup};
use pneumetro_multibody::spatial::{Mat3, Vec3};
use pneumetro_track::{RailOffset, RailPairOffsets};

/// Pose of a wheelset relative to its track frame, in track axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelsetPose {
    /// Longitudinal offset of the centre from the track frame (m).
    pub x_m: f64,
    /// Lateral position of the centre (m, + left).
    pub y_m: f64,
    /// Height of the centre above the rail-top plane (m).
    pub z_m: f64,
    /// Roll: inclination of the axle in the y–z plane (rad, + lifts the left wheel).
    pub roll_rad: f64,
    /// Yaw of the axle about z (rad).
    pub yaw_rad: f64,
}

impl WheelsetPose {
    /// From the centre position and the axle direction (unit vector along the wheelset's y
    /// axis), both in track axes: roll = atan2(a_z, a_y), yaw = asin(−a_x).
    pub fn from_relative(p: &Vec3, axle: &Vec3) -> Self {
        Self {
            x_m: p.x,
            y_m: p.y,
            z_m: p.z,
            roll_rad: axle.z.atan2(axle.y),
            yaw_rad: (-axle.x).clamp(-1.0, 1.0).asin(),
        }
    }

    /// Direction d (track axes) with φ̇ = d · ω_rel: the rate of the roll angle for a relative
    /// angular velocity ω_rel, independent of the spin about the axle `axle`.
    pub fn roll_rate_direction(axle: &Vec3) -> Vec3 {
        let q = axle.y * axle.y + axle.z * axle.z;
        Vec3::new(1.0, -axle.x * axle.y / q, -axle.x * axle.z / q)
    }
}

/// Contact of one wheel: the table data of every zone, the zone weights and the soft-minimum
/// gap H with its partial derivatives (side frame).
#[derive(Clone, Copy, Debug, Default)]
pub struct SideContact {
    /// Table data per zone.
    pub lookup: SideLookup,
    /// Share of the wheel load carried by each zone (soft-min weights, Σ = 1).
    pub weight: [f64; MAX_ZONES],
    /// H (m).
    pub gap_m: f64,
    /// ∂H/∂u.
    pub dgap_du: f64,
    /// ∂H/∂φ (m).
    pub dgap_droll: f64,
}

impl SideContact {
    fn from_lookup(lookup: SideLookup, blend_m: f64) -> Self {
        let n = lookup.zones;
        let k0 = lookup.lowest();
        let hmin = lookup.zone[k0].gap_m;
        let mut weight = [0.0; MAX_ZONES];
        let mut sum = 0.0;
        for (k, (w, z)) in weight.iter_mut().zip(&lookup.zone).enumerate().take(n) {
            *w = if blend_m > 0.0 {
                (-(z.gap_m - hmin) / blend_m).exp()
            } else if k == k0 {
                1.0
            } else {
                0.0
            };
            sum += *w;
        }
        let (mut du, mut dr) = (0.0, 0.0);
        for (w, z) in weight.iter_mut().zip(&lookup.zone).take(n) {
            *w /= sum;
            du += *w * z.dgap_du;
            dr += *w * z.dgap_droll;
        }
        let gap_m = if blend_m > 0.0 {
            hmin - blend_m * sum.ln()
        } else {
            hmin
        };
        Self {
            lookup,
            weight,
            gap_m,
            dgap_du: du,
            dgap_droll: dr,
        }
    }
}

/// One contact constraint row g = z_c − Δz_rail + H(u, φ) and its partial derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ConstraintRow {
    /// g (m).
    pub value_m: f64,
    /// ∂g/∂y_c (−).
    pub d_lateral: f64,
    /// ∂g/∂z_c (= 1).
    pub d_vertical: f64,
    /// ∂g/∂φ (m).
    pub d_roll: f64,
    /// ∂g/∂t through the rail displacements (m/s).
    pub d_time: f64,
}

/// Loads, kinematics and forces of one contact zone.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ZoneForces {
    /// Normal force (N).
    pub normal_n: f64,
    /// Vertical component of the normal force in track axes (N).
    pub vertical_n: f64,
    /// Contact point, world (m).
    pub point: Vec3,
    /// Contact normal (rail to wheel), world.
    pub normal: Vec3,
    /// Longitudinal tangent, world.
    pub t1: Vec3,
    /// Lateral tangent n × t1, world.
    pub t2: Vec3,
    /// Creepages ξ, η, φ (−, −, 1/m).
    pub creepage: [f64; 3],
    /// Creep forces.
    pub creep: CreepForces,
    /// Hertz semi-axes a (rolling), b (m).
    pub semi_axes_m: [f64; 2],
    /// Contact angle (rad, side frame).
    pub contact_angle_rad: f64,
    /// Rolling radius (m).
    pub rolling_radius_m: f64,
}

/// The contact of a whole wheelset at one state.
#[derive(Clone, Copy, Debug, Default)]
pub struct WheelsetEvaluation {
    /// Pose relative to the track frame.
    pub pose: WheelsetPose,
    /// Left and right wheel contacts.
    pub sides: [SideContact; 2],
    /// Per wheel and zone.
    pub zones: [[ZoneForces; MAX_ZONES]; 2],
    /// Vertical wheel loads Q (N, track z): vertical components of the zone normal forces.
    pub q_n: [f64; 2],
    /// Lateral force of the rail on each wheel in track axes, Y (N).
    pub y_n: [f64; 2],
    /// Total force of the rails on the wheelset (world, N).
    pub force: Vec3,
    /// Total moment about the wheelset centre (world, N m).
    pub moment: Vec3,
    /// Rolling speed used for the creepages (m/s).
    pub rolling_speed_m_s: f64,
    /// Whether the pose fell outside the contact tables.
    pub clamped: bool,
}

/// Kinematic input of [`WheelsetContactModel::evaluate`].
#[derive(Clone, Copy, Debug)]
pub struct WheelsetKinematics {
    /// world_R_track of the wheelset's track frame.
    pub track_rot: Mat3,
    /// Wheelset centre, world (m).
    pub centre: Vec3,
    /// Velocity of the wheelset centre, world (m/s).
    pub velocity: Vec3,
    /// Angular velocity of the wheelset, world (rad/s).
    pub omega: Vec3,
    /// Relative rates of the pose: ẏ, ż (track axes, m/s) and φ̇ (rad/s).
    pub pose_rates: [f64; 3],
}

/// Half the distance over which a cross level tilts the rail pair (m): the base 2b = 1.5 m of
/// the cross-level definition (docs/standards.md#ore-b176, #irregularity-synthesis).
pub const RAIL_HALF_BASE_M: f64 = 0.75;

/// The displaced rail pair at one abscissa as a rigid frame: mean lateral and vertical offset,
/// gauge widening and cross-level angle θ = (Δz_L − Δz_R)/(2b) (the rail heads tilt with the
/// cross level, as on a tilted sleeper or a rig jack), with their time derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RailPairFrame {
    /// Mean lateral offset (m).
    pub dy_m: f64,
    /// Mean vertical offset (m).
    pub dz_m: f64,
    /// Gauge widening Δy_L − Δy_R (m).
    pub widening_m: f64,
    /// Cross-level angle (rad, + raises the left rail).
    pub theta_rad: f64,
    /// Rates of the four (m/s, rad/s).
    pub rates: [f64; 4],
}

impl RailPairFrame {
    /// The frame of `rails`; `ds_dt` turns slopes along the track into time derivatives.
    pub fn new(rails: &RailPairOffsets, ds_dt: f64) -> Self {
        let (l, r) = (&rails.left, &rails.right);
        let lat = |o: &RailOffset| o.lateral_ds * ds_dt;
        let ver = |o: &RailOffset| o.vertical_ds * ds_dt + o.vertical_dt;
        let b2 = 2.0 * RAIL_HALF_BASE_M;
        Self {
            dy_m: 0.5 * (l.lateral_m + r.lateral_m),
            dz_m: 0.5 * (l.vertical_m + r.vertical_m),
            widening_m: l.lateral_m - r.lateral_m,
            theta_rad: (l.vertical_m - r.vertical_m) / b2,
            rates: [
                0.5 * (lat(l) + lat(r)),
                0.5 * (ver(l) + ver(r)),
                lat(l) - lat(r),
                (ver(l) - ver(r)) / b2,
            ],
        }
    }
}

/// A wheelset pose seen from the rail-pair frame.
#[derive(Clone, Copy, Debug)]
struct Local {
    y: f64,
    z: f64,
    roll: f64,
    c: f64,
    s: f64,
}

impl Local {
    fn new(pose: &WheelsetPose, f: &RailPairFrame) -> Self {
        let (s, c) = f.theta_rad.sin_cos();
        let (dy, dz) = (pose.y_m - f.dy_m, pose.z_m - f.dz_m);
        Self {
            y: c * dy + s * dz,
            z: -s * dy + c * dz,
            roll: pose.roll_rad - f.theta_rad,
            c,
            s,
        }
    }
}

/// Constraint row of side `k` for gap `h` with partials `hu`, `hphi` (side frame).
fn row(k: usize, f: &RailPairFrame, p: &Local, h: f64, hu: f64, hphi: f64) -> ConstraintRow {
    // left: u = y' − w/2, φ_side = φ'; right (mirrored): u = −(y' + w/2), φ_side = −φ'
    let m = if k == 0 { 1.0 } else { -1.0 };
    let d_lateral = -p.s + m * hu * p.c;
    let d_vertical = p.c + m * hu * p.s;
    let d_roll = m * hphi;
    let d_theta = -p.y + m * hu * p.z - m * hphi;
    let d_widening = -0.5 * hu;
    ConstraintRow {
        value_m: p.z + h,
        d_lateral,
        d_vertical,
        d_roll,
        d_time: -d_lateral * f.rates[0] - d_vertical * f.rates[1]
            + d_widening * f.rates[2]
            + d_theta * f.rates[3],
    }
}

impl WheelsetContactModel {
    /// Contacts of both wheels for `pose` with rails displaced by `rails`.
    pub fn sides(&self, pose: &WheelsetPose, rails: &RailPairOffsets) -> [SideContact; 2] {
        self.sides_cached(pose, rails, None)
    }

    /// [`Self::sides`] through the memo `cache` of the wheelset (same result bit for bit).
    pub(crate) fn sides_cached(
        &self,
        pose: &WheelsetPose,
        rails: &RailPairOffsets,
        cache: Option<&ContactCache>,
    ) -> [SideContact; 2] {
        let f = RailPairFrame::new(rails, 0.0);
        self.sides_in(&f, &Local::new(pose, &f), cache)
    }

    fn sides_in(
        &self,
        f: &RailPairFrame,
        p: &Local,
        cache: Option<&ContactCache>,
    ) -> [SideContact; 2] {
        let w = 0.5 * f.widening_m;
        let compute = || {
            let (l, r) = self.geometry.lookup(p.y, p.roll, w, -w);
            let eps = self.settings.two_point_blend_m;
            [
                SideContact::from_lookup(l, eps),
                SideContact::from_lookup(r, eps),
            ]
        };
        match cache {
            Some(c) => c.sides(p.y, p.roll, w, compute),
            None => compute(),
        }
    }

    /// Both constraint rows; `ds_dt` is the speed of the wheelset along the track (m/s), which
    /// turns the rail slopes into time derivatives.
    pub fn constraint_rows(
        &self,
        pose: &WheelsetPose,
        rails: &RailPairOffsets,
        ds_dt: f64,
        sides: &[SideContact; 2],
    ) -> [ConstraintRow; 2] {
        let f = RailPairFrame::new(rails, ds_dt);
        let p = Local::new(pose, &f);
        [0, 1].map(|k| {
            row(
                k,
                &f,
                &p,
                sides[k].gap_m,
                sides[k].dgap_du,
                sides[k].dgap_droll,
            )
        })
    }

    /// Pose (track frame) of a wheelset resting on `rails` (rigid contact, zero yaw) at the
    /// lateral position `y_rails` measured in the rail-pair frame (0: centred on the rails).
    pub fn seat(&self, y_rails: f64, rails: &RailPairOffsets) -> WheelsetPose {
        let f = RailPairFrame::new(rails, 0.0);
        let (s, c) = f.theta_rad.sin_cos();
        let w = 0.5 * f.widening_m;
        let contact = self.geometry.rigid_contact_on(y_rails, [w, -w], [0.0; 2]);
        let zl = contact.z_m;
        WheelsetPose {
            x_m: 0.0,
            y_m: f.dy_m + c * y_rails - s * zl,
            z_m: f.dz_m + s * y_rails + c * zl,
            roll_rad: contact.roll_rad + f.theta_rad,
            yaw_rad: 0.0,
        }
    }

    /// Full evaluation: zone loads (`loads` = the multipliers of the two constraint rows with
    /// constraint contact; ignored for Hertz contact), creepages and creep forces, and the
    /// resulting wrench on the wheelset.
    pub fn evaluate(
        &self,
        pose: &WheelsetPose,
        rails: &RailPairOffsets,
        kin: &WheelsetKinematics,
        loads: [f64; 2],
        ds_dt: f64,
    ) -> WheelsetEvaluation {
        self.evaluate_cached(pose, rails, kin, loads, ds_dt, None)
    }

    /// [`Self::evaluate`] with the table lookups through the memo `cache` of the wheelset
    /// (same result bit for bit).
    pub(crate) fn evaluate_cached(
        &self,
        pose: &WheelsetPose,
        rails: &RailPairOffsets,
        kin: &WheelsetKinematics,
        loads: [f64; 2],
        ds_dt: f64,
        cache: Option<&ContactCache>,
    ) -> WheelsetEvaluation {
        let frame = RailPairFrame::new(rails, ds_dt);
        let local = Local::new(pose, &frame);
        let sides = self.sides_in(&frame, &local, cache);
        let mut ev = WheelsetEvaluation {
            pose: *pose,
            sides,
            clamped: sides[0].lookup.clamped || sides[1].lookup.clamped,
            ..WheelsetEvaluation::default()
        };
        let m = self.geometry.material();
        let rot = &kin.track_rot;
        let t1 = rot.column(0).into_owned();
        let v_roll = kin.velocity.dot(&t1);
        let vmin = self.settings.min_speed_m_s;
        let v_ref = (v_roll * v_roll + vmin * vmin).sqrt();
        ev.rolling_speed_m_s = v_ref;
        let (sy, cy) = pose.yaw_rad.sin_cos();
        let (st, ct) = (local.s, local.c);
        // rail-pair axes → track axes: rotation about x by θ
        let tilt = |v: Vec3| Vec3::new(v.x, ct * v.y - st * v.z, st * v.y + ct * v.z);
        let rail_velocity = |k: usize| {
            let o = if k == 0 { &rails.left } else { &rails.right };
            rot * Vec3::new(0.0, 0.0, o.vertical_dt)
        };
        for k in 0..2 {
            let side = &sides[k];
            let mirror = if k == 0 { 1.0 } else { -1.0 };
            for z in 0..side.lookup.zones {
                let cp = &side.lookup.zone[z];
                let normal_n = match self.settings.normal {
                    // zones carrying less than 1e-9 of the wheel load are out of contact
                    NormalContact::Constraint if side.weight[z] < 1e-9 => 0.0,
                    NormalContact::Constraint => {
                        side.weight[z] * loads[k] * (1.0 + cp.dgap_du * cp.dgap_du).sqrt()
                    }
                    NormalContact::Hertz { damping_n_s_per_m } => {
                        let g = row(k, &frame, &local, cp.gap_m, cp.dgap_du, cp.dgap_droll);
                        let pen = -g.value_m;
                        if pen <= 0.0 || cp.interior <= 0.0 {
                            0.0
                        } else {
                            let rate = -(g.d_lateral * kin.pose_rates[0]
                                + g.d_vertical * kin.pose_rates[1]
                                + g.d_roll * kin.pose_rates[2]
                                + g.d_time);
                            (cp.interior * cp.hertz().load(pen) + damping_n_s_per_m * rate).max(0.0)
                        }
                    }
                };
                // geometry in rail-pair axes (side frame mirrored for the right wheel, yaw about
                // z), then tilted into track axes
                let cyy = mirror * cp.dy_m;
                let offset = tilt(Vec3::new(-sy * cyy, cy * cyy, cp.dz_m));
                // normal from the gap gradient (−tan δ), consistent with the constraint rows
                let q = 1.0 / (1.0 + cp.dgap_du * cp.dgap_du).sqrt();
                let n_track = tilt(Vec3::new(0.0, mirror * cp.dgap_du * q, q));
                let point = kin.centre + rot * offset;
                let normal = rot * n_track;
                let t2 = normal.cross(&t1);
                let mut zf = ZoneForces {
                    normal_n,
                    vertical_n: normal_n * n_track.z,
                    point,
                    normal,
                    t1,
                    t2,
                    contact_angle_rad: cp.contact_angle_rad,
                    rolling_radius_m: cp.rolling_radius_m,
                    ..ZoneForces::default()
                };
                if normal_n > 0.0 {
                    let v_point =
                        kin.velocity + kin.omega.cross(&(point - kin.centre)) - rail_velocity(k);
                    let xi = v_point.dot(&t1) / v_ref;
                    let eta = v_point.dot(&t2) / v_ref;
                    let spin = kin.omega.dot(&normal) / v_ref;
                    let (a, b) = cp.hertz().semi_axes(normal_n);
                    let input = CreepInput {
                        a_m: a,
                        b_m: b,
                        normal_force_n: normal_n,
                        xi,
                        eta,
                        spin_per_m: spin,
                        friction: self.settings.friction,
                        shear_modulus_pa: m.shear_modulus_pa,
                        kalker: cp.kalker(),
                    };
                    let law = &self.settings.creep_law;
                    let creep = match cache {
                        // the closed-form laws cost less than the memo
                        Some(c) if matches!(law, CreepLaw::Fastsim(_)) => {
                            c.creep(k, z, &input, || law.forces(&input))
                        }
                        _ => law.forces(&input),
                    };
                    zf.creepage = [xi, eta, spin];
                    zf.creep = creep;
                    zf.semi_axes_m = [a, b];
                    let mut force = creep.fx_n * t1 + creep.fy_n * t2;
                    let total = force + normal_n * normal;
                    if !matches!(self.settings.normal, NormalContact::Constraint) {
                        force = total;
                    }
                    ev.moment += (point - kin.centre).cross(&force) + creep.mz_nm * normal;
                    ev.force += force;
                    ev.y_n[k] += (rot.transpose() * total).y;
                }
                ev.q_n[k] += zf.vertical_n;
                ev.zones[k][z] = zf;
            }
        }
        ev
    }
}
