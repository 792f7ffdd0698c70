//! Evaluation of the force elements.

use crate::data::Data;
use crate::forces::{ForceContext, WrenchSink};
use crate::model::{MAX_ELEMENT_MODES, Model};
use crate::spatial::Force;
use pneumetro_dae::EvalError;

/// Zeroes `data.f_ext` and adds the forces of every element (needs
/// [`crate::forward_kinematics`]). `inputs` are the model inputs, `lambda` the constraint
/// multipliers (length nc).
pub fn apply_force_elements(
    model: &Model,
    data: &mut Data,
    t: f64,
    inputs: &[f64],
    lambda: &[f64],
) -> Result<(), EvalError> {
    data.f_ext.iter_mut().for_each(|f| *f = Force::ZERO);
    let mut sink = WrenchSink::new(&data.kin, &mut data.f_ext);
    for (k, f) in model.forces.iter().enumerate() {
        let m0 = model.force_mode_offset[k];
        let ctx = ForceContext {
            t,
            model,
            kin: &data.kin,
            inputs,
            multipliers: lambda,
            modes: &data.modes[m0..m0 + f.num_modes()],
        };
        f.apply(&ctx, &mut sink)?;
    }
    Ok(())
}

/// Sets the discrete modes of every element consistently with the current kinematics.
pub fn init_force_modes(model: &Model, data: &mut Data, t: f64, inputs: &[f64], lambda: &[f64]) {
    for (k, f) in model.forces.iter().enumerate() {
        let m0 = model.force_mode_offset[k];
        let n = f.num_modes();
        let mut modes = [0i8; MAX_ELEMENT_MODES];
        let ctx = ForceContext {
            t,
            model,
            kin: &data.kin,
            inputs,
            multipliers: lambda,
            modes: &data.modes[m0..m0 + n],
        };
        f.init_modes(&ctx, &mut modes[..n]);
        data.modes[m0..m0 + n].copy_from_slice(&modes[..n]);
    }
}

/// Root functions of every element into `g` (length [`Model::n_roots`]).
pub fn force_element_roots(
    model: &Model,
    data: &Data,
    t: f64,
    inputs: &[f64],
    lambda: &[f64],
    g: &mut [f64],
) {
    for (k, f) in model.forces.iter().enumerate() {
        let nr = f.num_roots();
        if nr == 0 {
            continue;
        }
        let (m0, r0, _) = model.force_offsets(k);
        let ctx = ForceContext {
            t,
            model,
            kin: &data.kin,
            inputs,
            multipliers: lambda,
            modes: &data.modes[m0..m0 + f.num_modes()],
        };
        f.roots(&ctx, &mut g[r0..r0 + nr]);
    }
}

/// What the modes of the force elements did at an event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModeSwitch {
    /// No mode changed.
    None,
    /// Modes changed, all of elements whose force is continuous across their switches
    /// ([`crate::forces::ForceElement::switches_are_continuous`]): y, y' stay consistent.
    Continuous,
    /// A mode changed whose force jumps: the accelerations and multipliers must be
    /// re-initialised.
    Discontinuous,
}

/// Passes fired roots to their elements; returns whether modes changed and whether the
/// forces stay continuous across the changes.
pub fn handle_force_switches(
    model: &Model,
    data: &mut Data,
    t: f64,
    inputs: &[f64],
    lambda: &[f64],
    fired: &[i8],
) -> ModeSwitch {
    let mut switch = ModeSwitch::None;
    for (k, f) in model.forces.iter().enumerate() {
        let (m0, r0, _) = model.force_offsets(k);
        let (nm, nr) = (f.num_modes(), f.num_roots());
        if nr == 0 || fired[r0..r0 + nr].iter().all(|&x| x == 0) {
            continue;
        }
        let mut modes = [0i8; MAX_ELEMENT_MODES];
        modes[..nm].copy_from_slice(&data.modes[m0..m0 + nm]);
        let ctx = ForceContext {
            t,
            model,
            kin: &data.kin,
            inputs,
            multipliers: lambda,
            modes: &data.modes[m0..m0 + nm],
        };
        if f.handle_event(&ctx, &fired[r0..r0 + nr], &mut modes[..nm]) {
            data.modes[m0..m0 + nm].copy_from_slice(&modes[..nm]);
            switch = if f.switches_are_continuous() && switch != ModeSwitch::Discontinuous {
                ModeSwitch::Continuous
            } else {
                ModeSwitch::Discontinuous
            };
        }
    }
    switch
}

/// Logged outputs of every element into `data.outputs`.
pub fn force_element_outputs(
    model: &Model,
    data: &mut Data,
    t: f64,
    inputs: &[f64],
    lambda: &[f64],
) {
    for (k, f) in model.forces.iter().enumerate() {
        let (m0, _, o0) = model.force_offsets(k);
        let n = if k + 1 < model.forces.len() {
            model.force_offsets(k + 1).2 - o0
        } else {
            model.n_outputs() - o0
        };
        let ctx = ForceContext {
            t,
            model,
            kin: &data.kin,
            inputs,
            multipliers: lambda,
            modes: &data.modes[m0..m0 + f.num_modes()],
        };
        f.outputs(&ctx, &mut data.outputs[o0..o0 + n]);
    }
}
