//! A circuit alone as a DAE, its moving chambers driven by a prescribed stroke history.
#![allow(dead_code)]

use pneumetro_dae::{Dae, EvalError, Pattern, PatternBuilder, VarKind};
use pneumetro_pneumatic::circuit::Column;
use pneumetro_pneumatic::{Circuit, CircuitWorkspace};

/// Stroke (z, ż) of moving chamber `b` at time t.
pub type Strokes = Box<dyn Fn(&Circuit, usize, f64) -> (f64, f64) + Sync>;

/// The circuit with prescribed inputs (levers at zero).
pub struct Prescribed {
    pub c: Circuit,
    pattern: Pattern,
    strokes: Strokes,
}

impl Prescribed {
    pub fn new(c: Circuit, strokes: Strokes) -> Self {
        let mut b = PatternBuilder::new(c.n_unknowns());
        for &(r, col) in c.pattern_entries() {
            if let Column::Unknown(i) = col {
                b.add(r, i);
            }
        }
        Self {
            pattern: b.build(),
            c,
            strokes,
        }
    }

    /// Inputs at time t.
    pub fn inputs(&self, t: f64, inputs: &mut [f64]) {
        for b in 0..self.c.n_bellows() {
            let (z, zd) = (self.strokes)(&self.c, b, t);
            inputs[self.c.bellows_z_input(b)] = z;
            inputs[self.c.bellows_zdot_input(b)] = zd;
        }
    }
}

impl Dae for Prescribed {
    type Workspace = (CircuitWorkspace, Vec<f64>);
    fn dim(&self) -> usize {
        self.c.n_unknowns()
    }
    fn var_kinds(&self) -> &[VarKind] {
        self.c.var_kinds()
    }
    fn pattern(&self) -> &Pattern {
        &self.pattern
    }
    fn workspace(&self) -> Self::Workspace {
        (self.c.workspace(), vec![0.0; self.c.n_inputs()])
    }
    fn residual(
        &self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        ws: &mut Self::Workspace,
        r: &mut [f64],
    ) -> Result<(), EvalError> {
        self.inputs(t, &mut ws.1);
        self.c.residual(t, y, yp, &ws.1, &mut ws.0, r)
    }
}
