//! The load-cell force from the imposed displacement and the simulated bellows pressure:
//! F = A_e(z)(p_b − p_a) (Eq. 2.2 with Eq. 2.3 and an optional curvature) + rubber friction
//! (Berg's smooth law) + a viscoelastic relaxation branch set + emergency-spring contact
//! − m z̈ (moving mass between load cell and bellows). Forces are positive in compression;
//! the rubber terms act on the crushing x = −z.

use super::parameters::RigParameters;

/// Berg's smooth friction element (Berg 1998; docs/identification.md#berg-friction), driven by the
/// crushing x. Rate-independent; one reversal memory (x_s, F_s).
#[derive(Clone, Copy, Debug)]
pub struct BergFriction {
    f_max: f64,
    x2: f64,
    xs: f64,
    fs: f64,
    dir: i8,
    x_prev: f64,
    f_prev: f64,
}

impl BergFriction {
    pub fn new(f_max: f64, x2: f64, x0: f64) -> Self {
        Self {
            f_max,
            x2: x2.max(1e-9),
            xs: x0,
            fs: 0.0,
            dir: 0,
            x_prev: x0,
            f_prev: 0.0,
        }
    }
    /// Friction force at the next crushing value x.
    pub fn update(&mut self, x: f64) -> f64 {
        if self.f_max <= 0.0 {
            return 0.0;
        }
        let dx = x - self.x_prev;
        let d: i8 = if dx > 1e-12 {
            1
        } else if dx < -1e-12 {
            -1
        } else {
            0
        };
        if d != 0 && d != self.dir {
            if self.dir != 0 {
                self.xs = self.x_prev;
                self.fs = self.f_prev;
            }
            self.dir = d;
        }
        let alpha = (self.fs / self.f_max).clamp(-0.999, 0.999);
        let u = x - self.xs;
        let f = match self.dir {
            1 => self.fs + u / (self.x2 * (1.0 - alpha) + u.max(0.0)) * (self.f_max - self.fs),
            -1 => self.fs + u / (self.x2 * (1.0 + alpha) - u.min(0.0)) * (self.f_max + self.fs),
            _ => self.fs,
        };
        self.x_prev = x;
        self.f_prev = f;
        f
    }
}

/// Relaxation band of the viscoelastic spectrum, ln τ (τ in s): [0.2 ms, 20 s].
const VE_BAND_LN_TAU: (f64, f64) = (-8.517_193_191_416_238, 2.995_732_273_553_991);
/// Width of the spectrum's smooth band edges, in ln τ (logistic edges).
const VE_EDGE_WIDTH: f64 = 0.5;
/// The branch grid extends this far beyond the band edges, in ln τ (seven edge widths: the
/// truncated density is below 1e-3 of its in-band value).
const VE_GRID_MARGIN: f64 = 3.5;

/// Relaxation spectrum of the viscoelastic branch set: Maxwell branches with relaxation times
/// log-spaced over the band [0.2 ms, 20 s] (plus margins) and stiffnesses
/// k_i = (2/π)·Δln τ·k_ve·(τ_i/τ_ref)^(−α)·W(ln τ_i), τ_ref = 1/(2π·1 Hz), where W is the band
/// with smooth logistic edges. For α = 0 the loss stiffness K″ ≈ k_ve, flat over the band; for
/// α ≠ 0 it varies as f^α. The branches are a trapezoid quadrature of that continuous
/// spectrum; with smooth edges it converges faster than any power of the spacing (an abrupt
/// band end would leave an error ∝ Δln τ² in the slow relaxation and the sub-hertz loss, the
/// 2 % bias of a 10-branch fit to data made with 40), so branch sets of different sizes
/// describe the same material.
pub fn ve_branches(k_ve: f64, alpha: f64, n: usize) -> Vec<(f64, f64)> {
    let (band_lo, band_hi) = VE_BAND_LN_TAU;
    let (lo, hi) = (band_lo - VE_GRID_MARGIN, band_hi + VE_GRID_MARGIN);
    let n = n.max(2);
    let dln = (hi - lo) / (n - 1) as f64;
    let tau_ref = 1.0 / (2.0 * std::f64::consts::PI);
    let logistic = |x: f64| 1.0 / (1.0 + (-x).exp());
    (0..n)
        .map(|i| {
            let u = lo + i as f64 * dln;
            let tau = u.exp();
            let w = if i == 0 || i == n - 1 { 0.5 } else { 1.0 };
            let band =
                logistic((u - band_lo) / VE_EDGE_WIDTH) * logistic((band_hi - u) / VE_EDGE_WIDTH);
            (
                tau,
                w * band * (2.0 / std::f64::consts::PI) * dln * k_ve * (tau / tau_ref).powf(-alpha),
            )
        })
        .collect()
}

/// Computes the load-cell force along a trajectory (t, z, z̈, p_b gauge), without offset.
/// The relaxation branches start relaxed at the first crushing (a test from rest).
pub fn load_cell_force(
    p: &RigParameters,
    ve_branch_count: usize,
    time_s: &[f64],
    z_m: &[f64],
    zdd: &[f64],
    p_bellows_pa: &[f64],
) -> Vec<f64> {
    load_cell_force_from(p, ve_branch_count, time_s, z_m, zdd, p_bellows_pa, None)
}

/// [`load_cell_force`] of a window cut from a steady sine dwell at `frequency_hz`: the
/// relaxation branches start in their periodic steady state for the window's mean crushing
/// and fundamental (window of whole periods, uniform samples), as after the dwell's settling
/// periods. Starting them relaxed at the window's first sample instead would add a decaying
/// transient k_i·(x(t₀) − y_i,ss)·e^{−t/τ_i} that leaks into the fundamental (a few per cent
/// of the loss stiffness for the branches with τ_i of the order of the window).
pub fn load_cell_force_steady_sine(
    p: &RigParameters,
    ve_branch_count: usize,
    frequency_hz: f64,
    time_s: &[f64],
    z_m: &[f64],
    zdd: &[f64],
    p_bellows_pa: &[f64],
) -> Vec<f64> {
    load_cell_force_from(
        p,
        ve_branch_count,
        time_s,
        z_m,
        zdd,
        p_bellows_pa,
        Some(frequency_hz),
    )
}

/// Branch states y_i(t₀) of τ_i ẏ_i = x − y_i in periodic steady state for
/// x(t) = x̄ + Re(X e^{jωt}) (mean and fundamental of the window by a DFT over its samples):
/// y_i = x̄ + Re(X e^{jωt₀}/(1 + jωτ_i)).
fn steady_branch_states(
    branches: &[(f64, f64)],
    frequency_hz: f64,
    t: &[f64],
    x: &[f64],
) -> Vec<f64> {
    let n = t.len().max(1) as f64;
    let w = 2.0 * std::f64::consts::PI * frequency_hz;
    let mean = x.iter().sum::<f64>() / n;
    let (mut c, mut s) = (0.0, 0.0);
    for (&ti, &xi) in t.iter().zip(x) {
        c += (xi - mean) * (w * ti).cos();
        s += (xi - mean) * (w * ti).sin();
    }
    // x − x̄ ≈ a cos ωt + b sin ωt = Re(X e^{jωt}), X = a − j b
    let xc = nalgebra::Complex::new(2.0 * c / n, -2.0 * s / n);
    let e0 = nalgebra::Complex::from_polar(1.0, w * t.first().copied().unwrap_or(0.0));
    branches
        .iter()
        .map(|(tau, _)| mean + (xc * e0 / nalgebra::Complex::new(1.0, w * tau)).re)
        .collect()
}

fn load_cell_force_from(
    p: &RigParameters,
    ve_branch_count: usize,
    time_s: &[f64],
    z_m: &[f64],
    zdd: &[f64],
    p_bellows_pa: &[f64],
    steady_sine_hz: Option<f64>,
) -> Vec<f64> {
    let n = time_s.len();
    let mut f = Vec::with_capacity(n);
    let x0 = -z_m.first().copied().unwrap_or(0.0);
    let mut berg = BergFriction::new(p.friction_force_n, p.friction_x2_m, x0);
    let branches = if p.ve_stiffness_n_per_m != 0.0 {
        ve_branches(p.ve_stiffness_n_per_m, p.ve_exponent, ve_branch_count)
    } else {
        Vec::new()
    };
    let mut yb = match steady_sine_hz {
        Some(fhz) if !branches.is_empty() => {
            let x: Vec<f64> = z_m.iter().map(|z| -z).collect();
            steady_branch_states(&branches, fhz, time_s, &x)
        }
        _ => vec![x0; branches.len()],
    };
    for k in 0..n {
        let z = z_m[k];
        let x = -z;
        let mut force = p.effective_area(z) * p_bellows_pa[k] - p.moving_mass_kg * zdd[k];
        force += berg.update(x);
        if !branches.is_empty() {
            if k > 0 {
                // exact update for x linear between samples
                let h = time_s[k] - time_s[k - 1];
                let x_prev = -z_m[k - 1];
                let s = (x - x_prev) / h;
                for (yi, (tau, _)) in yb.iter_mut().zip(&branches) {
                    let e = (-h / tau).exp();
                    *yi = x - s * tau + (*yi - x_prev + s * tau) * e;
                }
            }
            for (yi, (_, ki)) in yb.iter().zip(&branches) {
                force += ki * (x - yi);
            }
        }
        if p.contact_stiffness_n_per_m > 0.0 && x > p.contact_gap_m {
            force += p.contact_stiffness_n_per_m * (x - p.contact_gap_m);
        }
        f.push(force);
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Large-amplitude Berg loop: the force approaches ±F_fmax and the loop energy tends to
    /// 4 F_fmax X (Coulomb limit, docs/identification.md#berg-friction).
    #[test]
    fn berg_loop_energy_tends_to_coulomb() {
        let (fmax, x2, amp) = (200.0, 2e-5, 0.01);
        let mut b = BergFriction::new(fmax, x2, 0.0);
        let n = 4000;
        let mut xs = Vec::new();
        let mut fs = Vec::new();
        for i in 0..=3 * n {
            let x = amp * (2.0 * std::f64::consts::PI * i as f64 / n as f64).sin();
            xs.push(x);
            fs.push(b.update(x));
        }
        // energy of the last cycle
        let mut w = 0.0;
        for i in 2 * n..3 * n {
            w += 0.5 * (fs[i] + fs[i + 1]) * (xs[i + 1] - xs[i]);
        }
        let coulomb = 4.0 * fmax * amp;
        // the hyperbolic approach to ±F_fmax costs ≈ 8 F x₂ ln(X/x₂) ≈ 2 % here
        assert!(
            w > 0.97 * coulomb && w < coulomb,
            "W = {w}, 4FX = {coulomb}"
        );
        assert!(fs.iter().fold(0.0f64, |m, v| m.max(v.abs())) < fmax);
    }

    /// A window cut from a long sine dwell, computed with the branches started in their
    /// periodic steady state, gives the force of the whole dwell computed from rest (the
    /// transient of the slowest branch, τ = 20 s, has decayed to e^{−10} after 200 s).
    #[test]
    fn steady_sine_start_matches_a_dwell_from_rest() {
        let p = RigParameters {
            ve_stiffness_n_per_m: 3e4,
            ve_exponent: 0.1,
            ..RigParameters::baseline(0)
        };
        let (f_hz, amp, per) = (1.0, 0.0025, 100usize);
        let n = 200 * per;
        let t: Vec<f64> = (0..n).map(|i| i as f64 / (f_hz * per as f64)).collect();
        let z: Vec<f64> = t
            .iter()
            .map(|&t| amp * (2.0 * std::f64::consts::PI * f_hz * t).sin())
            .collect();
        let zero = vec![0.0; n];
        let full = load_cell_force(&p, 20, &t, &z, &zero, &zero);
        let w0 = n - 6 * per;
        let win =
            load_cell_force_steady_sine(&p, 20, f_hz, &t[w0..], &z[w0..], &zero[w0..], &zero[w0..]);
        // a relaxed start at the window's first sample instead (the former model)
        let relaxed = load_cell_force(&p, 20, &t[w0..], &z[w0..], &zero[w0..], &zero[w0..]);
        let scale = 3e4 * amp;
        let err = |v: &[f64]| {
            v.iter()
                .zip(&full[w0..])
                .map(|(a, b)| (a - b).abs())
                .fold(0.0f64, f64::max)
                / scale
        };
        assert!(
            err(&win) < 1e-3,
            "steady start: max error {:.2e} of k·X",
            err(&win)
        );
        assert!(
            err(&relaxed) > 1e-2,
            "relaxed start: max error {:.2e} of k·X",
            err(&relaxed)
        );
    }

    /// The model's branch set (20) and the generator's (80) describe the same spectrum: loss
    /// and storage stiffness over 0.05–50 Hz and the relaxation modulus over 10 ms–60 s agree
    /// to 1e-3 of k_ve (with the abrupt band ends of the former spectrum, 10 against 40
    /// branches differed by 2 % in the fitted loss stiffness).
    #[test]
    fn branch_sets_of_different_sizes_agree() {
        for alpha in [-0.15, 0.0, 0.15] {
            let (m, g) = (ve_branches(1e4, alpha, 20), ve_branches(1e4, alpha, 80));
            let dyn_k = |br: &[(f64, f64)], f: f64| {
                let w = 2.0 * std::f64::consts::PI * f;
                br.iter().fold((0.0, 0.0), |(s, l), (tau, k)| {
                    let wt = w * tau;
                    (
                        s + k * wt * wt / (1.0 + wt * wt),
                        l + k * wt / (1.0 + wt * wt),
                    )
                })
            };
            for f in [0.05f64, 0.2, 0.5, 0.9, 2.0, 7.3, 20.0, 50.0] {
                let (a, b) = (dyn_k(&m, f), dyn_k(&g, f));
                assert!(
                    (a.0 - b.0).abs() < 10.0,
                    "α {alpha}, f {f}: K' {} vs {}",
                    a.0,
                    b.0
                );
                assert!(
                    (a.1 - b.1).abs() < 10.0,
                    "α {alpha}, f {f}: K'' {} vs {}",
                    a.1,
                    b.1
                );
            }
            let relax = |br: &[(f64, f64)], t: f64| {
                br.iter().map(|(tau, k)| k * (-t / tau).exp()).sum::<f64>()
            };
            for t in [0.01f64, 0.1, 0.7, 3.0, 12.0, 60.0] {
                let (a, b) = (relax(&m, t), relax(&g, t));
                assert!((a - b).abs() < 10.0, "α {alpha}, t {t}: G {a} vs {b}");
            }
        }
    }

    /// The branch set's loss stiffness is flat (α = 0) to a few per cent over 0.5–20 Hz, with
    /// the model's 20 branches as with the generator's 80.
    #[test]
    fn viscoelastic_loss_is_flat_for_zero_exponent() {
        for nb in [20, 80] {
            let br = ve_branches(1e4, 0.0, nb);
            for f in [0.5f64, 1.0, 3.7, 20.0] {
                let w = 2.0 * std::f64::consts::PI * f;
                let kpp: f64 = br
                    .iter()
                    .map(|(tau, k)| k * w * tau / (1.0 + (w * tau).powi(2)))
                    .sum();
                assert!(
                    (kpp / 1e4 - 1.0).abs() < 0.05,
                    "{nb} branches, f = {f}: K'' = {kpp}"
                );
            }
        }
    }
}
