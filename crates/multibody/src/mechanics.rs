//! The mechanical rows of the DAE in the GGL stabilised index-2 form (docs/numerics.md#ggl):
//!
//!   r_q  = q' − v + Gᵀμ
//!   r_v  = M(q) v' + c(q, v, t) − Q(q, v, t, inputs, λ) − Gᵀλ     (thesis Eq. 1.1)
//!   r_h  = h(q, t)                 (row paired with μ)
//!   r_hv = G v + ∂h/∂t             (row paired with λ)
//!
//! r_v is one RNEA pass with v̇ = v' and the element and reaction forces as external forces, so
//! the mass matrix is never formed in the residual.

use crate::algorithms::{
    add_constraint_reactions, apply_force_elements, eval_constraints, forward_kinematics,
    generalized_forces, rnea, velocity_constraints,
};
use crate::constraints::MAX_ROW_TERMS;
use crate::data::Data;
use crate::model::{BodyId, Model};
use crate::spatial::Force;
use pneumetro_dae::{EvalError, PatternBuilder, VarKind};

/// Offsets of the mechanical unknowns (and of their paired residual rows) in a DAE vector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MechanicsLayout {
    /// Coordinates q (nv) and rows r_q.
    pub q: usize,
    /// Velocities v (nv) and rows r_v.
    pub v: usize,
    /// GGL multipliers μ (nc) and rows r_h.
    pub mu: usize,
    /// Constraint multipliers λ (nc) and rows r_hv.
    pub lambda: usize,
}

impl MechanicsLayout {
    /// q, v, μ, λ stored one after the other from `offset`.
    pub fn contiguous(model: &Model, offset: usize) -> Self {
        let (nv, nc) = (model.nv(), model.nc());
        Self {
            q: offset,
            v: offset + nv,
            mu: offset + 2 * nv,
            lambda: offset + 2 * nv + nc,
        }
    }

    /// Number of mechanical unknowns, 2 nv + 2 nc.
    pub fn len(model: &Model) -> usize {
        2 * (model.nv() + model.nc())
    }

    /// Writes the kinds of the mechanical unknowns into `kinds` (the full DAE vector).
    pub fn var_kinds(&self, model: &Model, kinds: &mut [VarKind]) {
        let (nv, nc) = (model.nv(), model.nc());
        kinds[self.q..self.q + nv].fill(VarKind::Differential);
        kinds[self.v..self.v + nv].fill(VarKind::Differential);
        kinds[self.mu..self.mu + nc].fill(VarKind::AlgebraicIndex2);
        kinds[self.lambda..self.lambda + nc].fill(VarKind::AlgebraicIndex2);
    }

    /// Slices (q, v, μ, λ) of a DAE vector.
    pub fn split<'a>(
        &self,
        model: &Model,
        y: &'a [f64],
    ) -> (&'a [f64], &'a [f64], &'a [f64], &'a [f64]) {
        let (nv, nc) = (model.nv(), model.nc());
        (
            &y[self.q..self.q + nv],
            &y[self.v..self.v + nv],
            &y[self.mu..self.mu + nc],
            &y[self.lambda..self.lambda + nc],
        )
    }
}

/// Stage 1 of a residual evaluation: kinematics at (t, q, v) taken from `y`. After it, probes
/// ([`Data::probe`]) give the kinematics that other subsystems need to set the model inputs.
pub fn mechanics_kinematics(
    model: &Model,
    data: &mut Data,
    t: f64,
    y: &[f64],
    layout: &MechanicsLayout,
) {
    let (q, v, _, _) = layout.split(model, y);
    forward_kinematics(model, data, t, q, v);
}

#[allow(clippy::too_many_arguments)]
/// Stage 2: the mechanical residual rows into `r` (same layout as `y`), after
/// [`mechanics_kinematics`] and with the model `inputs` set. Does not allocate.
pub fn mechanics_residual(
    model: &Model,
    data: &mut Data,
    t: f64,
    y: &[f64],
    yp: &[f64],
    layout: &MechanicsLayout,
    inputs: &[f64],
    r: &mut [f64],
) -> Result<(), EvalError> {
    let (nv, nc) = (model.nv(), model.nc());
    let (_, v, mu, lambda) = layout.split(model, y);
    apply_force_elements(model, data, t, inputs, lambda)?;
    eval_constraints(model, data, t)?;
    r[layout.mu..layout.mu + nc].copy_from_slice(&data.con_value);
    velocity_constraints(model, data, &mut r[layout.lambda..layout.lambda + nc]);
    add_constraint_reactions(model, data, lambda);
    rnea(model, data, &yp[layout.v..layout.v + nv], true);
    r[layout.v..layout.v + nv].copy_from_slice(&data.tau);
    // Gᵀμ by the backward pass over the row terms
    data.f_scratch.iter_mut().for_each(|f| *f = Force::ZERO);
    if nc > 0 {
        for (j, &m) in mu.iter().enumerate() {
            for k in 0..data.con_nterms[j] {
                let term = data.con_terms[j * MAX_ROW_TERMS + k];
                data.f_scratch[term.body.0] += term.wrench * m;
            }
        }
    }
    let mut fs = std::mem::take(&mut data.f_scratch);
    let mut gs = std::mem::take(&mut data.gen_scratch);
    generalized_forces(model, data, &mut fs, &mut gs);
    for k in 0..nv {
        r[layout.q + k] = yp[layout.q + k] - v[k] + gs[k];
    }
    data.f_scratch = fs;
    data.gen_scratch = gs;
    for x in r[layout.q..layout.q + nv]
        .iter()
        .chain(&r[layout.v..layout.v + nv])
    {
        if !x.is_finite() {
            return Err(EvalError::Recoverable(
                "non-finite mechanical residual".into(),
            ));
        }
    }
    Ok(())
}

fn dofs_of(model: &Model, bodies: &[BodyId]) -> Vec<usize> {
    let mut d: Vec<usize> = bodies
        .iter()
        .flat_map(|&b| model.tree.supporting_dofs(b))
        .collect();
    d.sort_unstable();
    d.dedup();
    d
}

/// Structural entries of d(mechanics rows)/dy' into `b` (a subset of [`mechanics_pattern`]):
/// q'_k on kinematic row k (r_q = q' − v + Gᵀμ) and, on the dynamic rows, the mass matrix of
/// each branch (the inverse dynamics of v' couple the coordinates on one path to the ground);
/// the constraint rows hold no y'.
pub fn mechanics_derivative_pattern(
    model: &Model,
    layout: &MechanicsLayout,
    b: &mut PatternBuilder,
) {
    for k in 0..model.nv() {
        b.add(layout.q + k, layout.q + k);
    }
    for (i, body) in model.tree.bodies().iter().enumerate().skip(1) {
        if body.nv == 0 {
            continue;
        }
        let d = model.tree.supporting_dofs(BodyId(i));
        for &c in &d {
            for &r in &d {
                b.add(layout.v + r, layout.v + c);
            }
        }
    }
}

/// Declares the structural non-zeros of the mechanical rows. `input_cols[k]` lists the DAE
/// columns that model input k depends on (e.g. the bellows pressure and the coordinates of the
/// probe bodies).
pub fn mechanics_pattern(
    model: &Model,
    layout: &MechanicsLayout,
    input_cols: &[Vec<usize>],
    b: &mut PatternBuilder,
) {
    let nv = model.nv();
    for k in 0..nv {
        b.add(layout.q + k, layout.q + k);
        b.add(layout.q + k, layout.v + k);
    }
    let block = |b: &mut PatternBuilder, rows: &[usize], cols: &[usize], ro: usize, co: usize| {
        for &c in cols {
            for &r in rows {
                b.add(ro + r, co + c);
            }
        }
    };
    // inertia and velocity coupling along each branch
    for (i, body) in model.tree.bodies().iter().enumerate().skip(1) {
        if body.nv == 0 {
            continue;
        }
        let d = model.tree.supporting_dofs(BodyId(i));
        block(b, &d, &d, layout.v, layout.q);
        block(b, &d, &d, layout.v, layout.v);
    }
    for f in &model.forces {
        let d = dofs_of(model, &f.bodies());
        block(b, &d, &d, layout.v, layout.q);
        block(b, &d, &d, layout.v, layout.v);
        for i in f.input_indices() {
            for &c in &input_cols[i] {
                for &r in &d {
                    b.add(layout.v + r, c);
                }
            }
        }
        for row in f.multiplier_rows() {
            for &r in &d {
                b.add(layout.v + r, layout.lambda + row);
            }
        }
    }
    for (k, c) in model.constraints.iter().enumerate() {
        let d = dofs_of(model, &c.bodies());
        let r0 = model.constraint_row_offset(k);
        let rows: Vec<usize> = (r0..r0 + c.dim()).collect();
        for &j in &rows {
            for &dd in &d {
                b.add(layout.v + dd, layout.lambda + j);
                b.add(layout.q + dd, layout.mu + j);
                b.add(layout.mu + j, layout.q + dd);
                b.add(layout.lambda + j, layout.q + dd);
                b.add(layout.lambda + j, layout.v + dd);
            }
        }
        block(b, &d, &d, layout.v, layout.q);
        block(b, &d, &d, layout.q, layout.q);
    }
}

/// Consistent velocities and accelerations are the caller's business; this sets v, μ, λ to zero
/// and q to `q0` in `y`, a start for equilibrium solves.
pub fn set_configuration(model: &Model, layout: &MechanicsLayout, q0: &[f64], y: &mut [f64]) {
    let (nv, nc) = (model.nv(), model.nc());
    y[layout.q..layout.q + nv].copy_from_slice(q0);
    y[layout.v..layout.v + nv].fill(0.0);
    y[layout.mu..layout.mu + nc].fill(0.0);
    y[layout.lambda..layout.lambda + nc].fill(0.0);
}

#[allow(clippy::too_many_arguments)]
/// Convenience: both stages for a model whose inputs do not depend on other unknowns.
pub fn mechanics_full_residual(
    model: &Model,
    data: &mut Data,
    t: f64,
    y: &[f64],
    yp: &[f64],
    layout: &MechanicsLayout,
    inputs: &[f64],
    r: &mut [f64],
) -> Result<(), EvalError> {
    let (q, v, _, _) = layout.split(model, y);
    forward_kinematics(model, data, t, q, v);
    mechanics_residual(model, data, t, y, yp, layout, inputs, r)
}
