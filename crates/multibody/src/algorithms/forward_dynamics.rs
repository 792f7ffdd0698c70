//! Forward dynamics by CRBA and a dense solve (for reference integrations and tests; allocates).

use crate::algorithms::{
    apply_force_elements, crba, eval_constraints, forward_kinematics, rnea, velocity_constraints,
};
use crate::data::Data;
use crate::mechanics::MechanicsLayout;
use crate::model::Model;
use nalgebra::{DMatrix, DVector};
use pneumetro_dae::EvalError;

/// Failure of [`forward_dynamics`].
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ForwardDynamicsError {
    /// The mass matrix (or the constrained system) is singular.
    #[error("singular mass matrix or constraint Jacobian")]
    Singular,
    /// The multipliers read by force elements did not settle (see
    /// [`consistent_accelerations`]).
    #[error("the constraint multipliers did not converge in {passes} fixed-point passes")]
    MultipliersNotConverged {
        /// Passes made.
        passes: usize,
    },
    /// A force element or constraint failed.
    #[error(transparent)]
    Eval(#[from] EvalError),
}

/// Accelerations v̇ and constraint reactions λ at (t, q, v): solves
/// [M −Gᵀ; G 0] [v̇; λ] = [−c + Q; −γ] with γ = d/dt(G v + ∂h/∂t) at v̇ = 0 from a central
/// difference along the motion (step 1e-6 s). Elements that read multipliers (creep forces
/// reading the normal force) see λ = 0. Returns (v̇, λ).
pub fn forward_dynamics(
    model: &Model,
    data: &mut Data,
    t: f64,
    q: &[f64],
    v: &[f64],
    inputs: &[f64],
) -> Result<(Vec<f64>, Vec<f64>), ForwardDynamicsError> {
    let lam0 = vec![0.0; model.nc()];
    forward_dynamics_at(model, data, t, q, v, inputs, &lam0)
}

/// Largest number of fixed-point passes of [`consistent_accelerations`] on the multipliers.
const MAX_MULTIPLIER_PASSES: usize = 50;

/// Makes the accelerations and multipliers of a GGL state (docs/numerics.md#ggl) consistent with
/// its (t, q, v) and the current modes of the force elements, for a restart after a switch that
/// makes the forces jump (a damped stop touching, thesis §4.1.2): q' = v and μ = 0 (the state
/// satisfies h = 0 and G v + ∂h/∂t = 0 already), v' and λ from the acceleration-level system
/// of [`forward_dynamics`]. Elements reading multipliers see the λ of the previous pass (from
/// the λ held in `y`), repeated until λ changes by less than 1e-10 of its size. `y` and `yp`
/// are full DAE vectors laid out by `layout`; other entries are left alone.
#[allow(clippy::too_many_arguments)]
pub fn consistent_accelerations(
    model: &Model,
    data: &mut Data,
    t: f64,
    y: &mut [f64],
    yp: &mut [f64],
    layout: &MechanicsLayout,
    inputs: &[f64],
) -> Result<(), ForwardDynamicsError> {
    let (nv, nc) = (model.nv(), model.nc());
    let q = y[layout.q..layout.q + nv].to_vec();
    let v = y[layout.v..layout.v + nv].to_vec();
    let reads_multipliers = model
        .forces()
        .iter()
        .any(|f| !f.multiplier_rows().is_empty());
    let mut lambda = y[layout.lambda..layout.lambda + nc].to_vec();
    let mut vdot = Vec::new();
    let mut converged = false;
    for _ in 0..MAX_MULTIPLIER_PASSES {
        let (a, l) = forward_dynamics_at(model, data, t, &q, &v, inputs, &lambda)?;
        let size = l.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
        let change = l
            .iter()
            .zip(&lambda)
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
        vdot = a;
        lambda = l;
        if !reads_multipliers || change <= 1e-10 * size {
            converged = true;
            break;
        }
    }
    if !converged {
        return Err(ForwardDynamicsError::MultipliersNotConverged {
            passes: MAX_MULTIPLIER_PASSES,
        });
    }
    yp[layout.q..layout.q + nv].copy_from_slice(&v);
    yp[layout.v..layout.v + nv].copy_from_slice(&vdot);
    y[layout.mu..layout.mu + nc].fill(0.0);
    y[layout.lambda..layout.lambda + nc].copy_from_slice(&lambda);
    Ok(())
}

/// [`forward_dynamics`] with the multipliers `lambda_forces` seen by the force elements.
fn forward_dynamics_at(
    model: &Model,
    data: &mut Data,
    t: f64,
    q: &[f64],
    v: &[f64],
    inputs: &[f64],
    lambda_forces: &[f64],
) -> Result<(Vec<f64>, Vec<f64>), ForwardDynamicsError> {
    let nv = model.nv();
    let nc = model.nc();
    let zeros = vec![0.0; nv];
    forward_kinematics(model, data, t, q, v);
    crba(model, data);
    let m = data.mass_matrix.clone();
    apply_force_elements(model, data, t, inputs, lambda_forces)?;
    rnea(model, data, &zeros, true);
    let bias = DVector::from_column_slice(&data.tau);
    if nc == 0 {
        let chol = m.cholesky().ok_or(ForwardDynamicsError::Singular)?;
        let a = chol.solve(&(-bias));
        return Ok((a.as_slice().to_vec(), Vec::new()));
    }
    eval_constraints(model, data, t)?;
    let g = crate::algorithms::constraint_jacobian(model, data);
    // γ by central differences of G v + h_t along (q + ε v, t + ε)
    let eps = 1e-6;
    let mut gv = [vec![0.0; nc], vec![0.0; nc]];
    for (k, sgn) in [1.0, -1.0].iter().enumerate() {
        let qe: Vec<f64> = q.iter().zip(v).map(|(a, b)| a + sgn * eps * b).collect();
        forward_kinematics(model, data, t + sgn * eps, &qe, v);
        eval_constraints(model, data, t + sgn * eps)?;
        velocity_constraints(model, data, &mut gv[k]);
    }
    let gamma: Vec<f64> = (0..nc)
        .map(|j| (gv[0][j] - gv[1][j]) / (2.0 * eps))
        .collect();
    let n = nv + nc;
    let mut kkt = DMatrix::zeros(n, n);
    kkt.view_mut((0, 0), (nv, nv)).copy_from(&m);
    kkt.view_mut((0, nv), (nv, nc)).copy_from(&(-g.transpose()));
    kkt.view_mut((nv, 0), (nc, nv)).copy_from(&g);
    let mut rhs = DVector::zeros(n);
    rhs.rows_mut(0, nv).copy_from(&(-bias));
    for j in 0..nc {
        rhs[nv + j] = -gamma[j];
    }
    let sol = kkt.lu().solve(&rhs).ok_or(ForwardDynamicsError::Singular)?;
    // restore the kinematics of (t, q, v)
    forward_kinematics(model, data, t, q, v);
    eval_constraints(model, data, t)?;
    Ok((
        sol.rows(0, nv).as_slice().to_vec(),
        sol.rows(nv, nc).as_slice().to_vec(),
    ))
}
