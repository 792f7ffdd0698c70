//! Bumpstop: a stiff spring that acts beyond a clearance in compression and in extension
//! (secondary vertical bumpstops at ±20 mm, thesis §4.1.2).

use super::{EvalError, ForceContext, ForceElement, PointPair, WrenchSink};
use crate::model::BodyId;
use crate::spatial::Vec3;

/// How contact is switched on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BumpstopLaw {
    /// C¹ law without events: with penetration p beyond the clearance, the force magnitude is
    /// k p²/(2w) for 0 < p < w and k (p − w/2) for p ≥ w (transition width w, m).
    Smooth {
        /// Transition width w, m (> 0).
        width_m: f64,
    },
    /// Linear law k p switched by events at p = 0 (modes: −1 compression contact, 0 free,
    /// +1 extension contact); within a mode the force is smooth (IDA's advice,
    /// docs/numerics.md#discontinuities).
    Switched,
}

/// Displacement δ = u·(d − d₀) of point b relative to point a along the unit axis u fixed in
/// body a. Contact in extension when δ > `extension_clearance_m`, in compression when
/// δ < −`compression_clearance_m`; the force opposes the penetration, plus a contact damping.
#[derive(Clone, Debug, PartialEq)]
pub struct Bumpstop {
    /// Element name.
    pub name: String,
    /// The two points.
    pub points: PointPair,
    /// Unit axis in body a.
    pub axis: Vec3,
    /// Relative position (body a axes) at which δ = 0, m.
    pub reference_m: Vec3,
    /// Free travel in compression (> 0), m.
    pub compression_clearance_m: f64,
    /// Free travel in extension (> 0), m.
    pub extension_clearance_m: f64,
    /// Contact stiffness, N/m.
    pub stiffness_n_per_m: f64,
    /// Contact damping, N·s/m (applied only in contact, ramped over the smooth width).
    pub damping_n_s_per_m: f64,
    /// Contact law.
    pub law: BumpstopLaw,
}

impl Bumpstop {
    /// δ (m) and δ̇ (m/s).
    pub fn displacement(&self, ctx: &ForceContext<'_>) -> (f64, f64) {
        let r = self.points.relative(ctx.kin);
        (
            self.axis.dot(&(r.d - self.reference_m)),
            self.axis.dot(&r.d_dot),
        )
    }

    /// Signed penetration beyond the clearance: > 0 in extension contact, < 0 in compression
    /// contact, 0 in the free range.
    fn penetration(&self, delta: f64) -> f64 {
        if delta > self.extension_clearance_m {
            delta - self.extension_clearance_m
        } else if delta < -self.compression_clearance_m {
            delta + self.compression_clearance_m
        } else {
            0.0
        }
    }

    /// Force on b along the axis (N) for displacement δ, rate δ̇ and mode.
    pub fn force(&self, delta: f64, rate: f64, mode: i8) -> f64 {
        let k = self.stiffness_n_per_m;
        match self.law {
            BumpstopLaw::Smooth { width_m: w } => {
                let p = self.penetration(delta);
                let a = p.abs();
                let (mag, ramp) = if a < w {
                    (k * a * a / (2.0 * w), a / w)
                } else {
                    (k * (a - 0.5 * w), 1.0)
                };
                -(mag * p.signum()) - self.damping_n_s_per_m * ramp * rate
            }
            BumpstopLaw::Switched => match mode {
                1 => -k * (delta - self.extension_clearance_m) - self.damping_n_s_per_m * rate,
                -1 => -k * (delta + self.compression_clearance_m) - self.damping_n_s_per_m * rate,
                _ => 0.0,
            },
        }
    }

    fn mode_of(&self, delta: f64) -> i8 {
        if delta > self.extension_clearance_m {
            1
        } else if delta < -self.compression_clearance_m {
            -1
        } else {
            0
        }
    }

    fn mode(&self, ctx: &ForceContext<'_>) -> i8 {
        ctx.modes.first().copied().unwrap_or(0)
    }
}

impl ForceElement for Bumpstop {
    fn name(&self) -> &str {
        &self.name
    }
    fn bodies(&self) -> Vec<BodyId> {
        vec![self.points.a.body, self.points.b.body]
    }
    fn apply(&self, ctx: &ForceContext<'_>, sink: &mut WrenchSink<'_>) -> Result<(), EvalError> {
        let r = self.points.relative(ctx.kin);
        let delta = self.axis.dot(&(r.d - self.reference_m));
        let rate = self.axis.dot(&r.d_dot);
        let f = self.force(delta, rate, self.mode(ctx));
        if f != 0.0 {
            let fw = r.world_r_a * (self.axis * f);
            sink.add_pair_at_world_point(self.points.a.body, self.points.b.body, &r.xb_world, &fw);
        }
        Ok(())
    }
    fn potential_energy(&self, ctx: &ForceContext<'_>) -> f64 {
        let (delta, _) = self.displacement(ctx);
        let k = self.stiffness_n_per_m;
        match self.law {
            BumpstopLaw::Smooth { width_m: w } => {
                let a = self.penetration(delta).abs();
                if a < w {
                    k * a * a * a / (6.0 * w)
                } else {
                    k * (0.5 * a * a - 0.5 * w * a + w * w / 6.0)
                }
            }
            BumpstopLaw::Switched => match self.mode(ctx) {
                1 => 0.5 * k * (delta - self.extension_clearance_m).powi(2),
                -1 => 0.5 * k * (delta + self.compression_clearance_m).powi(2),
                _ => 0.0,
            },
        }
    }
    fn num_modes(&self) -> usize {
        matches!(self.law, BumpstopLaw::Switched) as usize
    }
    fn init_modes(&self, ctx: &ForceContext<'_>, modes: &mut [i8]) {
        if let Some(m) = modes.first_mut() {
            *m = self.mode_of(self.displacement(ctx).0);
        }
    }
    fn num_roots(&self) -> usize {
        2 * matches!(self.law, BumpstopLaw::Switched) as usize
    }
    fn roots(&self, ctx: &ForceContext<'_>, g: &mut [f64]) {
        if g.len() < 2 {
            return;
        }
        let (delta, _) = self.displacement(ctx);
        g[0] = delta - self.extension_clearance_m;
        g[1] = delta + self.compression_clearance_m;
    }
    fn handle_event(&self, _ctx: &ForceContext<'_>, fired: &[i8], modes: &mut [i8]) -> bool {
        if modes.is_empty() || fired.len() < 2 {
            return false;
        }
        let old = modes[0];
        if fired[0] > 0 {
            modes[0] = 1;
        } else if fired[0] < 0 && old == 1 {
            modes[0] = 0;
        }
        if fired[1] < 0 {
            modes[0] = -1;
        } else if fired[1] > 0 && old == -1 {
            modes[0] = 0;
        }
        modes[0] != old
    }
    /// The switched law's spring term k (δ ∓ c) is zero at the clearance where the roots fire
    /// (the stop touches or leaves with zero force, thesis §4.1.2), so without contact damping
    /// the force, and with it the residual, is continuous across the switch (C⁰, the stiffness
    /// jumps from 0 to k). The damping term d δ̇ is not zero there (δ̇ ≠ 0 at a crossing): with
    /// d > 0 the force jumps by d |δ̇| and the accelerations with it.
    fn switches_are_continuous(&self) -> bool {
        self.damping_n_s_per_m == 0.0
    }
    fn output_names(&self) -> Vec<String> {
        vec!["displacement_m".into(), "force_n".into()]
    }
    fn outputs(&self, ctx: &ForceContext<'_>, out: &mut [f64]) {
        let (delta, rate) = self.displacement(ctx);
        out[0] = delta;
        out[1] = self.force(delta, rate, self.mode(ctx));
    }
}
