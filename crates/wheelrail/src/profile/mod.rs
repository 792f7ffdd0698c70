//! Wheel and rail profiles (docs/wheel-rail.md#profiles).
//!
//! Every profile is a graph z(y) in its own cross-section coordinates with y positive towards
//! the field side (away from the flange, away from the track centre) and z up, sampled on a
//! fine uniform grid with exact slopes and read back by cubic Hermite interpolation
//! ([`ProfileCurve`]). A wheel profile gives the radius offset F(s) from the nominal radius,
//! r = r0 + F(s); a rail profile gives the head height ζ(η) before inclination.

mod conical;
mod curve;
mod rail;
mod rail60e1;
mod s1002;
mod tabulated;
mod wheel;

pub use conical::{conical_wheel, round_rail};
pub use curve::ProfileCurve;
pub use rail::{PlacedRail, RailProfile};
pub use rail60e1::rail_60e1;
pub use s1002::{s1002, s1002_offset_mm};
pub use tabulated::{rail_from_csv, read_profile_csv, wheel_from_csv};
pub use wheel::WheelProfile;

/// Default sampling step of analytic profiles (m): 0.02 mm.
pub const PROFILE_STEP_M: f64 = 2e-5;
