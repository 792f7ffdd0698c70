//! The bellows–tank rig of the thesis (Fig. 2.1, §3.1) as an ODE: chamber mass and energy
//! balances (Eqs. 2.10, 2.11, 2.15), Newton heat exchange (Eq. 2.13) or a lumped wall
//! (Eq. 2.14), a lumped incompressible differential pipe (Eq. 2.16, with a laminar term so the
//! loss is regular at zero flow) or a 1-D staggered finite-volume pipe, and a bellows leak.
//! The displacement is imposed (the actuator is displacement-controlled).
//!
//! Every component law is the pneumatic crate's (`pneumetro_pneumatic`), the one the vehicle
//! circuits and `pneumetro_pneumatic::rig` use: the gas ([`super::air::AIR`]), the bellows
//! volume law ([`pneumetro_pneumatic::chamber::VolumeLaw`]), the heat-transfer laws
//! ([`HeatTransfer`]), the chamber balances ([`pneumetro_pneumatic::chamber::balance`]), the
//! entry temperature of §2.5.1 ([`EntryTemperature::Upstream`]) and the line law of Eq. 2.16
//! with its Poiseuille term ([`IncompressiblePipe`]). What is this crate's own is the state
//! (M, T per chamber) and its explicit Runge–Kutta integration, the sharp upwind switch
//! (no regularisation width) and the acoustic cells of `pipe_wave`. The test
//! `tests/rig_crosscheck.rs` compares it with `pneumetro_pneumatic::rig` on the bench protocol.

use super::air::{CP, CV, GAMMA, MU_AIR, R_AIR, sound_speed};
use super::integrator::{RkMethod, RkStepper};
use super::parameters::RigParameters;
use nalgebra::Complex;
use pneumetro_pneumatic::chamber::HeatTransfer;
use pneumetro_pneumatic::chamber::balance::{
    enthalpy_flow_w, internal_energy_rate_w, temperature_rate_k_per_s,
};
use pneumetro_pneumatic::flow::enthalpy::EntryTemperature;
use pneumetro_pneumatic::flow::incompressible::IncompressiblePipe;
use pneumetro_pneumatic::rig::Motion;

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
    /// Dynamic viscosity of the line's air in its laminar (Poiseuille) loss term, Pa·s
    /// ([`MU_AIR`] in the fitted model and the generator; 0 drops the term, leaving the
    /// turbulent loss of Eq. 2.16 alone as in `pneumetro_pneumatic::rig`).
    pub line_viscosity_pa_s: f64,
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
    /// A displacement history of the pneumatic rig (the same z(t), ż(t) that drives
    /// `pneumetro_pneumatic::rig`; z̈ by a central difference of ż).
    Motion(&'a Motion),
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
            Excitation::Motion(m) => {
                let (z, zd) = m.eval(t);
                let h = 1e-6;
                let zdd = (m.eval(t + h).1 - m.eval(t - h).1) / (2.0 * h);
                (z, zd, zdd)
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

/// The line laws of the distributed pipe's faces (Eq. 2.16 per face): interior faces one
/// cell long, the two end faces half a cell, each with its share ξ·len/L of the loss.
#[derive(Clone, Copy)]
struct FacePipes {
    mid: IncompressiblePipe,
    end: IncompressiblePipe,
}

impl FacePipes {
    fn new(line: &LineGeometry, loss: f64, dx: f64) -> Self {
        let of = |len: f64| IncompressiblePipe {
            area_m2: line.area_m2(),
            length_m: len,
            loss_coefficient: loss * len / line.length_m,
        };
        Self {
            mid: of(dx),
            end: of(0.5 * dx),
        }
    }
}

/// The heat-transfer law of a chamber: Newton exchange h_eq (Eq. 2.13) without wall capacity,
/// else the lumped wall of Eq. 2.14 with gas-side conductance h_eq/κ and ambient-side
/// h_eq/(1 − κ) (steady conductance h_eq whatever the capacity).
pub(super) fn heat_law(h: f64, capacity: f64, kappa: f64) -> HeatTransfer {
    if capacity > 0.0 {
        HeatTransfer::Wall {
            inner_w_per_k: h / kappa,
            outer_w_per_k: h / (1.0 - kappa),
            heat_capacity_j_per_k: capacity,
        }
    } else {
        HeatTransfer::Newton { h_w_per_k: h }
    }
}

/// Enthalpy flow into a chamber at `t_chamber` for a flow `q` into it from air at `t_from`:
/// the upstream hypothesis of §2.5.1 with a sharp switch.
fn enthalpy_in(q: f64, t_from: f64, t_chamber: f64, t_amb: f64) -> f64 {
    let entering = if q > 0.0 { 1.0 } else { 0.0 };
    let t_in = EntryTemperature::Upstream.entering(t_from, t_chamber, t_amb, q.abs(), CP);
    enthalpy_flow_w(q, entering, t_in, t_chamber, CP)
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
    faces: Option<FacePipes>,
    /// The lumped line's law (Eq. 2.16).
    line_pipe: Option<IncompressiblePipe>,
    heat_bellows: HeatTransfer,
    heat_tank: HeatTransfer,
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
        let mut faces = None;
        let mut line_pipe = None;
        let tank = setup.tank.as_ref().map(|(vt, line)| {
            tank_volume = *vt;
            let wall_t = params.wall_tank.capacity_j_per_k > 0.0;
            let mt = n;
            n += if wall_t { 3 } else { 2 };
            let phi = params.pipe_distributed_fraction;
            let pipe = if phi > 1e-6 {
                let cells = ((line.length_m * numerics.cells_per_m).ceil() as usize).max(3);
                dx = line.length_m / cells as f64;
                faces = Some(FacePipes::new(line, params.line_loss[line.index], dx));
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
                line_pipe = Some(IncompressiblePipe {
                    area_m2: line.area_m2(),
                    length_m: line.length_m,
                    loss_coefficient: params.line_loss[line.index],
                });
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
            line_pipe,
            heat_bellows: heat_law(
                params.h_bellows_w_per_k,
                params.wall_bellows.capacity_j_per_k,
                params.wall_split,
            ),
            heat_tank: heat_law(
                params.h_tank_w_per_k,
                params.wall_tank.capacity_j_per_k,
                params.wall_split,
            ),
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

    /// Time derivative of the state.
    pub fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64], exc: &Excitation<'_>) {
        let p = self.params;
        let ta = self.setup.ambient_k;
        let pa = self.setup.ambient_pa;
        let mu = self.setup.line_viscosity_pa_s;
        let (z, zd, _) = exc.eval(t);
        let (vb0, dvb_dz) = p.volume_law().eval(z);
        let vb = vb0 + self.end_volume_m3;
        let (mb, tb) = (y[0], y[1]);
        let pb = mb * R_AIR * tb / vb;
        let rho_b = mb / vb;
        // Net mass inflow (Eq. 2.10) and enthalpy inflow (Eq. 2.11) of the bellows.
        let mut mdot_b = 0.0;
        let mut h_b = 0.0;
        let mut add_b = |q: f64, t_from: f64| {
            mdot_b += q;
            h_b += enthalpy_in(q, t_from, tb, ta);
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
            let (vt, _) = self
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
            let mut add_t = |q: f64, t_from: f64| {
                mdot_t += q;
                h_t += enthalpy_in(q, t_from, tt, ta);
            };
            match tl.pipe {
                PipeLayout::Lumped { q } => {
                    let pipe = self.line_pipe.as_ref().expect("lumped line has its law");
                    let flow = y[q];
                    let rho = 0.5 * (rho_b + rho_t);
                    let laminar = pipe.laminar_pressure_drop(rho, flow, mu);
                    dy[q] = pipe.flow_derivative(rho, pb - pt - laminar, flow, 0.0);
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
                    let faces = self.faces.as_ref().expect("distributed line has its faces");
                    // faces 0 and `cells` are half cells long (they end at the chambers)
                    let (mut pl, mut rl) = (pb, rho_b);
                    for j in 0..=cells {
                        let (pr, rr) = if j == cells { (pt, rho_t) } else { cell(j) };
                        let face = if j == 0 || j == cells {
                            &faces.end
                        } else {
                            &faces.mid
                        };
                        let flow = y[first_face + j];
                        let rho = 0.5 * (rl + rr);
                        let laminar = face.laminar_pressure_drop(rho, flow, mu);
                        dy[first_face + j] =
                            face.flow_derivative(rho, pl - pr - laminar, flow, 0.0);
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
            let tw_t = if tl.wall_t { y[tl.mt + 2] } else { ta };
            let qdot_t = self.heat_tank.heat_loss_w(tt, tw_t, ta);
            let udot_t = internal_energy_rate_w(h_t, qdot_t, pt, 0.0);
            dy[tl.mt] = mdot_t;
            dy[tl.mt + 1] = temperature_rate_k_per_s(CV, mt, tt, mdot_t, udot_t);
            if tl.wall_t {
                dy[tl.mt + 2] = self.heat_tank.wall_rate(tt, tw_t, ta);
            }
        }
        let tw_b = if self.layout.wall_b { y[2] } else { ta };
        let qdot_b = self.heat_bellows.heat_loss_w(tb, tw_b, ta);
        let udot_b = internal_energy_rate_w(h_b, qdot_b, pb, dvb_dz * zd);
        dy[0] = mdot_b;
        dy[1] = temperature_rate_k_per_s(CV, mb, tb, mdot_b, udot_b);
        if self.layout.wall_b {
            dy[2] = self.heat_bellows.wall_rate(tb, tw_b, ta);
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
    let samples = matches!(exc, Excitation::Samples { .. } | Excitation::Motion(_));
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
