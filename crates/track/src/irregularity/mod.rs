//! Track irregularities synthesised from one-sided PSDs (docs/standards.md#irregularity-synthesis).
//!
//! Four independent components are synthesised — vertical profile z_v, alignment y_a,
//! cross level h (height difference of the two rails over the base 2b = 1.5 m) and gauge
//! deviation g — and combined per rail (docs/standards.md#irregularity-synthesis item 3):
//! z_L = z_v + h/2, z_R = z_v − h/2, y_L = y_a + g/2, y_R = y_a − g/2
//! (y to the left, z up; a positive gauge deviation widens the track).

mod psd;
mod rng;
mod sampled;
mod synthesis;
mod welch;

pub use psd::{Component, Spectrum};
pub use rng::SplitMix64;
pub use sampled::{ComponentSet, Irregularity, IrregularityParams};
pub use synthesis::SumOfCosines;
pub use welch::{WelchPsd, welch_psd};

/// Displacement of one rail from its design position, in the track frame, with its rates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RailOffset {
    /// Lateral displacement (m), positive to the left.
    pub lateral_m: f64,
    /// Vertical displacement (m), positive up.
    pub vertical_m: f64,
    /// d(lateral)/ds (m/m).
    pub lateral_ds: f64,
    /// d(vertical)/ds (m/m).
    pub vertical_ds: f64,
    /// d²(lateral)/ds² (1/m).
    pub lateral_ds2: f64,
    /// d²(vertical)/ds² (1/m).
    pub vertical_ds2: f64,
    /// ∂(vertical)/∂t at fixed s (m/s): imposed rig motion.
    pub vertical_dt: f64,
}

impl RailOffset {
    /// Sum of two offsets (irregularity plus rig displacement).
    pub fn plus(self, o: RailOffset) -> RailOffset {
        RailOffset {
            lateral_m: self.lateral_m + o.lateral_m,
            vertical_m: self.vertical_m + o.vertical_m,
            lateral_ds: self.lateral_ds + o.lateral_ds,
            vertical_ds: self.vertical_ds + o.vertical_ds,
            lateral_ds2: self.lateral_ds2 + o.lateral_ds2,
            vertical_ds2: self.vertical_ds2 + o.vertical_ds2,
            vertical_dt: self.vertical_dt + o.vertical_dt,
        }
    }
}

/// Offsets of the left and right rails at one abscissa.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RailPairOffsets {
    /// Left rail (y > 0).
    pub left: RailOffset,
    /// Right rail (y < 0).
    pub right: RailOffset,
}
