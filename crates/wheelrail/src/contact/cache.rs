//! Memo of the rail offsets and table lookups of one wheelset, shared by its contact
//! constraint and its creep-force element: within one residual both evaluate the same state,
//! so the second asks for exactly the inputs the first computed and reuses the result.
//!
//! Entries are keyed on the bit patterns of the inputs, so a hit returns bit for bit what the
//! computation would give (results never depend on the order or the number of evaluations).
//! The memo is behind a mutex taken with `try_lock`: a caller that finds it busy (another
//! thread evaluating the same model) simply computes. Nothing allocates.

use super::evaluate::SideContact;
use pneumetro_track::RailPairOffsets;
use std::sync::Mutex;

/// The last rail offsets and the last side contacts of one wheelset with their inputs.
#[derive(Clone, Copy, Debug, Default)]
struct Entry {
    /// (s, t) of `rails`.
    rails_key: Option<[u64; 2]>,
    rails: RailPairOffsets,
    /// (y', φ', half gauge widening) of `sides` (rail-pair frame).
    sides_key: Option<[u64; 3]>,
    sides: [SideContact; 2],
}

/// Shared memo of one wheelset (see the module documentation).
#[derive(Debug, Default)]
pub struct ContactCache {
    entry: Mutex<Entry>,
}

impl ContactCache {
    /// Rail offsets at abscissa `s_m` and time `t_s`: the memo if it holds these inputs,
    /// otherwise `compute()` (stored for the next caller).
    pub(crate) fn rails(
        &self,
        s_m: f64,
        t_s: f64,
        compute: impl FnOnce() -> RailPairOffsets,
    ) -> RailPairOffsets {
        let key = [s_m.to_bits(), t_s.to_bits()];
        if let Ok(e) = self.entry.try_lock()
            && e.rails_key == Some(key)
        {
            return e.rails;
        }
        let rails = compute();
        if let Ok(mut e) = self.entry.try_lock() {
            e.rails_key = Some(key);
            e.rails = rails;
        }
        rails
    }

    /// Contacts of both wheels at the rail-pair pose (`y_m`, `roll_rad`) with half gauge
    /// widening `half_widening_m`: the memo if it holds these inputs, otherwise `compute()`.
    pub(crate) fn sides(
        &self,
        y_m: f64,
        roll_rad: f64,
        half_widening_m: f64,
        compute: impl FnOnce() -> [SideContact; 2],
    ) -> [SideContact; 2] {
        let key = [y_m.to_bits(), roll_rad.to_bits(), half_widening_m.to_bits()];
        if let Ok(e) = self.entry.try_lock()
            && e.sides_key == Some(key)
        {
            return e.sides;
        }
        let sides = compute();
        if let Ok(mut e) = self.entry.try_lock() {
            e.sides_key = Some(key);
            e.sides = sides;
        }
        sides
    }
}
