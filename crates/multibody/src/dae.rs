//! A purely mechanical model as a [`Dae`]: y = (q, v, μ, λ), constant model inputs.

use crate::algorithms::{
    ModeSwitch, consistent_accelerations, force_element_roots, forward_kinematics,
    handle_force_switches,
};
use crate::data::Data;
use crate::mechanics::{MechanicsLayout, mechanics_full_residual, mechanics_pattern};
use crate::model::Model;
use pneumetro_dae::{Dae, EvalError, EventAction, Pattern, PatternBuilder, VarKind};

/// A multibody model in GGL index-2 form with fixed input values (for mechanical studies and
/// tests; the vehicle crate assembles mechanics with the pneumatic circuit instead).
#[derive(Debug)]
pub struct MultibodyDae {
    model: Model,
    layout: MechanicsLayout,
    kinds: Vec<VarKind>,
    pattern: Pattern,
    inputs: Vec<f64>,
}

impl MultibodyDae {
    /// Wraps `model`; `inputs` (length [`Model::n_inputs`]) stay constant.
    pub fn new(model: Model, inputs: Vec<f64>) -> Self {
        let n = MechanicsLayout::len(&model);
        let layout = MechanicsLayout::contiguous(&model, 0);
        let mut kinds = vec![VarKind::Differential; n];
        layout.var_kinds(&model, &mut kinds);
        let mut b = PatternBuilder::new(n);
        let cols = vec![Vec::new(); model.n_inputs()];
        mechanics_pattern(&model, &layout, &cols, &mut b);
        Self {
            pattern: b.build(),
            model,
            layout,
            kinds,
            inputs,
        }
    }
    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }
    /// The layout of y.
    pub fn layout(&self) -> &MechanicsLayout {
        &self.layout
    }
    /// The constant inputs.
    pub fn inputs(&self) -> &[f64] {
        &self.inputs
    }
}

impl Dae for MultibodyDae {
    type Workspace = Data;

    fn dim(&self) -> usize {
        self.kinds.len()
    }
    fn var_kinds(&self) -> &[VarKind] {
        &self.kinds
    }
    fn pattern(&self) -> &Pattern {
        &self.pattern
    }
    fn workspace(&self) -> Data {
        Data::new(&self.model)
    }
    fn residual(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        ws: &mut Data,
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        mechanics_full_residual(&self.model, ws, t, y, yp, &self.layout, &self.inputs, r)
    }
    fn num_roots(&self) -> usize {
        self.model.n_roots()
    }
    fn roots(&self, t: f64, y: &[f64], _yp: &[f64], ws: &mut Data, g: &mut [f64]) {
        let (q, v, _, l) = self.layout.split(&self.model, y);
        forward_kinematics(&self.model, ws, t, q, v);
        force_element_roots(&self.model, ws, t, &self.inputs, l, g);
    }
    fn root_names(&self) -> Vec<String> {
        let mut names = vec![String::new(); self.model.n_roots()];
        for (k, f) in self.model.forces().iter().enumerate() {
            let r0 = self.model.force_offsets(k).1;
            for j in 0..f.num_roots() {
                names[r0 + j] = format!("{}.g[{j}]", f.name());
            }
        }
        names
    }
    fn handle_event(
        &self,
        t: f64,
        y: &mut [f64],
        yp: &mut [f64],
        fired: &[i8],
        ws: &mut Data,
    ) -> Result<EventAction, EvalError> {
        let (q, v, _, l) = self.layout.split(&self.model, y);
        forward_kinematics(&self.model, ws, t, q, v);
        Ok(
            match handle_force_switches(&self.model, ws, t, &self.inputs, l, fired) {
                ModeSwitch::None => EventAction::Continue,
                // an undamped stop touching or leaving at its clearance: zero force at the
                // root, the residual is continuous (thesis §4.1.2)
                ModeSwitch::Continuous => EventAction::ContinueSwitched,
                // the force jumps (contact damping): v' and λ from the acceleration-level
                // system in the new mode (the solver's initialisation cannot treat the
                // index-2 multipliers)
                ModeSwitch::Discontinuous => {
                    consistent_accelerations(&self.model, ws, t, y, yp, &self.layout, &self.inputs)
                        .map_err(|e| {
                            EvalError::Fatal(format!(
                                "re-initialisation after a force-element switch at t = {t} s: {e}"
                            ))
                        })?;
                    EventAction::RestartConsistent
                }
            },
        )
    }
}
