//! How a wheel/rail contact model plugs into the vehicle: a [`ContactProvider`] adds, for each
//! wheelset on rails, its normal-contact constraints (multipliers = wheel loads Q, thesis
//! §4.1.2) and its creep-force elements to the multibody model being built.

use pneumetro_multibody::{BodyId, ModelBuilder};
use pneumetro_wheelrail::{WheelsetGeometry, WheelsetGeometrySpec};
use std::sync::{Arc, Mutex, OnceLock};

/// What a contact model needs to know about a wheelset.
#[derive(Clone, Debug, PartialEq)]
pub struct WheelsetInfo {
    /// Wheelset name.
    pub name: String,
    /// Wheelset body (6 dof relative to its track frame, sequence x-z-y so that the spin angle
    /// is the last Cardan angle).
    pub body: BodyId,
    /// The wheelset's track frame (a massless body moving along the track).
    pub track_frame: BodyId,
    /// Nominal rolling radius r₀, m.
    pub wheel_radius_m: f64,
    /// Lateral semi-distance of the nominal rolling circles b₀, m.
    pub contact_semi_distance_m: f64,
}

/// A wheel/rail contact model. `attach` is called once while the vehicle's multibody model is
/// built, after every body, force element and probe of the vehicle file has been added.
/// Constraints added here become rows of the vehicle DAE (their multipliers are logged as
/// `constraint_row_names`); force elements may read the multipliers (creep forces need Q)
/// through [`pneumetro_multibody::forces::ForceElement::multiplier_rows`].
pub trait ContactProvider: Send + Sync {
    /// Adds the contact constraints and creep-force elements of `wheelsets`.
    fn attach(&self, builder: &mut ModelBuilder, wheelsets: &[WheelsetInfo]) -> Result<(), String>;
}

/// The wheel/rail contact of crates/wheelrail as a [`ContactProvider`]: per wheelset two
/// normal-contact constraints (or elastic Hertz contact) and a creep-force element, from one
/// contact model (profiles, tables, creep law) shared by every wheelset, on the given rails.
#[derive(Clone, Debug)]
pub struct WheelRailContact {
    /// Contact geometry tables and settings.
    pub model: Arc<pneumetro_wheelrail::contact::WheelsetContactModel>,
    /// Rail positions along the track (irregularities, twist rig).
    pub rails: Arc<dyn pneumetro_wheelrail::contact::RailInput>,
}

impl WheelRailContact {
    /// S1002 wheels on 60E1 rails inclined 1:40 for wheels of nominal radius `radius_m`, with
    /// `settings`, on `rails`.
    pub fn s1002_60e1(
        radius_m: f64,
        settings: pneumetro_wheelrail::contact::ContactSettings,
        rails: Arc<dyn pneumetro_wheelrail::contact::RailInput>,
    ) -> Result<Self, String> {
        let geometry = s1002_60e1_geometry(radius_m).map_err(|e| e.to_string())?;
        let model = pneumetro_wheelrail::contact::WheelsetContactModel::new(geometry, settings)
            .map_err(|e| e.to_string())?;
        Ok(Self {
            model: Arc::new(model),
            rails,
        })
    }
}

/// The contact geometry of S1002 wheels of nominal radius `radius_m` on 60E1 rails inclined
/// 1:40, built once per radius and process: building its contact tables costs about as much
/// as a 100 s comfort run, and every run of a batch on the same wheels needs the same tables
/// (the build is deterministic, so a shared table gives the bits of a fresh one).
pub fn s1002_60e1_geometry(
    radius_m: f64,
) -> Result<Arc<WheelsetGeometry>, pneumetro_wheelrail::WheelRailError> {
    /// Geometries built so far, keyed on the bits of the nominal radius.
    type Built = Vec<(u64, Arc<WheelsetGeometry>)>;
    static BUILT: OnceLock<Mutex<Built>> = OnceLock::new();
    // the lock is held while a table is built, so that parallel runs wait for one build
    // instead of each making its own; a poisoned lock only means another build panicked
    let mut built = BUILT
        .get_or_init(|| Mutex::new(Vec::new()))
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some((_, g)) = built.iter().find(|(bits, _)| *bits == radius_m.to_bits()) {
        return Ok(g.clone());
    }
    let g = Arc::new(WheelsetGeometry::build(&WheelsetGeometrySpec::s1002_60e1(
        radius_m,
    ))?);
    built.push((radius_m.to_bits(), g.clone()));
    Ok(g)
}

impl ContactProvider for WheelRailContact {
    fn attach(&self, builder: &mut ModelBuilder, wheelsets: &[WheelsetInfo]) -> Result<(), String> {
        let bodies: Vec<pneumetro_wheelrail::contact::WheelsetBodies> = wheelsets
            .iter()
            .map(|w| pneumetro_wheelrail::contact::WheelsetBodies {
                name: w.name.clone(),
                wheelset: w.body,
                track_frame: w.track_frame,
            })
            .collect();
        pneumetro_wheelrail::contact::attach(
            builder,
            &bodies,
            self.model.clone(),
            self.rails.clone(),
        )
        .map(|_| ())
        .map_err(|e| e.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometry_is_built_once_per_radius_and_gives_the_bits_of_a_fresh_build() {
        let a = s1002_60e1_geometry(0.42).expect("S1002 r0 = 0.42 m");
        let b = s1002_60e1_geometry(0.42).expect("S1002 r0 = 0.42 m");
        assert!(
            Arc::ptr_eq(&a, &b),
            "the second request must share the first table"
        );
        // a shared table is the table a fresh build gives
        let fresh = WheelsetGeometry::build(&WheelsetGeometrySpec::s1002_60e1(0.42)).unwrap();
        for y in [-0.008, -0.002, 0.0, 0.003, 0.0075] {
            let (s, f) = (a.rigid_contact(y), fresh.rigid_contact(y));
            assert_eq!(s.z_m.to_bits(), f.z_m.to_bits());
            assert_eq!(s.roll_rad.to_bits(), f.roll_rad.to_bits());
            assert_eq!(s.delta_r_m().to_bits(), f.delta_r_m().to_bits());
        }
        let other = s1002_60e1_geometry(0.40).expect("S1002 r0 = 0.40 m");
        assert!(!Arc::ptr_eq(&a, &other), "another radius has its own table");
    }
}
