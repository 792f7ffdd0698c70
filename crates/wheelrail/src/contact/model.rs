//! The contact model of a wheelset (immutable, shared by all wheelsets with the same
//! profiles) and its attachment to a multibody model.

use super::{ContactCache, WheelRailConstraint, WheelRailForces};
use crate::WheelRailError;
use crate::creep::CreepLaw;
use crate::geometry::WheelsetGeometry;
use pneumetro_multibody::{BodyId, Joint, ModelBuilder};
use pneumetro_track::{RailPairOffsets, Track};
use std::sync::Arc;

/// Source of rail displacements (irregularities, rig jacks) along the track.
pub trait RailInput: Send + Sync + std::fmt::Debug {
    /// Offsets of both rails at abscissa `s_m` and time `t_s` (track frame, m).
    fn rail_offsets(&self, s_m: f64, t_s: f64) -> RailPairOffsets;
}

impl RailInput for Track {
    fn rail_offsets(&self, s_m: f64, t_s: f64) -> RailPairOffsets {
        Track::rail_offsets(self, s_m, t_s)
    }
}

/// Rails in their design position.
#[derive(Clone, Copy, Debug, Default)]
pub struct PerfectRails;

impl RailInput for PerfectRails {
    fn rail_offsets(&self, _s_m: f64, _t_s: f64) -> RailPairOffsets {
        RailPairOffsets::default()
    }
}

/// How the normal contact is modelled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NormalContact {
    /// Two algebraic constraints per wheelset; the normal loads are Lagrange multipliers.
    Constraint,
    /// Elastic Hertz contact of every zone, with a viscous term on the approach rate.
    Hertz {
        /// Damping on the approach rate while in contact (N s/m).
        damping_n_s_per_m: f64,
    },
}

/// Settings of the contact of one wheelset type.
#[derive(Clone, Debug)]
pub struct ContactSettings {
    /// Creep force law.
    pub creep_law: CreepLaw,
    /// Coefficient of friction μ.
    pub friction: f64,
    /// Normal contact model.
    pub normal: NormalContact,
    /// Blending length ε of the soft minimum between contact zones (m).
    pub two_point_blend_m: f64,
    /// Speed below which the rolling speed used for creepages is held (m/s): creepages are
    /// slip velocities divided by √(V² + v_min²), so a standing wheelset sees viscous creep
    /// forces instead of a singularity.
    pub min_speed_m_s: f64,
}

impl Default for ContactSettings {
    /// Polach creep forces, μ = 0.3 (dry rail, the value of the Manchester contact benchmark),
    /// constraint normal contact, ε = 0.02 mm, v_min = 0.1 m/s.
    fn default() -> Self {
        Self {
            creep_law: CreepLaw::Polach,
            friction: 0.3,
            normal: NormalContact::Constraint,
            two_point_blend_m: 2e-5,
            min_speed_m_s: 0.1,
        }
    }
}

impl ContactSettings {
    /// Checks the ranges (errors name the field).
    pub fn validate(&self) -> Result<(), WheelRailError> {
        let bad = |field: &str, v: f64, allowed: &str| {
            Err(WheelRailError::invalid(
                "contact settings",
                field,
                v,
                "out of range",
                allowed,
            ))
        };
        if !(self.friction.is_finite() && (0.0..=1.0).contains(&self.friction)) {
            return bad("friction", self.friction, "0 … 1");
        }
        if !(self.two_point_blend_m.is_finite() && (0.0..=1e-3).contains(&self.two_point_blend_m)) {
            return bad("two_point_blend_m", self.two_point_blend_m, "0 … 1 mm");
        }
        if !(self.min_speed_m_s.is_finite()
            && self.min_speed_m_s > 0.0
            && self.min_speed_m_s <= 5.0)
        {
            return bad("min_speed_m_s", self.min_speed_m_s, "0 < v_min ≤ 5 m/s");
        }
        if let NormalContact::Hertz { damping_n_s_per_m } = self.normal
            && !(damping_n_s_per_m.is_finite() && damping_n_s_per_m >= 0.0)
        {
            return bad("damping_n_s_per_m", damping_n_s_per_m, "≥ 0");
        }
        Ok(())
    }
}

/// Geometry tables plus settings: everything a wheelset contact needs at run time.
#[derive(Clone, Debug)]
pub struct WheelsetContactModel {
    /// Contact geometry of the wheelset on its track.
    pub geometry: Arc<WheelsetGeometry>,
    /// Settings.
    pub settings: ContactSettings,
}

impl WheelsetContactModel {
    /// A model from tables and validated settings.
    pub fn new(
        geometry: Arc<WheelsetGeometry>,
        settings: ContactSettings,
    ) -> Result<Self, WheelRailError> {
        settings.validate()?;
        Ok(Self { geometry, settings })
    }
}

/// The bodies of one wheelset in the multibody tree.
#[derive(Clone, Debug, PartialEq)]
pub struct WheelsetBodies {
    /// Name (prefix of the constraint rows and outputs).
    pub name: String,
    /// The wheelset body: 6 dof relative to `track_frame`.
    pub wheelset: BodyId,
    /// The wheelset's track frame (a body with a `Joint::Track`).
    pub track_frame: BodyId,
}

/// What [`attach`] added for one wheelset.
#[derive(Clone, Debug, PartialEq)]
pub struct AttachedWheelset {
    /// Wheelset name.
    pub name: String,
    /// Global constraint rows whose multipliers are Q_left and Q_right (constraint contact).
    pub load_rows: Option<[usize; 2]>,
    /// Name of the creep-force element (its outputs are listed in [`super::WHEEL_OUTPUTS`]).
    pub force_element: String,
}

/// Adds the contact of every wheelset to `builder`: two constraint rows per wheelset (with
/// [`NormalContact::Constraint`]) and one force element (creep forces, and the normal forces
/// of elastic contact).
pub fn attach(
    builder: &mut ModelBuilder,
    wheelsets: &[WheelsetBodies],
    model: Arc<WheelsetContactModel>,
    rails: Arc<dyn RailInput>,
) -> Result<Vec<AttachedWheelset>, WheelRailError> {
    let mut out = Vec::with_capacity(wheelsets.len());
    for w in wheelsets {
        let tree = builder.tree();
        let offset_m = match tree.body(w.track_frame).joint {
            Joint::Track { offset_m } => offset_m,
            _ => {
                return Err(WheelRailError::invalid(
                    &w.name,
                    "track_frame",
                    &tree.body(w.track_frame).name,
                    "the wheelset's reference must be a track-following frame",
                    "a body with a track joint",
                ));
            }
        };
        if tree.body(w.wheelset).parent != w.track_frame || tree.body(w.wheelset).nv != 6 {
            return Err(WheelRailError::invalid(
                &w.name,
                "wheelset",
                &tree.body(w.wheelset).name,
                "a wheelset on rails needs 6 dof relative to its track frame",
                "a Cardan joint whose parent is the track frame",
            ));
        }
        let cache = Arc::new(ContactCache::default());
        let load_rows = match model.settings.normal {
            NormalContact::Constraint => {
                let row = builder.next_constraint_row();
                builder.add_constraint(Box::new(
                    WheelRailConstraint::new(
                        &w.name,
                        w.wheelset,
                        w.track_frame,
                        offset_m,
                        model.clone(),
                        rails.clone(),
                    )
                    .sharing(cache.clone()),
                ));
                Some([row, row + 1])
            }
            NormalContact::Hertz { .. } => None,
        };
        let element = WheelRailForces::new(
            &w.name,
            w.wheelset,
            w.track_frame,
            offset_m,
            model.clone(),
            rails.clone(),
            load_rows,
        )
        .sharing(cache);
        let force_element = element.element_name().to_string();
        builder.add_force(Box::new(element));
        out.push(AttachedWheelset {
            name: w.name.clone(),
            load_rows,
            force_element,
        });
    }
    Ok(out)
}
