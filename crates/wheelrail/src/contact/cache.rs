//! Memo of the rail offsets, table lookups and creep forces of one wheelset, shared by its
//! contact constraint and its creep-force element: within one residual both evaluate the same
//! state, so the second asks for exactly the inputs the first computed and reuses the result.
//! The creep forces of each zone are kept with their inputs too: a finite-difference Jacobian
//! column that moves another body (carbody, bogie, pneumatic state) leaves this wheelset's
//! contact inputs bit for bit the same, and FASTSIM is the costliest part of the contact.
//!
//! Entries are keyed on the bit patterns of the inputs, so a hit returns bit for bit what the
//! computation would give (results never depend on the order or the number of evaluations).
//! The memo is behind a mutex taken with `try_lock`: a caller that finds it busy (another
//! thread evaluating the same model) simply computes. Nothing allocates.

use super::evaluate::SideContact;
use crate::creep::{CreepForces, CreepInput};
use crate::geometry::MAX_ZONES;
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
    /// Per wheel and zone: the bits of the last creep input and its forces.
    creep: [[Option<CreepMemo>; MAX_ZONES]; 2],
}

/// Number of values of a [`CreepInput`].
const CREEP_KEY_LEN: usize = 12;

/// The bits of a creep input and its forces.
type CreepMemo = ([u64; CREEP_KEY_LEN], CreepForces);

/// The bit patterns of every field of `i`.
fn creep_key(i: &CreepInput) -> [u64; CREEP_KEY_LEN] {
    [
        i.a_m,
        i.b_m,
        i.normal_force_n,
        i.xi,
        i.eta,
        i.spin_per_m,
        i.friction,
        i.shear_modulus_pa,
        i.kalker.c11,
        i.kalker.c22,
        i.kalker.c23,
        i.kalker.c33,
    ]
    .map(f64::to_bits)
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

    /// Creep forces of zone `zone` of wheel `side` (0 left, 1 right) for `input`: the memo if
    /// it holds this input, otherwise `compute()`.
    pub(crate) fn creep(
        &self,
        side: usize,
        zone: usize,
        input: &CreepInput,
        compute: impl FnOnce() -> CreepForces,
    ) -> CreepForces {
        let key = creep_key(input);
        if let Ok(e) = self.entry.try_lock()
            && let Some((k, f)) = e.creep[side][zone]
            && k == key
        {
            return f;
        }
        let forces = compute();
        if let Ok(mut e) = self.entry.try_lock() {
            e.creep[side][zone] = Some((key, forces));
        }
        forces
    }
}
