//! The bellows–tank rig of the thesis (Fig. 2.1, §3.1) as an ODE: chamber mass and energy
//! balances (Eqs. 2.10, 2.11, 2.15), Newton heat exchange (Eq. 2.13) or a lumped wall
//! (Eq. 2.14), a lumped incompressible differential pipe (Eq. 2.16, with a laminar term so the
//! loss is regular at zero flow) or a 1-D staggered finite-volume pipe, and a bellows leak.
//! The displacement is imposed (the actuator is displacement-controlled).

use super::air::{CP, CV, GAMMA, MU_AIR, R_AIR, sound_speed};
use super::integrator::{RkMethod, RkStepper};
use super::parameters::RigParameters;
use nalgebra::Complex;

/// Geometry of the line between bellows and tank.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineGeometry {
    pub length_m: f64,
    pub diameter_m: f64,
    /// Index of the line in the dataset (selects its loss coefficient).
    pub index: usize,
}

impl LineGeometry {
    /// Cross-section, m².
    pub fn area_m2(&self) -> f64 {
        0.25 * std::f64::consts::PI * self.diameter_m * self.diameter_m
    }
    /// Inner volume, m³.
    pub fn volume_m3(&self) -> f64 {
        self.area_m2() * self.length_m
    }
}

/// What is connected and where the test starts.
#[derive(Clone, Debug, PartialEq)]
pub struct RigSetup {
    pub ambient_pa: f64,
    pub ambient_k: f64,
    /// Tank volume, m³, and the line to it; `None` for the bellows alone.
    pub tank: Option<(f64, LineGeometry)>,
    /// Gauge pressure at the start, Pa.
    pub p0_gauge_pa: f64,
    /// Vent of a deflate test: opening time, s, and linear conductance, kg/(s·Pa), from the
    /// bellows to the atmosphere (used by the data generator; the fitted model treats deflate
    /// tests algebraically from the measured pressure).
    pub vent: Option<(f64, f64)>,
}

/// Discretisation settings (the fitted model and the generator use different ones).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Numerics {
    pub method: RkMethod,
    /// Largest integration step, s.
    pub dt_max_s: f64,
    /// Minimum steps per excitation period (sine tests).
    pub steps_per_period: usize,
    /// Cells per metre of the distributed pipe (at least 3 cells).
    pub cells_per_m: f64,
    /// Courant number of the distributed pipe, c·dt/Δx.
    pub courant: f64,
    /// Maxwell branches approximating the viscoelastic relaxation spectrum.
    pub ve_branches: usize,
    /// Largest step of a test driven by measured samples (slow tests), s; the step is also
    /// kept below a fraction of the inverse rate of the line's flow equation and of its lumped oscillation
    /// at the current state (see [`RigOde::stable_dt`]).
    pub dt_max_samples_s: f64,
}

impl Numerics {
    /// Settings of the fitted model.
    pub fn model() -> Self {
        Self {
            method: RkMethod::Rk4,
            dt_max_s: 4e-3,
            steps_per_period: 64,
            cells_per_m: 2.0,
            // The staggered grid's fastest mode is ω ≈ 2c/Δx and RK4 is stable on the
            // imaginary axis up to |ω h| = 2√2, i.e. Courant ≤ √2; 1.3 keeps an 8 % margin.
            courant: 1.3,
            ve_branches: 20,
            dt_max_samples_s: 0.02,
        }
    }
    /// Settings of the data generator: another tableau, smaller steps, 4× the pipe cells,
    /// 4× the relaxation branches.
    pub fn generator() -> Self {
        Self {
            method: RkMethod::DormandPrince5,
            dt_max_s: 1e-3,
            steps_per_period: 200,
            cells_per_m: 10.0,
            courant: 0.6,
            ve_branches: 80,
            dt_max_samples_s: 1e-3,
        }
    }
}

/// Fraction of the inverse line rates below which a slow-test step is kept (RK4 phase and
/// amplitude errors of the lumped line's ringing after a fast step stay below 1e-4 per step).
const STABLE_DT_FRACTION: f64 = 0.2;

/// The imposed displacement.
#[derive(Clone, Copy, Debug)]
pub enum Excitation<'a> {
    /// z = r(t)·Re(X e^{jωt}), amplitude ramped linearly over `ramp_periods` periods.
    Sine {
        x1: Complex<f64>,
        frequency_hz: f64,
        ramp_periods: f64,
    },
    /// Piecewise-linear through measured samples (held outside their span).
    Samples { time_s: &'a [f64], z_m: &'a [f64] },
}

impl Excitation<'_> {
    /// (z, ż, z̈) at t.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        match *self {
            Excitation::Sine {
                x1,
                frequency_hz,
                ramp_periods,
            } => {
                let w = 2.0 * std::f64::consts::PI * frequency_hz;
                let tr = ramp_periods / frequency_hz;
                let e = Complex::from_polar(1.0, w * t);
                let s = (x1 * e).re;
                let ds = (x1 * e * Complex::new(0.0, w)).re;
                let dds = -(w * w) * s;
                if t <= 0.0 {
                    (0.0, 0.0, 0.0)
                } else if t < tr {
                    let r = t / tr;
                    (r * s, r * ds + s / tr, r * dds + 2.0 * ds / tr)
                } else {
                    (s, ds, dds)
                }
            }
            Excitation::Samples { time_s, z_m } => {
                let n = time_s.len();
                if t <= time_s[0] {
                    return (z_m[0], 0.0, 0.0);
                }
                if t >= time_s[n - 1] {
                    return (z_m[n - 1], 0.0, 0.0);
                }
                let k = time_s.partition_point(|&x| x <= t).clamp(1, n - 1);
                let (t0, t1) = (time_s[k - 1], time_s[k]);
                let s = (z_m[k] - z_m[k - 1]) / (t1 - t0);
                (z_m[k - 1] + s * (t - t0), s, 0.0)
            }
        }
    }
}

/// Gas-side outputs at the output times.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GasTrajectory {
    pub time_s: Vec<f64>,
    pub z_m: Vec<f64>,
    pub zdd_m_per_s2: Vec<f64>,
    /// Bellows gauge pressure, Pa.
    pub p_bellows_pa: Vec<f64>,
    /// Tank gauge pressure, Pa (empty without tank).
    pub p_tank_pa: Vec<f64>,
    /// Gas temperatures, K.
    pub t_bellows_k: Vec<f64>,
    pub t_tank_k: Vec<f64>,
}

/// Why a simulation failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimError {
    #[error(
        "non-finite state at t = {0} s (unstable step or parameters out of the model's domain)"
    )]
    NonFinite(f64),
    #[error("non-physical state at t = {0} s (pressure or temperature ≤ 0)")]
    NonPhysical(f64),
}

/// State layout of one rig ODE.
struct Layout {
    wall_b: bool,
    tank: Option<TankLayout>,
    n: usize,
}
struct TankLayout {
    wall_t: bool,
    /// Index of the first tank state (mass).
    mt: usize,
    /// Lumped pipe flow index, or distributed cells.
    pipe: PipeLayout,
}
enum PipeLayout {
    Lumped {
        q: usize,
    },
    Distributed {
        cells: usize,
        first_mass: usize,
        first_face: usize,
    },
}

/// Per-face constants of the distributed pipe (interior faces one cell long, the two end
/// faces half a cell): A/len, ½ξ·len/L, 32 μ len/d², and 1/A.
#[derive(Clone, Copy, Default)]
struct FaceCoefficients {
    coef_mid: f64,
    coef_end: f64,
    quad_mid: f64,
    quad_end: f64,
    lam_mid: f64,
    lam_end: f64,
    inv_area: f64,
}

impl FaceCoefficients {
    fn new(line: &LineGeometry, loss: f64, dx: f64) -> Self {
        let a = line.area_m2();
        let d2 = line.diameter_m * line.diameter_m;
        let of = |len: f64| {
            (
                a / len,
                0.5 * loss * len / line.length_m,
                32.0 * MU_AIR * len / d2,
            )
        };
        let (coef_mid, quad_mid, lam_mid) = of(dx);
        let (coef_end, quad_end, lam_end) = of(0.5 * dx);
        Self {
            coef_mid,
            coef_end,
            quad_mid,
            quad_end,
            lam_mid,
            lam_end,
            inv_area: 1.0 / a,
        }
    }
}

/// One rig model evaluation: fixed setup, parameters and numerics.
pub struct RigOde<'a> {
    pub setup: &'a RigSetup,
    pub params: &'a RigParameters,
    pub numerics: Numerics,
    layout: Layout,
    // derived constants
    end_volume_m3: f64,
    tank_volume_m3: f64,
    cell_volume_m3: f64,
    dx_m: f64,
    faces: FaceCoefficients,
    p_ref: f64,
    rho_ref: f64,
}

impl<'a> RigOde<'a> {
    /// Builds the ODE for a setup.
    pub fn new(setup: &'a RigSetup, params: &'a RigParameters, numerics: Numerics) -> Self {
        let wall_b = params.wall_bellows.capacity_j_per_k > 0.0;
        let mut n = if wall_b { 3 } else { 2 };
        let mut end_volume = 0.0;
        let mut tank_volume = 0.0;
        let mut cell_volume = 0.0;
        let mut dx = 0.0;
        let mut faces = FaceCoefficients::default();
        let tank = setup.tank.as_ref().map(|(vt, line)| {
            tank_volume = *vt;
            let wall_t = params.wall_tank.capacity_j_per_k > 0.0;
            let mt = n;
            n += if wall_t { 3 } else { 2 };
            let phi = params.pipe_distributed_fraction;
            let pipe = if phi > 1e-6 {
                let cells = ((line.length_m * numerics.cells_per_m).ceil() as usize).max(3);
                dx = line.length_m / cells as f64;
                faces = FaceCoefficients::new(line, params.line_loss[line.index], dx);
                cell_volume = phi * line.area_m2() * dx;
                end_volume = (1.0 - phi).max(0.0) * 0.5 * line.volume_m3();
                let first_mass = n;
                n += cells;
                let first_face = n;
                n += cells + 1;
                PipeLayout::Distributed {
                    cells,
                    first_mass,
                    first_face,
                }
            } else {
                end_volume = 0.5 * line.volume_m3();
                let q = n;
                n += 1;
                PipeLayout::Lumped { q }
            };
            TankLayout { wall_t, mt, pipe }
        });
        let p_ref = setup.ambient_pa + setup.p0_gauge_pa;
        Self {
            setup,
            params,
            numerics,
            layout: Layout { wall_b, tank, n },
            end_volume_m3: end_volume,
            tank_volume_m3: tank_volume,
            cell_volume_m3: cell_volume,
            dx_m: dx,
            faces,
            p_ref,
            rho_ref: p_ref / (R_AIR * setup.ambient_k),
        }
    }

    /// Number of states.
    pub fn dim(&self) -> usize {
        self.layout.n
    }

    /// Largest stable step of this configuration, s.
    pub fn dt_limit(&self) -> f64 {
        let mut dt = self.numerics.dt_max_s;
        if self.cell_volume_m3 > 0.0 {
            let phi = self.params.pipe_distributed_fraction;
            let c = sound_speed(self.setup.ambient_k) / phi.sqrt();
            dt = dt.min(self.numerics.courant * self.dx_m / c);
        }
        dt
    }

    /// Step bound of the slow tests at state `y`: below `STABLE_DT_FRACTION`/λ for the line's flow equation
    /// (λ = ξ|w|/L + 32μ/(ρd²), the linearised loss rate) and for the lumped line's
    /// oscillation (ω² = A/L·(1/C_b + 1/C_t), C = V/(γRT) in mass per pressure), and below
    /// `dt_max_samples_s`.
    pub fn stable_dt(&self, y: &[f64], z: f64) -> f64 {
        let mut dt = self.numerics.dt_max_samples_s;
        if let (Some(tl), Some((vt, line))) = (&self.layout.tank, &self.setup.tank)
            && let PipeLayout::Lumped { q } = tl.pipe
        {
            let vb = self.params.bellows_volume(z) + self.end_volume_m3;
            let vtt = vt + self.end_volume_m3;
            let rho = 0.5 * (y[0] / vb + y[tl.mt] / vtt);
            let a = line.area_m2();
            let w = (y[q] / (rho * a)).abs();
            let rate = self.params.line_loss[line.index] * w / line.length_m
                + 32.0 * MU_AIR / (rho * line.diameter_m * line.diameter_m);
            let inv_c = GAMMA * R_AIR * (y[1] / vb + y[tl.mt + 1] / vtt);
            let omega = (a / line.length_m * inv_c).sqrt();
            dt = dt.min(STABLE_DT_FRACTION / rate.max(omega).max(1e-9));
        }
        dt
    }

    /// Initial state: everything at rest at p0 and ambient temperature, z = z0.
    pub fn initial_state(&self, z0: f64) -> Vec<f64> {
        let mut y = vec![0.0; self.layout.n];
        let ta = self.setup.ambient_k;
        let rho = self.p_ref / (R_AIR * ta);
        let vb = self.params.bellows_volume(z0) + self.end_volume_m3;
        y[0] = rho * vb;
        y[1] = ta;
        if self.layout.wall_b {
            y[2] = ta;
        }
        if let Some(tl) = &self.layout.tank {
            y[tl.mt] = rho * (self.tank_volume_m3 + self.end_volume_m3);
            y[tl.mt + 1] = ta;
            if tl.wall_t {
                y[tl.mt + 2] = ta;
            }
            if let PipeLayout::Distributed {
                cells, first_mass, ..
            } = tl.pipe
            {
                for i in 0..cells {
                    y[first_mass + i] = rho * self.cell_volume_m3;
                }
            }
        }
        y
    }

    fn pipe_loss_pa(&self, line: &LineGeometry, length: f64, rho: f64, q: f64) -> f64 {
        let a = line.area_m2();
        let w = q / (rho * a);
        let xi = self.params.line_loss[line.index] * length / line.length_m;
        xi * 0.5 * rho * w * w.abs()
            + 32.0 * MU_AIR * length * w / (line.diameter_m * line.diameter_m)
    }

    /// Time derivative of the state.
    pub fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64], exc: &Excitation<'_>) {
        let p = self.params;
        let ta = self.setup.ambient_k;
        let pa = self.setup.ambient_pa;
        let (z, zd, _) = exc.eval(t);
        let vb = p.bellows_volume(z) + self.end_volume_m3;
        let dvb = p.dvb_dz_m2 * zd;
        let (mb, tb) = (y[0], y[1]);
        let pb = mb * R_AIR * tb / vb;
        let rho_b = mb / vb;
        // Net mass inflow and enthalpy terms of the bellows: Σ_in q (cp T_in − cv T) + Σ_out q R T.
        let mut mdot_b = 0.0;
        let mut h_b = 0.0;
        let mut add_b = |q: f64, t_in: f64| {
            mdot_b += q;
            h_b += if q > 0.0 {
                q * (CP * t_in - CV * tb)
            } else {
                q * R_AIR * tb
            };
        };
        if p.leak_conductance > 0.0 {
            add_b(-p.leak_conductance * (pb - pa), ta);
        }
        if let Some((t_open, g)) = self.setup.vent
            && t >= t_open
        {
            add_b(-g * (pb - pa), ta);
        }
        if let Some(tl) = &self.layout.tank {
            let (vt, line) = self
                .setup
                .tank
                .as_ref()
                .expect("tank layout implies a tank");
            let vtt = vt + self.end_volume_m3;
            let (mt, tt) = (y[tl.mt], y[tl.mt + 1]);
            let pt = mt * R_AIR * tt / vtt;
            let rho_t = mt / vtt;
            let mut mdot_t = 0.0;
            let mut h_t = 0.0;
            let mut add_t = |q: f64, t_in: f64| {
                mdot_t += q;
                h_t += if q > 0.0 {
                    q * (CP * t_in - CV * tt)
                } else {
                    q * R_AIR * tt
                };
            };
            match tl.pipe {
                PipeLayout::Lumped { q } => {
                    let flow = y[q];
                    let rho = 0.5 * (rho_b + rho_t);
                    let loss = self.pipe_loss_pa(line, line.length_m, rho, flow);
                    dy[q] = line.area_m2() / line.length_m * (pb - pt - loss);
                    add_b(-flow, tt);
                    add_t(flow, tb);
                }
                PipeLayout::Distributed {
                    cells,
                    first_mass,
                    first_face,
                } => {
                    let inv_vc = 1.0 / self.cell_volume_m3;
                    // Isentropic cells linearised about the initial state (acoustic: the
                    // dynamic tests move the density by well under 1 %, so the neglected
                    // term (γ−1)/2·(δρ/ρ)² is below 1e-4 of p).
                    let c2 = GAMMA * self.p_ref / self.rho_ref;
                    let cell = |i: usize| {
                        let rho = y[first_mass + i] * inv_vc;
                        (self.p_ref + c2 * (rho - self.rho_ref), rho)
                    };
                    let cell_t =
                        |pc: f64| ta * (1.0 + (GAMMA - 1.0) / GAMMA * (pc / self.p_ref - 1.0));
                    let f = &self.faces;
                    // faces 0 and `cells` are half cells long (they end at the chambers)
                    let (mut pl, mut rl) = (pb, rho_b);
                    for j in 0..=cells {
                        let (pr, rr) = if j == cells { (pt, rho_t) } else { cell(j) };
                        let (coef, quad, lam) = if j == 0 || j == cells {
                            (f.coef_end, f.quad_end, f.lam_end)
                        } else {
                            (f.coef_mid, f.quad_mid, f.lam_mid)
                        };
                        let flow = y[first_face + j];
                        // Eq. 2.16 per face: ξ·len/L·½ρw|w| + 32 μ len w/d², w = q/(ρA)
                        let rho = 0.5 * (rl + rr);
                        let w = flow * f.inv_area / rho;
                        let loss = quad * rho * w * w.abs() + lam * w;
                        dy[first_face + j] = coef * (pl - pr - loss);
                        (pl, rl) = (pr, rr);
                    }
                    for i in 0..cells {
                        dy[first_mass + i] = y[first_face + i] - y[first_face + i + 1];
                    }
                    let q0 = y[first_face];
                    let qn = y[first_face + cells];
                    add_b(-q0, cell_t(cell(0).0));
                    add_t(qn, cell_t(cell(cells - 1).0));
                }
            }
            // tank energy (rigid: no p dV work)
            let (qdot_t, wall_t) = heat_flow(
                p.h_tank_w_per_k,
                p.wall_tank.capacity_j_per_k,
                p.wall_split,
                tt,
                ta,
                if tl.wall_t { y[tl.mt + 2] } else { ta },
            );
            dy[tl.mt] = mdot_t;
            dy[tl.mt + 1] = (GAMMA - 1.0) / (R_AIR * mt) * (h_t - qdot_t);
            if tl.wall_t {
                dy[tl.mt + 2] = wall_t;
            }
        }
        let (qdot_b, wall_b) = heat_flow(
            p.h_bellows_w_per_k,
            p.wall_bellows.capacity_j_per_k,
            p.wall_split,
            tb,
            ta,
            if self.layout.wall_b { y[2] } else { ta },
        );
        dy[0] = mdot_b;
        dy[1] = (GAMMA - 1.0) / (R_AIR * mb) * (h_b - qdot_b - pb * dvb);
        if self.layout.wall_b {
            dy[2] = wall_b;
        }
    }

    /// Bellows and tank gauge pressures and temperatures of a state at displacement z.
    pub fn observe(&self, y: &[f64], z: f64) -> (f64, f64, f64, f64) {
        let vb = self.params.bellows_volume(z) + self.end_volume_m3;
        let pb = y[0] * R_AIR * y[1] / vb - self.setup.ambient_pa;
        match &self.layout.tank {
            Some(tl) => {
                let vt = self.tank_volume_m3 + self.end_volume_m3;
                let pt = y[tl.mt] * R_AIR * y[tl.mt + 1] / vt - self.setup.ambient_pa;
                (pb, pt, y[1], y[tl.mt + 1])
            }
            None => (pb, f64::NAN, y[1], f64::NAN),
        }
    }
}

/// Heat flow from gas to ambient (W) and the wall-temperature derivative (K/s): Newton
/// exchange h(T − T_a) (Eq. 2.13) when the wall has no capacity, else the lumped wall of
/// Eq. 2.14 with gas-side conductance h/κ and ambient-side h/(1 − κ).
fn heat_flow(h: f64, cap: f64, kappa: f64, t: f64, ta: f64, tw: f64) -> (f64, f64) {
    if cap > 0.0 {
        let hi = h / kappa;
        let ha = h / (1.0 - kappa);
        let q = hi * (t - tw);
        (q, (q - ha * (tw - ta)) / cap)
    } else {
        (h * (t - ta), 0.0)
    }
}

/// Integrates the rig from t = 0 and records the gas outputs at `out_times` (increasing).
/// Between two output times the step is the largest one not above the configuration's limit.
pub fn simulate_gas(
    setup: &RigSetup,
    params: &RigParameters,
    numerics: Numerics,
    exc: &Excitation<'_>,
    out_times: &[f64],
) -> Result<GasTrajectory, SimError> {
    let t_start = out_times.first().copied().unwrap_or(0.0).min(0.0);
    let ode = RigOde::new(setup, params, numerics);
    let mut y = ode.initial_state(exc.eval(0.0).0);
    integrate_into(&ode, exc, &mut y, t_start, out_times)
}

/// Integrates `y` from `t_start` through the output times (increasing, ≥ t_start).
fn integrate_into(
    ode: &RigOde<'_>,
    exc: &Excitation<'_>,
    y: &mut [f64],
    t_start: f64,
    out_times: &[f64],
) -> Result<GasTrajectory, SimError> {
    let numerics = ode.numerics;
    let dt_lim = ode.dt_limit();
    let samples = matches!(exc, Excitation::Samples { .. });
    let mut stepper = RkStepper::new(numerics.method, ode.dim());
    let mut out = GasTrajectory {
        time_s: Vec::with_capacity(out_times.len()),
        z_m: Vec::with_capacity(out_times.len()),
        zdd_m_per_s2: Vec::with_capacity(out_times.len()),
        p_bellows_pa: Vec::with_capacity(out_times.len()),
        p_tank_pa: Vec::with_capacity(out_times.len()),
        t_bellows_k: Vec::with_capacity(out_times.len()),
        t_tank_k: Vec::with_capacity(out_times.len()),
    };
    let mut t = t_start;
    let mut f = |tt: f64, yy: &[f64], dd: &mut [f64]| ode.rhs(tt, yy, dd, exc);
    for &to in out_times {
        if to > t {
            let lim = if samples {
                // the slow-test bound never exceeds the distributed pipe's Courant limit
                ode.stable_dt(y, exc.eval(t).0).min(dt_lim)
            } else {
                dt_lim
            };
            let nsub = ((to - t) / lim).ceil().max(1.0) as usize;
            let h = (to - t) / nsub as f64;
            for i in 0..nsub {
                if !stepper.step(&mut f, t + i as f64 * h, y, h) {
                    return Err(SimError::NonFinite(t + i as f64 * h));
                }
            }
            t = to;
        }
        let (z, _, zdd) = exc.eval(t);
        let (pb, pt, tb, tt) = ode.observe(y, z);
        if !(pb.is_finite() && tb > 0.0 && y[0] > 0.0) {
            return Err(SimError::NonPhysical(t));
        }
        out.time_s.push(t);
        out.z_m.push(z);
        out.zdd_m_per_s2.push(zdd);
        out.p_bellows_pa.push(pb);
        out.t_bellows_k.push(tb);
        if ode.layout.tank.is_some() {
            out.p_tank_pa.push(pt);
            out.t_tank_k.push(tt);
        }
    }
    Ok(out)
}
