//! Linearisation of the full vehicle DAE about a static equilibrium and its eigenmodes
//! (mechanics and secondary states together).
//!
//! The Jacobians A = ∂F/∂y and E = ∂F/∂y' are taken by central differences. The constraints
//! are removed by a basis N of the null space of G = ∂h/∂q (q = N z, so the reactions Gᵀλ drop
//! out of Nᵀ r_v), index-1 algebraic secondary unknowns are eliminated by their own rows, and
//! the eigenvalues of the resulting first-order system in (z, ż, secondary differential
//! states) are the modes. A mode is labelled with the coordinate of largest normalised
//! amplitude: mechanical coordinates by their diagonal kinetic energy, secondary unknowns per 1 %
//! of their equilibrium value (oscillatory modes with visible motion count as mechanical).

use crate::VehicleDae;
use crate::equilibrium::Equilibrium;
use crate::secondary::{PortState, Secondary};
use faer::Mat;
use nalgebra::DMatrix;
use pneumetro_dae::Dae;
use pneumetro_multibody::init_force_modes;

/// One eigenmode.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    /// Eigenvalue, real part, 1/s.
    pub real: f64,
    /// Eigenvalue, imaginary part (≥ 0), rad/s.
    pub imag: f64,
    /// Damped frequency |Im s| / 2π, Hz (0 for a real eigenvalue).
    pub frequency_hz: f64,
    /// Undamped natural frequency |s| / 2π, Hz.
    pub natural_frequency_hz: f64,
    /// Damping ratio −Re s / |s|.
    pub damping_ratio: f64,
    /// Dominant unknown, e.g. `carbody.z` or `front_left.mass_kg`.
    pub dominant: String,
    /// Body of the dominant coordinate (empty for a secondary unknown).
    pub body: String,
    /// Whether the dominant unknown is mechanical.
    pub mechanical: bool,
    /// Share of each body in the modal kinetic energy (bodies with > 1 %, largest first).
    pub body_shares: Vec<(String, f64)>,
}

/// Result of [`modes`].
#[derive(Clone, Debug, PartialEq)]
pub struct ModalAnalysis {
    /// Modes sorted by natural frequency (one per conjugate pair).
    pub modes: Vec<Mode>,
    /// Number of eigenvalues with |s| below [`ZERO_EIGENVALUE_RAD_PER_S`].
    pub zero_eigenvalues: usize,
    /// Size of the reduced first-order system.
    pub state_dim: usize,
}

/// Eigenvalues below this magnitude (rad/s; time constants above 1000 s) are counted as zero:
/// conserved quantities (air masses of closed groups, adiabatic entropies, accounting
/// integrators, constant preloads) whose finite-difference eigenvalues are round-off.
pub const ZERO_EIGENVALUE_RAD_PER_S: f64 = 1e-3;

/// Failure of the modal analysis.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModesError {
    /// A residual evaluation failed near the equilibrium.
    #[error("residual evaluation failed during linearisation: {0}")]
    Eval(String),
    /// A block needed for the reduction is singular.
    #[error("linearisation: {0}")]
    Singular(String),
}

fn submatrix(a: &DMatrix<f64>, rows: &[usize], cols: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), cols.len(), |i, j| a[(rows[i], cols[j])])
}

/// Jacobians A = ∂F/∂y and E = ∂F/∂y' of `dae` at (y, y') by central differences, at t = 0,
/// with the valves and bumpstops in the discrete modes of that state (the linearisation of
/// [`modes`], shared with the frequency response of [`crate::frequency_response`]).
pub fn jacobians<S: Secondary>(
    dae: &VehicleDae<S>,
    y0: &[f64],
    yp0: &[f64],
) -> Result<(DMatrix<f64>, DMatrix<f64>), ModesError> {
    let model = &dae.vehicle().model;
    let layout = *dae.layout();
    let nc = model.nc();
    let n = dae.dim();
    let so = dae.secondary_offset();
    let t = 0.0;
    let mut ws = dae.workspace();
    // discrete modes of the equilibrium
    dae.ports(t, y0, &mut ws)
        .map_err(|e| ModesError::Eval(e.to_string()))?;
    {
        let ports = PortState {
            z: &ws.z,
            zdot: &ws.zdot,
            lever: &ws.lever,
        };
        dae.secondary()
            .update_modes(&y0[so..], &ports, &mut ws.secondary);
    }
    let lambda = y0[layout.lambda..layout.lambda + nc].to_vec();
    init_force_modes(model, &mut ws.data, t, &ws.inputs.clone(), &lambda);
    // central-difference Jacobians
    let mut a = DMatrix::zeros(n, n);
    let mut e = DMatrix::zeros(n, n);
    let (mut rp, mut rm) = (vec![0.0; n], vec![0.0; n]);
    let mut y = y0.to_vec();
    let mut yp = yp0.to_vec();
    let eval = |y: &[f64], yp: &[f64], r: &mut [f64], ws: &mut _| {
        dae.residual(t, y, yp, ws, r)
            .map_err(|e| ModesError::Eval(e.to_string()))
    };
    for j in 0..n {
        let h = 1e-6 * y0[j].abs().max(if j < so { 1e-2 } else { 1e-3 });
        y[j] = y0[j] + h;
        eval(&y, &yp, &mut rp, &mut ws)?;
        y[j] = y0[j] - h;
        eval(&y, &yp, &mut rm, &mut ws)?;
        y[j] = y0[j];
        for i in 0..n {
            a[(i, j)] = (rp[i] - rm[i]) / (2.0 * h);
        }
        let h = 1e-6 * yp0[j].abs().max(1e-2);
        yp[j] = yp0[j] + h;
        eval(&y, &yp, &mut rp, &mut ws)?;
        yp[j] = yp0[j] - h;
        eval(&y, &yp, &mut rm, &mut ws)?;
        yp[j] = yp0[j];
        for i in 0..n {
            e[(i, j)] = (rp[i] - rm[i]) / (2.0 * h);
        }
    }
    Ok((a, e))
}

/// Modes of `dae` linearised about `eq` (valves and bumpstops in the modes of the equilibrium).
pub fn modes<S: Secondary>(
    dae: &VehicleDae<S>,
    eq: &Equilibrium,
) -> Result<ModalAnalysis, ModesError> {
    let vehicle = dae.vehicle();
    let model = &vehicle.model;
    let layout = *dae.layout();
    let (nv, nc) = (model.nv(), model.nc());
    let so = dae.secondary_offset();
    let (a, e) = jacobians(dae, &eq.y, &eq.yp)?;
    let qi: Vec<usize> = (layout.q..layout.q + nv).collect();
    let vi: Vec<usize> = (layout.v..layout.v + nv).collect();
    let mui: Vec<usize> = (layout.mu..layout.mu + nc).collect();
    let kinds = &dae.var_kinds()[so..];
    let di: Vec<usize> = (0..kinds.len())
        .filter(|&i| kinds[i].is_differential())
        .map(|i| so + i)
        .collect();
    let ai: Vec<usize> = (0..kinds.len())
        .filter(|&i| !kinds[i].is_differential())
        .map(|i| so + i)
        .collect();
    // null space of G
    let g = submatrix(&a, &mui, &qi);
    let basis = if nc == 0 {
        DMatrix::identity(nv, nv)
    } else {
        let svd = (g.transpose() * &g).symmetric_eigen();
        let scale = svd.eigenvalues.amax().max(1e-300);
        let cols: Vec<usize> = (0..nv)
            .filter(|&k| svd.eigenvalues[k].abs() < 1e-10 * scale)
            .collect();
        DMatrix::from_fn(nv, cols.len(), |i, j| svd.eigenvectors[(i, cols[j])])
    };
    let nr = basis.ncols();
    let nt = basis.transpose();
    let m_r = &nt * submatrix(&e, &vi, &vi) * &basis;
    let k_r = &nt * submatrix(&a, &vi, &qi) * &basis;
    let c_r = &nt * submatrix(&a, &vi, &vi) * &basis;
    // secondary couplings, after eliminating the algebraic unknowns
    let (nd, na) = (di.len(), ai.len());
    let mut b_d = &nt * submatrix(&a, &vi, &di);
    let mut s_q = submatrix(&a, &di, &qi) * &basis;
    let mut s_v = submatrix(&a, &di, &vi) * &basis;
    let mut s_d = submatrix(&a, &di, &di);
    if na > 0 {
        let aa = submatrix(&a, &ai, &ai).lu();
        let solve = |m: DMatrix<f64>| {
            aa.solve(&m)
                .ok_or_else(|| ModesError::Singular("algebraic secondary block".into()))
        };
        let xq = solve(submatrix(&a, &ai, &qi) * &basis)?;
        let xv = solve(submatrix(&a, &ai, &vi) * &basis)?;
        let xd = solve(submatrix(&a, &ai, &di))?;
        let b_a = &nt * submatrix(&a, &vi, &ai);
        let s_a = submatrix(&a, &di, &ai);
        // mechanical rows: the algebraic unknowns enter through the port forces
        let k_extra = -(&b_a * &xq);
        let c_extra = -(&b_a * &xv);
        b_d -= &b_a * &xd;
        s_q -= &s_a * &xq;
        s_v -= &s_a * &xv;
        s_d -= &s_a * &xd;
        return finish(
            dae,
            eq,
            &basis,
            &m_r,
            &(k_r + k_extra),
            &(c_r + c_extra),
            &b_d,
            &s_q,
            &s_v,
            &s_d,
            &submatrix(&e, &di, &di),
            &di,
        );
    }
    let _ = (nr, nd);
    finish(
        dae,
        eq,
        &basis,
        &m_r,
        &k_r,
        &c_r,
        &b_d,
        &s_q,
        &s_v,
        &s_d,
        &submatrix(&e, &di, &di),
        &di,
    )
}

#[allow(clippy::too_many_arguments)]
fn finish<S: Secondary>(
    dae: &VehicleDae<S>,
    eq: &Equilibrium,
    basis: &DMatrix<f64>,
    m_r: &DMatrix<f64>,
    k_r: &DMatrix<f64>,
    c_r: &DMatrix<f64>,
    b_d: &DMatrix<f64>,
    s_q: &DMatrix<f64>,
    s_v: &DMatrix<f64>,
    s_d: &DMatrix<f64>,
    e_dd: &DMatrix<f64>,
    di: &[usize],
) -> Result<ModalAnalysis, ModesError> {
    let model = &dae.vehicle().model;
    let nv = model.nv();
    let nr = basis.ncols();
    let nd = di.len();
    let ns = 2 * nr + nd;
    let m_lu = m_r.clone().lu();
    let e_lu = e_dd.clone().lu();
    let minv = |x: &DMatrix<f64>| {
        m_lu.solve(x)
            .ok_or_else(|| ModesError::Singular("reduced mass matrix".into()))
    };
    let einv = |x: &DMatrix<f64>| {
        e_lu.solve(x)
            .ok_or_else(|| ModesError::Singular("secondary y' coefficients".into()))
    };
    let mut state = DMatrix::zeros(ns, ns);
    for k in 0..nr {
        state[(k, nr + k)] = 1.0;
    }
    state.view_mut((nr, 0), (nr, nr)).copy_from(&(-minv(k_r)?));
    state.view_mut((nr, nr), (nr, nr)).copy_from(&(-minv(c_r)?));
    if nd > 0 {
        state
            .view_mut((nr, 2 * nr), (nr, nd))
            .copy_from(&(-minv(b_d)?));
        state
            .view_mut((2 * nr, 0), (nd, nr))
            .copy_from(&(-einv(s_q)?));
        state
            .view_mut((2 * nr, nr), (nd, nr))
            .copy_from(&(-einv(s_v)?));
        state
            .view_mut((2 * nr, 2 * nr), (nd, nd))
            .copy_from(&(-einv(s_d)?));
    }
    let fm = Mat::<f64>::from_fn(ns, ns, |i, j| state[(i, j)]);
    let evd = fm
        .eigen()
        .map_err(|e| ModesError::Singular(format!("eigen decomposition failed: {e:?}")))?;
    let s = evd.S();
    let u = evd.U();
    // labels and scales
    let tree = model.tree();
    let names = dae.unknown_names();
    let so = dae.secondary_offset();
    let m_full = {
        let mut d = pneumetro_multibody::Data::new(model);
        let (q, _, _, _) = dae.layout().split(model, &eq.y);
        pneumetro_multibody::forward_kinematics(model, &mut d, 0.0, q, &vec![0.0; nv]);
        pneumetro_multibody::crba(model, &mut d);
        d.mass_matrix
    };
    let mut modes = Vec::new();
    let mut zeros = 0;
    for k in 0..ns {
        let ev = s[k];
        let (re, im) = (ev.re, ev.im);
        let mag = (re * re + im * im).sqrt();
        if mag < ZERO_EIGENVALUE_RAD_PER_S {
            zeros += 1;
            continue;
        }
        if im < 0.0 {
            continue;
        }
        // mechanical amplitudes q = N z
        let mut qamp = vec![(0.0f64, 0.0f64); nv];
        for (i, qa) in qamp.iter_mut().enumerate() {
            let (mut a_re, mut a_im) = (0.0, 0.0);
            for j in 0..nr {
                let c = u[(j, k)];
                a_re += basis[(i, j)] * c.re;
                a_im += basis[(i, j)] * c.im;
            }
            *qa = (a_re, a_im);
        }
        // dominant mechanical coordinate: largest diagonal kinetic energy M_ii |q_i|²
        let mut best_mech = (0.0f64, 0usize);
        let mut mech_amp = 0.0f64;
        for (i, qa) in qamp.iter().enumerate() {
            let a2 = qa.0 * qa.0 + qa.1 * qa.1;
            mech_amp = mech_amp.max(a2.sqrt() / 1e-3);
            if m_full[(i, i)] * a2 > best_mech.0 {
                best_mech = (m_full[(i, i)] * a2, i);
            }
        }
        // dominant secondary unknown: largest amplitude per 1 % of its equilibrium value (1 mm of
        // bellows travel moves about 1 % of the air of a bellows–tank group)
        let mut best_sec = (0.0f64, String::new());
        for (j, &col) in di.iter().enumerate() {
            let c = u[(2 * nr + j, k)];
            let scale = 1e-2 * eq.y[col].abs();
            if scale == 0.0 {
                continue;
            }
            let amp = (c.re * c.re + c.im * c.im).sqrt() / scale;
            if amp > best_sec.0 {
                best_sec = (amp, names[col].clone());
            }
        }
        let _ = so;
        // oscillatory modes with a visible motion are labelled by their mechanical coordinate,
        // relaxation (real) modes by the larger normalised amplitude
        let oscillatory = im > 1e-6 * mag;
        let mechanical =
            nv > 0 && (mech_amp >= best_sec.0 || (oscillatory && mech_amp > 1e-3 * best_sec.0));
        let best = if mechanical {
            let i = best_mech.1;
            (
                tree.coordinate_name(i),
                tree.body(tree.dof_body(i)).name.clone(),
                true,
            )
        } else {
            (best_sec.1, String::new(), false)
        };
        // kinetic-energy shares per body: |q_i (M q)_i|
        let mut per_body: std::collections::BTreeMap<String, f64> = Default::default();
        let mut total = 0.0;
        for i in 0..nv {
            let (mut mr, mut mi) = (0.0, 0.0);
            for j in 0..nv {
                mr += m_full[(i, j)] * qamp[j].0;
                mi += m_full[(i, j)] * qamp[j].1;
            }
            let e = (qamp[i].0 * mr + qamp[i].1 * mi).abs();
            total += e;
            *per_body
                .entry(tree.body(tree.dof_body(i)).name.clone())
                .or_default() += e;
        }
        let mut shares: Vec<(String, f64)> = per_body
            .into_iter()
            .map(|(b, e)| (b, if total > 0.0 { e / total } else { 0.0 }))
            .filter(|(_, f)| *f > 0.01)
            .collect();
        shares.sort_by(|a, b| b.1.total_cmp(&a.1));
        modes.push(Mode {
            real: re,
            imag: im,
            frequency_hz: im / (2.0 * std::f64::consts::PI),
            natural_frequency_hz: mag / (2.0 * std::f64::consts::PI),
            damping_ratio: -re / mag,
            dominant: best.0,
            body: best.1,
            mechanical: best.2,
            body_shares: shares,
        });
    }
    modes.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    Ok(ModalAnalysis {
        modes,
        zero_eigenvalues: zeros,
        state_dim: ns,
    })
}

/// Modes of a vehicle file as `pneumetro modes` reports them.
#[derive(Clone, Debug, PartialEq)]
pub struct ModesReport {
    /// Vehicle name.
    pub vehicle: String,
    /// How the car was set up (fixed wheelsets, secondary system).
    pub notes: Vec<String>,
    /// Free equilibrium parameters (e.g. bellows–tank group pressures, Pa absolute).
    pub parameters: Vec<(String, f64)>,
    /// Bellows force at equilibrium per air spring, N.
    pub bellows_force_n: Vec<(String, f64)>,
    /// The modal analysis.
    pub analysis: ModalAnalysis,
}

fn report_of<S: Secondary>(dae: &VehicleDae<S>, notes: Vec<String>) -> Result<ModesReport, String> {
    let eq = crate::equilibrium::solve_equilibrium(
        dae,
        &crate::equilibrium::EquilibriumOptions::default(),
    )
    .map_err(|e| e.to_string())?;
    let analysis = modes(dae, &eq).map_err(|e| e.to_string())?;
    let v = dae.vehicle();
    Ok(ModesReport {
        vehicle: v.name.clone(),
        notes,
        parameters: eq.parameters.clone(),
        bellows_force_n: v
            .air_springs
            .iter()
            .map(|a| a.name.clone())
            .zip(eq.bellows_force_n.iter().copied())
            .collect(),
        analysis,
    })
}

/// Reads a vehicle file and computes its modes about the static equilibrium: wheelsets on their
/// track frames (fixed until a wheel/rail contact model is given), the pneumatic circuit of the
/// file (with `heat_transfer_w_per_k` overriding every chamber's h_eq) or, without a circuit,
/// the linear air springs of the file.
pub fn modes_of_file(
    path: &std::path::Path,
    heat_transfer_w_per_k: Option<f64>,
) -> Result<ModesReport, crate::VehicleError> {
    use crate::secondary::{LinearAirSprings, PneumaticOptions, PneumaticSecondary};
    use crate::{BuildOptions, Vehicle, VehicleError, VehicleSpec};
    let spec = VehicleSpec::from_file(path)?;
    let vehicle = Vehicle::build(
        &spec,
        &BuildOptions {
            fix_wheelsets: true,
            ..Default::default()
        },
    )?;
    let file = vehicle.file.clone();
    let mut notes = vec![
        "wheelsets fixed to their track frames (no wheel/rail contact model in this analysis)"
            .to_string(),
    ];
    let failed = |m: String| VehicleError::invalid(&file, "modes", m);
    if vehicle.pneumatic.is_some() {
        let sec = PneumaticSecondary::from_vehicle(
            &vehicle,
            &PneumaticOptions {
                heat_transfer_w_per_k,
            },
        )?;
        notes.push(match heat_transfer_w_per_k {
            Some(h) => format!(
                "pneumatic circuit `{}` with h_eq = {h} W/K in every chamber",
                sec.circuit().name()
            ),
            None => format!(
                "pneumatic circuit `{}` with the heat transfer of its file",
                sec.circuit().name()
            ),
        });
        let dae = VehicleDae::new(vehicle, sec);
        report_of(&dae, notes).map_err(failed)
    } else {
        let sec = LinearAirSprings::from_vehicle(&vehicle).ok_or_else(|| {
            VehicleError::invalid(
                &file,
                "air springs",
                "without a [pneumatic] circuit every air spring needs a `linear` model",
            )
        })?;
        notes.push("linear air springs (no pneumatic circuit in the file)".into());
        let dae = VehicleDae::new(vehicle, sec);
        report_of(&dae, notes).map_err(failed)
    }
}

impl ModesReport {
    /// The report as text: notes, equilibrium, and one line per mode.
    pub fn to_text(&self) -> String {
        let mut s = format!("modes of `{}`\n", self.vehicle);
        for n in &self.notes {
            s.push_str(&format!("  {n}\n"));
        }
        s.push_str("static equilibrium:\n");
        for (n, v) in &self.parameters {
            if let Some(group) = n.strip_suffix(".pressure_pa") {
                s.push_str(&format!(
                    "  {group}: {:.4} bar gauge ({v:.0} Pa absolute)\n",
                    (v - 101_325.0) / 1e5
                ));
            } else {
                s.push_str(&format!("  {n} = {v:.6e}\n"));
            }
        }
        for (n, f) in &self.bellows_force_n {
            s.push_str(&format!("  air spring {n}: {f:.1} N\n"));
        }
        s.push_str(&format!(
            "{:>4} {:>12} {:>12} {:>10}  {:<30} {}\n",
            "mode", "f_n [Hz]", "f_d [Hz]", "ζ [1]", "dominant", "kinetic energy by body"
        ));
        for (k, m) in self.analysis.modes.iter().enumerate() {
            let shares: Vec<String> = m
                .body_shares
                .iter()
                .take(3)
                .map(|(b, f)| format!("{b} {:.0} %", 100.0 * f))
                .collect();
            s.push_str(&format!(
                "{:>4} {:>12.4} {:>12.4} {:>10.4}  {:<30} {}\n",
                k + 1,
                m.natural_frequency_hz,
                m.frequency_hz,
                m.damping_ratio,
                m.dominant,
                shares.join(", ")
            ));
        }
        s.push_str(&format!(
            "{} eigenvalues with |s| < {} rad/s (conserved air masses, accounting states) not listed; reduced system of {} states\n",
            self.analysis.zero_eigenvalues, ZERO_EIGENVALUE_RAD_PER_S, self.analysis.state_dim
        ));
        s
    }
}
