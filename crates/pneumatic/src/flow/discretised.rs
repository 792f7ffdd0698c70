//! Discretised one-dimensional compressible pipe (thesis Eqs. 2.30–2.34), as a method-of-lines
//! finite-volume model whose cells are states of the circuit's DAE.
//!
//! Scheme: a staggered grid (the layout of `Modelica.Fluid.Pipes.DynamicPipe`).
//! N cells of length Δx = L/N own the conservative states m_k = ρAΔx [kg] and
//! E_k = m_k(u + w²/2) [J] (Eq. 2.31: mass and total energy); the N + 1 faces own the mass flows
//! q_j = ρwA [kg/s] (the momentum of Eq. 2.31). Cell balances (Eq. 2.30 with fluxes 2.32):
//!
//! - dm_k/dt = q_k − q_{k+1},
//! - dE_k/dt = H_k − H_{k+1}, H_j = q_j h⁰ the total-enthalpy flow, h⁰ upwinded (C¹ blend in
//!   |q| < q_small);
//!
//! face momentum over the control volume between neighbouring cell centres (Δx, or Δx/2 at the
//! ends), friction of Eq. 2.34 with the line's friction-equivalent coefficient ξ_f spread
//! uniformly (λ_eq = ξ_f d/L, as in §3.3.5):
//!
//! - CV dq_j/dt = A(p_L − p_R) + Φ_L − Φ_R − (ξ_f CV/L) q_j|q_j|/(2ρA) − β D_j,
//!
//! with Φ = q w the momentum flux at cell centres. Boundaries follow §2.5.3: flow entering from a
//! chamber expands isentropically from the chamber's rest state (static pressure p − ρw²/2,
//! total enthalpy c_p T); flow leaving into a chamber exits at the chamber pressure, so its kinetic
//! energy is dissipated in the chamber (the exit loss ζ_end = 1 comes out of the model).
//! D = SᵀS q is a fourth-difference dissipation on the faces (S the interior second difference),
//! β = ν c₀/8 damps the grid-scale acoustic mode with damping ratio ν and leaves the resolved
//! modes untouched to O((kΔx)⁴); set ν = 0 for the bare central scheme.

use crate::gas::Gas;
use crate::regularise::is_positive;
use crate::regularise::{smooth_square, upwind_weight};

/// Thermodynamic state of a chamber (or boundary) at one pipe end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndState {
    /// Pressure [Pa].
    pub pressure_pa: f64,
    /// Temperature [K].
    pub temperature_k: f64,
    /// Density [kg/m³].
    pub density_kg_per_m3: f64,
}

/// Mass and total-enthalpy flows at the two pipe ends, positive from end a towards end b.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EndFlows {
    /// Mass flow leaving chamber a into the pipe [kg/s].
    pub mass_a_kg_per_s: f64,
    /// Energy flow leaving chamber a into the pipe [W].
    pub energy_a_w: f64,
    /// Mass flow entering chamber b from the pipe [kg/s].
    pub mass_b_kg_per_s: f64,
    /// Energy flow entering chamber b from the pipe [W].
    pub energy_b_w: f64,
}

/// Compiled discretised pipe.
#[derive(Clone, Debug, PartialEq)]
pub struct DiscretisedPipe {
    /// Number of cells N ≥ 2.
    pub cells: usize,
    /// Flow section A [m²].
    pub area_m2: f64,
    /// Length L [m].
    pub length_m: f64,
    /// Friction-equivalent loss coefficient ξ_f spread along the pipe [-].
    pub friction_coefficient: f64,
    /// Dissipation coefficient β [m/s].
    pub dissipation_m_per_s: f64,
    /// Upwind regularisation width [kg/s].
    pub q_small_kg_per_s: f64,
}

/// Per-cell scratch of one pipe (allocated once in the workspace).
#[derive(Clone, Debug, Default)]
pub struct PipeScratch {
    rho: Vec<f64>,
    p: Vec<f64>,
    t: Vec<f64>,
    w: Vec<f64>,
    h0: Vec<f64>,
    phi: Vec<f64>,
    s: Vec<f64>,
    h_face: Vec<f64>,
}

impl PipeScratch {
    /// Pressure of cell k from the last evaluation [Pa].
    pub fn cell_pressure(&self, k: usize) -> f64 {
        self.p[k]
    }
}

impl DiscretisedPipe {
    /// Number of unknowns: 2N cell states and N + 1 face flows.
    pub fn unknowns(&self) -> usize {
        3 * self.cells + 1
    }

    /// Index (within the pipe's block) of the mass of cell k. The block interleaves face j,
    /// cell j: (q_0, m_0, E_0, q_1, m_1, E_1, …, q_N), so the Newton matrix is banded and its LU
    /// factors do not fill in.
    pub fn cell_mass(&self, k: usize) -> usize {
        3 * k + 1
    }

    /// Index of the total energy of cell k.
    pub fn cell_energy(&self, k: usize) -> usize {
        3 * k + 2
    }

    /// Index of the mass flow through face j (0 ≤ j ≤ N).
    pub fn face_flow(&self, j: usize) -> usize {
        3 * j
    }

    /// Length of one cell Δx [m].
    pub fn cell_length_m(&self) -> f64 {
        self.length_m / self.cells as f64
    }

    /// Scratch sized for this pipe.
    pub fn scratch(&self) -> PipeScratch {
        let n = self.cells;
        PipeScratch {
            rho: vec![0.0; n],
            p: vec![0.0; n],
            t: vec![0.0; n],
            w: vec![0.0; n],
            h0: vec![0.0; n],
            phi: vec![0.0; n],
            s: vec![0.0; n + 1],
            h_face: vec![0.0; n + 1],
        }
    }

    /// Initial block: uniform gas at rest, pressure and temperature interpolated linearly between
    /// the two ends' initial states.
    pub fn initial_state(&self, gas: &Gas, a: (f64, f64), b: (f64, f64), y: &mut [f64]) {
        let vc = self.area_m2 * self.cell_length_m();
        for k in 0..self.cells {
            let x = (k as f64 + 0.5) / self.cells as f64;
            let p = a.0 + (b.0 - a.0) * x;
            let t = a.1 + (b.1 - a.1) * x;
            let m = gas.density(p, t) * vc;
            y[self.cell_mass(k)] = m;
            y[self.cell_energy(k)] = m * gas.cv() * t;
        }
        for j in 0..=self.cells {
            y[self.face_flow(j)] = 0.0;
        }
    }

    /// Air mass held in the pipe [kg].
    pub fn mass_kg(&self, y: &[f64]) -> f64 {
        (0..self.cells).map(|k| y[self.cell_mass(k)]).sum()
    }

    /// Total energy held in the pipe [J].
    pub fn energy_j(&self, y: &[f64]) -> f64 {
        (0..self.cells).map(|k| y[self.cell_energy(k)]).sum()
    }

    /// Right-hand side f of the pipe block (dy/dt = f) and the end flows into the chambers.
    /// Returns `Err` with a message when a cell leaves the physical domain.
    pub fn rhs(
        &self,
        gas: &Gas,
        a: &EndState,
        b: &EndState,
        y: &[f64],
        sc: &mut PipeScratch,
        f: &mut [f64],
    ) -> Result<EndFlows, &'static str> {
        let n = self.cells;
        let area = self.area_m2;
        let dx = self.cell_length_m();
        let vc = area * dx;
        let (cv, cp) = (gas.cv(), gas.cp());
        let gm1 = gas.gamma - 1.0;
        let qs = self.q_small_kg_per_s;
        // Cell states.
        for k in 0..n {
            let m = y[self.cell_mass(k)];
            let e = y[self.cell_energy(k)];
            if !is_positive(m) {
                return Err("pipe cell mass <= 0");
            }
            let qc = 0.5 * (y[self.face_flow(k)] + y[self.face_flow(k + 1)]);
            let rho = m / vc;
            let w = qc / (rho * area);
            let u = e - 0.5 * m * w * w;
            if !is_positive(u) {
                return Err("pipe cell internal energy <= 0");
            }
            let t = u / (m * cv);
            sc.rho[k] = rho;
            sc.t[k] = t;
            sc.p[k] = gm1 * u / vc;
            sc.w[k] = w;
            sc.h0[k] = cp * t + 0.5 * w * w;
            sc.phi[k] = qc * w;
        }
        // Face enthalpies (upwinded total enthalpy).
        for j in 0..=n {
            let q = y[self.face_flow(j)];
            let om = upwind_weight(q, qs);
            let left = if j == 0 {
                cp * a.temperature_k
            } else {
                sc.h0[j - 1]
            };
            let right = if j == n {
                cp * b.temperature_k
            } else {
                sc.h0[j]
            };
            sc.h_face[j] = om * left + (1.0 - om) * right;
        }
        // Cell balances.
        for k in 0..n {
            let (ql, qr) = (y[self.face_flow(k)], y[self.face_flow(k + 1)]);
            f[self.cell_mass(k)] = ql - qr;
            f[self.cell_energy(k)] = ql * sc.h_face[k] - qr * sc.h_face[k + 1];
        }
        // Dissipation: s_j interior second differences, D_j = s_{j-1} − 2 s_j + s_{j+1}.
        sc.s[0] = 0.0;
        sc.s[n] = 0.0;
        for j in 1..n {
            sc.s[j] =
                y[self.face_flow(j + 1)] - 2.0 * y[self.face_flow(j)] + y[self.face_flow(j - 1)];
        }
        let beta = self.dissipation_m_per_s;
        let fric = self.friction_coefficient / self.length_m;
        for j in 0..=n {
            let q = y[self.face_flow(j)];
            let sm = if j >= 1 { sc.s[j - 1] } else { 0.0 };
            let sp = if j < n { sc.s[j + 1] } else { 0.0 };
            let d = sm - 2.0 * sc.s[j] + sp;
            let (cvl, rho_f, dp, dphi);
            if j == 0 {
                cvl = 0.5 * dx;
                rho_f = 0.5 * (a.density_kg_per_m3 + sc.rho[0]);
                let om = upwind_weight(q, qs);
                let c = 0.5 * om + (1.0 - om);
                dp = a.pressure_pa - sc.p[0];
                dphi = c * q * q / (rho_f * area) - sc.phi[0];
            } else if j == n {
                cvl = 0.5 * dx;
                rho_f = 0.5 * (sc.rho[n - 1] + b.density_kg_per_m3);
                let om = upwind_weight(q, qs);
                let c = om + 0.5 * (1.0 - om);
                dp = sc.p[n - 1] - b.pressure_pa;
                dphi = sc.phi[n - 1] - c * q * q / (rho_f * area);
            } else {
                cvl = dx;
                rho_f = 0.5 * (sc.rho[j - 1] + sc.rho[j]);
                dp = sc.p[j - 1] - sc.p[j];
                dphi = sc.phi[j - 1] - sc.phi[j];
            }
            let friction = fric * cvl * smooth_square(q, qs) / (2.0 * rho_f * area);
            f[self.face_flow(j)] = (area * dp + dphi - friction - beta * d) / cvl;
        }
        let (q0, qn) = (y[self.face_flow(0)], y[self.face_flow(n)]);
        Ok(EndFlows {
            mass_a_kg_per_s: q0,
            energy_a_w: q0 * sc.h_face[0],
            mass_b_kg_per_s: qn,
            energy_b_w: qn * sc.h_face[n],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pipe(n: usize) -> DiscretisedPipe {
        DiscretisedPipe {
            cells: n,
            area_m2: std::f64::consts::PI * 0.0155f64.powi(2) / 4.0,
            length_m: 10.0,
            friction_coefficient: 57.0,
            dissipation_m_per_s: 0.5 * 343.0 / 8.0,
            q_small_kg_per_s: 1e-6,
        }
    }

    /// Gas at rest with equal end pressures is an equilibrium; the fluxes telescope so the
    /// block's mass and energy change only through the end flows.
    #[test]
    fn rest_is_equilibrium_and_fluxes_telescope() {
        let gas = Gas::AIR;
        let p = pipe(8);
        let mut y = vec![0.0; p.unknowns()];
        p.initial_state(&gas, (4e5, 293.0), (4e5, 293.0), &mut y);
        let end = EndState {
            pressure_pa: 4e5,
            temperature_k: 293.0,
            density_kg_per_m3: gas.density(4e5, 293.0),
        };
        let mut sc = p.scratch();
        let mut f = vec![0.0; p.unknowns()];
        let fl = p.rhs(&gas, &end, &end, &y, &mut sc, &mut f).unwrap();
        assert!(f.iter().all(|v| v.abs() < 1e-6), "{f:?}");
        assert_eq!(fl.mass_a_kg_per_s, 0.0);
        // Random flows and states: Σ dm/dt = q_0 − q_N, Σ dE/dt = H_0 − H_N exactly.
        for j in 0..=p.cells {
            y[p.face_flow(j)] = 0.01 * ((j * 7 % 5) as f64 - 2.0);
        }
        for k in 0..p.cells {
            y[p.cell_mass(k)] *= 1.0 + 0.01 * (k as f64 - 3.0);
        }
        let fl = p.rhs(&gas, &end, &end, &y, &mut sc, &mut f).unwrap();
        let dm: f64 = (0..p.cells).map(|k| f[p.cell_mass(k)]).sum();
        let de: f64 = (0..p.cells).map(|k| f[p.cell_energy(k)]).sum();
        assert!((dm - (fl.mass_a_kg_per_s - fl.mass_b_kg_per_s)).abs() < 1e-15);
        assert!((de - (fl.energy_a_w - fl.energy_b_w)).abs() < 1e-9 * fl.energy_a_w.abs().max(1.0));
    }
}
