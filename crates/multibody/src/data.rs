//! The mutable workspace of the algorithms, sized once from a [`Model`].

use crate::constraints::{MAX_ROW_TERMS, RowTerm};
use crate::model::{BodyId, BodyPoint, MAX_JOINT_DOF, Model, ProbeId};
use crate::spatial::{Force, Motion, Pose, SpatialInertia, Vec3};
use crate::track::TrackFrameState;
use nalgebra::DMatrix;

/// Configuration- and velocity-dependent quantities of every body (index 0 = ground), written
/// by [`crate::forward_kinematics`].
#[derive(Clone, Debug)]
pub struct Kinematics {
    /// Time of the evaluation, s.
    pub t: f64,
    /// Reference abscissa s(t), m, and its first two time derivatives.
    pub s: [f64; 3],
    /// parent_m_body of each body.
    pub parent_m_body: Vec<Pose>,
    /// world_m_body of each body.
    pub world_m_body: Vec<Pose>,
    /// Body twist, body coordinates (inertial velocity).
    pub v: Vec<Motion>,
    /// Motion subspace columns of each body's joint, body coordinates.
    pub s_cols: Vec<[Motion; MAX_JOINT_DOF]>,
    /// Velocity-product acceleration c_J + v × v_J, body coordinates.
    pub c: Vec<Motion>,
}

impl Kinematics {
    fn new(nb: usize) -> Self {
        Self {
            t: 0.0,
            s: [0.0; 3],
            parent_m_body: vec![Pose::IDENTITY; nb],
            world_m_body: vec![Pose::IDENTITY; nb],
            v: vec![Motion::ZERO; nb],
            s_cols: vec![[Motion::ZERO; MAX_JOINT_DOF]; nb],
            c: vec![Motion::ZERO; nb],
        }
    }

    /// World position of a body point, m.
    pub fn point_position(&self, p: &BodyPoint) -> Vec3 {
        self.world_m_body[p.body.0].transform_point(&p.point_m)
    }

    /// World velocity of a body point, m/s.
    pub fn point_velocity(&self, p: &BodyPoint) -> Vec3 {
        let pose = &self.world_m_body[p.body.0];
        pose.rot * self.v[p.body.0].point_velocity(&p.point_m)
    }

    /// World velocity of the point of `body` that is at the world position `x`, m/s.
    pub fn velocity_at_world_point(&self, body: BodyId, x: &Vec3) -> Vec3 {
        let pose = &self.world_m_body[body.0];
        let p = pose.inverse_transform_point(x);
        pose.rot * self.v[body.0].point_velocity(&p)
    }

    /// Angular velocity of `body` in world axes, rad/s.
    pub fn angular_velocity(&self, body: BodyId) -> Vec3 {
        self.world_m_body[body.0].rot * self.v[body.0].ang
    }
}

/// Workspace of every algorithm: kinematics, dynamics scratch, mass matrix, constraint buffers,
/// discrete modes. Created once per run by [`Data::new`]; nothing is allocated afterwards.
#[derive(Clone, Debug)]
pub struct Data {
    /// Kinematics of the last [`crate::forward_kinematics`] call.
    pub kin: Kinematics,
    /// Body spatial accelerations of the last RNEA, body coordinates.
    pub a: Vec<Motion>,
    /// Net joint forces of the last RNEA: the spatial force transmitted from the parent to
    /// each body across its joint, body coordinates.
    pub f: Vec<Force>,
    /// External forces on each body (force elements and constraint reactions), body coordinates.
    pub f_ext: Vec<Force>,
    /// Generalised forces of the last RNEA, length nv.
    pub tau: Vec<f64>,
    /// Joint-space mass matrix of the last CRBA, nv × nv.
    pub mass_matrix: DMatrix<f64>,
    /// Composite inertias of the last CRBA.
    pub composite: Vec<SpatialInertia>,
    /// Scratch forces for Jᵀf passes.
    pub f_scratch: Vec<Force>,
    /// Generalised-force scratch, length nv.
    pub gen_scratch: Vec<f64>,
    /// Constraint values h, length nc.
    pub con_value: Vec<f64>,
    /// Explicit time derivatives ∂h/∂t, length nc.
    pub con_dt: Vec<f64>,
    /// Jacobian terms, [`MAX_ROW_TERMS`] per row.
    pub con_terms: Vec<RowTerm>,
    /// Number of terms used per row.
    pub con_nterms: Vec<usize>,
    /// Discrete modes of the force elements.
    pub modes: Vec<i8>,
    /// Force-element outputs (see [`Model::output_names`]).
    pub outputs: Vec<f64>,
    /// Per body, the track frame its track joint was last evaluated at (see
    /// [`TrackFrameMemo`]); `None` for the other bodies and before the first evaluation.
    pub(crate) track_frames: Vec<Option<TrackFrameMemo>>,
}

/// The track frame of a track-following body at one abscissa, kept between
/// [`crate::forward_kinematics`] calls: the Newton iterations and finite-difference columns of
/// one integrator step share the time, hence the abscissa, so the track is sampled once per
/// step. The key is the abscissa's bit pattern and the track's address, so a hit returns the
/// bits a fresh evaluation would give.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TrackFrameMemo {
    /// Address of the track geometry the frame was sampled from.
    pub track: usize,
    /// Bit pattern of s + offset, m.
    pub s_bits: u64,
    /// The frame [`TrackFrameState::from_sample`] gave.
    pub state: TrackFrameState,
}

impl Data {
    /// A workspace sized for `model`.
    pub fn new(model: &Model) -> Self {
        let nb = model.tree.len();
        let nv = model.nv();
        let nc = model.nc();
        Self {
            kin: Kinematics::new(nb),
            a: vec![Motion::ZERO; nb],
            f: vec![Force::ZERO; nb],
            f_ext: vec![Force::ZERO; nb],
            tau: vec![0.0; nv],
            mass_matrix: DMatrix::zeros(nv, nv),
            composite: vec![SpatialInertia::ZERO; nb],
            f_scratch: vec![Force::ZERO; nb],
            gen_scratch: vec![0.0; nv],
            con_value: vec![0.0; nc],
            con_dt: vec![0.0; nc],
            con_terms: vec![RowTerm::default(); nc * MAX_ROW_TERMS],
            con_nterms: vec![0; nc],
            modes: vec![0; model.n_modes()],
            outputs: vec![0.0; model.n_outputs()],
            track_frames: vec![None; nb],
        }
    }

    /// Whether this workspace was sized for `model`.
    pub fn fits(&self, model: &Model) -> bool {
        self.kin.v.len() == model.tree.len()
            && self.tau.len() == model.nv()
            && self.con_value.len() == model.nc()
            && self.modes.len() == model.n_modes()
    }

    /// Value and rate of a probe (m, m/s) from the current kinematics.
    pub fn probe(&self, model: &Model, id: ProbeId) -> (f64, f64) {
        let p = &model.probes[id.0];
        let pa = self.kin.point_position(&p.a);
        let pb = self.kin.point_position(&p.b);
        let va = self.kin.point_velocity(&p.a);
        let vb = self.kin.point_velocity(&p.b);
        let rot_a = self.kin.world_m_body[p.a.body.0].rot;
        let axis_w = rot_a * p.axis;
        let w_a = rot_a * self.kin.v[p.a.body.0].ang;
        let d = pb - pa;
        // d/dt (axis_w · d) with axis_w turning with body a
        let rate = axis_w.dot(&(vb - va)) + w_a.cross(&axis_w).dot(&d);
        (axis_w.dot(&d) - p.reference_m, rate)
    }
}
