//! Force elements: the `ForceElement` trait, what an element sees ([`ForceContext`]), where it
//! puts its forces ([`WrenchSink`]) and the usual elements of a railway vehicle model.
//!
//! An element computes forces at points of bodies; the engine turns them into generalised
//! forces Q = Σ Jᵀ f through the backward pass of the recursive Newton–Euler algorithm (the
//! body Jacobians are never formed). Elements must not allocate in [`ForceElement::apply`].

mod applied_load;
mod bumpstop;
mod bushing;
mod port_force;
mod relative;
mod table;
mod torsion_spring;

pub use applied_load::{AppliedLoad, LoadDirection};
pub use bumpstop::{Bumpstop, BumpstopLaw};
pub use bushing::Bushing;
pub use port_force::PortForce;
pub use relative::{PointPair, RelativeKinematics};
pub use table::{Table1D, TableError};
pub use torsion_spring::TorsionSpring;

use crate::data::Kinematics;
use crate::model::{BodyId, BodyPoint, Model};
use crate::spatial::{Force, Vec3};
pub use pneumetro_dae::EvalError;

/// What a force element sees during one evaluation.
pub struct ForceContext<'a> {
    /// Time, s.
    pub t: f64,
    /// The compiled model.
    pub model: &'a Model,
    /// Positions and velocities of every body (after [`crate::forward_kinematics`]).
    pub kin: &'a Kinematics,
    /// The model's external inputs (e.g. air-spring forces set by the pneumatic circuit), SI.
    pub inputs: &'a [f64],
    /// Constraint multipliers λ of every constraint row (e.g. wheel loads Q, N).
    pub multipliers: &'a [f64],
    /// This element's discrete modes (length [`ForceElement::num_modes`]).
    pub modes: &'a [i8],
}

/// Accumulates the forces of elements as spatial forces on bodies (body coordinates).
pub struct WrenchSink<'a> {
    kin: &'a Kinematics,
    f_ext: &'a mut [Force],
}

impl<'a> WrenchSink<'a> {
    /// A sink writing into `f_ext` (one entry per body).
    pub fn new(kin: &'a Kinematics, f_ext: &'a mut [Force]) -> Self {
        Self { kin, f_ext }
    }

    /// Adds the force `f_world` (N, world axes) acting on `body` at the world point `x_world`.
    pub fn add_force_at_world_point(&mut self, body: BodyId, x_world: &Vec3, f_world: &Vec3) {
        if body == BodyId::GROUND {
            return;
        }
        let pose = &self.kin.world_m_body[body.0];
        let p = pose.rot.transpose() * (x_world - pose.pos);
        let f = pose.rot.transpose() * f_world;
        self.f_ext[body.0] += Force::at_point(&p, &f);
    }

    /// Adds `f_world` (N, world axes) acting on the body point `point`.
    pub fn add_force_at_point(&mut self, point: &BodyPoint, f_world: &Vec3) {
        if point.body == BodyId::GROUND {
            return;
        }
        let pose = &self.kin.world_m_body[point.body.0];
        let f = pose.rot.transpose() * f_world;
        self.f_ext[point.body.0] += Force::at_point(&point.point_m, &f);
    }

    /// Adds the pure moment `n_world` (N·m, world axes) on `body`.
    pub fn add_moment(&mut self, body: BodyId, n_world: &Vec3) {
        if body == BodyId::GROUND {
            return;
        }
        let pose = &self.kin.world_m_body[body.0];
        self.f_ext[body.0].ang += pose.rot.transpose() * n_world;
    }

    /// Adds an action-reaction pair: `f_world` on `b` and −`f_world` on `a`, both applied at the
    /// world point `x_world` (so the pair transmits no spurious moment).
    pub fn add_pair_at_world_point(
        &mut self,
        a: BodyId,
        b: BodyId,
        x_world: &Vec3,
        f_world: &Vec3,
    ) {
        self.add_force_at_world_point(b, x_world, f_world);
        self.add_force_at_world_point(a, x_world, &-f_world);
    }
}

/// A force law between bodies (or between a body and the ground).
pub trait ForceElement: Send + Sync + std::fmt::Debug {
    /// Element name (unique in a model; used in messages and logs).
    fn name(&self) -> &str;

    /// Bodies the element acts on (fixes the sparsity pattern).
    fn bodies(&self) -> Vec<BodyId>;

    /// Indices of the model inputs the element reads.
    fn input_indices(&self) -> Vec<usize> {
        Vec::new()
    }

    /// Constraint rows whose multipliers the element reads (e.g. creep forces read Q).
    fn multiplier_rows(&self) -> Vec<usize> {
        Vec::new()
    }

    /// Forces of the current state into `sink`. Must not allocate.
    fn apply(&self, ctx: &ForceContext<'_>, sink: &mut WrenchSink<'_>) -> Result<(), EvalError>;

    /// Elastic energy stored in the element, J (0 for non-conservative elements).
    fn potential_energy(&self, _ctx: &ForceContext<'_>) -> f64 {
        0.0
    }

    /// Number of discrete modes (event-switched elements).
    fn num_modes(&self) -> usize {
        0
    }

    /// Sets the modes consistent with the current state.
    fn init_modes(&self, _ctx: &ForceContext<'_>, _modes: &mut [i8]) {}

    /// Number of root functions.
    fn num_roots(&self) -> usize {
        0
    }

    /// Root functions (continuous within a mode); an event is a sign change.
    fn roots(&self, _ctx: &ForceContext<'_>, _g: &mut [f64]) {}

    /// Updates the modes after root `k` fired in direction `fired[k]` (+1 rising, −1 falling).
    /// Returns whether a mode changed.
    fn handle_event(&self, _ctx: &ForceContext<'_>, _fired: &[i8], _modes: &mut [i8]) -> bool {
        false
    }

    /// Whether every mode switch of the element leaves its force continuous at the root (the
    /// switched term vanishes there, e.g. an undamped stop touching at its clearance), so that
    /// the integrator may keep its history across the event (`EventAction::ContinueSwitched`).
    /// Default `false`: a switch makes the accelerations jump and the state is re-initialised.
    fn switches_are_continuous(&self) -> bool {
        false
    }

    /// Names of the logged outputs (with units).
    fn output_names(&self) -> Vec<String> {
        Vec::new()
    }

    /// Logged outputs (length of [`ForceElement::output_names`]).
    fn outputs(&self, _ctx: &ForceContext<'_>, _out: &mut [f64]) {}
}
